#!/usr/bin/env bash
# Regenerates the pictures in docs/images/ from real runs (docs/exports.md):
#   kinetic_comparison.png  the paper's comparison figure: the same 250-particle drop pushed to
#                           the left (scenes/push_left*.json), Abe et al. without (k_ca = 0, top)
#                           and with the kinetic contact angle (k_ca = 0.04, bottom), rendered
#                           with POV-Ray at t = 0.2 s (push starts), 0.35 s and 0.5 s; the red
#                           particles receive the interfacial tension (and the kinetic force).
#   push_left_angles.png    advancing / receding / static angle of the kinetic run (gnuplot).
#   push_left_shape.png     its height and footprint radius.
#   kinetic_comparison_2mm.png  the same comparison on a drop large enough to show the term's
#                           split (scenes/flat_push.json: 2 mm, 90 deg, 500 particles, pushed
#                           left at 6 m/s^2; hysteresis_deg 0, top, and 20, bottom: k_ca 0.25),
#                           at t = 0.2, 0.3 and 0.4 s.
# Two runs of one to ten minutes each (idle or busy 2-core machine), two of a few seconds, and
# twelve renders of about 10 s CPU each; WORK=dir keeps the runs elsewhere, REUSE_RUNS=1 reuses
# finished ones.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=./build/shizuku
[ -x "$bin" ] || bash scripts/setup.sh  # a fresh clone: install and build first
work=${WORK:-build/figures}
size=(--width 400 --height 300)
mkdir -p "$work" docs/images
# run SCENE OUT ARGS...: a run with POV-Ray frames (REUSE_RUNS=1 keeps a finished one).
run() {
  local scene="$1" out="$2"
  shift 2
  [ "${REUSE_RUNS:-0}" = 1 ] && grep -q '"status": "completed"' "$out/summary.json" 2>/dev/null &&
    return 0
  $bin run "$scene" --out "$out" --set output.pov=true --set output.vtk=false "$@"
}
# stack OUT.png "FRAME FRAME FRAME" RUN_TOP LABEL_TOP RUN_BOTTOM LABEL_BOTTOM: three frames of
# each run rendered with the IFT particles red, captioned, top row above bottom row.
# Frame k is at t = k * output.every = k * 0.01 s.
stack() {
  local out="$1" frames="$2" panels=() run label frame t png
  shift 2
  while [ $# -gt 0 ]; do
    run="$1" label="$2"
    shift 2
    for frame in $frames; do
      t=$(printf '%d.%02d' $((frame / 100)) $((frame % 100)))
      png="$run/figure_$frame.png"
      $bin render "$run" --frame "$frame" --out "$png" "${size[@]}" --ift \
        --label "$label, t = $t s" --quiet
      panels+=(-i "$png")
    done
  done
  ffmpeg -nostdin -y -v error "${panels[@]}" -filter_complex \
    "[0][1][2]hstack=inputs=3[top];[3][4][5]hstack=inputs=3[bottom];[top][bottom]vstack=inputs=2" \
    -frames:v 1 -update 1 "$out"
}

for scene in push_left_no_kinetic push_left; do
  run "scenes/$scene.json" "$work/$scene" --set drops.0.particles=250
done
stack docs/images/kinetic_comparison.png "20 35 50" \
  "$work/push_left_no_kinetic" "Abe, k_ca = 0" "$work/push_left" "Abe with kinetic, k_ca = 0.04"
$bin plot "$work/push_left" --out "$work/plots" --width 800 --height 450 \
  --title "push-left, 250 particles, k_ca = 0.04" --quiet
cp "$work/plots/angles.png" docs/images/push_left_angles.png
cp "$work/plots/shape.png" docs/images/push_left_shape.png

# The 2 mm drop: without the term (hysteresis 0) and with it (the scene's 20 deg: k_ca 0.25).
for h in 0 20; do
  run scenes/flat_push.json "$work/flat_push_h$h" --set solids.0.wetting.hysteresis_deg=$h --quiet
done
stack docs/images/kinetic_comparison_2mm.png "20 30 40" \
  "$work/flat_push_h0" "2 mm, k_ca = 0" "$work/flat_push_h20" "2 mm, k_ca = 0.25"
echo "wrote docs/images/kinetic_comparison.png, kinetic_comparison_2mm.png, push_left_angles.png,"
echo "  push_left_shape.png"
