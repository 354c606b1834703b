// `shizuku view SCENE.json`: the interactive viewer (and its headless mode for tests and
// figures). Registered by apps/cli/main.cpp.
#pragma once

#include <string>
#include <vector>

namespace shizuku::viewer {

struct ViewOptions {
  std::string scene;
  std::vector<std::string> sets;  ///< --set key.path=value
  int threads = -1;               ///< -1 = from the scene
  int particles = 0;              ///< > 0: the benchmark drop resized to this many particles
  int frames = 0;                 ///< > 0: run this many frames, then exit
  std::string screenshot;         ///< PNG of the last frame
  std::string record;             ///< directory: every frame as frame_00000.png, ...
  int width = 1280, height = 720;
  std::string mode = "particles";  ///< particles | water
  bool no_ui = false;              ///< hide the control panel
  bool no_cull = false;            ///< draw buried particles too (visibility.hpp)
  bool window = false;             ///< with --frames: use a window (X) instead of EGL
  bool paused = false;             ///< start paused
  bool no_follow = false;          ///< the camera stays where it is instead of following the drop
  /// Simulated seconds per frame; < 0 = automatic (1/60 with --frames, the substep
  /// controller interactively); 0 = the substep controller.
  double sim_per_frame = -1;
  std::vector<float> camera;  ///< yaw_deg, pitch_deg, distance_m (optional)
  std::vector<float> tilt;    ///< x_deg, z_deg (optional)
};

int view_command(const ViewOptions& options);

}  // namespace shizuku::viewer
