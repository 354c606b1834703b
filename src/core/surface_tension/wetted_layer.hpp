// The wetted layer of the relaxing liquid: where a solid stands in for liquid in the colour
// field, the Akinci 2013 curvature pair force does not act within the liquid's first layers on
// it. Shizuku's own rule (docs/models.md, "The wetted layer"):
//   F_curv_ij  ->  (1 - c_i c_j) F_curv_ij,   c_i = a(colour) S(d_i / s),
// d_i the height of particle i above the tangent plane of its nearest boundary particle, colour
// that particle's solid's wetting.colour, and S a smoothstep from 1 at d <= 1.5 s to 0 at
// d >= 2.5 s (the liquid layers on a flat wall sit at 1.0-1.1, 1.9-2.0 and 2.8-2.9 s: the first
// is cut, the second by about half, the third not). a(colour) rises linearly from 0 at colour
// 0.7, where the colour cancels the normal of a particle resting on a flat wall, to 1 at colour
// 1.2. The weight is symmetric in i and j and the force stays along x_ij, so momentum and
// angular momentum are conserved.
//
// Why. The curvature term pulls a particle towards its neighbours' mean normal. Past colour
// 0.7 the colour field reverses the normals of the particles resting on the solid, and between
// two of them the term then acts along the wall as a tension of the liquid-solid interface.
// With it, a drop spread past its angle is held there: drops settled from caps of 25 and 70 deg
// rested 16.6 deg apart (1 mm, 4003 particles, colour 1.78). With the cut they rest within
// 1.0 deg at that colour and 1.8 deg at 45 deg asked (colour 1.48). The price: the first
// layers' own liquid-air surface at the contact line loses the term too, and the drop's foot
// stands steeper than Young-Laplace's. So the cut grows with the reversal instead of being
// full from colour 1 on (2026-12-23): at 75 deg (colour 0.91 at 4000 particles, a 0.42) the
// drops from 1 mm to Bo 5 then have the Young-Laplace shape (the 1 mm drop against the drop of
// its footprint: -13.6 % -> +1.8 %; at 70 deg, a 0.6, too), and caps of 50 and 100 deg still
// settle within 3 deg. From a share of about 0.87 on the foot stays steep (65 deg at 0.87;
// at 45 deg 0.85 is Young-Laplace's, 0.89 steep), and the cut is full from colour 1.2, about
// 60 deg at 4000 particles: capped at 0.8 it would mend the 45 deg foot, but the colour table's
// two deposits then land 4.5-9.3 deg apart below about 50 deg (docs/models.md, "A cut that
// stops short of full"). At colour 0 (the beta table, the sliding and kinetic curves) the term
// is not cut at all.
#pragma once

#include <algorithm>

namespace shizuku::wetted_layer {

/// Heights above the solid, in spacings, of the full cut and of no cut.
inline constexpr float kFullBelow = 1.5f;
inline constexpr float kNoneAbove = 2.5f;

/// The colours between which the cut grows from none to full: from where the colour cancels a
/// flat wall's normal (0.71 measured, RelaxingLiquid.SolidsColourEntersTheNormalsLinearly) to
/// where the cut is needed whole (measured: docs/models.md, "The wetted layer").
inline constexpr float kCutFromColour = 0.7f;
inline constexpr float kCutFullColour = 1.2f;

/// a(colour): the part of the cut a solid of this colour takes.
inline float colour_weight(float colour) {
  return std::clamp((colour - kCutFromColour) / (kCutFullColour - kCutFromColour), 0.0f, 1.0f);
}

/// c_i for a particle `height_over_s` spacings above a solid of colour `colour`.
inline float share(float height_over_s, float colour) {
  const float a = colour_weight(colour);
  const float t = std::clamp((kNoneAbove - height_over_s) / (kNoneAbove - kFullBelow), 0.0f, 1.0f);
  return a * t * t * (3.0f - 2.0f * t);
}

}  // namespace shizuku::wetted_layer
