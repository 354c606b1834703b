cmake_minimum_required(VERSION 3.20)
project(shizuku VERSION 0.1.0 LANGUAGES CXX)

option(SHIZUKU_NATIVE "Optimise for the build machine (-march=native)" ON)
# Sanitizers for every target: "address;undefined" (ON is the same) or "thread"; OFF = none.
# scripts/sanitize.sh builds build-asan/ and build-tsan/ with them.
set(SHIZUKU_SANITIZE OFF CACHE STRING "Sanitizers: OFF, address;undefined (or ON), thread")
option(SHIZUKU_FUZZ "Build only the libFuzzer targets in fuzz/ (clang; scripts/fuzz.sh)" OFF)
option(SHIZUKU_BUILD_TESTS "Build the test suite" ON)
option(SHIZUKU_BUILD_BENCH "Build Google Benchmark micro-benchmarks" ON)
option(SHIZUKU_BUILD_VIEWER "Build the interactive viewer (shizuku view; GLFW, ImGui, epoxy)" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(OpenMP REQUIRED)

# Flags live on INTERFACE targets, not globally.
add_library(shizuku_flags INTERFACE)
target_compile_features(shizuku_flags INTERFACE cxx_std_20)
target_compile_options(shizuku_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                               -Wno-sign-conversion)
# No fused multiply-add contraction: with it, -march=native fuses different a*b+c on different
# CPUs, and the chaotic small-drop runs the tests check (a 150-particle drop pinned or sliding)
# came out differently on two hosts of this project. Without it the results are the same with
# and without -march=native (checked: the push-left speeds to the last digit).
target_compile_options(shizuku_flags INTERFACE -ffp-contract=off)
if(SHIZUKU_NATIVE)
  target_compile_options(shizuku_flags INTERFACE -march=native)
endif()
if(SHIZUKU_SANITIZE STREQUAL "ON")
  set(SHIZUKU_SANITIZE "address;undefined")
endif()
if(SHIZUKU_SANITIZE AND NOT SHIZUKU_SANITIZE STREQUAL "OFF")
  string(REPLACE ";" "," sanitizers "${SHIZUKU_SANITIZE}")
  target_compile_options(shizuku_flags INTERFACE -fsanitize=${sanitizers} -fno-omit-frame-pointer
                                                 -fno-sanitize-recover=undefined)
  target_link_options(shizuku_flags INTERFACE -fsanitize=${sanitizers})
  message(STATUS "shizuku: sanitizers ${sanitizers}")
endif()

# The contact-angle calibrations ship as data; they are embedded in the library at build time
# (here, before the fuzz-only early return: the scene reader's validation needs them).
set(SHIZUKU_CALIBRATION_FILE ${CMAKE_SOURCE_DIR}/data/contact_angle_calibration.csv)
set(SHIZUKU_RELAXING_CALIBRATION_FILE ${CMAKE_SOURCE_DIR}/data/relaxing_angle_calibration.csv)
set(SHIZUKU_RELAXING_COLOUR_FILE ${CMAKE_SOURCE_DIR}/data/relaxing_colour_calibration.csv)
set(SHIZUKU_LONG_RANGE_CALIBRATION_FILE ${CMAKE_SOURCE_DIR}/data/long_range_angle_calibration.csv)
file(READ ${SHIZUKU_CALIBRATION_FILE} SHIZUKU_CALIBRATION_CSV)
file(READ ${SHIZUKU_RELAXING_CALIBRATION_FILE} SHIZUKU_RELAXING_CALIBRATION_CSV)
file(READ ${SHIZUKU_RELAXING_COLOUR_FILE} SHIZUKU_RELAXING_COLOUR_CSV)
file(READ ${SHIZUKU_LONG_RANGE_CALIBRATION_FILE} SHIZUKU_LONG_RANGE_CALIBRATION_CSV)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SHIZUKU_CALIBRATION_FILE}
                                                              ${SHIZUKU_RELAXING_CALIBRATION_FILE}
                                                              ${SHIZUKU_RELAXING_COLOUR_FILE}
                                                              ${SHIZUKU_LONG_RANGE_CALIBRATION_FILE})
configure_file(src/core/contact_angle_calibration_data.hpp.in
               ${CMAKE_BINARY_DIR}/generated/contact_angle_calibration_data.hpp @ONLY)

