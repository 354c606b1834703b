// Tests of the drop measurements (src/core/measure/drop_metrics.cpp) on synthetic spherical
// caps of known shape, as DESIGN.md §2 asks before the estimators are trusted on simulations.
// Resolution: ~6,000 particles per cap (spacing 0.2 mm), and ~150 for the low-resolution case.
// The printed rows are the table of docs/measurements.md.
#include "shizuku/measure.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "drop_fixture.hpp"
#include "shizuku/young_laplace.hpp"

namespace shizuku {
namespace {

constexpr float kS = 2.0e-4f;  // particle spacing [m]
constexpr float kPv = kS * kS * kS;
constexpr double kPi = 3.14159265358979323846;

struct Cloud {
  std::vector<float> x, y, z, vx, vy, vz;
};

Cloud cloud_of(const CapSample& c) {
  return {c.x, c.y, c.z, {}, {}, {}};
}

MeasureInput input_of(const Cloud& c) {
  MeasureInput in;
  in.x = c.x.data();
  in.y = c.y.data();
  in.z = c.z.data();
  if (!c.vx.empty()) in.vx = c.vx.data(), in.vy = c.vy.data(), in.vz = c.vz.data();
  in.count = c.x.size();
  in.spacing = kS;
  in.particle_volume = kPv;
  return in;
}

CapSample cap(float theta_deg, double particles) {
  return sample_spherical_cap(theta_deg, static_cast<float>(particles) * kPv, kS);
}

/// A smooth non-axisymmetric drop on y = 0: in each azimuth phi (from +x) the profile is a
/// circular arc with a horizontal tangent at a common apex of height h on the y axis, meeting
/// the plane at theta(phi) = back + (front - back) (1 + cos phi) / 2. Its symmetry-plane profile
/// is exactly a front-angle arc ahead (+x) and a back-angle arc behind, joined smoothly at the
/// apex, like a sliding drop. (Two half-caps of equal footprint would have a cliff between
/// them: their heights differ by a factor 2.5 at 120/70 deg.)
Cloud asymmetric_drop(double front_deg, double back_deg, double h) {
  Cloud c;
  const int n = static_cast<int>(std::ceil(3 * h / kS));
  for (int j = 0; (j + 0.5) * kS <= h; ++j)
    for (int i = -n; i <= n; ++i)
      for (int k = -n; k <= n; ++k) {
        const double x = i * double{kS}, y = (j + 0.5) * kS, z = k * double{kS};
        const double theta =
            (back_deg + (front_deg - back_deg) * (1 + std::cos(std::atan2(z, x))) / 2) * kPi / 180;
        const double R = h / (1 - std::cos(theta));  // centre at y = h - R
        if (x * x + z * z + (y - h + R) * (y - h + R) > R * R) continue;
        c.x.push_back(static_cast<float>(x));
        c.y.push_back(static_cast<float>(y));
        c.z.push_back(static_cast<float>(z));
      }
  return c;
}

/// Rotation by `deg` about a unit axis (Rodrigues).
Mat3 rotation(Vec3 axis, double deg) {
  const Vec3 k = normalized(axis);
  const double a = deg * kPi / 180, c = std::cos(a), s = std::sin(a);
  const double kk[3] = {k.x, k.y, k.z};
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double cross_ij = (i == j) ? 0 : ((j - i + 3) % 3 == 1 ? -1 : 1) * kk[3 - i - j];
      r.m[i][j] = static_cast<float>((i == j ? c : 0) + (1 - c) * kk[i] * kk[j] + s * cross_ij);
    }
  return r;
}

// ---------------------------------------------------------------------------------------

TEST(MeasureSample, CapMatchesItsAnalyticShape) {
  for (float theta : {30.f, 90.f, 150.f}) {
    const CapSample c = cap(theta, 6000);
    const double t = theta * kPi / 180, R = c.sphere_radius;
    EXPECT_NEAR(kPi * R * R * R * (2 - 3 * std::cos(t) + std::pow(std::cos(t), 3)) / 3, 6000 * kPv,
                1e-6 * 6000 * kPv);
    EXPECT_NEAR(c.height, R * (1 - std::cos(t)), 1e-6 * R);
    EXPECT_NEAR(c.footprint, R * std::sin(t), 1e-6 * R);
    // As close to the volume as the lattice allows: within 2 % at ~6,000 particles.
    EXPECT_NEAR(static_cast<double>(c.x.size()), 6000, 120) << theta;
    for (std::size_t i = 0; i < c.x.size(); ++i) {
      const double yc = -R * std::cos(t), dy = c.y[i] - yc;
      ASSERT_LE(c.x[i] * c.x[i] + dy * dy + c.z[i] * c.z[i], R * R * (1 + 1e-6));
      const double layer = c.y[i] / kS - 0.5;  // centres at y = s/2, 3s/2, ...
      ASSERT_NEAR(layer, std::round(layer), 1e-3);
      ASSERT_GE(layer, -1e-3);
    }
  }
}

class MeasureCap : public ::testing::TestWithParam<float> {};

TEST_P(MeasureCap, RecoversAngleHeightFootprintVolume) {
  const float theta = GetParam();
  const CapSample c = cap(theta, 6000);
  const Cloud cl = cloud_of(c);
  const DropMetrics m = measure_drop(input_of(cl));
  std::printf("| %5.0f | %5zu | %7.2f | %7.2f | %7.2f | %+6.2f | %+6.2f |\n", theta, c.x.size(),
              m.contact_angle, m.advancing_angle, m.receding_angle, (m.height - c.height) / kS,
              (m.footprint_radius - c.footprint) / kS);
  EXPECT_EQ(m.particles, static_cast<int>(c.x.size()));
  EXPECT_FLOAT_EQ(m.volume, static_cast<float>(c.x.size()) * kPv);
  EXPECT_NEAR(m.contact_angle, theta, 3.0);
  EXPECT_NEAR(m.advancing_angle, theta, 5.0);
  EXPECT_NEAR(m.receding_angle, theta, 5.0);
  EXPECT_NEAR(m.height, c.height, kS);
  EXPECT_NEAR(m.footprint_radius, c.footprint, kS);
  // Symmetric cap at rest: centroid on the axis, no velocity, default direction +x.
  EXPECT_NEAR(m.centroid.x, 0, 1e-3 * kS);
  EXPECT_NEAR(m.centroid.z, 0, 1e-3 * kS);
  EXPECT_EQ(m.centroid_velocity.x, 0);
  EXPECT_EQ(m.motion_direction.x, 1);
}

// Drops flattened by gravity: the Young–Laplace drop of the angle and volume sampled on the
// lattice. Measures it with and without the fit, prints the row of docs/measurements.md's table
// and checks the fit's angle against theta within `tolerance` and the height within a spacing.
DropMetrics measure_young_laplace_drop(double radius, double resolution, float theta,
                                       double tolerance) {
  const double lc = testing::kWaterCapillaryLength;
  const double volume = 4.0 / 3.0 * kPi * radius * radius * radius;
  const auto s = static_cast<float>(radius / resolution);
  const CapSample c =
      sample_young_laplace_drop(theta, static_cast<float>(volume), s, static_cast<float>(lc));
  const Cloud cl = cloud_of(c);
  MeasureInput in = input_of(cl);
  in.spacing = s;
  in.particle_volume = s * s * s;
  in.capillary_length = static_cast<float>(lc);
  const DropMetrics m = measure_drop(in);
  std::printf("| %.1f | %.2f | %.0f | %.0f | %zu | %.2f | %.2f |\n", 1e3 * radius,
              radius * radius / (lc * lc), resolution, theta, c.x.size(), m.contact_angle,
              m.young_laplace_angle);
  EXPECT_NEAR(m.young_laplace_angle, theta, tolerance) << "R " << radius << ", " << theta;
  EXPECT_NEAR(m.height, c.height, s);
  // The fitted drop is this one: its lengths are the measured ones within a spacing, so the
  // drop is not reported as off its shape.
  EXPECT_NEAR(m.young_laplace_height, m.height, s) << "R " << radius << ", " << theta;
  EXPECT_NEAR(m.young_laplace_footprint_radius, m.footprint_radius, s);
  EXPECT_EQ(young_laplace_mismatch(m, s), "") << "R " << radius << ", " << theta;
  // The fit leaves the cap fit alone; without gravity towards the plane the gravity-free
  // drop is the cap; turned off, it reads NaN.
  in.capillary_length = 0;
  const DropMetrics flat = measure_drop(in);
  EXPECT_EQ(flat.contact_angle, m.contact_angle);
  EXPECT_EQ(flat.young_laplace_angle, flat.contact_angle);
  const reference::SessileDrop cap_of_it =
      reference::spherical_cap(double(flat.volume), double(flat.contact_angle));
  EXPECT_FLOAT_EQ(flat.young_laplace_height, static_cast<float>(cap_of_it.height));
  in.capillary_length = static_cast<float>(lc);
  in.fit_young_laplace = false;
  const DropMetrics unfitted = measure_drop(in);
  EXPECT_TRUE(std::isnan(unfitted.young_laplace_angle));
  EXPECT_TRUE(std::isnan(unfitted.young_laplace_height));
  EXPECT_TRUE(std::isnan(young_laplace_shape_error(unfitted).height));
  EXPECT_EQ(young_laplace_mismatch(unfitted, s), "");
  return m;
}

// A drop that is no Young–Laplace drop: a flat disc 4 layers thick and 20 spacings across
// (2 mm radius, 0.8 mm high), as a liquid with a yield stress can leave. No drop of one angle
// has both its height and its footprint (the 2 mm-footprint drop of its volume is about twice
// as high), so the fit's drop misses at least one of them by far more than a spacing, and the
// measurement says so.
TEST(MeasureYoungLaplace, ADropOfNoSingleAngleIsReported) {
  Cloud disc;
  for (int i = -10; i <= 10; ++i)
    for (int k = -10; k <= 10; ++k)
      for (int j = 0; j < 4 && i * i + k * k <= 100; ++j) {
        disc.x.push_back(float(i) * kS);
        disc.y.push_back((float(j) + 0.5f) * kS);
        disc.z.push_back(float(k) * kS);
      }
  MeasureInput in = input_of(disc);
  in.capillary_length = static_cast<float>(testing::kWaterCapillaryLength);
  const DropMetrics m = measure_drop(in);
  ASSERT_TRUE(std::isfinite(m.young_laplace_angle));
  const std::string note = young_laplace_mismatch(m, kS);
  std::printf(
      "disc: fit %.1f deg; height %.2f s (fit's drop %.2f s), footprint %.2f s (%.2f s)\n%s\n",
      double(m.young_laplace_angle), m.height / kS, m.young_laplace_height / kS,
      m.footprint_radius / kS, m.young_laplace_footprint_radius / kS, note.c_str());
  EXPECT_GT(std::max(std::fabs(m.young_laplace_height - m.height),
                     std::fabs(m.young_laplace_footprint_radius - m.footprint_radius)),
            2 * kS);
  const YoungLaplaceShapeError e = young_laplace_shape_error(m);
  EXPECT_NEAR(e.height, m.height / m.young_laplace_height - 1, 1e-6);
  EXPECT_NEAR(e.footprint, m.footprint_radius / m.young_laplace_footprint_radius - 1, 1e-6);
  EXPECT_GT(std::max(std::fabs(e.height), std::fabs(e.footprint)), kYoungLaplaceShapeTolerance);
  EXPECT_NE(note.find("does not have the shape of a single contact angle"), std::string::npos)
      << note;
}

// ~4000 particles at R/s 10, ~520 at 5. The cap fit reads them low, increasingly so with the
// Bond number; the Young–Laplace fit recovers the angle.
TEST(MeasureYoungLaplace, FitRecoversTheAngleOfAFlattenedDrop) {
  std::printf("| R [mm] | Bo | R/s | theta | particles | cap fit | Young-Laplace fit |\n");
  for (double resolution : {10.0, 5.0})  // as the validation's 9.85 and the incline's 4.92
    for (double radius : {1.0e-3, 2.0e-3, 4.0e-3})
      for (float theta : {45.f, 75.f, 110.f, 150.f}) {
        const DropMetrics m =
            measure_young_laplace_drop(radius, resolution, theta, resolution > 6 ? 2.0 : 7.0);
        EXPECT_NEAR(double(m.particles), 4.0 / 3.0 * kPi * std::pow(resolution, 3),
                    0.05 * std::pow(resolution, 3) * 4);
        if (radius > 3e-3 && theta > 60) {  // Bo 2.2: the cap fit is off by more than 5 deg
          EXPECT_GT(std::fabs(m.contact_angle - theta), 5.0) << theta;
        }
      }
}

// The validation's puddles: R 6.1 mm (Bond number 5), at R/s 10 (at R/s 5 such a puddle is
// two layers thick). The cap fit reads a third of the angle or less; the fit is within 2 deg
// (1.97 at 150 deg).
TEST(MeasureYoungLaplace, FitRecoversTheAngleOfAPuddle) {
  for (float theta : {45.f, 75.f, 110.f, 150.f}) {
    const DropMetrics m = measure_young_laplace_drop(6.1e-3, 10.0, theta, 2.5);
    EXPECT_LT(m.contact_angle, 0.5 * theta);
  }
}

TEST(MeasureCapSweep, AnglesHoldAcrossResolutions) {
  // The lattice cuts each cap differently; 12 sizes from 3,000 to 9,000 particles sample that.
  for (float theta : {30.f, 90.f, 150.f}) {
    double worst_static = 0, worst_dynamic = 0, worst_footprint = 0, worst_height = 0;
    double worst_wetted = 0;
    for (int k = 0; k < 12; ++k) {
      const CapSample c = cap(theta, 3000 * std::pow(3.0, k / 11.0));
      const DropMetrics m = measure_drop(input_of(cloud_of(c)));
      worst_footprint =
          std::max(worst_footprint, std::fabs(double{m.footprint_radius} - c.footprint) / kS);
      worst_wetted = std::max(worst_wetted, std::fabs(double{m.wetted_radius} - c.footprint) / kS);
      worst_height = std::max(worst_height, std::fabs(double{m.height} - c.height) / kS);
      worst_static = std::max(worst_static, std::fabs(m.contact_angle - double{theta}));
      worst_dynamic = std::max({worst_dynamic, std::fabs(m.advancing_angle - double{theta}),
                                std::fabs(m.receding_angle - double{theta})});
    }
    std::printf(
        "%3.0f deg, 3,000-9,000 particles: worst |error| static %.2f, adv/rec %.2f, "
        "height %.2f s, footprint %.2f s\n",
        theta, worst_static, worst_dynamic, worst_height, worst_footprint);
    EXPECT_LT(worst_static, 2.0) << theta;
    // Dynamic angles come from the few layers of the symmetry-plane slab near the contact
    // line, so they carry more lattice noise than the static sphere fit.
    EXPECT_LT(worst_dynamic, 4.5) << theta;
    EXPECT_LT(worst_height, 0.55) << theta;  // the top particle sits anywhere in its layer
    // The footprint is read off the slabs' outline (drop_metrics.cpp), and a lattice cap's
    // outline is a staircase: 0.48 s at 30 deg, 0.59 s at 150 deg (the slab count, which a
    // full lattice suits, was within 0.33 s).
    EXPECT_LT(worst_footprint, 0.65) << theta;
    EXPECT_LT(worst_wetted, 0.5) << theta;  // the count, on the full slabs it assumes
  }
}

INSTANTIATE_TEST_SUITE_P(Angles, MeasureCap, ::testing::Values(30.f, 60.f, 90.f, 120.f, 150.f));

TEST(MeasureCapPlane, TiltedAndTranslatedPlaneMeasuresTheSame) {
  const Mat3 rot = rotation({1, 0.3f, 0.5f}, 37);
  const Vec3 shift{0.01f, -0.02f, 0.005f};
  for (float theta : {60.f, 120.f}) {
    const Cloud flat = cloud_of(cap(theta, 6000));
    const DropMetrics ref = measure_drop(input_of(flat));
    Cloud tilted = flat;
    for (std::size_t i = 0; i < flat.x.size(); ++i) {
      const Vec3 p = rot * Vec3{flat.x[i], flat.y[i], flat.z[i]} + shift;
      tilted.x[i] = p.x, tilted.y[i] = p.y, tilted.z[i] = p.z;
    }
    MeasureInput in = input_of(tilted);
    in.plane.point = shift;
    in.plane.normal = rot * Vec3{0, 1, 0};
    ASSERT_GT(std::fabs(in.plane.normal.x), 0.1f);  // really not y
    const DropMetrics m = measure_drop(in);
    EXPECT_EQ(m.particles, ref.particles);
    EXPECT_NEAR(m.contact_angle, theta, 3.0);
    EXPECT_NEAR(m.contact_angle, ref.contact_angle, 0.5);
    EXPECT_NEAR(m.advancing_angle, theta, 5.0);
    EXPECT_NEAR(m.receding_angle, theta, 5.0);
    EXPECT_NEAR(m.height, ref.height, 0.05 * kS);
    EXPECT_NEAR(m.footprint_radius, ref.footprint_radius, 0.05 * kS);
    const Vec3 c = rot * ref.centroid + shift;
    EXPECT_NEAR(length(m.centroid - c), 0, 1e-3 * kS);
    EXPECT_NEAR(dot(m.motion_direction, in.plane.normal), 0, 1e-5);  // in the plane
    EXPECT_NEAR(length(m.motion_direction), 1, 1e-5);
  }
}

TEST(MeasureCapPlane, BasePlaneComesFromTheParticlesNotThePlanePoint) {
  // In a simulation the plane point is the boundary-particle layer, about s/2 below the
  // liquid's base; the measurement must not depend on that offset.
  const Cloud cl = cloud_of(cap(90, 6000));
  const DropMetrics ref = measure_drop(input_of(cl));
  MeasureInput in = input_of(cl);
  in.plane.point = {0, -0.5f * kS, 0};
  const DropMetrics m = measure_drop(in);
  EXPECT_NEAR(m.height, ref.height, 1e-3 * kS);
  EXPECT_NEAR(m.contact_angle, ref.contact_angle, 0.01);
  EXPECT_NEAR(m.footprint_radius, ref.footprint_radius, 1e-3 * kS);
}

TEST(MeasureComponents, StrayParticlesFarAwayAreIgnored) {
  const CapSample c = cap(90, 6000);
  const Cloud clean = cloud_of(c);
  const DropMetrics ref = measure_drop(input_of(clean));
  Cloud dirty = clean;
  auto add = [&](double x, double y, double z) {
    dirty.x.push_back(static_cast<float>(x * kS));
    dirty.y.push_back(static_cast<float>(y * kS));
    dirty.z.push_back(static_cast<float>(z * kS));
  };
  const double top = c.height / kS;
  add(0, top + 20, 0);               // a lone particle high above the apex
  add(60, 0.5, 0), add(61, 0.5, 0);  // a pair on the plane, far to the side
  for (int i = 0; i < 3; ++i)        // a 27-particle droplet
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) add(-50 + i, 0.5 + j, 40 + k);
  const DropMetrics m = measure_drop(input_of(dirty));
  EXPECT_EQ(m.particles, ref.particles);
  EXPECT_FLOAT_EQ(m.volume, ref.volume);
  EXPECT_FLOAT_EQ(m.height, ref.height);
  EXPECT_FLOAT_EQ(m.footprint_radius, ref.footprint_radius);
  EXPECT_FLOAT_EQ(m.contact_angle, ref.contact_angle);
  EXPECT_FLOAT_EQ(m.centroid.x, ref.centroid.x);
  EXPECT_FLOAT_EQ(m.centroid.y, ref.centroid.y);
}

