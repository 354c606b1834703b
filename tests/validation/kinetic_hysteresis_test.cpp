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
// with the term). It fails since the -ffp-contract=off build (+0.0 / +2.3 deg; 18 starts gave
// +2.6 +- 3.5 deg; since its plate was lengthened, -11.9 / -9.3 deg with sd 19 deg per start):
// on this 1.24 mm drop the effect is smaller than the chaos, and the scene's raw k_ift 0.5
// (chosen for 150 particles) makes a 101 deg drop that splits its angles by ~18 deg without the
// term (docs/models.md, "Why the paper's liquid reads negative there").
// The same experiment on the relaxing liquid, which has no yield stress to freeze a deposit,
// scatters by about 3 deg per start; it is run at k_ca 0.07 (its test says why), and fails
// since its kinetic term holds the whole wetted footprint (docs/models.md).
// Under the same push the term also slows the drop, and a slower drop has less dynamic
// hysteresis of its own; so each start is also compared at the same speed, against the drop
// without the term pushed more gently (ensemble()).
// The incline sweep's 2 mm drop, pushed along a flat plate the same way, does show the split
// (FlatPushOfTheInclineSweepsDrop): it is the push-left drop (its size, with its k_ca and k_ift),
// not the flat plate, that hides it (docs/models.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "pushed_drop.hpp"
#include "report.hpp"
#include "shizuku/calibration.hpp"
#include "shizuku/io/scene_reader.hpp"

