#!/usr/bin/env bash
# Fuzzes the scene reader and the OBJ loader with libFuzzer (clang, ASan + UBSan) for
# FUZZ_SECONDS each (default 60). Builds into build-fuzz/; new corpus entries go to
# build-fuzz/corpus/, crashes to build-fuzz/crashes/. Exits non-zero if a target crashed: copy
# the crash file into fuzz/regressions/<target>/ (tests/fuzz_regression_test.cpp replays it)
# and fix the bug.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${FUZZ_SECONDS:-60}"
bash scripts/install_deps.sh  # clang and its runtimes (idempotent)
cxx="$(command -v clang++-14 || command -v clang++ || true)"
[ -n "$cxx" ] || { echo "fuzz.sh: clang++ not found (scripts/install_deps.sh installs clang-14)" >&2; exit 1; }
cmake -S . -B build-fuzz -DSHIZUKU_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER="$cxx" > /dev/null
cmake --build build-fuzz -j"$(nproc)"
status=0
for target in scene:scene_reader obj:obj_loader; do
  kind="${target%%:*}"
  name="${target##*:}"
  mkdir -p "build-fuzz/corpus/$kind" build-fuzz/crashes
  dict=()
  [ "$kind" = scene ] && dict=(-dict=fuzz/scene.dict)
  echo "fuzzing $name for ${seconds}s"
  # stderr holds the per-input chatter; the final stats and any crash report are printed.
  if ! "./build-fuzz/fuzz/fuzz_$name" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -max_len=65536 -print_final_stats=1 "${dict[@]}" \
      -artifact_prefix="build-fuzz/crashes/$name-" \
      "build-fuzz/corpus/$kind" "fuzz/corpus/$kind" "fuzz/regressions/$kind" \
      > "build-fuzz/$name.log" 2>&1; then
    status=1
    echo "fuzz_$name found a crash, or did not run (build-fuzz/$name.log):"
    grep -E "ERROR|SUMMARY|Test unit written" "build-fuzz/$name.log" | head -20 || true
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb|cov:" "build-fuzz/$name.log" | tail -3
done
exit $status
