// The wetting models against their intended physics:
//  - Abe et al. 2009: the static contact angle grows monotonically with k_ift, from clearly
//    hydrophilic to clearly hydrophobic;
//  - the threshold c: a drop larger than the capillary length ends flatter with it than without;
//  - Sato et al. kinetic contact angle: it acts only on the particles that receive the
//    interfacial tension, opposes their motion, is strongest at the front and back of a moving
//    drop, pins a gently pushed drop and slows a strongly pushed one (scenes/push_left.json),
//    and makes the advancing angle of a pushed 2 mm drop exceed its receding one.
//    The particles that receive the interfacial tension sit at the contact line.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <utility>
#include <vector>

#include "drop_fixture.hpp"
#include "pushed_drop.hpp"
#include "shizuku/calibration.hpp"
#include "shizuku/io/scene_reader.hpp"
#include "shizuku/young_laplace.hpp"
#include "surface_tension/wetted_layer.hpp"
#include "wetting/kinetic_contact_angle.hpp"

namespace shizuku {
namespace {

using testing::DropOnPlate;
using testing::run_until;

/// The angle of the 500-particle drop at 0.15 s: it has settled by then (k_ift -0.3, 0, 0.5
/// and 1.0 gave 53.9, 75.0, 98.3 and 109.8 deg at 0.15 s and 53.9, 75.0, 98.3, 109.2 at 0.3).
float settled_angle(float k_ift) {
  DropOnPlate cfg;
  cfg.wetting.k_ift = k_ift;
  World w(cfg.scene());
  run_until(w, 0.15);
  return w.measure().contact_angle;
}

TEST(Abe2009, ContactAngleGrowsWithKift) {
  const std::vector<float> k{-0.3f, 0.0f, 0.5f, 1.0f};
  std::vector<float> theta;
  for (float ki : k) {
    theta.push_back(settled_angle(ki));
    std::printf("k_ift = %5.2f  ->  contact angle %.1f deg\n", double(ki), double(theta.back()));
  }
  for (std::size_t i = 1; i < theta.size(); ++i)
    EXPECT_GT(theta[i], theta[i - 1] + 3.0f) << "not monotonic at k_ift = " << k[i];
  EXPECT_LT(theta.front(), 65.0f) << "clearly hydrophilic at the low end";
  EXPECT_GT(theta.back(), 105.0f) << "clearly hydrophobic at the high end";
}

TEST(Abe2009, ThresholdFlattensDropsLargerThanTheCapillaryLength) {
  // A 3 mm drop (capillary length of water 2.7 mm) at a coarse spacing.
  DropOnPlate cfg;
  cfg.spacing = 4.0e-4f;
  cfg.particles = 1800;
  cfg.plate_half = 8.0e-3f;
  cfg.plate_thickness = 8.0e-4f;
  // A strong pull: without the threshold every base particle is pulled up and inwards, which
  // works against the adhesion over the whole wetted area (measured at k_ift = 0.5 the two
  // differ by < 1 %, at 1.5 by 13 %).
  cfg.wetting.k_ift = 1.5f;
  ASSERT_GT(cfg.drop_radius(), 2.7e-3f);
  auto height = [&](float c) {
    DropOnPlate run = cfg;
    run.wetting.c = c;
    World w(run.scene());
    run_until(w, 0.15);  // settled: heights 2.635 / 3.057 mm at 0.15 s, 2.631 / 3.055 at 0.3
    const DropMetrics m = w.measure();
    std::printf("c = %4.1f: height %.3g m, footprint %.3g m, %d IFT particles\n", double(c),
                double(m.height), double(m.footprint_radius), w.ift_particle_count());
    return m.height;
  };
  const float with_threshold = height(15.0f);
  const float without = height(0.0f);  // c = 0 disables the threshold
  EXPECT_LT(with_threshold, 0.95f * without);
  // The thresholded puddle's height approaches 2 / kappa sin(theta / 2) (docs/models.md);
  // checked properly by the validation suite (issue #3).
}

/// The push-left scene (the paper's experiment: a 150-particle drop pushed left), optionally
/// with its push or k_ca changed.
SceneConfig push_left(float k_ca, float push = -6.0f) {
  SceneConfig sc = io::load_scene(std::string(SHIZUKU_SOURCE_DIR) + "/scenes/push_left.json");
  sc.solids.at(0).wetting.k_ca = k_ca;
  sc.forces.at(0).acceleration = {push, 0, 0};
  return sc;
}

double centroid_x(const World& w) {
  double x = 0;
  for (float v : w.fluid().x) x += v;
  return x / double(w.fluid().size());
}

/// One push-left run with the drop moved by `shift` spacings along x: checks the kinetic force
/// particle by particle and adds its magnitudes at the front/back and at the sides.
struct KineticSplit {
  double along_sum = 0, side_sum = 0;
  int along_n = 0, side_n = 0;
};
void kinetic_force_split(float shift, KineticSplit& split) {
  SceneConfig sc = push_left(0.04f);
  sc.drops.at(0).center.x += shift * sc.simulation.particle_spacing;
  World w(sc);
  run_until(w, 0.3);  // pushed since t = 0.2
  const float cap =
      sc.solids[0].wetting.k_ca * sc.fluid.surface_tension * sc.simulation.particle_spacing;
  double& along_sum = split.along_sum;
  double& side_sum = split.side_sum;
  int& along_n = split.along_n;
  int& side_n = split.side_n;
  int flagged = 0;
  for (int step = 0; step < 400; ++step) {
    const FluidParticles& f = w.fluid();
    std::vector<float> vx(f.vx), vy(f.vy), vz(f.vz);
    std::vector<uint32_t> id(f.id);
    w.step();
    const DropMetrics m = w.measure(sc.forces[0].acceleration);
    // After the step the arrays are in the order of the step's sort: match by id.
    std::vector<int> before(f.size() + 1000, -1);
    for (std::size_t k = 0; k < id.size(); ++k)
      if (id[k] < before.size()) before[id[k]] = static_cast<int>(k);
    for (std::size_t i = 0; i < f.size(); ++i) {
      const Vec3 fca{f.fca_x[i], f.fca_y[i], f.fca_z[i]};
      const float mag = length(fca);
      if (!(f.flags[i] & kReceivesIft)) {
        EXPECT_EQ(mag, 0.0f) << "kinetic force on a particle without interfacial tension";
        continue;
      }
      ++flagged;
      EXPECT_LE(mag, cap * 1.0001f);
      const int k = before[f.id[i]];
      if (k < 0 || mag == 0) continue;
      const Vec3 v{vx[k], vy[k], vz[k]};
      // A moving particle is resisted against its velocity; one at rest (|v| < kRestSpeed)
      // against the velocity the step's other forces would give it (static friction), which
      // need not be its current one.
      if (length(v) > kinetic_contact_angle::kRestSpeed) {
        EXPECT_LE(dot(fca, v), 1e-12f) << "the resistance must oppose the particle's velocity";
      }
      // Where on the contact line: along the motion (front/back) or at the sides.
      const Vec3 r{f.x[i] - m.centroid.x, 0, f.z[i] - m.centroid.z};
      const float c = std::fabs(dot(normalized(r), Vec3{-1, 0, 0}));
      if (c > 0.8f) along_sum += mag, ++along_n;
      if (c < 0.4f) side_sum += mag, ++side_n;
    }
  }
  ASSERT_GT(flagged, 0);
  // The red particles of the paper's figure: near the solid, few neighbours, and out at the
  // rim of the footprint rather than under the middle of the drop.
  {
    const FluidParticles& f = w.fluid();
    const DropMetrics m = w.measure(sc.forces[0].acceleration);
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (!(f.flags[i] & kReceivesIft)) continue;
      EXPECT_TRUE(f.flags[i] & kNearSolid);
      EXPECT_LT(f.neighbours[i], sc.solids[0].wetting.c);
      const float r = std::hypot(f.x[i] - m.centroid.x, f.z[i] - m.centroid.z);
      EXPECT_GT(r, 0.4f * m.footprint_radius) << "IFT particle under the middle of the drop";
    }
  }
}

TEST(KineticContactAngle, ResistsHardestAtFrontAndBackAndNeverDrives) {
  // The front/back-to-sides ratio of one run is chaotic: the same scene gave 1.12, 2.03, 2.06
  // and 1.61 with the drop moved by 0, +1e-6, -1e-6 and 1e-5 spacings (round-off scale;
  // docs/performance.md). The claim is about the model, not one trajectory: pool three starts.
  KineticSplit split;
  for (float shift : {0.0f, 1e-6f, -1e-6f}) kinetic_force_split(shift, split);
  ASSERT_GT(split.along_n, 0);
  ASSERT_GT(split.side_n, 0);
  const double along = split.along_sum / split.along_n, side = split.side_sum / split.side_n;
  std::printf("kinetic force: front/back mean %.3g N (%d), sides %.3g N (%d)\n", along,
              split.along_n, side, split.side_n);
  EXPECT_GT(along, 1.2 * side);
}

TEST(KineticContactAngle, PinsADropUnderAGentlePushThatSlidesWithoutIt) {
  // Without the kinetic term the gentle push is near the wall's own stick/slip threshold, and
  // whether one trajectory sticks is chaotic: moving the drop by 1e-6 spacing (round-off
  // scale) turned a 5.8 mm slide into 0.02 mm in the code before the vectorised passes, and
  // the other way round after them (docs/performance.md). So three starts: the kinetic term
  // must pin every one, and the free drop must slide in the median one. The push starts at
  // 0.2 s; over its first 0.2 s the free starts moved 2.9, 3.9 and 0.016 mm (4.4, 6.1, 0.016
  // by 0.5 s), the pinned ones under 0.005 mm.
  auto moved = [](float k_ca, float shift) {
    SceneConfig sc = push_left(k_ca, -3.0f);
    sc.drops.at(0).center.x += shift * sc.simulation.particle_spacing;
    World w(sc);
    run_until(w, 0.2);
    const double x0 = centroid_x(w);
    run_until(w, 0.4);
    return x0 - centroid_x(w);
  };
  std::vector<double> free;
  for (float shift : {0.0f, 1e-6f, -1e-6f}) {
    const double pinned = moved(0.04f, shift);
    free.push_back(moved(0.0f, shift));
    std::printf(
        "3 m/s^2 push for 0.2 s, start moved %g s: %.3g m with k_ca = 0.04, %.3g m without\n",
        double(shift), pinned, free.back());
    EXPECT_LT(std::fabs(pinned), 2e-4);  // less than a spacing
  }
  std::sort(free.begin(), free.end());
  EXPECT_GT(free[1], 2e-3) << "the free drop slides (median of three starts)";
}

TEST(KineticContactAngle, SlowsTheDropInThePushLeftExperiment) {
  auto speed = [](float k_ca) {
    World w(push_left(k_ca));
    run_until(w, 0.25);
    const double x0 = centroid_x(w);
    run_until(w, 0.45);
    return (x0 - centroid_x(w)) / 0.2;
  };
  const double with = speed(0.04f), without = speed(0.0f);
  std::printf("push-left speed: %.3g m/s with k_ca = 0.04, %.3g m/s without\n", with, without);
  EXPECT_GT(with, 0.002) << "with k_ca = 0.04 the drop still slides under 6 m/s^2";
  EXPECT_LT(with, 0.6 * without);
}

TEST(KineticContactAngle, SplitsTheAnglesOfAPushedTwoMillimetreDrop) {
  // The paper's claim, on a drop large enough to show it: the incline sweep's 2 mm, 90 deg drop
  // (500 particles), pushed along a flat plate at 6 m/s^2, with the k_ca of 20 deg of
  // hysteresis against none, at two of the validation ensemble's six starts
  // (KineticHysteresisValidation.FlatPushOfTheInclineSweepsDrop, where the term reads 34-49 deg
  // of advancing - receding while pushed and the free drop -4 to 29 deg; with - without at
  // these two starts 15.4 and 43.6 deg). Each start must pass the ensemble's 5 deg threshold
  // on its own. The 150-particle push-left drop could not: carrying a 6 m/s^2 push at its
  // contact line needs only ~3 deg of split (docs/models.md).
  const float k_ca = calibration::k_ca_for(90, 20);
  for (const int start : {0, 1}) {
    const float ox = testing::kStartOffsets[start][0], oz = testing::kStartOffsets[start][1];
    SceneConfig sc = testing::flat_push_scene();
    const float s = sc.simulation.particle_spacing;
    sc.drops[0].center.x = ox * s, sc.drops[0].center.z = oz * s;
    sc.solids[0].wetting.k_ca = k_ca;
    const testing::Hysteresis with = testing::pushed_hysteresis(sc);
    sc.solids[0].wetting.k_ca = 0;
    const testing::Hysteresis without = testing::pushed_hysteresis(sc);
    std::printf(
        "start (%.1f, %.1f) s: adv - rec while pushed %.1f deg at %.1f mm/s with k_ca %.2f, "
        "%.1f deg at %.1f mm/s without\n",
        double(ox), double(oz), with.moving, 1e3 * with.speed, double(k_ca), without.moving,
        1e3 * without.speed);
    ASSERT_TRUE(with.slid() && without.slid()) << "both drops slide under 6 m/s^2";
    EXPECT_FALSE(with.near_end || without.near_end) << "the plate is too short for the push";
    EXPECT_GE(with.moving - without.moving, 5.0) << "start (" << ox << ", " << oz << ")";
    EXPECT_LT(with.speed, 0.5 * without.speed) << "the term slows the drop";
  }
}

TEST(ContactAngleTable, DegreesMapToKiftAndOutOfRangeIsRefused) {
  DropOnPlate cfg;
  SceneConfig sc = cfg.scene();
  const calibration::Table& table = calibration::shipped();
  const float res = calibration::scene_resolution(sc);
  // A table row on its resolution's running maximum (the curve the inverse uses) is reproduced
  // exactly at its own resolution.
  std::vector<calibration::Point> rising;
  for (const calibration::Point& p : table.points)
    if (std::fabs(p.resolution - res) < 1e-3f && (rising.empty() || p.angle > rising.back().angle))
      rising.push_back(p);
  ASSERT_GE(rising.size(), 3u) << "the scene's resolution " << res << " is a table resolution";
  const calibration::Point row = rising[rising.size() / 2];
  sc.solids[0].wetting.contact_angle_deg = row.angle;
  {
    World w(sc);
    EXPECT_NEAR(w.scene().solids[0].wetting.k_ift, row.value, 1e-4f);
  }
  // Larger angles need a larger k_ift.
  float last = -1e9f;
  for (float deg = 60; deg <= 100; deg += 10) {
    sc.solids[0].wetting.contact_angle_deg = deg;
    World w(sc);
    EXPECT_GT(w.scene().solids[0].wetting.k_ift, last) << deg;
    last = w.scene().solids[0].wetting.k_ift;
  }
  sc.solids[0].wetting.contact_angle_deg = 150.0f;
  const std::string msg = validate(sc);
  EXPECT_NE(msg.find("solids[0].wetting.contact_angle_deg"), std::string::npos) << msg;
  EXPECT_NE(msg.find("calibrated range"), std::string::npos) << msg;
}

// Placements: the calibration drop at other spots of the boundary lattice (cell s / 2), all
// distinct, placement 0 the centre (the single-placement table is the one before placements).
TEST(ContactAngleTable, PlacementsSpreadTheDropOverOneBoundaryCell) {
  EXPECT_EQ(calibration::placement_offset(0), std::make_pair(0.0f, 0.0f));
  std::vector<std::pair<float, float>> seen;
  for (int p = 0; p < 16; ++p) {
    const auto o = calibration::placement_offset(p);
    EXPECT_GE(o.first, 0.0f);
    EXPECT_LT(o.first, 0.5f);
    EXPECT_GE(o.second, 0.0f);
    EXPECT_LT(o.second, 0.5f);
    for (const auto& q : seen)
      EXPECT_GT(std::hypot(o.first - q.first, o.second - q.second), 0.02f) << "placement " << p;
    seen.push_back(o);
  }
  const SceneConfig a = calibration::experiment(3.3f, 0.25f, 0.9f, 15.0f, 0);
  const SceneConfig b = calibration::experiment(3.3f, 0.25f, 0.9f, 15.0f, 3);
  const float s = a.simulation.particle_spacing;
  const auto o3 = calibration::placement_offset(3);
  EXPECT_EQ(a.drops[0].center.x, 0.0f);
  EXPECT_FLOAT_EQ(b.drops[0].center.x, o3.first * s);
  EXPECT_FLOAT_EQ(b.drops[0].center.z, o3.second * s);
  EXPECT_EQ(a.drops[0].center.y, b.drops[0].center.y);
  const auto [mean, sd] = calibration::mean_and_sd({70.0f, 80.0f, 90.0f});
  EXPECT_FLOAT_EQ(mean, 80.0f);
  EXPECT_FLOAT_EQ(sd, 10.0f);
  EXPECT_EQ(calibration::mean_and_sd({75.0f}).second, 0.0f);
}

TEST(ContactAngleTable, InterpolatesBetweenResolutionsInLogSpace) {
  calibration::Table t = calibration::parse_csv(
      "# two resolutions\nbeta=0.5\nc=12\nresolution,k_ift,angle_deg\n"
      "2,0,60\n2,1,120\n8,0,80\n8,1,140\n");
  EXPECT_FLOAT_EQ(t.beta, 0.5f);
  EXPECT_FLOAT_EQ(t.c, 12.0f);
  EXPECT_NEAR(calibration::value_for(t, 90, 2), 0.5f, 1e-6f);
  EXPECT_NEAR(calibration::value_for(t, 110, 8), 0.5f, 1e-6f);
  // R/s = 4 is halfway in log between 2 and 8: k = (0.5 + 1/6) / 2 for 90 deg.
  EXPECT_NEAR(calibration::value_for(t, 90, 4), 0.5f * (0.5f + 1.0f / 6.0f), 1e-5f);
  const auto [lo, hi] = calibration::angle_range(t, 4);
  EXPECT_NEAR(lo, 70.0f, 1e-4f);
  EXPECT_NEAR(hi, 130.0f, 1e-4f);
  // A drop within 1 % of a table resolution (a drop of a calibrated particle count reads off
  // its nominal R/s by up to 5e-4) takes that row alone, exactly; 2 % off, it interpolates.
  for (float r : {7.93f, 7.9999f, 8.07f}) {
    EXPECT_EQ(calibration::value_for(t, 110, r), calibration::value_for(t, 110, 8)) << r;
    EXPECT_EQ(calibration::angle_range(t, r), calibration::angle_range(t, 8)) << r;
  }
  EXPECT_EQ(calibration::value_for(t, 90, 2.019f), calibration::value_for(t, 90, 2));
  EXPECT_GT(calibration::value_for(t, 110, 7.84f), calibration::value_for(t, 110, 8) + 1e-3f);
  // Round trip through the CSV form.
  const calibration::Table u = calibration::parse_csv(calibration::to_csv(t, "round trip"));
  ASSERT_EQ(u.points.size(), t.points.size());
  EXPECT_FLOAT_EQ(u.points[3].angle, 140.0f);
  EXPECT_THROW(calibration::parse_csv("resolution,k_ift,angle_deg\n2,0\n"), std::invalid_argument);
  EXPECT_THROW(calibration::parse_csv("nonsense\n"), std::invalid_argument);
}

TEST(ContactAngleTable, TableSaysWhichFitMeasuredIt) {
  const std::string rows = "resolution,beta,angle_deg\n4,0.2,140\n4,1,100\n";
  EXPECT_EQ(calibration::parse_csv(rows).fit, calibration::AngleFit::kSphericalCap);
  EXPECT_EQ(calibration::parse_csv("fit=spherical-cap\n" + rows).fit,
            calibration::AngleFit::kSphericalCap);
  calibration::Table t = calibration::parse_csv("# by goniometer\nfit=young-laplace\n" + rows);
  EXPECT_EQ(t.fit, calibration::AngleFit::kYoungLaplace);
  const std::string csv = calibration::to_csv(t, "round trip");
  EXPECT_NE(csv.find("fit=young-laplace\n"), std::string::npos) << csv;
  EXPECT_EQ(calibration::parse_csv(csv).fit, calibration::AngleFit::kYoungLaplace);
  t.fit = calibration::AngleFit::kSphericalCap;  // the default is written as before: no line
  EXPECT_EQ(calibration::to_csv(t, "").find("fit="), std::string::npos);
  try {
    calibration::parse_csv("fit=sphere\n" + rows, "x.csv");
    ADD_FAILURE() << "an unknown fit was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("x.csv, line 1: expected fit=spherical-cap or "
                                         "fit=young-laplace, got 'fit=sphere'"),
              std::string::npos)
        << e.what();
  }
  DropMetrics m;
  m.contact_angle = 100;
  m.young_laplace_angle = 108;
  EXPECT_EQ(calibration::angle_by(m, calibration::AngleFit::kSphericalCap), 100.0f);
  EXPECT_EQ(calibration::angle_by(m, calibration::AngleFit::kYoungLaplace), 108.0f);
  // The relaxing liquid's two tables continue each other: one fit.
  EXPECT_EQ(calibration::shipped_relaxing().fit, calibration::shipped_relaxing_colour().fit);
}

