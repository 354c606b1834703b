// Surface reconstruction: colour field on a grid + marching tetrahedra (docs/exports.md).
//
// Field. C(p) = sum_j V W(|p - x_j|, R) with V = s^3 (the volume a particle stands for, m/rho0)
// and the poly6 kernel W = 315 / (64 pi R^9) (R^2 - r^2)^3 (Mueller et al. 2003), which needs no
// square root. Inside the fluid C is about 1, outside 0, and for a flat free surface the level
// C = 1/2 lies half a spacing beyond the last particle layer, where the fluid's volume ends, so
// the enclosed volume matches N s^3 up to the rounding of convex parts by the kernel.
//
// Contouring. Every grid cube is cut into six tetrahedra around its main diagonal (Kuhn/
// Freudenthal); a tetrahedron has no ambiguous case, so neighbouring cells always agree on a
// shared face and the mesh is closed by construction (classic marching cubes needs its
// ambiguous-face cases resolved consistently to get that). A vertex lives on a grid edge and is
// shared through a hash map keyed by the edge, so the mesh is indexed, not a triangle soup.
// Orientation: each triangle is turned so that its normal points from the inside corners of
// its tetrahedron to the outside ones; this is decided on the edge midpoints, which are never
// degenerate, and the interpolated triangle has the same orientation (docs/exports.md).

#include "shizuku/io/surface_mesh.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <unordered_map>

#include "shizuku/io/results.hpp"

