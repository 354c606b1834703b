// Scene files (DESIGN.md §3): JSON -> SceneConfig.
//
// The reader is strict because a misspelt key that is silently ignored runs a different
// experiment than the one the user wrote: every object's keys are checked against the keys it
// may hold, every value's type is checked, and duplicate keys are rejected (JSON parsers keep
// the last one silently). Each error is one line, "ORIGIN: KEY.PATH: what was expected", so the
// CLI can print it as is. Key paths use the document's shape: solids[0].wetting.k_ca.
//
// --set overrides are applied to the JSON document before conversion, so an overridden value
// passes exactly the same checks as one written in the file; errors in such a value also name
// the --set that put it there.

#include "shizuku/io/scene_reader.hpp"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string_view>
#include <utility>

namespace shizuku::io {
namespace {

using nlohmann::json;

// ---------------------------------------------------------------------------------------------
// Small text helpers
// ---------------------------------------------------------------------------------------------

/// Messages must stay on one line; third-party error texts may contain newlines.
std::string one_line(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  std::string out;
  for (char ch : text) {
    if (ch == '\n') {
      out += "; ";
    } else if (ch != '\r') {
      out += ch;
    }
  }
  return out;
}

std::string join_key(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

std::string join_index(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

/// "string \"abc\"", "number 5", "array of 2 element(s)": what the user wrote, briefly.
std::string describe(const json& j) {
  constexpr std::size_t kMaxShown = 40;
  auto shown = [&] {
    std::string text = j.dump();
    if (text.size() > kMaxShown) text = text.substr(0, kMaxShown) + "...";
    return text;
  };
  switch (j.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return "boolean " + shown();
    case json::value_t::string:
      return "string " + shown();
    case json::value_t::array:
      return "array of " + std::to_string(j.size()) + " element(s)";
    case json::value_t::object:
      return "object";
    default:
      return "number " + shown();  // integer, unsigned, float
  }
}

std::string list(std::initializer_list<std::string_view> items, std::string_view quote = "") {
  std::string out;
  for (std::string_view item : items) {
    if (!out.empty()) out += ", ";
    out += quote;
    out += item;
    out += quote;
  }
  return out;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1] ? 1 : 0)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

/// The allowed key closest to a misspelt one, if it is close enough to be a likely typo.
std::string_view closest(std::string_view key, std::initializer_list<std::string_view> allowed) {
  std::string_view best;
  std::size_t best_distance = 3;  // more than two edits is a different word, not a typo
  for (std::string_view candidate : allowed) {
    const std::size_t d = edit_distance(key, candidate);
    if (d < best_distance && d < candidate.size()) {
      best = candidate;
      best_distance = d;
    }
  }
  return best;
}

// ---------------------------------------------------------------------------------------------
// Error context: the origin and the overrides, so a failure can say where a value came from.
// ---------------------------------------------------------------------------------------------

class Context {
 public:
  explicit Context(std::string origin) : origin_(std::move(origin)) {}

  const std::string& origin() const { return origin_; }

  /// Remembers that the value at `path` (display form) was written by `set_text`.
  void note_override(std::string path, std::string set_text) {
    overrides_.emplace_back(std::move(path), std::move(set_text));
  }

  /// `also`: a path whose override to name when none wrote `path` (the material that brought
  /// a refused angle).
  [[noreturn]] void fail(const std::string& path, const std::string& what,
                         const std::string& also = "") const {
    std::string message = origin_ + ": ";
    if (!path.empty()) {
      std::string source = source_of(path);
      if (source.empty() && !also.empty()) source = source_of(also);
      message += path + source + ": ";
    }
    throw SceneError(message + what);
  }

 private:
  /// " (from --set ...)" when an override wrote the value at `path`, inside it (an object
  /// given whole), or below it (a key created in it).
  std::string source_of(const std::string& path) const {
    // Latest first: a later --set of the same key is the one that took effect.
    for (auto it = overrides_.rbegin(); it != overrides_.rend(); ++it) {
      if (within(path, it->first) || within(it->first, path)) return " (from " + it->second + ")";
    }
    return {};
  }

  /// Whether display path `inner` is `outer` or lies inside it.
  static bool within(const std::string& inner, const std::string& outer) {
    return inner.compare(0, outer.size(), outer) == 0 &&
           (inner.size() == outer.size() || inner[outer.size()] == '.' ||
            inner[outer.size()] == '[');
  }

  std::string origin_;
  std::vector<std::pair<std::string, std::string>> overrides_;
};

// ---------------------------------------------------------------------------------------------
// Parsing with duplicate-key detection
// ---------------------------------------------------------------------------------------------

/// Parser callback that tracks the key path and rejects a key repeated within one object.
class DuplicateKeyCheck {
 public:
  explicit DuplicateKeyCheck(const Context& ctx) : ctx_(ctx) {}

  bool operator()(int /*depth*/, json::parse_event_t event, json& parsed) {
    using E = json::parse_event_t;
    switch (event) {
      case E::object_start:
        frames_.push_back({false, 0, {}, {}});
        break;
      case E::array_start:
        frames_.push_back({true, 0, {}, {}});
        break;
      case E::key: {
        Frame& top = frames_.back();
        top.key = parsed.get<std::string>();
        if (!top.keys.insert(top.key).second) ctx_.fail(path(), "duplicate key");
        break;
      }
      case E::value:
        element_done();
        break;
      case E::object_end:
      case E::array_end:
        frames_.pop_back();
        element_done();
        break;
    }
    return true;
  }

 private:
  struct Frame {
    bool array;
    std::size_t index;  // arrays: the element being read
    std::string key;    // objects: the key being read
    std::set<std::string> keys;
  };

  void element_done() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }

  std::string path() const {
    std::string p;
    for (const Frame& f : frames_) p = f.array ? join_index(p, f.index) : join_key(p, f.key);
    return p;
  }

  const Context& ctx_;
  std::vector<Frame> frames_;
};

json parse_document(const std::string& text, const Context& ctx) {
  try {
    return json::parse(text, DuplicateKeyCheck(ctx));
  } catch (const json::exception& e) {
    // Syntax errors (parse_error) and numbers too large for a double (out_of_range.406).
    // nlohmann's text is "[json.exception.parse_error.101] parse error at line 3, column 5:
    // syntax error ..."; keep the location and the reason, drop the exception tag.
    std::string what = e.what();
    if (const std::size_t at = what.find(" at line "); at != std::string::npos) {
      what = what.substr(at);
    } else if (const std::size_t tag = what.find("] "); tag != std::string::npos) {
      what = ": " + what.substr(tag + 2);
    }
    throw SceneError(ctx.origin() + ": invalid JSON" + one_line(what));
  }
}

// ---------------------------------------------------------------------------------------------
// --set overrides
// ---------------------------------------------------------------------------------------------

std::string set_text(const Override& o) {
  return "--set " + o.path + "=" + o.value;
}

[[noreturn]] void set_error(const Override& o, const std::string& what) {
  throw SceneError(set_text(o) + ": " + what);
}

/// The dot-separated segments of an override's path ("solids.0.k_ca" -> solids, 0, k_ca).
std::vector<std::string> segments_of(const Override& o) {
  if (o.path.find('[') != std::string::npos) {  // "solids[0].k_ca", as in the error messages
    std::string dotted;
    for (char ch : o.path)
      if (ch == '[')
        dotted += '.';
      else if (ch != ']')
        dotted += ch;
    set_error(o, "an element index is a path segment: write " + dotted + "=" + o.value);
  }
  std::vector<std::string> segments;
  std::size_t begin = 0;
  while (true) {
    const std::size_t dot = o.path.find('.', begin);
    segments.push_back(o.path.substr(begin, dot - begin));
    if (segments.back().empty()) {
      set_error(o, "empty key in \"" + o.path + "\" (expected key.path=value)");
    }
    if (dot == std::string::npos) return segments;
    begin = dot + 1;
  }
}

bool is_index(const std::string& segment) {
  return !segment.empty() && std::all_of(segment.begin(), segment.end(),
                                         [](char ch) { return ch >= '0' && ch <= '9'; });
}

/// Applies one override to the document; returns the display path of the value it set.
std::string apply_override(json& doc, const Override& o) {
  const std::vector<std::string> segments = segments_of(o);
  json* node = &doc;
  std::string display;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const std::string& seg = segments[i];
    const bool last = i + 1 == segments.size();
    if (node->is_object()) {
      display = join_key(display, seg);
      auto it = node->find(seg);
      if (it != node->end()) {
        node = &*it;
        continue;
      }
      // A missing key is created, so overrides can add what the file leaves at its default;
      // the strict conversion afterwards rejects it if the key is unknown.
      if (!last && is_index(segments[i + 1])) {
        set_error(o, display + " does not exist, so it has no element " + segments[i + 1] +
                         " (to add elements, set the whole array: " + display + "=[...])");
      }
      node = &(*node)[seg];
      if (!last) *node = json::object();
    } else if (node->is_array()) {
      if (!is_index(seg)) {
        set_error(o, display + " is an array: expected an element index, got \"" + seg + "\"");
      }
      std::size_t index = 0;
      const std::errc ec = std::from_chars(seg.data(), seg.data() + seg.size(), index).ec;
      // Appending (index == size) is refused too: a half-filled new element would be reported
      // as a missing key of an element the user never meant to add.
      if (ec != std::errc() || index >= node->size()) {
        set_error(o, display + " has " + std::to_string(node->size()) + " element(s)");
      }
      display = join_index(display, index);
      node = &(*node)[index];
    } else {
      set_error(o,
                display + " is " + describe(*node) + ", so it has no key or index \"" + seg + "\"");
    }
  }