TEST(ContactAngleTable, BetaTableInvertsItsFallingCurve) {
  // A beta table: the angle falls as adhesion grows; noise must not fold the inverse.
  const calibration::Table t = calibration::parse_csv(
      "c=15\nresolution,beta,angle_deg\n4,0.2,140\n4,0.6,120\n4,0.8,121\n4,1.0,100\n");
  EXPECT_EQ(t.parameter, calibration::Parameter::kBeta);
  const auto [lo, hi] = calibration::angle_range(t, 4);
  EXPECT_FLOAT_EQ(lo, 100.0f);
  EXPECT_FLOAT_EQ(hi, 140.0f);
  // The noisy 0.8 -> 121 deg makes the curve a running maximum along falling beta: (1.0, 100),
  // (0.8, 121), (0.6, 121), (0.2, 140).
  EXPECT_NEAR(calibration::value_for(t, 110, 4), 1.0f - 0.2f * 10.0f / 21.0f, 1e-5f);
  EXPECT_NEAR(calibration::value_for(t, 130, 4), 0.6f - 0.4f * 9.0f / 19.0f, 1e-5f);
  float last = 10;
  for (float deg = 100; deg <= 140; deg += 2.5f) {  // more angle, less adhesion, never more
    const float b = calibration::value_for(t, deg, 4);
    EXPECT_LE(b, last) << deg;
    last = b;
  }
  const std::string csv = calibration::to_csv(t, "round trip");
  EXPECT_EQ(csv.find("beta="), std::string::npos) << "no k_ift-table beta line: " << csv;
  const calibration::Table u = calibration::parse_csv(csv);
  EXPECT_EQ(u.parameter, calibration::Parameter::kBeta);
  ASSERT_EQ(u.points.size(), 4u);
  EXPECT_FLOAT_EQ(u.points[1].value, 0.6f);
  EXPECT_THROW(calibration::parse_csv("resolution,beta,angle_deg\n4,-0.1,120\n4,1,100\n"),
               std::invalid_argument);
  try {  // a beta table whose angle grows with beta is not one
    calibration::parse_csv("resolution,beta,angle_deg\n4,0.2,100\n4,1,140\n", "x.csv");
    ADD_FAILURE() << "a rising beta curve was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("x.csv, line"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("must fall as beta grows"), std::string::npos) << e.what();
  }
  EXPECT_THROW(calibration::parse_csv("beta=0.9\nresolution,beta,angle_deg\n4,0.2,140\n4,1,100\n"),
               std::invalid_argument);
}

