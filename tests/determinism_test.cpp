// One and two threads give bitwise the same particles (DESIGN.md §6).
#include <gtest/gtest.h>

#include <cstring>

#include "drop_fixture.hpp"

namespace shizuku {
namespace {

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

/// Steps the same scene in two worlds side by side in one process, on one and on two threads,
/// and expects bitwise the same positions and velocities.
void expect_one_and_two_threads_agree(World& one, World& two, int steps) {
  one.set_threads(1);
  two.set_threads(2);
  for (int i = 0; i < steps; ++i) {
    one.step();
    two.step();
  }
  const FluidParticles &a = one.fluid(), &b = two.fluid();
  EXPECT_TRUE(same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z));
  EXPECT_TRUE(same_bits(a.vx, b.vx) && same_bits(a.vy, b.vy) && same_bits(a.vz, b.vz));
  EXPECT_EQ(one.time(), two.time());
}

TEST(Determinism, OneAndTwoThreadsAreBitwiseIdentical) {
  const SceneConfig sc = testing::pushed_drop(400);
  World one(sc), two(sc);
  expect_one_and_two_threads_agree(one, two, 300);
  const FluidParticles &a = one.fluid(), &b = two.fluid();
  EXPECT_TRUE(same_bits(a.id, b.id) && same_bits(a.flags, b.flags));
  EXPECT_TRUE(same_bits(a.fca_x, b.fca_x) && same_bits(a.fift_y, b.fift_y));
  EXPECT_GT(one.ift_particle_count(), 0) << "the wetting models were exercised";
}

TEST(Determinism, LongerCohesionIsBitwiseIdenticalOnOneAndTwoThreads) {
  testing::DropOnPlate cfg;
  cfg.particles = 300;
  cfg.wetting.k_ift = 0.5f;
  SceneConfig sc = cfg.scene();
  sc.fluid.cohesion_range = 3;  // its own pass over the fluid grid (add_long_range_cohesion)
  World one(sc), two(sc);
  expect_one_and_two_threads_agree(one, two, 200);
}

}  // namespace
}  // namespace shizuku
