// `shizuku view` headless, as CI runs it: EGL surfaceless (no X server) and a real window under
// xvfb-run, both on Mesa's llvmpipe. The push-left scene is rendered for a fixed number of
// frames and the PNGs are checked: size, not blank, red pixels where the particles that receive
// interfacial tension are (their positions recomputed here from an identical world), and the
// drop moved left between two frames.
#include <gtest/gtest.h>
#include <stb_image.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "session.hpp"
#include "shell.hpp"
#include "shizuku/io/scene_reader.hpp"

namespace shizuku::viewer {
namespace {

namespace fs = std::filesystem;

using shizuku::testing::Result;

/// Runs a viewer command. Under scripts/sanitize.sh the viewer's process is not leak-checked:
/// EGL unloads Mesa's driver at exit, and what the sanitizer runtimes keep for it is then
/// reported from an "<unknown module>" that no suppression can name (it came and went between
/// runs of the same test). Addresses and undefined behaviour are still checked, and the
/// viewer's GL-free logic is leak-checked in-process by viewer_logic_test.cpp.
Result run(const std::string& cmd) {
  return shizuku::testing::shell("ASAN_OPTIONS=\"${ASAN_OPTIONS:-}:detect_leaks=0\" " + cmd);
}

struct Image {
  int w = 0, h = 0;
  std::vector<unsigned char> rgb;  // 3 bytes per pixel
  bool load(const std::string& path) {
    int n = 0;
    unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 3);
    if (!data) return false;
    rgb.assign(data, data + std::size_t(w) * std::size_t(h) * 3);
    stbi_image_free(data);
    return true;
  }
  const unsigned char* at(int x, int y) const { return &rgb[(std::size_t(y) * w + x) * 3]; }
  /// The flagged particles' colour (0.92, 0.10, 0.08), lit: red well above green and blue.
  bool red(int x, int y) const {
    const unsigned char* p = at(x, y);
    return p[0] > 90 && p[0] > 2 * p[1] + 20 && p[0] > 2 * p[2] + 20;
  }
  /// The other fluid particles' colour (0.22, 0.50, 0.92), lit.
  bool blue(int x, int y) const {
    const unsigned char* p = at(x, y);
    return p[2] > 80 && p[2] > p[0] + 50;
  }
};

/// The x of the centroid of the fluid's (red or blue) pixels at x0 and right of it; -1 if
/// there are none.
double fluid_centroid_x(const Image& im, int x0 = 0) {
  double sx = 0;
  long n = 0;
  for (int y = 0; y < im.h; ++y)
    for (int x = x0; x < im.w; ++x)
      if (im.red(x, y) || im.blue(x, y)) sx += x, ++n;
  return n > 0 ? sx / double(n) : -1.0;
}

class ViewerHeadless : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("shizuku_view_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  /// Runs `shizuku view SCENE OPTIONS --screenshot DIR/NAME` and loads the picture.
  ::testing::AssertionResult screenshot(const std::string& scene, const std::string& options,
                                        const std::string& name, Image* im) const {
    const fs::path shot = dir_ / name;
    const Result r =
        run(shizuku::testing::quoted(SHIZUKU_BINARY) + " view " + shizuku::testing::quoted(scene) +
            " " + options + " --screenshot " + shot.string());
    if (r.status != 0) return ::testing::AssertionFailure() << r.output;
    if (!im->load(shot.string())) return ::testing::AssertionFailure() << "no " << shot;
    return ::testing::AssertionSuccess();
  }
  fs::path dir_;
};

const std::string kScene = std::string(SHIZUKU_SOURCE_DIR) + "/scenes/push_left.json";
constexpr int kW = 640, kH = 360;

TEST_F(ViewerHeadless, PushLeftFramesShowRedParticlesAndTheDropMovingLeft) {
  // 24 frames of 1/60 s: frame 11 ends at t = 0.2 s, when the push starts; frame 23 at 0.4 s.
  const fs::path rec = dir_ / "rec";
  const fs::path shot = dir_ / "last.png";
  const Result r =
      run(shizuku::testing::quoted(SHIZUKU_BINARY) + " view " + shizuku::testing::quoted(kScene) +
          " --frames 24 --no-ui --no-follow --size 640x360 --record " + rec.string() +
          " --screenshot " + shot.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("frames 24"), std::string::npos) << r.output;
  for (int f = 0; f < 24; ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", f);
    EXPECT_TRUE(fs::exists(rec / name)) << name;
  }
  Image last, before, after;
  ASSERT_TRUE(last.load(shot.string()));
  ASSERT_TRUE(before.load((rec / "frame_00011.png").string()));
  ASSERT_TRUE(after.load((rec / "frame_00023.png").string()));
  EXPECT_EQ(last.w, kW);
  EXPECT_EQ(last.h, kH);
  EXPECT_EQ(last.rgb, after.rgb) << "the screenshot is the last recorded frame";

  // Not blank: a spread of brightness and many distinct colours.
  {
    double sum = 0, sum2 = 0;
    std::vector<bool> seen(1 << 15, false);
    int distinct = 0;
    for (std::size_t i = 0; i < last.rgb.size(); i += 3) {
      const double l = (last.rgb[i] + last.rgb[i + 1] + last.rgb[i + 2]) / 3.0;
      sum += l;
      sum2 += l * l;
      const int key = (last.rgb[i] >> 3) << 10 | (last.rgb[i + 1] >> 3) << 5 | last.rgb[i + 2] >> 3;
      if (!seen[key]) seen[key] = true, ++distinct;
    }
    const double n = double(kW) * kH, mean = sum / n;
    EXPECT_GT(std::sqrt(sum2 / n - mean * mean), 10.0);
    EXPECT_GT(distinct, 200);
  }

  // Where the flagged particles are: the same world advanced through the same frame times
  // (results do not depend on threads), seen by the same camera.
  Session s(io::load_scene(kScene));
  const OrbitCamera cam = default_camera(s.world(), {});
  for (int f = 0; f < 24; ++f) s.advance_to(double(f + 1) / 60.0);
  const FluidParticles& fl = s.world().fluid();
  std::vector<Pixel> flagged;
  for (std::size_t i = 0; i < fl.size(); ++i)
    if (fl.flags[i] & kReceivesIft)
      flagged.push_back(cam.project({fl.x[i], fl.y[i], fl.z[i]}, kW, kH));
  ASSERT_GE(flagged.size(), 5u);
  // Sprite radius in pixels: half a spacing at the particle's depth.
  const float focal = 0.5f * float(kH) / std::tan(0.5f * cam.fovy);
  auto radius_px = [&](const Pixel& p) {
    return 0.5f * s.world().constants().spacing * focal / p.depth;
  };
  int red_total = 0, red_near = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      if (!last.red(x, y)) continue;
      ++red_total;
      for (const Pixel& p : flagged) {
        const float d = std::hypot(float(x) + 0.5f - p.x, float(y) + 0.5f - p.y);
        if (d <= radius_px(p) + 2.0f) {
          ++red_near;
          break;
        }
      }
    }
  EXPECT_GT(red_total, 30) << "red particles are drawn";
  EXPECT_GE(red_near, int(0.97 * red_total)) << "red pixels lie on flagged particles";
  // Most flagged particles show red at their centre's neighbourhood (some are hidden behind
  // the drop).
  int shown = 0;
  for (const Pixel& p : flagged) {
    bool any = false;
    const int r0 = int(std::ceil(radius_px(p)));
    for (int dy = -r0; dy <= r0 && !any; ++dy)
      for (int dx = -r0; dx <= r0 && !any; ++dx) {
        const int x = int(p.x) + dx, y = int(p.y) + dy;
        if (x >= 0 && y >= 0 && x < kW && y < kH && last.red(x, y)) any = true;
      }
    shown += any;
  }
  EXPECT_GE(shown, int(flagged.size()) / 3) << shown << " of " << flagged.size();

