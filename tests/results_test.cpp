// Result files (src/io/results.cpp): atomic writes, metrics.csv, and VTK frames read back by
// the real VTK reader (python3-vtk9), so a file ParaView cannot open fails here.

#include "shizuku/io/results.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace shizuku::io {
namespace {

namespace fs = std::filesystem;

/// A fresh directory per test, removed afterwards.
class ResultsDir : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("shizuku_results_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};
using ResultsAtomic = ResultsDir;
using ResultsCsv = ResultsDir;
using ResultsVtk = ResultsDir;

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// Runs a shell command; returns its exit status and puts stdout+stderr into `output`.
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

// --- write_file_atomic -------------------------------------------------------------------------

TEST_F(ResultsAtomic, WriteReplacesAndLeavesNoTemporary) {
  const std::string file = path("summary.json");
  write_file_atomic(file, "{\"a\": 1}\n");
  EXPECT_EQ(read_file(file), "{\"a\": 1}\n");
  write_file_atomic(file, "{}");
  EXPECT_EQ(read_file(file), "{}");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_)) ++entries;
  EXPECT_EQ(entries, 1) << "a temporary file was left behind";
}

TEST_F(ResultsAtomic, FailureNamesThePath) {
  const std::string file = path("missing_dir/summary.json");
  try {
    write_file_atomic(file, "x");
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file), std::string::npos) << what;
    EXPECT_NE(what.find("No such file or directory"), std::string::npos) << what;
  }
}

// --- metrics.csv -------------------------------------------------------------------------------

// The frame names every writer uses, and the test that removes an earlier run's frames and
// finds the POV-Ray frames to render: fluid_ and six digits or more, one of four extensions.
TEST(ResultsFrameNames, NamesAndTheirTest) {
  EXPECT_EQ(io::frame_file_name(0, "vtu"), "fluid_000000.vtu");
  EXPECT_EQ(io::frame_file_name(1234567, "pov"), "fluid_1234567.pov");
  for (const char* ext : {"vtu", "pov", "obj", "ply"}) {
    const std::string name = io::frame_file_name(42, ext);
    EXPECT_TRUE(io::is_frame_file_name(name)) << name;
    EXPECT_TRUE(io::is_frame_file_name(name, ext)) << name;
  }
  EXPECT_FALSE(io::is_frame_file_name("fluid_000042.vtu", "pov"));
  for (const char* other : {"fluid.pvd", "boundary.vtu", "fluid_00042.vtu", "fluid_00004a.vtu",
                            "fluid_000042.png", "my_000042.vtu", "fluid_000042", "fluid_.vtu"})
    EXPECT_FALSE(io::is_frame_file_name(other)) << other;
}

TEST_F(ResultsCsv, HasHeaderAndFullPrecisionRows) {
  const std::string file = path("metrics.csv");
  MetricsCsv csv(file);
  DropMetrics m;
  m.particles = 150;
  m.height = 1.23456789e-3f;
  m.contact_angle = 91.5f;
  m.young_laplace_angle = 97.25f;
  m.centroid = {0.0f, 5e-4f, 0.0f};
  m.centroid_velocity = {-0.25f, 0.0f, 0.0f};
  csv.append(0.0, 0, m, 12, 0.005f, 1.5e-9f);
  csv.append(0.01, 420, m, 14, 0.0075f, 2.5e-9f);
  // Until finish() the rows live under .part, so an interrupted run leaves no "metrics.csv".
  EXPECT_FALSE(fs::exists(file));
  EXPECT_TRUE(fs::exists(file + ".part"));
  csv.finish();
  EXPECT_FALSE(fs::exists(file + ".part"));

  const std::vector<std::string> lines = lines_of(read_file(file));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0],
            "time,step,particles,height,footprint_radius,volume,contact_angle,advancing_angle,"
            "receding_angle,centroid_x,centroid_y,centroid_z,velocity_x,velocity_y,velocity_z,"
            "ift_particles,max_density_error,kinetic_energy,young_laplace_angle");
  EXPECT_EQ(lines[1],
            "0,0,150,0.00123456784,0,0,91.5,0,0,0,0.000500000024,0,-0.25,0,0,12,"
            "0.00499999989,1.50000001e-09,97.25");
  EXPECT_EQ(lines[2].substr(0, 9), "0.01,420,");
  // %.9g round-trips a float: the height reads back bit for bit.
  EXPECT_EQ(std::stof(lines[1].substr(lines[1].find("150,") + 4)), m.height);
}

// --- VTK ---------------------------------------------------------------------------------------

/// Reads each .vtu with vtkXMLUnstructuredGridReader and lists every .pvd's data sets. Prints
/// points, cells, cell types, whether cell i is the vertex of point i, and all values, so the
/// expected text pins the binary layout.
/// No single quotes: it is passed to the shell inside them.
const char* const kVtkDump = R"PY(
import sys
try:
    import vtk
