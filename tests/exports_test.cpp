// Exporters against their real consumers (docs/exports.md): POV-Ray renders the exported scenes
// to PNGs that decode and are not blank (VTK's PNG reader), gnuplot's plots decode, ffmpeg's
// MP4 decodes and ffprobe reports H.264 / yuv420p with every frame. The tools come from
// scripts/install_deps.sh; a missing tool fails these tests, it does not skip them.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include "shell.hpp"
#include "shizuku/config.hpp"
#include "shizuku/io/pov_writer.hpp"
#include "shizuku/world.hpp"

namespace {

namespace fs = std::filesystem;

using shizuku::testing::Result;

Result sh(const std::string& command) {
  return shizuku::testing::shell(command);
}

Result shizuku(const std::string& args) {
  return sh(shizuku::testing::quoted(SHIZUKU_BINARY) + " " + args);
}

// A 100-particle drop on a 4 mm plate: small enough that a run and a render take seconds.
constexpr const char* kScene = R"({
  "name": "exports-test",
  "simulation": { "particle_spacing": 2.0e-4, "duration": 0.01 },
  "solids": [ { "name": "plate", "shape": "box", "min": [-0.002, -0.0006, -0.002],
                "max": [0.002, 0, 0.002],
                "wetting": { "model": "abe", "k_ift": 0.5, "c": 15, "beta": 0.9 } } ],
  "drops": [ { "center": [0, 0.0008, 0], "particles": 100 } ],
  "output": { "every": 0.005, "pov": true }
})";

struct Png {
  int width = 0, height = 0, components = 0, colours = 0;
  double luma_stddev = 0;
};

/// Decodes `path` with VTK's PNG reader; fails the test if it does not decode.
Png decode_png(const fs::path& path) {
  const Result r =
      sh("/usr/bin/python3 " +
         shizuku::testing::quoted(std::string(SHIZUKU_SOURCE_DIR) + "/tests/data/png_stats.py") +
         " " + path.string());
  Png p;
  EXPECT_EQ(r.status, 0) << path << ": " << r.output;
  std::istringstream(r.output) >> p.width >> p.height >> p.components >> p.colours >> p.luma_stddev;
  return p;
}

void expect_picture(const fs::path& path, int width, int height) {
  ASSERT_TRUE(fs::exists(path)) << path;
  const Png p = decode_png(path);
  EXPECT_EQ(p.width, width) << path;
  EXPECT_EQ(p.height, height) << path;
  EXPECT_GE(p.components, 3) << path;
  // Not blank: a rendered drop on a checkered plate under a sky has hundreds of colours and
  // visible contrast; a blank or single-colour image has one colour and zero deviation.
  EXPECT_GT(p.colours, 100) << path;
  EXPECT_GT(p.luma_stddev, 5.0) << path;
}

class Exports : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("shizuku_exports_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "scene.json") << kScene;
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string scene() const { return (dir_ / "scene.json").string(); }
  /// A finished run with three POV-Ray frames (t = 0, 5, 10 ms).
  fs::path run() const {
    const fs::path out = dir_ / "run";
    const Result r = shizuku("run " + scene() + " --out " + out.string() + " --quiet");
    EXPECT_EQ(r.status, 0) << r.output;
    return out;
  }
  fs::path dir_;
};

TEST_F(Exports, RunWritesPovFramesThatPovrayRenders) {
  const fs::path out = run();
  for (const char* f : {"fluid_000000.pov", "fluid_000001.pov", "fluid_000002.pov"})
    EXPECT_TRUE(fs::exists(out / "frames" / f)) << f;
  EXPECT_FALSE(fs::exists(out / "frames" / "fluid_000003.pov"));
  std::ifstream pov(out / "frames" / "fluid_000002.pov");
  std::stringstream text;
  text << pov.rdbuf();
  EXPECT_NE(text.str().find("blob {"), std::string::npos);
  EXPECT_NE(text.str().find("ior 1.33"), std::string::npos);
  EXPECT_NE(text.str().find("fresnel on"), std::string::npos);
  EXPECT_NE(text.str().find("area_light"), std::string::npos);

  const fs::path png = dir_ / "last.png";
  const Result r = shizuku("render " + out.string() + " --out " + png.string() +
                           " --width 160 --height 120 --antialias 0 --label 'a \"quoted\" label'");
  ASSERT_EQ(r.status, 0) << r.output;
  expect_picture(png, 160, 120);
  // No scratch files are left beside the picture.
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_)) ++entries;
  EXPECT_EQ(entries, 3) << "scene.json, run/, last.png";
}

