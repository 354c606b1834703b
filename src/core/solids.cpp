#include "solids.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace shizuku {

namespace {

Mat3 transpose(const Mat3& r) {
  Mat3 t;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t.m[i][j] = r.m[j][i];
  return t;
}

int points_along(float length, float s) {
  if (length <= 0) return 1;
  return std::max(2, static_cast<int>(std::lround(length / s)) + 1);
}

// Lattice points on the surface of the box [min, max]: every grid point with at least one
// index at an extreme. Edges and corners appear once; normals average the adjacent faces.
void sample_box(const SolidConfig& sd, float s, SurfaceSample& out) {
  const Vec3 lo = sd.min, hi = sd.max;
  const int n[3] = {points_along(hi.x - lo.x, s), points_along(hi.y - lo.y, s),
                    points_along(hi.z - lo.z, s)};
  const Vec3 c = solid_centre(sd);
  const Mat3 r = rotation_xyz_deg(sd.tilt_deg);
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const int idx[3] = {i, j, k};
        Vec3 nrm;
        bool surface = false;
        float comp[3] = {0, 0, 0};
        for (int a = 0; a < 3; ++a) {
          if (idx[a] == 0) {
            comp[a] -= 1;
            surface = true;
          }
          if (idx[a] == n[a] - 1) {
            comp[a] += 1;
            surface = true;
          }
        }
        if (!surface) continue;
        nrm = normalized(Vec3{comp[0], comp[1], comp[2]});
        auto at = [&](int a, float l, float h) {
          return n[a] == 1 ? 0.5f * (l + h) : l + (h - l) * float(idx[a]) / float(n[a] - 1);
        };
        const Vec3 p{at(0, lo.x, hi.x), at(1, lo.y, hi.y), at(2, lo.z, hi.z)};
        out.position.push_back(c + r * (p - c));
        out.normal.push_back(r * nrm);
      }
}

void sample_plane(const SolidConfig& sd, float s, SurfaceSample& out) {
  const Mat3 r = rotation_xyz_deg(sd.tilt_deg);
  const Vec3 n = r * normalized(sd.normal);
  // Tangent basis: any vector not parallel to n.
  const Vec3 helper = std::fabs(n.y) < 0.9f ? Vec3{0, 1, 0} : Vec3{1, 0, 0};
  const Vec3 t1 = normalized(cross(helper, n));
  const Vec3 t2 = cross(n, t1);
  const int m = static_cast<int>(std::lround(sd.half_size / s));
  for (int j = -m; j <= m; ++j)
    for (int i = -m; i <= m; ++i) {
      out.position.push_back(sd.point + t1 * (float(i) * s) + t2 * (float(j) * s));
      out.normal.push_back(n);
    }
}

// Triangles sampled on a barycentric grid of about s, then merged: a point closer than s/2 to
// an already kept point is dropped (shared edges and vertices would otherwise double up).
void sample_mesh(const SolidConfig& sd, float s, SurfaceSample& out) {
  const Vec3 c = solid_centre(sd);
  const Mat3 r = rotation_xyz_deg(sd.tilt_deg);
  const float cell = 0.5f * s, min2 = 0.25f * s * s;
  struct Key {
    long long x, y, z;
    bool operator==(const Key&) const = default;
  };
  struct Hash {
    std::size_t operator()(const Key& k) const {
      return std::size_t(k.x * 73856093LL ^ k.y * 19349663LL ^ k.z * 83492791LL);
    }
  };
  std::unordered_map<Key, std::vector<int>, Hash> buckets;
  auto key_of = [&](Vec3 p) {
    return Key{std::llround(std::floor(p.x / cell)), std::llround(std::floor(p.y / cell)),
               std::llround(std::floor(p.z / cell))};
  };
  for (const Triangle& t : sd.triangles) {
    const Vec3 e1 = t.b - t.a, e2 = t.c - t.a;
    const Vec3 nt = normalized(cross(e1, e2));
    if (length(nt) == 0) continue;  // degenerate triangle
    const float longest = std::max({length(e1), length(e2), length(t.c - t.b)});
    const int m = std::max(1, static_cast<int>(std::ceil(longest / s)));
    for (int i = 0; i <= m; ++i)
      for (int j = 0; i + j <= m; ++j) {
        const Vec3 p = t.a + e1 * (float(i) / float(m)) + e2 * (float(j) / float(m));
        const Key k = key_of(p);
        bool near = false;
        for (long long dz = -2; dz <= 2 && !near; ++dz)
          for (long long dy = -2; dy <= 2 && !near; ++dy)
            for (long long dx = -2; dx <= 2 && !near; ++dx) {
              auto it = buckets.find(Key{k.x + dx, k.y + dy, k.z + dz});
              if (it == buckets.end()) continue;
              for (int q : it->second) {
                const Vec3 d = out.position[q] - p;
                if (dot(d, d) < min2) {
                  near = true;
                  break;
                }
              }
            }
        if (near) continue;
        buckets[k].push_back(static_cast<int>(out.position.size()));
        out.position.push_back(p);
        out.normal.push_back(nt);
      }
  }
  for (std::size_t i = 0; i < out.position.size(); ++i) {
    out.position[i] = c + r * (out.position[i] - c);
    out.normal[i] = r * out.normal[i];
  }
}

}  // namespace

Vec3 solid_centre(const SolidConfig& sd) {
  switch (sd.shape) {
    case SolidShape::kBox:
      return (sd.min + sd.max) * 0.5f;
    case SolidShape::kPlane:
      return sd.point;
    case SolidShape::kMesh: {
      Vec3 lo{1e30f, 1e30f, 1e30f}, hi{-1e30f, -1e30f, -1e30f};
      for (const Triangle& t : sd.triangles)
        for (Vec3 p : {t.a, t.b, t.c}) {
          lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
          hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
        }
      return sd.triangles.empty() ? Vec3{} : (lo + hi) * 0.5f;
    }
  }
  return {};
}

SurfaceSample sample_solid(const SolidConfig& solid, float spacing) {
  SurfaceSample out;
  switch (solid.shape) {
    case SolidShape::kBox:
      sample_box(solid, spacing, out);
      break;
    case SolidShape::kPlane:
      sample_plane(solid, spacing, out);
      break;
    case SolidShape::kMesh:
      sample_mesh(solid, spacing, out);
      break;
  }
  return out;
}

float box_signed_distance(const SolidConfig& sd, Vec3 p) {
  if (sd.shape != SolidShape::kBox) return std::numeric_limits<float>::infinity();
  const Vec3 c = solid_centre(sd);
  const Vec3 e = (sd.max - sd.min) * 0.5f;
  const Vec3 q = transpose(rotation_xyz_deg(sd.tilt_deg)) * (p - c);
  const Vec3 d{std::fabs(q.x) - e.x, std::fabs(q.y) - e.y, std::fabs(q.z) - e.z};
  const Vec3 outside{std::max(d.x, 0.0f), std::max(d.y, 0.0f), std::max(d.z, 0.0f)};
  return length(outside) + std::min(std::max({d.x, d.y, d.z}), 0.0f);
}

}  // namespace shizuku
