// Surface reconstruction (src/io/surface_mesh.cpp): the mesh of a drop is closed and encloses
// the fluid's volume N m / rho0 within 10 %, and the OBJ / PLY files open in VTK's readers.
#include "shizuku/io/surface_mesh.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <string>

#include "drop_fixture.hpp"

namespace shizuku::io {
namespace {

namespace fs = std::filesystem;

struct Points {
  std::vector<float> x, y, z;
  std::size_t size() const { return x.size(); }
};

/// Lattice points of spacing s inside a sphere of radius r around c.
void add_lattice_ball(Points& p, Vec3 c, float r, float s) {
  const int m = int(std::ceil(r / s)) + 1;
  for (int k = -m; k <= m; ++k)
    for (int j = -m; j <= m; ++j)
      for (int i = -m; i <= m; ++i) {
        const Vec3 q{float(i) * s, float(j) * s, float(k) * s};
        if (dot(q, q) <= r * r) {
          p.x.push_back(c.x + q.x);
          p.y.push_back(c.y + q.y);
          p.z.push_back(c.z + q.z);
        }
      }
}

TriangleMesh mesh_of(const Points& p, float s) {
  SurfaceMeshOptions o;
  o.spacing = s;
  return reconstruct_surface(p.x.data(), p.y.data(), p.z.data(), p.size(), o);
}

double fluid_volume(std::size_t n, float s) {
  return double(n) * double(s) * s * s;  // N m / rho0, with m = rho0 s^3
}

TEST(SurfaceMesh, LatticeBallsAreClosedWithTheFluidVolume) {
  const float s = 2.0e-4f;
  for (float radius_in_s : {3.9f, 6.0f, 13.4f}) {  // 250, ~900, ~10k particles
    Points p;
    add_lattice_ball(p, {0.001f, 0.002f, -0.003f}, radius_in_s * s, s);
    const TriangleMesh m = mesh_of(p, s);
    ASSERT_GT(m.triangle_count(), 100u);
    EXPECT_EQ(open_edges(m), 0u) << p.size() << " particles";
    const double v = enclosed_volume(m), v0 = fluid_volume(p.size(), s);
    EXPECT_NEAR(v / v0, 1.0, 0.10) << p.size() << " particles: mesh " << v << " fluid " << v0;
    EXPECT_EQ(m.normals.size(), m.vertices.size());
  }
}

TEST(SurfaceMesh, NormalsPointOutward) {
  const float s = 2.0e-4f;
  Points p;
  const Vec3 c{0, 0, 0};
  add_lattice_ball(p, c, 5 * s, s);
  const TriangleMesh m = mesh_of(p, s);
  // Vertex normals (field gradient) and triangle winding both point away from the centre.
  std::size_t outward = 0;
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    const Vec3 q{m.vertices[3 * v], m.vertices[3 * v + 1], m.vertices[3 * v + 2]};
    const Vec3 n{m.normals[3 * v], m.normals[3 * v + 1], m.normals[3 * v + 2]};
    outward += dot(q - c, n) > 0;
  }
  EXPECT_EQ(outward, m.vertex_count());
  EXPECT_GT(enclosed_volume(m), 0);
}

TEST(SurfaceMesh, SimulatedDropOnAPlateIsClosedWithTheFluidVolume) {
  // The paper's 250-particle drop, deposited and after settling for 0.1 s, its base cut at
  // the plate. Measured: 0.92 of N m / rho0 as deposited (the kernel rounds the rim of a drop
  // only four spacings in radius), and settled, where the base reaches the plate through the
  // half spacing the liquid rests above it, 1.05 (its base 0.06 s above the plate; mirrored
  // through the plate itself, 0.91 and 0.22 s).
  testing::DropOnPlate setup;
  setup.particles = 250;
  World w(setup.scene());
  w.refresh();
  SurfaceMeshOptions o;
  o.spacing = w.constants().spacing;
  o.walls.push_back(w.contact_plane());
  const double v0 = double(w.fluid().size()) * w.constants().mass / w.constants().rho0;
  for (int pass = 0; pass < 2; ++pass) {
    const TriangleMesh m = reconstruct_surface(w.fluid(), o);
    EXPECT_EQ(open_edges(m), 0u) << "t = " << w.time();
    EXPECT_NEAR(enclosed_volume(m) / v0, 1.0, 0.10) << "t = " << w.time();
    // The base meets the plate: the liquid rests about 0.9 s above the wall's particles, and
    // mirrored through the wall itself the mesh stopped short of it (0.22 s here, 0.4 s on
    // rest.json's drop at 0.15 s).
    const SurfacePlane& wall = o.walls.front();
    double lowest = 1e30;
    for (std::size_t v = 0; v < m.vertex_count(); ++v)
      lowest = std::min(lowest, double((m.vertices[3 * v] - wall.point.x) * wall.normal.x +
                                       (m.vertices[3 * v + 1] - wall.point.y) * wall.normal.y +
                                       (m.vertices[3 * v + 2] - wall.point.z) * wall.normal.z));
    std::printf("t = %.3f s: volume %.3f of N m / rho0, base %.3f s from the wall\n", w.time(),
                enclosed_volume(m) / v0, lowest / o.spacing);
    if (pass == 1) {
      EXPECT_LT(std::fabs(lowest), 0.12 * o.spacing) << "t = " << w.time();
    } else {  // deposited a spacing above the plate, the drop does not reach down to it yet
      EXPECT_GT(lowest, 1.0 * o.spacing) << "t = " << w.time();
    }
    testing::run_until(w, 0.1);
  }
}

TEST(SurfaceMesh, TwoDropsGiveTwoClosedShells) {
  const float s = 2.0e-4f;
  Points p;
  add_lattice_ball(p, {0, 0, 0}, 5 * s, s);
  const std::size_t first = p.size();
  add_lattice_ball(p, {20 * s, 0, 0}, 4 * s, s);
  const TriangleMesh both = mesh_of(p, s);
  Points a;
  add_lattice_ball(a, {0, 0, 0}, 5 * s, s);
  Points b;
  add_lattice_ball(b, {20 * s, 0, 0}, 4 * s, s);
  EXPECT_EQ(open_edges(both), 0u);
  EXPECT_NEAR(enclosed_volume(both),
              enclosed_volume(mesh_of(a, s)) + enclosed_volume(mesh_of(b, s)),
              1e-3 * enclosed_volume(both));
  EXPECT_NEAR(enclosed_volume(both) / fluid_volume(p.size(), s), 1.0, 0.10) << first;
}

TEST(SurfaceMesh, OpenEdgesAreCounted) {
  TriangleMesh m;
  m.vertices = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  m.triangles = {0, 1, 2};
  EXPECT_EQ(open_edges(m), 3u);
  m.triangles = {0, 1, 2, 0, 1, 2};  // the same triangle twice: edges doubled, none reversed
  EXPECT_EQ(open_edges(m), 3u);
}

TEST(SurfaceMesh, BadOptionsAreRefused) {
  const float x = 0, y = 0, z = 0;
  SurfaceMeshOptions o;
  EXPECT_THROW(reconstruct_surface(&x, &y, &z, 1, o), std::invalid_argument);  // no spacing
  o.spacing = 1e-4f;
  o.iso = 1.5f;
  EXPECT_THROW(reconstruct_surface(&x, &y, &z, 1, o), std::invalid_argument);
  o.iso = 0.5f;
  EXPECT_EQ(reconstruct_surface(&x, &y, &z, 0, o).triangle_count(), 0u);
}

// --- files, read back by VTK's own readers (python3-vtk9) ------------------------------------

int run(const std::string& command, std::string& output) {
  output.clear();
  std::FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return -1;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;)
    output.append(buffer, n);
  const int status = ::pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(SurfaceMesh, ObjAndPlyOpenInVtk) {
  const float s = 2.0e-4f;
  Points p;
  add_lattice_ball(p, {0, 0, 0}, 5 * s, s);
  const TriangleMesh m = mesh_of(p, s);
  const fs::path dir = fs::temp_directory_path() / ("shizuku_mesh_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string obj = (dir / "drop.obj").string(), ply = (dir / "drop.ply").string();
  write_obj(obj, m);
  write_ply(ply, m);
  const std::string script =
      "import vtk, sys\n"
      "for reader, path in ((vtk.vtkOBJReader(), sys.argv[1]), (vtk.vtkPLYReader(), "
      "sys.argv[2])):\n"
      "    reader.SetFileName(path); reader.Update(); d = reader.GetOutput()\n"
      "    n = d.GetPointData().GetNormals()\n"
      "    print(d.GetNumberOfPoints(), d.GetNumberOfPolys(), n.GetNumberOfTuples() if n else 0)\n"
      "    m = vtk.vtkMassProperties(); m.SetInputData(d); m.Update()\n"
      "    print('%.9g' % m.GetVolume())\n";
  const std::string py = (dir / "read.py").string();
  std::FILE* f = std::fopen(py.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs(script.c_str(), f);
  std::fclose(f);
  std::string out;
  ASSERT_EQ(run("/usr/bin/python3 " + py + " " + obj + " " + ply, out), 0) << out;
  std::istringstream in(out);
  const double v = enclosed_volume(m);
  for (const char* what : {"OBJ", "PLY"}) {
    std::size_t points = 0, polys = 0, normals = 0;
    double volume = 0;
    in >> points >> polys >> normals >> volume;
    // The OBJ reader may split vertices per normal index; it never loses any.
    EXPECT_GE(points, m.vertex_count()) << what << ": " << out;
    EXPECT_EQ(polys, m.triangle_count()) << what << ": " << out;
    EXPECT_GE(normals, m.vertex_count()) << what << ": " << out;
    EXPECT_NEAR(volume, v, 1e-3 * v) << what << ": " << out;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace shizuku::io