except Exception as e:
    print("cannot import vtk:", e)
    sys.exit(3)
import xml.etree.ElementTree as ET
errors = []
def fmt(values):
    return " ".join("%g" % v for v in values)
for path in sys.argv[1:]:
    name = path.split("/")[-1]
    if path.endswith(".pvd"):
        for ds in ET.parse(path).getroot().iter("DataSet"):
            print("dataset", ds.get("timestep"), ds.get("file"))
        continue
    r = vtk.vtkXMLUnstructuredGridReader()
    r.AddObserver("ErrorEvent", lambda obj, event: errors.append(name))
    r.SetFileName(path)
    r.Update()
    g = r.GetOutput()
    n = g.GetNumberOfPoints()
    types = sorted(set(g.GetCellType(i) for i in range(g.GetNumberOfCells())))
    one_each = all(g.GetCell(i).GetNumberOfPoints() == 1 and g.GetCell(i).GetPointId(0) == i
                   for i in range(g.GetNumberOfCells()))
    print(name, "points", n, "cells", g.GetNumberOfCells(), "types", fmt(types),
          "vertex_per_point" if one_each else "BAD_CONNECTIVITY")
    print(" ".join(["xyz"] + [fmt(g.GetPoint(i)) for i in range(n)]))
    pd = g.GetPointData()
    for k in range(pd.GetNumberOfArrays()):
        a = pd.GetArray(k)
        c = a.GetNumberOfComponents()
        values = [a.GetComponent(t, j) for t in range(a.GetNumberOfTuples()) for j in range(c)]
        print(" ".join([a.GetName(), str(c), str(a.GetNumberOfTuples())] + ([fmt(values)] if values else [])))
if errors:
    print("reader errors in", errors)
    sys.exit(1)
)PY";

void require_python_vtk() {
  std::string output;
  if (run("/usr/bin/python3 -c 'import vtk'", output) != 0) {
    FAIL() << "/usr/bin/python3 cannot import vtk, which this test needs to read the VTK files "
              "back; run the setup in README.md (installs python3-vtk9). Output: "
           << output;
  }
}

std::string vtk_dump(const std::vector<std::string>& files) {
  const std::string script = kVtkDump;
  EXPECT_EQ(script.find('\''), std::string::npos);
  std::string command = "/usr/bin/python3 -c '" + script + "'";
  for (const std::string& f : files) command += " '" + f + "'";
  std::string output;
  EXPECT_EQ(run(command, output), 0) << output;
  return output;
}

std::string g(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

std::string values(const std::vector<float>& v) {
  std::string out;
  for (float x : v) {
    out += ' ';
    out += g(x);
  }
  return out;
}

FluidParticles make_fluid(std::size_t n) {
  FluidParticles f;
  for (auto* field : {&f.x,        &f.y,      &f.z,      &f.vx,    &f.vy,    &f.vz,   &f.density,
                      &f.pressure, &f.nx,     &f.ny,     &f.nz,    &f.ax,    &f.ay,   &f.az,
                      &f.fift_x,   &f.fift_y, &f.fift_z, &f.fca_x, &f.fca_y, &f.fca_z}) {
    field->resize(n);
  }
  f.id.resize(n);
  f.neighbours.resize(n);
  f.solid.resize(n);
  f.flags.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const float k = static_cast<float>(i);
    f.x[i] = 1e-3f * k;
    f.y[i] = 2e-3f + 1e-4f * k;
    f.z[i] = -1e-3f * k;
    f.vx[i] = 0.5f * k;
    f.vy[i] = -0.25f;
    f.vz[i] = 0.125f * k;
    f.density[i] = 1000.0f + k;
    f.pressure[i] = 10.0f * k;
    f.fift_x[i] = 1e-6f * k;
    f.fift_y[i] = -2e-6f;
    f.fift_z[i] = 0;
    f.fca_x[i] = -3e-7f * k;
    f.fca_y[i] = 0;
    f.fca_z[i] = 4e-7f;
    f.neighbours[i] = static_cast<std::uint16_t>(20 + i);
    f.id[i] = static_cast<std::uint32_t>(100 + 7 * i);
    f.solid[i] = -1;
    // Every combination of the two flags, so each bit is checked on its own.
    const std::uint8_t patterns[] = {0, kNearSolid, kNearSolid | kReceivesIft, kReceivesIft};
    f.flags[i] = patterns[i % 4];
  }
  return f;
}

