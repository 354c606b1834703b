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
# CTest ignores a name that is not in the suite: after editing, check with `ctest -N -L long`
# (15 tests).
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
  ViewerHeadless.SkippingBuriedParticlesChangesAlmostNoPixel 24
  FreeDrop.RelaxingLiquidRoundsTheMergedDropUp 15)
shizuku_apply_costs(shizuku_long_tests LABELS long)

# The validation cases (label `validation`, scripts/validate.sh): their seconds in the whole
# suite run with `-j2` of 2026-12-19 (commit 6887d8f, 2235 s on the 2-core AMD EPYC host; the
# two ensembles on 2 threads beside another test), as COST only, so that a fresh build
# directory, which has no cost data yet, also starts the longest first; the sliding-onset
# tests, means of placements since 2026-12-21, and the two tests added 2026-12-20, from their
# times in `-R` runs of 2026-12-21 divided by 2.26 (that host against this one: the
# calibration case's 415 s against 4 x 46). Check with `ctest -N -L validation` (32 tests).
set(shizuku_validation_costs
  SlidingValidation.OnsetOnTheRelaxingLiquid 369
  RelaxingValidation.SameAngleAtTwoResolutions 604
  RelaxingValidation.ShapesMatchYoungLaplace 493
  KineticHysteresisValidation.PushLeftEnsembleOnTheRelaxingLiquid 377
  KineticHysteresisValidation.PushLeftEnsembleAdvancingExceedsRecedingWithKca 296
  RelaxingValidation.ShapesMatchYoungLaplaceAt45Deg 267
  RelaxingValidation.ShapesMatchYoungLaplaceAt75Deg 258
  RelaxingValidation.ShapesMatchYoungLaplaceAt150Deg 219
  WettingValidation.ShapesMatchYoungLaplaceAt45Deg 204
  WettingValidation.ShapesMatchYoungLaplaceAt75Deg 179
  SlidingValidation.OnsetOnTheRelaxingLiquidAtOtherResolutions 198
  RelaxingValidation.LowAngleAtTwoResolutions 169
  WettingValidation.ShapesMatchYoungLaplaceAt100Deg 169
  WettingValidation.ShapesMatchYoungLaplaceAt125Deg 163
  WettingValidation.PtfeDropHasItsPublishedShape 161
  RelaxingValidation.SameAngleAt150Particles 138
  SlidingValidation.KineticModelRaisesAdvancingMinusRecedingAtEverySpeed 130
  SlidingValidation.KineticModelOnTheRelaxingLiquid 107
  WettingValidation.SameAngleAtTwoResolutions1200Particles 124
  SlidingValidation.RetentionCurveReproduces 115
  WettingValidation.SettledAngleDoesNotDependOnTheDeposit 95
  SlidingValidation.OnsetAt110DegBetweenTheCurvesResolutions 227
  WettingValidation.SameAngleAtTwoResolutions150Particles 63
  RelaxingValidation.LowAngleDoesNotDependOnTheDeposit 62
  SlidingValidation.OnsetOnPtfeByItsPublishedAngles 186
  SlidingValidation.OnsetOfTheCalibrationCase 184
  SlidingValidation.OnsetBelow90Deg 188
  SlidingValidation.OnsetBetweenTheAnglesItsCurvesWereMeasuredAt 183
  SlidingValidation.OnsetOfALargerDropWithMoreHysteresis 130
  WettingValidation.FastAngleAt1200Particles 21
  WettingValidation.FreeHemisphereRoundsUpIntoASphere 13
  SlidingValidation.FastHysteresisHoldsWhatTiltRunsWithoutIt 11)
shizuku_apply_costs(shizuku_validation_costs)
