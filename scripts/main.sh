#!/usr/bin/env bash
# The main job: install, build, and run the paper's experiment — a 150-particle drop pushed to
# the left, with and without the kinetic contact-angle model — and print the angles of both.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
for scene in push_left push_left_no_kinetic; do
  ./build/shizuku run "scenes/$scene.json" --out "out/$scene"
done
python3 - <<'PY'
import csv, json
print("\npush-left experiment (150 particles, pushed left at 6 m/s^2 from t = 0.2 s):")
print(f"{'scene':24} {'advancing':>10} {'receding':>9} {'adv-rec':>8}   (mean over frames while the drop moves)")
for scene in ["push_left", "push_left_no_kinetic"]:
    rows = [r for r in csv.DictReader(open(f"out/{scene}/metrics.csv"))
            if float(r["time"]) > 0.22 and float(r["velocity_x"]) < -2e-3]
    if not rows:
        print(f"{scene:24} the drop did not move"); continue
    a = sum(float(r["advancing_angle"]) for r in rows) / len(rows)
    b = sum(float(r["receding_angle"]) for r in rows) / len(rows)
    print(f"{scene:24} {a:10.1f} {b:9.1f} {a - b:8.1f}   ({len(rows)} frames)")
print("A 150-particle drop is a few particles across: single runs scatter by +-10-25 deg, and")
print("at 6 m/s^2 carrying its push at the contact line needs only ~3 deg more advancing than")
print("receding (Furmidge: it grows as the radius squared), so one pair of runs is not evidence")
print("either way. bash scripts/validate.sh measures the term on ensembles: +22 deg on a 2 mm")
print("drop pushed the same way, within the scatter on a 1.24 mm one (docs/models.md, kinetic")
print("contact angle). To see it in one run: ./build/shizuku run scenes/flat_push.json (2 mm).")
print("results: out/push_left/ and out/push_left_no_kinetic/ (summary.json, metrics.csv, frames/)")
PY