  // The drop moved left on the screen (the camera looks along -z, slightly turned: screen
  // left is -x).
  const double x0 = fluid_centroid_x(before), x1 = fluid_centroid_x(after);
  ASSERT_GT(x0, 0);
  ASSERT_GT(x1, 0);
  EXPECT_LT(x1, x0 - 10.0) << "drop centroid x: " << x0 << " px at 0.2 s, " << x1 << " at 0.4 s";
  std::printf(
      "red pixels %d (%d on flagged particles), flagged particles showing red %d of %zu, "
      "fluid centroid x %.1f px -> %.1f px\n",
      red_total, red_near, shown, flagged.size(), x0, x1);
  // And the world agrees that it moved to -x.
  EXPECT_LT(s.last_metrics.centroid.x, -1e-4f);
}

TEST_F(ViewerHeadless, TheCameraFollowsThePushedDrop) {
  // The frames of the test above without --no-follow: the drop that moved left by more than
  // 10 px stays where it was on the screen, the plate moving under it.
  const fs::path rec = dir_ / "rec";
  const Result r =
      run(shizuku::testing::quoted(SHIZUKU_BINARY) + " view " + shizuku::testing::quoted(kScene) +
          " --frames 24 --no-ui --size 640x360 --record " + rec.string());
  ASSERT_EQ(r.status, 0) << r.output;
  Image before, after;
  ASSERT_TRUE(before.load((rec / "frame_00011.png").string()));
  ASSERT_TRUE(after.load((rec / "frame_00023.png").string()));
  const double x0 = fluid_centroid_x(before), x1 = fluid_centroid_x(after);
  ASSERT_GT(x0, 0);
  ASSERT_GT(x1, 0);
  std::printf("fluid centroid x %.1f px -> %.1f px\n", x0, x1);
  EXPECT_NEAR(x1, x0, 4.0) << "drop centroid x: " << x0 << " px at 0.2 s, " << x1 << " at 0.4 s";
  EXPECT_NEAR(x1, 0.5 * kW, 0.1 * kW) << "the drop is in the middle of the picture";
}