TEST(ContactAngleTable, ColourTableCarriesItsBetaAndFallsWithColour) {
  const calibration::Table t = calibration::parse_csv(
      "beta=0.9\nc=15\nresolution,colour,angle_deg\n4,0,130\n4,1,70\n4,2,40\n");
  EXPECT_EQ(t.parameter, calibration::Parameter::kColour);
  EXPECT_FLOAT_EQ(t.beta, 0.9f);
  const auto [lo, hi] = calibration::angle_range(t, 4);
  EXPECT_FLOAT_EQ(lo, 40.0f);
  EXPECT_FLOAT_EQ(hi, 130.0f);
  EXPECT_NEAR(calibration::value_for(t, 100, 4), 0.5f, 1e-5f);
  const calibration::Table u = calibration::parse_csv(calibration::to_csv(t, "round trip"));
  EXPECT_EQ(u.parameter, calibration::Parameter::kColour);
  EXPECT_FLOAT_EQ(u.beta, 0.9f) << "a colour table keeps the beta it was measured at";
  try {
    calibration::parse_csv("resolution,colour,angle_deg\n4,0,40\n4,1,130\n", "y.csv");
    ADD_FAILURE() << "a rising colour curve was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("must fall as colour grows"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(calibration::parse_csv("resolution,colour,angle_deg\n4,-1,130\n4,1,40\n"),
               std::invalid_argument);
}

TEST(ContactAngleTable, RelaxingLiquidTakesLowAnglesFromTheSolidsColour) {
  // Above the beta table's lowest angle: beta from it, colour 0 (the Akinci normals). Below:
  // the colour table at its fixed beta. The range is the union of the two.
  const FluidConfig fluid = relaxing_liquid();
  const calibration::Table& by_beta = calibration::shipped_relaxing();
  const calibration::Table& by_colour = calibration::shipped_relaxing_colour();
  EXPECT_EQ(by_colour.parameter, calibration::Parameter::kColour);
  EXPECT_FLOAT_EQ(by_colour.beta, calibration::kRelaxingColourBeta);
  for (float res : {4.924f, 9.85f}) {
    const auto [lo, hi] = calibration::relaxing_angle_range(res);
    EXPECT_FLOAT_EQ(lo, calibration::angle_range(by_colour, res).first);
    EXPECT_FLOAT_EQ(hi, calibration::angle_range(by_beta, res).second);
    EXPECT_LE(lo, 45.0f) << "the relaxing liquid reaches 45 deg at R/s " << res;
    EXPECT_GE(hi, 165.0f) << "and 165 deg (beta below 0.3, by the Young-Laplace fit)";
    EXPECT_GT(calibration::value_for(by_beta, 150, res), 0.3f);  // 150 deg: beta about 0.5
    EXPECT_LT(calibration::value_for(by_beta, 150, res), 0.7f);
    const float beta_lo = calibration::angle_range(by_beta, res).first;
    EXPECT_LT(calibration::angle_range(by_colour, res).second, hi);
    EXPECT_GT(calibration::angle_range(by_colour, res).second, beta_lo)
        << "the two tables overlap, so every angle between their ends is reached";
    const calibration::RelaxingWetting high = calibration::relaxing_wetting_for(120, res);
    EXPECT_FLOAT_EQ(high.colour, 0.0f);
    EXPECT_FLOAT_EQ(high.beta, calibration::value_for(by_beta, 120, res));
    // PTFE's 110 deg by beta at every resolution (the beta table's 2.0 row): the colour table's
    // history moved the 4000-particle drops' shapes (docs/calibration.md, validation).
    EXPECT_FLOAT_EQ(calibration::relaxing_wetting_for(110, res).colour, 0.0f) << res;
    const calibration::RelaxingWetting low = calibration::relaxing_wetting_for(60, res);
    EXPECT_FLOAT_EQ(low.beta, calibration::kRelaxingColourBeta);
    EXPECT_FLOAT_EQ(low.colour, calibration::value_for(by_colour, 60, res));
    EXPECT_GT(low.colour, 0.5f);
    float last = 0;
    for (float deg = 100; deg >= lo; deg -= 5) {  // lower angles, more colour
      const calibration::RelaxingWetting m = calibration::relaxing_wetting_for(deg, res);
      EXPECT_GE(m.colour, last) << deg;
      last = m.colour;
    }
  }
  WettingConfig w;
  w.contact_angle_deg = 60;
  ASSERT_EQ(calibration::resolve_degrees(w, fluid, 9.85f, "w"), "");
  EXPECT_FLOAT_EQ(w.colour, calibration::relaxing_wetting_for(60, 9.85f).colour);
  EXPECT_FLOAT_EQ(w.beta, calibration::kRelaxingColourBeta);
  EXPECT_FLOAT_EQ(w.k_ift, 0.0f);
  WettingConfig too_low;
  too_low.contact_angle_deg = 10;
  const std::string e = calibration::resolve_degrees(too_low, fluid, 9.85f, "w");
  EXPECT_NE(e.find("w.contact_angle_deg: 10 deg is outside the calibrated range"),
            std::string::npos)
      << e;
}

TEST(ContactAngleTable, LowColourAnglesAreNotedOnPuddlesOnly) {
  // The relaxing liquid's colour-set angles keep no deposit history (the wetted layer), so a
  // 1 mm drop at 45 deg gets no note; a puddle (Bo 5) whose colour the wetted layer cuts
  // (above 0.7, below about 90 deg) settles steeper (docs/calibration.md), and the run says so,
  // naming the solid and its colour.
  SceneConfig sc = calibration::relaxing_experiment(9.85f, 0.9f, 45.0f, 1.48f);
  EXPECT_TRUE(calibration::wetting_notes(sc).empty()) << "Bo 0.13: no note";
  sc.simulation.particle_spacing = 6.1e-3f / 9.85f;  // the same drop at 6.1 mm: Bo 5
  std::vector<std::string> notes = calibration::wetting_notes(sc);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("solids[0] (plate): colour 1.48 sets an angle below about 90 deg"),
            std::string::npos)
      << notes[0];
  EXPECT_NE(notes[0].find("Bond number 5"), std::string::npos) << notes[0];
  EXPECT_NE(notes[0].find("\"cap_angle_deg\": 20"), std::string::npos) << notes[0];
  sc.solids[0].wetting.colour = 0.91f;  // 75 deg at R/s 9.85: its puddle settled at 83 deg
  EXPECT_EQ(calibration::wetting_notes(sc).size(), 1u);
  sc.solids[0].wetting.colour = 0.65f;  // 90 deg, uncut: its puddle settled at 93.5 deg
  EXPECT_TRUE(calibration::wetting_notes(sc).empty());
  sc.solids[0].wetting.colour = 1.48f;
  sc.solids[0].wetting.model = WettingModel::kNone;  // the wall only repels: colour ignored
  EXPECT_TRUE(calibration::wetting_notes(sc).empty());
  sc.solids[0].wetting.model = WettingModel::kAbe;
  sc.fluid = FluidConfig{};  // the cohesive liquid has no curvature term to read the colour
  EXPECT_TRUE(calibration::wetting_notes(sc).empty());
}

TEST(ContactAngleTable, LargeCohesiveDropsAreNotedAsMissingTheirAngle) {
  // The paper's liquid settles drops of Bond number 0.5 and more tens of degrees off the angle
  // asked (docs/validation.md); the run says so when an angle is asked in degrees.
  SceneConfig sc = calibration::experiment(9.85f, 0.0f, 0.9f, 15.0f);  // a 1 mm drop, Bo 0.13
  sc.solids[0].wetting.contact_angle_deg = 110;
  EXPECT_TRUE(calibration::wetting_notes(sc).empty()) << "a 1 mm drop is not noted";
  sc.simulation.particle_spacing = 2.7e-3f / 9.85f;  // the same drop at 2.7 mm: Bo 0.98
  std::vector<std::string> notes = calibration::wetting_notes(sc);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("solids[0] (plate): a drop of the cohesive liquid this large (R 2.7 mm, "
                          "Bond number 0.98)"),
            std::string::npos)
      << notes[0];
  EXPECT_NE(notes[0].find("\"liquid\": \"relaxing\""), std::string::npos) << notes[0];
  // and points to the liquid that holds these sizes' shapes (at 130 deg within 3 % up to Bo 5)
  EXPECT_NE(notes[0].find("The long-range liquid (\"fluid\": {\"liquid\": \"long_range\"}) "
                          "holds its Young-Laplace shape within 3 % at 130 deg"),
            std::string::npos)
      << notes[0];
  sc.solids[0].wetting.contact_angle_deg = -1;
  sc.solids[0].wetting.material = "ptfe";  // a material is an angle in degrees too
  EXPECT_EQ(calibration::wetting_notes(sc).size(), 1u);
  sc.solids[0].wetting.material.clear();  // k_ift given directly: the user chose the constant
  EXPECT_TRUE(calibration::wetting_notes(sc).empty());
  sc.solids[0].wetting.contact_angle_deg = 110;
  sc.simulation.gravity = {0, 0, 0};  // no gravity: no Bond number
  EXPECT_TRUE(calibration::wetting_notes(sc).empty());
  sc.simulation.gravity = {0, -9.81f, 0};
  sc.fluid = relaxing_liquid();  // the relaxing liquid holds its angle at this size
  EXPECT_TRUE(calibration::wetting_notes(sc).empty());
}

