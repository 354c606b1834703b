// Kinetic (dynamic) contact angle: Sato, Moriya & Takahashi, "Interactive Water Drop Modeling
// Considering Kinetic Contact Angles", Eq. (4). Every particle that receives the Abe
// interfacial-tension force also receives a resistance
//   F_i_ca = k_ca |v_i^ . f_i_ift^| c_i^,     c_i^ = -v_i^,
// v_i the particle's velocity relative to the solid. |v^ . f^| is largest at the front and back
// of a moving drop (where the contact-line pull is along the motion) and smallest at its sides,
// so the front is held back (larger advancing angle) and the back is held (smaller receding).
//
// Choices where the paper is silent:
//  - k_ca is in units of gamma * s, like k_ift;
//  - v^ is the direction of the particle's velocity relative to the solid, as in the paper;
//    the velocity change is capped by what this step would leave along v^ after the other
//    forces (v* . v^), so the term never reverses a particle's velocity within a step;
//  - near v = 0 (|v| < kRestSpeed) the direction is undefined: v^ is then taken from v*, the
//    velocity this step's other forces would give, and the term acts as static friction: a
//    particle whose other forces are weaker than the resistance stays pinned, which is what
//    holds a drop on a gentle slope.
#pragma once

#include <cmath>

namespace shizuku::kinetic_contact_angle {

/// Below this speed relative to the solid [m/s] a particle counts as at rest.
inline constexpr float kRestSpeed = 1.0e-4f;

/// Velocity change [m/s] along -v^ this step: min(v* . v^, dt F / m), F = k_ca |v^ . f^| gamma s,
/// with `cos_vf` = v^ . f^ (f^ the unit direction of the Abe force).
inline float velocity_reduction(float v_rel_len, float cos_vf, float k_ca, float gamma,
                                float spacing, float mass, float dt) {
  const float force = k_ca * std::fabs(cos_vf) * gamma * spacing;
  const float dv = dt * force / mass;
  return dv < v_rel_len ? dv : v_rel_len;
}

}  // namespace shizuku::kinetic_contact_angle
