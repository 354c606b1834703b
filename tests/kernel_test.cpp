// Cubic spline kernel: normalisation, gradient consistency and antisymmetry, and the
// Akinci 2013 kernels' constants.
#include "kernel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "shizuku/vec3.hpp"
#include "surface_tension/akinci2013.hpp"

namespace shizuku {
namespace {

TEST(Kernel, IntegratesToOne) {
  const float h = 0.4f;
  const CubicKernel k(h);
  // Radial integral 4 pi Int r^2 W dr by the midpoint rule.
  const int n = 20000;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double r = (i + 0.5) * h / n;
    sum += 4.0 * M_PI * r * r * k.W(float(r)) * (h / n);
  }
  EXPECT_NEAR(sum, 1.0, 1e-4);
}

TEST(Kernel, LatticeSumNearOneAtSupportTwiceSpacing) {
  // Density by summation on the initial cubic lattice: sum_j W_ij s^3 ~ 1.
  const float s = 1.0f;
  const CubicKernel k(2 * s);
  double sum = 0;
  for (int z = -2; z <= 2; ++z)
    for (int y = -2; y <= 2; ++y)
      for (int x = -2; x <= 2; ++x) sum += k.W(s * std::sqrt(float(x * x + y * y + z * z)));
  EXPECT_NEAR(sum * s * s * s, 1.0, 0.02);
}

TEST(Kernel, GradientIsDerivativeAndAntisymmetric) {
  const CubicKernel k(1.0f);
  for (float r = 0.05f; r < 0.99f; r += 0.07f) {
    const float e = 1e-3f;
    const float numeric = (k.W(r + e) - k.W(r - e)) / (2 * e);
    // grad W = x_ij * grad_factor: along a unit direction the derivative is r * factor.
    EXPECT_NEAR(r * k.grad_factor(r), numeric, 2e-3f * k.sigma) << "r = " << r;
  }
  // grad W(x_i - x_j) = -grad W(x_j - x_i): the factor depends on |x| only, x_ij flips sign.
  const Vec3 xij{0.3f, -0.2f, 0.1f};
  const float f = k.grad_factor(length(xij));
  const Vec3 g_ij = xij * f, g_ji = (-xij) * f;
  EXPECT_FLOAT_EQ(g_ij.x, -g_ji.x);
  EXPECT_FLOAT_EQ(g_ij.y, -g_ji.y);
  EXPECT_FLOAT_EQ(g_ij.z, -g_ji.z);
  EXPECT_EQ(k.W(1.0f), 0.0f);
  EXPECT_EQ(k.grad_factor(1.01f), 0.0f);
}

TEST(Kernel, GradientsOfAFullNeighbourhoodSumToZero) {
  const CubicKernel k(2.0f);
  Vec3 sum;
  for (int z = -2; z <= 2; ++z)
    for (int y = -2; y <= 2; ++y)
      for (int x = -2; x <= 2; ++x) {
        const Vec3 xij{float(x), float(y), float(z)};
        sum += xij * k.grad_factor(length(xij));
      }
  EXPECT_NEAR(length(sum), 0.0f, 1e-6f);
}

TEST(Akinci2013, CohesionMomentsMatchQuadrature) {
  double i3 = 0, i4 = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double q = (i + 0.5) / n;
    const double c = akinci2013::cohesion_kernel_h3(float(q));
    i3 += q * q * q * c / n;
    i4 += q * q * q * q * c / n;
  }
  EXPECT_NEAR(i4, akinci2013::kCohesionMoment, 1e-6);
  EXPECT_NEAR(i3, akinci2013::kCohesionMoment3, 1e-6);
  // Repulsive core, attractive shell, peak attraction at q = 1/2.
  EXPECT_LT(akinci2013::cohesion_kernel_h3(0.1f), 0.0f);
  EXPECT_NEAR(akinci2013::cohesion_kernel_h3(0.5f), akinci2013::kCohesionPeak, 1e-6f);
}

TEST(Akinci2013, LongerCohesionKeepsItsTensionAndLowersItsInternalPressure) {
  // A pair force F(r) in a medium of number density 1/s^3 has the Kirkwood-Buff tension
  // (pi / 8) Int r^4 F dr / s^6 and the virial pressure (2 pi / 3) Int r^3 F dr / s^6. With
  // support a s and cohesion_range_factor(a) the tension is gamma at every a, and the pressure
  // is cohesive_pressure(gamma, s, a). Units: gamma = s = 1, F in gamma s.
  const double pi = std::numbers::pi;
  for (float a : {2.0f, 2.5f, 3.0f, 4.0f}) {
    double tension = 0, pressure = 0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
      const double r = a * (i + 0.5) / n, dr = double(a) / n;
      const double f = akinci2013::cohesion_range_factor(a) *
                       akinci2013::cohesion_force(static_cast<float>(r / a));
      tension += pi / 8 * r * r * r * r * f * dr;
      pressure += 2 * pi / 3 * r * r * r * f * dr;
    }
    EXPECT_NEAR(tension, 1.0, 1e-4) << "range " << a;
    EXPECT_NEAR(pressure, akinci2013::cohesive_pressure(1.0f, 1.0f, a), 1e-4) << "range " << a;
  }
  EXPECT_FLOAT_EQ(akinci2013::cohesion_range_factor(2), 1.0f);
  EXPECT_NEAR(akinci2013::cohesive_pressure(1, 1, 3), akinci2013::cohesive_pressure(1, 1) * 2 / 3,
              1e-6);
}

TEST(Akinci2013, AdhesionKernelIsFiniteNearItsEdges) {
  // The fourth root's argument rounds slightly negative near q = 1/2 and 1 in float.
  for (float q : {0.5f, std::nextafter(0.5f, 1.0f), 0.75f, std::nextafter(1.0f, 0.0f), 1.0f}) {
    const float a = akinci2013::adhesion_kernel_h3(q);
    EXPECT_TRUE(std::isfinite(a)) << q;
    EXPECT_GE(a, 0.0f) << q;
  }
  EXPECT_NEAR(akinci2013::adhesion_kernel_h3(0.75f), akinci2013::kAdhesionPeak, 1e-6f);
}

}  // namespace
}  // namespace shizuku
