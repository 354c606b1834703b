// The Young–Laplace reference solver against its two analytic limits and its own consistency.
#include "shizuku/young_laplace.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace shizuku::reference {
namespace {

constexpr double kLc = 2.7e-3;  // capillary length of water [m]

double sphere_volume(double r) {
  return 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

TEST(YoungLaplace, SmallDropsAreSphericalCaps) {
  for (double theta : {30.0, 60.0, 90.0, 120.0, 150.0}) {
    const double v = sphere_volume(0.01 * kLc);  // Bond number 1e-4
    const SessileDrop yl = young_laplace(v, theta, kLc);
    const SessileDrop cap = spherical_cap(v, theta);
    EXPECT_NEAR(yl.height / cap.height, 1.0, 2e-3) << theta;
    EXPECT_NEAR(yl.footprint_radius / cap.footprint_radius, 1.0, 2e-3) << theta;
    EXPECT_NEAR(yl.volume / v, 1.0, 1e-6) << theta;
  }
}

TEST(YoungLaplace, CapOfNinetyDegreesIsAHemisphere) {
  const double r = 1e-3;
  const SessileDrop cap = spherical_cap(0.5 * sphere_volume(r), 90.0);
  EXPECT_NEAR(cap.height, r, 1e-12);
  EXPECT_NEAR(cap.footprint_radius, r, 1e-12);
}

TEST(YoungLaplace, LargeDropsApproachThePuddleHeight) {
  for (double theta : {60.0, 90.0, 140.0}) {
    const SessileDrop yl = young_laplace(sphere_volume(12 * kLc), theta, kLc);  // Bond 144
    EXPECT_NEAR(yl.height / puddle_height(theta, kLc), 1.0, 0.03) << theta;
    // A puddle is much wider than tall.
    EXPECT_GT(yl.footprint_radius, 8 * yl.height) << theta;
  }
}

TEST(YoungLaplace, GravityFlattensMonotonically) {
  double last_ratio = 2;
  for (double bond : {0.1, 0.5, 1.0, 2.0, 5.0}) {
    const double v = sphere_volume(std::sqrt(bond) * kLc);
    EXPECT_NEAR(bond_number(v, kLc), bond, 1e-9);
    const SessileDrop yl = young_laplace(v, 110.0, kLc);
    const double ratio = yl.height / spherical_cap(v, 110.0).height;
    EXPECT_LT(ratio, last_ratio) << bond;
    EXPECT_LT(ratio, 1.0) << bond;
    last_ratio = ratio;
  }
}

TEST(YoungLaplace, ProfileEndsAtTheContactLineWithTheGivenSlope) {
  const SessileDrop yl = young_laplace(sphere_volume(1.5e-3), 70.0, kLc);
  ASSERT_GT(yl.r.size(), 10u);
  const std::size_t n = yl.r.size();
  EXPECT_DOUBLE_EQ(yl.r.back(), yl.footprint_radius);
  EXPECT_DOUBLE_EQ(yl.z.back(), yl.height);
  const double slope = std::atan2(yl.z[n - 1] - yl.z[n - 2], yl.r[n - 1] - yl.r[n - 2]);
  EXPECT_NEAR(slope * 180 / std::numbers::pi, 70.0, 1.0);
}

TEST(YoungLaplace, AngleForFootprintInvertsTheProfile) {
  const double lc = 2.72e-3, v = 8.2e-8;  // Bond number ~1
  for (double theta : {45.0, 90.0, 150.0}) {
    const SessileDrop d = young_laplace(v, theta, lc);
    EXPECT_NEAR(angle_for_footprint(v, d.footprint_radius, lc), theta, 1e-3) << theta;
  }
}

TEST(YoungLaplace, AngleForHeightInvertsTheProfile) {
  const double lc = 2.72e-3;
  for (double v : {4.2e-9, 9.5e-7}) {  // Bond numbers ~0.13 and 5
    for (double theta : {30.0, 150.0}) {
      const SessileDrop d = young_laplace(v, theta, lc);
      EXPECT_NEAR(angle_for_height(v, d.height, lc), theta, 1e-3) << v << ", " << theta;
    }
  }
  // Out of reach: the ends of the range.
  EXPECT_NEAR(angle_for_height(4.2e-9, 0, lc), kFootprintAngleMinDeg, 1e-4);
  EXPECT_NEAR(angle_for_height(4.2e-9, 1.0, lc), kFootprintAngleMaxDeg, 1e-4);
}

// The fit's path (measure: young_laplace_angle): the drop of a given apex radius, in one
// integration, is the drop of the angle that apex radius was solved for; the fast step agrees
// with the reference one to ~1e-4; an apex too small to hold the volume is refused.
TEST(YoungLaplace, DropForApexRadiusInvertsTheProfile) {
  const double v = 8.2e-8;  // Bond number ~1
  for (double theta : {20.0, 45.0, 90.0, 150.0, 175.0}) {
    const SessileDrop d = young_laplace(v, theta, kLc);
    const SessileDrop e = young_laplace_for_apex(v, d.apex_radius, kLc, kReferenceStep);
    EXPECT_NEAR(e.contact_angle_deg, theta, 1e-3) << theta;
    EXPECT_NEAR(e.height, d.height, 1e-6 * d.height) << theta;
    EXPECT_NEAR(e.footprint_radius, d.footprint_radius, 1e-6 * d.footprint_radius) << theta;
    const SessileDrop fast = young_laplace(v, theta, kLc, 1e-2);
    EXPECT_NEAR(fast.height, d.height, 1e-4 * d.height) << theta;
    EXPECT_NEAR(fast.footprint_radius, d.footprint_radius, 1e-4 * d.footprint_radius) << theta;
  }
  const double r_sphere = std::cbrt(3 * v / (4 * 3.14159265358979));
  EXPECT_THROW(young_laplace_for_apex(v, 0.9 * r_sphere, kLc, 1e-2), std::runtime_error);
  EXPECT_THROW(young_laplace(v, 90, kLc, 0.0), std::invalid_argument);  // would never end
  EXPECT_THROW(young_laplace_for_apex(v, r_sphere, kLc, 0.5), std::invalid_argument);
}

TEST(YoungLaplace, RefusesImpossibleInput) {
  EXPECT_THROW(young_laplace(-1, 90, kLc), std::invalid_argument);
  EXPECT_THROW(young_laplace(1e-9, 0, kLc), std::invalid_argument);
  EXPECT_THROW(young_laplace(1e-9, 90, 0), std::invalid_argument);
}

}  // namespace
}  // namespace shizuku::reference
