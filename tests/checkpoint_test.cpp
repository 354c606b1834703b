// World::save_state / restore_state and checkpoint files: a resumed world continues bitwise as
// the uninterrupted one; a truncated or corrupt file is rejected, never half-loaded.
#include "shizuku/io/checkpoint.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "drop_fixture.hpp"

namespace shizuku {
namespace {

namespace fs = std::filesystem;

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

void expect_same_fluid(const World& a, const World& b) {
  const FluidParticles &p = a.fluid(), &q = b.fluid();
  EXPECT_TRUE(same_bits(p.x, q.x) && same_bits(p.y, q.y) && same_bits(p.z, q.z));
  EXPECT_TRUE(same_bits(p.vx, q.vx) && same_bits(p.vy, q.vy) && same_bits(p.vz, q.vz));
  EXPECT_TRUE(same_bits(p.id, q.id));
  EXPECT_EQ(a.time(), b.time());
  EXPECT_EQ(a.steps(), b.steps());
  EXPECT_EQ(a.next_dt(), b.next_dt());
  EXPECT_EQ(io::state_hash(a), io::state_hash(b));
}

SceneConfig pushed_drop() {
  return testing::pushed_drop(150);
}

/// The live edits a viewer or the rain soak makes: all of them must survive a checkpoint.
void edit(World& w) {
  DropConfig d;
  d.particles = 40;
  d.center = {1.2e-3f, 1.6e-3f, 0};
  d.velocity = {0, -0.05f, 0};
  w.add_drop(d);
  w.set_gravity({0.5f, -9.0f, 0});
  w.set_user_acceleration({0, 0, 0.3f});
  WettingConfig wet = w.scene().solids[0].wetting;
  wet.k_ca = 1.0f;
  wet.raw_given = {{"k_ift", 0.25f}, {"c", 3.0f}};  // what the scene gave, for the run's notes
  w.set_wetting(0, wet);
}

TEST(Checkpoint, ResumedWorldIsBitwiseIdenticalToUninterrupted) {
  const SceneConfig sc = pushed_drop();
  World straight(sc);
  World first(sc);
  for (int i = 0; i < 120; ++i) {
    straight.step();
    first.step();
  }
  edit(straight);
  edit(first);
  for (int i = 0; i < 60; ++i) {
    straight.step();
    first.step();
  }
  // Through the file format, into a world built afresh from the scene.
  io::Checkpoint ck;
  ck.state = first.save_state();
  ck.fingerprint = io::world_fingerprint(first);
  const io::Checkpoint back = io::parse_checkpoint(io::serialize_checkpoint(ck), "memory");
  World resumed(sc);
  EXPECT_EQ(io::world_fingerprint(resumed), back.fingerprint);
  resumed.restore_state(back.state);
  EXPECT_EQ(resumed.fluid().size(), straight.fluid().size());
  for (int i = 0; i < 150; ++i) {
    straight.step();
    resumed.step();
  }
  expect_same_fluid(straight, resumed);
  EXPECT_EQ(resumed.scene().simulation.gravity.x, 0.5f);
  EXPECT_EQ(resumed.scene().solids[0].wetting.k_ca, 1.0f);
  const auto& raw = resumed.scene().solids[0].wetting.raw_given;
  ASSERT_EQ(raw.size(), 2u);
  EXPECT_EQ(raw[1].key, "c");
  EXPECT_EQ(raw[1].value, 3.0f);
  EXPECT_EQ(resumed.scene().drops.size(), 2u);
}

TEST(Checkpoint, RestoreRefusesAStateOfAnotherShape) {
  World w(pushed_drop());
  WorldState s = w.save_state();
  s.vx.pop_back();
  EXPECT_THROW(w.restore_state(s), std::invalid_argument);
  s = w.save_state();
  s.wetting.push_back({});
  EXPECT_THROW(w.restore_state(s), std::invalid_argument);
  EXPECT_EQ(w.fluid().size(), 150u);  // unchanged
}

TEST(Checkpoint, TruncatedOrCorruptFilesAreRejected) {
  World w(pushed_drop());
  for (int i = 0; i < 10; ++i) w.step();
  io::Checkpoint ck;
  ck.scene_text = "{}";
  ck.metrics_csv = "time\n0\n";
  ck.state = w.save_state();
  const std::string good = io::serialize_checkpoint(ck);
  EXPECT_NO_THROW(io::parse_checkpoint(good, "good"));
  for (std::size_t len : {std::size_t(0), std::size_t(7), std::size_t(31), std::size_t(32),
                          good.size() / 2, good.size() - 1}) {
    try {
      io::parse_checkpoint(good.substr(0, len), "cut");
      ADD_FAILURE() << "accepted a checkpoint cut to " << len << " bytes";
    } catch (const io::CheckpointError& e) {
      EXPECT_NE(std::string(e.what()).find("cut: "), std::string::npos) << e.what();
      EXPECT_TRUE(std::string(e.what()).find("truncated") != std::string::npos ||
                  std::string(e.what()).find("not a Shizuku") != std::string::npos)
          << e.what();
    }
  }
  // Every single-byte flip, sampled across header and payload, is caught.
  for (std::size_t at = 0; at < good.size(); at += 97) {
    std::string bad = good;
    bad[at] = static_cast<char>(bad[at] ^ 0x10);
    EXPECT_THROW(io::parse_checkpoint(bad, "flip"), io::CheckpointError) << "byte " << at;
  }
  std::string longer = good + "x";
  EXPECT_THROW(io::parse_checkpoint(longer, "long"), io::CheckpointError);
}

TEST(Checkpoint, FileRoundTripAndMissingFile) {
  const fs::path dir = fs::temp_directory_path() / ("shizuku_ckpt_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  World w(pushed_drop());
  w.step();
  io::Checkpoint ck;
  ck.state = w.save_state();
  ck.run_json = R"({"k": 1})";
  const std::string path = (dir / "checkpoint.bin").string();
  io::write_checkpoint(path, ck);
  const io::Checkpoint back = io::read_checkpoint(path);
  EXPECT_EQ(back.run_json, ck.run_json);
  EXPECT_TRUE(same_bits(back.state.x, ck.state.x));
  for (const auto& e : fs::directory_iterator(dir))  // no temporary left behind
    EXPECT_EQ(e.path().filename(), "checkpoint.bin");
  EXPECT_THROW(io::read_checkpoint((dir / "absent.bin").string()), io::CheckpointError);
  // A device would be read without end, a directory reads as empty: both are refused by name.
  for (const std::string& odd : {std::string("/dev/zero"), dir.string()}) {
    try {
      io::read_checkpoint(odd);
      ADD_FAILURE() << odd << " was read";
    } catch (const io::CheckpointError& e) {
      EXPECT_EQ(std::string(e.what()), odd + ": cannot open checkpoint: not a regular file");
    }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace shizuku