TEST_F(Exports, SceneRendersAsBlobAndAsMesh) {
  for (const char* fluid : {"blob", "mesh"}) {
    const fs::path png = dir_ / (std::string(fluid) + ".png");
    const fs::path pov = dir_ / (std::string(fluid) + ".pov");
    const Result r =
        shizuku("render " + scene() + " --out " + png.string() + " --pov " + pov.string() +
                " --fluid " + fluid + " --width 160 --height 120 --antialias 0 --ift --quiet");
    ASSERT_EQ(r.status, 0) << r.output;
    expect_picture(png, 160, 120);
    std::ifstream in(pov);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_NE(text.str().find(std::string(fluid) == "blob" ? "blob {" : "mesh2 {"),
              std::string::npos);
  }
}

// The camera frames the drops, not a trail of shed particles: the paper's comparison figure
// zoomed out where the kinetic drop left a few particles behind (docs/exports.md).
TEST(PovFraming, ShedParticlesDoNotWidenTheFrame) {
  constexpr float s = 2.0e-4f;
  auto add = [](shizuku::FluidParticles& f, float x, float y, float z) {
    f.x.push_back(x), f.y.push_back(y), f.z.push_back(z);
  };
  shizuku::FluidParticles drop;
  for (int i = -4; i <= 4; ++i)  // a 9 x 5 x 9 block of 405 particles on y = 0
    for (int j = 0; j < 5; ++j)
      for (int k = -4; k <= 4; ++k) add(drop, float(i) * s, (float(j) + 0.5f) * s, float(k) * s);
  shizuku::FluidParticles trail = drop, pair = drop;
  for (int i = 0; i < 12; ++i)  // 12 particles in 6 pairs, 10-20 mm to the side
    add(trail, 0.01f + float(i / 2) * 0.002f, 0.5f * s, float(i % 2) * s);
  shizuku::FluidParticles tail = drop;
  for (int i = 5; i <= 12; ++i)  // 16 particles left behind, in two rows joined to the drop
    for (int k = 0; k < 2; ++k) add(tail, float(i) * s, 0.5f * s, float(k) * s);
  for (std::size_t i = 0; i < drop.x.size(); ++i)  // an equal drop 6 mm to the side
    add(pair, drop.x[i] + 0.006f, drop.y[i], drop.z[i]);
  for (shizuku::FluidParticles* f : {&drop, &trail, &tail, &pair}) f->resize(f->x.size());

  const shizuku::SceneConfig scene;
  auto camera = [&](const shizuku::FluidParticles& f) {
    const std::string pov = shizuku::io::pov_scene(scene, f, s, 0.0);
    const std::size_t at = pov.find("camera { perspective location ");
    EXPECT_NE(at, std::string::npos);
    return pov.substr(at, pov.find('\n', at) - at);
  };
  auto look_at_x = [&](const shizuku::FluidParticles& f) {  // [mm]
    const std::string c = camera(f);
    return std::stod(c.substr(c.find("look_at <") + 9));
  };
  auto distance = [&](const shizuku::FluidParticles& f) {  // camera to look_at [mm]
    const std::string c = camera(f);
    double p[6];
    std::sscanf(c.c_str(), "camera { perspective location <%lf, %lf, %lf> look_at <%lf, %lf, %lf>",
                &p[0], &p[1], &p[2], &p[3], &p[4], &p[5]);
    return std::hypot(p[0] - p[3], p[1] - p[4], p[2] - p[5]);
  };
  EXPECT_EQ(camera(trail), camera(drop));
  // The tail reaches 2.6 times as far as the drop's edge; by the outermost particle the frame
  // would be 1.8 times as wide.
  EXPECT_NEAR(distance(tail), distance(drop), 0.03 * distance(drop));
  EXPECT_NEAR(look_at_x(drop), 0.0, 1e-4);
  // Both of two equal drops are framed: the camera looks between them, from farther away.
  EXPECT_NEAR(look_at_x(pair), 3.0, 1e-4);
  EXPECT_NE(camera(pair), camera(drop));
}

