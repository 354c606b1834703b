// Scene files (DESIGN.md §3): JSON -> SceneConfig, strict. Unknown keys, wrong types and
// invalid values raise SceneError whose message names the file and the key path.
#pragma once

#include <istream>
#include <stdexcept>
#include <string>
#include <vector>

#include "shizuku/config.hpp"

namespace shizuku::io {

/// A scene that cannot be read. what() is one line: "FILE: KEY.PATH: what was expected".
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One `--set key.path=value` override. The value is parsed as JSON where it parses
/// (numbers, arrays, true/false, objects), else taken as a string.
struct Override {
  std::string path;   ///< e.g. "solids.0.wetting.k_ca"
  std::string value;  ///< e.g. "2" or "[0,0.001,0]"
};

/// Parses "key.path=value"; throws SceneError on a malformed override.
Override parse_override(const std::string& text);

/// A scene file's text; throws SceneError naming the file where it cannot be opened or read,
/// or holds more than kMaxSceneBytes (a device such as /dev/zero would be read forever).
/// Read once: a pipe (/dev/stdin) cannot be read again.
inline constexpr std::size_t kMaxSceneBytes = std::size_t(64) << 20;
std::string read_scene_text(const std::string& path);

/// Reads a scene file, applies overrides in order, and converts it. Mesh files are loaded
/// relative to the scene's directory. Runs shizuku::validate() and reports its message too.
SceneConfig load_scene(const std::string& path, const std::vector<Override>& overrides = {});

/// The same from JSON text; `origin` names the source in messages and `base_dir` is where
/// relative mesh paths are resolved.
SceneConfig parse_scene(const std::string& json_text, const std::string& origin,
                        const std::string& base_dir, const std::vector<Override>& overrides = {});

/// Loads an OBJ file's triangles (tinyobjloader); throws SceneError naming the file.
std::vector<Triangle> load_obj_triangles(const std::string& path);

/// The same from a stream; `path` names it in messages (used by the fuzz target).
std::vector<Triangle> parse_obj_triangles(std::istream& in, const std::string& path);

}  // namespace shizuku::io
