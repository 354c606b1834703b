// Shared fixture for the physics tests: a water drop on a plate, built in code with the same
// defaults as scenes/rest.json, so each test states only what it varies.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "shizuku/calibration.hpp"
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

  float drop_radius() const { return spacing * sphere_radius_in_spacings(particles); }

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

/// The DropOnPlate drop of `particles` with raw k_ift and k_ca 0.5, pushed along -x at 3 m/s^2
/// from the start: every wetting model and the user force at work (determinism, checkpoints).
inline SceneConfig pushed_drop(int particles) {
  DropOnPlate cfg;
  cfg.particles = particles;
  cfg.wetting.k_ift = 0.5f;
  cfg.wetting.k_ca = 0.5f;
  SceneConfig sc = cfg.scene();
  sc.forces.push_back({{-3.0f, 0, 0}, 0.0f, 1e30f});
  return sc;
}

/// Capillary length of water, sqrt(gamma / (rho g)) [m]: the Young-Laplace references' l_c.
inline const double kWaterCapillaryLength = std::sqrt(0.0728 / (1000 * 9.81));

/// The validation's sessile drop: a water drop of radius R at resolution R/s, a sphere one
/// spacing above the calibration experiment's plate (8 R wide), set to `angle_deg`, or with
/// `material` to that preset (its published static angle and hysteresis). `placement` puts it
/// at another spot of the plate's boundary lattice (calibration::placement_offset); `gentle`
/// damps its velocities for the first half of the run (simulation.settle_time, damping "auto").
inline SceneConfig sessile_drop(float radius, float resolution, float angle_deg, float duration,
                                const FluidConfig& fluid, bool gentle, int placement = 0,
                                const std::string& material = {}) {
  SceneConfig sc = calibration::experiment(resolution, 0.0f, 0.9f, 15.0f);
  sc.fluid = fluid;
  const float s = radius / resolution;
  sc.simulation.particle_spacing = s;
  sc.simulation.duration = duration;
  sc.solids[0].min = {-4 * radius, -std::max(3 * s, 6e-4f), -4 * radius};
  sc.solids[0].max = {4 * radius, 0, 4 * radius};
  sc.solids[0].wetting.contact_angle_deg = material.empty() ? angle_deg : -1.0f;
  sc.solids[0].wetting.material = material;
  const float r = equivalent_radius(sc.drops[0], s);
  const auto [ox, oz] = calibration::placement_offset(placement);
  sc.drops[0].center = {ox * s, r + s, oz * s};
  if (gentle) sc.simulation.settle_time = 0.5f * duration;
  return sc;
}

/// A free 1 mm hemisphere (1204 particles, R/s 6.6) of `fluid`, with no gravity and its only
/// solid 19 mm below (no particle comes near it): a liquid must round it up into a sphere.
inline SceneConfig free_hemisphere(const FluidConfig& fluid) {
  SceneConfig sc;
  sc.name = "free-hemisphere";
  sc.fluid = fluid;
  sc.simulation.particle_spacing = 1.0e-3f / 6.6f;
  sc.simulation.gravity = {0, 0, 0};
  SolidConfig far;
  far.name = "far";
  far.min = {-4e-3f, -20e-3f, -4e-3f};
  far.max = {4e-3f, -19e-3f, 4e-3f};
  sc.solids.push_back(far);
  DropConfig d;
  d.particles = 1204;
  d.cap_angle_deg = 90;
  d.center = {0, 0, 0};
  sc.drops.push_back(d);
  return sc;
}

/// <r_h^2> / <y^2> of the fluid about its centroid (r_h in the xz plane, per axis): 3.3 for a
/// hemisphere with its axis along y, 1 for a sphere.
inline double hemisphere_aspect(const FluidParticles& f) {
  double c[3] = {0, 0, 0}, m2[3] = {0, 0, 0};
  const std::vector<float>* xyz[3] = {&f.x, &f.y, &f.z};
  for (int d = 0; d < 3; ++d) {
    for (float v : *xyz[d]) c[d] += v;
    c[d] /= double(f.size());
    for (float v : *xyz[d]) m2[d] += (v - c[d]) * (v - c[d]);
  }
  return 0.5 * (m2[0] + m2[2]) / m2[1];
}

/// Steps `w` until `t` [s].
inline void run_until(World& w, double t) {
  while (w.time() < t) w.step(t - w.time());
}

}  // namespace shizuku::testing
