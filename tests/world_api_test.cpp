// The live-editing part of the World API: adding drops, changing wetting and gravity, domain.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <stdexcept>
#include <string>

#include "drop_fixture.hpp"

namespace shizuku {
namespace {

using testing::DropOnPlate;

TEST(WorldApi, AddDropAppendsParticlesWithFreshIds) {
  DropOnPlate setup;
  setup.particles = 150;
  World w(setup.scene());
  const std::size_t n0 = w.fluid().size();
  DropConfig d;
  d.particles = 100;
  d.center = {1.5e-3f, 1.5e-3f, 0};
  d.velocity = {0, -0.1f, 0};
  EXPECT_EQ(w.add_drop(d), 100u);
  EXPECT_EQ(w.fluid().size(), n0 + 100);
  std::set<uint32_t> ids(w.fluid().id.begin(), w.fluid().id.end());
  EXPECT_EQ(ids.size(), n0 + 100);  // unique
  EXPECT_FLOAT_EQ(w.fluid().vy.back(), -0.1f);
  w.step();  // the new particles go through the sort like the others
  EXPECT_EQ(w.fluid().size(), n0 + 100);
  EXPECT_NEAR(w.total_mass(), float(n0 + 100) * w.constants().mass, 1e-3f * w.total_mass());
}

// Finite values whose derived constants overflow floats are refused by name when the world is
// built, not found as a "numerical instability" at the first step.
TEST(WorldApi, ValuesWhoseConstantsOverflowAreRefusedByName) {
  DropOnPlate setup;
  setup.particles = 150;
  auto message = [](const SceneConfig& sc) -> std::string {
    try {
      World w(sc);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  SceneConfig sc = setup.scene();
  sc.simulation.gravity = {0, -1e30f, 0};
  EXPECT_EQ(message(sc), "simulation.gravity: its magnitude overflows 32-bit floats");
  sc = setup.scene();
  sc.fluid.sound_speed = 1e30f;
  EXPECT_NE(message(sc).find("overflows 32-bit floats"), std::string::npos) << message(sc);
  sc = setup.scene();
  sc.fluid.density = 1e-30f;
  EXPECT_NE(message(sc).find("fluid.density: the particle mass it gives"), std::string::npos)
      << message(sc);
  EXPECT_EQ(message(setup.scene()), "");
}

TEST(WorldApi, AddDropRefusesOverlapWithSolid) {
  DropOnPlate setup;
  setup.particles = 150;
  World w(setup.scene());
  DropConfig d;
  d.particles = 50;
  d.center = {0, -3e-4f, 0};  // inside the plate
  EXPECT_THROW(w.add_drop(d), std::invalid_argument);
  EXPECT_EQ(w.fluid().size(), 150u);  // nothing half-added
}

TEST(WorldApi, SetWettingValidatesAndResolvesDegrees) {
  DropOnPlate setup;
  setup.particles = 150;
  World w(setup.scene());
  WettingConfig bad = w.scene().solids[0].wetting;
  bad.c = -1;
  EXPECT_THROW(w.set_wetting(0, bad), std::invalid_argument);
  EXPECT_THROW(w.set_wetting(3, WettingConfig{}), std::invalid_argument);
  WettingConfig deg = w.scene().solids[0].wetting;
  deg.model = WettingModel::kAbe;
  deg.contact_angle_deg = 85;
  w.set_wetting(0, deg);
  EXPECT_GT(w.scene().solids[0].wetting.k_ift, 0.0f);  // 85 deg needs an inward pull
}

// simulation.settle_time: until then every step multiplies the velocities by exp(-dt / tau), so
// a free drop's momentum decays as exp(-t / tau); afterwards it is left alone.
TEST(WorldApi, SettleDampsTheVelocitiesUntilItsTime) {
  DropOnPlate setup;
  setup.particles = 150;
  setup.gap = 10;
  SceneConfig sc = setup.scene();
  sc.simulation.gravity = {0, 0, 0};
  sc.drops[0].velocity = {0.1f, 0, 0};
  sc.simulation.settle_time = 0.004f;
  sc.simulation.settle_damping = 0.002f;
  World w(sc);
  EXPECT_FLOAT_EQ(w.constants().settle_damping, 0.002f);
  const auto mean_vx = [&w] {
    double m = 0;
    for (float v : w.fluid().vx) m += v;
    return m / double(w.fluid().size());
  };
  testing::run_until(w, 0.002);
  EXPECT_NEAR(mean_vx(), 0.1 * std::exp(-1.0), 2e-4);  // one damping time
  testing::run_until(w, 0.004);
  const double settled = mean_vx();
  EXPECT_NEAR(settled, 0.1 * std::exp(-2.0), 2e-4);
  testing::run_until(w, 0.006);  // free again: no force on the drop, momentum kept
  EXPECT_NEAR(mean_vx(), settled, 1e-6);
  // "auto": half the capillary time sqrt(rho R^3 / gamma) of the largest drop.
  sc.simulation.settle_damping = 0;
  const float r = setup.drop_radius();
  EXPECT_NEAR(World(sc).constants().settle_damping, 0.5f * std::sqrt(1000 * r * r * r / 0.0728f),
              1e-7f);
}

TEST(WorldApi, GravityAndDomainChangeTheMotion) {
  DropOnPlate setup;
  setup.particles = 150;
  setup.gap = 10;
  World w(setup.scene());
  w.set_gravity({0, 0, 0});
  testing::run_until(w, 0.002);
  float vy = 0;
  for (float v : w.fluid().vy) vy += v;
  EXPECT_NEAR(vy / float(w.fluid().size()), 0.0f, 1e-3f);  // no gravity: no fall
  // Shrinking the domain below the drop removes its particles at the next step.
  w.set_domain(w.domain_lo(), {w.domain_hi().x, 0.0f, w.domain_hi().z});
  w.step();
  EXPECT_EQ(w.fluid().size(), 0u);
}

}  // namespace
}  // namespace shizuku