// The mesh look of a drop resting on a plate meets the plate, as `run`'s mesh frames do.
TEST(PovFraming, MeshFluidMeetsThePlateItRestsOn) {
  constexpr float s = 2.0e-4f;
  shizuku::FluidParticles f;
  for (int i = -4; i <= 4; ++i)  // a block resting 0.9 s above the plate y = 0
    for (int j = 0; j < 4; ++j)
      for (int k = -4; k <= 4; ++k)
        f.x.push_back(float(i) * s), f.y.push_back((0.9f + float(j)) * s),
            f.z.push_back(float(k) * s);
  f.resize(f.x.size());
  const shizuku::SceneConfig scene;
  auto lowest_vertex = [&](bool walls) {  // [mm]
    shizuku::io::PovOptions o;
    o.fluid = shizuku::io::PovOptions::Fluid::kMesh;
    if (walls) o.walls = {shizuku::SurfacePlane{}};
    const std::string pov = shizuku::io::pov_scene(scene, f, s, 0.0, o);
    std::size_t at = pov.find("vertex_vectors");
    const std::size_t end = pov.find("}", at);
    double lowest = 1e30;
    while ((at = pov.find(",\n    <", at)) != std::string::npos && at < end) {
      double x = 0, y = 0, z = 0;
      std::sscanf(pov.c_str() + at + 6, "<%lf, %lf, %lf>", &x, &y, &z);
      lowest = std::min(lowest, y);
      ++at;
    }
    return lowest;
  };
  EXPECT_LT(std::fabs(lowest_vertex(true)), 0.15 * 1e3 * s);
  EXPECT_GT(lowest_vertex(false), 0.3 * 1e3 * s);  // free all round: the rest gap and more
}

// A scene's or solid's name is written into a `//` comment: a newline in it would make the rest
// of the name POV-Ray code.
TEST(PovFraming, NamesCannotEndTheirComment) {
  shizuku::FluidParticles f;
  f.x = {0}, f.y = {1e-4f}, f.z = {0};
  f.resize(1);
  shizuku::SceneConfig scene;
  scene.name = "drop\nsphere { 0, 1 }";
  scene.solids.resize(1);
  scene.solids[0].name = "plate\n}";
  const std::string pov = shizuku::io::pov_scene(scene, f, 2e-4f, 0.0);
  EXPECT_EQ(pov.find("\nsphere { 0, 1 }"), std::string::npos);
  EXPECT_EQ(pov.find("\n}\""), std::string::npos);
  EXPECT_NE(pov.find("scene \"drop sphere { 0, 1 }\""), std::string::npos);
  EXPECT_NE(pov.find("// solid \"plate }\""), std::string::npos);
}

TEST_F(Exports, PlotWritesPngsThatDecode) {
  const fs::path out = run();
  const Result r = shizuku("plot " + out.string() + " --width 320 --height 240 --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* name : {"angles.png", "shape.png"}) {
    const fs::path png = out / "plots" / name;
    ASSERT_TRUE(fs::exists(png)) << png;
    const Png p = decode_png(png);
    EXPECT_EQ(p.width, 320);
    EXPECT_EQ(p.height, 240);
    EXPECT_GT(p.colours, 2) << "axes, curves and background";
  }
}

