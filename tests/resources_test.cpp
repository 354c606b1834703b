// The memory estimate refuses absurd scenes before allocation and agrees with real worlds.
#include "shizuku/io/resources.hpp"

#include <gtest/gtest.h>

#include "drop_fixture.hpp"

namespace shizuku {
namespace {

TEST(Resources, EstimateMatchesTheWorldItDescribes) {
  testing::DropOnPlate cfg;
  cfg.particles = 0;
  SceneConfig sc = cfg.scene();
  sc.drops[0].particles = 0;
  sc.drops[0].radius = 1.0e-3f;
  sc.drops[0].center = {0, 1.3e-3f, 0};
  const io::MemoryEstimate e = io::estimate_memory(sc);
  World w(sc);
  EXPECT_GT(e.fluid_particles, 0.9 * double(w.fluid().size()));
  EXPECT_LT(e.fluid_particles, 1.5 * double(w.fluid().size()));
  EXPECT_GT(e.boundary_particles, 0.9 * double(w.boundary().size()));
  EXPECT_LT(e.boundary_particles, 1.3 * double(w.boundary().size()));
  EXPECT_EQ(io::check_memory(sc, 8ull << 30), "");
}

// The estimate is an upper side: a world after its first steps (every buffer of the step
// allocated, the wetted layer's share too on the relaxing liquid over a coloured solid) uses
// no more, and not five times less (its grid is sized for any tilt of the plate).
TEST(Resources, EstimateBoundsTheMemoryOfASteppedWorld) {
  for (const bool relaxing : {false, true}) {
    testing::DropOnPlate cfg;
    cfg.particles = 500;
    if (relaxing) cfg.wetting.colour = 1.5f;
    SceneConfig sc = cfg.scene();
    if (relaxing) sc.fluid = relaxing_liquid();
    World w(sc);
    for (int k = 0; k < 3; ++k) w.step();
    const double used = double(w.memory_bytes());
    const double estimate = io::estimate_memory(sc).bytes;
    EXPECT_GE(estimate, used) << (relaxing ? "relaxing" : "cohesive");
    EXPECT_LT(estimate, 5.0 * used) << (relaxing ? "relaxing" : "cohesive");
  }
}

TEST(Resources, AbsurdSceneIsRefusedWithTheNumbers) {
  testing::DropOnPlate cfg;
  SceneConfig sc = cfg.scene();
  sc.drops[0].particles = 0;
  sc.drops[0].radius = 0.3f;  // a 30 cm drop at 0.2 mm spacing: 1.4e10 particles
  sc.drops[0].center = {0, 0.4f, 0};
  const std::string m = io::check_memory(sc, 24ull * 1000 * 1000 * 1000);
  EXPECT_NE(m.find("this scene needs"), std::string::npos) << m;
  EXPECT_NE(m.find("raise simulation.particle_spacing"), std::string::npos) << m;
  sc.drops[0].radius = 0.05f;  // 6.5e7 particles, ~13 GB
  const std::string m2 = io::check_memory(sc, 1000ull * 1000 * 1000);
  EXPECT_NE(m2.find("1.0 GB are available"), std::string::npos) << m2;
  EXPECT_NE(m2.find("GB of memory"), std::string::npos) << m2;
}

TEST(Resources, HumanBytes) {
  EXPECT_EQ(io::human_bytes(41e9), "41 GB");
  EXPECT_EQ(io::human_bytes(512), "512 B");
  EXPECT_EQ(io::human_bytes(2.5e6), "2.5 MB");
}

}  // namespace
}  // namespace shizuku