TEST_F(ViewerHeadless, WithThePanelTheDropIsDrawnBesideIt) {
  // The panel covers the left third of a 1280x720 window: the camera's lens shift draws the
  // drop in the middle of what it leaves (about 860 px across), not at 640 px behind it. Only
  // pixels right of 500 px are counted, as the panel's widgets are blue too.
  Image im[2];
  for (int k = 0; k < 2; ++k)
    ASSERT_TRUE(screenshot(
        kScene, std::string("--frames 2 --sim-per-frame 0.001") + (k == 0 ? "" : " --no-ui"),
        k == 0 ? "panel.png" : "bare.png", &im[k]));
  const double with_panel = fluid_centroid_x(im[0], 500), bare = fluid_centroid_x(im[1]);
  std::printf("drop centroid x: %.1f px beside the panel, %.1f px without it\n", with_panel, bare);
  EXPECT_NEAR(bare, 640.0, 30.0);
  EXPECT_GT(with_panel, 780.0);
  EXPECT_LT(with_panel, 940.0);
  // The water look's passes (sky, composite) take the same shift: water-tinted pixels beside
  // the panel, where the drop is.
  Image water;
  ASSERT_TRUE(screenshot(kScene, "--frames 2 --sim-per-frame 0.001 --mode water", "water_panel.png",
                         &water));
  double sx = 0;
  long n = 0;
  for (int y = 0; y < water.h; ++y)
    for (int x = 500; x < water.w; ++x)
      if (const unsigned char* p = water.at(x, y); p[2] > p[0] + 25) sx += x, ++n;
  ASSERT_GT(n, 500);
  EXPECT_NEAR(sx / double(n), with_panel, 40.0);
}

TEST_F(ViewerHeadless, WaterModeRendersADropNotParticles) {
  Image im;
  ASSERT_TRUE(screenshot(kScene, "--frames 2 --sim-per-frame 0.001 --mode water --size 640x360",
                         "water.png", &im));
  EXPECT_EQ(im.w, kW);
  // No red particles in the water look, and water-tinted pixels (blue above red) where the
  // drop is.
  int red = 0, water = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      red += im.red(x, y);
      const unsigned char* p = im.at(x, y);
      water += p[2] > p[0] + 25;
    }
  EXPECT_EQ(red, 0);
  EXPECT_GT(water, 500);
}

TEST_F(ViewerHeadless, TheWaterLookHasNoStreaksOfSkyAtTheDropsTop) {
  // At the grazing top of a drop the mirror shows the depth smoothing's row-to-row
  // differences as streaks: bright pixels (luma over 170) darker by 50 two columns away on
  // both sides. The 150-particle drop at 0.33 s had 237 of them under the bilateral filter
  // that left the fluid's edge out, 7 under the narrow-range one (docs/viewer.md).
  Image im;
  ASSERT_TRUE(screenshot(kScene, "--threads 1 --frames 20 --mode water --no-ui", "water.png", &im));
  auto luma = [&](int x, int y) {
    const unsigned char* p = im.at(x, y);
    return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
  };
  int bright = 0, streak = 0;
  for (int y = 0; y < im.h; ++y)
    for (int x = 2; x + 2 < im.w; ++x) {
      const double l = luma(x, y);
      if (l <= 170) continue;
      ++bright;
      streak += luma(x - 2, y) < l - 50 && luma(x + 2, y) < l - 50;
    }
  std::printf("water look: %d bright pixels, %d of them one-column streaks\n", bright, streak);
  EXPECT_GT(bright, 50) << "the highlight is drawn";
  EXPECT_LT(streak, 50);
}

