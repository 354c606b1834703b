#include "shizuku/young_laplace.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace shizuku::reference {
namespace {

constexpr double kPi = std::numbers::pi;

double radians(double deg) {
  return deg * kPi / 180.0;
}

/// The profile for apex radius b (lengths in units of l_c): integrates from the apex until
/// phi reaches theta or the volume reaches `v_stop`, in steps of `step` min(b, 1). Returns the
/// drop (height, footprint, volume, the angle where it ends) in units of l_c; with
/// `keep_profile`, (r, z) about every 0.01 min(b, 1) of arc.
SessileDrop integrate_profile(double b, double theta, bool keep_profile, double step,
                              double v_stop = std::numeric_limits<double>::infinity()) {
  // State y = (r, z, phi, V); V accumulates pi r^2 dz (the volume of the drop above depth z).
  using State = std::array<double, 4>;
  auto rhs = [b](const State& y, State& d) {
    const double r = y[0], z = y[1], phi = y[2];
    d[0] = std::cos(phi);
    d[1] = std::sin(phi);
    // At the apex sin(phi)/r -> dphi/ds = 1/b: the two principal curvatures are equal.
    const double sin_over_r = r > 1e-12 ? std::sin(phi) / r : 1.0 / b;
    d[2] = 2.0 / b + z - sin_over_r;
    d[3] = kPi * r * r * std::sin(phi);
  };
  // Step: a small fraction of the smaller of b and the capillary length.
  const double ds = std::min(b, 1.0) * step;
  const int keep_every = std::max(1, static_cast<int>(std::lround(1e-2 / step)));
  // Start just off the apex on the osculating sphere (avoids the 0/0 at r = 0).
  const double s0 = ds;
  State y{b * std::sin(s0 / b), b * (1 - std::cos(s0 / b)), s0 / b, 0.0};
  SessileDrop out;
  out.apex_radius = b;
  if (keep_profile) {
    out.r.push_back(0);
    out.z.push_back(0);
  }
  for (int iter = 0; iter < 50'000'000; ++iter) {
    State k1, k2, k3, k4, t;
    rhs(y, k1);
    for (int i = 0; i < 4; ++i) t[i] = y[i] + 0.5 * ds * k1[i];
    rhs(t, k2);
    for (int i = 0; i < 4; ++i) t[i] = y[i] + 0.5 * ds * k2[i];
    rhs(t, k3);
    for (int i = 0; i < 4; ++i) t[i] = y[i] + ds * k3[i];
    rhs(t, k4);
    State next;
    for (int i = 0; i < 4; ++i) next[i] = y[i] + ds / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    if (next[2] >= theta || next[3] >= v_stop) {  // interpolate to the first of the two
      const double inf = std::numeric_limits<double>::infinity();
      const double f_theta = next[2] >= theta ? (theta - y[2]) / (next[2] - y[2]) : inf;
      const double f_volume = next[3] >= v_stop ? (v_stop - y[3]) / (next[3] - y[3]) : inf;
      const double f = std::clamp(std::min(f_theta, f_volume), 0.0, 1.0);
      for (int i = 0; i < 4; ++i) y[i] += f * (next[i] - y[i]);
      break;
    }
    if (next[0] <= 0 || next[2] <= y[2] - 1e-9)  // phi stopped growing: no such contact angle
      throw std::runtime_error("young_laplace: the profile does not reach the contact angle");
    y = next;
    if (keep_profile && iter % keep_every == 0) {
      out.r.push_back(y[0]);
      out.z.push_back(y[1]);
    }
  }
  if (keep_profile) {
    out.r.push_back(y[0]);
    out.z.push_back(y[1]);
  }
  out.footprint_radius = y[0];
  out.height = y[1];
  out.contact_angle_deg = y[2] * 180.0 / kPi;
  // V so far counts discs from the apex down; the drop's volume is that, plus the
  // approximately conical sliver missed at the start (negligible at ds << b).
  out.volume = y[3];
  return out;
}

/// A drop integrated in units of l_c, in metres.
SessileDrop in_metres(SessileDrop d, double lc) {
  d.height *= lc;
  d.footprint_radius *= lc;
  d.apex_radius *= lc;
  d.volume *= lc * lc * lc;
  for (double& x : d.r) x *= lc;
  for (double& x : d.z) x *= lc;
  return d;
}

}  // namespace