namespace shizuku::io {
namespace {

struct Grid {
  double ox = 0, oy = 0, oz = 0;  // position of node (0, 0, 0) [m]
  double dx = 0;                  // node spacing [m]
  int nx = 0, ny = 0, nz = 0;
  std::vector<float> value;
  std::size_t index(int i, int j, int k) const {
    return std::size_t(i) + std::size_t(nx) * (std::size_t(j) + std::size_t(ny) * std::size_t(k));
  }
  std::array<double, 3> position(int i, int j, int k) const {
    return {ox + dx * i, oy + dx * j, oz + dx * k};
  }
};

/// Height above a wall [spacings] below which the lowest particle counts as resting on it.
constexpr double kRestingHeight = 1.25;

Grid splat(const float* x, const float* y, const float* z, std::size_t n,
           const SurfaceMeshOptions& o) {
  const double s = o.spacing, r = o.radius * s, dx = o.cell * s;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (std::size_t i = 0; i < n; ++i) {
    const double p[3] = {x[i], y[i], z[i]};
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  }
  // Two cells of margin past the support: the boundary nodes are exactly 0, below any iso > 0.
  const double margin = r + 2 * dx;
  Grid g;
  g.dx = dx;
  g.ox = lo[0] - margin;
  g.oy = lo[1] - margin;
  g.oz = lo[2] - margin;
  // Counted in double first: a non-finite or huge extent must not reach the int conversion.
  auto count = [&](int a) { return std::ceil((hi[a] - lo[a] + 2 * margin) / dx) + 1; };
  const double cells = count(0) * count(1) * count(2);
  if (!(cells <= 2.0e9))
    throw std::invalid_argument("surface mesh: grid of " + std::to_string(cells) +
                                " nodes is too large (or a position is not finite)");
  g.nx = int(count(0));
  g.ny = int(count(1));
  g.nz = int(count(2));
  g.value.assign(std::size_t(g.nx) * g.ny * g.nz, 0.0f);

  const double r2 = r * r;
  const double w0 = s * s * s * 315.0 / (64.0 * std::numbers::pi * std::pow(r, 9));
  // Serial scatter in particle order: the same input always gives the same mesh.
  auto add = [&](double px, double py, double pz) {
    const int i0 = std::max(0, int(std::ceil((px - r - g.ox) / dx)));
    const int i1 = std::min(g.nx - 1, int(std::floor((px + r - g.ox) / dx)));
    const int j0 = std::max(0, int(std::ceil((py - r - g.oy) / dx)));
    const int j1 = std::min(g.ny - 1, int(std::floor((py + r - g.oy) / dx)));
    const int k0 = std::max(0, int(std::ceil((pz - r - g.oz) / dx)));
    const int k1 = std::min(g.nz - 1, int(std::floor((pz + r - g.oz) / dx)));
    for (int k = k0; k <= k1; ++k) {
      const double dz = g.oz + dx * k - pz;
      for (int j = j0; j <= j1; ++j) {
        const double dy = g.oy + dx * j - py;
        const double dyz = dy * dy + dz * dz;
        if (dyz >= r2) continue;
        float* row = &g.value[g.index(0, j, k)];
        for (int i = i0; i <= i1; ++i) {
          const double ddx = g.ox + dx * i - px;
          const double q = r2 - (ddx * ddx + dyz);
          if (q > 0) row[i] += float(w0 * q * q * q);
        }
      }
    }
  };
  // Liquid resting on a wall sits about 0.9 s above its boundary particles (0.7-1.1 s), so its
  // own surface ends about 0.4 s above the wall. Mirrored through the wall itself, the images
  // would leave a gap of twice that, where the field stays below the iso level and the mesh
  // would not reach the plate. Where the lowest particle near a wall rests on it (within
  // kRestingHeight) they are mirrored through the liquid's base instead, half a spacing below
  // that particle, and the field is cut at the wall (below); liquid still above a wall (a drop
  // falling onto it) is mirrored through the wall, and keeps its gap.
  auto distance = [&](const SurfacePlane& w, std::size_t p) {
    return (x[p] - w.point.x) * w.normal.x + (y[p] - w.point.y) * w.normal.y +
           (z[p] - w.point.z) * w.normal.z;
  };
  std::vector<double> base(o.walls.size(), 0.0);
  for (std::size_t wi = 0; wi < o.walls.size(); ++wi) {
    double lowest = r;
    for (std::size_t p = 0; p < n; ++p)
      if (const double d = distance(o.walls[wi], p); d >= 0 && d < lowest) lowest = d;
    base[wi] = lowest <= kRestingHeight * s ? std::max(0.0, lowest - 0.5 * s) : 0.0;
  }
  for (std::size_t p = 0; p < n; ++p) {
    add(x[p], y[p], z[p]);
    // Mirror images through the walls it is near: the field sees fluid continue past the wall.
    for (std::size_t wi = 0; wi < o.walls.size(); ++wi) {
      const SurfacePlane& w = o.walls[wi];
      const double d = distance(w, p) - base[wi];
      if (d >= 0 && d < r)
        add(x[p] - 2 * d * w.normal.x, y[p] - 2 * d * w.normal.y, z[p] - 2 * d * w.normal.z);
    }
  }
  // ... and is cut at the wall: nodes behind it are outside. Images lie less than r behind the
  // wall, so nodes deeper than 2 r get nothing from them; fluid that really is that far behind
  // a wall (fallen past the edge of a plate) keeps its surface.
  for (const SurfacePlane& w : o.walls)
    for (int k = 0; k < g.nz; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
          const auto q = g.position(i, j, k);
          const double d = (q[0] - w.point.x) * w.normal.x + (q[1] - w.point.y) * w.normal.y +
                           (q[2] - w.point.z) * w.normal.z;
          if (d < 0 && d > -(2 * r + dx)) g.value[g.index(i, j, k)] = 0;
        }
  return g;
}

struct Contour {
  const Grid& g;
  float iso;
  TriangleMesh mesh;
  std::unordered_map<std::uint64_t, std::uint32_t> edge_vertex;

  // Field gradient at a node by central differences (nodes next to the border never carry a
  // crossing, but clamp anyway).
  std::array<double, 3> gradient(int i, int j, int k) const {
    auto v = [&](int a, int b, int c) {
      a = std::clamp(a, 0, g.nx - 1);
      b = std::clamp(b, 0, g.ny - 1);
      c = std::clamp(c, 0, g.nz - 1);
      return double(g.value[g.index(a, b, c)]);
    };
    return {v(i + 1, j, k) - v(i - 1, j, k), v(i, j + 1, k) - v(i, j - 1, k),
            v(i, j, k + 1) - v(i, j, k - 1)};
  }

