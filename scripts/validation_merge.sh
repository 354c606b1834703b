#!/usr/bin/env bash
# The rows of a `validate.sh --merge`: those of REPORT's "All rows" table that ROWS does not
# measure again, in the report's order, then ROWS. Usage:
#   bash scripts/validation_merge.sh docs/validation.md build/validation-rows.md
# A row is the same case's by its group, quantity and case name, less what some names add
# after a ": " (what the run measured: a puddle's two deposits, a sweep point's speeds) or from
# a ", N mm/s, " on (a same-speed sweep row's speed and the drops it was compared with), their
# ", sd N deg" (an onset's or a mean's scatter) and a shape row's " at N deg" (the measured
# angle its reference drop has).
set -euo pipefail
if [[ $# -ne 2 ]]; then
  echo "usage: bash scripts/validation_merge.sh REPORT.md ROWS.md" >&2
  exit 2
fi
report=$1 rows=$2
for f in "$report" "$rows"; do
  [[ -r "$f" ]] || { echo "validation_merge: $f: cannot read it" >&2; exit 2; }
done
awk -F' [|] ' 'function key(g, c, q) {
    sub(/: .*/, "", c); sub(/, [0-9.]+ mm\/s, .*/, "", c); gsub(/, sd [0-9.]+ deg/, "", c)
    sub(/ at [0-9.]+ deg$/, "", q)
    return g FS c FS q
  }
  FNR == NR { if ($0 ~ /^\| /) seen[key($1, $2, $3)] = 1; next }
  /^## All rows/ { table = 1; next }
  table && /^$/ && started { exit }
  table && /^\| / && $1 != "| group" && $0 !~ /^\|---/ { started = 1; if (!(key($1, $2, $3) in seen)) print }' \
  "$rows" "$report"
cat "$rows"