TEST_F(ViewerHeadless, SkippingBuriedParticlesChangesAlmostNoPixel) {
  // A 10,000-particle drop, settled enough for its interior to pack at rest density: the
  // particles with a full kernel sphere are not drawn, and the picture is the same but for
  // what the gaps between surface sprites show (3.6 % of the drop's pixels when measured;
  // skipping from 27 neighbours instead of 31 loses whole surface sprites, 15 %).
  const std::string scene = std::string(SHIZUKU_SOURCE_DIR) + "/scenes/bench_drop.json";
  Image im[2];
  std::size_t drawn[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    const fs::path shot = dir_ / (k == 0 ? "culled.png" : "all.png");
    const Result r =
        run(shizuku::testing::quoted(SHIZUKU_BINARY) + " view " + shizuku::testing::quoted(scene) +
            " --particles 10000 --threads 1 --frames 150 --sim-per-frame 2e-5"
            " --no-ui --size 640x360 --camera 30,25,0.012 --screenshot " +
            shot.string() + (k == 0 ? "" : " --no-cull"));
    ASSERT_EQ(r.status, 0) << r.output;
    const std::size_t at = r.output.find(" drawn)");
    ASSERT_NE(at, std::string::npos) << r.output;
    drawn[k] = std::stoul(r.output.substr(r.output.rfind('(', at) + 1));
    ASSERT_TRUE(im[k].load(shot.string()));
  }
  EXPECT_EQ(drawn[1], 10000u);
  EXPECT_LT(drawn[0], 5000u) << "the interior should be skipped";
  int fluid = 0, differ = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      if (!im[1].blue(x, y)) continue;
      ++fluid;
      const unsigned char *a = im[0].at(x, y), *b = im[1].at(x, y);
      int d = 0;
      for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a[c]) - int(b[c])));
      differ += d > 48;
    }
  EXPECT_GT(fluid, 2000);
  EXPECT_LT(differ, fluid * 6 / 100) << differ << " of " << fluid << " fluid pixels differ";
}

TEST_F(ViewerHeadless, WindowUnderXvfb) {
  const fs::path shot = dir_ / "window.png";
  const Result r = run(
      "xvfb-run -a -s '-screen 0 800x600x24' " + shizuku::testing::quoted(SHIZUKU_BINARY) +
      " view " + shizuku::testing::quoted(kScene) +
      " --window --frames 3 --sim-per-frame 0.001 --size 320x240 --screenshot " + shot.string());
  ASSERT_EQ(r.status, 0) << r.output;
  Image im;
  ASSERT_TRUE(im.load(shot.string()));
  EXPECT_EQ(im.w, 320);
  EXPECT_EQ(im.h, 240);
  int blue = 0;
  for (int y = 0; y < im.h; ++y)
    for (int x = 0; x < im.w; ++x) blue += im.blue(x, y);
  EXPECT_GT(blue, 50) << "the drop is drawn in the window too";
}

TEST_F(ViewerHeadless, RecordedFramesBecomeAnMp4) {
  const fs::path rec = dir_ / "rec";
  const fs::path mp4 = dir_ / "clip.mp4";
  Result r =
      run(shizuku::testing::quoted(SHIZUKU_BINARY) + " view " + shizuku::testing::quoted(kScene) +
          " --frames 5 --sim-per-frame 0.001 --size 321x240 --record " + rec.string());
  ASSERT_EQ(r.status, 0) << r.output;
  r = run(shizuku::testing::quoted(SHIZUKU_BINARY) + " video " + rec.string() + " --out " +
          mp4.string() + " --fps 30");
  ASSERT_EQ(r.status, 0) << r.output;
  ASSERT_TRUE(fs::exists(mp4));
  EXPECT_GT(fs::file_size(mp4), 1000u);
  std::FILE* f = std::fopen(mp4.string().c_str(), "rb");
  ASSERT_NE(f, nullptr);
  char head[8] = {};
  EXPECT_EQ(std::fread(head, 1, 8, f), 8u);
  std::fclose(f);
  EXPECT_EQ(std::string(head + 4, 4), "ftyp") << "an MP4 container";
  EXPECT_FALSE(fs::exists(mp4.string() + ".tmp.mp4"));
  // No frames there: bad input, nothing written.
  r = run(shizuku::testing::quoted(SHIZUKU_BINARY) + " video " + dir_.string() + " --out " +
          (dir_ / "none.mp4").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(dir_.string()), std::string::npos) << r.output;  // names the directory
  EXPECT_FALSE(fs::exists(dir_ / "none.mp4"));
}

TEST_F(ViewerHeadless, BadOptionsExitWithStatus2) {
  Result r = run(shizuku::testing::quoted(SHIZUKU_BINARY) + " view " +
                 shizuku::testing::quoted(kScene) + " --frames 1 --mode glass");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--mode"), std::string::npos) << r.output;
  r = run(shizuku::testing::quoted(SHIZUKU_BINARY) + " view " + shizuku::testing::quoted(kScene) +
          " --frames 1 --size 12");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--size"), std::string::npos) << r.output;
  r = run(shizuku::testing::quoted(SHIZUKU_BINARY) + " view " + shizuku::testing::quoted(kScene) +
          " --frames 1 --set solids.0.wetting.k_ca=oops");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("k_ca"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace shizuku::viewer
