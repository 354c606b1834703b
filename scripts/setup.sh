#!/usr/bin/env bash
# Installs what is missing (Debian packages) and builds Shizuku into build/. Shared by
# main.sh, test.sh and validate.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh
