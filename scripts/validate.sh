#!/usr/bin/env bash
# Installs, builds and runs the long validation tests (CTest label `validation`; with -j2, 88
# min at 684befb and 111 min at 6c9de30, whose kinetic sweeps take four placements a tilt, on
# the 2-core AMD EPYC hosts of 2026-12-24, about 2.3x that on a slower one,
# docs/calibration.md#validation): the
# kinetic contact-angle ensembles of pushed drops, the wetting-physics cases (angles at two resolutions, shapes
# against Young-Laplace, puddle height, for the cohesive and the relaxing liquid) and the
# incline cases (sliding onset against Furmidge, the kinetic model's advancing - receding
# against speed). Writes
# docs/validation.md: the table of measured against reference, and the plots (gnuplot) in
# docs/images/validation_*.png. Exit status 1 if any case is outside its tolerance.
# Extra arguments go to ctest (e.g. -R Sliding to run only those cases, -j2 to run two side by
# side, one OpenMP thread each); a subset (-R, -E, -I, -L or their long forms) writes its table
# to build/validation_subset.md, leaving docs/validation.md (the whole suite's) alone. With
# --merge (not passed to ctest), a subset's rows go into docs/validation.md instead: each
# replaces the row of the same group, case and quantity there (scripts/validation_merge.sh
# says how rows are matched), new ones are added, the others are kept, and the header says
# which run wrote which (for a case added or remeasured while
# the rest of the suite's results are unchanged, bit for bit).
set -euo pipefail
cd "$(dirname "$0")/.."
root="$PWD"
report="$root/docs/validation.md"
images="images"  # the plots, relative to the report
merge=0 subset=0 args=()
for a in "$@"; do
  case "$a" in
    --merge) merge=1; continue ;;
    -R* | -E* | -I* | -L* | --tests-regex* | --exclude-regex* | --tests-information* | \
      --label-regex* | --label-exclude*)
      subset=1 report="$root/build/validation_subset.md" images="../docs/images" ;;
  esac
  args+=("$a")
done
if [[ $merge -eq 1 ]]; then
  [[ $subset -eq 1 ]] || { echo "validate: --merge: only with a subset (-R, -E, -L, ...)" >&2; exit 2; }
  [[ -s "$root/docs/validation.md" ]] || { echo "validate: --merge: no docs/validation.md to merge into" >&2; exit 2; }
  report="$root/docs/validation.md" images="images"
fi
set -- "${args[@]}"
bash scripts/setup.sh
rows="$root/build/validation-rows.md"
data="$root/build/validation-data"
rm -rf "$data" "$rows" "$rows.incomplete" "$rows.sorted"
mkdir -p "$data"
# Tests run side by side (ctest -j N) get one OpenMP thread each: with a team of all cores in
# each of them, the threads outnumber the cores and every OpenMP barrier waits for a
# descheduled thread (150 particles, two threads, three other processes busy: 1.7 ms a step
# against 0.2 quiet). Results do not depend on the thread count.
threads=()
for a in "$@"; do
  [[ "$a" == -j* || "$a" == --parallel* ]] && threads=(OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive)
done
start=$(date +%s)
status=0
(cd build && env "${threads[@]}" SHIZUKU_VALIDATION_REPORT="$rows" SHIZUKU_VALIDATION_DATA="$data" \
  ctest -L validation --output-on-failure --no-tests=error -V "$@" | tee "$root/build/validation-ctest.log" |
  grep --line-buffered -E \
    "measured|offset|ensemble|critical tilt|  tilt|Passed|Failed|Timeout|SEGFAULT|aborted|Exception|Not Run|tests passed") ||
  status=$?
seconds=$(($(date +%s) - start))
# Tests that stopped before writing their rows (a time limit, a crash): their rows are missing
# from the table, which says so.
incomplete=$(grep -E '^[[:space:]]*[0-9]+ - .* \((Timeout|SEGFAULT|Subprocess aborted|Exception|Not Run|Child aborted|ILLEGAL|BUS|OTHER_FAULT|Failed to start)' \
  "$root/build/validation-ctest.log" | sed -E 's/^[[:space:]]*[0-9]+ - //' | paste -sd ';' - || true)