if(SHIZUKU_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

# --- core: the simulator. Standard library + OpenMP only. ---
add_library(shizuku_core STATIC
  src/core/config.cpp
  src/core/particles.cpp
  src/core/grid.cpp
  src/core/solids.cpp
  src/core/world.cpp
  src/core/health.cpp
  src/core/measure/drop_metrics.cpp
  src/core/reference/young_laplace.cpp
  src/core/calibration.cpp
  src/core/calibration_incline.cpp
)
target_include_directories(shizuku_core PUBLIC include PRIVATE src/core ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(shizuku_core PUBLIC shizuku_flags OpenMP::OpenMP_CXX)
# sqrt without errno: the neighbour loops vectorise only when sqrt is a plain instruction
# (the core never reads errno).
target_compile_options(shizuku_core PRIVATE -fno-math-errno)

# --- io: scene files, result files, exporters. ---
find_package(nlohmann_json REQUIRED)
find_library(TINYOBJLOADER_LIB tinyobjloader REQUIRED)
add_library(shizuku_io STATIC
  src/io/scene_reader.cpp
  src/io/results.cpp
  src/io/surface_mesh.cpp
  src/io/pov_writer.cpp
  src/io/checkpoint.cpp
  src/io/resources.cpp
)
target_include_directories(shizuku_io PUBLIC include)
target_link_libraries(shizuku_io PUBLIC shizuku_core PRIVATE nlohmann_json::nlohmann_json
                                                           ${TINYOBJLOADER_LIB})

# --- viewer: GL-free logic (camera, picking, substeps, session; unit-tested) and the
# GL/ImGui front end. Nothing of it is in the core. ---
if(SHIZUKU_BUILD_VIEWER)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(VIEWER_DEPS REQUIRED IMPORTED_TARGET imgui glfw3 epoxy stb)
  add_library(shizuku_viewer_logic STATIC
    apps/viewer/camera.cpp
    apps/viewer/controls.cpp
    apps/viewer/session.cpp
    apps/viewer/solid_mesh.cpp
    apps/viewer/visibility.cpp
    apps/viewer/png.cpp
  )
  # The material presets (a header of the core) for the panel's material choices.
  target_include_directories(shizuku_viewer_logic PUBLIC apps/viewer PRIVATE src/core)
  target_link_libraries(shizuku_viewer_logic PUBLIC shizuku_core PRIVATE PkgConfig::VIEWER_DEPS)
  add_library(shizuku_viewer STATIC
    apps/viewer/view_command.cpp
    apps/viewer/gl/context.cpp
    apps/viewer/gl/renderer.cpp
  )
  # The wetting angle table (a header of the core) gives the panel its slider range.
  target_include_directories(shizuku_viewer PRIVATE src/core)
  target_link_libraries(shizuku_viewer PUBLIC shizuku_viewer_logic shizuku_io
                                       PRIVATE PkgConfig::VIEWER_DEPS ${CMAKE_DL_LIBS})
endif()

# --- apps ---
find_package(CLI11 REQUIRED)
add_executable(shizuku apps/cli/main.cpp apps/cli/run_command.cpp apps/cli/bench_command.cpp
                       apps/cli/calibrate_command.cpp
                       apps/cli/render_command.cpp apps/cli/plot_command.cpp
                       apps/cli/video_command.cpp apps/cli/tools.cpp
                       apps/cli/soak_command.cpp apps/cli/progress.cpp)
target_link_libraries(shizuku PRIVATE shizuku_io CLI11::CLI11 nlohmann_json::nlohmann_json)
if(SHIZUKU_BUILD_VIEWER)
  target_link_libraries(shizuku PRIVATE shizuku_viewer)
  target_compile_definitions(shizuku PRIVATE SHIZUKU_HAVE_VIEWER=1)
endif()
target_compile_definitions(shizuku PRIVATE SHIZUKU_SCENES_DIR="${CMAKE_SOURCE_DIR}/scenes")

if(SHIZUKU_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_executable(shizuku_tests
    tests/kernel_test.cpp
    tests/grid_test.cpp
    tests/measure_test.cpp
    tests/scene_reader_test.cpp
    tests/results_test.cpp
    tests/resting_drop_test.cpp
    tests/wetting_test.cpp
    tests/determinism_test.cpp
    tests/cli_test.cpp
    tests/world_api_test.cpp
    tests/young_laplace_test.cpp
    tests/surface_mesh_test.cpp
    tests/exports_test.cpp
    tests/checkpoint_test.cpp
    tests/health_test.cpp
    tests/resources_test.cpp
    tests/reliability_cli_test.cpp
    tests/fuzz_regression_test.cpp
  )
  target_include_directories(shizuku_tests PRIVATE src/core tests)
  target_link_libraries(shizuku_tests PRIVATE shizuku_io GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(shizuku_tests PRIVATE
    SHIZUKU_BINARY="$<TARGET_FILE:shizuku>"
    SHIZUKU_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(shizuku_tests shizuku)
  if(SHIZUKU_BUILD_VIEWER)
    target_sources(shizuku_tests PRIVATE tests/viewer_logic_test.cpp tests/viewer_headless_test.cpp)
    target_link_libraries(shizuku_tests PRIVATE shizuku_viewer_logic PkgConfig::VIEWER_DEPS)
  endif()
  include(GoogleTest)
  gtest_discover_tests(shizuku_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

  # Long validation runs (minutes each): label `validation`, run by scripts/validate.sh and
  # left out of the CI command (scripts/test.sh runs `ctest -LE validation`).
  add_executable(shizuku_validation tests/validation/kinetic_hysteresis_test.cpp
                                    tests/validation/wetting_physics_test.cpp
                                    tests/validation/sliding_test.cpp)
  target_include_directories(shizuku_validation PRIVATE src/core tests)
  target_link_libraries(shizuku_validation PRIVATE shizuku_io GTest::gtest_main)
  target_compile_definitions(shizuku_validation PRIVATE SHIZUKU_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(shizuku_validation DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 3600 LABELS validation)
  # The fast validation cases (seconds each) run in CI too: no `validation` label.
  add_test(NAME validation_fast
           COMMAND shizuku_validation --gtest_filter=*.Fast*)
  # A filter that matches nothing passes in gtest: "PASSED  ] 0 tests" fails the test instead.
  set_tests_properties(validation_fast PROPERTIES TIMEOUT 600 LABELS "quick;long" COST 183
                       FAIL_REGULAR_EXPRESSION "PASSED  \\] 0 tests")
  # The summary table of docs/validation.md (scripts/validation_summary.sh) on fixed rows.
  add_test(NAME validation_summary
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/validation_summary_test.sh
                   ${CMAKE_SOURCE_DIR}/scripts/validation_summary.sh)
  set_tests_properties(validation_summary PROPERTIES LABELS quick TIMEOUT 60)
  # The order of docs/validation.md's rows (scripts/validation_sort.sh) on rows out of order.
  add_test(NAME validation_sort
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/validation_sort_test.sh
                   ${CMAKE_SOURCE_DIR}/scripts/validation_sort.sh)
  set_tests_properties(validation_sort PROPERTIES LABELS quick TIMEOUT 60)
  # The row matching of validate.sh --merge (scripts/validation_merge.sh).
  add_test(NAME validation_merge
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/validation_merge_test.sh
                   ${CMAKE_SOURCE_DIR}/scripts/validation_merge.sh)
  set_tests_properties(validation_merge PROPERTIES LABELS quick TIMEOUT 60)
  # The sliding-onset plot of validate.sh (scripts/plot_onsets.sh) on a fixed table.
  add_test(NAME plot_onsets
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/plot_onsets_test.sh
                   ${CMAKE_SOURCE_DIR}/scripts/plot_onsets.sh)
  set_tests_properties(plot_onsets PROPERTIES LABELS quick TIMEOUT 60)
  # Every name tests/long_tests.cmake labels is in the suite (CTest ignores unknown names).
  add_test(NAME long_tests_names
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/long_tests_names_test.sh
                   ${CMAKE_SOURCE_DIR}/tests/long_tests.cmake ${CMAKE_CTEST_COMMAND}
                   ${CMAKE_BINARY_DIR})
  set_tests_properties(long_tests_names PROPERTIES LABELS quick TIMEOUT 60)
  # Labels and costs of the long runs, applied after the discovered tests are defined.
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
               ${CMAKE_CURRENT_SOURCE_DIR}/tests/long_tests.cmake)
endif()

if(SHIZUKU_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(shizuku_bench bench/phases_bench.cpp bench/exports_bench.cpp)
  set_target_properties(shizuku_bench PROPERTIES EXCLUDE_FROM_ALL ON)
  target_include_directories(shizuku_bench PRIVATE src/core)
  target_link_libraries(shizuku_bench PRIVATE shizuku_io benchmark::benchmark)
  target_compile_definitions(shizuku_bench PRIVATE SHIZUKU_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()

# A fixed amount of work for callgrind instruction counts, with a checksum of the final state
# (docs/performance.md). Needs nothing beyond the core and io.
add_executable(shizuku_profile bench/profile_steps.cpp)
set_target_properties(shizuku_profile PROPERTIES EXCLUDE_FROM_ALL ON)
target_link_libraries(shizuku_profile PRIVATE shizuku_io)
target_compile_definitions(shizuku_profile PRIVATE SHIZUKU_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