TEST(ContactAngleTable, LongRangePuddlesBelowAbout115DegAreNoted) {
  // The long-range liquid's puddles of lower angles keep their deposit (its 1 mm drops do not):
  // a run notes a drop of Bond number 2 or more whose beta sets less than about 115 deg.
  SceneConfig sc = calibration::relaxing_experiment(9.85f, 4.0f, 110.0f, 0.0f, 0,
                                                    LiquidModel::kLongRange);  // 1 mm: Bo 0.13
  EXPECT_TRUE(calibration::wetting_notes(sc).empty()) << "a 1 mm drop is not noted";
  sc.simulation.particle_spacing = 6.1e-3f / 9.85f;  // the same drop at 6.1 mm: Bo 5
  std::vector<std::string> notes = calibration::wetting_notes(sc);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("solids[0] (plate): beta 4 sets an angle below about 115 deg, and a "
                          "drop of the long-range liquid this large (Bond number 5"),
            std::string::npos)
      << notes[0];
  sc.simulation.settle_time = 0.25f;  // put down gently, as the note advises
  EXPECT_TRUE(calibration::wetting_notes(sc).empty());
  sc.simulation.settle_time = 0;
  sc.solids[0].wetting.beta = 2.0f;  // about 131 deg: its puddles hold the angle
  EXPECT_TRUE(calibration::wetting_notes(sc).empty());
  EXPECT_LT(calibration::value_for(calibration::shipped_long_range(), 115, 9.85f),
            calibration::kLongRangeNoteBeta + 0.2f)
      << "the threshold is about 115 deg";
  EXPECT_GT(calibration::value_for(calibration::shipped_long_range(), 115, 9.85f),
            calibration::kLongRangeNoteBeta - 0.2f);
}