TEST_F(Exports, VideoOfPovFramesDecodes) {
  const fs::path out = run();
  const fs::path mp4 = dir_ / "drop.mp4";
  const Result r = shizuku("video " + (out / "frames").string() + " --out " + mp4.string() +
                           " --width 96 --height 72 --fps 10 --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  ASSERT_TRUE(fs::exists(mp4));
  const Result probe =
      sh("ffprobe -v error -select_streams v:0 -count_frames -show_entries "
         "stream=codec_name,pix_fmt,width,height,nb_read_frames -of csv=p=0 " +
         mp4.string());
  ASSERT_EQ(probe.status, 0) << probe.output;
  EXPECT_EQ(probe.output, "h264,96,72,yuv420p,3\n");
  const Result decode = sh("ffmpeg -nostdin -v error -i " + mp4.string() + " -f null -");
  EXPECT_EQ(decode.status, 0) << decode.output;
  EXPECT_EQ(decode.output, "") << "decoding reported errors";
  // POV-Ray settings are checked before anything is rendered, and the video made above stays.
  const std::pair<const char*, const char*> refused[] = {{" --width 3", "--width/--height 3x"},
                                                         {" --quality 99", "--quality 99"}};
  for (const auto& [bad, needle] : refused) {
    const Result b = shizuku("video " + (out / "frames").string() + " --out " + mp4.string() + bad);
    EXPECT_EQ(b.status, 2) << bad << "\n" << b.output;
    EXPECT_NE(b.output.find(needle), std::string::npos) << b.output;
    EXPECT_TRUE(fs::exists(mp4)) << bad;
  }
}

TEST_F(Exports, VideoOfPngFramesDecodes) {
  // Two rendered pictures (an odd size, padded to even for yuv420p) make a two-frame video.
  fs::create_directories(dir_ / "pngs");
  for (const char* name : {"a.png", "b.png"}) {
    const Result r = shizuku("render " + scene() + " --out " + (dir_ / "pngs" / name).string() +
                             " --width 65 --height 49 --antialias 0 --quiet");
    ASSERT_EQ(r.status, 0) << r.output;
  }
  const fs::path mp4 = dir_ / "pngs.mp4";
  const Result r = shizuku("video " + (dir_ / "pngs").string() + " --out " + mp4.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const Result probe =
      sh("ffprobe -v error -select_streams v:0 -count_frames -show_entries "
         "stream=codec_name,pix_fmt,width,height,nb_read_frames -of csv=p=0 " +
         mp4.string());
  EXPECT_EQ(probe.output, "h264,66,50,yuv420p,2\n");
}

TEST_F(Exports, RunWritesSurfaceMeshesPerFrame) {
  for (const char* format : {"obj", "ply"}) {
    const fs::path out = dir_ / format;
    const Result r = shizuku("run " + scene() + " --out " + out.string() +
                             " --quiet --set output.pov=false --set output.mesh=" + format);
    ASSERT_EQ(r.status, 0) << r.output;
    for (int i = 0; i < 3; ++i) {
      const fs::path mesh = out / "frames" / ("fluid_00000" + std::to_string(i) + "." + format);
      ASSERT_TRUE(fs::exists(mesh)) << mesh;
      // The real reader opens it and finds a closed surface: VTK's feature-edge filter reports
      // no boundary or non-manifold edges.
      const std::string reader = std::string(format) == "obj" ? "vtkOBJReader" : "vtkPLYReader";
      const Result py =
          sh("/usr/bin/python3 -c \"import vtk; r = vtk." + reader + "(); r.SetFileName('" +
             mesh.string() +
             "'); c = vtk.vtkCleanPolyData(); c.SetInputConnection(r.GetOutputPort()); "
             "f = vtk.vtkFeatureEdges(); f.SetInputConnection(c.GetOutputPort()); "
             "f.BoundaryEdgesOn(); f.NonManifoldEdgesOn(); f.FeatureEdgesOff(); "
             "f.ManifoldEdgesOff(); f.Update(); c.Update(); "
             "print(c.GetOutput().GetNumberOfPolys(), "
             "f.GetOutput().GetNumberOfCells())\"");
      ASSERT_EQ(py.status, 0) << py.output;
      int polys = 0, open = -1;
      std::istringstream(py.output) >> polys >> open;
      EXPECT_GT(polys, 100) << mesh;
      EXPECT_EQ(open, 0) << mesh;
    }
    EXPECT_FALSE(fs::exists(out / "frames" / "fluid_000000.pov"));
  }
}

TEST_F(Exports, BadInputIsNamedWithStatusTwo) {
  struct Case {
    std::string args, needle;
  };
  fs::create_directories(dir_ / "empty");
  const std::string png = (dir_ / "x.png").string();
  for (const Case& c : std::vector<Case>{
           {"render " + (dir_ / "empty").string() + " --out " + png, "output.pov"},
           {"render " + scene() + " --out " + png + " --fluid foam", "--fluid foam"},
           {"render " + scene() + " --out " + png + " --width 0", "--width"},
           {"render " + scene() + " --out " + png + " --set simulation.particle_spacing=-1",
            "particle_spacing"},
           {"render " + (dir_ / "empty").string() + " --out " + png + " --time 1", "--time"},
           {"render " + scene() + " --out /no/such/dir/x.png",
            "--out /no/such/dir/x.png: its directory does not exist"},
           {"render " + scene() + " --out " + scene() + "/x.png",
            "its directory " + scene() + " is a file, not a directory"},
           {"plot " + (dir_ / "empty").string(), "metrics.csv"},
           {"run " + scene() + " --out " + (dir_ / "r").string() + " --set output.mesh=stl",
            "output.mesh"},
           {"video " + (dir_ / "empty").string() + " --out " + (dir_ / "x.mp4").string(),
            "no .png frames"},
       }) {
    const Result r = shizuku(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.needle), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_FALSE(fs::exists(png)) << c.args;
  }
  // What --out names is left alone when it is refused: the scene given as input, a directory.
  const std::string before = [&] {
    std::ifstream in(scene());
    std::stringstream t;
    t << in.rdbuf();
    return t.str();
  }();
  for (const Case& c : std::vector<Case>{
           {"render " + scene() + " --out " + scene(), "is the input"},
           {"render " + scene() + " --out " + (dir_ / "empty").string(), "is not a file"},
           {"render " + scene() + " --out " + png + " --frame -5", "--frame -5"},
       }) {
    const Result r = shizuku(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.needle), std::string::npos) << c.args << "\n" << r.output;
  }
  std::ifstream in(scene());
  std::stringstream after;
  after << in.rdbuf();
  EXPECT_EQ(after.str(), before);
  EXPECT_TRUE(fs::is_directory(dir_ / "empty"));
}

}  // namespace
