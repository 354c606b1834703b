#!/usr/bin/env bash
# Installs, builds and runs the long validation tests (CTest label `validation`): the
# kinetic contact-angle hysteresis ensemble (12 runs of a 1000-particle drop, ~8 min on 2 cores).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cd build
ctest -L validation --output-on-failure -V | grep -E "offset|ensemble|Passed|Failed|tests passed"