TEST(ContactAngleTable, RelaxingLiquidMapsDegreesToBeta) {
  const FluidConfig fluid = relaxing_liquid();
  const calibration::Table& t = calibration::shipped_relaxing();
  EXPECT_EQ(t.parameter, calibration::Parameter::kBeta);
  const auto [lo, hi] = calibration::angle_range(t, 6.6f);
  EXPECT_LT(lo, 110.0f);
  EXPECT_GT(hi, 130.0f);
  WettingConfig w;
  w.k_ift = 0.4f;
  w.contact_angle_deg = 120;
  ASSERT_EQ(calibration::resolve_degrees(w, fluid, 6.6f, "w"), "");
  EXPECT_FLOAT_EQ(w.beta, calibration::value_for(t, 120, 6.6f));
  EXPECT_FLOAT_EQ(w.k_ift, 0.0f) << "the relaxing liquid's angle comes from beta alone";
  // The same angle on the cohesive liquid is a k_ift at the table's beta.
  WettingConfig c;
  c.contact_angle_deg = 100;
  ASSERT_EQ(calibration::resolve_degrees(c, FluidConfig{}, 6.6f, "w"), "");
  EXPECT_FLOAT_EQ(c.beta, calibration::shipped().beta);
  auto error = [&](WettingConfig x, const FluidConfig& f) {
    return calibration::resolve_degrees(x, f, 6.6f, "solids[0].wetting");
  };
  WettingConfig low;
  low.contact_angle_deg = 10;
  std::string e = error(low, fluid);
  EXPECT_NE(e.find("solids[0].wetting.contact_angle_deg: 10 deg is outside the calibrated range"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("of the relaxing liquid"), std::string::npos) << e;
  // A hysteresis: its sliding onset is measured at R/s 3.3 and 4.924 (kRelaxingRetention), so
  // at 6.6 it is refused with where it holds, and at 4.924 it is a k_ca from those curves.
  WettingConfig hyst = w;
  hyst.hysteresis_deg = 10;
  e = error(hyst, fluid);
  EXPECT_NE(e.find("solids[0].wetting.hysteresis_deg: 10 deg of hysteresis: the relaxing "
                   "liquid's sliding onset is measured at 110 deg at R/s 3.3 and 4.92, 120 deg "
                   "at R/s 3.3 and 4.92, used within 10 deg of those angles and from 10 % below "
                   "an angle's coarsest resolution to as much above its finest; this drop is R/s "
                   "6.6 at 120 deg"),
            std::string::npos)
      << e;
  WettingConfig ptfe;
  ptfe.material = "ptfe";
  e = error(ptfe, fluid);
  EXPECT_NE(e.find("solids[0].wetting.material: 'ptfe' has 26 deg of hysteresis: the relaxing"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("or remove the material and give its static angle, contact_angle_deg 110"),
            std::string::npos)
      << e;
  ASSERT_EQ(calibration::resolve_degrees(ptfe, fluid, 4.924f, "w"), "");
  EXPECT_FLOAT_EQ(ptfe.k_ift, 0.0f);
  EXPECT_FLOAT_EQ(ptfe.k_ca, calibration::k_ca_for(LiquidModel::kRelaxing, 110, 26));
  // cos 97 - cos 123 = 0.423, which 1.065 (1 - exp(-k / 0.623)) holds at k = 0.315
  EXPECT_NEAR(calibration::retention(LiquidModel::kRelaxing, ptfe.k_ca, 110), 0.4227f, 1e-3f);
  EXPECT_NEAR(ptfe.k_ca, 0.315f, 0.002f);
  // Between the two angles, linear; more hysteresis, more k_ca; too much is refused.
  EXPECT_NEAR(calibration::retention(LiquidModel::kRelaxing, 0.3f, 115),
              0.5f * (calibration::retention(LiquidModel::kRelaxing, 0.3f, 110) +
                      calibration::retention(LiquidModel::kRelaxing, 0.3f, 120)),
              1e-6f);
  EXPECT_LT(calibration::k_ca_for(LiquidModel::kRelaxing, 115, 10),
            calibration::k_ca_for(LiquidModel::kRelaxing, 115, 20));
  WettingConfig much = w;
  much.hysteresis_deg = 60;
  e = calibration::resolve_degrees(much, fluid, 4.924f, "w");
  EXPECT_NE(e.find("w.hysteresis_deg: 60 deg around 120 deg is more than the kinetic model holds "
                   "on the relaxing liquid; at most "),
            std::string::npos)
      << e;
  EXPECT_FALSE(calibration::retention_covers(LiquidModel::kRelaxing, 150, 4.924f));
  EXPECT_TRUE(calibration::retention_covers(LiquidModel::kRelaxing, 105, 5.3f));
  // In resolution: each angle's curves at R/s 3.3 and 4.924, used from 10 % below the first to
  // 10 % above the second, and between them linearly in log(R/s).
  EXPECT_TRUE(calibration::retention_covers(LiquidModel::kRelaxing, 120, 3.0f));
  EXPECT_TRUE(calibration::retention_covers(LiquidModel::kRelaxing, 120, 4.0f));
  EXPECT_FALSE(calibration::retention_covers(LiquidModel::kRelaxing, 120, 2.9f));
  EXPECT_FALSE(calibration::retention_covers(LiquidModel::kRelaxing, 120, 5.5f));
  for (const calibration::RetentionAtAngle& m : calibration::kRelaxingRetention)
    EXPECT_FLOAT_EQ(calibration::retention(LiquidModel::kRelaxing, 0.3f, m.angle, m.resolution),
                    m.curve.at(0.3f))
        << m.angle << " deg at R/s " << m.resolution;
  const float mid = std::sqrt(3.3f * 4.924f);  // halfway in log(R/s)
  EXPECT_NEAR(calibration::retention(LiquidModel::kRelaxing, 0.3f, 120, mid),
              0.5f * (calibration::retention(LiquidModel::kRelaxing, 0.3f, 120, 3.3f) +
                      calibration::retention(LiquidModel::kRelaxing, 0.3f, 120, 4.924f)),
              1e-5f);
  EXPECT_FLOAT_EQ(calibration::retention(LiquidModel::kRelaxing, 0.3f, 120, 2.5f),
                  calibration::retention(LiquidModel::kRelaxing, 0.3f, 120, 3.3f))
      << "the nearest curve outside them";
  // At a measured resolution that curve alone, up to its own largest k_ca: 35 deg around 110
  // asks for a retention of 0.565, which the 500-particle curve reaches at k_ca 0.47 (< 0.5)
  // and the 151-particle one not at all (its fit stops at 0.35, retention 0.52); 38 deg (0.61)
  // is beyond both.
  EXPECT_NEAR(calibration::k_ca_for(LiquidModel::kRelaxing, 110, 35, 4.924f), 0.47f, 0.01f);
  EXPECT_TRUE(std::isnan(calibration::k_ca_for(LiquidModel::kRelaxing, 110, 35, 3.3f)));
  EXPECT_TRUE(std::isnan(calibration::k_ca_for(LiquidModel::kRelaxing, 110, 38, 4.924f)));
  ASSERT_EQ(calibration::resolve_degrees(hyst, fluid, 3.3f, "w"), "");
  EXPECT_FLOAT_EQ(hyst.k_ca, calibration::k_ca_for(LiquidModel::kRelaxing, 120, 10, 3.3f));
  EXPECT_NE(hyst.k_ca, calibration::k_ca_for(LiquidModel::kRelaxing, 120, 10, 4.924f));
  FluidConfig other = fluid;
  other.cohesion = 0.7f;
  e = error(w, other);
  EXPECT_NE(e.find("the relaxing liquid's beta table is measured at fluid.cohesion 0.5, "
                   "fluid.curvature 0.19 and fluid.cohesion_range 2, got 0.7, 0.19 and 2 (or "
                   "give beta)"),
            std::string::npos)
      << e;
  FluidConfig weighted;  // the cohesive liquid with other weights: the k_ift table does not hold
  weighted.cohesion = 0.5f;
  e = error(c, weighted);
  EXPECT_NE(e.find("the cohesive liquid's k_ift table is measured at fluid.cohesion 1, "
                   "fluid.curvature 0 and fluid.cohesion_range 2, got 0.5, 0 and 2"),
            std::string::npos)
      << e;
  // Both tables are measured with the cohesion reaching the kernel's h = 2 s.
  FluidConfig longer;
  longer.cohesion_range = 3;
  e = error(c, longer);
  EXPECT_NE(e.find("fluid.cohesion_range 2, got 1, 0 and 3 (give k_ift and beta"),
            std::string::npos)
      << e;
  other = fluid;
  other.cohesion_range = 2.5f;
  e = error(w, other);
  EXPECT_NE(e.find("fluid.cohesion_range 2, got 0.5, 0.19 and 2.5 (or give beta)"),
            std::string::npos)
      << e;
  WettingConfig none = w;
  none.model = WettingModel::kNone;
  EXPECT_NE(error(none, fluid).find("none model"), std::string::npos);
}

TEST(ContactAngleTable, LongRangeLiquidMapsDegreesToBeta) {
  const FluidConfig fluid = long_range_liquid();
  const calibration::Table& t = calibration::shipped_long_range();
  EXPECT_EQ(&calibration::shipped_for(LiquidModel::kLongRange), &t);
  EXPECT_EQ(t.parameter, calibration::Parameter::kBeta);
  EXPECT_EQ(t.fit, calibration::AngleFit::kYoungLaplace);
  const auto [lo, hi] = calibration::liquid_angle_range(LiquidModel::kLongRange, 6.6f);
  EXPECT_LT(lo, 95.0f);
  EXPECT_GT(hi, 145.0f);
  WettingConfig w;
  w.k_ift = 0.4f;
  w.contact_angle_deg = 120;
  ASSERT_EQ(calibration::resolve_degrees(w, fluid, 6.6f, "w"), "");
  EXPECT_FLOAT_EQ(w.beta, calibration::value_for(t, 120, 6.6f));
  EXPECT_GT(w.beta, calibration::value_for(calibration::shipped_relaxing(), 120, 6.6f))
      << "its adhesion is scaled with its cohesion (weight 2.2)";
  EXPECT_FLOAT_EQ(w.k_ift, 0.0f) << "its angle comes from beta alone";
  WettingConfig akinci = w;  // beta is Akinci's adhesion: that model takes the angle too
  akinci.model = WettingModel::kAkinci;
  EXPECT_EQ(calibration::resolve_degrees(akinci, fluid, 6.6f, "w"), "");
  auto error = [&fluid](WettingConfig x, const FluidConfig& f) {
    return calibration::resolve_degrees(x, f, 6.6f, "w");
  };
  // A hysteresis: its sliding onset is measured at 500 particles (kLongRangeRetention), so at
  // R/s 6.6 it is refused with where it holds.
  WettingConfig hyst;
  hyst.contact_angle_deg = 120;
  hyst.hysteresis_deg = 10;
  EXPECT_NE(error(hyst, fluid)
                .find("w.hysteresis_deg: 10 deg of hysteresis: the long_range liquid's sliding "
                      "onset is measured at 120 deg at R/s 4.92, 130 deg at R/s 4.92, 140 deg "
                      "at R/s 4.92, 150 deg at R/s 4.92, used within 5 deg of those angles"),
            std::string::npos)
      << error(hyst, fluid);
  WettingConfig ptfe;
  ptfe.material = "ptfe";
  EXPECT_NE(error(ptfe, fluid).find("or remove the material and give its static angle"),
            std::string::npos)
      << error(ptfe, fluid);
  WettingConfig low;
  low.contact_angle_deg = 40;
  const std::string e = error(low, fluid);
  EXPECT_NE(e.find("outside the calibrated range"), std::string::npos) << e;
  EXPECT_NE(e.find("of the long_range liquid (or give beta instead of an angle)"),
            std::string::npos)
      << e;
  FluidConfig shorter = fluid;  // its table holds at range 3 only
  shorter.cohesion_range = 2;
  EXPECT_NE(error(w, shorter)
                .find("the long_range liquid's beta table is measured at "
                      "fluid.cohesion 2.2, fluid.curvature 0 and "
                      "fluid.cohesion_range 3, got 2.2, 0 and 2 (or give beta)"),
            std::string::npos)
      << error(w, shorter);
}

TEST(ContactAngleTable, LongRangeHysteresisMapsToKcaByItsSlidingOnsetCurves) {
  const LiquidModel lr = LiquidModel::kLongRange;
  const FluidConfig fluid = long_range_liquid();
  EXPECT_EQ(calibration::retention_curves(lr).data(), calibration::kLongRangeRetention);
  // At a measured angle and resolution, its curve alone.
  for (const calibration::RetentionAtAngle& m : calibration::kLongRangeRetention)
    EXPECT_FLOAT_EQ(calibration::retention(lr, 0.2f, m.angle, m.resolution), m.curve.at(0.2f))
        << m.angle;
  // At 120 deg the retention grows linearly with k_ca over the measured range (the fit's scale
  // at its bound), about 2.8 k_ca; at 140 deg it saturates.
  EXPECT_NEAR(calibration::retention(lr, 0.2f, 120), 2 * calibration::retention(lr, 0.1f, 120),
              0.01f);
  EXPECT_NEAR(calibration::retention(lr, 0.2f, 120), 0.55f, 0.03f);
  EXPECT_LT(calibration::retention(lr, 0.2f, 140),
            2 * calibration::retention(lr, 0.1f, 140) - 0.02f);
  // 125 +- 10 deg at 500 particles: beta from the long-range table, k_ift 0, and the k_ca whose
  // retention (cos 115 - cos 135 = 0.2845), halfway between the 120 and 130 deg curves, is that.
  WettingConfig between;
  between.contact_angle_deg = 125;
  between.hysteresis_deg = 20;
  ASSERT_EQ(calibration::resolve_degrees(between, fluid, 4.924f, "w"), "");
  EXPECT_FLOAT_EQ(between.k_ift, 0.0f);
  EXPECT_FLOAT_EQ(between.beta,
                  calibration::value_for(calibration::shipped_long_range(), 125, 4.924f));
  EXPECT_FLOAT_EQ(between.k_ca, calibration::k_ca_for(lr, 125, 20, 4.924f));
  EXPECT_NEAR(calibration::retention(lr, between.k_ca, 125, 4.924f), 0.2845f, 1e-3f);
  EXPECT_NEAR(calibration::retention(lr, 0.2f, 125, 4.924f),
              0.5f * (calibration::retention(lr, 0.2f, 120, 4.924f) +
                      calibration::retention(lr, 0.2f, 130, 4.924f)),
              1e-6f);
  // PTFE's 110 deg is more than 5 deg from a measured angle: there the drop's onset is a
  // switch, not a curve (calibration.md), so its hysteresis is refused, with what to do.
  WettingConfig ptfe;
  ptfe.material = "ptfe";
  std::string e = calibration::resolve_degrees(ptfe, fluid, 4.924f, "w");
  EXPECT_NE(e.find("w.material: 'ptfe' has 26 deg of hysteresis: the long_range liquid's sliding "
                   "onset is measured at 120 deg"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("this drop is R/s 4.92 at 110 deg"), std::string::npos) << e;
  // A superhydrophobic coating (155 deg, 8 deg: cos 151 - cos 159 = 0.059) is within 5 deg of
  // the 150 deg curve, 0.706 (1 - exp(-k / 0.563)): k_ca 0.049.
  WettingConfig coating;
  coating.material = "superhydrophobic";
  ASSERT_EQ(calibration::resolve_degrees(coating, fluid, 4.924f, "w"), "");
  EXPECT_NEAR(coating.k_ca, 0.049f, 0.002f);
  // More hysteresis, more k_ca; beyond what the curves hold, refused with the most they hold.
  EXPECT_LT(calibration::k_ca_for(lr, 120, 10), calibration::k_ca_for(lr, 120, 20));
  WettingConfig much;
  much.contact_angle_deg = 120;
  much.hysteresis_deg = 70;
  e = calibration::resolve_degrees(much, fluid, 4.924f, "w");
  EXPECT_NE(e.find("w.hysteresis_deg: 70 deg around 120 deg is more than the kinetic model holds "
                   "on the long_range liquid; at most "),
            std::string::npos)
      << e;
  const float most = calibration::max_hysteresis_deg(lr, 120, 4.924f);
  EXPECT_GT(most, 30.0f);
  EXPECT_LT(most, 70.0f);
  // Where it holds: within 5 deg of a measured angle, from 10 % below to 10 % above 500
  // particles.
  EXPECT_TRUE(calibration::retention_covers(lr, 115, 4.924f));
  EXPECT_FALSE(calibration::retention_covers(lr, 114, 4.924f));
  EXPECT_TRUE(calibration::retention_covers(lr, 155, 4.924f));
  EXPECT_FALSE(calibration::retention_covers(lr, 156, 4.924f));
  EXPECT_TRUE(calibration::retention_covers(lr, 120, 5.4f));
  EXPECT_FALSE(calibration::retention_covers(lr, 120, 3.3f));
  EXPECT_FALSE(calibration::retention_covers(lr, 120, 6.6f));
}

/// The relaxing (or `liquid`'s) calibration drop (500 particles) asked for `angle_deg`, settled
/// from each cap of calibration::kRelaxingCaps; `colour`, if given, gets the solid's resolved
/// colour.
std::array<float, 2> settled_from_both_caps(float angle_deg, float* colour = nullptr,
                                            LiquidModel liquid = LiquidModel::kRelaxing) {
  std::array<float, 2> settled{};
  for (int i = 0; i < 2; ++i) {
    SceneConfig sc = calibration::relaxing_experiment(4.924f, 0.0f, calibration::kRelaxingCaps[i],
                                                      0.0f, 0, liquid);
    sc.solids[0].wetting.contact_angle_deg = angle_deg;
    World w(sc);
    if (colour) *colour = w.scene().solids[0].wetting.colour;
    testing::run_until(w, sc.simulation.duration);
    // by the fit the table was measured with: the angle the table promises
    settled[std::size_t(i)] =
        calibration::angle_by(w.measure(), calibration::shipped_for(liquid).fit);
    std::printf("from a %.0f deg cap: %.1f deg\n", double(calibration::kRelaxingCaps[i]),
                double(settled[std::size_t(i)]));
  }
  return settled;
}

TEST(RelaxingLiquid, SettlesToItsAngleFromEitherCap) {
  // 500 particles (R/s 4.924), 120 deg asked: deposited as a 45 deg cap and as a 110 deg cap,
  // the relaxing liquid settles near the asked angle from both. The cohesive liquid keeps what
  // its spreading left (46 and 83 deg for 75 asked at R/s 6.6), and so do the relaxing weights
  // on the cohesive wall (78 and 99 deg on beta 0.9; docs/models.md). Single runs are chaotic
  // at the +-4 deg level (the table's beta 0.7 gives 120.9 and 121.1, beta 0.72 gives 120.8 and
  // 113.7), hence the tolerances.
  const std::array<float, 2> settled = settled_from_both_caps(120);
  EXPECT_NEAR(settled[0], 120.0f, 7.5f);
  EXPECT_NEAR(settled[1], 120.0f, 7.5f);
  EXPECT_NEAR(settled[0], settled[1], 10.0f) << "the settled angle does not depend on the deposit";
}

TEST(LongRangeLiquid, SettlesToItsAngleFromEitherCap) {
  // The long-range liquid's table at 500 particles, 110 deg asked (a beta between its table's
  // rows), put down as caps of 45 and 110 deg: both settle near it (its table's two caps agree
  // within 4 deg at 500 particles from beta 1.5 on; docs/calibration.md).
  const std::array<float, 2> settled =
      settled_from_both_caps(110, nullptr, LiquidModel::kLongRange);
  EXPECT_NEAR(settled[0], 110.0f, 5.0f);
  EXPECT_NEAR(settled[1], 110.0f, 5.0f);
  EXPECT_NEAR(settled[0], settled[1], 5.0f) << "the settled angle does not depend on the deposit";
}

TEST(RelaxingLiquid, SolidsColourEntersTheNormalsLinearly) {
  // Akinci's normal n_i = h sum_j (m_j / rho_j) grad W_ij points into the liquid, and on a
  // solid of colour 0 (fluid only) a particle resting on the plate has one as large as a free
  // surface's. The solid's colour adds colour * h sum_b (Psi_b / rho0) grad W_ib: the normal
  // under the middle of a drop shrinks linearly with it and changes sign near colour 0.7 (the
  // boundary volumes over-count a flat wall's colour gradient by about 40 %: colour 1 gives
  // -0.4 of what colour 0 gives); the free surface's normal at the apex is left as it was.
  auto normals = [](float colour, WettingModel model = WettingModel::kAbe) {
    SceneConfig sc = calibration::relaxing_experiment(4.924f, 0.9f, 45.0f, colour);
    sc.solids[0].wetting.model = model;
    World w(sc);
    w.step(1e-6f);
    const FluidParticles& f = w.fluid();
    const float s = sc.simulation.particle_spacing;
    const float y0 = *std::min_element(f.y.begin(), f.y.end());
    const float y1 = *std::max_element(f.y.begin(), f.y.end());
    double bottom = 0, top = 0;
    int nb = 0, nt = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (std::hypot(f.x[i], f.z[i]) > 3 * s) continue;  // under the apex
      if (f.y[i] < y0 + 0.5f * s) bottom += f.ny[i], ++nb;
      if (f.y[i] > y1 - 0.5f * s) top += f.ny[i], ++nt;
    }
    return std::pair<double, double>{bottom / std::max(nb, 1), top / std::max(nt, 1)};
  };
  const auto [bottom0, top0] = normals(0.0f);
  const auto [bottom_half, top_half] = normals(0.5f);
  const auto [bottom1, top1] = normals(1.0f);
  std::printf("n_y under the apex: %.3f / %.3f / %.3f (colour 0 / 0.5 / 1); at the apex %.3f\n",
              bottom0, bottom_half, bottom1, top0);
  EXPECT_GT(bottom0, 0.5) << "colour 0: the plate is a free surface to the normals";
  EXPECT_LT(top0, -0.5);
  EXPECT_NEAR(bottom_half, 0.5 * (bottom0 + bottom1), 1e-4);
  const double zero = bottom0 / (bottom0 - bottom1);  // the colour where it vanishes
  EXPECT_GT(zero, 0.55);
  EXPECT_LT(zero, 0.85);
  EXPECT_NEAR(top1, top0, 1e-6) << "the apex is beyond the wall's reach";
  EXPECT_NEAR(top_half, top0, 1e-6);
  // model none: the wall only repels, so its colour does not wet either
  EXPECT_EQ(normals(1.0f, WettingModel::kNone).first, normals(0.0f, WettingModel::kNone).first);
}

TEST(RelaxingLiquid, ColouredSolidSettlesToALowAngleFromEitherCap) {
  // 60 deg asked (below the beta table: the colour table at beta 0.9), 500 particles,
  // deposited as a 45 and as a 110 deg cap: both settle near 60, and near each other, within
  // the spread the colour table measured between its two caps (up to 6.8 deg; 6.1 at colour
  // 1.25 and R/s 4.92, next to this drop's 1.30): single runs are chaotic (60.4 / 56.6 when
  // written, 62.4 / 57.3 without fused multiply-adds).
  float colour = 0;
  const std::array<float, 2> settled = settled_from_both_caps(60, &colour);
  EXPECT_GT(colour, 0.5f);
  EXPECT_NEAR(settled[0], 60.0f, 6.0f);
  EXPECT_NEAR(settled[1], 60.0f, 6.0f);
  EXPECT_NEAR(settled[0], settled[1], 7.0f) << "the settled angle does not depend on the deposit";
}

TEST(WettedLayer, ShareIsFullInTheFirstLayerNoneInTheThirdAndScalesWithColour) {
  // c_i = a(colour) S(d / s): the first layer (1.0-1.1 s above the plate) fully, the second
  // (1.9-2.0 s) by about half, the third (2.8-2.9 s) not; smooth and monotonic between. a rises
  // from 0 at colour 0.7 (where the colour cancels a flat wall's normal) to 1 at colour 1.2.
  using wetted_layer::share;
  EXPECT_FLOAT_EQ(share(0.0f, 1.2f), 1.0f);
  EXPECT_FLOAT_EQ(share(1.05f, 1.2f), 1.0f);
  EXPECT_FLOAT_EQ(share(1.5f, 1.2f), 1.0f);
  EXPECT_NEAR(share(2.0f, 1.2f), 0.5f, 1e-6f);
  EXPECT_GT(share(1.95f, 1.2f), 0.5f);
  EXPECT_FLOAT_EQ(share(2.5f, 1.2f), 0.0f);
  EXPECT_FLOAT_EQ(share(2.85f, 1.2f), 0.0f);
  float last = 1;
  for (float d = 1.4f; d <= 2.6f; d += 0.01f) {
    EXPECT_LE(share(d, 1.2f), last) << d;
    EXPECT_LT(last - share(d, 1.2f), 0.02f) << "no jump at " << d;  // slope at most 1.5 per s
    last = share(d, 1.2f);
  }
  EXPECT_FLOAT_EQ(share(1.0f, 0.0f), 0.0f) << "colour 0 (the beta table) is not cut";
  EXPECT_FLOAT_EQ(share(1.0f, 0.5f), 0.0f) << "nor a colour that leaves the wall's normal as it is";
  EXPECT_FLOAT_EQ(share(1.0f, 0.7f), 0.0f);
  EXPECT_NEAR(share(1.0f, 0.95f), 0.5f, 1e-6f);
  EXPECT_NEAR(share(2.0f, 0.95f), 0.25f, 1e-6f);
  EXPECT_FLOAT_EQ(share(1.0f, 1.78f), 1.0f) << "from colour 1.2 on the layer is cut fully";
  last = 0;
  for (float colour = 0.0f; colour <= 2.0f; colour += 0.01f) {
    EXPECT_GE(share(1.0f, colour), last) << colour;
    EXPECT_LT(share(1.0f, colour) - last, 0.021f) << "no jump at colour " << colour;
    last = share(1.0f, colour);
  }
}

TEST(RelaxingLiquid, LowAngleHasNoHistoryAt1200Particles) {
  // 45 deg asked (the colour table: colour 1.48 at R/s 6.6), the 1 mm drop of 1204 particles
  // deposited over-spread (a 25 deg cap) and under-spread (a 70 deg cap), 0.15 s. Without the
  // wetted layer's cut of the curvature term the over-spread drop stopped at a receding end
  // 6.3 deg below the other (40.2 / 46.5 deg), and 17.1 deg below at 4003 particles: a
  // hysteresis that grew with resolution (docs/models.md, "Low angles"). With it, single drops
  // are chaotic: colour 1.47655 and 1.47648 (the colour table's interpolation by a weight of
  // 2.5e-4, then its row alone) settled at 46.6 / 42.9 and 50.2 / 49.2 deg. So each cap is the
  // mean of four placements: 46.3 / 44.9 deg (2026-12-24; 50.2, 45.3, 42.6, 47.2 and 49.2,
  // 43.9, 43.7, 42.8).
  std::array<float, 2> settled{};
  const float caps[2] = {25.0f, 70.0f};
  for (int i = 0; i < 2; ++i) {
    std::vector<float> angles;
    for (int placement = 0; placement < 4; ++placement) {
      SceneConfig sc = calibration::relaxing_experiment(6.6f, 0.0f, caps[i], 0.0f, placement);
      sc.solids[0].wetting.contact_angle_deg = 45;
      sc.simulation.duration = 0.15f;
      World w(sc);
      testing::run_until(w, sc.simulation.duration);
      angles.push_back(w.measure().young_laplace_angle);
    }
    const auto [mean, sd] = calibration::mean_and_sd(angles);
    settled[std::size_t(i)] = mean;
    std::printf("from a %.0f deg cap: %.1f deg (sd %.1f, four placements)\n", double(caps[i]),
                double(mean), double(sd));
  }
  EXPECT_GT(settled[0] - settled[1], -3.0f) << "the over-spread drop stops short: a history";
  EXPECT_NEAR(settled[0], settled[1], 5.0f);
  EXPECT_NEAR(settled[0], 45.0f, 5.0f);
  EXPECT_NEAR(settled[1], 45.0f, 5.0f);
}

TEST(RelaxingLiquid, FootAt75DegHasTheYoungLaplaceShapeAt1200Particles) {
  // 75 deg asked (colour 0.918 at R/s 6.6, which takes 0.44 of the wetted layer's cut), a 1 mm
  // drop of 1204 particles put down gently as the validation does (a sphere, damped for the
  // first half of 0.3 s). With the cut full from colour 1 (min(1, colour), until 2026-12-23)
  // its foot stood steep: footprint -8.1 % against the Young-Laplace drop of 75 deg, height
  // -12.7 % against the one of its own footprint. With the share growing from colour 0.7 to
  // 1.2: +0.2 % and +2.5 % (docs/models.md, "The cut grows with the reversal"). Its fitted
  // angle, 79.1 deg in this single run, is left to the validation's 4003-particle rows.
  const SceneConfig sc = testing::sessile_drop(1.0e-3f, 6.6f, 75.0f, 0.3f, relaxing_liquid(), true);
  World w(sc);
  EXPECT_GT(w.scene().solids[0].wetting.colour, wetted_layer::kCutFromColour);
  EXPECT_LT(w.scene().solids[0].wetting.colour, wetted_layer::kCutFullColour);
  run_until(w, sc.simulation.duration);
  const DropMetrics m = w.measure();
  const double lc = testing::kWaterCapillaryLength;
  const reference::SessileDrop yl = reference::young_laplace(m.volume, 75.0, lc);
  const double own = reference::angle_for_footprint(m.volume, m.footprint_radius, lc);
  const reference::SessileDrop same = reference::young_laplace(m.volume, own, lc);
  std::printf("fit %.1f deg; footprint %+.1f %%, height against its footprint's drop %+.1f %%\n",
              double(m.young_laplace_angle), 100 * (m.footprint_radius / yl.footprint_radius - 1),
              100 * (m.height / same.height - 1));
  EXPECT_NEAR(m.footprint_radius / yl.footprint_radius, 1.0, 0.06) << "the foot stands steep";
  EXPECT_NEAR(m.height / same.height, 1.0, 0.07) << "the foot stands steep";
}

TEST(RelaxingLiquid, WallHoldsTheContactLineAtRestHeight) {
  // The relaxing liquid's wall balances adhesion on every particle at rest height (about 1.04
  // spacings above the plate). The cohesive wall lets a surface particle's density deficit eat
  // that balance, and the contact line sinks into the plate, where it pins (docs/models.md).
  // The same drop on beta 0.9 from a 45 deg cap, 500 particles, with either wall: the mean
  // height of its 10 lowest particles (the contact line's).
  auto lowest = [](LiquidModel wall) {
    SceneConfig sc = calibration::relaxing_experiment(4.924f, 0.9f, 45.0f);
    sc.fluid.liquid = wall;  // the weights stay the relaxing liquid's
    World w(sc);
    testing::run_until(w, sc.simulation.duration);
    std::vector<float> y = w.fluid().y;
    std::partial_sort(y.begin(), y.begin() + 10, y.end());
    return std::accumulate(y.begin(), y.begin() + 10, 0.0f) / 10 / sc.simulation.particle_spacing;
  };
  const float relaxing = lowest(LiquidModel::kRelaxing), cohesive = lowest(LiquidModel::kCohesive);
  std::printf("10 lowest particles: %.3f s (relaxing wall), %.3f s (cohesive wall)\n",
              double(relaxing), double(cohesive));
  EXPECT_GT(relaxing, 0.85f);  // 0.893 measured
  EXPECT_LT(cohesive, 0.80f);  // 0.742
}

TEST(RelaxingLiquid, KineticTermResistsSlidingWithoutTheAbeForce) {
  // The relaxing liquid has k_ift 0, so there is no Abe force to take f^_ift from; the kinetic
  // term then uses the direction it would have (the sum of unit(x_j - x_i)), on every particle
  // near the solid (kinetic_contact_angle::receives_resistance). A 1 mm drop at 120 deg (515
  // particles) on a plate tilted 30 deg: without k_ca it slides 7.4 mm in 0.1 s; with k_ca 0.8
  // it is held (0.11 mm, its deposit). On Abe's set alone (N_i < c) it crept 1.7 mm.
  auto slid = [](float k_ca) {
    SceneConfig sc = io::parse_scene(R"({
      "fluid": {"liquid": "relaxing"},
      "simulation": {"particle_spacing": 2.0e-4, "duration": 0.1},
      "solids": [{"name": "plate", "shape": "box", "min": [-0.012, -0.0006, -0.004],
                  "max": [0.012, 0, 0.004], "tilt_deg": [0, 0, 30],
                  "wetting": {"model": "abe", "contact_angle_deg": 120}}],
      "drops": [{"center": [0, 0.0016, 0], "radius": 1.0e-3}]})",
                                     "incline", ".");
    sc.solids[0].wetting.k_ca = k_ca;
    World w(sc);
    testing::run_until(w, sc.simulation.duration);
    std::printf("k_ca %.1f: %.2f mm downhill, %d kinetic sites\n", double(k_ca),
                -1e3 * double(w.measure().centroid.x), w.ift_particle_count());
    return -w.measure().centroid.x;
  };
  const float free = slid(0.0f), held = slid(0.8f);
  EXPECT_GT(free, 4e-3f) << "without k_ca the drop slides";
  EXPECT_LT(held, 0.1f * free) << "k_ca holds the drop";
}

