# Read by CTest after the discovered GoogleTest cases (TEST_INCLUDE_FILES, CMakeLists.txt).

# Sets COST (and the properties given after the list's name) on each "name cost" pair of a list.
function(shizuku_apply_costs list)
  list(LENGTH ${list} n)
  math(EXPR last "${n} - 1")
  foreach(i RANGE 0 ${last} 2)
    math(EXPR j "${i} + 1")
    list(GET ${list} ${i} name)
    list(GET ${list} ${j} cost)
    set_tests_properties("${name}" PROPERTIES COST ${cost} ${ARGN})
  endforeach()
endfunction()

# The suite's long physics runs, with their one-thread seconds on this 2-core machine
# (2026-12-16; validation_fast, 183 s, is labelled in CMakeLists.txt): label `long`
# (scripts/sanitize.sh leaves them out under ASan, where they cost 4-5x as much) and that COST,
# so `ctest -j` starts them first instead of ending on one of them while the other core idles.
# CTest ignores a name that is not in the suite; the test `long_tests_names` fails on one
# (`ctest -N -L long` lists 21 tests).
set(shizuku_long_tests
  KineticContactAngle.PinsADropUnderAGentlePushThatSlidesWithoutIt 115
  Abe2009.ContactAngleGrowsWithKift 80
  RelaxingLiquid.WallHoldsTheContactLineAtRestHeight 63
  RelaxingLiquid.SettlesToItsAngleFromEitherCap 58
  RelaxingLiquid.ColouredSolidSettlesToALowAngleFromEitherCap 60
  KineticContactAngle.ResistsHardestAtFrontAndBackAndNeverDrives 44
  KineticContactAngle.SlowsTheDropInThePushLeftExperiment 44
  ViewerHeadless.PushLeftFramesShowRedParticlesAndTheDropMovingLeft 44
  Abe2009.ThresholdFlattensDropsLargerThanTheCapillaryLength 45
  RestingDrop.SettlesWithSmallDensityErrorAndNoLeak 42
  RelaxingLiquid.KineticTermResistsSlidingWithoutTheAbeForce 37
  FreeDrop.RelaxingLiquidRoundsAHemisphereIntoASphere 24
  FreeDrop.LongerCohesionRoundsAHemisphereIntoASphere 14
  LongerCohesion.PuddleHasTheYoungLaplaceShapeOfTheMillimetreDropsAngle 31
  ViewerHeadless.SkippingBuriedParticlesChangesAlmostNoPixel 24
  KineticContactAngle.SplitsTheAnglesOfAPushedTwoMillimetreDrop 17
  RelaxingLiquid.FootAt75DegHasTheYoungLaplaceShapeAt1200Particles 20
  RelaxingLiquid.LowAngleHasNoHistoryAt1200Particles 150
  FreeDrop.RelaxingLiquidRoundsTheMergedDropUp 15
  LongRangeLiquid.SettlesToItsAngleFromEitherCap 32)
shizuku_apply_costs(shizuku_long_tests LABELS long)

