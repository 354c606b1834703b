// Long validation of hysteresis on an incline (label `validation`, `bash scripts/validate.sh`):
//  - sliding onset: with a contact-angle hysteresis the drop stays pinned below a critical
//    tilt and slides above it; the critical tilt is set against Furmidge's relation
//    m g sin(alpha) = k gamma w (cos theta_R - cos theta_A), with the angles and width the
//    drop shows at the steepest tilt that holds it (k is reported), and against the same
//    relation with k = 1 and the angles the scene asked for (the calibration of k_ca);
//  - the kinetic model: advancing - receding of the sliding drop against its speed for
//    three k_ca (from the hysteresis in degrees), written for the plot in docs/validation.md.
// The plate's tilt is a turned gravity (World::set_gravity), as in the viewer.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>
#include <vector>

#include "drop_fixture.hpp"
#include "report.hpp"
#include "shizuku/calibration.hpp"

namespace shizuku {
namespace {

using validation::record;

constexpr float kDeg = std::numbers::pi_v<float> / 180.0f;
constexpr float kRadius = 2.0e-3f;     // Bond number 0.54: the drop of a tilt experiment
constexpr float kResolution = 4.924f;  // R/s: 500 particles
constexpr double kSettle = 0.2, kTransient = 0.15, kWindow = 0.3;  // [s]

/// A 2 mm water drop on a long plate (downhill is +x) with a static angle and hysteresis.
SceneConfig incline_scene(float angle_deg, float hysteresis_deg, float radius = kRadius) {
  SceneConfig sc = calibration::experiment(kResolution, 0.0f, 0.9f, 15.0f);
  const float s = radius / kResolution;
  sc.name = "incline-validation";
  sc.simulation.particle_spacing = s;
  sc.simulation.threads = 0;  // results do not depend on it
  sc.solids[0].min = {-3 * radius, -3 * s, -3 * radius};
  sc.solids[0].max = {30 * radius, 0, 3 * radius};  // room to slide at 0.2 m/s for 0.3 s
  sc.solids[0].wetting.contact_angle_deg = angle_deg;
  sc.solids[0].wetting.hysteresis_deg = hysteresis_deg;
  const float r = s * std::cbrt(3.0f * float(sc.drops[0].particles) / (4.0f * 3.14159265f));
  sc.drops[0].center = {0, r + s, 0};
  return sc;
}

struct Slide {
  float tilt = 0;
  bool slid = false;
  double speed = 0;                    ///< mean downhill centroid speed over the window [m/s]
  double adv = 0, rec = 0, width = 0;  ///< window means: angles [deg], 2 x footprint radius [m]
  double mass = 0;                     ///< [kg]
  double k_ca = 0;
};

/// Settles the drop on the level plate, tilts it by `tilt_deg`, lets the transient pass and
/// measures over a window (shortened if the drop nears the plate's end).
Slide tilt_run(const SceneConfig& sc, float tilt_deg) {
  World w(sc);
  testing::run_until(w, kSettle);
  const float g = 9.81f;
  w.set_gravity({g * std::sin(tilt_deg * kDeg), -g * std::cos(tilt_deg * kDeg), 0});
  testing::run_until(w, kSettle + kTransient);
  const Vec3 downhill{1, 0, 0};
  DropMetrics m = w.measure(downhill);
  const double x0 = m.centroid.x, t0 = w.time();
  Slide out;
  out.tilt = tilt_deg;
  out.k_ca = w.scene().solids[0].wetting.k_ca;
  int frames = 0;
  const float x_stop = sc.solids[0].max.x - 2.5f * sc.solids[0].max.z / 3;  // 2.5 radii
  for (int f = 1; f <= 30; ++f) {
    testing::run_until(w, t0 + f * kWindow / 30);
    m = w.measure(downhill);
    out.adv += m.advancing_angle;
    out.rec += m.receding_angle;
    out.width += 2 * m.footprint_radius;
    ++frames;
    if (m.centroid.x > x_stop) break;
  }
  out.adv /= frames;
  out.rec /= frames;
  out.width /= frames;
  const double moved = m.centroid.x - x0;
  out.speed = moved / (w.time() - t0);
  out.slid = moved > 0.5 * sc.simulation.particle_spacing;
  out.mass = double(m.particles) * w.constants().mass;
  std::printf("  tilt %5.2f deg, k_ca %.3f: %s, %6.2f mm/s, adv %5.1f rec %5.1f, w %.2f mm\n",
              double(tilt_deg), out.k_ca, out.slid ? "slides" : "pinned", 1e3 * out.speed, out.adv,
              out.rec, 1e3 * out.width);
  return out;
}

double cosd(double deg) {
  return std::cos(deg * kDeg);
}

// The fast case CI runs (ctest test `validation_fast`): at 10 deg the drop with 20 deg of
// hysteresis holds, the same drop without it slides.
TEST(SlidingValidation, FastHysteresisHoldsWhatSlidesWithoutIt) {
  const Slide free = tilt_run(incline_scene(90, 0), 10);
  const Slide held = tilt_run(incline_scene(90, 20), 10);
  EXPECT_TRUE(free.slid);
  EXPECT_GT(free.speed, 5e-3) << "a free drop at 10 deg slides at centimetres per second";
  EXPECT_FALSE(held.slid);
  EXPECT_LT(std::fabs(held.speed), 1e-3);
}

/// Bisects the critical tilt between 5 and 50 deg until the bracket is under 2.5 deg: `lo` is
/// the steepest run that held, `hi` the gentlest that slid. False if 5 deg slides or 50 holds.
bool bisect_onset(const SceneConfig& sc, Slide* lo, Slide* hi, std::vector<Slide>* runs) {
  *lo = tilt_run(sc, 5);
  *hi = tilt_run(sc, 50);
  runs->assign({*lo, *hi});
  EXPECT_FALSE(lo->slid) << "pinned at 5 deg";
  EXPECT_TRUE(hi->slid) << "slides at 50 deg";
  if (lo->slid || !hi->slid) return false;
  while (hi->tilt - lo->tilt > 2.5f) {
    const Slide mid = tilt_run(sc, 0.5f * (lo->tilt + hi->tilt));
    *(mid.slid ? hi : lo) = mid;
    runs->push_back(mid);
  }
  return true;
}

/// Finds the critical tilt of a drop by bisection between 5 and 50 deg (to 2.5 deg) and
/// records it against Furmidge's relation. `material` overrides the angles when given.
void onset_case(float theta, float hysteresis, const std::string& material, float radius,
                const char* note, const std::string& data_name) {
  const double gamma = 0.0728;
  SceneConfig sc = incline_scene(theta, hysteresis, radius);
  if (!material.empty()) {
    sc.solids[0].wetting.contact_angle_deg = -1;
    sc.solids[0].wetting.hysteresis_deg = -1;
    sc.solids[0].wetting.material = material;
    WettingConfig w = sc.solids[0].wetting;  // the material's published angles
    ASSERT_EQ(calibration::resolve_degrees(w, calibration::scene_resolution(sc), "w"), "");
    theta = w.contact_angle_deg;
    hysteresis = w.hysteresis_deg;
  }
  std::vector<Slide> runs;
  Slide lo, hi;
  ASSERT_TRUE(bisect_onset(sc, &lo, &hi, &runs));
  const double alpha_c = 0.5 * (lo.tilt + hi.tilt);
  const double weight = lo.mass * 9.81;
  // Furmidge with the drop's own angles and width as it starts to slide: the gentlest tilt
  // that moved it, where it creeps at a few mm/s. (The pinned drop's angles are no guide: it
  // holds with its contact line frozen in whatever shape it settled to.)
  const double k =
      weight * std::sin(alpha_c * kDeg) / (gamma * hi.width * (cosd(hi.rec) - cosd(hi.adv)));
  // Furmidge with k = 1 and the hysteresis the scene asked for (what k_ca is calibrated to).
  const double asked =
      gamma * lo.width * (cosd(theta - hysteresis / 2) - cosd(theta + hysteresis / 2));
  const double alpha_f = std::asin(std::min(1.0, asked / weight)) / kDeg;
  std::printf(
      "critical tilt %.2f deg (pinned at %.2f, slides at %.2f); Furmidge k = %.2f; "
      "k = 1 with the asked angles gives %.1f deg\n",
      alpha_c, double(lo.tilt), double(hi.tilt), k, alpha_f);
  char name[128];
  std::snprintf(name, sizeof name, "R %.1f mm, %s%.0f ± %.1f deg%s", 1e3 * double(radius),
                material.empty() ? "" : (material + " ").c_str(), double(theta),
                double(hysteresis / 2), note);
  // Published k for sessile drops: 1 (Furmidge 1962), 4/pi (Extrand & Gent 1990),
  // 48/pi^3 = 1.55 (ElSherbini & Jacobi 2006). The reference is the middle one; the tolerance
  // spans all three and the noise of a 500-particle drop's angles (+-5 deg on each angle is
  // +-30 % on a cos difference of 0.3).
  record({"sliding onset", name, "Furmidge k", k, 4 / std::numbers::pi, 0.6, false, ""});
  record({"sliding onset", name, "critical tilt", alpha_c, alpha_f, 5.0, false});
  const std::string path = validation::data_path(data_name);
  if (!path.empty()) {
    std::ofstream out(path);
    out << "# tilt_deg speed_mm_s slid adv_deg rec_deg (" << name << ")\n";
    std::sort(runs.begin(), runs.end(),
              [](const Slide& a, const Slide& b) { return a.tilt < b.tilt; });
    for (const Slide& r : runs)
      out << r.tilt << " " << 1e3 * r.speed << " " << r.slid << " " << r.adv << " " << r.rec
          << "\n";
    out << "# critical " << alpha_c << " furmidge_k1 " << alpha_f << "\n";
  }
}

TEST(SlidingValidation, OnsetOfTheCalibrationCase) {
  // The drop calibration::kRetention was measured on, with a k_ca between two of its points.
  onset_case(90, 20, "", kRadius, "", "sliding_onset.dat");
  // Without hysteresis nothing holds the drop: it slides at the gentlest tilt.
  const Slide free = tilt_run(incline_scene(90, 0), 5);
  EXPECT_TRUE(free.slid) << "without hysteresis the drop should slide at 5 deg";
  const std::string path = validation::data_path("sliding_onset.dat");
  if (!path.empty())
    std::ofstream(path, std::ios::app) << "\n\n"
                                       << free.tilt << " " << 1e3 * free.speed << " " << free.slid
                                       << " " << free.adv << " " << free.rec << "\n";
}

TEST(SlidingValidation, RetentionTableReproduces) {
  // Remeasures calibration::kRetention: for each k_ca of the table (given directly), the
  // critical tilt of the 90 deg, 2 mm drop gives the retention m g sin(alpha_c) / (gamma w).
  for (std::size_t i = 1; i < std::size(calibration::kRetention); ++i) {
    const calibration::RetentionPoint p = calibration::kRetention[i];
    SceneConfig sc = incline_scene(90, 0);
    WettingConfig w = sc.solids[0].wetting;
    ASSERT_EQ(calibration::resolve_degrees(w, calibration::scene_resolution(sc), "w"), "");
    w.contact_angle_deg = w.hysteresis_deg = -1;  // keep the resolved k_ift, set k_ca itself
    w.k_ca = p.k_ca;
    sc.solids[0].wetting = w;
    std::vector<Slide> runs;
    Slide lo, hi;
    ASSERT_TRUE(bisect_onset(sc, &lo, &hi, &runs));
    const double alpha_c = 0.5 * (lo.tilt + hi.tilt);
    const double retains = lo.mass * 9.81 * std::sin(alpha_c * kDeg) / (0.0728 * lo.width);
    char name[64];
    std::snprintf(name, sizeof name, "k_ca %.3f, onset %.1f deg", double(p.k_ca), alpha_c);
    record({"k_ca table", name, "retention", retains, p.retains, 0.15, true});
  }
}

TEST(SlidingValidation, OnsetOfALargerDropWithMoreHysteresis) {
  onset_case(90, 30, "", 2.5e-3f, "", "sliding_large.dat");
}

TEST(SlidingValidation, OnsetOnPtfeByItsPublishedAngles) {
  onset_case(0, 0, "ptfe", kRadius, "", "sliding_ptfe.dat");
}

TEST(SlidingValidation, KineticModelRaisesAdvancingMinusRecedingAtEverySpeed) {
  // Three k_ca (hysteresis 0, 20 and 30 deg around 90 deg), each at seven tilts: the sliding
  // drop's advancing - receding against its speed.
  const std::vector<float> tilts{15, 20, 25, 30, 35, 40, 45};
  const float hysteresis[] = {0, 20, 30};
  const std::size_t nt = tilts.size();
  std::vector<Slide> runs;
  for (float h : hysteresis)
    for (float t : tilts) runs.push_back(tilt_run(incline_scene(90, h), t));
  const std::string path = validation::data_path("kinetic_sweep.dat");
  if (!path.empty()) {
    std::ofstream out(path);
    for (std::size_t hi = 0; hi < 3; ++hi) {
      out << "# k_ca " << runs[nt * hi].k_ca << " (hysteresis " << hysteresis[hi]
          << " deg): tilt_deg speed_mm_s adv_minus_rec_deg slid\n";
      for (std::size_t ti = 0; ti < nt; ++ti) {
        const Slide& r = runs[nt * hi + ti];
        out << r.tilt << " " << 1e3 * r.speed << " " << r.adv - r.rec << " " << r.slid << "\n";
      }
      out << "\n\n";
    }
  }
  // At each tilt, every sliding drop with k_ca > 0 shows more advancing - receding than the
  // drop without the kinetic term, and more k_ca slows the drop.
  int compared = 0;
  for (std::size_t ti = 0; ti < nt; ++ti) {
    const Slide& none = runs[ti];
    ASSERT_TRUE(none.slid) << "k_ca = 0 slides at " << tilts[ti];
    for (std::size_t hi = 1; hi < 3; ++hi) {
      const Slide& r = runs[nt * hi + ti];
      if (!r.slid) continue;
      ++compared;
      EXPECT_GT(r.adv - r.rec, none.adv - none.rec + 5.0) << "k_ca " << r.k_ca << " at " << r.tilt;
      EXPECT_LT(r.speed, none.speed) << "k_ca " << r.k_ca << " at " << r.tilt;
    }
  }
  EXPECT_GE(compared, 6) << "too few of the kinetic drops slid to compare";
}

}  // namespace
}  // namespace shizuku
