#!/usr/bin/env bash
# CTest `long_tests_names`: every test that tests/long_tests.cmake gives a label or a COST to is
# in the suite. CTest ignores set_tests_properties on a name it does not know, so a renamed test
# would lose its `long` label (and run under ASan, or last under -j) without a word.
set -euo pipefail
list=${1:?usage: long_tests_names_test.sh tests/long_tests.cmake CTEST BUILD_DIR}
ctest=${2:?usage: long_tests_names_test.sh tests/long_tests.cmake CTEST BUILD_DIR}
build=${3:?usage: long_tests_names_test.sh tests/long_tests.cmake CTEST BUILD_DIR}
# The lists' entries: "  Suite.Name seconds" (a closing parenthesis may follow).
names=$(sed -n 's/^  \([A-Za-z0-9_]*\.[A-Za-z0-9_]*\) [0-9][0-9]*)\{0,1\}$/\1/p' "$list")
count=$(printf '%s\n' "$names" | grep -c . || true)
if [[ $count -lt 40 ]]; then
  echo "found only $count test names in $list: has its format changed?" >&2
  exit 1
fi
known=$(cd "$build" && "$ctest" -N | sed -n 's/^ *Test *#[0-9]*: //p')
missing=0
while IFS= read -r name; do
  if ! grep -qxF "$name" <<<"$known"; then
    echo "$list names $name, which is not in the suite (renamed or removed?)" >&2
    missing=$((missing + 1))
  fi
done <<<"$names"
if [[ $missing -gt 0 ]]; then
  exit 1
fi
echo "all $count tests named in $list are in the suite"