# And tests that stopped at a fatal assertion (ASSERT_*; the report writer lists them): the
# rows after it are missing too.
if [[ -s "$rows.incomplete" ]]; then
  incomplete+="${incomplete:+;}$(paste -sd ';' "$rows.incomplete")"
fi
# The tree that was measured: HEAD, and whether tracked files differed from it.
commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
if [[ -n "$(git status --porcelain --untracked-files=no -- src include tests data scenes CMakeLists.txt 2>/dev/null)" ]]; then
  commit+=" with uncommitted changes to the code or data"
fi
touch "$rows"

# Plots, where their data were written.
# The kinetic sweep or push-left ensemble of one liquid: plot_kinetic DATA OUT TITLE [STYLE].
# One data block per k_ca (titled from the data's "# k_ca K (WHAT):" lines, e.g. "(hysteresis
# 20 deg)"): sliding runs as filled symbols, joined in the data's order (a sweep, by tilt) or,
# with STYLE points (an ensemble, whose starts have no order), not joined and with negative
# values shown; pinned ones (speed ~0) open; and, dashed, the line through the drops without
# the term that the sweep's same-speed rows compare with (the data's "# free line A B VMIN
# VMAX"), over the speeds used.
plot_kinetic() {
  local f="$1" out="$2" title="$3" style="${4:-linespoints}" clauses="" i=0 k h t a b v0 v1
  local yrange="[0:*]" xlabel="downhill speed [mm/s]"
  [[ "$style" == points ]] && yrange="[*:*]" xlabel="speed while pushed [mm/s]"
  [[ -s "$f" ]] || return 0
  while read -r k h; do
    t=$(printf "k_{ca} = %.2f (%s)" "$k" "$h")
    clauses+="\"$f\" index $i using 2:(\$4 > 0 ? \$3 : 1/0) with $style pt 7 lc $((i + 1)) title \"$t\", "
    clauses+="\"$f\" index $i using 2:(\$4 > 0 ? 1/0 : \$3) with points pt 6 ps 1.5 lc $((i + 1)) notitle, "
    i=$((i + 1))
  done < <(sed -n 's/^# k_ca \([^ ]*\) (\([^)]*\)).*/\1 \2/p' "$f")
  if read -r a b v0 v1 < <(awk '/^# free line/ {print $4, $5, $6, $7}' "$f") && [[ -n "$v1" ]]; then
    clauses+="(x >= $v0 && x <= $v1 ? $a + ($b) * x : 1/0) with lines dt 2 lw 2 lc 1 "
    clauses+="title \"without the term: least-squares line (the same-speed reference)\", "
  fi
  { gnuplot <<GP
set terminal pngcairo size 800,560 font ",11"
set output "$root/docs/images/$out"
set title "$title"
set xlabel "$xlabel"; set ylabel "advancing - receding [deg]"
set key below; set grid; set yrange $yrange; set xrange [-5:*]; set samples 500
plot ${clauses%, }
GP
} || echo "validate: a plot failed (see above); the table is still written"
}
plot_kinetic "$data/kinetic_sweep.dat" validation_kinetic.png \
  "Sliding 2 mm drop, 90 deg, tilts 5-45 deg: advancing - receding (open: pinned)"
plot_kinetic "$data/kinetic_sweep_relaxing.dat" validation_kinetic_relaxing.png \
  "Relaxing liquid: sliding 2 mm drop, 120 deg, tilts 5-45 deg: advancing - receding (open: pinned)"
plot_kinetic "$data/kinetic_sweep_long_range.dat" validation_kinetic_long_range.png \
  "Long-range liquid: sliding 2 mm drop, 120 deg, tilts 5-45 deg: advancing - receding (open: pinned)"
plot_kinetic "$data/kinetic_ensemble.dat" validation_kinetic_ensemble.png \
  "Push-left, 1000 particles, 6 starts: advancing - receding while pushed (open: held)" points
plot_kinetic "$data/kinetic_ensemble_relaxing.dat" validation_kinetic_ensemble_relaxing.png \
  "Relaxing liquid, 110 deg, push-left, 1000 p, 6 starts: adv - rec while pushed (open: held)" points
plot_kinetic "$data/kinetic_ensemble_flat.dat" validation_kinetic_ensemble_flat.png \
  "The sweep's 2 mm drop, 90 deg, 500 p, pushed on a flat plate, 6 starts: adv - rec (open: held)" points