  // The vertex on the grid edge from node (i,j,k) (corner code 0) along corner code d (bits:
  // 1 = +x, 2 = +y, 4 = +z), created on first use.
  std::uint32_t vertex(int i, int j, int k, int d) {
    const std::uint64_t key = std::uint64_t(g.index(i, j, k)) * 8 + std::uint64_t(d);
    auto [it, inserted] = edge_vertex.try_emplace(key, std::uint32_t(mesh.vertex_count()));
    if (!inserted) return it->second;
    const int i2 = i + (d & 1), j2 = j + ((d >> 1) & 1), k2 = k + ((d >> 2) & 1);
    const double va = g.value[g.index(i, j, k)], vb = g.value[g.index(i2, j2, k2)];
    // One end is above iso and one at or below, so va != vb and t is in [0, 1].
    const double t = std::clamp((double(iso) - va) / (vb - va), 0.0, 1.0);
    const auto pa = g.position(i, j, k), pb = g.position(i2, j2, k2);
    const auto ga = gradient(i, j, k), gb = gradient(i2, j2, k2);
    double nrm[3], len2 = 0;
    for (int a = 0; a < 3; ++a) {
      mesh.vertices.push_back(float(pa[a] + t * (pb[a] - pa[a])));
      nrm[a] = -(ga[a] + t * (gb[a] - ga[a]));  // the field falls outward
      len2 += nrm[a] * nrm[a];
    }
    const double inv = len2 > 0 ? 1.0 / std::sqrt(len2) : 0.0;
    for (double c : nrm) mesh.normals.push_back(float(c * inv));
    return it->second;
  }

  void cube(int i, int j, int k) {
    float v[8];
    int above = 0;
    for (int c = 0; c < 8; ++c) {
      v[c] = g.value[g.index(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1))];
      above += v[c] > iso;
    }
    if (above == 0 || above == 8) return;
    // Six tetrahedra 0 -> a -> a|b -> 7 for the orderings (a, b) of the axis bits.
    static constexpr int kAxes[6][2] = {{1, 2}, {1, 4}, {2, 1}, {2, 4}, {4, 1}, {4, 2}};
    for (const auto& ab : kAxes) tetrahedron(i, j, k, {0, ab[0], ab[0] | ab[1], 7}, v);
  }