# The validation cases (label `validation`, scripts/validate.sh): their seconds in the whole
# suite run with `-j2` of 2026-12-22 (commit 6781144, 3080 s on a 2-core AMD EPYC host, for
# 6155 s of test time; the two ensembles on 2 threads beside another test), as COST only, so
# that a fresh build directory, which has no cost data yet, also starts the longest first.
# RetentionCurveReproduces, four placements since that run: 4x its 110 s of single onsets there
# (alone on 2 threads it took 302 s). The two ensembles, which also compare at the same speed
# since then: their seconds beside each other and the flat push in the
# `-R 'PushLeftEnsemble|FlatPush'` run of 2026-12-22 on a 50 mm plate.
# The two kinetic sweeps, four placements a tilt since 2026-12-24: 4x their single sweeps.
# FlatPushOfTheInclineSweepsDrop (2026-12-22, later): 130 s in `-R FlatPush` (one thread, as
# under -j2; 69 s on 2 threads). The long-range liquid's six (2026-12-25): their seconds in the
# `-R 'LongRange|FreeHemisphere'` run at -j2 (its 100 deg shapes plus the gentle puddle, about
# 250 s more). The long-range liquid's onset and sweep (2026-12-25): estimated one-thread
# seconds from their own runs (the sweep 1205 s on a shared core, about 900 s of its CPU; the
# onsets 365 s on 2 threads). Check with `ctest -N -L validation` (41 tests).
set(shizuku_validation_costs
  KineticHysteresisValidation.PushLeftEnsembleOnTheRelaxingLiquid 1592
  RelaxingValidation.SameAngleAtTwoResolutions 605
  KineticHysteresisValidation.PushLeftEnsembleAdvancingExceedsRecedingWithKca 602
  RelaxingValidation.ShapesMatchYoungLaplace 466
  SlidingValidation.OnsetOnTheRelaxingLiquid 422
  SlidingValidation.RetentionCurveReproduces 440
  RelaxingValidation.ShapesMatchYoungLaplaceAt45Deg 266
  RelaxingValidation.ShapesMatchYoungLaplaceAt75Deg 261
  SlidingValidation.OnsetOnTheRelaxingLiquidAtOtherResolutions 258
  SlidingValidation.OnsetAt110DegBetweenTheCurvesResolutions 229
  RelaxingValidation.ShapesMatchYoungLaplaceAt150Deg 223
  WettingValidation.ShapesMatchYoungLaplaceAt45Deg 201
  SlidingValidation.OnsetOnPtfeByItsPublishedAngles 190
  WettingValidation.ShapesMatchYoungLaplaceAt75Deg 181
  WettingValidation.ShapesMatchYoungLaplaceAt100Deg 168
  RelaxingValidation.LowAngleAtTwoResolutions 165
  WettingValidation.PtfeDropHasItsPublishedShape 165
  WettingValidation.ShapesMatchYoungLaplaceAt125Deg 163
  RelaxingValidation.SameAngleAt150Particles 157
  SlidingValidation.OnsetOfTheCalibrationCase 154
  SlidingValidation.OnsetBelow90Deg 152
  SlidingValidation.OnsetBetweenTheAnglesItsCurvesWereMeasuredAt 147
  SlidingValidation.KineticModelOnTheRelaxingLiquid 584
  KineticHysteresisValidation.FlatPushOfTheInclineSweepsDrop 130
  SlidingValidation.KineticModelRaisesAdvancingMinusRecedingAtEverySpeed 484
  WettingValidation.SameAngleAtTwoResolutions1200Particles 320
  SlidingValidation.OnsetOfALargerDropWithMoreHysteresis 112
  WettingValidation.SettledAngleDoesNotDependOnTheDeposit 97
  WettingValidation.SameAngleAtTwoResolutions150Particles 63
  RelaxingValidation.LowAngleDoesNotDependOnTheDeposit 63
  WettingValidation.FastAngleAt1200Particles 21
  WettingValidation.FreeHemisphereRoundsUpIntoASphere 13
  SlidingValidation.FastHysteresisHoldsWhatTiltRunsWithoutIt 11
  LongRangeValidation.SameAngleAtTwoResolutions 931
  LongRangeValidation.ShapesMatchYoungLaplaceAt100Deg 800
  LongRangeValidation.ShapesMatchYoungLaplaceAt130Deg 559
  LongRangeValidation.PtfeDropHasItsPublishedShape 212
  LongRangeValidation.SettledAngleDoesNotDependOnTheDeposit 109
  LongRangeValidation.SameAngleAt150Particles 99
  SlidingValidation.KineticModelOnTheLongRangeLiquid 900
  SlidingValidation.OnsetOnTheLongRangeLiquid 600)
shizuku_apply_costs(shizuku_validation_costs)
