#!/usr/bin/env bash
# Plots every sliding-onset case of a validation table: the measured critical tilt against
# Furmidge's with k = 1 and the asked angles, with the 5 deg tolerance band.
# Usage: bash scripts/plot_onsets.sh TABLE.md OUT.png   (TABLE: docs/validation.md, or the
# rows scripts/validate.sh collects). A point above the diagonal has its label on its left, one
# on or below it on its right, so labels lie off the band where the points crowd; of two
# points side by side, the left one's label goes left and the right one's right.
# Called by validate.sh; runs alone on an assembled table. With PLOT_ONSETS_POINTS=FILE it also
# writes the plotted points there, one a line: Furmidge's tilt, the measured tilt, pass (1/0),
# "label", label on the left (1/0), sd over placements, the label's height
# (tests/plot_onsets_test.sh).
set -euo pipefail
if [[ $# -ne 2 ]]; then
  echo "usage: bash scripts/plot_onsets.sh TABLE.md OUT.png" >&2
  exit 2
fi
table=$1 out=$2
if [[ ! -r "$table" ]]; then
  echo "plot_onsets: $table: cannot read the table" >&2
  exit 2
fi
points=$(mktemp)
trap 'rm -f "$points"' EXIT
# | sliding onset | NAME | critical tilt | MEASURED | REFERENCE | ERROR | TOL | RESULT |
awk -F'|' '$2 ~ /sliding onset/ && $4 ~ /critical tilt/ {
  name = $3; gsub(/^ +| +$/, "", name); gsub(/"/, "", name)
  # an ensemble row ("..., mean of 4, sd 1.2 deg"): the sd as an error bar, not in the label
  sd = 0
  if (match(name, /, mean of [0-9]+, sd [0-9.]+ deg/)) {
    tail = substr(name, RSTART, RLENGTH); sub(/.* sd /, "", tail); sd = tail + 0
    name = substr(name, 1, RSTART - 1) substr(name, RSTART + RLENGTH)
  }
  sub(/^R /, "", name); gsub(/ deg/, "", name)
  pass = ($9 ~ /pass/) ? 1 : 0
  n++; x[n] = $6 + 0; y[n] = $5 + 0; p[n] = pass; l[n] = name; e[n] = sd
}
END {
  # side: 1 left, 0 right; a label that would run into a point beside it (within 1 deg in
  # height, 6 deg across) goes to the side away from that point
  for (i = 1; i <= n; i++) {
    side[i] = y[i] > x[i]
    for (j = 1; j <= n; j++)
      if (j != i && (y[j] - y[i]) ^ 2 < 1 && (x[j] - x[i]) ^ 2 < 36) side[i] = x[j] > x[i]
    # a left label that would run past the left axis (about 0.4 deg a character) goes right
    if (side[i] && x[i] - 0.4 * length(l[i]) < 5) side[i] = 0
    ly[i] = y[i]
  }
  # two labels on one side within 1 deg in height (and 6 across) would overprint: the upper
  # one moves up and the lower one down, to 1.2 deg apart
  for (i = 1; i <= n; i++)
    for (j = i + 1; j <= n; j++)
      if (side[i] == side[j] && (ly[j] - ly[i]) ^ 2 < 1 && (x[j] - x[i]) ^ 2 < 36) {
        up = ly[i] >= ly[j] ? i : j; down = up == i ? j : i; mid = 0.5 * (ly[i] + ly[j])
        ly[up] = mid + 0.6; ly[down] = mid - 0.6
      }
  for (i = 1; i <= n; i++)
    printf "%s %s %d \"%s\" %d %s %s\n", x[i], y[i], p[i], l[i], side[i], e[i], ly[i]
}' "$table" > "$points"
if [[ -n "${PLOT_ONSETS_POINTS:-}" ]]; then cp "$points" "$PLOT_ONSETS_POINTS"; fi
if [[ ! -s "$points" ]]; then
  echo "plot_onsets: $table has no sliding-onset critical-tilt rows; nothing plotted" >&2
  exit 0
fi
gnuplot <<GP
set terminal pngcairo size 900,640 font ",11"
set output "$out"
set title "Sliding onset: measured critical tilt against Furmidge (k = 1, asked angles)"
set xlabel "Furmidge's critical tilt [deg]"; set ylabel "measured critical tilt [deg]"
set grid; set key top left
set xrange [5:40]; set yrange [5:40]; set size ratio -1
plot x + 5 with lines dt 2 lc rgb "gray50" title "tolerance, 5 deg", \
     x - 5 with lines dt 2 lc rgb "gray50" notitle, \
     x with lines lc rgb "black" title "measured = Furmidge", \
     "$points" using 1:(\$3 > 0.5 ? \$2 : 1/0):6 with yerrorbars pt 7 ps 1.5 lc rgb "#1f77b4" title "pass (bar: sd over placements)", \
     "" using 1:(\$3 > 0.5 ? 1/0 : \$2):6 with yerrorbars pt 5 ps 1.5 lc rgb "#d62728" title "fail", \
     "" using 1:(\$5 > 0.5 ? 1/0 : \$7):4 with labels left offset 1,0 font ",9" notitle, \
     "" using 1:(\$5 > 0.5 ? \$7 : 1/0):4 with labels right offset -1,0 font ",9" notitle
GP
echo "plot_onsets: wrote $out ($(wc -l < "$points") cases)"
