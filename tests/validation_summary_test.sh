#!/usr/bin/env bash
# CTest `validation_summary`: scripts/validation_summary.sh on eight rows. It counts the passing
# rows of each group and liquid, names the row with the largest error over its tolerance, and
# for one-sided rows ("at least") the one furthest short of its reference.
set -euo pipefail
summary=${1:?usage: validation_summary_test.sh scripts/validation_summary.sh}
rows=$(mktemp)
trap 'rm -f "$rows"' EXIT
cat >"$rows" <<'ROWS'
| group | case | quantity | measured | reference | error | tolerance | result |
| young-laplace | Bo 0.13, target 45 deg | height | 1.2 | 1 | +20.00 % | 10 % | **fail** |
| young-laplace | Bo 0.13, target 45 deg | angle | 40 | 45 | -5.00° | 5° | pass |
| young-laplace | relaxing (gentle), Bo 0.13, target 45 deg | height | 1.03 | 1 | +3.00 % | 10 % | pass |
| young-laplace | relaxing (gentle), Bo 0.13, target 45 deg | footprint | 0.93 | 1 | -7.00 % | 10 % | pass |
| kinetic ensemble | push-left, k_ca 0.15 vs 0 | adv - rec | 2 | 5 | -3.00° | at least | **fail** |
| kinetic ensemble | push-left, k_ca 0.15 vs 0 | change | -1 | 5 | -6.00° | at least | **fail** |
| liquid | free hemisphere | aspect | 0.5 | 0 | -0.50 | at least | **fail** |
| young-laplace | long-range, Bo 0.13, target 100 deg | height | 1.04 | 1 | +4.00 % | 10 % | pass |
ROWS
out=$(bash "$summary" "$rows")
echo "$out"
expect() {
  grep -qF -- "$1" <<<"$out" || { echo "FAIL: no line with: $1" >&2; exit 1; }
}
expect "| young-laplace | cohesive | 1 of 2 | Bo 0.13, target 45 deg, height | +20.00 % | 10 % |"
expect "| young-laplace | relaxing | 2 of 2 | relaxing (gentle), Bo 0.13, target 45 deg, footprint | -7.00 % | 10 % |"
expect "| kinetic ensemble | cohesive | 0 of 2 | push-left, k_ca 0.15 vs 0, change | -6.00° | at least |"
expect "| liquid | cohesive | 0 of 1 | free hemisphere, aspect | -0.50 | at least |"  # reference 0
expect "| young-laplace | long-range | 1 of 1 | long-range, Bo 0.13, target 100 deg, height | +4.00 % | 10 % |"
[[ $(wc -l <<<"$out") -eq 7 ]] || { echo "FAIL: expected a header, a rule and 5 groups" >&2; exit 1; }
# A whole report (its summary table above its rows) gives the same summary: the summary's own
# lines are not rows.
again=$(cat <(echo "$out") "$rows" | bash "$summary")
[[ "$again" == "$out" ]] || { echo "FAIL: the summary read its own table as rows:" >&2; echo "$again" >&2; exit 1; }
echo "validation_summary: ok"