TEST(MeasureComponents, DropsAreLabelledBySize) {
  Cloud c;
  auto add = [&](double x, double y, double z) {
    c.x.push_back(static_cast<float>(x * kS));
    c.y.push_back(static_cast<float>(y * kS));
    c.z.push_back(static_cast<float>(z * kS));
  };
  auto block = [&](double x0, int n) {  // an n x n x n block, links of one spacing
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) add(x0 + i, 0.5 + j, k);
  };
  add(-40, 0.5, 0);                    // a lone particle, first in the input
  block(0, 2);                         // 8 particles
  block(20, 3);                        // 27 particles
  add(40, 0.5, 0), add(41.4, 0.5, 0);  // a pair: linked at 1.4 s (< 1.5 s)
  add(60, 0.5, 0), add(61.6, 0.5, 0);  // not linked at 1.6 s
  c.x.push_back(std::numeric_limits<float>::quiet_NaN()), c.y.push_back(0), c.z.push_back(0);
  const std::vector<int> label = label_drops(c.x.data(), c.y.data(), c.z.data(), c.x.size(), kS);
  ASSERT_EQ(label.size(), c.x.size());
  std::vector<int> expect;
  expect.push_back(3);  // the lone particle: the first of the singles
  for (int i = 0; i < 8; ++i) expect.push_back(1);
  for (int i = 0; i < 27; ++i) expect.push_back(0);
  expect.insert(expect.end(), {2, 2, 4, 5, -1});
  EXPECT_EQ(label, expect);
  EXPECT_TRUE(label_drops(c.x.data(), c.y.data(), c.z.data(), 0, kS).empty());
  EXPECT_EQ(label_drops(c.x.data(), c.y.data(), c.z.data(), 3, 0.0f), std::vector<int>(3, -1));
}