TEST(ContactAngleTable, HysteresisMapsToKcaByTheSlidingOnsetCurve) {
  EXPECT_FLOAT_EQ(calibration::k_ca_for(100, 0), 0.0f);
  // (cos 80 - cos 100) = 0.347; the curve 0.622 (1 - exp(-k / 0.308)) retains it at k = 0.252.
  EXPECT_NEAR(calibration::hysteresis_retention(90, 20), 0.34730f, 1e-4f);
  EXPECT_NEAR(calibration::k_ca_for(90, 20), -0.308f * std::log(1 - 0.3473f / 0.622f), 1e-3f);
  EXPECT_NEAR(calibration::kRetention.at(calibration::k_ca_for(90, 20)), 0.3473f, 1e-4f);
  float last = 0;
  for (float h = 2; h <= 26; h += 2) {  // more hysteresis, more k_ca
    const float k = calibration::k_ca_for(110, h);
    EXPECT_GT(k, last) << h;
    last = k;
  }
  // The curve at its largest measured k_ca (0.8) is the most it holds: about 33.5 deg at 90.
  const float most = calibration::kRetention.at(0.8f);
  EXPECT_NEAR(most, 0.5757f, 1e-3f);
  EXPECT_NEAR(calibration::max_hysteresis_deg(90), 2 * std::asin(most / 2) * 57.29578f, 0.01f);
  EXPECT_FALSE(std::isnan(calibration::k_ca_for(90, 33)));
  EXPECT_TRUE(std::isnan(calibration::k_ca_for(90, 34)));
  WettingConfig w;
  w.contact_angle_deg = 90;
  w.hysteresis_deg = 40;
  const std::string e = calibration::resolve_degrees(w, FluidConfig{}, 4.924f, "solids[0].wetting");
  EXPECT_NE(e.find("solids[0].wetting.hysteresis_deg: 40 deg around 90 deg is more than the "
                   "kinetic model holds; at most 33.4 deg"),
            std::string::npos)
      << e;
  // Just beyond the most it holds, the printed most is below what was asked (rounded down):
  // not "26 deg ... at most 26 deg".
  for (float r : {4.924f, 5.6f, 7.0f}) {
    w.hysteresis_deg = calibration::max_hysteresis_deg(100, r) + 0.02f;
    w.contact_angle_deg = 100;
    const std::string m = calibration::resolve_degrees(w, FluidConfig{}, r, "w");
    const std::size_t at = m.find("at most ");
    ASSERT_NE(at, std::string::npos) << r << ": " << m;
    EXPECT_LT(std::stof(m.substr(at + 8)), w.hysteresis_deg) << m;
  }
  // The same calls by liquid: the cohesive liquid's curves reach every drop, and a liquid
  // without curves has none to invert.
  const LiquidModel cohesive = LiquidModel::kCohesive;
  EXPECT_TRUE(calibration::retention_covers(cohesive, 150, 20));
  EXPECT_FLOAT_EQ(calibration::k_ca_for(cohesive, 100, 20, 5.6f),
                  calibration::k_ca_for(100, 20, 5.6f));
  EXPECT_FLOAT_EQ(calibration::retention(cohesive, 0.3f, 100, 5.6f),
                  calibration::retention(0.3f, 5.6f, 100));
  EXPECT_FLOAT_EQ(calibration::max_hysteresis_deg(cohesive, 100, 5.6f),
                  calibration::max_hysteresis_deg(100, 5.6f));
  EXPECT_TRUE(calibration::retention_curves(cohesive).empty());
  EXPECT_EQ(calibration::retention_curves(LiquidModel::kRelaxing).data(),
            calibration::kRelaxingRetention);
}

