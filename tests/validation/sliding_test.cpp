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
#include <span>
#include <string>
#include <vector>

#include "drop_fixture.hpp"
#include "report.hpp"
#include "shizuku/calibration.hpp"
#include "wetting/materials.hpp"

namespace shizuku {
namespace {

using validation::record;

constexpr float kDeg = std::numbers::pi_v<float> / 180.0f;
constexpr float kRadius = 2.0e-3f;  // Bond number 0.54: the drop of a tilt experiment

using calibration::TiltRun;

/// The calibration's incline (calibration::incline_experiment): a 2 mm drop, 500 particles
/// unless `resolution` (R/s) says otherwise.
SceneConfig incline_scene(float angle_deg, float hysteresis_deg, float radius = kRadius,
                          float resolution = calibration::kInclineResolution,
                          LiquidModel liquid = LiquidModel::kCohesive, int placement = 0) {
  return calibration::incline_experiment(angle_deg, hysteresis_deg, radius, liquid, resolution,
                                         placement);
}

void print(const TiltRun& r) {
  std::printf("  tilt %5.2f deg, k_ca %.3f: %s, %6.2f mm/s, adv %5.1f rec %5.1f, w %.2f mm\n",
              double(r.tilt), r.k_ca, r.slid ? "slides" : "pinned", 1e3 * r.speed, r.adv, r.rec,
              1e3 * r.width);
}

TiltRun tilt_run(const SceneConfig& sc, float tilt_deg) {
  const TiltRun r = calibration::tilt_run(sc, tilt_deg);
  print(r);
  return r;
}

/// The calibration's bisection (calibration::sliding_onset, 5-50 deg to 2.5 deg), printed.
calibration::Onset onset(const SceneConfig& sc) {
  calibration::Onset o = calibration::sliding_onset(sc);
  for (const TiltRun& r : o.runs) print(r);
  EXPECT_FALSE(o.runs[0].slid) << "pinned at 5 deg";
  EXPECT_TRUE(o.runs[1].slid) << "slides at 50 deg";
  return o;
}

double cosd(double deg) {
  return std::cos(deg * kDeg);
}

// The fast case CI runs (ctest test `validation_fast`): at 10 deg the drop with 20 deg of
// hysteresis holds, the same drop without it slides.
TEST(SlidingValidation, FastHysteresisHoldsWhatTiltRunsWithoutIt) {
  const TiltRun free = tilt_run(incline_scene(90, 0), 10);
  const TiltRun held = tilt_run(incline_scene(90, 20), 10);
  EXPECT_TRUE(free.slid);
  EXPECT_GT(free.speed, 5e-3) << "a free drop at 10 deg slides at centimetres per second";
  EXPECT_FALSE(held.slid);
  EXPECT_LT(std::fabs(held.speed), 1e-3);
}

/// How many placements an onset row is the mean of (placement_offset: the drop moved across
/// the plate's boundary lattice). A single onset moves by a few degrees with where the drop
/// stands, and with any change of its constants in the last digits, so one run measures a draw
/// rather than the calibration (docs/calibration.md, "Sliding onsets as means").
constexpr int kOnsetPlacements = 4;

/// Finds the critical tilt of a drop by bisection between 5 and 50 deg (to 2.5 deg) at each of
/// `placements` placements and records their mean against Furmidge's relation. `material`
/// overrides the angles when given.
void onset_case(float theta, float hysteresis, const std::string& material, float radius,
                const std::string& data_name, float resolution = calibration::kInclineResolution,
                LiquidModel liquid = LiquidModel::kCohesive, int placements = kOnsetPlacements) {
  const double gamma = 0.0728;
  const char* tag = liquid == LiquidModel::kRelaxing    ? "relaxing, "
                    : liquid == LiquidModel::kLongRange ? "long-range, "
                                                        : "";
  auto scene = [&](int placement) {
    SceneConfig sc = incline_scene(theta, hysteresis, radius, resolution, liquid, placement);
    if (!material.empty()) {
      sc.solids[0].wetting.contact_angle_deg = -1;
      sc.solids[0].wetting.hysteresis_deg = -1;
      sc.solids[0].wetting.material = material;
    }
    return sc;
  };
  SceneConfig sc = scene(0);
  if (!material.empty()) {
    WettingConfig w = sc.solids[0].wetting;  // the material's published angles
    const float scene_res = calibration::scene_resolution(sc);
    const std::string refused = calibration::resolve_degrees(w, sc.fluid, scene_res, "w");
    if (!refused.empty()) {
      // The published static angle is beyond what the table reaches at this resolution: the
      // row says by how much (and fails), instead of the case vanishing from the report.
      std::printf("%s\n", refused.c_str());
      const materials::Material* m = materials::find(material);
      ASSERT_NE(m, nullptr) << material;
      char name[128];
      std::snprintf(name, sizeof name, "R %.1f mm, %s %.0f deg: out of range", 1e3 * double(radius),
                    material.c_str(), double(m->static_deg));
      record({"sliding onset", name, "most reached",
              calibration::angle_range(calibration::shipped_for(sc.fluid.liquid), scene_res).second,
              m->static_deg, 0.0, false});
      return;
    }
    theta = w.contact_angle_deg;  // for the row and Furmidge with the asked angles
    hysteresis = w.hysteresis_deg;
  }
  // Per placement: the critical tilt, and the two sides of Furmidge's relation with the drop's
  // own angles and width as it starts to slide (the gentlest tilt that moved it, where it
  // creeps at a few mm/s; the pinned drop's angles are no guide: it holds with its contact
  // line frozen in whatever shape it settled to). k is the ratio of their sums, so that one
  // placement whose two angles happen to nearly agree does not dominate it. The angles and
  // width are read from that tilt run again with the longer transient
  // (calibration::kSteadyTiltTransient): a creeping drop's advancing - receding grows for
  // 0.3-0.5 s after the tilt, and the bisection's window opens 0.15 s after it.
  std::vector<calibration::Onset> onsets;
  double driving = 0, pinning = 0, weight = 0;
  // gamma w (cos th_R - cos th_A): what a run's own angles and width hold by Furmidge, k = 1
  auto held_by_angles = [gamma](const TiltRun& r) {
    return gamma * r.width * (cosd(r.rec) - cosd(r.adv));
  };
  for (int p = 0; p < placements; ++p) {
    const SceneConfig sp = scene(p);
    const auto [ox, oz] = calibration::placement_offset(p);
    std::printf("placement %d (offset %.3f s, %.3f s):\n", p, double(ox), double(oz));
    const calibration::Onset o = onset(sp);
    ASSERT_TRUE(o.bracketed) << "placement " << p;
    const TiltRun hi = calibration::tilt_run(sp, o.slid.tilt, 0, calibration::kSteadyTiltTransient);
    std::printf("  again, %.2f s after the tilt:\n", calibration::kSteadyTiltTransient);
    print(hi);
    const double alpha_c = o.critical();
    const double load = o.held.weight * std::sin(alpha_c * kDeg);
    driving += load;
    pinning += held_by_angles(hi);
    weight += o.held.weight / placements;
    std::printf(
        "placement %d: critical tilt %.2f deg, Furmidge k %.2f (%.2f from the bisection's "
        "window)\n",
        p, alpha_c, load / held_by_angles(hi), load / held_by_angles(o.slid));
    onsets.push_back(o);
  }
  // The mean critical tilt, its sd and the mean width of the drops that held: the same mean
  // the sliding-onset curves are fitted to (`calibrate --k-ca --placements`).
  const calibration::OnsetMean mean = calibration::mean_onset(onsets, float(gamma));
  const float alpha_c = 0.5f * (mean.held + mean.slid), sd = mean.sd;
  const double held_width = mean.width;
  std::vector<TiltRun> first_runs = onsets[0].runs;  // sorted by tilt for the plot
  const double k = driving / pinning;
  // Furmidge with k = 1 and the hysteresis the scene asked for (what k_ca is calibrated to).
  const double asked =
      gamma * held_width * (cosd(theta - hysteresis / 2) - cosd(theta + hysteresis / 2));
  const double alpha_f = std::asin(std::min(1.0, asked / weight)) / kDeg;
  std::printf(
      "critical tilt %.2f deg (mean of %d, sd %.2f deg); Furmidge k = %.2f; "
      "k = 1 with the asked angles gives %.1f deg\n",
      double(alpha_c), placements, double(sd), k, alpha_f);
  char name[160];
  char count[32] = "";  // off the 500-particle incline, the drop's particles
  if (resolution != calibration::kInclineResolution)
    std::snprintf(count, sizeof count, ", %d p", sc.drops[0].particles);
  std::snprintf(name, sizeof name, "R %.1f mm, %s%s%.0f ± %.1f deg%s, mean of %d, sd %.1f deg",
                1e3 * double(radius), tag, material.empty() ? "" : (material + " ").c_str(),
                double(theta), double(hysteresis / 2), count, placements, double(sd));
  // Published k for sessile drops: 1 (Furmidge 1962), 4/pi (Extrand & Gent 1990),
  // 48/pi^3 = 1.55 (ElSherbini & Jacobi 2006). The reference is the middle one; the tolerance
  // spans all three and the noise of a 500-particle drop's angles (+-5 deg on each angle is
  // +-30 % on a cos difference of 0.3).
  record({"sliding onset", name, "Furmidge k", k, 4 / std::numbers::pi, 0.6, false, ""});
  record({"sliding onset", name, "critical tilt", alpha_c, alpha_f, 5.0, false});
  const std::string path = validation::data_path(data_name);
  if (!path.empty()) {
    // The first placement's runs (the plot's speed against tilt), the ensemble's onset.
    std::ofstream out(path);
    out << "# tilt_deg speed_mm_s slid adv_deg rec_deg (" << name << ", placement 0)\n";
    std::sort(first_runs.begin(), first_runs.end(),
              [](const TiltRun& a, const TiltRun& b) { return a.tilt < b.tilt; });
    for (const TiltRun& r : first_runs)
      out << r.tilt << " " << 1e3 * r.speed << " " << r.slid << " " << r.adv << " " << r.rec
          << "\n";
    out << "# critical " << alpha_c << " furmidge_k1 " << alpha_f << " sd " << sd << "\n";
  }
}

TEST(SlidingValidation, OnsetOfTheCalibrationCase) {
  // The drop calibration::kRetention was measured on, with the k_ca the curve gives 20 deg.
  onset_case(90, 20, "", kRadius, "sliding_onset.dat");
  // Without hysteresis nothing holds the drop: it slides at the gentlest tilt.
  const TiltRun free = tilt_run(incline_scene(90, 0), 5);
  EXPECT_TRUE(free.slid) << "without hysteresis the drop should slide at 5 deg";
  const std::string path = validation::data_path("sliding_onset.dat");
  if (!path.empty())
    std::ofstream(path, std::ios::app) << "\n\n"
                                       << free.tilt << " " << 1e3 * free.speed << " " << free.slid
                                       << " " << free.adv << " " << free.rec << "\n";
}

TEST(SlidingValidation, RetentionCurveReproduces) {
  // Remeasures calibration::kRetention between its points: at three k_ca (given directly) that
  // the fit did not use, the retention m g sin(alpha_c) / (gamma w) of the 90 deg, 2 mm drop,
  // as the mean over kOnsetPlacements placements (calibration::mean_onset, as every onset row
  // is), against the fitted curve. The curve was fitted to single onsets, which scatter by up
  // to 14 % about it (docs/calibration.md).
  for (float k_ca : {0.25f, 0.42f, 0.57f}) {
    std::vector<calibration::Onset> onsets;
    float gamma = 0;
    for (int p = 0; p < kOnsetPlacements; ++p) {  // placement 0: the single onset of before
      const SceneConfig sc = calibration::incline_experiment_with_k_ca(
          k_ca, LiquidModel::kCohesive, calibration::kInclineResolution, -1.0f, p);
      gamma = sc.fluid.surface_tension;
      std::printf("k_ca %.3f, placement %d:\n", double(k_ca), p);
      onsets.push_back(onset(sc));
      ASSERT_TRUE(onsets.back().bracketed) << "k_ca " << k_ca << ", placement " << p;
    }
    const calibration::OnsetMean m = calibration::mean_onset(onsets, gamma);
    char name[96];
    std::snprintf(name, sizeof name, "k_ca %.3f, onset %.1f deg, mean of %d, sd %.1f deg",
                  double(k_ca), 0.5 * double(m.held + m.slid), m.placements, double(m.sd));
    record({"k_ca curve", name, "retention", m.retention, calibration::kRetention.at(k_ca), 0.20,
            true});
  }
}

TEST(SlidingValidation, OnsetOfALargerDropWithMoreHysteresis) {
  onset_case(90, 25, "", 2.5e-3f, "sliding_large.dat");
}

TEST(SlidingValidation, OnsetBetweenTheAnglesItsCurvesWereMeasuredAt) {
  // 100 deg, between the 90 deg curve and the 105 deg one (calibration::kRetentionAtAngles),
  // neither of which was measured at 100: k_ca from the two blended in angle.
  onset_case(100, 20, "", kRadius, "sliding_100.dat");
}

TEST(SlidingValidation, OnsetBelow90Deg) {
  // 80 deg, between the 70 deg curve (calibration::kRetentionAtAngles) and the 90 deg one,
  // neither measured at 80: below 90 deg, as on glass or a wet paint.
  onset_case(80, 20, "", kRadius, "sliding_80.dat");
}

TEST(SlidingValidation, OnsetAt110DegBetweenTheCurvesResolutions) {
  // 110 deg at R/s 5.55 (about 716 particles), between the two resolutions its k_ca curves were
  // measured at (5.3 and 5.8), neither of them: k_ca from the two, interpolated in log(R/s).
  onset_case(110, 20, "", kRadius, "sliding_110.dat", 5.55f);
}

TEST(SlidingValidation, OnsetOnPtfeByItsPublishedAngles) {
  // PTFE's 110 deg is above the 54-109 deg a 500-particle drop reaches, and its 26 deg of
  // hysteresis above what k_ca holds at R/s 5.4 and finer: the case runs at R/s 5.3 (624
  // particles), within both (docs/calibration.md, materials). Its k_ca comes from the 110 deg
  // curve measured on this very drop, so the critical tilt checks that curve's reproduction
  // rather than its transfer; Furmidge's k from the drop's own angles is independent of it.
  onset_case(0, 0, "ptfe", kRadius, "sliding_ptfe.dat", 5.3f);
}

/// How many placements each tilt of a kinetic sweep is the mean of. A single sliding drop's
/// advancing - receding moves by several degrees with where it stands on the plate's boundary
/// lattice and with its constants in the last digits (four single sweeps of the relaxing liquid
/// passed 5, 7, 8 and 5 of their 13 same-tilt rows, two of them on beta 1e-5 apart), as a single
/// onset does; the sweep is a mean as the onset rows are.
constexpr int kSweepPlacements = kOnsetPlacements;

/// The runs of one k_ca at one tilt, one per placement, and the means of those that slid.
struct SweepPoint {
  std::vector<TiltRun> runs;
  int slid = 0;
  double speed = 0, hysteresis = 0;  ///< means over the sliding runs: [m/s], adv - rec [deg]
  double k_ca = 0;
  float tilt = 0;
};

SweepPoint sweep_point(float theta, float hysteresis_deg, LiquidModel liquid, float tilt) {
  SweepPoint pt;
  pt.tilt = tilt;
  for (int p = 0; p < kSweepPlacements; ++p) {
    const TiltRun r = tilt_run(
        incline_scene(theta, hysteresis_deg, kRadius, calibration::kInclineResolution, liquid, p),
        tilt);
    pt.k_ca = r.k_ca;
    pt.runs.push_back(r);
    if (!r.slid) continue;
    ++pt.slid;
    pt.speed += r.speed;
    pt.hysteresis += r.adv - r.rec;
  }
  if (pt.slid > 0) {
    pt.speed /= pt.slid;
    pt.hysteresis /= pt.slid;
  }
  return pt;
}

/// The kinetic model's sweep: the 2 mm drop of `liquid` at static angle `theta`, for k_ca 0 and
/// the k_ca of each of two hysteresis values, at seven tilts (15-45 deg; the drop without the
/// term also at 5 and 10 deg, slower), each at kSweepPlacements placements: the sliding drops'
/// mean advancing - receding against their mean speed, written to `data_name` for the plot.
/// Two comparisons, one-sided rows of at least 5 deg:
///  - at the same tilt, the mean over the placements that slid with k_ca > 0 against the mean
///    without the term (the case naming both mean speeds), and more k_ca slows the drop;
///  - at the same speed: each sliding drop with k_ca > 0 whose speed lies within those of the
///    drops without the term, against the least-squares line of their advancing - receding over
///    speed (every placement a point) at that speed; a row per k_ca and tilt, the mean over its
///    placements. The same tilt sets a slow kinetic drop beside a fast free one, and a faster
///    drop has more dynamic hysteresis of its own; at the same speed only the term differs.
void kinetic_sweep(LiquidModel liquid, float theta, const float (&hysteresis)[2],
                   const std::string& tag, const std::string& data_name) {
  const std::vector<float> tilts{15, 20, 25, 30, 35, 40, 45};
  const float h3[] = {0, hysteresis[0], hysteresis[1]};
  const std::size_t nt = tilts.size();
  std::vector<SweepPoint> points;  // nt per k_ca, in the order of h3
  for (float h : h3)
    for (float t : tilts) points.push_back(sweep_point(theta, h, liquid, t));
  // The drop without the term at gentler tilts too, so that its speeds reach down towards the
  // kinetic drops' (each of those is held to a crawl at 15-20 deg).
  std::vector<SweepPoint> free_points;
  for (float t : {5.0f, 10.0f}) free_points.push_back(sweep_point(theta, 0, liquid, t));
  free_points.insert(free_points.end(), points.begin(), points.begin() + std::ptrdiff_t(nt));
  const std::string path = validation::data_path(data_name);
  if (!path.empty()) {
    std::ofstream out(path);
    for (std::size_t hi = 0; hi < 3; ++hi) {
      out << "# k_ca " << points[nt * hi].k_ca << " (hysteresis " << h3[hi]
          << " deg): tilt_deg speed_mm_s adv_minus_rec_deg slid (means over the "
          << kSweepPlacements
          << " placements that slid, or over all if none did; slid: how many did)\n";
      const std::span<const SweepPoint> block =
          hi == 0 ? std::span<const SweepPoint>(free_points)
                  : std::span<const SweepPoint>(points).subspan(nt * hi, nt);
      for (const SweepPoint& pt : block) {
        double speed = pt.speed, hyst = pt.hysteresis;
        if (pt.slid == 0) {  // a held drop: its mean creep and angles, drawn open
          for (const TiltRun& r : pt.runs) {
            speed += r.speed / double(pt.runs.size());
            hyst += (r.adv - r.rec) / double(pt.runs.size());
          }
        }
        out << pt.tilt << " " << 1e3 * speed << " " << hyst << " " << pt.slid << "\n";
      }
      out << "\n\n";
    }
  }
  int compared = 0;
  for (std::size_t ti = 0; ti < nt; ++ti) {
    const SweepPoint& none = points[ti];
    ASSERT_EQ(none.slid, kSweepPlacements) << "k_ca = 0 slides at " << tilts[ti];
    for (std::size_t hi = 1; hi < 3; ++hi) {
      const SweepPoint& pt = points[nt * hi + ti];
      if (pt.slid == 0) continue;
      ++compared;
      char name[200];
      std::snprintf(name, sizeof name,
                    "%sR 2.0 mm, %.0f deg, k_ca %.2f (%.0f deg), tilt %.0f deg: %.1f vs %.1f mm/s, "
                    "mean of %d that slid of %d vs %d",
                    tag.c_str(), double(theta), pt.k_ca, double(h3[hi]), double(pt.tilt),
                    1e3 * pt.speed, 1e3 * none.speed, pt.slid, kSweepPlacements, none.slid);
      validation::record({"kinetic sweep", name, "adv - rec, with - without",
                          pt.hysteresis - none.hysteresis, 5.0, 0.0, false, "°", true});
      EXPECT_LT(pt.speed, none.speed) << "k_ca " << pt.k_ca << " at " << pt.tilt;
    }
  }
  EXPECT_GE(compared, 6) << "too few of the kinetic drops slid to compare";

  // At the same speed: the line through the free drops' advancing - receding over speed (each
  // sliding placement a point), used only within their speeds (no extrapolation).
  std::vector<double> v, d;
  for (const SweepPoint& pt : free_points)
    for (const TiltRun& r : pt.runs)
      if (r.slid) {
        v.push_back(r.speed);
        d.push_back(r.adv - r.rec);
      }
  ASSERT_GE(v.size(), 3u) << "too few drops without the term slid to fit a line";
  const double n = double(v.size());
  double sv = 0, sd = 0, svv = 0, svd = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    sv += v[i];
    sd += d[i];
    svv += v[i] * v[i];
    svd += v[i] * d[i];
  }
  const double slope = (n * svd - sv * sd) / (n * svv - sv * sv);
  const double intercept = (sd - slope * sv) / n;
  const double v_min = *std::min_element(v.begin(), v.end());
  const double v_max = *std::max_element(v.begin(), v.end());
  double rms = 0;  // the free drops' scatter about their line
  for (std::size_t i = 0; i < v.size(); ++i)
    rms += std::pow(d[i] - (intercept + slope * v[i]), 2) / n;
  rms = std::sqrt(rms);
  std::printf(
      "  without the term: adv - rec = %.2f + %.4f deg per mm/s, %zu drops, %.1f-%.1f mm/s, "
      "rms %.2f deg about the line\n",
      intercept, slope / 1e3, v.size(), 1e3 * v_min, 1e3 * v_max, rms);
  if (!path.empty())  // for the plot: the line, over the speeds it is used at
    std::ofstream(path, std::ios::app) << "# free line " << intercept << " " << slope / 1e3 << " "
                                       << 1e3 * v_min << " " << 1e3 * v_max << "\n";
  int at_speed = 0;
  for (std::size_t i = nt; i < points.size(); ++i) {
    const SweepPoint& pt = points[i];
    int within = 0;
    double excess = 0, speed = 0;
    for (const TiltRun& r : pt.runs) {
      if (!r.slid || r.speed < v_min || r.speed > v_max) continue;
      ++within;
      excess += (r.adv - r.rec) - (intercept + slope * r.speed);
      speed += r.speed;
    }
    if (within == 0) continue;
    ++at_speed;
    const double hyst = h3[i / nt];
    char name[240];
    std::snprintf(name, sizeof name,
                  "%sR 2.0 mm, %.0f deg, k_ca %.2f (%.0f deg), tilt %.0f deg, %.1f mm/s, mean of "
                  "%d of %d, against the line through %zu drops without (%.0f-%.0f mm/s)",
                  tag.c_str(), double(theta), pt.k_ca, hyst, double(pt.tilt), 1e3 * speed / within,
                  within, kSweepPlacements, v.size(), 1e3 * v_min, 1e3 * v_max);
    validation::record({"kinetic sweep, same speed", name, "adv - rec, with - without",
                        excess / within, 5.0, 0.0, false, "°", true});
  }
  EXPECT_GE(at_speed, 1) << "no kinetic drop slid as fast as the slowest drop without the term ("
                         << 1e3 * v_min << " mm/s)";
}

TEST(SlidingValidation, KineticModelRaisesAdvancingMinusRecedingAtEverySpeed) {
  // The paper's liquid at 90 deg, k_ca for 20 and 25 deg of hysteresis (kRetentionCurves).
  kinetic_sweep(LiquidModel::kCohesive, 90, {20, 25}, "", "kinetic_sweep.dat");
}

TEST(SlidingValidation, KineticModelOnTheRelaxingLiquid) {
  // The relaxing liquid at 120 deg (its kinetic term on every particle near the solid), k_ca
  // for 10 and 20 deg of hysteresis from its 120 deg sliding-onset curve
  // (calibration::kRelaxingRetention), at the 500 particles that curve was measured at.
  kinetic_sweep(LiquidModel::kRelaxing, 120, {10, 20}, "relaxing, ", "kinetic_sweep_relaxing.dat");
}

TEST(SlidingValidation, OnsetOnTheRelaxingLiquid) {
  // The relaxing liquid's sliding onset (its kinetic term on every particle near the solid,
  // calibration::kRelaxingRetention, measured at R/s 4.924 on 110 and 120 deg drops): PTFE by
  // its published angles (110 deg, 26 deg of hysteresis, k_ca from the 110 deg curve: the
  // curve's reproduction on the drop it was measured on), and 115 +- 10 deg, between the two
  // curves' angles (k_ca from both, blended in angle), each at 500 particles.
  onset_case(0, 0, "ptfe", kRadius, "sliding_ptfe_relaxing.dat", calibration::kInclineResolution,
             LiquidModel::kRelaxing);
  onset_case(115, 20, "", kRadius, "sliding_115_relaxing.dat", calibration::kInclineResolution,
             LiquidModel::kRelaxing);
}

TEST(SlidingValidation, OnsetOnTheRelaxingLiquidAtOtherResolutions) {
  // The relaxing liquid's curves at R/s 3.3 (151 particles, the paper's scale): PTFE by its
  // published angles there (k_ca from the 110 deg curve measured at 3.3), and 115 +- 10 deg at
  // R/s 4.0 (268 particles), where no curve was measured in angle or resolution (k_ca from all
  // four, blended in log(R/s) and then in angle).
  // The smaller drops' onsets scatter most with placement, and cost least: eight each.
  onset_case(0, 0, "ptfe", kRadius, "sliding_ptfe_relaxing_33.dat", 3.3f, LiquidModel::kRelaxing,
             8);
  onset_case(115, 20, "", kRadius, "sliding_115_relaxing_40.dat", 4.0f, LiquidModel::kRelaxing, 8);
}

TEST(SlidingValidation, OnsetOnTheLongRangeLiquid) {
  // The long-range liquid's sliding onset (calibration::kLongRangeRetention, measured at R/s
  // 4.924 on 120, 130, 140 and 150 deg drops): 120 +- 10 deg (the 120 deg curve's reproduction on
  // the drop it was measured on) and 135 +- 10 deg (k_ca from the 130 and 140 deg curves,
  // blended in angle), each at 500 particles. PTFE's 110 deg is outside its curves: below about
  // 115 deg this liquid's onset is a switch, not a curve (docs/calibration.md).
  onset_case(120, 20, "", kRadius, "sliding_120_long_range.dat", calibration::kInclineResolution,
             LiquidModel::kLongRange);
  onset_case(135, 20, "", kRadius, "sliding_135_long_range.dat", calibration::kInclineResolution,
             LiquidModel::kLongRange);
}

TEST(SlidingValidation, KineticModelOnTheLongRangeLiquid) {
  // The long-range liquid at 120 deg, k_ca for 10 and 20 deg of hysteresis from its 120 deg
  // curve (calibration::kLongRangeRetention), at the 500 particles that curve was measured at.
  kinetic_sweep(LiquidModel::kLongRange, 120, {10, 20}, "long-range, ",
                "kinetic_sweep_long_range.dat");
}

}  // namespace
}  // namespace shizuku
