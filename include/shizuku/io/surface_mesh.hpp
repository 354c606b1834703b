// Surface reconstruction of the fluid: a smoothed particle field on a grid, contoured by
// marching tetrahedra into a closed, consistently oriented triangle mesh (OBJ / PLY).
// The method and its measured speed and accuracy are in docs/exports.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "shizuku/measure.hpp"
#include "shizuku/world.hpp"

namespace shizuku::io {

struct SurfaceMeshOptions {
  float spacing = 0;    ///< particle spacing s [m] (required, > 0)
  float radius = 2.0f;  ///< smoothing radius R of the field, in spacings (default h = 2 s)
  float cell = 0.5f;    ///< grid cell, in spacings
  float iso = 0.5f;     ///< iso level of the colour field, which is 1 inside the fluid
  /// Solid planes the fluid rests on (e.g. World::contact_plane()). Where the lowest particle
  /// near a wall rests on it (within 1.25 s), particles within the smoothing radius of the
  /// liquid's base (half a spacing below that particle) are mirrored through the base and the
  /// field is cut at the wall, so the mesh meets the wall with a flat base instead of leaving
  /// the gap the liquid rests above it; liquid above a wall is mirrored through the wall.
  /// Empty = free surface all round.
  std::vector<SurfacePlane> walls;
};

/// A triangle mesh, triangles counter-clockwise seen from outside (normals point out).
struct TriangleMesh {
  std::vector<float> vertices;           ///< x y z per vertex [m]
  std::vector<float> normals;            ///< x y z unit normal per vertex (may be empty)
  std::vector<std::uint32_t> triangles;  ///< three vertex indices per triangle
  std::size_t vertex_count() const { return vertices.size() / 3; }
  std::size_t triangle_count() const { return triangles.size() / 3; }
};

/// Reconstructs the surface of the particles at positions (x[i], y[i], z[i]), i < n: the colour
/// field C(p) = sum_j s^3 W(|p - x_j|, R) (poly6 kernel, about 1 inside the fluid and 0 outside)
/// sampled on a grid of `cell` spacings and contoured at C = iso by marching tetrahedra (six
/// tetrahedra per grid cube along its main diagonal). The result is closed for any input
/// because the grid extends past the field's support; each drop is one component. Vertex
/// normals are the normalised negative field gradient. Throws std::invalid_argument on a bad
/// option.
TriangleMesh reconstruct_surface(const float* x, const float* y, const float* z, std::size_t n,
                                 const SurfaceMeshOptions& options);
TriangleMesh reconstruct_surface(const FluidParticles& fluid, const SurfaceMeshOptions& options);

/// The walls a world's liquid rests on, for SurfaceMeshOptions::walls: its contact plane while
/// a particle is near a solid, none otherwise.
std::vector<SurfacePlane> contact_walls(const World& world);

/// Volume enclosed by a closed, outward-oriented mesh (divergence theorem) [m^3].
double enclosed_volume(const TriangleMesh& mesh);

/// Edges that do not belong to exactly two triangles traversing them in opposite directions.
/// 0 means the mesh is closed and consistently oriented (watertight).
std::size_t open_edges(const TriangleMesh& mesh);

/// Wavefront OBJ (v, vn, f v//vn), written atomically.
void write_obj(const std::string& path, const TriangleMesh& mesh);
/// Binary little-endian PLY (float x y z nx ny nz; uchar-count uint index faces), atomically.
void write_ply(const std::string& path, const TriangleMesh& mesh);

}  // namespace shizuku::io
