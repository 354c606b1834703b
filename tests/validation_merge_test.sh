#!/usr/bin/env bash
# CTest `validation_merge`: scripts/validation_merge.sh, the row matching of validate.sh
# --merge. A rerun's row replaces the report's row of the same case even where the case name
# carries what was measured (after ": ", or a same-speed row's speed and line), a scatter
# (", sd N deg") or, in a shape row's quantity, the measured angle (" at N deg"); rows of
# other cases are kept in the report's order, and new cases are added at the end.
set -euo pipefail
merge=${1:?usage: validation_merge_test.sh scripts/validation_merge.sh}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cat >"$dir/report.md" <<'REPORT'
# Validation: measured against reference

| group | liquid | pass | that row | error | tolerance |
|---|---|---|---|---|---|
| shape | cohesive | 1 of 1 | summary rows are not table rows | +1 % | 10 % |

## All rows

| group | case | quantity | measured | reference | error | tolerance | result |
|---|---|---|---|---|---|---|---|
| resolution | target 75 deg, R/s 6.6 (1204 p), mean of 8, sd 2.7 deg | angle | 74 | 75 | -1.00° | 5° | pass |
| shape | Bo 0.13, target 45 deg (4003 p) | height at 33 deg | 1 | 1 | +78.73 % | 10 % | **fail** |
| puddle | long-range, Bo 5.01, target 100 deg (4003 p): dropped 84.3 deg, gently 100.7 deg | angle difference | -16 | 0 | -16.4° | 5° | **fail** |
| young-laplace | Bo 0.13, target 45 deg (4003 p) | height | 1 | 1 | +43.23 % | 10 % | **fail** |
| kinetic sweep | R 2.0 mm, 90 deg | adv - rec | 6 | 5 | +1.00° | at least | pass |
| kinetic sweep, same speed | R 2.0 mm, 90 deg, k_ca 0.25 (20 deg), tilt 30 deg, 17.3 mm/s, mean of 1 of 4, against the line through 36 drops without (17-245 mm/s) | adv - rec, with - without | 36 | 5 | +31.46° | at least | pass |
| kinetic sweep, same speed | R 2.0 mm, 90 deg, k_ca 0.25 (20 deg), tilt 35 deg, 33.8 mm/s, mean of 3 of 4, against the line through 36 drops without (17-245 mm/s) | adv - rec, with - without | 41 | 5 | +36.85° | at least | pass |

9 of 9 rows pass.
REPORT
cat >"$dir/rows.md" <<'ROWS'
| shape | Bo 0.13, target 45 deg (4003 p) | height at 36 deg | 1 | 1 | +73.88 % | 10 % | **fail** |
| resolution | target 75 deg, R/s 6.6 (1204 p), mean of 8, sd 1.9 deg | angle | 75 | 75 | +0.10° | 5° | pass |
| puddle | long-range, Bo 5.01, target 100 deg (4003 p): dropped 77.4 deg, gently 107.7 deg | angle difference | -30 | 0 | -30.3° | 5° | **fail** |
| spherical-cap | Bo 0.13, target 45 deg (4003 p) | height | 1 | 1 | +44.08 % | 10 % | **fail** |
| kinetic sweep, same speed | R 2.0 mm, 90 deg, k_ca 0.25 (20 deg), tilt 30 deg, 18.0 mm/s, mean of 2 of 4, against the line through 35 drops without (16-240 mm/s) | adv - rec, with - without | 30 | 5 | +25.00° | at least | pass |
ROWS
out=$(bash "$merge" "$dir/report.md" "$dir/rows.md" | cut -d'|' -f2-4,7 | sed 's/ *$//')
expected=' young-laplace | Bo 0.13, target 45 deg (4003 p) | height | +43.23 %
 kinetic sweep | R 2.0 mm, 90 deg | adv - rec | +1.00°
 kinetic sweep, same speed | R 2.0 mm, 90 deg, k_ca 0.25 (20 deg), tilt 35 deg, 33.8 mm/s, mean of 3 of 4, against the line through 36 drops without (17-245 mm/s) | adv - rec, with - without | +36.85°
 shape | Bo 0.13, target 45 deg (4003 p) | height at 36 deg | +73.88 %
 resolution | target 75 deg, R/s 6.6 (1204 p), mean of 8, sd 1.9 deg | angle | +0.10°
 puddle | long-range, Bo 5.01, target 100 deg (4003 p): dropped 77.4 deg, gently 107.7 deg | angle difference | -30.3°
 spherical-cap | Bo 0.13, target 45 deg (4003 p) | height | +44.08 %
 kinetic sweep, same speed | R 2.0 mm, 90 deg, k_ca 0.25 (20 deg), tilt 30 deg, 18.0 mm/s, mean of 2 of 4, against the line through 35 drops without (16-240 mm/s) | adv - rec, with - without | +25.00°'
if [[ "$out" != "$expected" ]]; then
  echo "FAIL: merged rows:" >&2
  diff <(echo "$expected") <(echo "$out") >&2 || true
  exit 1
fi
# A file it cannot read is an error, with its name.
if msg=$(bash "$merge" "$dir/report.md" "$dir/missing.md" 2>&1); then
  echo "FAIL: a missing rows file was accepted" >&2
  exit 1
fi
[[ "$msg" == *"missing.md: cannot read it"* ]] || { echo "FAIL: message: $msg" >&2; exit 1; }
echo "validation_merge: ok"
