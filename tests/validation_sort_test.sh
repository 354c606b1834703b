#!/usr/bin/env bash
# CTest `validation_sort`: scripts/validation_sort.sh on rows in the order tests may finish in
# (ctest -j). It lists them as docs/validation.md does: by group; a drop's Young-Laplace, shape
# and puddle rows together, by liquid, target angle and Bond number; the cohesive liquid's
# sliding onsets and kinetic rows before the relaxing liquid's; otherwise in the order written.
set -euo pipefail
sort_rows=${1:?usage: validation_sort_test.sh scripts/validation_sort.sh}
rows=$(mktemp)
trap 'rm -f "$rows"' EXIT
cat >"$rows" <<'ROWS'
| kinetic ensemble | push-left, relaxing 110 deg | adv - rec | 1 | 5 | -4.00° | at least | **fail** |
| sliding onset | R 2.0 mm, relaxing, ptfe 110 ± 13.0 deg | critical tilt | 26 | 27 | -1.00° | 5° | pass |
| puddle | relaxing (gentle), Bo 5.01, target 45 deg | height | 1 | 1 | +0.00 % | 15 % | pass |
| young-laplace | Bo 5.01, target 45 deg | height | 1 | 1 | +0.00 % | 10 % | pass |
| young-laplace | Bo 0.13, target 75 deg | height | 1 | 1 | +0.00 % | 10 % | pass |
| young-laplace | long-range, Bo 0.13, target 100 deg | height | 1 | 1 | +0.00 % | 10 % | pass |
| kinetic sweep, same speed | relaxing, R 2.0 mm, 120 deg | adv - rec | 6 | 5 | +1.00° | at least | pass |
| kinetic sweep | R 2.0 mm, 90 deg | adv - rec | 6 | 5 | +1.00° | at least | pass |
| sliding onset | R 2.0 mm, 90 ± 10.0 deg | critical tilt | 23 | 24 | -1.00° | 5° | pass |
| kinetic ensemble | push-left, 1000 p | adv - rec | 1 | 5 | -4.00° | at least | **fail** |
| shape | Bo 0.13, target 45 deg | height at 25 deg | 1 | 1 | +0.00 % | 10 % | pass |
| resolution | target 75 deg, R/s 6.6 | angle | 75 | 75 | +0.00° | 5° | pass |
ROWS
out=$(bash "$sort_rows" "$rows" | cut -d'|' -f2,3 | sed 's/ *$//')
expected=' resolution | target 75 deg, R/s 6.6
 shape | Bo 0.13, target 45 deg
 young-laplace | Bo 5.01, target 45 deg
 young-laplace | Bo 0.13, target 75 deg
 puddle | relaxing (gentle), Bo 5.01, target 45 deg
 young-laplace | long-range, Bo 0.13, target 100 deg
 sliding onset | R 2.0 mm, 90 ± 10.0 deg
 sliding onset | R 2.0 mm, relaxing, ptfe 110 ± 13.0 deg
 kinetic sweep | R 2.0 mm, 90 deg
 kinetic sweep, same speed | relaxing, R 2.0 mm, 120 deg
 kinetic ensemble | push-left, 1000 p
 kinetic ensemble | push-left, relaxing 110 deg'
if [[ "$out" != "$expected" ]]; then
  echo "FAIL: rows in the wrong order:" >&2
  diff <(echo "$expected") <(echo "$out") >&2 || true
  exit 1
fi
[[ $(bash "$sort_rows" "$rows" | wc -l) -eq 12 ]] || { echo "FAIL: rows lost" >&2; exit 1; }
echo "validation_sort: ok"
