#!/usr/bin/env bash
# Builds and runs the tests under sanitizers (docs/reliability.md).
#   scripts/sanitize.sh asan   AddressSanitizer + UndefinedBehaviorSanitizer (gcc -O1),
#                              build-asan/, the fast test suite (ctest -LE validation) less its
#                              long physics runs (label `long`, tests/long_tests.cmake: 75-850 s
#                              each under ASan on a 2-core machine, 45 min of the 50 the suite
#                              took). The same World, Abe, kinetic and relaxing code runs under
#                              ASan in the shorter tests (determinism, checkpoint, angular
#                              momentum, viewer session, CLI runs). ASAN_ALL=1 runs them too.
#   scripts/sanitize.sh tsan   ThreadSanitizer (clang + LLVM libomp + the Archer OMPT tool, so
#                              TSan understands OpenMP barriers), build-tsan/, the threaded
#                              determinism test with 2 threads
# Extra arguments go to ctest (e.g. -R Checkpoint).
set -euo pipefail
cd "$(dirname "$0")/.."
mode="${1:-asan}"
shift || true
jobs="$(nproc)"
bash scripts/install_deps.sh  # the build's packages, clang and its runtimes (idempotent)
case "$mode" in
  asan)
    # -O1 -g1 (line tables, enough for file:line in every report) compiles in half the time of
    # RelWithDebInfo's -O2 -g (world.cpp 20 vs 45 s, main.cpp 51 vs 105 s under ASan); the build
    # was 772 of the stage's 992 s on the CI machine.
    cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHIZUKU_SANITIZE="address;undefined" \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
      -DSHIZUKU_NATIVE=OFF -DSHIZUKU_BUILD_BENCH=OFF > /dev/null
    cmake --build build-asan -j"$jobs"
    supp="$PWD/scripts/lsan.supp"
    # The long physics runs (docs/reliability.md, "Sanitizers"), left out by default.
    labels='validation|long'
    [ "${ASAN_ALL:-0}" = 1 ] && labels=validation
    cd build-asan
    # halt_on_error: a UBSan report fails the test instead of scrolling past. LSan ignores the
    # few allocations the sanitizer runtime itself keeps (seen in the viewer's GL processes).
    LSAN_OPTIONS="suppressions=$supp" \
    ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1 \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 OMP_NUM_THREADS=1 \
      ctest -j"$jobs" -LE "$labels" --output-on-failure --no-tests=error "$@"
    ;;
  tsan)
    cxx="$(command -v clang++-14 || command -v clang++ || true)"
    [ -n "$cxx" ] || { echo "sanitize.sh: clang++ not found (package clang-14)" >&2; exit 1; }
    archer="$(ls /usr/lib/llvm-14/lib/libarcher.so 2>/dev/null || true)"
    [ -n "$archer" ] || { echo "libarcher.so not found (package libomp-14-dev)" >&2; exit 1; }
    cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHIZUKU_SANITIZE=thread \
      -DCMAKE_CXX_COMPILER="$cxx" -DSHIZUKU_NATIVE=OFF -DSHIZUKU_BUILD_BENCH=OFF > /dev/null
    cmake --build build-tsan -j"$jobs" --target shizuku_tests
    cd build-tsan
    TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 ignore_noninstrumented_modules=1" OMP_TOOL_LIBRARIES="$archer" \
      ARCHER_OPTIONS="verbose=1" \
      ./shizuku_tests --gtest_filter="${TSAN_FILTER:-Determinism.*}" "$@"
    ;;
  *)
    echo "usage: $0 asan|tsan [ctest/gtest arguments]" >&2
    exit 2
    ;;
esac
