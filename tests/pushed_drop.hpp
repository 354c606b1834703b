// Shared by the kinetic contact-angle tests (tests/wetting_test.cpp, CI) and their validation
// ensembles (tests/validation/kinetic_hysteresis_test.cpp): a drop pushed along its plate, and
// its advancing - receding before and while it is pushed.
#pragma once

#include <algorithm>
#include <limits>

#include "drop_fixture.hpp"
#include "shizuku/calibration.hpp"

namespace shizuku::testing {

struct Hysteresis {
  double before = 0;  ///< mean adv - rec over the 0.1 s before the push
  double moving = 0;  ///< mean adv - rec while the drop is pushed and slides
  double speed = 0;   ///< mean centroid speed over those frames [m/s]
  int moving_frames = 0;
  bool slid() const { return moving_frames >= 10; }
  double sliding_speed() const { return slid() ? speed : 0; }  ///< 0 where held
  double change() const { return moving - before; }
  bool near_end = false;  ///< came within two drop radii of the plate's end along the push
};

/// The six start offsets of the ensembles, in spacings across the plate (x, z).
inline constexpr float kStartOffsets[6][2] = {{0, 0},       {0.3f, 0.1f},  {0.15f, 0.35f},
                                              {0.4f, 0.2f}, {0.1f, 0.45f}, {0.45f, 0.3f}};

/// How far the point `c` is from the end of the box [lo, hi] along the unit direction `d`.
inline float distance_to_end(Vec3 c, Vec3 d, Vec3 lo, Vec3 hi) {
  float t = std::numeric_limits<float>::infinity();
  const float cs[3] = {c.x, c.y, c.z}, ds[3] = {d.x, d.y, d.z};
  const float los[3] = {lo.x, lo.y, lo.z}, his[3] = {hi.x, hi.y, hi.z};
  for (int k = 0; k < 3; ++k)
    if (ds[k] != 0) t = std::min(t, ((ds[k] > 0 ? his[k] : los[k]) - cs[k]) / ds[k]);
  return t;
}

/// Runs `sc` (its first force is the push) and reads, every 0.01 s, the angles along the push:
/// "moving" frames are those from 0.02 s after the push starts at which the drop moves faster
/// than 2 mm/s. A drop that reaches the end of its plate (solids[0]) stops there, its front held
/// by the edge: `near_end` says it came within two radii of it, and its angles are not a slide's.
inline Hysteresis pushed_hysteresis(const SceneConfig& sc) {
  World w(sc);
  const Vec3 push = sc.forces.at(0).acceleration;
  const Vec3 along = push / length(push);
  const float radius = calibration::scene_resolution(sc) * sc.simulation.particle_spacing;
  Hysteresis h;
  int nb = 0;
  for (int frame = 1; frame * 0.01 <= sc.simulation.duration + 1e-6; ++frame) {
    run_until(w, frame * 0.01);
    const DropMetrics m = w.measure(push, false);  // adv and rec only
    const double t = w.time();
    if (distance_to_end(m.centroid, along, sc.solids[0].min, sc.solids[0].max) < 2 * radius)
      h.near_end = true;
    if (t > sc.forces[0].start - 0.1 && t <= sc.forces[0].start + 1e-6)
      h.before += m.advancing_angle - m.receding_angle, ++nb;
    if (t > sc.forces[0].start + 0.02 && length(m.centroid_velocity) > 2e-3f) {
      h.moving += m.advancing_angle - m.receding_angle, ++h.moving_frames;
      h.speed += length(m.centroid_velocity);
    }
  }
  if (nb > 0) h.before /= nb;
  if (h.moving_frames > 0) h.moving /= h.moving_frames, h.speed /= h.moving_frames;
  return h;
}

/// The incline sweep's drop (2 mm, 90 deg by the table, 500 particles; k_ca given by the
/// caller) on a flat plate, pushed along +x at the push-left's 6 m/s^2 from 0.2 to 0.5 s.
inline SceneConfig flat_push_scene() {
  SceneConfig sc = calibration::incline_experiment(90, -1);  // k_ift from 90 deg; k_ca given
  sc.name = "flat-push";
  sc.solids[0].max.x = 40 * 2.0e-3f;  // without the term the drop slides ~190 mm/s: ~57 mm
  sc.simulation.duration = 0.5f;
  sc.forces = {{{6.0f, 0, 0}, 0.2f, 0.5f}};
  return sc;
}

}  // namespace shizuku::testing
