// `shizuku render RUN_DIR|SCENE.json --out FILE.png`: a POV-Ray picture (DESIGN.md §4).
// A run directory renders its last POV-Ray frame (frames/fluid_NNNNNN.pov, written by
// `shizuku run` with output.pov on), or --frame N. A scene renders its initial state, or the
// state after --time T seconds of simulation, written to a scratch .pov (kept with --pov).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "commands.hpp"
#include "progress.hpp"
#include "shizuku/io/pov_writer.hpp"
#include "shizuku/io/resources.hpp"
#include "shizuku/io/results.hpp"
#include "shizuku/io/scene_reader.hpp"
#include "shizuku/io/surface_mesh.hpp"
#include "shizuku/world.hpp"
#include "tools.hpp"

namespace shizuku::cli {

namespace fs = std::filesystem;

std::vector<std::string> pov_frames(const std::string& dir) {
  std::vector<std::string> frames;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && io::is_frame_file_name(name, "pov"))
      frames.push_back(e.path().string());
  }
  std::sort(frames.begin(), frames.end());  // zero-padded numbers sort in time order
  return frames;
}

namespace {

int bad(const std::string& message) {
  std::fprintf(stderr, "shizuku: %s\n", message.c_str());
  return kExitBadInput;
}

}  // namespace

int render_command(const RenderOptions& opt) {
  PovRender settings;
  settings.width = opt.width;
  settings.height = opt.height;
  settings.quality = opt.quality;
  settings.antialias = opt.antialias;
  settings.label = opt.label;
  settings.show_ift = opt.ift;
  if (const std::string problem = pov_render_problem(settings); !problem.empty())
    return bad(problem);
  if (opt.fluid != "blob" && opt.fluid != "mesh")
    return bad("--fluid " + opt.fluid + ": expected blob or mesh");
  const fs::path out(opt.out);
  std::error_code ec;
  const fs::file_status out_status = fs::status(out, ec);
  if (fs::exists(out_status) && !fs::is_regular_file(out_status))
    return bad("--out " + opt.out + ": exists and is not a file; expected the PNG to write");
  if (const std::string why = unwritable_file(opt.out); !why.empty())
    return bad("--out " + opt.out + ": " + why);
  for (const std::string& other : {opt.input, opt.pov})
    if (!other.empty() && fs::exists(out_status) && fs::equivalent(out, other, ec))
      return bad("--out " + opt.out + ": is the input " + other + "; name another PNG");
  if (!opt.pov.empty() &&
      fs::absolute(out).lexically_normal() == fs::absolute(opt.pov).lexically_normal())
    return bad("--out " + opt.out + ": is also --pov; name another PNG");
  if (opt.frame < -1)
    return bad("--frame " + std::to_string(opt.frame) + ": expected a frame index >= 0");

  std::string pov_file;
  std::unique_ptr<ScratchDir> scratch;
  if (fs::is_directory(opt.input)) {
    if (!opt.sets.empty() || opt.time > 0 || opt.fluid != "blob" || !opt.pov.empty())
      return bad(opt.input + ": --set, --time, --fluid and --pov apply to a scene file; a run " +
                 "directory renders the frames its run wrote");
    const std::vector<std::string> frames = pov_frames((fs::path(opt.input) / "frames").string());
    if (frames.empty())
      return bad(opt.input + ": no frames/fluid_*.pov; run the scene with output.pov on " +
                 "(--set output.pov=true), or render the scene file itself");
    if (opt.frame >= int(frames.size()))
      return bad("--frame " + std::to_string(opt.frame) + ": " + opt.input + " has " +
                 std::to_string(frames.size()) + " frames (0 to " +
                 std::to_string(frames.size() - 1) + ")");
    pov_file = opt.frame < 0 ? frames.back() : frames[std::size_t(opt.frame)];
  } else {
    SceneConfig scene;
    std::unique_ptr<World> world;
    try {
      std::vector<io::Override> overrides;
      for (const std::string& s : opt.sets) overrides.push_back(io::parse_override(s));
      scene = io::load_scene(opt.input, overrides);
      if (std::string m = io::check_memory(scene, io::available_memory_bytes()); !m.empty())
        return bad(opt.input + ": " + m);
      world = std::make_unique<World>(scene);
    } catch (const io::SceneError& e) {
      return bad(e.what());
    } catch (const std::exception& e) {
      return bad(opt.input + ": " + e.what());
    }
    if (opt.time < 0) return bad("--time " + std::to_string(opt.time) + ": expected >= 0 s");
    try {
      World& w = *world;
      w.refresh();
      // Simulating first can take a while (a minute for incline.json at 0.05 s): a progress
      // line, as `run` prints.
      Progress progress(opt.time, !opt.quiet && opt.time > 0);
      double particle_steps = 0;
      while (w.time() < opt.time - 1e-12) {
        w.step(opt.time - w.time());
        particle_steps += double(w.fluid().size());
        progress.update(w.time(), w.steps(), particle_steps);
      }
      if (opt.time > 0) progress.finish(w.time(), w.steps(), particle_steps);
      io::PovOptions po;
      po.fluid = opt.fluid == "mesh" ? io::PovOptions::Fluid::kMesh : io::PovOptions::Fluid::kBlob;
      po.walls = io::contact_walls(w);
      if (opt.pov.empty()) {
        scratch = std::make_unique<ScratchDir>(fs::absolute(out).parent_path().string(), "scene");
        pov_file = scratch->file("scene.pov");
      } else {
        pov_file = opt.pov;
      }
      io::write_pov(pov_file, scene, w.fluid(), w.constants().spacing, w.time(), po);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "shizuku: render failed: %s\n", e.what());
      return 1;
    }
  }
  fs::remove(out, ec);  // no stale picture survives a failed render
  try {
    render_pov(pov_file, opt.out, settings);
  } catch (const std::invalid_argument& e) {
    return bad(e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shizuku: render failed: %s\n", e.what());
    return 1;
  }
  if (!opt.quiet)
    std::fprintf(
        stderr, "shizuku: rendered %s (%dx%d) from %s\n", opt.out.c_str(), opt.width, opt.height,
        opt.pov.empty() && !fs::is_directory(opt.input) ? opt.input.c_str() : pov_file.c_str());
  return 0;
}

}  // namespace shizuku::cli
