#include "controls.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "shizuku/calibration.hpp"
#include "wetting/materials.hpp"

namespace shizuku::viewer {

Mat3 plate_rotation(const Tilt& tilt) {
  return rotation_xyz_deg({tilt.x_deg, 0.0f, tilt.z_deg});
}

Vec3 plate_gravity(Vec3 g_world, const Tilt& tilt) {
  return transpose(plate_rotation(tilt)) * g_world;
}

ScreenAxes screen_axes_on_plate(const OrbitCamera& camera, const Tilt& tilt, Vec3 plate_normal) {
  const Mat3 to_plate = transpose(plate_rotation(tilt));
  const Vec3 n = normalized(plate_normal);
  auto in_plane = [&](Vec3 v) { return normalized(v - n * dot(v, n)); };
  ScreenAxes a;
  a.right = in_plane(to_plate * camera.right());
  Vec3 f = in_plane(to_plate * camera.forward());
  // Looking straight down, the forward axis has no in-plane part: use screen up instead.
  if (length(f) < 0.5f) f = in_plane(to_plate * camera.up());
  a.away = f;
  return a;
}

Vec3 key_push(int right, int away, const ScreenAxes& axes, float magnitude) {
  return normalized(axes.right * float(right) + axes.away * float(away)) * magnitude;
}

Vec3 drag_pull(Vec3 target, Vec3 centroid, Vec3 plate_normal, float gain, float max_accel) {
  const Vec3 n = normalized(plate_normal);
  Vec3 d = target - centroid;
  d -= n * dot(d, n);
  Vec3 a = d * gain;
  const float l = length(a);
  if (l > max_accel) a *= max_accel / l;
  return a;
}

int SubstepController::substeps(double frame_wall_dt, double next_dt) const {
  if (step_cost_ <= 0) return 1;  // measure one step first
  // The frame's time left after drawing; when drawing alone overruns the frame, the
  // simulation still gets `min_sim_share` of the (longer) frame: sim >= share * (sim + draw).
  const double budget = std::max(target_frame_seconds - render_cost_,
                                 render_cost_ * min_sim_share / (1.0 - min_sim_share));
  double n = std::floor(budget / step_cost_);
  if (speed > 0 && next_dt > 0) {
    // Never run ahead of `speed` x real time; a long frame (a stall) counts as at most 0.1 s.
    const double wall = std::clamp(frame_wall_dt, 0.0, 0.1);
    n = std::min(n, std::ceil(speed * wall / next_dt));
  }
  return int(std::clamp(n, 1.0, double(max_substeps)));
}

void SubstepController::record_simulation(int steps, double seconds) {
  if (steps <= 0) return;
  const double per_step = seconds / steps;
  step_cost_ = step_cost_ <= 0 ? per_step : 0.8 * step_cost_ + 0.2 * per_step;
}

void SubstepController::record_render(double seconds) {
  render_cost_ = render_cost_ <= 0 ? seconds : 0.8 * render_cost_ + 0.2 * seconds;
}

void MetricHistory::add(float t, const DropMetrics& m) {
  if (time.size() >= capacity) {
    for (auto* v : {&time, &advancing, &receding, &contact, &height_mm, &footprint_mm})
      v->erase(v->begin());
  }
  time.push_back(t);
  advancing.push_back(m.advancing_angle);
  receding.push_back(m.receding_angle);
  contact.push_back(m.contact_angle);
  height_mm.push_back(m.height * 1e3f);
  footprint_mm.push_back(m.footprint_radius * 1e3f);
}

void MetricHistory::clear() {
  for (auto* v : {&time, &advancing, &receding, &contact, &height_mm, &footprint_mm}) v->clear();
}

HysteresisSlider hysteresis_slider(const SceneConfig& scene, float static_deg) {
  const float res = calibration::scene_resolution(scene);
  const LiquidModel liquid = scene.fluid.liquid;
  if (!calibration::retention_covers(liquid, static_deg, res)) return {};
  const float most = calibration::max_hysteresis_deg(liquid, static_deg, res);
  if (!(most > 0)) return {};
  return {true, std::floor(10 * most) / 10};
}

float hysteresis_k_ca(const SceneConfig& scene, float static_deg, float hysteresis_deg) {
  return calibration::k_ca_for(scene.fluid.liquid, static_deg, hysteresis_deg,
                               calibration::scene_resolution(scene));
}

std::vector<MaterialChoice> material_choices(const SceneConfig& scene) {
  const float res = calibration::scene_resolution(scene);
  const auto [lo, hi] = calibration::liquid_angle_range(scene.fluid.liquid, res);
  std::vector<MaterialChoice> out;
  for (const materials::Material& m : materials::kMaterials) {
    MaterialChoice c;
    c.material = &m;
    c.lo_deg = lo;
    c.hi_deg = hi;
    c.reachable = m.static_deg >= lo && m.static_deg <= hi;
    if (!c.reachable && scene.fluid.liquid == LiquidModel::kCohesive) {
      const auto [rlo, rhi] = calibration::relaxing_angle_range(res);
      c.relaxing_reaches = m.static_deg >= rlo && m.static_deg <= rhi;
    }
    const HysteresisSlider h =
        c.reachable ? hysteresis_slider(scene, m.static_deg) : HysteresisSlider{};
    c.hysteresis_offered = h.offered;
    c.hysteresis_deg = h.offered ? std::min(m.hysteresis_deg(), h.most_deg) : 0.0f;
    c.hysteresis_clipped = c.hysteresis_deg < m.hysteresis_deg();
    out.push_back(c);
  }
  return out;
}

WettingUi wetting_ui_from(WettingConfig w) {
  WettingUi u;
  // A scene's material gives the angles the world was built with (as resolve_degrees does);
  // the panel names it only where the scene did not give other angles beside it.
  if (const materials::Material* m = materials::find(w.material)) {
    materials::fill_in(*m, &w.contact_angle_deg, &w.hysteresis_deg);
    if (w.contact_angle_deg == m->static_deg && w.hysteresis_deg == m->hysteresis_deg())
      u.material = int(m - materials::kMaterials.data());
  }
  if (w.model == WettingModel::kAkinci)
    u.model = 2;
  else if (w.model == WettingModel::kNone)
    u.model = 3;
  else
    u.model = w.k_ca > 0 || w.hysteresis_deg > 0 ? 1 : 0;
  if (w.k_ca > 0) u.kinetic_k_ca = w.k_ca;
  u.by_angle = w.contact_angle_deg >= 0;
  if (u.by_angle) u.angle = w.contact_angle_deg;
  if (w.hysteresis_deg >= 0) u.hysteresis = w.hysteresis_deg;
  return u;
}

}  // namespace shizuku::viewer