TEST(MeasureComponents, OneLooseParticleDoesNotMoveTheBaseOrTheApex) {
  // A particle hanging on by a single link (1.2 s above the apex) is part of the drop but
  // not of its core: height and angle do not move.
  const CapSample c = cap(90, 6000);
  const Cloud clean = cloud_of(c);
  const DropMetrics ref = measure_drop(input_of(clean));
  float y_top = 0;
  for (float y : c.y) y_top = std::max(y_top, y);
  Cloud bump = clean;
  bump.x.push_back(0), bump.y.push_back(y_top + 1.2f * kS), bump.z.push_back(0);
  const DropMetrics m = measure_drop(input_of(bump));
  EXPECT_EQ(m.particles, ref.particles + 1);
  EXPECT_FLOAT_EQ(m.height, ref.height);
  EXPECT_NEAR(m.contact_angle, ref.contact_angle, 0.3);
}

TEST(MeasureDynamic, AsymmetricDropGivesAdvancingAboveReceding) {
  // 4,636 particles (apex height 13 s).
  const Cloud d = asymmetric_drop(120, 70, 13.0 * kS);
  MeasureInput in = input_of(d);
  in.motion_hint = {1, 0, 0};
  const DropMetrics m = measure_drop(in);
  std::printf("asymmetric 120/70, %zu particles: advancing %.2f receding %.2f static %.2f\n",
              d.x.size(), m.advancing_angle, m.receding_angle, m.contact_angle);
  EXPECT_NEAR(m.advancing_angle, 120, 6.0);
  EXPECT_NEAR(m.receding_angle, 70, 6.0);
  EXPECT_GT(m.advancing_angle - m.receding_angle, 35);
  EXPECT_GT(m.contact_angle, m.receding_angle);
  EXPECT_LT(m.contact_angle, m.advancing_angle);

  // Pointing the hint backwards swaps the two.
  in.motion_hint = {-1, 0, 0};
  const DropMetrics back = measure_drop(in);
  EXPECT_NEAR(back.motion_direction.x, -1, 1e-6);
  EXPECT_NEAR(back.advancing_angle, 70, 6.0);
  EXPECT_NEAR(back.receding_angle, 120, 6.0);
}

