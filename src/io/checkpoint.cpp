// Checkpoint files (include/shizuku/io/checkpoint.hpp has the layout).
#include "shizuku/io/checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <type_traits>

#include "shizuku/io/results.hpp"

namespace shizuku::io {
namespace {

constexpr char kMagic[8] = {'S', 'H', 'Z', 'K', 'C', 'K', 'P', 'T'};
constexpr std::uint32_t kEndianMarker = 0x01020304u;
constexpr std::size_t kHeaderBytes = 32;

// The number of fields of an aggregate: the most initialisers T{...} takes. (A size check alone
// misses a field that fits in padding: a bool or a ninth float before WettingConfig's string.)
struct AnyField {
  template <class U>
  operator U() const;  // NOLINT(google-explicit-constructor): converts to any field's type
};
template <class T, class... Fields>
constexpr std::size_t field_count() {
  if constexpr (requires { T{Fields{}..., AnyField{}}; })
    return field_count<T, Fields..., AnyField>();
  else
    return sizeof...(Fields);
}

// The serialiser below writes these structs field by field; a new field must be added there.
static_assert(field_count<DropConfig>() == 5 && sizeof(DropConfig) == 36,
              "DropConfig changed: update checkpoint.cpp");
static_assert(field_count<WettingConfig>() == 11 &&
                  sizeof(WettingConfig) ==
                      40 + sizeof(std::string) + sizeof(std::vector<WettingConfig::Given>),
              "WettingConfig changed: update checkpoint.cpp");
static_assert(sizeof(Vec3) == 12);  // not an aggregate (constructors): three floats, no padding

constexpr std::array<std::uint32_t, 256> make_crc_table() {
  std::array<std::uint32_t, 256> t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    t[i] = c;
  }
  return t;
}
constexpr auto kCrcTable = make_crc_table();

std::uint32_t crc32(const char* data, std::size_t n) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i)
    c = kCrcTable[(c ^ static_cast<unsigned char>(data[i])) & 0xFFu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

struct Fnv {
  std::uint64_t h = 0xcbf29ce484222325ull;
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) {
      h ^= c[i];
      h *= 0x100000001b3ull;
    }
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    const std::uint64_t n = v.size();
    bytes(&n, sizeof n);
    bytes(v.data(), v.size() * sizeof(T));
  }
  template <class T>
  void pod(const T& v) {
    bytes(&v, sizeof v);
  }
};

