#include "session.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "solid_mesh.hpp"

namespace shizuku::viewer {

namespace {
double now_seconds() {
  using clock = std::chrono::steady_clock;
  return std::chrono::duration<double>(clock::now().time_since_epoch()).count();
}
}  // namespace

Session::Session(SceneConfig scene) : scene_(std::move(scene)) {
  if (!scene_.solids.empty()) wetting_ = scene_.solids.front().wetting;
  solid_bounds(scene_.solids, &solids_lo_, &solids_hi_);  // meshes: once, not per frame
  reset();
}

void Session::reset() {
  SceneConfig sc = scene_;
  for (SolidConfig& s : sc.solids) s.wetting = wetting_;
  if (scene_.solids.empty()) sc = scene_;
  world_ = std::make_unique<World>(sc);
  history.clear();
  next_measure_ = 0;
  next_fit_ = 0;
  last_metrics = {};
  apply_inputs();
  world_->refresh();
  maybe_measure();
  if (!failure.empty()) paused = false;  // the pause was the failure's
  failure.clear();
}

bool Session::step_world(double max_dt) {
  if (!failure.empty()) return false;
  try {
    world_->step(max_dt);
    return true;
  } catch (const std::runtime_error& e) {
    failure = std::string("the simulation blew up: ") + e.what() + "; R resets";
    paused = true;
    return false;
  }
}

void Session::set_threads(int threads) {
  scene_.simulation.threads = threads;
  world_->set_threads(threads);
}

void Session::set_wetting(const WettingConfig& w) {
  for (std::size_t i = 0; i < scene_.solids.size(); ++i) world_->set_wetting(i, w);
  wetting_ = w;
}

SurfacePlane Session::plate_plane() const {
  return world_->contact_plane();
}

bool Session::drop_at(Vec3 surface_point, std::string* error) {
  DropConfig d = scene_.drops.empty() ? DropConfig{} : scene_.drops.front();
  const SurfacePlane plane = plate_plane();
  // The mouse ray meets the plate's infinite plane; off the solids a drop would only fall.
  const Vec3 lo = solids_lo_, hi = solids_hi_;
  const float m = 1e-6f;
  if (surface_point.x < lo.x - m || surface_point.x > hi.x + m || surface_point.z < lo.z - m ||
      surface_point.z > hi.z + m) {
    if (error) *error = "the point is off the plate";
    return false;
  }
  const float s = world_->constants().spacing;
  // Radius of the drop as sampled: from its particle count when given that way.
  const float r = equivalent_radius(d, s);
  d.center = surface_point + plane.normal * (r + s);
  d.velocity = {};
  try {
    world_->add_drop(d);
    return true;
  } catch (const std::invalid_argument& e) {
    if (error) *error = e.what();
    return false;
  }
}

void Session::apply_inputs() {
  world_->set_gravity(plate_gravity(scene_.simulation.gravity, tilt));
  world_->set_user_acceleration(key_accel + drag_accel);
}

void Session::maybe_measure() {
  if (world_->time() + 1e-12 < next_measure_) return;
  Vec3 hint = key_accel + drag_accel;
  const bool fit = world_->time() + 1e-12 >= next_fit_;  // the costly fit, now and then
  const DropMetrics carried = last_metrics;
  last_metrics = world_->measure(hint, fit);
  last_measure_time = world_->time();
  if (fit) {
    next_fit_ = world_->time() + young_laplace_every;
  } else {  // the last fit's drop: its angle and lengths
    last_metrics.young_laplace_angle = carried.young_laplace_angle;
    last_metrics.young_laplace_height = carried.young_laplace_height;
    last_metrics.young_laplace_footprint_radius = carried.young_laplace_footprint_radius;
  }
  history.add(float(world_->time()), last_metrics);
  next_measure_ = world_->time() + measure_every;
}

Vec3 Session::drop_centre_now() const {
  return last_metrics.centroid +
         last_metrics.centroid_velocity * float(world_->time() - last_measure_time);
}

bool Session::drop_over_plate() const {
  if (last_metrics.volume <= 0) return false;
  if (scene_.solids.empty()) return true;  // nothing to leave
  const Vec3 lo = solids_lo_, hi = solids_hi_;
  const float r = std::cbrt(3.0f * last_metrics.volume / (4.0f * std::numbers::pi_v<float>));
  const Vec3 c = drop_centre_now();
  return c.x >= lo.x - r && c.x <= hi.x + r && c.y >= lo.y - r && c.z >= lo.z - r &&
         c.z <= hi.z + r;
}

int Session::advance_frame(double frame_wall_dt) {
  last_substeps = 0;
  last_sim_seconds = 0;
  last_sim_advance = 0;
  if (paused) return 0;
  apply_inputs();
  const int n = controller.substeps(frame_wall_dt, world_->next_dt());
  const double t0 = world_->time();
  const double w0 = now_seconds();
  int done = 0;
  for (; done < n && step_world(1e30); ++done) maybe_measure();
  last_sim_seconds = now_seconds() - w0;
  controller.record_simulation(done, last_sim_seconds);
  last_substeps = done;
  last_sim_advance = world_->time() - t0;
  return done;
}

int Session::advance_to(double t) {
  apply_inputs();
  const double t0 = world_->time();
  const double w0 = now_seconds();
  int n = 0;
  while (world_->time() < t - 1e-12 && step_world(t - world_->time())) {
    maybe_measure();
    ++n;
  }
  last_sim_seconds = now_seconds() - w0;
  last_substeps = n;
  last_sim_advance = world_->time() - t0;
  return n;
}

void Session::single_step() {
  apply_inputs();
  if (!step_world(1e30)) return;
  maybe_measure();
  last_substeps = 1;
}

void fluid_bounds(const World& world, const Tilt& tilt, Vec3* lo, Vec3* hi) {
  const FluidParticles& f = world.fluid();
  const Mat3 r = plate_rotation(tilt);
  const float inf = std::numeric_limits<float>::infinity();
  Vec3 a{inf, inf, inf}, b{-inf, -inf, -inf};
  for (std::size_t i = 0; i < f.size(); ++i) {
    const Vec3 p = r * Vec3{f.x[i], f.y[i], f.z[i]};
    a = {std::min(a.x, p.x), std::min(a.y, p.y), std::min(a.z, p.z)};
    b = {std::max(b.x, p.x), std::max(b.y, p.y), std::max(b.z, p.z)};
  }
  if (f.size() == 0) a = b = {};
  *lo = a;
  *hi = b;
}

OrbitCamera default_camera(const World& world, const Tilt& tilt) {
  OrbitCamera c;
  c.yaw = 0.30f;
  c.pitch = 0.42f;
  Vec3 lo, hi;
  fluid_bounds(world, tilt, &lo, &hi);
  c.frame(lo, hi, 0.4f);
  return c;
}

}  // namespace shizuku::viewer
