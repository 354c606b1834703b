// check_health(): finds NaN, particles outside the domain, runaway density and speed, and names
// the particle; a healthy drop passes.
#include "shizuku/health.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

#include "drop_fixture.hpp"

namespace shizuku {
namespace {

World settled_drop() {
  testing::DropOnPlate cfg;
  cfg.particles = 150;
  World w(cfg.scene());
  for (int i = 0; i < 50; ++i) w.step();
  return w;
}

TEST(Health, HealthyDropPasses) {
  World w = settled_drop();
  const HealthReport r = check_health(w);
  EXPECT_TRUE(r.ok()) << r.message();
}

TEST(Health, InjectedNanIsNamedWithParticleStepAndQuantity) {
  World w = settled_drop();
  WorldState s = w.save_state();
  s.vy[17] = std::numeric_limits<float>::quiet_NaN();
  w.restore_state(s);
  const HealthReport r = check_health(w);
  EXPECT_EQ(r.problem, HealthProblem::kNotFinite);
  EXPECT_EQ(r.particle, s.id[17]);
  EXPECT_EQ(r.quantity, "vy");
  EXPECT_EQ(r.step, 50);
  const std::string m = r.message();
  EXPECT_NE(m.find("step 50"), std::string::npos) << m;
  EXPECT_NE(m.find("particle " + std::to_string(s.id[17])), std::string::npos) << m;
  EXPECT_NE(m.find("vy is nan"), std::string::npos) << m;
}

TEST(Health, AStateWithoutATimeStepThrowsInsteadOfStalling) {
  // A NaN speed gives a NaN time step: step() must say so, not return without advancing,
  // which would leave `while (time < end) step(end - time)` spinning forever.
  World w = settled_drop();
  WorldState s = w.save_state();
  s.max_speed = std::numeric_limits<float>::quiet_NaN();
  w.restore_state(s);
  const double t = w.time();
  try {
    w.step();
    ADD_FAILURE() << "step() returned with no time step";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("step 50, t = "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no time step"), std::string::npos) << e.what();
  }
  EXPECT_EQ(w.time(), t);
  w.step(0);  // clipped to nothing: a no-op
  EXPECT_EQ(w.time(), t);
}

TEST(Health, ParticleOutsideTheDomainUnlessOutflowIsAllowed) {
  World w = settled_drop();
  WorldState s = w.save_state();
  s.x[3] = w.domain_hi().x + 1e-3f;
  w.restore_state(s);
  EXPECT_EQ(check_health(w).problem, HealthProblem::kLeftDomain);
  HealthLimits outflow;
  outflow.allow_outflow = true;
  EXPECT_TRUE(check_health(w, outflow).ok());
}

TEST(Health, RunawaySpeedAndCflAreCaught) {
  World w = settled_drop();
  WorldState s = w.save_state();
  s.vx[5] = 2.0f * w.constants().sound_speed;  // supersonic
  w.restore_state(s);
  EXPECT_EQ(check_health(w).problem, HealthProblem::kVelocity);
  // Subsonic but crossing more than a spacing in one step.
  s.vx[5] = 3.0f * w.constants().spacing / float(w.last_dt());
  HealthLimits lim;
  lim.max_mach = 1e9f;
  w.restore_state(s);
  const HealthReport r = check_health(w, lim);
  EXPECT_EQ(r.problem, HealthProblem::kCfl);
  EXPECT_NEAR(r.value, 3.0, 0.01);
}

TEST(Health, RunawayDensityIsCaught) {
  testing::DropOnPlate cfg;
  cfg.particles = 150;
  SceneConfig sc = cfg.scene();
  World w(sc);
  WorldState s = w.save_state();
  for (std::size_t i = 0; i < s.x.size(); ++i) {  // squeeze the drop to a third of its size
    s.x[i] *= 0.33f;
    s.y[i] = 0.33f * (s.y[i] - 1e-3f) + 1e-3f;
    s.z[i] *= 0.33f;
  }
  w.restore_state(s);
  w.refresh();
  const HealthReport r = check_health(w);
  EXPECT_EQ(r.problem, HealthProblem::kDensity) << r.message();
  EXPECT_GT(r.value, 0.5);
}

}  // namespace
}  // namespace shizuku
