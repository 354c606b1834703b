#!/usr/bin/env bash
# Installs, builds and runs the test suite (CTest) except the long validation runs. About 4-5
# minutes on a 2-core machine including the build (261 s on a clean clone, 2026-12-24).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
# Tests run one per core; each world then uses one thread (the determinism test sets its own).
# The long validation runs (label `validation`) are scripts/validate.sh.
cd build
# Passive waiting: spinning OpenMP threads collapse when tests share the cores.
OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive ctest -j"$(nproc)" -LE validation --output-on-failure \
  --no-tests=error