  // The value is JSON where it parses ("2", "[0,0.001,0]", "true"), else a string ("abe").
  // A key repeated in an object given whole is refused, as in a scene file.
  const Context value_ctx(set_text(o));
  json value = json::parse(o.value, DuplicateKeyCheck(value_ctx), /*allow_exceptions=*/false);
  *node = value.is_discarded() ? json(o.value) : std::move(value);
  return display;
}

// ---------------------------------------------------------------------------------------------
// Strict conversion
// ---------------------------------------------------------------------------------------------

using Keys = std::initializer_list<std::string_view>;

/// A JSON value with its display path, for messages.
struct Node {
  const json& j;
  std::string path;
  const Context& ctx;

  [[noreturn]] void fail(const std::string& what) const { ctx.fail(path, what); }

  const json* find(std::string_view key) const {
    auto it = j.find(key);
    return it == j.end() ? nullptr : &*it;
  }
  Node child(std::string_view key) const { return {j.at(key), join_key(path, key), ctx}; }
  Node element(std::size_t i) const { return {j.at(i), join_index(path, i), ctx}; }
  /// A key that may be absent, for messages about it.
  std::string key_path(std::string_view key) const { return join_key(path, key); }
};

bool contains(Keys keys, std::string_view key) {
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}

void expect_object(const Node& n) {
  if (!n.j.is_object()) n.fail("expected an object, got " + describe(n.j));
}

/// Rejects keys outside `allowed`, naming the full path and listing what is allowed.
void check_keys(const Node& n, Keys allowed) {
  expect_object(n);
  for (const auto& [key, value] : n.j.items()) {
    if (contains(allowed, key)) continue;
    std::string what = "unknown key (expected one of: " + list(allowed) + ")";
    if (const std::string_view guess = closest(key, allowed); !guess.empty()) {
      what += "; did you mean \"" + std::string(guess) + "\"?";
    }
    n.ctx.fail(n.key_path(key), what);
  }
}

float to_float(const Node& n) {
  if (!n.j.is_number()) n.fail("expected a number, got " + describe(n.j));
  const double d = n.j.get<double>();
  // The core computes in float: a value that overflows float would turn into inf there.
  if (!std::isfinite(static_cast<float>(d))) {
    n.fail("expected a finite number within 32-bit float range, got " + describe(n.j));
  }
  // ... and one too small for float would turn into 0 there, which some keys take silently.
  if (d != 0 && std::abs(d) < double(std::numeric_limits<float>::min())) {
    n.fail(
        "expected 0 or a number within 32-bit float range (magnitude about 1.2e-38 or more), got " +
        describe(n.j));
  }
  return static_cast<float>(d);
}

/// A count (particles, threads): whole and from 0 to `max`; 150.0 is accepted as 150. `zero`
/// says what 0 means, where it means something.
int to_count(const Node& n, int max = std::numeric_limits<int>::max(), const char* zero = "") {
  const std::string expected =
      std::string("expected a whole number from 0") + zero + " to " + std::to_string(max);
  if (!n.j.is_number()) n.fail(expected + ", got " + describe(n.j));
  // Every int is exact in a double, and a value too large for double is out of range anyway.
  const double d = n.j.get<double>();
  if (d != std::floor(d) || d < 0 || d > max) {
    n.fail(expected + ", got " + describe(n.j));
  }
  return static_cast<int>(d);
}

bool to_bool(const Node& n) {
  if (!n.j.is_boolean()) n.fail("expected true or false, got " + describe(n.j));
  return n.j.get<bool>();
}

std::string to_string(const Node& n) {
  if (!n.j.is_string()) n.fail("expected a string, got " + describe(n.j));
  return n.j.get<std::string>();
}

Vec3 to_vec3(const Node& n) {
  if (!n.j.is_array() || n.j.size() != 3) {
    n.fail("expected an array of 3 numbers, got " + describe(n.j));
  }
  return {to_float(n.element(0)), to_float(n.element(1)), to_float(n.element(2))};
}

/// A number, or "auto" which maps to 0 (the config's "choose it for me" value).
float to_float_or_auto(const Node& n) {
  if (n.j.is_string() && n.j.get<std::string>() == "auto") return 0.0f;
  if (!n.j.is_number()) n.fail("expected a number or \"auto\", got " + describe(n.j));
  return to_float(n);
}

template <typename Enum>
using Names = std::initializer_list<std::pair<std::string_view, Enum>>;

template <typename Enum>
Enum to_enum(const Node& n, Names<Enum> names) {
  std::string expected;
  for (const auto& [name, value] : names) {
    if (n.j.is_string() && n.j.get<std::string>() == name) return value;
    expected += (expected.empty() ? "\"" : ", \"") + std::string(name) + "\"";
  }
  n.fail("expected one of " + expected + ", got " + describe(n.j));
}

// Optional keys: `out` keeps its default when the key is absent.
void get(const Node& n, std::string_view key, float& out) {
  if (n.find(key)) out = to_float(n.child(key));
}
void get(const Node& n, std::string_view key, bool& out) {
  if (n.find(key)) out = to_bool(n.child(key));
}
void get(const Node& n, std::string_view key, std::string& out) {
  if (n.find(key)) out = to_string(n.child(key));
}
void get(const Node& n, std::string_view key, Vec3& out) {
  if (n.find(key)) out = to_vec3(n.child(key));
}
void get_count(const Node& n, std::string_view key, int& out,
               int max = std::numeric_limits<int>::max(), const char* zero = "") {
  if (n.find(key)) out = to_count(n.child(key), max, zero);
}
void get_or_auto(const Node& n, std::string_view key, float& out) {
  if (n.find(key)) out = to_float_or_auto(n.child(key));
}
/// An angle [deg] that, where given, must lie in [lo, hi]: the config reads a negative angle
/// as "not given", so one must not get past here.
void get_angle(const Node& n, std::string_view key, float& out, int lo, int hi) {
  if (!n.find(key)) return;
  const Node v = n.child(key);
  const float angle = to_float(v);
  if (!(angle >= float(lo) && angle <= float(hi))) {
    v.fail("expected an angle from " + std::to_string(lo) + " to " + std::to_string(hi) +
           " degrees, got " + describe(v.j));
  }
  out = angle;
}
template <typename Enum>
void get_enum(const Node& n, std::string_view key, Enum& out, Names<Enum> names) {
  if (n.find(key)) out = to_enum(n.child(key), names);
}

/// Calls `read(element)` for each element of the array at `key`, if present.
template <typename Read>
void for_each_element(const Node& n, std::string_view key, Read&& read) {
  if (!n.find(key)) return;
  const Node array = n.child(key);
  if (!array.j.is_array()) array.fail("expected an array, got " + describe(array.j));
  for (std::size_t i = 0; i < array.j.size(); ++i) read(array.element(i));
}

// --- sections ------------------------------------------------------------------------------

SimulationConfig read_simulation(const Node& n) {
  check_keys(n, {"particle_spacing", "duration", "time_step", "cfl", "gravity", "threads",
                 "settle_time", "settle_damping"});
  SimulationConfig s;
  get(n, "particle_spacing", s.particle_spacing);
  get(n, "duration", s.duration);
  get_or_auto(n, "time_step", s.time_step);
  get(n, "cfl", s.cfl);
  get(n, "gravity", s.gravity);
  get_count(n, "threads", s.threads, kMaxThreads, " (all hardware threads)");
  get(n, "settle_time", s.settle_time);
  get_or_auto(n, "settle_damping", s.settle_damping);
  return s;
}

FluidConfig read_fluid(const Node& n) {
  check_keys(n, {"liquid", "density", "surface_tension", "viscosity", "artificial_viscosity",
                 "sound_speed", "cohesion", "cohesion_range", "curvature", "xsph"});
  FluidConfig f;
  get_enum(n, "liquid", f.liquid,
           {{"cohesive", LiquidModel::kCohesive},
            {"relaxing", LiquidModel::kRelaxing},
            {"long_range", LiquidModel::kLongRange}});
  f = named_liquid(f.liquid);  // its weights, unless given
  get(n, "density", f.density);
  get(n, "surface_tension", f.surface_tension);
  get(n, "viscosity", f.viscosity);
  get(n, "artificial_viscosity", f.artificial_viscosity);
  get_or_auto(n, "sound_speed", f.sound_speed);
  get(n, "cohesion", f.cohesion);
  get(n, "cohesion_range", f.cohesion_range);
  get(n, "curvature", f.curvature);
  get(n, "xsph", f.xsph);
  return f;
}

WettingConfig read_wetting(const Node& n) {
  check_keys(n, {"model", "contact_angle_deg", "hysteresis_deg", "advancing_deg", "receding_deg",
                 "material", "k_ift", "c", "k_ca", "band", "beta", "colour"});
  WettingConfig w;
  get_enum(n, "model", w.model,
           {{"abe", WettingModel::kAbe},
            {"akinci", WettingModel::kAkinci},
            {"none", WettingModel::kNone}});
  get(n, "k_ift", w.k_ift);
  get(n, "c", w.c);
  get(n, "k_ca", w.k_ca);
  get(n, "band", w.band);
  get(n, "beta", w.beta);
  get(n, "colour", w.colour);
  get(n, "material", w.material);
  for (const char* key : kRawWettingKeys)
    if (n.find(key)) w.raw_given.push_back({key, raw_wetting_value(w, key)});
  get_angle(n, "contact_angle_deg", w.contact_angle_deg, 0, 180);
  // 90 at most, as calibration::resolve_degrees takes it (no kinetic term holds near that)
  get_angle(n, "hysteresis_deg", w.hysteresis_deg, 0, 90);

  // Advancing/receding is another way to state (angle, hysteresis). The config keeps only the
  // latter pair, so inconsistent or partial input has to be caught here: afterwards a negative
  // hysteresis would read as "not given".
  const bool has_advancing = n.find("advancing_deg") != nullptr;
  const bool has_receding = n.find("receding_deg") != nullptr;
  if (has_advancing != has_receding) {
    n.ctx.fail(n.key_path(has_advancing ? "advancing_deg" : "receding_deg"),
               "advancing_deg and receding_deg must be given together");
  }
  if (has_advancing) {
    if (n.find("hysteresis_deg")) {
      n.ctx.fail(n.key_path("hysteresis_deg"),
                 "give hysteresis_deg or advancing_deg/receding_deg, not both");
    }
    const Node adv = n.child("advancing_deg");
    const Node rec = n.child("receding_deg");
    const float advancing = to_float(adv);
    const float receding = to_float(rec);
    if (advancing < 0 || advancing > 180)
      adv.fail("expected an angle from 0 to 180 degrees, got " + describe(adv.j));
    if (receding < 0 || receding > 180)
      rec.fail("expected an angle from 0 to 180 degrees, got " + describe(rec.j));
    if (advancing < receding) {
      adv.fail("must be >= receding_deg (" + describe(adv.j) + " < " + describe(rec.j) + ")");
    }
    if (advancing - receding > 90) {
      adv.fail("at most 90 degrees above receding_deg (the hysteresis asked), got " +
               describe(adv.j) + " against " + describe(rec.j));
    }
    if (!n.find("contact_angle_deg")) w.contact_angle_deg = 0.5f * (advancing + receding);
    w.hysteresis_deg = advancing - receding;
  }
  return w;
}

std::string resolve(const std::string& base_dir, const std::string& file) {
  const std::filesystem::path p(file);
  if (p.is_absolute() || base_dir.empty()) return p.lexically_normal().string();
  return (std::filesystem::path(base_dir) / p).lexically_normal().string();
}

SolidConfig read_solid(const Node& n, const std::string& base_dir) {
  expect_object(n);
  SolidConfig s;
  get(n, "name", s.name);
  get_enum(n, "shape", s.shape,
           {{"plane", SolidShape::kPlane}, {"box", SolidShape::kBox}, {"mesh", SolidShape::kMesh}});

  // Each shape has its own geometry keys. A key of another shape is reported as such: it
  // usually means the shape is wrong (a box given with "point"/"normal"), not the key.
  const Keys plane_keys = {"point", "normal", "half_size"};
  const Keys box_keys = {"min", "max"};
  const Keys mesh_keys = {"file"};
  const char* shape_name = s.shape == SolidShape::kPlane ? "plane"
                           : s.shape == SolidShape::kBox ? "box"
                                                         : "mesh";
  const Keys own = s.shape == SolidShape::kPlane ? plane_keys
                   : s.shape == SolidShape::kBox ? box_keys
                                                 : mesh_keys;
  for (const auto& [key, value] : n.j.items()) {
    const bool geometry =
        contains(plane_keys, key) || contains(box_keys, key) || contains(mesh_keys, key);
    if (geometry && !contains(own, key)) {
      n.ctx.fail(n.key_path(key), std::string("not used by shape \"") + shape_name +
                                      "\" (its geometry keys: " + list(own) + ")");
    }
  }
  switch (s.shape) {
    case SolidShape::kPlane:
      check_keys(n, {"name", "shape", "tilt_deg", "wetting", "point", "normal", "half_size"});
      get(n, "point", s.point);
      get(n, "normal", s.normal);
      get(n, "half_size", s.half_size);
      break;
    case SolidShape::kBox:
      check_keys(n, {"name", "shape", "tilt_deg", "wetting", "min", "max"});
      for (const char* key : {"min", "max"}) {
        if (!n.find(key)) n.ctx.fail(n.key_path(key), "required for shape \"box\"");
      }
      get(n, "min", s.min);
      get(n, "max", s.max);
      break;
    case SolidShape::kMesh: {
      check_keys(n, {"name", "shape", "tilt_deg", "wetting", "file"});
      if (!n.find("file")) n.ctx.fail(n.key_path("file"), "required for shape \"mesh\"");
      const Node file = n.child("file");
      s.file = to_string(file);
      try {
        s.triangles = load_obj_triangles(resolve(base_dir, s.file));
      } catch (const SceneError& e) {
        file.fail(std::string("cannot load mesh: ") + e.what());
      }
      break;
    }
  }
  get(n, "tilt_deg", s.tilt_deg);
  if (n.find("wetting")) s.wetting = read_wetting(n.child("wetting"));
  return s;
}

DropConfig read_drop(const Node& n) {
  check_keys(n, {"center", "radius", "particles", "velocity", "cap_angle_deg"});
  // radius and particles are alternatives (DESIGN.md §3); with both, one would be ignored.
  if (n.find("radius") && n.find("particles")) n.fail("give radius or particles, not both");
  DropConfig d;
  get(n, "center", d.center);
  get(n, "radius", d.radius);
  get_count(n, "particles", d.particles);
  get(n, "velocity", d.velocity);
  get_angle(n, "cap_angle_deg", d.cap_angle_deg, 10, 170);
  return d;
}

ForceConfig read_force(const Node& n) {
  check_keys(n, {"acceleration", "start", "end"});
  ForceConfig f;
  get(n, "acceleration", f.acceleration);
  get(n, "start", f.start);
  get(n, "end", f.end);
  return f;
}

OutputConfig read_output(const Node& n) {
  check_keys(n, {"every", "vtk", "pov", "mesh"});
  OutputConfig o;
  get(n, "every", o.every);
  get(n, "vtk", o.vtk);
  get(n, "pov", o.pov);
  get_enum(n, "mesh", o.mesh,
           {{"none", MeshFormat::kNone}, {"obj", MeshFormat::kObj}, {"ply", MeshFormat::kPly}});
  return o;
}

SceneConfig read_scene(const Node& root, const std::string& base_dir) {
  check_keys(root, {"name", "simulation", "fluid", "solids", "drops", "forces", "output"});
  SceneConfig scene;
  get(root, "name", scene.name);
  if (root.find("simulation")) scene.simulation = read_simulation(root.child("simulation"));
  if (root.find("fluid")) scene.fluid = read_fluid(root.child("fluid"));
  for_each_element(root, "solids",
                   [&](const Node& e) { scene.solids.push_back(read_solid(e, base_dir)); });
  for_each_element(root, "drops", [&](const Node& e) { scene.drops.push_back(read_drop(e)); });
  for_each_element(root, "forces", [&](const Node& e) { scene.forces.push_back(read_force(e)); });
  if (root.find("output")) scene.output = read_output(root.child("output"));
  if (scene.drops.empty()) root.ctx.fail("drops", "at least one drop is required");
  return scene;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Public API
// ---------------------------------------------------------------------------------------------

Override parse_override(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw SceneError("--set " + text + ": expected key.path=value");
  }
  Override o{text.substr(0, eq), text.substr(eq + 1)};
  segments_of(o);  // reports an empty segment now rather than when the scene is read
  return o;
}

SceneConfig parse_scene(const std::string& json_text, const std::string& origin,
                        const std::string& base_dir, const std::vector<Override>& overrides) {
  Context ctx(origin);
  json doc = parse_document(json_text, ctx);
  if (!doc.is_object()) {
    throw SceneError(origin + ": expected a JSON object at the top level, got " + describe(doc));
  }
  for (const Override& o : overrides) ctx.note_override(apply_override(doc, o), set_text(o));

  SceneConfig scene = read_scene(Node{doc, "", ctx}, base_dir);
  if (const std::string problem = one_line(validate(scene)); !problem.empty()) {
    // validate() names the key first ("simulation.duration: must be ..."): through the
    // context, a value an override wrote says so.
    const std::size_t colon = problem.find(": ");
    const std::string key = colon == std::string::npos ? "" : problem.substr(0, colon);
    // A value a material brought names the override that set the material.
    const std::string material =
        problem.find("(material '") == std::string::npos || key.rfind('.') == std::string::npos
            ? ""
            : key.substr(0, key.rfind('.')) + ".material";
    if (!key.empty() && key.find(' ') == std::string::npos)
      ctx.fail(key, problem.substr(colon + 2), material);
    throw SceneError(origin + ": " + problem);
  }
  return scene;
}

std::string read_scene_text(const std::string& path) {
  // A directory opens as a stream on Linux and would read as empty: "invalid JSON" misleads.
  if (std::filesystem::is_directory(path)) {
    throw SceneError(path + ": cannot open scene file: " + std::strerror(EISDIR));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path + ": cannot open scene file: " + std::strerror(errno));
  std::string text;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, std::size_t(in.gcount()));
    if (text.size() > kMaxSceneBytes) {
      throw SceneError(path + ": not a scene file: more than " +
                       std::to_string(kMaxSceneBytes >> 20) + " MiB");
    }
  }
  if (in.bad()) throw SceneError(path + ": cannot read scene file: " + std::strerror(errno));
  return text;
}

