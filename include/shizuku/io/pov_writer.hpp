// POV-Ray scenes of a world's state (docs/exports.md): the fluid as a blob of particle
// components (as the original paper rendered its drops) or as the reconstructed surface mesh,
// a water material (ior 1.33, fresnel reflection, filter), the solids, and a camera and area
// light framed on the drops. One POV unit is one millimetre, and the scene's right-handed
// coordinates map to POV-Ray's left-handed ones by z -> -z (the picture is not mirrored).
//
// A frame file is self-contained (no #include), and a wrapper may declare before including it:
//   Shizuku_Show_Ift = 1       marks the particles that receive interfacial tension in red
//   Shizuku_Label = "text"     writes a caption in the top-left corner (fonts: povray-includes)
#pragma once

#include <string>
#include <vector>

#include "shizuku/config.hpp"
#include "shizuku/world.hpp"

namespace shizuku::io {

struct PovOptions {
  enum class Fluid { kBlob, kMesh };
  Fluid fluid = Fluid::kBlob;
  /// Blob component radius / mesh smoothing radius, in particle spacings.
  float radius = 2.0f;
  /// Half-width of the framed region [m]; <= 0 frames the drops automatically, from their
  /// volume-equivalent radius (so equal drops are shown at equal scale) and their extent. The
  /// drops framed are the connected ones of at least a tenth of the largest one's particles,
  /// and each one's extent is twice its rms distance from its centroid along x and z (a flat
  /// disc's radius): spray and a trail of particles left behind are drawn but do not widen
  /// the frame.
  float frame_half_width = 0.0f;
  /// Mesh fluid: the walls the liquid rests on (io::contact_walls), so its base meets the
  /// plate (SurfaceMeshOptions::walls).
  std::vector<SurfacePlane> walls;
  /// Camera elevation above the horizontal [deg] and azimuth about y [deg] (0 = looking along
  /// -z of the scene, so +x is to the right).
  float elevation_deg = 18.0f;
  float azimuth_deg = 0.0f;
};

/// The POV-Ray scene text for the fluid `f` of `scene` at time `time` [s]. `spacing` is the
/// particle spacing s [m] (World::constants().spacing).
std::string pov_scene(const SceneConfig& scene, const FluidParticles& f, float spacing, double time,
                      const PovOptions& options = {});

/// Writes pov_scene() to `path` atomically.
void write_pov(const std::string& path, const SceneConfig& scene, const FluidParticles& f,
               float spacing, double time, const PovOptions& options = {});

}  // namespace shizuku::io
