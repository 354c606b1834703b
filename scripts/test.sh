#!/usr/bin/env bash
# Installs, builds and runs the whole test suite (CTest). About 5 minutes on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
mkdir -p build
bash scripts/build.sh
# Tests run two at a time; each world then uses one thread (the determinism test sets its own).
cd build
OMP_NUM_THREADS=1 ctest -j"$(nproc)" --output-on-failure
