// Memory estimate of a scene (include/shizuku/io/resources.hpp). Everything is computed in
// double from the configuration: the point is to refuse before the core converts an absurd
// count to an integer or allocates it.
#include "shizuku/io/resources.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>

namespace shizuku::io {
namespace {

struct Box {
  double lo[3] = {1e300, 1e300, 1e300};
  double hi[3] = {-1e300, -1e300, -1e300};
  void grow(Vec3 p, double margin = 0) {
    const double v[3] = {p.x, p.y, p.z};
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], v[a] - margin);
      hi[a] = std::max(hi[a], v[a] + margin);
    }
  }
  bool empty() const { return lo[0] > hi[0]; }
};

double length3(double x, double y, double z) {
  return std::sqrt(x * x + y * y + z * z);
}

double triangle_area(const Triangle& t) {
  const double ux = double(t.b.x) - t.a.x, uy = double(t.b.y) - t.a.y, uz = double(t.b.z) - t.a.z;
  const double vx = double(t.c.x) - t.a.x, vy = double(t.c.y) - t.a.y, vz = double(t.c.z) - t.a.z;
  return 0.5 * length3(uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx);
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

}  // namespace

std::string human_bytes(double b) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  int u = 0;
  while (b >= 1000 && u < 6) {
    b /= 1000;
    ++u;
  }
  char buf[48];
  if (b >= 1000)
    std::snprintf(buf, sizeof buf, "%.3g %s", b, units[u]);
  else
    std::snprintf(buf, sizeof buf, b < 10 && u > 0 ? "%.1f %s" : "%.0f %s", b, units[u]);
  return buf;
}

MemoryEstimate estimate_memory(const SceneConfig& sc) {
  MemoryEstimate e;
  const double s = sc.simulation.particle_spacing;
  if (!(s > 0)) return e;
  const double sb = 0.5 * s, h = 2.0 * s;  // boundary spacing s/2, support 2 s (world.cpp)
  Box box;
  for (const DropConfig& d : sc.drops) {
    const double r = equivalent_radius(d, float(s));
    e.fluid_particles += d.particles > 0 ? double(d.particles)
                                         : 4.0 / 3.0 * std::numbers::pi * std::pow(r / s + 0.5, 3);
    box.grow(d.center, r + 2 * s);
  }
  for (const SolidConfig& sd : sc.solids) {
    double area = 0;
    switch (sd.shape) {
      case SolidShape::kBox: {
        const double a = double(sd.max.x) - sd.min.x, b = double(sd.max.y) - sd.min.y,
                     c = double(sd.max.z) - sd.min.z;
        // points per axis as sampled: length / sb + 1 (at least 2)
        const double na = std::max(2.0, a / sb + 1), nb = std::max(2.0, b / sb + 1),
                     nc = std::max(2.0, c / sb + 1);
        e.boundary_particles += 2 * (na * nb + nb * nc + na * nc);
        // rotated about the centre: the bounding sphere holds it for any tilt
        const Vec3 ctr = (sd.min + sd.max) * 0.5f;
        box.grow(ctr, 0.5 * length3(a, b, c));
        break;
      }
      case SolidShape::kPlane: {
        const double side = 2.0 * sd.half_size;
        e.boundary_particles += std::pow(side / sb + 1, 2);
        box.grow(sd.point, std::sqrt(2.0) * sd.half_size);
        break;
      }
      case SolidShape::kMesh: {
        Box mesh;  // this mesh's own box: the scene's so far would grow with every mesh
        for (const Triangle& t : sd.triangles) {
          area += triangle_area(t);
          for (Vec3 p : {t.a, t.b, t.c}) mesh.grow(p);
          e.boundary_particles += 3;  // corners, so a mesh of tiny triangles still counts
        }
        e.boundary_particles += 2.0 * area / (sb * sb);
        if (!mesh.empty()) {  // a tilted mesh turns about its centre: its bounding sphere
          const double ext =
              length3(mesh.hi[0] - mesh.lo[0], mesh.hi[1] - mesh.lo[1], mesh.hi[2] - mesh.lo[2]);
          const Vec3 c{float(0.5 * (mesh.lo[0] + mesh.hi[0])),
                       float(0.5 * (mesh.lo[1] + mesh.hi[1])),
                       float(0.5 * (mesh.lo[2] + mesh.hi[2]))};
          box.grow(c, 0.5 * ext);
        }
        break;
      }
    }
  }
  if (!box.empty()) {
    // The boundary grid covers the solids' and drops' box plus h; the fluid grid the fluid's
    // box within the domain, which stays about as large while the liquid sits on the solids.
    const double margin = h, cell = 0.5 * h;
    double cells = 1;
    for (int a = 0; a < 3; ++a) cells *= (box.hi[a] - box.lo[a] + 2 * margin) / cell + 2;
    e.grid_cells = 2 * cells;
  }
  // A frame is built whole in memory before it is written: the arrays' copies and the file.
  double per_frame = 0;
  if (sc.output.vtk) per_frame = std::max(per_frame, kBytesPerParticleVtkFrame);
  if (sc.output.mesh != MeshFormat::kNone) per_frame = std::max(per_frame, kBytesPerParticleMesh);
  if (sc.output.pov) per_frame = std::max(per_frame, kBytesPerParticlePovFrame);
  e.output_bytes = e.fluid_particles * per_frame;
  e.bytes = e.fluid_particles * kBytesPerFluidParticle +
            e.boundary_particles * kBytesPerBoundaryParticle + e.grid_cells * kBytesPerGridCell +
            e.output_bytes;
  return e;
}

std::uint64_t available_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::uint64_t value = 0;
  std::string unit;
  while (in >> key >> value >> unit) {
    if (key == "MemAvailable:") return value * 1024;
    in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
  }
  return 0;
}

std::string check_memory(const SceneConfig& sc, std::uint64_t available,
                         const std::string& given_advice) {
  const MemoryEstimate e = estimate_memory(sc);
  const std::string detail = " (" + number(e.fluid_particles) + " fluid + " +
                             number(e.boundary_particles) + " boundary particles, " +
                             number(e.grid_cells) + " grid cells)";
  const std::string advice = !given_advice.empty() ? "; " + given_advice
                                                   : "; raise simulation.particle_spacing (now " +
                                                         number(sc.simulation.particle_spacing) +
                                                         " m) or make the drops and solids smaller";
  // Hard limits of the core's types: 32-bit particle ids and grid indices.
  constexpr double kMaxIndex = 4.0e9;
  if (e.fluid_particles > kMaxIndex || e.boundary_particles > kMaxIndex ||
      e.grid_cells > 2 * kMaxIndex)
    return "this scene needs " + human_bytes(e.bytes) + " of memory" + detail +
           ", more than 32-bit indices can address" + advice;
  if (available > 0 && e.bytes > double(available))
    return "this scene needs " + human_bytes(e.bytes) + " of memory" + detail + "; " +
           human_bytes(double(available)) + " are available" + advice;
  return {};
}

}  // namespace shizuku::io
