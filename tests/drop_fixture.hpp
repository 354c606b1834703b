// Shared fixture for the physics tests: a water drop on a plate, built in code with the same
// defaults as scenes/rest.json, so each test states only what it varies.
#pragma once

#include <cmath>
#include <numbers>

#include "shizuku/world.hpp"

namespace shizuku::testing {

struct DropOnPlate {
  float spacing = 2.0e-4f;
  int particles = 500;  ///< fluid particles in the drop
  float gap = 1.0f;     ///< initial gap between drop and plate, in spacings
  float plate_half = 3.0e-3f;
  float plate_thickness = 6.0e-4f;
  WettingConfig wetting{};
  float duration = 0.3f;
  int threads = 0;

  float drop_radius() const {
    return spacing * std::cbrt(3.0f * float(particles) / (4.0f * std::numbers::pi_v<float>));
  }

  SceneConfig scene() const {
    SceneConfig sc;
    sc.name = "drop-on-plate";
    sc.simulation.particle_spacing = spacing;
    sc.simulation.duration = duration;
    sc.simulation.threads = threads;
    SolidConfig plate;
    plate.name = "plate";
    plate.min = {-plate_half, -plate_thickness, -plate_half};
    plate.max = {plate_half, 0, plate_half};
    plate.wetting = wetting;
    sc.solids.push_back(plate);
    DropConfig d;
    d.particles = particles;
    d.center = {0, drop_radius() + gap * spacing, 0};
    sc.drops.push_back(d);
    return sc;
  }
};

/// Steps `w` until `t` [s].
inline void run_until(World& w, double t) {
  while (w.time() < t) w.step(t - w.time());
}

}  // namespace shizuku::testing
