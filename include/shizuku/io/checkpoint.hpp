// Checkpoints: the full state of a run in one binary file, written atomically (temporary file,
// fsync, rename, fsync of the directory) and checked on reading (magic, version, length,
// CRC-32), so a killed run leaves either the previous checkpoint or the new one, and a corrupt
// or truncated file is rejected with a message instead of being half-loaded.
//
// Layout (little-endian, as the machine writes it; an endianness marker is checked):
//   0   8  magic "SHZKCKPT"
//   8   4  format version (kCheckpointVersion)
//   12  4  endianness marker 0x01020304
//   16  8  payload length in bytes
//   24  4  CRC-32 (IEEE) of the payload
//   28  4  CRC-32 of bytes 0..27
//   32  .. payload: the scene (text, origin, base directory, overrides), the run loop's state
//          (JSON text), metrics.csv so far, a fingerprint of the world's constants and
//          boundary, and the WorldState.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "shizuku/io/scene_reader.hpp"
#include "shizuku/world.hpp"

namespace shizuku::io {

// 2: wetting.colour; 3: metrics.csv's young_laplace_angle column; 4: wetting.raw_given
inline constexpr std::uint32_t kCheckpointVersion = 4;

/// A checkpoint that cannot be used. what() is one line naming the file and the problem.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Checkpoint {
  std::string scene_text;           ///< the scene file as read (before overrides)
  std::string scene_origin;         ///< its path, for messages
  std::string base_dir;             ///< where its mesh files are resolved (absolute)
  std::vector<Override> overrides;  ///< the --set overrides, in order
  std::string run_json;             ///< the run loop's own state (the CLI's business)
  std::string metrics_csv;          ///< metrics.csv content up to this state
  std::uint64_t fingerprint = 0;    ///< world_fingerprint() of the world it was saved from
  WorldState state;
};

/// Serialises and writes `ck` to `path` atomically. Throws std::runtime_error on I/O errors.
void write_checkpoint(const std::string& path, const Checkpoint& ck);

/// Reads and verifies a checkpoint. Throws CheckpointError (nothing is returned half-read).
Checkpoint read_checkpoint(const std::string& path);

/// The same from bytes in memory (`origin` names them in messages); used by tests and fuzzing.
Checkpoint parse_checkpoint(const std::string& bytes, const std::string& origin);
std::string serialize_checkpoint(const Checkpoint& ck);

/// FNV-1a hash of the world's constants and boundary particles: a resumed world must match the
/// one that was saved (the same scene, meshes and build), or its state would mean something else.
std::uint64_t world_fingerprint(const World& world);

/// FNV-1a hash of the fluid state (positions, velocities, ids) and the time: equal hashes mean
/// bitwise equal runs (summary.json "state_hash").
std::uint64_t state_hash(const World& world);

/// 16 lower-case hex digits.
std::string hex64(std::uint64_t v);

}  // namespace shizuku::io
