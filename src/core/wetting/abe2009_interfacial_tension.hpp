// Abe, Imura, Ikeda, Manabe & Chihara 2009, "Particle-based liquid simulation for water drop
// representation" (ITE Journal 63(7) 951-956), as summarised by Sato, Moriya & Takahashi,
// Eq. (3): for a fluid particle i near a solid with N_i fluid neighbours,
//   F_i_ift = (k_ift / N_i) * sum_j unit(x_j - x_i)     if N_i < c,   0 otherwise.
// N_i is smallest at the contact line and grows towards the inside of the drop, so the force
// acts at the contact line; the threshold c removes it from the inner base of a large drop,
// which lets drops larger than the capillary length flatten into puddles.
//
// Choices where the paper is silent (see docs/models.md):
//  - "near a solid": the particle's surface (centre distance minus s/2) is within `band` of the
//    nearest boundary particle (default band = s, i.e. the first fluid layer);
//  - N_i counts fluid neighbours within the support radius h = 2 s, self excluded;
//  - units: k_ift is given in units of gamma * s (the capillary force on one particle), so the
//    same k_ift means the same contact angle at every resolution and for every liquid;
//  - sign: with cohesion and a repulsive boundary the base state beads up (theta ~ 150-180 deg);
//    a positive k_ift pulls the contact line in and up (more hydrophobic), a negative k_ift
//    pushes it outward (hydrophilic). Signed k_ift spans the whole range of angles.
#pragma once

namespace shizuku::abe2009 {

/// Whether particle i receives the force: near a solid and N_i below the threshold
/// (c <= 0 disables the threshold). A particle without neighbours receives nothing.
inline bool receives_force(int neighbours, float c) {
  return neighbours > 0 && (c <= 0.0f || static_cast<float>(neighbours) < c);
}

/// Force scale per unit direction sum: k_ift [gamma s units] * gamma s / N_i  [N].
inline float force_scale(float k_ift, float gamma, float spacing, int neighbours) {
  return k_ift * gamma * spacing / static_cast<float>(neighbours);
}

}  // namespace shizuku::abe2009