  // Corner codes of one tetrahedron; along any of its edges the codes are nested (one is a
  // subset of the other), so an edge is (lower corner, difference bits).
  void tetrahedron(int i, int j, int k, std::array<int, 4> c, const float* v) {
    int in[4], out[4], ni = 0, no = 0;
    for (int q = 0; q < 4; ++q) (v[c[q]] > iso ? in[ni++] : out[no++]) = c[q];
    if (ni == 0 || ni == 4) return;
    auto edge = [&](int a, int b) {
      const int lo = std::min(a, b), hi = std::max(a, b);  // nested codes: lo is the subset
      return vertex(i + (lo & 1), j + ((lo >> 1) & 1), k + ((lo >> 2) & 1), lo ^ hi);
    };
    auto corner = [](int code) {
      return std::array<double, 3>{double(code & 1), double((code >> 1) & 1),
                                   double((code >> 2) & 1)};
    };
    auto mid = [&](int a, int b) {
      const auto pa = corner(a), pb = corner(b);
      return std::array<double, 3>{0.5 * (pa[0] + pb[0]), 0.5 * (pa[1] + pb[1]),
                                   0.5 * (pa[2] + pb[2])};
    };
    // Emits triangle (e0, e1, e2) whose midpoint version (m0, m1, m2) must face along `dir`.
    auto emit = [&](std::uint32_t e0, std::uint32_t e1, std::uint32_t e2, std::array<double, 3> m0,
                    std::array<double, 3> m1, std::array<double, 3> m2, std::array<double, 3> dir) {
      const double u[3] = {m1[0] - m0[0], m1[1] - m0[1], m1[2] - m0[2]};
      const double w[3] = {m2[0] - m0[0], m2[1] - m0[1], m2[2] - m0[2]};
      const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                           u[0] * w[1] - u[1] * w[0]};
      const bool flip = n[0] * dir[0] + n[1] * dir[1] + n[2] * dir[2] < 0;
      mesh.triangles.insert(mesh.triangles.end(), {e0, flip ? e2 : e1, flip ? e1 : e2});
    };
    auto sub = [](std::array<double, 3> a, std::array<double, 3> b) {
      return std::array<double, 3>{a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    };
    if (ni == 1 || ni == 3) {
      // One corner alone on its side: a triangle on its three edges.
      const int lone = ni == 1 ? in[0] : out[0];
      const int* others = ni == 1 ? out : in;
      const auto m0 = mid(lone, others[0]), m1 = mid(lone, others[1]), m2 = mid(lone, others[2]);
      // Outward is away from a lone inside corner, towards a lone outside one.
      const auto dir = ni == 1 ? sub(m0, corner(lone)) : sub(corner(lone), m0);
      emit(edge(lone, others[0]), edge(lone, others[1]), edge(lone, others[2]), m0, m1, m2, dir);
      return;
    }
    // Two and two: a quad ac, ad, bd, bc split along ac-bd, facing from {a, b} to {c, d}.
    const int a = in[0], b = in[1], cc = out[0], d = out[1];
    const auto pa = corner(a), pb = corner(b), pc = corner(cc), pd = corner(d);
    const std::array<double, 3> dir = {pc[0] + pd[0] - pa[0] - pb[0], pc[1] + pd[1] - pa[1] - pb[1],
                                       pc[2] + pd[2] - pa[2] - pb[2]};
    const auto mac = mid(a, cc), mad = mid(a, d), mbd = mid(b, d), mbc = mid(b, cc);
    const std::uint32_t eac = edge(a, cc), ead = edge(a, d), ebd = edge(b, d), ebc = edge(b, cc);
    emit(eac, ead, ebd, mac, mad, mbd, dir);
    emit(eac, ebd, ebc, mac, mbd, mbc, dir);
  }
};

}  // namespace

TriangleMesh reconstruct_surface(const float* x, const float* y, const float* z, std::size_t n,
                                 const SurfaceMeshOptions& o) {
  if (!(o.spacing > 0)) throw std::invalid_argument("surface mesh: spacing must be > 0");
  if (!(o.radius >= 1.0f) || !(o.cell > 0) || !(o.cell <= o.radius))
    throw std::invalid_argument("surface mesh: need radius >= 1 spacing and 0 < cell <= radius");
  if (!(o.iso > 0 && o.iso < 1)) throw std::invalid_argument("surface mesh: iso must be in (0, 1)");
  if (n == 0) return {};
  const Grid g = splat(x, y, z, n, o);
  Contour c{g, o.iso, {}, {}};
  // Vertices grow with the surface, as n^(2/3) / cell^2, not with n: 60 per particle reserved
  // 188 MB of buckets for the 0.7 M vertices of 400,000 particles.
  c.edge_vertex.reserve(std::size_t(
      std::max(64.0, 40.0 * std::pow(double(n), 2.0 / 3.0) / (double(o.cell) * double(o.cell)))));
  for (int k = 0; k + 1 < g.nz; ++k)
    for (int j = 0; j + 1 < g.ny; ++j)
      for (int i = 0; i + 1 < g.nx; ++i) c.cube(i, j, k);
  return std::move(c.mesh);
}

TriangleMesh reconstruct_surface(const FluidParticles& f, const SurfaceMeshOptions& o) {
  return reconstruct_surface(f.x.data(), f.y.data(), f.z.data(), f.size(), o);
}

std::vector<SurfacePlane> contact_walls(const World& world) {
  const auto& flags = world.fluid().flags;
  if (std::any_of(flags.begin(), flags.end(), [](std::uint8_t f) { return f & kNearSolid; }))
    return {world.contact_plane()};
  return {};
}

