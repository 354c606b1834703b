// `shizuku video FRAMES_DIR --out drop.mp4`: H.264 (libx264, yuv420p) with ffmpeg. The frames
// are the PNGs in the directory, in name order; a directory without PNGs but with POV-Ray
// frames (a run's frames/, or the run directory itself) is rendered with POV-Ray first.
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "commands.hpp"
#include "tools.hpp"

namespace shizuku::cli {

namespace fs = std::filesystem;

int video_command(const VideoOptions& opt) {
  auto bad = [](const std::string& m) {
    std::fprintf(stderr, "shizuku: %s\n", m.c_str());
    return kExitBadInput;
  };
  if (!fs::is_directory(opt.frames)) return bad(opt.frames + ": not a directory of frames");
  if (opt.fps < 1 || opt.fps > 240)
    return bad("--fps " + std::to_string(opt.fps) + ": expected 1 to 240");
  fs::path dir(opt.frames);
  std::vector<fs::path> pngs;
  auto collect = [&](const fs::path& d) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(d, ec))
      if (e.is_regular_file() && e.path().extension() == ".png") pngs.push_back(e.path());
    std::sort(pngs.begin(), pngs.end());
  };
  collect(dir);
  std::vector<std::string> povs;
  if (pngs.empty()) {
    povs = pov_frames(dir.string());
    if (povs.empty() && fs::is_directory(dir / "frames"))
      povs = pov_frames((dir / "frames").string());
    if (povs.empty())
      return bad(opt.frames + ": no .png frames and no fluid_*.pov frames (run with " +
                 "--set output.pov=true)");
  }
  PovRender st;  // for .pov frames, checked before anything is rendered
  st.width = opt.width;
  st.height = opt.height;
  st.quality = opt.quality;
  st.antialias = opt.antialias;
  st.show_ift = opt.ift;
  if (const std::string problem = pov_render_problem(st); !povs.empty() && !problem.empty())
    return bad(problem);
  const fs::path out(opt.out);
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_regular_file(out, ec))
    return bad("--out " + opt.out + ": exists and is not a file; expected the MP4 to write");
  if (const std::string why = unwritable_file(opt.out); !why.empty())
    return bad("--out " + opt.out + ": " + why);
  fs::remove(out, ec);  // no stale video survives a failed encoding
  try {
    require_tool("ffmpeg", "ffmpeg");
    ScratchDir scratch(fs::absolute(out).parent_path().string(), "video");
    char name[32];
    const std::size_t count = pngs.empty() ? povs.size() : pngs.size();
    for (std::size_t i = 0; i < count; ++i) {
      std::snprintf(name, sizeof name, "%06zu.png", i);
      if (!pngs.empty()) {
        fs::create_hard_link(pngs[i], scratch.file(name), ec);
        if (ec) fs::copy_file(pngs[i], scratch.file(name), ec);
        if (ec) throw std::runtime_error("cannot read " + pngs[i].string() + ": " + ec.message());
      } else {
        render_pov(povs[i], scratch.file(name), st);
        if (!opt.quiet) std::fprintf(stderr, "\rshizuku: rendered frame %zu/%zu", i + 1, count);
      }
    }
    if (!pngs.empty() || !opt.quiet) std::fprintf(stderr, pngs.empty() ? "\n" : "");
    const ToolRun r = run_tool({"ffmpeg",
                                "-nostdin",
                                "-y",
                                "-v",
                                "error",
                                "-framerate",
                                std::to_string(opt.fps),
                                "-i",
                                "%06d.png",
                                "-c:v",
                                "libx264",
                                "-pix_fmt",
                                "yuv420p",
                                "-vf",
                                "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                "-movflags",
                                "+faststart",
                                "-f",
                                "mp4",
                                "video.mp4"},
                               scratch.path());
    if (r.status != 0 || !fs::exists(scratch.file("video.mp4")))
      throw std::runtime_error("ffmpeg failed (status " + std::to_string(r.status) +
                               "): " + tail_line(r.output));
    fs::rename(scratch.file("video.mp4"), out, ec);
    if (ec) throw std::runtime_error("cannot write " + opt.out + ": " + ec.message());
    if (!opt.quiet)
      std::fprintf(stderr, "shizuku: wrote %s (%zu frames at %d fps)\n", opt.out.c_str(), count,
                   opt.fps);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shizuku: video failed: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace shizuku::cli