TEST(MeasureDynamic, VelocityOverridesHintAboveRestSpeed) {
  Cloud d = asymmetric_drop(120, 70, 13.0 * kS);
  const std::size_t n = d.x.size();
  d.vx.assign(n, 0.01f), d.vy.assign(n, 0.0f), d.vz.assign(n, 0.0f);
  MeasureInput in = input_of(d);
  in.motion_hint = {-1, 0, 0};  // ignored: the drop moves along +x at 1 cm/s
  const DropMetrics m = measure_drop(in);
  EXPECT_NEAR(m.motion_direction.x, 1, 1e-6);
  EXPECT_TRUE(m.moving);
  EXPECT_NEAR(m.advancing_angle, 120, 6.0);
  EXPECT_NEAR(m.receding_angle, 70, 6.0);
  // Below the rest speed the hint wins.
  d.vx.assign(n, 1e-5f);
  const DropMetrics slow = measure_drop(input_of(d));  // no hint: default t1 = +x
  EXPECT_NEAR(slow.motion_direction.x, 1, 1e-6);
  EXPECT_FALSE(slow.moving);
  MeasureInput in_slow = input_of(d);
  in_slow.motion_hint = {-1, 0, 0};
  EXPECT_NEAR(measure_drop(in_slow).motion_direction.x, -1, 1e-6);
}

