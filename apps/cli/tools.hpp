// External programs the exporters hand their files to: POV-Ray, gnuplot, ffmpeg (installed by
// scripts/install_deps.sh). They run with an argument vector, never through a shell.
#pragma once

#include <string>
#include <vector>

namespace shizuku::cli {

struct ToolRun {
  int status = -1;     ///< exit status; -1 if it could not be started or was killed
  std::string output;  ///< stdout and stderr together
};

/// Runs argv (argv[0] looked up in PATH) in directory `cwd` (empty = the current one).
ToolRun run_tool(const std::vector<std::string>& argv, const std::string& cwd = {});

/// Throws std::runtime_error "NAME not found in PATH: install it with scripts/install_deps.sh
/// (Debian package PACKAGE)" when the program is missing.
void require_tool(const std::string& name, const std::string& package);

/// Why a file cannot be written at `path` ("is a directory", "its directory does not exist",
/// "its directory D is a file, not a directory"), or "" where it can be tried: checked before
/// long work, not after it.
std::string unwritable_file(const std::string& path);

/// Last lines of a tool's output, joined into one line for an error message.
std::string tail_line(const std::string& output, int lines = 3);

/// A fresh scratch directory inside `parent` (same file system as the final output, so a
/// result can be renamed into place); removed when the object goes away.
class ScratchDir {
 public:
  ScratchDir(const std::string& parent, const std::string& tag);
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const;

 private:
  std::string path_;
};

struct PovRender {
  int width = 640;
  int height = 480;
  int quality = 9;         ///< POV-Ray +Q (8 and up trace reflection and refraction)
  double antialias = 0.3;  ///< POV-Ray +A threshold; 0 = no anti-aliasing
  std::string label;       ///< caption (Shizuku_Label), empty = none
  bool show_ift = false;   ///< mark the interfacial-tension particles (Shizuku_Show_Ift)
};

/// Why POV-Ray would refuse `settings` ("--width/--height 3x480: expected 8 to 16384 pixels a
/// side", "--quality 99: expected 0 to 11"), or "": for checking before the work starts.
std::string pov_render_problem(const PovRender& settings);

/// Renders the POV-Ray scene `pov_file` into `png` with the real povray. POV-Ray's file I/O
/// security only lets it read and write its working directory, so the scene is copied into a
/// scratch directory beside `png`, rendered there and the picture renamed into place. Throws
/// std::runtime_error with POV-Ray's last message on failure.
void render_pov(const std::string& pov_file, const std::string& png, const PovRender& settings);

}  // namespace shizuku::cli
