// Which fluid particles can be seen at all. A particle whose kernel sphere is full of fluid is
// buried under at least two layers of others and never shows, from any direction: drawing it
// costs fragments (llvmpipe shades every covered pixel of every sprite) and changes no pixel.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "shizuku/world.hpp"

namespace shizuku::viewer {

/// N_i (fluid neighbours within h = 2 s) at and above which a particle counts as buried.
/// A full kernel sphere at rest density holds (4/3) pi (h/s)^3 - 1 = 32.5 neighbours; in a
/// settled drop the interior peaks at 33, the surface layer at 25 and the layer under it at
/// 28-29 (its kernel sphere is cut by a cap one spacing high, -15 %). 31 keeps both outer
/// layers and their spread: what the gaps between surface sprites show changes in 3-4 % of
/// the drop's pixels (tests/viewer_headless_test.cpp); at 27 whole surface sprites go (15 %).
/// A drop still on its sampling lattice (26 neighbours inside) is drawn whole.
inline constexpr std::uint16_t kBuriedNeighbours = 31;

/// True if particle i of `f` is buried (see kBuriedNeighbours). Particles next to a solid or
/// flagged (red) are never buried: their kernel sphere is cut by the solid, not by fluid.
bool buried(const FluidParticles& f, std::size_t i);

/// Writes the particles as (x, y, z, flags) quadruples into `out`, the visible ones first,
/// and returns how many are visible (all of them when `cull` is false, or before the first
/// step has counted neighbours).
std::size_t pack_visible_first(const FluidParticles& f, bool cull, std::vector<float>* out);

}  // namespace shizuku::viewer