if [[ -s "$data/sliding_onset.dat" ]]; then
  crit=$(awk '/^# critical/ {print $3}' "$data/sliding_onset.dat")
  furm=$(awk '/^# critical/ {print $5}' "$data/sliding_onset.dat")
  { gnuplot <<GP
set terminal pngcairo size 800,500 font ",11"
set output "$root/docs/images/validation_sliding.png"
set title "Sliding onset: 2 mm drop, 90 deg, 20 deg hysteresis"
set xlabel "plate tilt [deg]"; set ylabel "downhill speed [mm/s]"
set key bottom right; set grid
set arrow from $crit, graph 0 to $crit, graph 1 nohead lw 2 lc rgb "black"
set label "measured onset (mean of the placements)" at $crit, graph 0.92 offset 0.5,0
set arrow from $furm, graph 0 to $furm, graph 1 nohead dt 2 lw 2 lc rgb "red"
set label "Furmidge, k = 1, asked angles" at $furm, graph 0.84 offset 0.5,0 tc rgb "red"
plot "$data/sliding_onset.dat" index 0 using 1:2 with linespoints pt 7 title "with hysteresis (placement 0)", \
     "" index 1 using 1:2 with points pt 5 ps 1.5 title "without hysteresis"
GP
} || echo "validate: a plot failed (see above); the table is still written"
fi

# Settled outlines against Young-Laplace: plot_shapes PREFIX "TARGETS" ROWS HEIGHT OUT TITLE
# A plot is drawn only when every one of its drops was run, so a subset run (-R) redraws the
# plots it has all the data for and leaves the others as they are.
plot_shapes() {
  local prefix=$1 targets=$2 rows=$3 height=$4 out=$5 title=$6 t r
  for t in $targets; do
    for r in 10 27 61; do
      [[ -s "$data/${prefix}profile_${t}_${r}.dat" ]] || return 0
    done
  done
  { gnuplot <<GP
set terminal pngcairo size 1200,$height font ",10"
set output "$root/docs/images/$out.png"
set multiplot layout $rows,3 title "$title: settled drops (top particle of each radial bin + s) against Young-Laplace"
set xlabel "r [mm]"; set ylabel "height [mm]"; set grid; set key top right font ",8"
do for [t in "$targets"] {
  do for [r in "10 27 61"] {
    f = sprintf("$data/${prefix}profile_%s_%s.dat", t, r)
    set title sprintf("target %s deg, R = %.1f mm", t, r / 10.0)
    set size ratio -1
    plot f index 0 using 1:2 with points pt 7 ps 0.5 title "particles", \
         f index 1 using 1:2 with lines lw 2 title "YL, target angle", \
         f index 2 using 1:2 with lines dt 2 lw 2 title "YL, same footprint"
  }
}
unset multiplot
GP
} || echo "validate: a plot failed (see above); the table is still written"
}
plot_shapes "" "45 75 100 125" 4 1300 validation_shapes "The cohesive liquid"
plot_shapes relaxing_ "110 125" 2 760 validation_shapes_relaxing "The relaxing liquid"
plot_shapes relaxing_ "45 75" 2 700 validation_shapes_relaxing_low \
  "The relaxing liquid below its beta table (colour)"
plot_shapes relaxing_ "150" 1 420 validation_shapes_relaxing_150 "The relaxing liquid at 150 deg"
plot_shapes long_range_ "100 130" 2 760 validation_shapes_long_range "The long-range liquid"

# The 2 mm drop on PTFE: both liquids at R/s 5.3 and 9.85 (a 2 x 2 grid), drawn when all four ran.
ptfe_plot() {
  local l r
  for l in cohesive relaxing; do
    for r in 53 985; do [[ -s "$data/ptfe_${l}_${r}_profile_110_20.dat" ]] || return 0; done
  done
  { gnuplot <<GP
set terminal pngcairo size 1000,800 font ",10"
set output "$root/docs/images/validation_ptfe.png"
set multiplot layout 2,2 title "A 2 mm drop on PTFE (110 deg): settled outline (top particle of each radial bin + s) against Young-Laplace"
set xlabel "r [mm]"; set ylabel "height [mm]"; set grid; set key top right font ",8"
do for [l in "cohesive relaxing"] {
  do for [r in "53 985"] {
    f = sprintf("$data/ptfe_%s_%s_profile_110_20.dat", l, r)
    set title sprintf("%s liquid, R/s %s", l, r eq "53" ? "5.3" : "9.85")
    set size ratio -1
    plot [0:3.5] [0:3] f index 0 using 1:2 with points pt 7 ps 0.6 title "particles", \
         f index 1 using 1:2 with lines lw 2 title "YL, 110 deg", \
         f index 2 using 1:2 with lines dt 2 lw 2 title "YL, same footprint"
  }
}
unset multiplot
GP
} || echo "validate: a plot failed (see above); the table is still written"
}
ptfe_plot

