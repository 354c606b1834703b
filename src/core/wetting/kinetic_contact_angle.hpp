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
//    holds a drop on a gentle slope;
//  - where k_ift is 0 (the relaxing liquid: beta sets its angle, there is no Abe force to
//    follow) the term acts on every particle near the solid, not only on those Abe's criterion
//    N_i < c picks, with f^ the direction the Abe force would have, sum unit(x_j - x_i). On the
//    footprint's interior that direction is along the wall normal, and so is most of a resting
//    first-layer particle's velocity (its jitter), so |v^ . f^| is not small there: on this
//    liquid the term is a friction over the wetted footprint, strongest at the rim (measured,
//    and the velocity along the solid only, which moves it to the rim without splitting the
//    held drop's angles more: docs/calibration.md). On Abe's set alone a liquid without a yield
//    stress flows over its held rim: the front particles are buried (N_i passes c), drop out of
//    the set and are released, and the drop creeps at 1-4 mm/s at any tilt instead of pinning
//    (docs/calibration.md, "The relaxing liquid on an incline").
#pragma once

#include <cmath>

namespace shizuku::kinetic_contact_angle {

/// Below this speed relative to the solid [m/s] a particle counts as at rest.
inline constexpr float kRestSpeed = 1.0e-4f;

/// Whether a particle near the solid receives the resistance (given k_ca > 0): Abe's set where
/// the Abe force acts (k_ift != 0), every particle near the solid where it does not.
inline bool receives_resistance(bool receives_ift, float k_ift) {
  return receives_ift || k_ift == 0;
}

/// Velocity change [m/s] along -v^ this step: min(v* . v^, dt F / m), F = k_ca |v^ . f^| gamma s,
/// with `cos_vf` = v^ . f^ (f^ the unit direction of the Abe force).
inline float velocity_reduction(float v_rel_len, float cos_vf, float k_ca, float gamma,
                                float spacing, float mass, float dt) {
  const float force = k_ca * std::fabs(cos_vf) * gamma * spacing;
  const float dv = dt * force / mass;
  return dv < v_rel_len ? dv : v_rel_len;
}

}  // namespace shizuku::kinetic_contact_angle
