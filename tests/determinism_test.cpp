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

TEST(Determinism, OneAndTwoThreadsAreBitwiseIdentical) {
  testing::DropOnPlate cfg;
  cfg.particles = 400;
  cfg.wetting.k_ift = 0.5f;
  cfg.wetting.k_ca = 0.5f;
  SceneConfig sc = cfg.scene();
  sc.forces.push_back({{-3.0f, 0, 0}, 0.0f, 1e30f});
  World one(sc), two(sc);  // two worlds side by side in one process
  one.set_threads(1);
  two.set_threads(2);
  for (int i = 0; i < 300; ++i) {
    one.step();
    two.step();
  }
  const FluidParticles &a = one.fluid(), &b = two.fluid();
  EXPECT_TRUE(same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z));
  EXPECT_TRUE(same_bits(a.vx, b.vx) && same_bits(a.vy, b.vy) && same_bits(a.vz, b.vz));
  EXPECT_TRUE(same_bits(a.id, b.id) && same_bits(a.flags, b.flags));
  EXPECT_TRUE(same_bits(a.fca_x, b.fca_x) && same_bits(a.fift_y, b.fift_y));
  EXPECT_EQ(one.time(), two.time());
  EXPECT_GT(one.ift_particle_count(), 0) << "the wetting models were exercised";
}

}  // namespace
}  // namespace shizuku