# The runs that made the report, one line each, newest first: this run, then (--merge)
# the report's list.
measured=$(grep -c '^| ' "$rows" || true)
shown=""  # the arguments as a shell would take them: quoted where they hold a | or a space
for a in "${args[@]}"; do
  [[ "$a" =~ ^[A-Za-z0-9_./=-]*$ ]] && shown+=" $a" || shown+=" '$a'"
done
[[ $merge -eq 1 ]] && shown=" --merge${shown}"
runs="- \`bash scripts/validate.sh${shown}\` on $(date -u +%Y-%m-%d) ($(nproc) cores, ${seconds} s, commit ${commit}): ${measured} rows"
# --merge: the report's rows that this run did not remeasure, then this run's.
if [[ $merge -eq 1 ]]; then
  runs+=$'\n'"$(awk '/^## Summary/ {exit} /^- `bash scripts\/validate\.sh/ {print}' "$report")"
  bash scripts/validation_merge.sh "$report" "$rows" >"$rows.kept"
  mv "$rows.kept" "$rows"
fi
# Every onset case in one plot: only from a whole run or a merge, whose rows are by now the
# whole table's (a subset's rows alone would redraw it with the cases it ran;
# scripts/plot_onsets.sh redraws it from any table).
if [[ "$report" == "$root/docs/validation.md" ]]; then
  bash scripts/plot_onsets.sh "$rows" "$root/docs/images/validation_onsets.png" ||
    echo "validate: a plot failed (see above); the table is still written"
fi
pass=$(grep -c '| pass |' "$rows" || true)
total=$(grep -c '^| ' "$rows" || true)
# Rows grouped as the cases are listed in calibration.md, whatever order the tests finished in.
bash scripts/validation_sort.sh "$rows" >"$rows.sorted"
tmp="$report.tmp"
{
  echo "# Validation: measured against reference"
  echo
  echo "The runs that made this table, newest first (a \`--merge\` run's rows replace those of the"
  echo "same case from the runs below it):"
  echo
  echo "$runs"
  echo
  echo "What each case is, how it is measured and what the results mean:"
  echo "[calibration.md](calibration.md#validation). Angles: absolute error; lengths: relative error."
  echo
  echo "## Summary"
  echo
  echo "$pass of $total rows pass. By group and liquid, the row with the largest error over its"
  echo "tolerance (for one-sided rows, \"at least\", the one with the least margin):"
  echo
  bash scripts/validation_summary.sh "$rows.sorted"
  echo
  echo "## All rows"
  echo
  echo "| group | case | quantity | measured | reference | error | tolerance | result |"
  echo "|---|---|---|---|---|---|---|---|"
  cat "$rows.sorted"
  echo
  echo "$pass of $total rows pass."
  [[ -n "$incomplete" ]] && { echo; echo "**Incomplete:** these tests stopped before writing all their rows: ${incomplete//;/, }."; }
  for img in validation_shapes validation_shapes_relaxing validation_shapes_relaxing_low \
    validation_shapes_relaxing_150 validation_shapes_long_range validation_ptfe validation_sliding validation_onsets validation_kinetic validation_kinetic_relaxing \
    validation_kinetic_ensemble validation_kinetic_ensemble_relaxing validation_kinetic_ensemble_flat; do
    [[ -s "docs/images/$img.png" ]] && { echo; echo "![$img]($images/$img.png)"; }
  done
} > "$tmp"
mv "$tmp" "$report"
echo "validate: wrote $report ($pass of $total rows pass, ${seconds} s)"
exit $((status != 0))  # 1: a case outside its tolerance, or a test that did not finish