TEST(MeasureDynamic, InternalSpeedIsTheSpreadAboutTheCentroidVelocity) {
  Cloud cl = cloud_of(cap(90, 2000));
  const std::size_t n = cl.x.size();
  cl.vx.assign(n, 0.01f), cl.vy.assign(n, 0.0f), cl.vz.assign(n, -0.02f);
  EXPECT_NEAR(measure_drop(input_of(cl)).internal_speed, 0, 1e-6) << "a drop moving as a whole";
  // Every other particle 3 mm/s faster along z, the rest 3 mm/s slower (one left over when n
  // is odd): the drop still moves at its speed and its particles at 3 mm/s about it.
  for (std::size_t i = 0; i + 1 < n; i += 2) cl.vz[i] += 0.003f, cl.vz[i + 1] -= 0.003f;
  const DropMetrics m = measure_drop(input_of(cl));
  EXPECT_NEAR(m.centroid_velocity.z, -0.02, 1e-6);
  EXPECT_NEAR(m.internal_speed, 0.003, 1e-5);
  // Without velocities there is nothing to report.
  cl.vx.clear(), cl.vy.clear(), cl.vz.clear();
  EXPECT_EQ(measure_drop(input_of(cl)).internal_speed, 0);
}

TEST(MeasureDynamic, InternalMotionIsNotedAboveATenthOfTheCapillarySpeed) {
  Cloud cl = cloud_of(cap(90, 2000));
  const std::size_t n = cl.x.size();
  const float gamma = 0.0728f, rho = 1000.0f;
  const DropMetrics at_rest = measure_drop(input_of(cl));
  const double radius = std::cbrt(3.0 * at_rest.volume / (4.0 * std::numbers::pi));
  const double capillary = std::sqrt(gamma / (rho * radius));
  // Particles at +-u along x about a drop at rest: noted above a tenth of the capillary speed.
  auto stirred = [&](double share, float drift) {
    const auto u = static_cast<float>(share * capillary);
    cl.vx.assign(n, drift), cl.vy.assign(n, 0.0f), cl.vz.assign(n, 0.0f);
    for (std::size_t i = 0; i + 1 < n; i += 2) cl.vx[i] += u, cl.vx[i + 1] -= u;
    return measure_drop(input_of(cl));
  };
  EXPECT_EQ(internal_motion_note(at_rest, gamma, rho), "") << "no velocities: nothing moves";
  EXPECT_EQ(internal_motion_note(stirred(0.09, 0), gamma, rho), "");
  const DropMetrics hot = stirred(0.2, 0);
  const std::string note = internal_motion_note(hot, gamma, rho);
  EXPECT_NE(note.find("rms about its centroid (20 % of its capillary speed"), std::string::npos)
      << note;
  // A drop that slides as fast as its particles move about it has a flow of its own.
  EXPECT_EQ(internal_motion_note(stirred(0.2, hot.internal_speed), gamma, rho), "");
  EXPECT_NE(internal_motion_note(stirred(0.2, 0.4f * hot.internal_speed), gamma, rho), "");
}

