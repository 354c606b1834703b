#include "camera.hpp"

#include <algorithm>
#include <cmath>

namespace shizuku::viewer {

namespace {
constexpr float kMaxPitch = 1.55f;  // ~89 degrees
}

Vec3 OrbitCamera::forward() const {
  // yaw 0, pitch 0 looks along -z; positive pitch looks down.
  return {-std::sin(yaw) * std::cos(pitch), -std::sin(pitch), -std::cos(yaw) * std::cos(pitch)};
}

Vec3 OrbitCamera::right() const {
  return {std::cos(yaw), 0.0f, -std::sin(yaw)};
}

Vec3 OrbitCamera::up() const {
  return cross(right(), forward());
}

Vec3 OrbitCamera::eye() const {
  return target - forward() * distance;
}

Mat4 OrbitCamera::view() const {
  return look_at(eye(), target, up());
}

Mat4 OrbitCamera::projection(float aspect) const {
  Mat4 p = perspective(fovy, aspect, near_plane(), far_plane());
  p.at(0, 2) = -shift_x;  // x_clip += shift_x * w_clip, w_clip = -z_eye
  return p;
}

void OrbitCamera::rotate(float dx, float dy, float height) {
  const float k = 3.0f / std::max(height, 1.0f);  // a full-height drag turns ~170 degrees
  yaw -= dx * k;
  pitch = std::clamp(pitch + dy * k, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::zoom(float notches) {
  distance *= std::pow(0.85f, notches);
  distance = std::clamp(distance, 1e-5f, 10.0f);
}

void OrbitCamera::pan(float dx, float dy, float height) {
  const float metres_per_px = 2.0f * distance * std::tan(0.5f * fovy) / std::max(height, 1.0f);
  target += right() * (-dx * metres_per_px) + up() * (dy * metres_per_px);
}

void OrbitCamera::frame(Vec3 lo, Vec3 hi, float fill) {
  target = (lo + hi) * 0.5f;
  const float radius = std::max(0.5f * length(hi - lo), 1e-5f);
  distance = radius / std::sin(0.5f * fovy * fill);
}

Ray OrbitCamera::ray(float px, float py, float width, float height) const {
  const float ndc_x = 2.0f * px / width - 1.0f - shift_x;
  const float ndc_y = 1.0f - 2.0f * py / height;
  const float t = std::tan(0.5f * fovy);
  const Vec3 d = forward() + right() * (ndc_x * t * width / height) + up() * (ndc_y * t);
  return {eye(), normalized(d)};
}

Pixel OrbitCamera::project(Vec3 p, float width, float height) const {
  const Vec3 e = eye();
  const Vec3 rel = p - e;
  Pixel out;
  out.depth = dot(rel, forward());
  if (out.depth <= near_plane()) return out;
  const float t = std::tan(0.5f * fovy);
  const float ndc_x = dot(rel, right()) / (out.depth * t * width / height) + shift_x;
  const float ndc_y = dot(rel, up()) / (out.depth * t);
  out.x = (ndc_x + 1.0f) * 0.5f * width;
  out.y = (1.0f - ndc_y) * 0.5f * height;
  out.visible = out.x >= 0 && out.x < width && out.y >= 0 && out.y < height;
  return out;
}

float centred_beside(float panel_left, float panel_right, float width) {
  if (width <= 0) return 0.0f;
  const float left = std::clamp(panel_left, 0.0f, width);
  const float right = std::clamp(panel_right, left, width);
  const float free_right = width - right;
  // A panel that leaves less than a quarter of the window covers it whatever the shift:
  // then the target stays in the middle.
  if (std::max(free_right, left) < 0.25f * width) return 0.0f;
  const float middle = free_right >= left ? 0.5f * (right + width) : 0.5f * left;
  return 2.0f * middle / width - 1.0f;
}

Vec3 Follower::update(Vec3 point, Vec3 expected_move, const Mat3& to_world, Vec3 shown, float jump,
                      float wall_dt) {
  const Vec3 world = to_world * point;
  if (!active_) {
    offset_ = shown - world;
    active_ = true;
  } else {
    const Vec3 off_course = point - (last_ + expected_move);
    if (length(off_course) > jump) offset_ = offset_ - to_world * off_course;
  }
  last_ = point;
  const float dt = wall_dt > 0 ? wall_dt : 0.0f;  // also NaN
  offset_ = offset_ * std::exp(-dt / kGlideSeconds);
  return world + offset_;
}

std::optional<Vec3> intersect_plane(const Ray& ray, const SurfacePlane& plane) {
  const float denom = dot(ray.dir, plane.normal);
  if (std::fabs(denom) < 1e-8f) return std::nullopt;
  const float t = dot(plane.point - ray.origin, plane.normal) / denom;
  if (t < 0) return std::nullopt;
  return ray.origin + ray.dir * t;
}

Ray rotate_ray(const Ray& ray, const Mat3& rot) {
  return {rot * ray.origin, rot * ray.dir};
}

}  // namespace shizuku::viewer
