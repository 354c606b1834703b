#!/usr/bin/env bash
# Configures and builds Shizuku (Release) into build/.
set -euo pipefail
cd "$(dirname "$0")/.."
# The options are given, not taken from a build/ configured otherwise (a cached
# SHIZUKU_BUILD_TESTS=OFF or SHIZUKU_FUZZ=ON would leave the test command with nothing to run).
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSHIZUKU_BUILD_TESTS=ON -DSHIZUKU_BUILD_VIEWER=ON \
  -DSHIZUKU_FUZZ=OFF -DSHIZUKU_SANITIZE=OFF
cmake --build build -j"$(nproc)"