TEST(MeasureDynamic, CentroidVelocityAndInPlaneDirection) {
  Cloud cl = cloud_of(cap(90, 2000));
  const std::size_t n = cl.x.size();
  cl.vx.assign(n, 0.003f), cl.vy.assign(n, 0.05f), cl.vz.assign(n, 0.004f);
  cl.vx[0] += 0.001f * static_cast<float>(n);  // the mean moves by 0.001
  const DropMetrics m = measure_drop(input_of(cl));
  EXPECT_NEAR(m.centroid_velocity.x, 0.004, 1e-6);
  EXPECT_NEAR(m.centroid_velocity.y, 0.05, 1e-6);
  EXPECT_NEAR(m.centroid_velocity.z, 0.004, 1e-6);
  // The normal component does not count for the direction of motion.
  EXPECT_NEAR(m.motion_direction.x, std::sqrt(0.5), 1e-5);
  EXPECT_NEAR(m.motion_direction.y, 0, 1e-6);
  EXPECT_NEAR(m.motion_direction.z, std::sqrt(0.5), 1e-5);
}

TEST(MeasureResolution, LowResolution90DegreeCap) {
  const CapSample c = cap(90, 150);
  const DropMetrics m = measure_drop(input_of(cloud_of(c)));
  std::printf(
      "90 deg cap, %zu particles: static %.2f advancing %.2f receding %.2f, "
      "height error %+.2f s, footprint error %+.2f s\n",
      c.x.size(), m.contact_angle, m.advancing_angle, m.receding_angle, (m.height - c.height) / kS,
      (m.footprint_radius - c.footprint) / kS);
  EXPECT_NEAR(static_cast<double>(c.x.size()), 150, 15);
  EXPECT_NEAR(m.contact_angle, 90, 10.0);
}