class Writer {
 public:
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void str(const std::string& s) {
    pod<std::uint64_t>(s.size());
    out_ += s;
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    pod<std::uint64_t>(v.size());
    out_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  std::string& out() { return out_; }

 private:
  std::string out_;
};

class Reader {
 public:
  Reader(const std::string& data, std::size_t pos, const std::string& origin)
      : d_(data), pos_(pos), origin_(origin) {}
  template <class T>
  T pod(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, d_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return v;
  }
  std::string str(const char* what) {
    const auto n = pod<std::uint64_t>(what);
    need(n, what);
    std::string s = d_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  template <class T>
  std::vector<T> vec(const char* what) {
    const auto n = pod<std::uint64_t>(what);
    // The length is checked against the bytes left before anything is allocated.
    if (n > (d_.size() - pos_) / sizeof(T)) fail(std::string(what) + ": length out of range");
    std::vector<T> v(n);
    std::memcpy(v.data(), d_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
    return v;
  }
  void finish() {
    if (pos_ != d_.size())
      fail(std::to_string(d_.size() - pos_) + " unexpected trailing bytes in the payload");
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw CheckpointError(origin_ + ": corrupt checkpoint: " + what);
  }

 private:
  void need(std::uint64_t n, const char* what) const {
    if (n > d_.size() - pos_) fail(std::string("truncated in ") + what);
  }
  const std::string& d_;
  std::size_t pos_;
  const std::string& origin_;
};

void put(Writer& w, Vec3 v) {
  w.pod(v.x);
  w.pod(v.y);
  w.pod(v.z);
}
Vec3 get_vec3(Reader& r, const char* what) {
  Vec3 v;
  v.x = r.pod<float>(what);
  v.y = r.pod<float>(what);
  v.z = r.pod<float>(what);
  return v;
}

void put(Writer& w, const WettingConfig& c) {
  w.pod(static_cast<std::uint8_t>(c.model));
  for (float v :
       {c.k_ift, c.c, c.k_ca, c.band, c.beta, c.colour, c.contact_angle_deg, c.hysteresis_deg})
    w.pod(v);
  w.str(c.material);
  w.pod(static_cast<std::uint32_t>(c.raw_given.size()));
  for (const WettingConfig::Given& g : c.raw_given) {
    w.str(g.key);
    w.pod(g.value);
  }
}
WettingConfig get_wetting(Reader& r) {
  WettingConfig c;
  const auto m = r.pod<std::uint8_t>("wetting.model");
  if (m > static_cast<std::uint8_t>(WettingModel::kNone)) r.fail("wetting.model out of range");
  c.model = static_cast<WettingModel>(m);
  for (float* v : {&c.k_ift, &c.c, &c.k_ca, &c.band, &c.beta, &c.colour, &c.contact_angle_deg,
                   &c.hysteresis_deg})
    *v = r.pod<float>("wetting");
  c.material = r.str("wetting.material");
  const auto keys = r.pod<std::uint32_t>("wetting.raw_given");
  if (keys > std::size(kRawWettingKeys))
    r.fail("wetting.raw_given: more constants than a scene can give");
  for (std::uint32_t k = 0; k < keys; ++k) {
    WettingConfig::Given g;
    g.key = r.str("wetting.raw_given");
    g.value = r.pod<float>("wetting.raw_given");
    c.raw_given.push_back(std::move(g));
  }
  return c;
}

void put(Writer& w, const DropConfig& d) {
  put(w, d.center);
  w.pod(d.radius);
  w.pod(static_cast<std::int32_t>(d.particles));
  put(w, d.velocity);
  w.pod(d.cap_angle_deg);
}
DropConfig get_drop(Reader& r) {
  DropConfig d;
  d.center = get_vec3(r, "drop.center");
  d.radius = r.pod<float>("drop.radius");
  d.particles = r.pod<std::int32_t>("drop.particles");
  d.velocity = get_vec3(r, "drop.velocity");
  d.cap_angle_deg = r.pod<float>("drop.cap_angle_deg");
  return d;
}

void fsync_directory(const std::string& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;  // best effort: the rename itself is already atomic
  (void)::fsync(fd);
  ::close(fd);
}

}  // namespace

std::string serialize_checkpoint(const Checkpoint& ck) {
  Writer p;
  p.str(ck.scene_text);
  p.str(ck.scene_origin);
  p.str(ck.base_dir);
  p.pod<std::uint64_t>(ck.overrides.size());
  for (const Override& o : ck.overrides) {
    p.str(o.path);
    p.str(o.value);
  }
  p.str(ck.run_json);
  p.str(ck.metrics_csv);
  p.pod(ck.fingerprint);
  const WorldState& s = ck.state;
  p.vec(s.x);
  p.vec(s.y);
  p.vec(s.z);
  p.vec(s.vx);
  p.vec(s.vy);
  p.vec(s.vz);
  p.vec(s.id);
  p.pod(s.time);
  p.pod(s.steps);
  p.pod(s.last_dt);
  p.pod(s.max_speed);
  p.pod(s.max_accel);
  put(p, s.user_acceleration);
  put(p, s.gravity);
  p.pod(s.next_id);
  put(p, s.domain_lo);
  put(p, s.domain_hi);
  p.pod<std::uint64_t>(s.wetting.size());
  for (const WettingConfig& w : s.wetting) put(p, w);
  p.pod<std::uint64_t>(s.drops.size());
  for (const DropConfig& d : s.drops) put(p, d);

  const std::string& payload = p.out();
  Writer h;
  h.out().append(kMagic, sizeof kMagic);
  h.pod(kCheckpointVersion);
  h.pod(kEndianMarker);
  h.pod<std::uint64_t>(payload.size());
  h.pod(crc32(payload.data(), payload.size()));
  h.pod(crc32(h.out().data(), h.out().size()));
  return h.out() + payload;
}

Checkpoint parse_checkpoint(const std::string& bytes, const std::string& origin) {
  auto fail = [&](const std::string& what) -> void { throw CheckpointError(origin + ": " + what); };
  if (bytes.size() < kHeaderBytes) {
    fail(bytes.size() >= sizeof kMagic && std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0
             ? "not a Shizuku checkpoint"
             : "truncated checkpoint: " + std::to_string(bytes.size()) +
                   " bytes, shorter than the header");
  }
  if (std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) fail("not a Shizuku checkpoint");
  Reader h(bytes, sizeof kMagic, origin);
  const auto version = h.pod<std::uint32_t>("header");
  const auto marker = h.pod<std::uint32_t>("header");
  const auto length = h.pod<std::uint64_t>("header");
  const auto crc = h.pod<std::uint32_t>("header");
  const auto header_crc = h.pod<std::uint32_t>("header");
  if (header_crc != crc32(bytes.data(), kHeaderBytes - 4))
    fail("corrupt checkpoint: header checksum mismatch");
  if (marker != kEndianMarker) fail("checkpoint written on a machine of other byte order");
  if (version != kCheckpointVersion)
    fail("checkpoint format version " + std::to_string(version) + ", this build reads version " +
         std::to_string(kCheckpointVersion));
  if (bytes.size() - kHeaderBytes != length)
    fail("truncated checkpoint: the header announces " + std::to_string(length) +
         " payload bytes, the file has " + std::to_string(bytes.size() - kHeaderBytes));
  if (crc32(bytes.data() + kHeaderBytes, length) != crc)
    fail("corrupt checkpoint: payload checksum mismatch");

  Reader r(bytes, kHeaderBytes, origin);
  Checkpoint ck;
  ck.scene_text = r.str("scene");
  ck.scene_origin = r.str("scene origin");
  ck.base_dir = r.str("base dir");
  const auto n_over = r.pod<std::uint64_t>("overrides");
  if (n_over > bytes.size()) r.fail("overrides: count out of range");
  for (std::uint64_t i = 0; i < n_over; ++i) {
    Override o;
    o.path = r.str("override");
    o.value = r.str("override");
    ck.overrides.push_back(std::move(o));
  }
  ck.run_json = r.str("run state");
  ck.metrics_csv = r.str("metrics");
  ck.fingerprint = r.pod<std::uint64_t>("fingerprint");
  WorldState& s = ck.state;
  s.x = r.vec<float>("x");
  s.y = r.vec<float>("y");
  s.z = r.vec<float>("z");
  s.vx = r.vec<float>("vx");
  s.vy = r.vec<float>("vy");
  s.vz = r.vec<float>("vz");
  s.id = r.vec<uint32_t>("id");
  s.time = r.pod<double>("time");
  s.steps = r.pod<std::int64_t>("steps");
  s.last_dt = r.pod<double>("last_dt");
  s.max_speed = r.pod<float>("max_speed");
  s.max_accel = r.pod<float>("max_accel");
  s.user_acceleration = get_vec3(r, "user_acceleration");
  s.gravity = get_vec3(r, "gravity");
  s.next_id = r.pod<std::uint32_t>("next_id");
  s.domain_lo = get_vec3(r, "domain");
  s.domain_hi = get_vec3(r, "domain");
  const auto n_wet = r.pod<std::uint64_t>("wetting");
  if (n_wet > bytes.size()) r.fail("wetting: count out of range");
  for (std::uint64_t i = 0; i < n_wet; ++i) s.wetting.push_back(get_wetting(r));
  const auto n_drops = r.pod<std::uint64_t>("drops");
  if (n_drops > bytes.size()) r.fail("drops: count out of range");
  for (std::uint64_t i = 0; i < n_drops; ++i) s.drops.push_back(get_drop(r));
  r.finish();
  const std::size_t n = s.x.size();
  if (s.y.size() != n || s.z.size() != n || s.vx.size() != n || s.vy.size() != n ||
      s.vz.size() != n || s.id.size() != n)
    r.fail("particle arrays differ in length");
  return ck;
}

void write_checkpoint(const std::string& path, const Checkpoint& ck) {
  write_file_atomic(path, serialize_checkpoint(ck));
  fsync_directory(std::filesystem::path(path).parent_path().string());
}

Checkpoint read_checkpoint(const std::string& path) {
  // Regular files only, read to their size: a device (/dev/zero) or FIFO would be read without
  // end, and a directory opens as an empty stream.
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    throw CheckpointError(path + ": cannot open checkpoint: not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError(path + ": cannot open checkpoint: " + std::strerror(errno));
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw CheckpointError(path + ": cannot read checkpoint: " + ec.message());
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  if (in.bad() || static_cast<std::uintmax_t>(in.gcount()) != size)
    throw CheckpointError(path + ": cannot read checkpoint: read " + std::to_string(in.gcount()) +
                          " of " + std::to_string(size) + " bytes");
  return parse_checkpoint(text, path);
}

std::uint64_t world_fingerprint(const World& world) {
  const Constants& k = world.constants();
  Fnv f;
  for (float v : {k.spacing, k.h, k.mass, k.boundary_spacing, k.rho0, k.sound_speed, k.stiffness,
                  k.cohesion_pressure, k.adhesion_pressure, k.capillary_dt, k.viscous_dt})
    f.pod(v);
  const BoundaryParticles& b = world.boundary();
  f.vec(b.x);
  f.vec(b.y);
  f.vec(b.z);
  f.vec(b.psi);
  return f.h;
}

std::uint64_t state_hash(const World& world) {
  const FluidParticles& p = world.fluid();
  Fnv f;
  f.vec(p.x);
  f.vec(p.y);
  f.vec(p.z);
  f.vec(p.vx);
  f.vec(p.vy);
  f.vec(p.vz);
  f.vec(p.id);
  f.pod(world.time());
  f.pod(world.steps());
  return f.h;
}

std::string hex64(std::uint64_t v) {
  char buf[17];
  for (int i = 15; i >= 0; --i) {
    buf[i] = "0123456789abcdef"[v & 0xF];
    v >>= 4;
  }
  buf[16] = 0;
  return buf;
}

}  // namespace shizuku::io