SessileDrop spherical_cap(double volume, double theta_deg) {
  const double th = radians(theta_deg);
  const double c = std::cos(th);
  const double R = std::cbrt(3.0 * volume / (kPi * (1 - c) * (1 - c) * (2 + c)));
  SessileDrop d;
  d.apex_radius = R;
  d.contact_angle_deg = theta_deg;
  d.height = R * (1 - c);
  d.footprint_radius = R * std::sin(th);
  d.volume = volume;
  return d;
}

SessileDrop young_laplace(double volume, double theta_deg, double capillary_length) {
  return young_laplace(volume, theta_deg, capillary_length, kReferenceStep);
}

SessileDrop young_laplace(double volume, double theta_deg, double capillary_length, double step) {
  if (!(volume > 0) || !(capillary_length > 0) || !(theta_deg > 0.5 && theta_deg < 179.5))
    throw std::invalid_argument("young_laplace: need volume > 0, l_c > 0, 0.5 < theta < 179.5");
  if (!(step > 0 && step <= kMaxStep))
    throw std::invalid_argument("young_laplace: need 0 < step <= 0.1");
  const double lc = capillary_length;
  const double v = volume / (lc * lc * lc);  // dimensionless volume
  const double theta = radians(theta_deg);
  // The volume grows monotonically with the apex radius b: bracket, then bisect on log b.
  const double b_cap = spherical_cap(v, theta_deg).apex_radius;  // b of the gravity-free cap
  double lo = b_cap * 0.999, hi = b_cap;
  // Gravity flattens the drop: for the same volume, the apex is flatter (b larger).
  while (integrate_profile(hi, theta, false, step).volume < v) hi *= 2.0;
  while (integrate_profile(lo, theta, false, step).volume > v) lo *= 0.5;
  // Bisect to well below the step's accuracy (the reference step: 1e-9; the fast one: 1e-7).
  const double tol = step < 1e-3 ? 1e-9 : 1e-7;
  for (int it = 0; it < 60 && hi / lo > 1 + tol; ++it) {
    const double mid = std::sqrt(lo * hi);
    (integrate_profile(mid, theta, false, step).volume < v ? lo : hi) = mid;
  }
  SessileDrop d = integrate_profile(std::sqrt(lo * hi), theta, true, step);
  return in_metres(std::move(d), lc);
}

SessileDrop young_laplace_for_apex(double volume, double apex_radius, double capillary_length,
                                   double step) {
  if (!(volume > 0) || !(capillary_length > 0) || !(apex_radius > 0))
    throw std::invalid_argument("young_laplace_for_apex: need volume, apex radius and l_c > 0");
  if (!(step > 0 && step <= kMaxStep))
    throw std::invalid_argument("young_laplace_for_apex: need 0 < step <= 0.1");
  const double lc = capillary_length;
  // Up to 179.5 deg: a profile that closes before it holds the volume has no such drop.
  SessileDrop d =
      integrate_profile(apex_radius / lc, radians(179.5), true, step, volume / (lc * lc * lc));
  if (d.volume < volume / (lc * lc * lc) * (1 - 1e-9))
    throw std::runtime_error(
        "young_laplace_for_apex: the profile closes before it holds the volume");
  return in_metres(std::move(d), lc);
}

double bond_number(double volume, double capillary_length) {
  const double R = std::cbrt(3.0 * volume / (4.0 * kPi));
  return R * R / (capillary_length * capillary_length);
}

double puddle_height(double theta_deg, double capillary_length) {
  return 2.0 * capillary_length * std::sin(0.5 * radians(theta_deg));
}

namespace {
// The angle in [kFootprintAngleMinDeg, kFootprintAngleMaxDeg] at which `length` of the drop of
// `volume` (a quantity monotone in the angle) reaches `target`: bisection to 1e-5 deg.
template <class Length>
double bisect_angle(double volume, double target, double capillary_length, bool grows,
                    Length length) {
  double lo = kFootprintAngleMinDeg, hi = kFootprintAngleMaxDeg;
  while (hi - lo > 1e-5) {
    const double mid = 0.5 * (lo + hi);
    ((length(young_laplace(volume, mid, capillary_length)) < target) == grows ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}
}  // namespace

double angle_for_footprint(double volume, double footprint_radius, double capillary_length) {
  // The footprint of a drop of fixed volume shrinks as the angle grows.
  return bisect_angle(volume, footprint_radius, capillary_length, false,
                      [](const SessileDrop& d) { return d.footprint_radius; });
}

double angle_for_height(double volume, double height, double capillary_length) {
  return bisect_angle(volume, height, capillary_length, true,
                      [](const SessileDrop& d) { return d.height; });
}

}  // namespace shizuku::reference
