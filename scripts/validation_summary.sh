#!/usr/bin/env bash
# The summary at the top of docs/validation.md: for each group of rows and each liquid, how many
# rows pass, and the row furthest outside (or least inside) its tolerance, with its error.
# Reads validation rows (markdown table lines: | group | case | quantity | measured |
# reference | error | tolerance | result |) from the files given or stdin, header lines
# and other tables (a whole docs/validation.md, summary included, may be given) ignored;
# writes a markdown table. "Furthest": the largest |error| / tolerance; for one-sided
# rows ("at least"), the largest shortfall below the reference, over the reference (the least
# margin, where all pass).
# Usage: bash scripts/validation_summary.sh build/validation-rows.md
set -euo pipefail
awk -F' [|] ' '
  function num(x) { gsub(/[^-+0-9.eE]/, "", x); return x + 0 }
  function liquid(c) { return c ~ /relaxing/ ? "relaxing" : c ~ /long-range/ ? "long-range" : "cohesive" }
  function scale(x) { if (x < 0) x = -x; return x > 1e-12 ? x : 1e-12 }  # no division by 0
  NF == 8 && $1 ~ /^\| [a-z]/ && $1 != "| group" {  # 8 columns: not the summary itself
    g = substr($1, 3); l = liquid($2); k = g SUBSEP l
    if (!(k in rows)) order[++n] = k
    rows[k]++
    if ($8 ~ /^pass/) pass[k]++
    err = num($6)
    if ($7 == "at least") r = -err / scale(num($5))
    else { r = err / scale(num($7)); if (r < 0) r = -r }
    if (!(k in worst) || r > worst[k]) { worst[k] = r; name[k] = $2 ", " $3; e[k] = $6; t[k] = $7 }
  }
  END {
    print "| group | liquid | pass | that row | error | tolerance |"
    print "|---|---|---|---|---|---|"
    for (i = 1; i <= n; ++i) {
      k = order[i]; split(k, gl, SUBSEP)
      printf "| %s | %s | %d of %d | %s | %s | %s |\n", gl[1], gl[2], pass[k], rows[k], name[k], e[k], t[k]
    }
  }' "$@"