TEST(ContactAngleTable, RetentionDependsOnTheStaticAngle) {
  const auto& at = calibration::kRetentionAtAngles;
  ASSERT_GE(std::size(at), 2u);
  const auto& lowest = at[0];
  const auto& last = at[std::size(at) - 1];
  ASSERT_LT(lowest.angle, 90.0f) << "a curve below 90 deg";
  const auto* above =
      std::find_if(std::begin(at), std::end(at), [](const auto& e) { return e.angle > 90.0f; });
  ASSERT_NE(above, std::end(at));
  const auto& first = *above;        // the first angle above 90
  const auto& below = *(above - 1);  // the last below 90
  for (float k : {0.1f, 0.3f, 0.6f}) {
    // At 90 deg, the 90 deg curves.
    EXPECT_EQ(calibration::retention(k, 6.0f, 90), calibration::retention(k, 6.0f));
    // Each angle's curve where it was measured, the first below it, the last beyond it, and
    // continuous through 90 from either side.
    for (const auto& e : at)
      EXPECT_FLOAT_EQ(calibration::retention(k, e.resolution, e.angle), e.curve.at(k)) << e.angle;
    EXPECT_FLOAT_EQ(calibration::retention(k, lowest.resolution, 30), lowest.curve.at(k));
    EXPECT_FLOAT_EQ(calibration::retention(k, last.resolution, 150), last.curve.at(k));
    for (float near_90 : {89.99f, 90.01f})
      EXPECT_NEAR(calibration::retention(k, first.resolution, near_90),
                  calibration::retention(k, first.resolution), 1e-3f);
    // Halfway between 90 and an angle on either side, the mean of the two at its resolution.
    for (const auto* e : {&first, &below})
      EXPECT_NEAR(calibration::retention(k, e->resolution, 0.5f * (90 + e->angle)),
                  0.5f * (calibration::retention(k, e->resolution) + e->curve.at(k)), 1e-5f)
          << e->angle;
    // Carried to another resolution by the 90 deg curves' ratio.
    EXPECT_NEAR(calibration::retention(k, 9.85f, first.angle),
                first.curve.at(k) * calibration::retention(k, 9.85f) /
                    calibration::retention(k, first.resolution),
                1e-5f);
  }
  // An angle measured at two resolutions (110 deg at R/s 5.3 and 5.8): between them, the two
  // linearly in log(R/s); outside them, the nearer carried by the 90 deg curves' ratio.
  const auto* twin =
      std::adjacent_find(std::begin(at), std::end(at),
                         [](const auto& a, const auto& b) { return a.angle == b.angle; });
  ASSERT_NE(twin, std::end(at)) << "an angle measured at two resolutions";
  const auto &r0 = twin[0], &r1 = twin[1];
  ASSERT_LT(r0.resolution, r1.resolution);
  for (float k : {0.3f, 0.8f}) {
    const float mid = std::sqrt(r0.resolution * r1.resolution);
    EXPECT_NEAR(calibration::retention(k, mid, r0.angle), 0.5f * (r0.curve.at(k) + r1.curve.at(k)),
                1e-5f);
    const float beyond = 1.2f * r1.resolution;
    EXPECT_NEAR(calibration::retention(k, beyond, r0.angle),
                r1.curve.at(k) * calibration::retention(k, beyond) /
                    calibration::retention(k, r1.resolution),
                1e-5f);
  }
  // The measured k_ca ranges: the angle's own where it alone is weighed.
  EXPECT_FLOAT_EQ(calibration::k_ca_max(last.resolution, last.angle), last.curve.k_ca_max);
  EXPECT_FLOAT_EQ(calibration::k_ca_max(first.resolution, 90), calibration::kRetention.k_ca_max);
  // k_ca_for inverts it at any angle.
  for (float theta :
       {60.0f, 80.0f, 95.0f, first.angle, 0.5f * (first.angle + last.angle), last.angle}) {
    const float k = calibration::k_ca_for(theta, 10, 5.3f);
    ASSERT_TRUE(k > 0) << theta;
    EXPECT_NEAR(calibration::retention(k, 5.3f, theta),
                calibration::hysteresis_retention(theta, 10), 1e-4f)
        << theta;
  }
  // PTFE's 26 deg around 110 deg at R/s 5.3 (its validation case) is within the 110 deg curve:
  // the 90 deg curves would give it k_ca 0.44, which holds a third of that.
  const float ptfe = calibration::k_ca_for(110, 26, 5.3f);
  EXPECT_GT(ptfe, 1.0f);
  EXPECT_LE(ptfe, last.curve.k_ca_max);
}

