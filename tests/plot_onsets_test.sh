#!/usr/bin/env bash
# CTest `plot_onsets`: scripts/plot_onsets.sh on a fixed table. It plots the sliding-onset
# critical-tilt rows only (Furmidge's tilt across, the measured one up), takes an ensemble row's
# sd as its error bar and out of its label, puts a label left of a point above the diagonal and
# right of one below it, except beside a neighbour, where it goes to the side away from it (the
# PTFE point below, left of the relaxing one), says when a table has no such rows, and refuses a
# table it cannot read.
set -euo pipefail
plot=${1:?usage: plot_onsets_test.sh scripts/plot_onsets.sh}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() {
  echo "plot_onsets_test: $*" >&2
  exit 1
}
cat >"$dir/table.md" <<'TABLE'
| group | case | quantity | measured | reference | error | tolerance | result |
|---|---|---|---|---|---|---|---|
| sliding onset | R 2.0 mm, 90 ± 20.0 deg, mean of 4, sd 1.3 deg | critical tilt | 26.5 | 25 | +1.50° | 5° | pass |
| sliding onset | R 2.0 mm, 90 ± 20.0 deg, mean of 4, sd 1.3 deg | Furmidge k | 0.9 | 1 | -0.10 | 0.6 | pass |
| sliding onset | R 2.0 mm, ptfe 110 ± 13.0 deg, 624 p | critical tilt | 20 | 26 | -6.00° | 5° | **fail** |
| sliding onset | R 2.0 mm, relaxing, 120 ± 10.0 deg | critical tilt | 20.5 | 27 | -6.50° | 5° | **fail** |
| young-laplace | Bo 0.13, target 45 deg (4003 p) | height | 1 | 1 | +43.23 % | 10 % | **fail** |
TABLE
PLOT_ONSETS_POINTS="$dir/points" bash "$plot" "$dir/table.md" "$dir/onsets.png" >"$dir/out" 2>&1 ||
  fail "exit $? on a good table: $(cat "$dir/out")"
grep -q "wrote $dir/onsets.png (3 cases)" "$dir/out" || fail "no 'wrote ... (3 cases)': $(cat "$dir/out")"
[[ -s "$dir/onsets.png" ]] || fail "no picture"
[[ "$(head -c 4 "$dir/onsets.png" | tail -c 3)" == PNG ]] || fail "onsets.png is not a PNG"
expected=$(
  cat <<'POINTS'
25 26.5 1 "2.0 mm, 90 ± 20.0" 1 1.3 26.5
26 20 0 "2.0 mm, ptfe 110 ± 13.0, 624 p" 1 0 20
27 20.5 0 "2.0 mm, relaxing, 120 ± 10.0" 0 0 20.5
POINTS
)
[[ "$(cat "$dir/points")" == "$expected" ]] ||
  fail "points differ:"$'\n'"$(diff <(echo "$expected") "$dir/points" || true)"
# No critical-tilt rows: nothing to plot, not an error, and no picture.
grep -v "critical tilt" "$dir/table.md" >"$dir/none.md"
bash "$plot" "$dir/none.md" "$dir/none.png" >"$dir/out" 2>&1 || fail "exit $? on a table without onsets"
grep -q "nothing plotted" "$dir/out" || fail "no 'nothing plotted': $(cat "$dir/out")"
[[ ! -e "$dir/none.png" ]] || fail "a picture of nothing"
# A table it cannot read: exit 2, with the file named.
rc=0
bash "$plot" "$dir/missing.md" "$dir/x.png" >"$dir/out" 2>&1 || rc=$?
[[ $rc -eq 2 ]] || fail "exit $rc on a missing table (want 2)"
grep -q "missing.md: cannot read the table" "$dir/out" || fail "unclear error: $(cat "$dir/out")"
echo "plot_onsets_test: ok"