TEST(MeasureResolution, TwoLayerDropFallsBackToTheStaticAngle) {
  // 158 particles of a 30 deg cap are two layers thick: no half profile can be fitted (a
  // circle fitted to it misses the apex), so advancing and receding report the static angle.
  const CapSample c = cap(30, 150);
  const DropMetrics m = measure_drop(input_of(cloud_of(c)));
  EXPECT_NEAR(m.height, 2 * kS, 0.01 * kS);
  EXPECT_NEAR(m.contact_angle, 30, 5.0);
  EXPECT_EQ(m.advancing_angle, m.contact_angle);
  EXPECT_EQ(m.receding_angle, m.contact_angle);
}

TEST(MeasureResolution, LargeCapConverges) {
  const CapSample c = cap(45, 100000);
  const DropMetrics m = measure_drop(input_of(cloud_of(c)));
  EXPECT_NEAR(m.contact_angle, 45, 1.0);
  EXPECT_NEAR(m.advancing_angle, 45, 1.5);
  EXPECT_NEAR(m.receding_angle, 45, 1.5);
  EXPECT_NEAR(m.footprint_radius, c.footprint, 0.5 * kS);
}

TEST(MeasureResolution, DisorderedPackingStillMeasures) {
  // Particles of a simulation are not on a lattice: jitter each coordinate by up to 0.3 s
  // (10 random packings per angle). Beside the holes this opens, interior particles score a
  // low filled fraction; the lopsidedness test and the trimmed fits keep them out.
  for (float theta : {30.f, 60.f, 90.f, 120.f, 150.f}) {
    double worst_static = 0, worst_dynamic = 0, worst_footprint = 0;
    for (unsigned seed = 1; seed <= 10; ++seed) {
      const CapSample c = cap(theta, 6000);
      Cloud cl = cloud_of(c);
      std::mt19937 rng(seed);
      std::uniform_real_distribution<float> jitter(-0.3f * kS, 0.3f * kS);
      for (std::size_t i = 0; i < cl.x.size(); ++i)
        cl.x[i] += jitter(rng), cl.y[i] += jitter(rng), cl.z[i] += jitter(rng);
      const DropMetrics m = measure_drop(input_of(cl));
      EXPECT_NEAR(m.contact_angle, theta, 3.0) << "seed " << seed;
      EXPECT_NEAR(m.advancing_angle, theta, 5.0) << "seed " << seed;
      EXPECT_NEAR(m.receding_angle, theta, 5.0) << "seed " << seed;
      worst_static = std::max(worst_static, std::fabs(m.contact_angle - double{theta}));
      worst_dynamic = std::max({worst_dynamic, std::fabs(m.advancing_angle - double{theta}),
                                std::fabs(m.receding_angle - double{theta})});
      worst_footprint =
          std::max(worst_footprint, std::fabs(double{m.footprint_radius} - c.footprint) / kS);
    }
    std::printf(
        "%3.0f deg cap, jitter 0.3 s, 10 packings: worst |error| static %.2f, "
        "adv/rec %.2f, footprint %.2f s\n",
        theta, worst_static, worst_dynamic, worst_footprint);
    EXPECT_LT(worst_footprint, 0.75) << theta;
  }
}

