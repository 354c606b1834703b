// Long validation (not in CI; `bash scripts/validate.sh`; 647 s and 833 s on 2 threads beside
// another test in the whole suite of 2026-12-18):
// the paper's claim that the kinetic contact-angle term makes the advancing angle of a pushed
// drop exceed its receding one, tested on an ensemble.
//
// Why an ensemble: the push-left runs are chaotic. A deposited drop is frozen by static
// friction into an asymmetric shape, and two runs that differ only in the order of float sums
// (or in a start offset of a fraction of a spacing) differ by tens of degrees; a two-run
// comparison passed in one build and failed in the next (docs/models.md). Six starting
// positions at 1000 particles average that scatter down, to about +-6 deg (sd 15 deg per start);
// the ensemble's two means are rows of the validation table (one-sided: at least 5 deg more
// with the term). It fails since the -ffp-contract=off build (+0.0 / +2.3 deg; 18 starts give
// +2.6 +- 3.5 deg): the effect on a flat plate is smaller than the chaos (docs/models.md).
// The same experiment on the relaxing liquid, which has no yield stress to freeze a deposit,
// scatters by about 3 deg per start; it is run at k_ca 0.07 (its test says why), and fails
// since its kinetic term holds the whole wetted footprint (docs/models.md).
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <string>

#include "drop_fixture.hpp"
#include "report.hpp"
#include "shizuku/io/scene_reader.hpp"

namespace shizuku {
namespace {

struct Hysteresis {
  double before = 0;  ///< mean adv - rec over the 0.1 s before the push
  double moving = 0;  ///< mean adv - rec while the drop is pushed and slides
  int moving_frames = 0;
};

Hysteresis run(SceneConfig sc) {
  World w(sc);
  const Vec3 push = sc.forces.at(0).acceleration;
  Hysteresis h;
  int nb = 0;
  for (int frame = 1; frame * 0.01 <= sc.simulation.duration + 1e-6; ++frame) {
    testing::run_until(w, frame * 0.01);
    const DropMetrics m = w.measure(push, false);  // adv and rec only
    const double t = w.time();
    if (t > sc.forces[0].start - 0.1 && t <= sc.forces[0].start + 1e-6)
      h.before += m.advancing_angle - m.receding_angle, ++nb;
    if (t > sc.forces[0].start + 0.02 && length(m.centroid_velocity) > 2e-3f)
      h.moving += m.advancing_angle - m.receding_angle, ++h.moving_frames;
  }
  if (nb > 0) h.before /= nb;
  if (h.moving_frames > 0) h.moving /= h.moving_frames;
  return h;
}

/// The ensemble: the scene at six start offsets, with `k_ca` and without the term; the means of
/// adv - rec while sliding and of its change from before the push, with minus without, are
/// one-sided rows (at least 5 deg). A start where either drop does not slide (fewer than ten
/// moving frames: held by k_ca, or pinned) has no "while sliding" to compare: it is left out
/// of the means, and the case's name says how many were (NaN rows, failing, if all were).
void ensemble(const SceneConfig& scene, float k_ca, const std::string& name) {
  const float s = scene.simulation.particle_spacing;
  const float offsets[6][2] = {{0, 0},       {0.3f, 0.1f},  {0.15f, 0.35f},
                               {0.4f, 0.2f}, {0.1f, 0.45f}, {0.45f, 0.3f}};
  double with_change = 0, without_change = 0, with_moving = 0, without_moving = 0;
  int slid = 0;
  for (const auto& o : offsets) {
    SceneConfig sc = scene;
    sc.drops[0].center = {o[0] * s, 1.5e-3f, o[1] * s};
    sc.solids[0].wetting.k_ca = k_ca;
    sc.simulation.threads = 2;  // results do not depend on it
    const Hysteresis a = run(sc);
    sc.solids[0].wetting.k_ca = 0;
    const Hysteresis b = run(sc);
    if (a.moving_frames < 10 || b.moving_frames < 10) {
      std::printf("offset (%.2f, %.2f) s: held (%d moving frames with k_ca, %d without)\n",
                  double(o[0]), double(o[1]), a.moving_frames, b.moving_frames);
      continue;
    }
    std::printf(
        "offset (%.2f, %.2f) s: adv - rec while sliding %.1f (change %.1f) with k_ca, "
        "%.1f (change %.1f) without\n",
        double(o[0]), double(o[1]), a.moving, a.moving - a.before, b.moving, b.moving - b.before);
    ++slid;
    with_change += a.moving - a.before;
    without_change += b.moving - b.before;
    with_moving += a.moving;
    without_moving += b.moving;
  }
  const double n = slid > 0 ? slid : std::numeric_limits<double>::quiet_NaN();
  with_change /= n, without_change /= n, with_moving /= n, without_moving /= n;
  std::printf(
      "ensemble of %d: adv - rec while sliding %.1f with k_ca, %.1f without; change from "
      "before the push %.1f with, %.1f without\n",
      slid, with_moving, without_moving, with_change, without_change);
  const std::string case_name =
      slid == 6 ? name : name + " (" + std::to_string(6 - slid) + " held, not in the means)";
  validation::record({"kinetic ensemble", case_name, "adv - rec sliding, with - without",
                      with_moving - without_moving, 5.0, 0.0, false, "°", true});
  validation::record({"kinetic ensemble", case_name, "change from before push, with - without",
                      with_change - without_change, 5.0, 0.0, false, "°", true});
}

SceneConfig push_left_1000() {
  SceneConfig sc = io::load_scene(std::string(SHIZUKU_SOURCE_DIR) + "/scenes/push_left.json");
  sc.drops[0].particles = 1000;
  return sc;
}

TEST(KineticHysteresisValidation, PushLeftEnsembleAdvancingExceedsRecedingWithKca) {
  // The paper's liquid; k_ca raised with the mass per contact-line particle so that the drop
  // still slides under 6 m/s^2, at about half the speed.
  ensemble(push_left_1000(), 0.15f, "push-left, 1000 p, 6 starts, k_ca 0.15 vs 0");
}

TEST(KineticHysteresisValidation, PushLeftEnsembleOnTheRelaxingLiquid) {
  // The same push on the liquid without a yield stress (110 deg through beta, k_ift 0): a
  // deposited drop keeps no frozen asymmetry, so a start's result scatters less (sd 3 deg per
  // start at k_ca 0.15 against 15 on the paper's liquid, with the term on Abe's set). Since its
  // kinetic term acts on every particle near the solid (2026-12-20) k_ca 0.4, and 0.2, hold the
  // drop against the push at every start. k_ca 0.07 is taken from its sliding-onset curve
  // (calibration::kRelaxingRetention, 110 deg: retention 0.10, which holds the 2 mm drop to
  // 1.1 m/s^2 and, with weight over width as R^2, this 1.24 mm one to about 3 m/s^2, half the
  // push), so that the pushed drop slides. Chosen before its run; the rows fail (about -0.5 and
  // -2.6 deg over the five starts that slide, docs/models.md).
  SceneConfig sc = push_left_1000();
  sc.fluid = relaxing_liquid();
  sc.solids[0].wetting = {};
  sc.solids[0].wetting.model = WettingModel::kAbe;
  sc.solids[0].wetting.contact_angle_deg = 110;
  ensemble(sc, 0.07f, "push-left, relaxing 110 deg, 1000 p, 6 starts, k_ca 0.07 vs 0");
}

}  // namespace
}  // namespace shizuku
