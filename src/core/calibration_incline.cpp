// The sliding experiment behind calibration::kRetention (declared in calibration.hpp): the
// incline scene, one tilt run and the bisection for the critical tilt. Apart from
// calibration.cpp because it runs a World (the scene-reader fuzz targets link the rest of the
// calibration without the simulator).
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "shizuku/calibration.hpp"
#include "shizuku/world.hpp"

namespace shizuku::calibration {

SceneConfig incline_experiment(float angle_deg, float hysteresis_deg, float radius,
                               LiquidModel liquid, float resolution, int placement) {
  SceneConfig sc = experiment(resolution, 0.0f, 0.9f, 15.0f);
  sc.fluid = named_liquid(liquid);
  const float s = radius / resolution;
  sc.name = "incline-calibration";
  sc.simulation.particle_spacing = s;
  sc.solids[0].min = {-3 * radius, -3 * s, -3 * radius};
  sc.solids[0].max = {30 * radius, 0, 3 * radius};  // room to slide at 0.2 m/s for 0.3 s
  sc.solids[0].wetting.contact_angle_deg = angle_deg;
  sc.solids[0].wetting.hysteresis_deg = hysteresis_deg;
  const float r = equivalent_radius(sc.drops[0], s);
  const auto [ox, oz] = placement_offset(placement);
  sc.drops[0].center = {ox * s, r + s, oz * s};
  return sc;
}

SceneConfig incline_experiment_with_k_ca(float k_ca, LiquidModel liquid, float resolution,
                                         float angle_deg, int placement) {
  SceneConfig sc = incline_experiment(angle_deg > 0 ? angle_deg : kinetic_angle(liquid), -1.0f,
                                      kInclineRadius, liquid, resolution, placement);
  WettingConfig& w = sc.solids[0].wetting;
  const std::string error = resolve_degrees(w, sc.fluid, scene_resolution(sc), "wetting");
  if (!error.empty()) throw std::invalid_argument("the incline experiment: " + error);
  w.contact_angle_deg = -1;  // keep the resolved k_ift, give k_ca itself
  w.k_ca = k_ca;
  return sc;
}

TiltRun tilt_run(const SceneConfig& sc, float tilt_deg, int threads, double transient) {
  constexpr double kSettle = 0.2, kWindow = 0.3;  // [s]
  constexpr int kFrames = 30;
  constexpr float kDeg = std::numbers::pi_v<float> / 180.0f;
  World w(sc);
  w.set_threads(threads);
  auto run_until = [&w](double t) {
    while (w.time() < t) w.step(t - w.time());
  };
  run_until(kSettle);
  const float g = length(sc.simulation.gravity);
  w.set_gravity({g * std::sin(tilt_deg * kDeg), -g * std::cos(tilt_deg * kDeg), 0});
  run_until(kSettle + transient);
  const Vec3 downhill{1, 0, 0};
  // Only the angles along the slope and the width are read: no Young–Laplace fit.
  DropMetrics m = w.measure(downhill, false);
  const double x0 = m.centroid.x, t0 = w.time();
  TiltRun out;
  out.tilt = tilt_deg;
  out.k_ca = w.scene().solids[0].wetting.k_ca;
  int frames = 0;
  // stop 2.5 drop radii before the plate's end (the plate is 3 radii wide on each side)
  const float x_stop = sc.solids[0].max.x - 2.5f * sc.solids[0].max.z / 3;
  for (int f = 1; f <= kFrames; ++f) {
    run_until(t0 + f * kWindow / kFrames);
    m = w.measure(downhill, false);
    out.adv += m.advancing_angle;
    out.rec += m.receding_angle;
    out.width += 2 * m.wetted_radius;  // what the shipped retention curves were measured with
    ++frames;
    if (m.centroid.x > x_stop) break;
  }
  out.adv /= frames;
  out.rec /= frames;
  out.width /= frames;
  const double moved = m.centroid.x - x0;
  out.speed = moved / (w.time() - t0);
  out.slid = moved > 0.5 * sc.simulation.particle_spacing;
  out.weight = double(m.particles) * w.constants().mass * g;
  return out;
}

double Onset::retention(float gamma) const {
  const double rad = std::numbers::pi / 180.0;
  return held.weight * std::sin(double(critical()) * rad) / (double(gamma) * held.width);
}

OnsetMean mean_onset(const std::vector<Onset>& onsets, float gamma) {
  OnsetMean m;
  m.placements = int(onsets.size());
  std::vector<float> critical;
  for (const Onset& o : onsets) {
    if (!o.bracketed) continue;
    m.held += o.held.tilt;
    m.slid += o.slid.tilt;
    m.width += o.held.width;
    m.retention += o.retention(gamma);
    critical.push_back(o.critical());
  }
  m.bracketed = int(critical.size());
  if (m.bracketed == 0) return m;
  const float n = float(m.bracketed);
  m.held /= n;
  m.slid /= n;
  m.width /= n;
  m.retention /= n;
  m.sd = mean_and_sd(critical).second;
  return m;
}

Onset sliding_onset(const SceneConfig& sc, float precision_deg, int threads,
                    const std::function<void(const TiltRun&)>& on_run) {
  auto run = [&](float tilt) {
    const TiltRun r = tilt_run(sc, tilt, threads);
    if (on_run) on_run(r);
    return r;
  };
  Onset o;
  o.held = run(5);
  o.slid = run(50);
  o.runs = {o.held, o.slid};
  o.bracketed = !o.held.slid && o.slid.slid;
  if (!o.bracketed) return o;
  while (o.slid.tilt - o.held.tilt > precision_deg) {
    const TiltRun mid = run(0.5f * (o.held.tilt + o.slid.tilt));
    (mid.slid ? o.slid : o.held) = mid;
    o.runs.push_back(mid);
  }
  return o;
}

}  // namespace shizuku::calibration