double enclosed_volume(const TriangleMesh& m) {
  if (m.triangles.empty()) return 0;
  // Relative to the first vertex, so large coordinates do not cost precision.
  const double o[3] = {m.vertices[0], m.vertices[1], m.vertices[2]};
  double six_v = 0;
  for (std::size_t t = 0; t < m.triangles.size(); t += 3) {
    double p[3][3];
    for (int c = 0; c < 3; ++c)
      for (int a = 0; a < 3; ++a) p[c][a] = m.vertices[3 * m.triangles[t + c] + a] - o[a];
    six_v += p[0][0] * (p[1][1] * p[2][2] - p[1][2] * p[2][1]) -
             p[0][1] * (p[1][0] * p[2][2] - p[1][2] * p[2][0]) +
             p[0][2] * (p[1][0] * p[2][1] - p[1][1] * p[2][0]);
  }
  return six_v / 6.0;
}

std::size_t open_edges(const TriangleMesh& m) {
  // Directed edge (a, b) -> how often it occurs; closed and oriented means each directed edge
  // occurs once and its reverse once.
  std::unordered_map<std::uint64_t, int> directed;
  directed.reserve(m.triangles.size());
  for (std::size_t t = 0; t < m.triangles.size(); t += 3)
    for (int e = 0; e < 3; ++e) {
      const std::uint64_t a = m.triangles[t + e], b = m.triangles[t + (e + 1) % 3];
      ++directed[a << 32 | b];
    }
  std::size_t bad = 0;
  for (const auto& [key, count] : directed) {
    const std::uint64_t reverse = (key & 0xffffffffu) << 32 | key >> 32;
    const auto it = directed.find(reverse);
    if (count != 1 || it == directed.end() || it->second != 1) ++bad;
  }
  return bad;
}

void write_obj(const std::string& path, const TriangleMesh& m) {
  std::string out = "# Shizuku surface mesh: " + std::to_string(m.vertex_count()) + " vertices, " +
                    std::to_string(m.triangle_count()) + " triangles, metres\n";
  out.reserve(out.size() + m.vertices.size() * 24 + m.triangles.size() * 16);
  char line[128];
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", double(m.vertices[3 * v]),
                  double(m.vertices[3 * v + 1]), double(m.vertices[3 * v + 2]));
    out += line;
  }
  const bool normals = m.normals.size() == m.vertices.size();
  if (normals)
    for (std::size_t v = 0; v < m.vertex_count(); ++v) {
      std::snprintf(line, sizeof line, "vn %.6g %.6g %.6g\n", double(m.normals[3 * v]),
                    double(m.normals[3 * v + 1]), double(m.normals[3 * v + 2]));
      out += line;
    }
  for (std::size_t t = 0; t < m.triangles.size(); t += 3) {
    const unsigned a = m.triangles[t] + 1, b = m.triangles[t + 1] + 1, c = m.triangles[t + 2] + 1;
    if (normals)
      std::snprintf(line, sizeof line, "f %u//%u %u//%u %u//%u\n", a, a, b, b, c, c);
    else
      std::snprintf(line, sizeof line, "f %u %u %u\n", a, b, c);
    out += line;
  }
  write_file_atomic(path, out);
}

void write_ply(const std::string& path, const TriangleMesh& m) {
  static_assert(std::endian::native == std::endian::little, "PLY is written little-endian");
  const bool normals = m.normals.size() == m.vertices.size();
  std::string out =
      "ply\nformat binary_little_endian 1.0\ncomment Shizuku surface mesh, metres\n"
      "element vertex " +
      std::to_string(m.vertex_count()) + "\nproperty float x\nproperty float y\nproperty float z\n";
  if (normals) out += "property float nx\nproperty float ny\nproperty float nz\n";
  out += "element face " + std::to_string(m.triangle_count()) +
         "\nproperty list uchar uint vertex_indices\nend_header\n";
  auto put = [&](const void* p, std::size_t bytes) {
    out.append(static_cast<const char*>(p), bytes);
  };
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    put(&m.vertices[3 * v], 3 * sizeof(float));
    if (normals) put(&m.normals[3 * v], 3 * sizeof(float));
  }
  for (std::size_t t = 0; t < m.triangles.size(); t += 3) {
    const unsigned char three = 3;
    put(&three, 1);
    put(&m.triangles[t], 3 * sizeof(std::uint32_t));
  }
  write_file_atomic(path, out);
}

}  // namespace shizuku::io