/// The text kVtkDump prints for a fluid frame written from `f`.
std::string expected_fluid_dump(const std::string& name, const FluidParticles& f) {
  const std::size_t n = f.size();
  auto triples = [&](const std::vector<float>& a, const std::vector<float>& b,
                     const std::vector<float>& c) {
    std::vector<float> v;
    for (std::size_t i = 0; i < n; ++i) v.insert(v.end(), {a[i], b[i], c[i]});
    return values(v);
  };
  auto scalars = [&](const auto& field) {
    return values(std::vector<float>(field.begin(), field.end()));
  };
  auto flag = [&](std::uint8_t bit) {
    std::vector<float> v;
    for (std::uint8_t b : f.flags) v.push_back((b & bit) ? 1.0f : 0.0f);
    return values(v);
  };
  const std::string count = std::to_string(n);
  return name + " points " + count + " cells " + count + " types 1 vertex_per_point\n" + "xyz" +
         triples(f.x, f.y, f.z) + "\n" + "velocity 3 " + count + triples(f.vx, f.vy, f.vz) + "\n" +
         "density 1 " + count + scalars(f.density) + "\n" + "pressure 1 " + count +
         scalars(f.pressure) + "\n" + "ift 1 " + count + flag(kReceivesIft) + "\n" +
         "near_solid 1 " + count + flag(kNearSolid) + "\n" + "neighbours 1 " + count +
         scalars(f.neighbours) + "\n" + "ift_force 3 " + count +
         triples(f.fift_x, f.fift_y, f.fift_z) + "\n" + "kinetic_force 3 " + count +
         triples(f.fca_x, f.fca_y, f.fca_z) + "\n" + "id 1 " + count + scalars(f.id) + "\n";
}

TEST_F(ResultsVtk, SeriesIsReadBackByVtk) {
  ASSERT_NO_FATAL_FAILURE(require_python_vtk());
  const std::string frames = path("frames");
  VtkSeries series(frames);  // creates the directory

  BoundaryParticles b;
  b.x = {0, 1e-3f, 2e-3f, 3e-3f};
  b.y = {0, 0, 0, -1e-4f};
  b.z = {0, 0, 1e-3f, 1e-3f};
  b.nx = {0, 0, 0, 1};
  b.ny = {1, 1, 1, 0};
  b.nz = {0, 0, 0, 0};
  b.psi = {1e-8f, 2e-8f, 3e-8f, 4e-8f};
  b.solid = {0, 0, 1, 1};
  series.write_boundary(b);

  const FluidParticles first = make_fluid(5);
  FluidParticles second = make_fluid(5);
  for (float& y : second.y) y -= 1e-4f;
  series.write_frame(first, 0.0);
  series.write_frame(second, 0.01);
  EXPECT_EQ(series.frames(), 2);

  const std::string dump = vtk_dump({frames + "/fluid.pvd", frames + "/boundary.vtu",
                                     frames + "/fluid_000000.vtu", frames + "/fluid_000001.vtu"});
  const std::string expected =
      "dataset 0 fluid_000000.vtu\n"
      "dataset 0.01 fluid_000001.vtu\n"
      "boundary.vtu points 4 cells 4 types 1 vertex_per_point\n"
      "xyz" +
      values({0, 0, 0, 1e-3f, 0, 0, 2e-3f, 0, 1e-3f, 3e-3f, -1e-4f, 1e-3f}) + "\n" + "normal 3 4" +
      values({0, 1, 0, 0, 1, 0, 0, 1, 0, 1, 0, 0}) + "\n" + "psi 1 4" + values(b.psi) + "\n" +
      "solid 1 4 0 0 1 1\n" + expected_fluid_dump("fluid_000000.vtu", first) +
      expected_fluid_dump("fluid_000001.vtu", second);
  EXPECT_EQ(dump, expected);
}

TEST_F(ResultsVtk, EmptyPointSetIsReadable) {
  ASSERT_NO_FATAL_FAILURE(require_python_vtk());
  const std::string file = path("empty.vtu");
  write_vtu_points(file, {}, {{"density", 1, {}}});
  EXPECT_EQ(vtk_dump({file}),
            "empty.vtu points 0 cells 0 types  vertex_per_point\nxyz\ndensity 1 0\n");
}

TEST_F(ResultsVtk, RejectsMismatchedArrays) {
  const std::string file = path("bad.vtu");
  EXPECT_THROW(write_vtu_points(file, {0, 0}, {}), std::invalid_argument);
  EXPECT_THROW(write_vtu_points(file, {0, 0, 0}, {{"velocity", 3, {1, 2}}}), std::invalid_argument);
  EXPECT_THROW(write_vtu_points(file, {0, 0, 0}, {{"tensor", 9, std::vector<float>(9)}}),
               std::invalid_argument);
  EXPECT_FALSE(fs::exists(file));

  FluidParticles f = make_fluid(3);
  f.density.clear();  // a field the core did not size
  VtkSeries series(path("frames"));
  try {
    series.write_frame(f, 0.0);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("density"), std::string::npos) << e.what();
  }
  EXPECT_EQ(series.frames(), 0);
}

}  // namespace
}  // namespace shizuku::io
