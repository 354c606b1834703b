// Long validation (not in CI; `bash scripts/validate.sh`; timings in tests/long_tests.cmake):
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
// Under the same push the term also slows the drop, and a slower drop has less dynamic
// hysteresis of its own; so each ensemble is also compared at the same speed, against drops
// without the term pushed more gently (ensemble()).
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "drop_fixture.hpp"
#include "report.hpp"
#include "shizuku/io/scene_reader.hpp"
#include "speed_line.hpp"

namespace shizuku {
namespace {

struct Hysteresis {
  double before = 0;  ///< mean adv - rec over the 0.1 s before the push
  double moving = 0;  ///< mean adv - rec while the drop is pushed and slides
  double speed = 0;   ///< mean centroid speed over those frames [m/s]
  int moving_frames = 0;
  bool slid() const { return moving_frames >= 10; }
  double change() const { return moving - before; }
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
    if (t > sc.forces[0].start + 0.02 && length(m.centroid_velocity) > 2e-3f) {
      h.moving += m.advancing_angle - m.receding_angle, ++h.moving_frames;
      h.speed += length(m.centroid_velocity);
    }
  }
  if (nb > 0) h.before /= nb;
  if (h.moving_frames > 0) h.moving /= h.moving_frames, h.speed /= h.moving_frames;
  return h;
}

/// The drops without the term are also pushed at these fractions of the push, so that their
/// speeds reach down to those of the drops with it (which the term slows to about half).
constexpr float kGentlerPushes[] = {0.5f, 0.75f};

/// The ensemble: the scene at six start offsets, with `k_ca` and without the term. Two
/// comparisons, each of two one-sided rows (at least 5 deg), the mean adv - rec while sliding
/// and the mean of its change from before the push:
///  - under the same push, with minus without. A start where either drop does not slide (fewer
///    than ten moving frames: held by k_ca, or pinned) has no "while sliding" to compare: it is
///    left out of the means, and the case's name says how many were (NaN rows, failing, if all
///    were);
///  - at the same speed: the drops without the term also at kGentlerPushes (18 runs in all), and
///    each sliding drop with the term whose speed lies within theirs against the least-squares
///    line of theirs over speed (speed_line.hpp), as the incline sweep's same-speed rows do.
///    The same push sets a kinetic drop beside a faster free one, with more dynamic hysteresis
///    of its own.
/// `data_name` gets every run's speed and adv - rec, and the lines, for the plot.
void ensemble(const SceneConfig& scene, float k_ca, const std::string& name,
              const std::string& data_name) {
  const float s = scene.simulation.particle_spacing;
  const float offsets[6][2] = {{0, 0},       {0.3f, 0.1f},  {0.15f, 0.35f},
                               {0.4f, 0.2f}, {0.1f, 0.45f}, {0.45f, 0.3f}};
  const Vec3 push = scene.forces.at(0).acceleration;
  std::vector<Hysteresis> with, without;  // without: at the full push, then the gentler ones
  std::vector<float> without_push;        // |acceleration| of each run without [m/s^2]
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
    with.push_back(a);
    without.push_back(b);
    without_push.push_back(length(push));
    if (!a.slid() || !b.slid()) {
      std::printf("offset (%.2f, %.2f) s: held (%d moving frames with k_ca, %d without)\n",
                  double(o[0]), double(o[1]), a.moving_frames, b.moving_frames);
      continue;
    }
    std::printf(
        "offset (%.2f, %.2f) s: adv - rec while sliding %.1f (change %.1f, %.1f mm/s) with k_ca, "
        "%.1f (change %.1f, %.1f mm/s) without\n",
        double(o[0]), double(o[1]), a.moving, a.change(), 1e3 * a.speed, b.moving, b.change(),
        1e3 * b.speed);
    ++slid;
    with_change += a.change();
    without_change += b.change();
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

  // At the same speed.
  for (float f : kGentlerPushes)
    for (const auto& o : offsets) {
      SceneConfig sc = scene;
      sc.drops[0].center = {o[0] * s, 1.5e-3f, o[1] * s};
      sc.solids[0].wetting.k_ca = 0;
      sc.forces[0].acceleration = push * f;
      sc.simulation.threads = 2;
      const Hysteresis b = run(sc);
      std::printf("offset (%.2f, %.2f) s, push %.1f m/s^2, without: ", double(o[0]), double(o[1]),
                  double(length(push) * f));
      if (b.slid())
        std::printf("adv - rec while sliding %.1f (change %.1f, %.1f mm/s)\n", b.moving, b.change(),
                    1e3 * b.speed);
      else
        std::printf("held (%d moving frames)\n", b.moving_frames);
      without.push_back(b);
      without_push.push_back(length(push) * f);
    }
  std::vector<double> v, moving, change;
  for (const Hysteresis& b : without)
    if (b.slid()) v.push_back(b.speed), moving.push_back(b.moving), change.push_back(b.change());
  ASSERT_GE(v.size(), 3u) << "too few drops without the term slid to fit a line";
  const validation::SpeedLine moving_line = validation::fit_speed_line(v, moving);
  const validation::SpeedLine change_line = validation::fit_speed_line(v, change);
  std::printf(
      "without the term, %zu sliding drops, %.1f-%.1f mm/s: adv - rec = %.2f + %.4f deg per "
      "mm/s, its change = %.2f + %.4f deg per mm/s\n",
      v.size(), 1e3 * moving_line.v_min, 1e3 * moving_line.v_max, moving_line.intercept,
      moving_line.slope / 1e3, change_line.intercept, change_line.slope / 1e3);
  double above_moving = 0, above_change = 0;
  int compared = 0;
  for (const Hysteresis& a : with) {
    if (!a.slid() || !moving_line.covers(a.speed)) continue;
    ++compared;
    above_moving += a.moving - moving_line.at(a.speed);
    above_change += a.change() - change_line.at(a.speed);
  }
  EXPECT_GE(compared, 1) << "no drop with the term slid as fast as the slowest drop without it ("
                         << 1e3 * moving_line.v_min << " mm/s)";
  const double m = compared > 0 ? compared : std::numeric_limits<double>::quiet_NaN();
  char same[240];
  std::snprintf(same, sizeof same,
                "%s: %d of 6 within the speeds of the line through %zu drops without (%.0f-%.0f "
                "m/s^2, %.0f-%.0f mm/s)",
                name.c_str(), compared, v.size(), double(length(push) * kGentlerPushes[0]),
                double(length(push)), 1e3 * moving_line.v_min, 1e3 * moving_line.v_max);
  validation::record({"kinetic ensemble, same speed", same, "adv - rec sliding, with - line",
                      above_moving / m, 5.0, 0.0, false, "°", true});
  validation::record({"kinetic ensemble, same speed", same, "change from before push, with - line",
                      above_change / m, 5.0, 0.0, false, "°", true});

  const std::string path = validation::data_path(data_name);
  if (path.empty()) return;
  // The format of the incline sweep's (scripts/validate.sh, plot_kinetic): speed 0 and the
  // adv - rec before the push for a run that did not slide.
  std::ofstream out(path);
  auto block = [&](const char* title, const std::vector<Hysteresis>& runs, auto push_of) {
    out << "# " << title << ": push_m_s2 speed_mm_s adv_minus_rec_sliding_deg slid\n";
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const Hysteresis& r = runs[i];
      out << push_of(i) << " " << (r.slid() ? 1e3 * r.speed : 0.0) << " "
          << (r.slid() ? r.moving : r.before) << " " << r.slid() << "\n";
    }
    out << "\n\n";
  };
  char title[80];
  std::snprintf(title, sizeof title, "k_ca 0 (%.0f-%.0f m/s^2)",
                double(length(push) * kGentlerPushes[0]), double(length(push)));
  block(title, without, [&](std::size_t i) { return without_push[i]; });
  std::snprintf(title, sizeof title, "k_ca %g (%.0f m/s^2)", double(k_ca), double(length(push)));
  block(title, with, [&](std::size_t) { return length(push); });
  out << "# free line " << moving_line.intercept << " " << moving_line.slope / 1e3 << " "
      << 1e3 * moving_line.v_min << " " << 1e3 * moving_line.v_max << "\n";
}

SceneConfig push_left_1000() {
  SceneConfig sc = io::load_scene(std::string(SHIZUKU_SOURCE_DIR) + "/scenes/push_left.json");
  sc.drops[0].particles = 1000;
  return sc;
}

TEST(KineticHysteresisValidation, PushLeftEnsembleAdvancingExceedsRecedingWithKca) {
  // The paper's liquid; k_ca raised with the mass per contact-line particle so that the drop
  // still slides under 6 m/s^2, at about half the speed.
  ensemble(push_left_1000(), 0.15f, "push-left, 1000 p, 6 starts, k_ca 0.15 vs 0",
           "kinetic_ensemble.dat");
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
  ensemble(sc, 0.07f, "push-left, relaxing 110 deg, 1000 p, 6 starts, k_ca 0.07 vs 0",
           "kinetic_ensemble_relaxing.dat");
}

}  // namespace
}  // namespace shizuku
