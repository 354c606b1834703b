// Resources a scene needs, estimated from its configuration before anything is allocated, so an
// absurd scene (a 1 m drop at 0.1 mm spacing) is refused with the numbers instead of dying in
// the allocator or swapping the machine to a halt.
#pragma once

#include <cstdint>
#include <string>

#include "shizuku/config.hpp"

namespace shizuku::io {

struct MemoryEstimate {
  double fluid_particles = 0;     ///< drops sampled at the particle spacing
  double boundary_particles = 0;  ///< solid surfaces sampled at half the spacing
  double grid_cells = 0;          ///< cells of the two neighbour grids (cell h / 2)
  double output_bytes = 0;        ///< the largest frame export's peak, built in memory [B]
  double bytes = 0;               ///< total [B]
};

/// Bytes per fluid particle: the particle arrays (~100 B), the step's scratch and sort
/// buffers, the grid keys and the wetted layer's share (4 B, on the relaxing liquid over a
/// coloured solid). World::memory_bytes() reads about 165 B at 20,000 particles, the boundary
/// included; Resources.EstimateBoundsTheMemoryOfASteppedWorld keeps the estimate above it.
inline constexpr double kBytesPerFluidParticle = 200;
/// Peak bytes per fluid particle of one frame's export beyond the world, measured on rest.json
/// at 200,000 particles (peak RSS less the world's): a ParaView frame 418 B (the arrays'
/// copies, the appended block, the file text), a surface mesh 665 B (the colour grid, the
/// triangles, the file), a POV-Ray frame ~100 B (its text).
inline constexpr double kBytesPerParticleVtkFrame = 450;
inline constexpr double kBytesPerParticleMesh = 700;
inline constexpr double kBytesPerParticlePovFrame = 120;
/// Bytes per boundary particle: 11 arrays and the sort buffers.
inline constexpr double kBytesPerBoundaryParticle = 64;
/// Bytes per grid cell: the cell start table of each of the two grids.
inline constexpr double kBytesPerGridCell = 8;

/// An upper-side estimate from the configuration alone (no sampling, no allocation).
MemoryEstimate estimate_memory(const SceneConfig& scene);

/// MemAvailable from /proc/meminfo [B]; 0 when unknown.
std::uint64_t available_memory_bytes();

/// Empty when the scene fits in `available` bytes (0 = unknown: only the hard limits apply),
/// else one line: "this scene needs 41 GB of memory (...); 24 GB are available; raise
/// simulation.particle_spacing (now 0.0002 m)". `advice`, where given, replaces that last part
/// (the bench's knob is its particle count).
std::string check_memory(const SceneConfig& scene, std::uint64_t available,
                         const std::string& advice = "");

/// "41 GB", "350 MB", "12 kB".
std::string human_bytes(double bytes);

}  // namespace shizuku::io