TEST(ContactAngleTable, RetentionCurvesAreInterpolatedInLogResolution) {
  const auto& curves = calibration::kRetentionCurves;
  ASSERT_GE(std::size(curves), 2u) << "a curve per resolution measured";
  for (std::size_t i = 0; i < std::size(curves); ++i) {
    const auto& c = curves[i];
    if (i > 0) {
      EXPECT_GT(c.resolution, curves[i - 1].resolution) << "sorted by R/s";
    }
    for (float k : {0.05f, 0.2f, 0.5f}) {  // at a measured resolution, its own curve
      EXPECT_NEAR(calibration::retention(k, c.resolution), c.curve.at(k), 1e-5f) << c.resolution;
    }
    EXPECT_FLOAT_EQ(calibration::k_ca_max(c.resolution), c.curve.k_ca_max);
  }
  const auto& lo = curves[0];
  const auto& hi = curves[std::size(curves) - 1];
  // Outside them, the nearest; between two, the mean at the geometric mean of their R/s.
  EXPECT_FLOAT_EQ(calibration::retention(0.2f, 0.5f * lo.resolution), lo.curve.at(0.2f));
  EXPECT_FLOAT_EQ(calibration::retention(0.2f, 2 * hi.resolution), hi.curve.at(0.2f));
  const float mid = std::sqrt(curves[0].resolution * curves[1].resolution);
  EXPECT_NEAR(calibration::retention(0.2f, mid),
              0.5f * (curves[0].curve.at(0.2f) + curves[1].curve.at(0.2f)), 1e-5f);
  // k_ca_for inverts it at every resolution, and the 500-particle drop keeps kRetention,
  // exactly, at the R/s its scene measures (4.9237).
  const float r500 = calibration::scene_resolution(calibration::incline_experiment_with_k_ca(0.3f));
  EXPECT_NE(r500, calibration::kInclineResolution);
  EXPECT_EQ(calibration::retention(0.3f, r500), calibration::kRetention.at(0.3f));
  EXPECT_EQ(calibration::k_ca_for(90, 20, r500),
            calibration::kRetention.inverse(calibration::hysteresis_retention(90, 20)));
  EXPECT_EQ(calibration::k_ca_max(r500), calibration::kRetention.k_ca_max);
  for (float r : {lo.resolution, mid, 7.0f, hi.resolution}) {
    const float k = calibration::k_ca_for(90, 10, r);
    ASSERT_TRUE(k > 0) << r;
    EXPECT_NEAR(calibration::retention(k, r), calibration::hysteresis_retention(90, 10), 1e-4f)
        << r;
  }
  // A finer drop holds less: the most hysteresis it can be given shrinks with R/s, and a scene
  // is refused at the resolution it runs at.
  EXPECT_GT(calibration::max_hysteresis_deg(90, lo.resolution),
            calibration::max_hysteresis_deg(90, calibration::kInclineResolution));
  EXPECT_GT(calibration::max_hysteresis_deg(90, calibration::kInclineResolution),
            calibration::max_hysteresis_deg(90, hi.resolution));
  WettingConfig w;
  w.contact_angle_deg = 90;
  w.hysteresis_deg = 20;
  EXPECT_EQ(calibration::resolve_degrees(w, FluidConfig{}, calibration::kInclineResolution, "w"),
            "");
  w.k_ca = 0;
  const std::string e = calibration::resolve_degrees(w, FluidConfig{}, 9.85f, "w");
  EXPECT_NE(e.find("w.hysteresis_deg: 20 deg around 90 deg is more than the kinetic model holds"),
            std::string::npos)
      << e;
}

TEST(ContactAngleTable, InclineExperimentTakesKcaDirectly) {
  const SceneConfig sc = calibration::incline_experiment_with_k_ca(0.3f);
  const WettingConfig& w = sc.solids[0].wetting;
  EXPECT_FLOAT_EQ(w.k_ca, 0.3f);
  EXPECT_LT(w.contact_angle_deg, 0.0f) << "the angle is resolved, not resolved again";
  EXPECT_FLOAT_EQ(w.k_ift, calibration::value_for(calibration::shipped(), 90.0f,
                                                  calibration::scene_resolution(sc)));
  EXPECT_EQ(sc.drops[0].particles, 500);
}

TEST(ContactAngleTable, RelaxingInclineExperimentUsesItsOwnLiquidAndTable) {
  const SceneConfig sc = calibration::incline_experiment_with_k_ca(0.3f, LiquidModel::kRelaxing);
  const WettingConfig& w = sc.solids[0].wetting;
  EXPECT_EQ(sc.fluid.liquid, LiquidModel::kRelaxing);
  EXPECT_FLOAT_EQ(sc.fluid.curvature, kRelaxingCurvature);
  EXPECT_FLOAT_EQ(w.k_ca, 0.3f);
  EXPECT_FLOAT_EQ(w.k_ift, 0.0f);
  EXPECT_FLOAT_EQ(w.beta, calibration::value_for(calibration::shipped_relaxing(),
                                                 calibration::kKineticAngleRelaxing,
                                                 calibration::scene_resolution(sc)));
  EXPECT_EQ(sc.drops[0].particles, 500);
}

TEST(ContactAngleTable, InclinePlacementMovesTheDropWithinOneLatticeCell) {
  const SceneConfig a = calibration::incline_experiment(110, 20);
  const float s = a.simulation.particle_spacing;
  EXPECT_FLOAT_EQ(a.drops[0].center.x, 0.0f) << "placement 0 is the centre, as before";
  EXPECT_FLOAT_EQ(a.drops[0].center.z, 0.0f);
  for (int p = 1; p < 4; ++p) {
    const SceneConfig b = calibration::incline_experiment(110, 20, 2.0e-3f, LiquidModel::kCohesive,
                                                          calibration::kInclineResolution, p);
    const auto [ox, oz] = calibration::placement_offset(p);
    EXPECT_FLOAT_EQ(b.drops[0].center.x, ox * s) << p;
    EXPECT_FLOAT_EQ(b.drops[0].center.z, oz * s) << p;
    EXPECT_FLOAT_EQ(b.drops[0].center.y, a.drops[0].center.y) << p;
    EXPECT_GT(std::hypot(b.drops[0].center.x, b.drops[0].center.z), 0.05f * s) << p;
    EXPECT_LT(std::max(b.drops[0].center.x, b.drops[0].center.z), 0.5f * s) << p;
  }
  const SceneConfig k = calibration::incline_experiment_with_k_ca(
      0.3f, LiquidModel::kCohesive, calibration::kInclineResolution, -1.0f, 2);
  EXPECT_FLOAT_EQ(k.drops[0].center.x, calibration::placement_offset(2).first * s);
}

TEST(ContactAngleTable, OnsetMeanOverPlacementsSaysWhenOneHadNoOnset) {
  auto onset = [](float held, float slid, bool bracketed) {
    calibration::Onset o;
    o.held.tilt = held;
    o.slid.tilt = slid;
    o.held.width = 5e-3;
    o.held.weight = 3.3e-4;
    o.bracketed = bracketed;
    return o;
  };
  const float gamma = 0.0728f;
  const std::vector<calibration::Onset> two{onset(20, 22, true), onset(24, 26, true)};
  const calibration::OnsetMean m = calibration::mean_onset(two, gamma);
  EXPECT_TRUE(m.complete());
  EXPECT_EQ(m.bracketed, 2);
  EXPECT_FLOAT_EQ(m.held, 22.0f);
  EXPECT_FLOAT_EQ(m.slid, 24.0f);
  EXPECT_NEAR(m.sd, std::sqrt(8.0f), 1e-5f);  // criticals 21 and 25
  EXPECT_NEAR(m.retention, 0.5 * (two[0].retention(gamma) + two[1].retention(gamma)), 1e-12);
  EXPECT_DOUBLE_EQ(m.width, 5e-3);
  // A placement that held at 50 deg: left out of the means, and the point is not complete.
  const std::vector<calibration::Onset> three{two[0], two[1], onset(50, 50, false)};
  const calibration::OnsetMean p = calibration::mean_onset(three, gamma);
  EXPECT_FALSE(p.complete());
  EXPECT_EQ(p.placements, 3);
  EXPECT_EQ(p.bracketed, 2);
  EXPECT_FLOAT_EQ(p.held, 22.0f);
  EXPECT_FALSE(calibration::mean_onset({onset(50, 50, false)}, gamma).complete());
  EXPECT_FALSE(calibration::mean_onset({}, gamma).complete());
}

TEST(ContactAngleTable, RetentionFitRecoversItsCurve) {
  const calibration::RetentionCurve c{0.5f, 0.3f, 0.9f};
  std::vector<std::pair<float, float>> pts;
  for (float k : {0.1f, 0.3f, 0.5f, 0.9f}) pts.push_back({k, c.at(k)});
  const calibration::RetentionCurve f = calibration::RetentionCurve::fit(pts);
  EXPECT_NEAR(f.max, 0.5f, 1e-3f);
  EXPECT_NEAR(f.scale, 0.3f, 1e-3f);
  EXPECT_FLOAT_EQ(f.k_ca_max, 0.9f);
  EXPECT_NEAR(f.inverse(f.at(0.4f)), 0.4f, 1e-4f);
  EXPECT_TRUE(std::isnan(f.inverse(0.49f)));  // beyond at(0.9) = 0.475
}

TEST(ContactAngleTable, PublishedMaterialsResolveOrAreRefusedByName) {
  // At 500 particles waxed car paint (90 deg, 25 deg of hysteresis) is within the angle table
  // and the retention curve. PTFE's 110 deg is beyond the table's reach there (about 109 deg,
  // the mean of eight drops at k_ift 1): refused, naming the material and the range.
  WettingConfig wax;
  wax.material = "car_paint_wax";
  EXPECT_EQ(calibration::resolve_degrees(wax, FluidConfig{}, 4.924f, "w"), "");
  EXPECT_GT(wax.k_ca, 0.2f);
  const auto [lo, hi] = calibration::angle_range(calibration::shipped(), 4.924f);
  WettingConfig ptfe;
  ptfe.material = "ptfe";
  const std::string e = calibration::resolve_degrees(ptfe, FluidConfig{}, 4.924f, "w");
  if (hi >= 110) {
    EXPECT_EQ(e, "");
  } else {
    EXPECT_NE(e.find("w.contact_angle_deg: 110 deg is outside the calibrated range"),
              std::string::npos)
        << e;
    EXPECT_NE(e.find("(material 'ptfe')"), std::string::npos) << e;
  }
  EXPECT_LT(lo, 60.0f);
}

TEST(ContactAngleTable, PresetsResolveInTheWindowsCalibrationMdGives) {
  // calibration.md's materials table says where each cohesive preset resolves; these pin those
  // windows to the shipped tables, so a remeasured row that moves one fails here, not in a
  // user's scene. Glass's 30 deg needs the 1200-particle row's films (19.9 deg at k_ift -0.5), from
  // R/s 6.1; waxed paint's 25 deg of hysteresis outgrows k_ca above R/s 5.5; PTFE's 110 deg needs
  // R/s 5.13 (5.15 here, clear of rounding) and its 26 deg of hysteresis ends above 5.3.
  auto resolves = [](const char* material, float resolution) {
    WettingConfig w;
    w.material = material;
    return calibration::resolve_degrees(w, FluidConfig{}, resolution, "w").empty();
  };
  for (const float r : {4.924f, 6.0f}) EXPECT_FALSE(resolves("glass", r)) << r;
  for (const float r : {6.2f, 6.6f, 9.85f, 12.0f}) EXPECT_TRUE(resolves("glass", r)) << r;
  for (const float r : {3.3f, 4.924f, 5.5f}) EXPECT_TRUE(resolves("car_paint_wax", r)) << r;
  for (const float r : {5.6f, 6.6f, 9.85f}) EXPECT_FALSE(resolves("car_paint_wax", r)) << r;
  for (const float r : {4.924f, 5.1f, 5.4f, 6.6f}) EXPECT_FALSE(resolves("ptfe", r)) << r;
  for (const float r : {5.15f, 5.2f, 5.3f}) EXPECT_TRUE(resolves("ptfe", r)) << r;
  for (const char* m : {"clean_glass", "superhydrophobic", "lotus_leaf"})
    for (const float r : {3.3f, 4.924f, 6.6f, 9.85f}) EXPECT_FALSE(resolves(m, r)) << m << r;
}

}  // namespace
}  // namespace shizuku
