// Weakly compressible SPH (Becker & Teschner 2007, "Weakly compressible SPH for free surface
// flows"): Tait equation of state and the symmetric pressure force.
//   p_i = B ((rho_i / rho0)^7 - 1),  B = rho0 c_s^2 / 7                       (Eq. 6)
//   a_i = - sum_j m_j (p_i / rho_i^2 + p_j / rho_j^2) grad W_ij              (Eq. 5)
// Choices where the paper is silent:
//  - negative pressures are clamped to 0: a drop has a free surface where summation
//    under-estimates density, and tension there would be spurious; cohesion is modelled
//    explicitly (Akinci 2013).
//  - a pairwise cohesion pulls the bulk together with an internal ("van der Waals") pressure
//    P_coh ~ 4 gamma / s, an order above the Laplace pressure. Left alone, the liquid would
//    have to compress by P_coh / (rho0 c_s^2) (~7 % at c_s = 5 m/s) to resist it. Adding P_coh
//    to the equation of state, p = B((rho/rho0)^7 - 1) + P_coh, puts the resting bulk at rho0
//    instead, so the sound speed only has to carry the Laplace and dynamic pressures.
//  - boundary particles contribute to density with Psi_b (Akinci 2012) and push with
//    a_i = - Psi_b p_i / rho_i^2 grad W_ib (Akinci 2012, Eq. 10).
//  - viscosity: the Laplacian form of Monaghan/Cleary with an effective kinematic
//    viscosity nu_eff = mu / rho0 + alpha c_s h / (2 (d + 2)) (physical + artificial),
//      a_i += 2 (d + 2) nu_eff sum_j (m_j / rho_j) (v_ij . x_ij) / (r^2 + 0.01 h^2) grad W_ij
#pragma once

namespace shizuku::wcsph {

/// Tait pressure plus the background pressure p0 that balances cohesion in the bulk,
/// clamped at zero.
inline float tait_pressure(float rho, float rho0, float stiffness, float p0) {
  const float r = rho / rho0;
  const float r2 = r * r;
  const float r7 = r2 * r2 * r2 * r;
  const float p = stiffness * (r7 - 1.0f) + p0;
  return p > 0.0f ? p : 0.0f;
}

/// Artificial viscosity expressed as an extra kinematic viscosity [m^2/s] (d = 3).
inline float artificial_kinematic_viscosity(float alpha, float sound_speed, float h) {
  return alpha * sound_speed * h / 10.0f;
}

}  // namespace shizuku::wcsph