namespace shizuku {
namespace {

using testing::Hysteresis;
using testing::pushed_hysteresis;

/// The same speed, for the drop without the term: the push (an acceleration along `direction`,
/// up to `full_push` [m/s^2], whose run is `full`) that moves it within kSpeedMatch of `target`
/// [m/s], in at most kMatchRuns more runs; returns the run closest in speed and its push. Each
/// next push is read off the line through the two sliding runs nearest `target` in speed (the
/// line through the origin while only one has slid), and halves the bracket instead where that
/// falls outside it: near its depinning push a drop's speed drops to zero, which a line
/// through held runs would only creep towards.
constexpr double kSpeedMatch = 0.10;    // stop within 10 %
constexpr double kSpeedCompare = 0.20;  // a start is compared within 20 %
constexpr int kMatchRuns = 8;           // 5 left 3 of the relaxing liquid's 5 starts beyond 20 %
std::pair<Hysteresis, float> matched(SceneConfig sc, Vec3 direction, float full_push,
                                     const Hysteresis& full, double target) {
  struct Tried {
    double push;
    Hysteresis h;
  };
  std::vector<Tried> tried{{full_push, full}};
  auto off = [&](const Tried& t) { return std::fabs(t.h.sliding_speed() / target - 1); };
  auto best = [&] {
    return *std::min_element(tried.begin(), tried.end(),
                             [&](const Tried& x, const Tried& y) { return off(x) < off(y); });
  };
  for (int k = 0; k < kMatchRuns && off(best()) > kSpeedMatch; ++k) {
    double lo = 0, hi = full_push;  // the bracket: slower than target at lo, faster at hi
    std::vector<const Tried*> sliding;
    for (const Tried& t : tried) {
      const double v = t.h.sliding_speed();
      if (v < target) lo = std::max(lo, t.push);
      if (v > target) hi = std::min(hi, t.push);
      if (v > 0) sliding.push_back(&t);
    }
    if (hi <= lo) break;  // not bracketed (the drop with the term is the faster)
    std::sort(sliding.begin(), sliding.end(), [&](const Tried* x, const Tried* y) {
      return std::fabs(x->h.speed - target) < std::fabs(y->h.speed - target);
    });
    double a = std::numeric_limits<double>::quiet_NaN();
    if (sliding.size() >= 2) {
      const Tried &p = *sliding[0], &q = *sliding[1];
      a = p.push + (target - p.h.speed) * (q.push - p.push) / (q.h.speed - p.h.speed);
    } else if (sliding.size() == 1) {
      a = sliding[0]->push * target / sliding[0]->h.speed;
    }
    if (!(a > lo && a < hi)) a = 0.5 * (lo + hi);
    sc.forces[0].acceleration = direction * static_cast<float>(a);
    const Hysteresis h = pushed_hysteresis(sc);
    EXPECT_FALSE(h.near_end) << "the plate is too short for the push";
    tried.push_back({a, h});
    std::printf("  matching %.1f mm/s: at %.3f m/s^2 %.1f mm/s\n", 1e3 * target, a,
                1e3 * h.sliding_speed());
  }
  const Tried b = best();
  return {b.h, static_cast<float>(b.push)};
}

/// The ensemble: the scene at six start offsets, with `k_ca` and without the term. Two
/// comparisons, each of two one-sided rows (at least 5 deg), the mean adv - rec while sliding
/// and the mean of its change from before the push:
///  - under the same push, with minus without. A start where either drop does not slide (fewer
///    than ten moving frames: held by k_ca, or pinned) has no "while sliding" to compare: it is
///    left out of the means, and the case's name says how many were (NaN rows, failing, if all
///    were);
///  - at the same speed: at each start that slid, the drop without the term pushed more gently,
///    so that it slides as fast as the drop with it (matched()), against that drop. Under the
///    same push the term slows the drop, and a slower drop has less dynamic hysteresis of its
///    own; at the same start and speed only the term differs. A start whose match came no
///    closer than kSpeedCompare is left out, and named.
/// `data_name` gets every run's speed and adv - rec, for the plot.
void ensemble(const SceneConfig& scene, float k_ca, const std::string& name,
              const std::string& data_name) {
  const float s = scene.simulation.particle_spacing;
  const Vec3 push = scene.forces.at(0).acceleration;
  const float full_push = length(push);
  struct Start {
    SceneConfig scene;  // without the term
    Hysteresis with, without, matched;
    float matched_push = 0;
  };
  std::vector<Start> starts;
  double with_change = 0, without_change = 0, with_moving = 0, without_moving = 0;
  int slid = 0;
  for (const auto& o : testing::kStartOffsets) {
    SceneConfig sc = scene;
    sc.drops[0].center = {o[0] * s, scene.drops[0].center.y, o[1] * s};
    sc.solids[0].wetting.k_ca = k_ca;
    sc.simulation.threads = 2;  // results do not depend on it
    const Hysteresis a = pushed_hysteresis(sc);
    sc.solids[0].wetting.k_ca = 0;
    const Hysteresis b = pushed_hysteresis(sc);
    EXPECT_FALSE(a.near_end || b.near_end) << "the plate is too short for the push";
    starts.push_back({sc, a, b, {}, 0});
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
  double above_moving = 0, above_change = 0, worst = 0;
  float push_min = full_push, push_max = 0;
  int compared = 0;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    Start& st = starts[i];
    if (!st.with.slid() || !st.without.slid()) continue;
    std::tie(st.matched, st.matched_push) =
        matched(st.scene, push / full_push, full_push, st.without, st.with.speed);
    const double mismatch = st.matched.sliding_speed() / st.with.speed - 1;
    std::printf(
        "offset %zu: without the term at %.2f m/s^2: %s %.1f mm/s against %.1f with it "
        "(%+.0f %%), adv - rec %.1f (change %.1f) against %.1f (%.1f)\n",
        i, double(st.matched_push), st.matched.slid() ? "slides at" : "held,",
        1e3 * st.matched.speed, 1e3 * st.with.speed, 100 * mismatch, st.matched.moving,
        st.matched.change(), st.with.moving, st.with.change());
    if (!st.matched.slid() || std::fabs(mismatch) > kSpeedCompare) continue;
    ++compared;
    above_moving += st.with.moving - st.matched.moving;
    above_change += st.with.change() - st.matched.change();
    push_min = std::min(push_min, st.matched_push);
    push_max = std::max(push_max, st.matched_push);
    worst = std::max(worst, std::fabs(mismatch));
  }
  EXPECT_GE(compared, 1) << "no drop without the term was matched in speed";
  const double m = compared > 0 ? compared : std::numeric_limits<double>::quiet_NaN();
  char same[240];
  std::snprintf(same, sizeof same,
                "%s, %d of 6 starts: without the term pushed at %.1f-%.1f m/s^2, speeds within "
                "%.0f %%",
                name.c_str(), compared, double(push_min), double(push_max), 100 * worst);
  validation::record({"kinetic ensemble, same speed", same, "adv - rec sliding, with - without",
                      above_moving / m, 5.0, 0.0, false, "°", true});
  validation::record({"kinetic ensemble, same speed", same,
                      "change from before push, with - without", above_change / m, 5.0, 0.0, false,
                      "°", true});

  const std::string path = validation::data_path(data_name);
  if (path.empty()) return;
  // The incline sweep's format (scripts/validate.sh, plot_kinetic); a run that did not slide
  // at speed 0, with its adv - rec before the push.
  std::ofstream out(path);
  auto block = [&](const std::string& title, auto pick) {
    out << "# " << title << ": push_m_s2 speed_mm_s adv_minus_rec_sliding_deg slid\n";
    for (const Start& st : starts) {
      const auto [h, a] = pick(st);
      if (a <= 0) continue;  // not run
      out << a << " " << 1e3 * h.sliding_speed() << " " << (h.slid() ? h.moving : h.before) << " "
          << h.slid() << "\n";
    }
    out << "\n\n";
  };
  char t[96];
  std::snprintf(t, sizeof t, "k_ca 0 (%.0f m/s^2)", double(full_push));
  block(t, [&](const Start& st) { return std::pair{st.without, full_push}; });
  block("k_ca 0 (pushed at the speed of the drop with the term)", [&](const Start& st) {
    return std::pair{st.matched, st.matched_push};
  });
  std::snprintf(t, sizeof t, "k_ca %g (%.0f m/s^2)", double(k_ca), double(full_push));
  block(t, [&](const Start& st) { return std::pair{st.with, full_push}; });
}

SceneConfig push_left_1000() {
  SceneConfig sc = io::load_scene(std::string(SHIZUKU_SOURCE_DIR) + "/scenes/push_left.json");
  sc.drops[0].particles = 1000;
  sc.drops[0].center.y = 1.5e-3f;  // the 1.24 mm drop a spacing and a bit above the plate
  // The scene's 25 mm of plate suit its 150 particles. Without the term this drop slides at
  // about 130 mm/s and reached that end before the push ended, where its front was held (rows
  // before 2026-12-22, later): about 40 mm of plate are needed.
  sc.solids[0].min.x = -0.05f;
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
  // drop against the push at every start. k_ca 0.07 was taken from its sliding-onset curve of
  // single onsets (110 deg, 500 particles: retention 0.10; the curve of means that replaced it
  // in calibration::kRelaxingRetention gives 0.11), which holds the 2 mm drop to
  // 1.1 m/s^2 and, with weight over width as R^2, this 1.24 mm one to about 3 m/s^2, half the
  // push, so that the pushed drop slides. Chosen before its run; under the same push the rows
  // fail (-0.5 and -2.6 deg over the five starts that slid on the 25 mm plate; +0.0 and -0.5 over
  // all six on 50 mm), at the same speed the 50 mm rows pass (+7.3, +6.0 over three matched
  // starts; docs/models.md).
  SceneConfig sc = push_left_1000();
  sc.fluid = relaxing_liquid();
  sc.solids[0].wetting = {};
  sc.solids[0].wetting.model = WettingModel::kAbe;
  sc.solids[0].wetting.contact_angle_deg = 110;
  ensemble(sc, 0.07f, "push-left, relaxing 110 deg, 1000 p, 6 starts, k_ca 0.07 vs 0",
           "kinetic_ensemble_relaxing.dat");
}

TEST(KineticHysteresisValidation, FlatPushOfTheInclineSweepsDrop) {
  // The incline sweep's drop (SlidingValidation.KineticModelRaisesAdvancingMinusReceding...:
  // 2 mm, 90 deg, 500 particles, k_ca for 20 deg of hysteresis), on a flat plate, pushed along
  // it at the push-left's 6 m/s^2 for 0.3 s from rest. On the incline that drop shows the
  // paper's split at every tilt where it slides; the push-left drop on a flat plate does not.
  // A turned gravity is a push along the plate with less weight on it, so this separates the
  // plate from the drop: the flat push keeps the push-left's protocol and takes the sweep's
  // drop. A scratch run of this loop preceded the test (docs/models.md).
  const SceneConfig sc = testing::flat_push_scene();
  const float k_ca = calibration::k_ca_for(90, 20);
  char name[96];
  std::snprintf(name, sizeof name, "flat push, R 2.0 mm, 90 deg, 500 p, 6 starts, k_ca %.2f vs 0",
                double(k_ca));
  ensemble(sc, k_ca, name, "kinetic_ensemble_flat.dat");
}

}  // namespace
}  // namespace shizuku
