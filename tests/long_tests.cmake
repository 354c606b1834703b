# Read by CTest after the discovered GoogleTest cases (TEST_INCLUDE_FILES, CMakeLists.txt).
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
list(LENGTH shizuku_long_tests n)
math(EXPR last "${n} - 1")
foreach(i RANGE 0 ${last} 2)
  math(EXPR j "${i} + 1")
  list(GET shizuku_long_tests ${i} name)
  list(GET shizuku_long_tests ${j} cost)
  set_tests_properties("${name}" PROPERTIES LABELS long COST ${cost})
endforeach()
