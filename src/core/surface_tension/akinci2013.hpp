// Akinci, Akinci & Teschner 2013, "Versatile surface tension and adhesion for SPH fluids".
// Liquid-air surface tension from a cohesion term and a curvature (surface-area) term:
//   F_coh_ij  = - gamma m_i m_j C(|x_ij|) x_ij / |x_ij|                        (Eq. 1)
//   F_curv_ij = - gamma m_i (n_i - n_j),  n_i = h sum_j (m_j / rho_j) grad W_ij  (Eqs. 3-4)
//   F_st_ij   = K_ij (F_coh_ij + F_curv_ij),  K_ij = 2 rho0 / (rho_i + rho_j)   (Eq. 5)
//   C(r) = 32 / (pi h^9) * { (h - r)^3 r^3                 if 2r > h, r <= h
//                          { 2 (h - r)^3 r^3 - h^6 / 64     if r > 0, 2r <= h    (Eq. 2)
// Adhesion to a solid (their Eq. 6-7), the comparison wetting model:
//   F_adh_ib = - beta m_i Psi_b A(|x_ib|) x_ib / |x_ib|
//   A(r) = 0.007 / h^3.25 * (-4 r^2 / h + 6 r - 2 h)^(1/4)   if 2r > h, r <= h
// C and A are written in q = r / h so that no h^9 is ever formed in float. The argument of
// A's fourth root rounds slightly negative near q = 1/2 and q = 1: clamped to 0 (DESIGN §1).
//
// Units. As printed, gamma m_i m_j C(r) is not a force (N/m kg^2 / m^3); the paper works in
// simulation units. Shizuku keeps the kernel shapes and fixes the prefactors so that gamma is
// the physical surface tension in N/m:
//  - cohesion: a pair force kappa C(r) between particles of number density n = 1/s^3 has the
//    surface tension sigma = (pi n^2 / 8) kappa Int r^4 C(r) dr  (Kirkwood-Buff, g(r) = 1), so
//      kappa C(r) = gamma s c(q) / (4 pi I_q),  c = h^3 C,  I_q = Int_0^1 q^4 c(q) dq
//    for h = 2 s; the pair force is  F_coh_ij = - gamma s c(q) / (4 pi I_q) x_ij / |x_ij|.
//    The cohesion may reach further than the SPH kernel (fluid.cohesion_range, a s with a > 2;
//    docs/models.md): with q = r / (a s) the same tension needs (2 / a)^5 of that force, and
//    its internal pressure is 2 / a of the h = 2 s one.
//  - curvature: F_curv_ij = - gamma s (n_i - n_j)  (m_i replaced by the length s).
//  - adhesion: F_adh_ib = - beta S gamma s (Psi_b / (rho0 s^3)) (c_max / a_max) a(q) x_ib/|x_ib|
//    with S = kAdhesionScale chosen so that beta = 1 is where complete wetting begins
//    (cos theta ~ 2 beta - 1 by Young-Dupre).
// The effective tension of the discrete model differs from gamma by a resolution-independent
// factor; docs/models.md reports it.
#pragma once

#include <cmath>
#include <numbers>

namespace shizuku::akinci2013 {

/// C(r) * h^3 (i.e. C in units of 1 / h^3): 32/pi * {...}(q).
inline float cohesion_kernel_h3(float q) {
  constexpr float k = 32.0f / std::numbers::pi_v<float>;
  if (q > 1.0f || q <= 0.0f) return 0.0f;
  const float t = 1.0f - q;
  const float t3q3 = t * t * t * q * q * q;
  if (q > 0.5f) return k * t3q3;
  return k * (2.0f * t3q3 - 1.0f / 64.0f);
}

/// I_q = Int_0^1 q^4 c(q) dq for the cohesion kernel above (numerical quadrature).
inline constexpr float kCohesionMoment = 0.0075960314f;
/// Peak attraction of c(q) (at q = 1/2) and peak of a(q) (at q = 3/4).
inline constexpr float kCohesionPeak = 0.15915494f;
inline constexpr float kAdhesionPeak = 0.0049497475f;

/// Pair cohesion force magnitude (positive = attraction) in units of gamma * s.
inline float cohesion_force(float q) {
  return cohesion_kernel_h3(q) / (4.0f * std::numbers::pi_v<float> * kCohesionMoment);
}

/// cohesion_force for 0 < q <= 1 with a select instead of branches (vectorised loops).
inline float cohesion_force_in(float q) {
  constexpr float k = 32.0f / std::numbers::pi_v<float>;
  constexpr float scale = 1.0f / (4.0f * std::numbers::pi_v<float> * kCohesionMoment);
  const float t = 1.0f - q;
  const float t3q3 = t * t * t * q * q * q;
  return (k * scale) * (q > 0.5f ? t3q3 : 2.0f * t3q3 - 1.0f / 64.0f);
}

/// The factor on cohesion_force(r / (a s)) that keeps gamma the Kirkwood-Buff tension of a
/// cohesion of support a s: sigma ~ a^5 Int q^4 F dq, so (2 / a)^5 (1 for the kernel's h = 2 s).
inline float cohesion_range_factor(float range_in_spacings) {
  const float k = 2.0f / range_in_spacings;
  return k * k * k * k * k;
}

/// I_3 = Int_0^1 q^3 c(q) dq, for the virial (internal) pressure of the cohesion.
inline constexpr float kCohesionMoment3 = 0.011723467f;

/// Internal pressure [Pa] of the cohesion in a uniform bulk of spacing s (virial theorem,
/// g(r) = 1): P = (2 pi n^2 / 3) Int r^3 F(r) dr = (8/3) (I_3 / I_q) gamma / s for h = 2 s, and
/// 2 / a of that for a support of a s at the same tension.
inline float cohesive_pressure(float gamma, float spacing, float range_in_spacings = 2.0f) {
  return (8.0f / 3.0f) * (kCohesionMoment3 / kCohesionMoment) * gamma / spacing *
         (2.0f / range_in_spacings);
}

/// a(q) = A(r) h^3 = 0.007 (-4 q^2 + 6 q - 2)^(1/4) for 1/2 < q <= 1.
inline float adhesion_kernel_h3(float q) {
  if (q > 1.0f || q <= 0.5f) return 0.0f;
  float arg = -4.0f * q * q + 6.0f * q - 2.0f;
  if (arg < 0.0f) arg = 0.0f;  // float round-off near q = 1/2 and q = 1
  return 0.007f * std::sqrt(std::sqrt(arg));
}

/// Scale of the adhesion such that beta = 1 is the onset of complete wetting: by Young-Dupre,
/// cos theta = W_adh / gamma - 1, and the work of adhesion W_adh is proportional to beta, so
/// cos theta ~ 2 beta - 1. Measured: with the peak-matched prefactor, complete wetting set in
/// at beta ~ 0.083 (1/12) on a flat plate at s = 0.2 mm (docs/models.md).
inline constexpr float kAdhesionScale = 1.0f / 12.0f;

/// Adhesion force magnitude towards a boundary particle in units of beta * gamma * s, for a
/// boundary particle of relative volume psi_rel = Psi_b / (rho0 s^3).
inline float adhesion_force(float q, float psi_rel) {
  return psi_rel * adhesion_kernel_h3(q) * (kAdhesionScale * cohesion_force(0.5f) / kAdhesionPeak);
}

}  // namespace shizuku::akinci2013