SceneConfig load_scene(const std::string& path, const std::vector<Override>& overrides) {
  return parse_scene(read_scene_text(path), path,
                     std::filesystem::path(path).parent_path().string(), overrides);
}

std::vector<Triangle> load_obj_triangles(const std::string& path) {
  // A FIFO or device (e.g. "file": "/dev/zero") would be read forever: regular files only.
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec)) {
    throw SceneError(path + ": cannot open: not a regular file");
  }
  std::ifstream in(path);
  if (!in) throw SceneError(path + ": cannot open: " + std::strerror(errno));
  return parse_obj_triangles(in, path);
}

std::vector<Triangle> parse_obj_triangles(std::istream& raw, const std::string& path) {
  // Only the records we use go to tinyobjloader: positions, texture coordinates and normals
  // (faces may index them) and faces, on lines of printable ASCII. Everything else (groups,
  // smoothing, materials, vertex weights, curves) is ignored anyway, and tinyobjloader's
  // vertex-weight parser converts an out-of-range number to int, undefined behaviour the fuzzer
  // reached directly and through a smoothing-group line (fuzz/regressions/obj/).
  std::string kept, line;
  while (std::getline(raw, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const bool printable = std::all_of(
        line.begin(), line.end(), [](char ch) { return ch == '\t' || (ch >= 0x20 && ch <= 0x7e); });
    const std::size_t a = line.find_first_not_of(" \t");
    if (!printable || a == std::string::npos) continue;
    const std::size_t b = line.find_first_of(" \t", a);
    const std::string_view key(line.data() + a, (b == std::string::npos ? line.size() : b) - a);
    if (key == "v" || key == "vt" || key == "vn" || key == "f") kept.append(line).push_back('\n');
  }
  std::istringstream in(kept);
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  // No material reader: only positions matter, so `mtllib` files are not even opened.
  if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, /*readMatFn=*/nullptr,
                        /*triangulate=*/true)) {
    throw SceneError(path + ": cannot parse OBJ: " + one_line(err.empty() ? "unknown error" : err));
  }

  const std::size_t vertex_count = attrib.vertices.size() / 3;
  auto vertex = [&](const tinyobj::index_t& index) {
    // tinyobjloader resolves negative (relative) indices but does not bound-check them.
    if (index.vertex_index < 0 || static_cast<std::size_t>(index.vertex_index) >= vertex_count) {
      throw SceneError(path + ": a face refers to vertex " +
                       std::to_string(index.vertex_index + 1) + " but the file has " +
                       std::to_string(vertex_count));
    }
    const std::size_t k = 3 * static_cast<std::size_t>(index.vertex_index);
    const Vec3 v{attrib.vertices[k], attrib.vertices[k + 1], attrib.vertices[k + 2]};
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
      throw SceneError(path + ": vertex " + std::to_string(index.vertex_index + 1) +
                       " is not finite");
    }
    return v;
  };

  std::vector<Triangle> triangles;
  for (const tinyobj::shape_t& shape : shapes) {
    const std::vector<tinyobj::index_t>& indices = shape.mesh.indices;
    std::size_t first = 0;
    for (const unsigned char corners : shape.mesh.num_face_vertices) {
      // Triangulation leaves only triangles; anything else is a face we cannot sample.
      if (corners != 3) {
        throw SceneError(path + ": a face with " + std::to_string(corners) +
                         " corners could not be triangulated");
      }
      triangles.push_back(
          {vertex(indices[first]), vertex(indices[first + 1]), vertex(indices[first + 2])});
      first += 3;
    }
  }
  if (triangles.empty()) throw SceneError(path + ": no triangles (the mesh has no faces)");
  return triangles;
}

}  // namespace shizuku::io