// A simulated puddle, not a lattice: its outer layer is packed tighter than a lattice's (in-plane
// spacing 0.89 s), so its particles' filled fraction reads 0.85-0.88 instead of a lattice
// surface's 0.79, at a lopsidedness of 0.11-0.12. With the fill test at a fixed 0.85 its top and
// sides were not surface: 68 surface particles, all in the bottom layer, and the Young-Laplace fit
// read 29 deg. The fitted angle must lie between the angles of the Young-Laplace drops of its
// volume that have its height and its footprint (the puddle is frozen, not exactly that shape).
TEST(MeasureSurface, ATightlyPackedSettledSurfaceIsFound) {
  std::ifstream file(std::string(SHIZUKU_SOURCE_DIR) + "/tests/data/settled_puddle.xyz");
  ASSERT_TRUE(file) << "tests/data/settled_puddle.xyz";
  std::string line;
  while (std::getline(file, line) && line.rfind('#', 0) == 0) {
  }
  const float s = std::stof(line);
  Cloud cl;
  for (float x, y, z; file >> x >> y >> z;) cl.x.push_back(x), cl.y.push_back(y), cl.z.push_back(z);
  ASSERT_EQ(cl.x.size(), 1204u);
  MeasureInput in = input_of(cl);
  in.spacing = s;
  in.particle_volume = s * s * s;
  in.capillary_length = static_cast<float>(testing::kWaterCapillaryLength);
  const DropMetrics m = measure_drop(in);
  ASSERT_EQ(m.particles, 1204);
  // The angles of the Young-Laplace drops of this volume with its height and with its footprint.
  const double lc = testing::kWaterCapillaryLength;
  const double by_height = reference::angle_for_height(double(m.volume), double(m.height), lc);
  const double by_footprint =
      reference::angle_for_footprint(double(m.volume), double(m.footprint_radius), lc);
  std::printf(
      "settled puddle: Young-Laplace fit %.1f deg; by its height %.1f, by its footprint %.1f\n",
      double(m.young_laplace_angle), by_height, by_footprint);
  EXPECT_GE(m.young_laplace_angle, std::min(by_height, by_footprint) - 3.0);
  EXPECT_LE(m.young_laplace_angle, std::max(by_height, by_footprint) + 3.0);
}

TEST(MeasureFootprint, AThinnedBottomLayerLeavesTheContactLine) {
  // On a weak wall the liquid's bottom layer is thinned evenly, to 0.7-0.8 of a layer at
  // 150 deg (docs/measurements.md §4). A count of the bottom slabs read that as a disc 19-23 %
  // too small; the outline of the slabs does not depend on how full they are. Here a quarter of
  // the bottom layer's particles, drawn at random, is taken out of lattice caps.
  for (float theta : {60.f, 110.f, 150.f}) {
    double worst = 0, least_short = 1e9;
    for (unsigned seed = 1; seed <= 5; ++seed) {
      const CapSample c = cap(theta, 6000);
      Cloud cl;
      std::mt19937 rng(seed);
      std::bernoulli_distribution drop_out(0.25);
      for (std::size_t i = 0; i < c.x.size(); ++i) {
        if (c.y[i] < kS && drop_out(rng)) continue;  // the bottom layer's centres are at s/2
        cl.x.push_back(c.x[i]), cl.y.push_back(c.y[i]), cl.z.push_back(c.z[i]);
      }
      const DropMetrics m = measure_drop(input_of(cl));
      worst = std::max(worst, std::fabs(double{m.footprint_radius} - c.footprint) / kS);
      least_short = std::min(least_short, (c.footprint - double{m.wetted_radius}) / kS);
    }
    std::printf(
        "%3.0f deg cap, a quarter of its bottom layer out: footprint within %.2f s, the count "
        "at least %.2f s short\n",
        theta, worst, least_short);
    EXPECT_LT(worst, 1.0) << theta;
    EXPECT_GT(least_short, 0.5) << theta;  // what the outline is for
  }
}

TEST(MeasureEdgeCases, EmptyDegenerateAndNonFiniteInput) {
  EXPECT_EQ(measure_drop(MeasureInput{}).particles, 0);
  Cloud cube;  // 8 particles: too few for a sphere fit, the cap fallback answers
  for (int i = 0; i < 8; ++i) {
    cube.x.push_back(static_cast<float>(i & 1) * kS);
    cube.y.push_back((static_cast<float>((i >> 1) & 1) + 0.5f) * kS);
    cube.z.push_back(static_cast<float>(i >> 2) * kS);
  }
  cube.x.push_back(NAN), cube.y.push_back(0), cube.z.push_back(0);
  MeasureInput in = input_of(cube);
  const DropMetrics m = measure_drop(in);
  EXPECT_EQ(m.particles, 8);
  EXPECT_NEAR(m.height, 2 * kS, 1e-3 * kS);
  // The cap of the same volume (8 s^3) and height (2 s): R = V / (pi h^2) + h / 3 = 1.303 s,
  // cos theta = 1 - h / R, so 122.3 deg, more than a hemisphere (it read 57.7, the mirror
  // image about 90 deg, until 2026-12-24).
  const double R = 8 / (4 * 3.14159265358979) * kS + 2.0 / 3 * kS;
  EXPECT_NEAR(m.contact_angle, std::acos(1 - 2 * kS / R) * 180 / 3.14159265358979, 0.05);
  EXPECT_GT(m.contact_angle, 122);
  EXPECT_EQ(m.advancing_angle, m.contact_angle);
  EXPECT_EQ(m.receding_angle, m.contact_angle);
  in.spacing = 0;
  EXPECT_EQ(measure_drop(in).particles, 0);
}

}  // namespace
}  // namespace shizuku
