// Orbit camera, mouse rays and projection for the viewer. GL-free (unit-tested in
// tests/viewer_logic_test.cpp). Units are the scene's metres; pixels have their origin at the
// top-left corner of the window, y down, as GLFW reports the cursor.
#pragma once

#include <optional>

#include "shizuku/measure.hpp"
#include "shizuku/vec3.hpp"
#include "view_math.hpp"

namespace shizuku::viewer {

struct Ray {
  Vec3 origin;
  Vec3 dir;  ///< unit
};

struct Pixel {
  float x = 0, y = 0;    ///< [px], origin top-left
  float depth = 0;       ///< distance along the view direction [m]
  bool visible = false;  ///< in front of the camera and inside the viewport
};

/// Camera orbiting `target` at `distance`, `yaw` about +y (0 looks along -z), `pitch` up from
/// the horizontal (positive looks down on the scene).
struct OrbitCamera {
  Vec3 target{0, 0, 0};
  float yaw = 0.0f;        ///< [rad]
  float pitch = 0.35f;     ///< [rad], kept within (-89 deg, 89 deg)
  float distance = 0.01f;  ///< [m]
  float fovy = 0.6f;       ///< vertical field of view [rad]
  /// Lens shift in normalised device x: the target is drawn at ndc x = shift_x rather than at
  /// the viewport's centre (0), the view direction unchanged. The viewer sets it with
  /// centred_beside, so that what it looks at sits in the middle of what the panel leaves.
  float shift_x = 0.0f;

  Vec3 eye() const;
  Vec3 forward() const;  ///< unit, from the eye to the target
  Vec3 right() const;    ///< unit, screen right
  Vec3 up() const;       ///< unit, screen up
  float near_plane() const { return distance * 0.02f; }
  float far_plane() const { return distance * 50.0f; }
  Mat4 view() const;
  Mat4 projection(float aspect) const;

  /// Drag to rotate: `dx`, `dy` in pixels of a viewport `height` px high.
  void rotate(float dx, float dy, float height);
  /// Wheel to zoom: each notch moves 15 % closer (positive) or farther (negative).
  void zoom(float notches);
  /// Drag to pan the target in the view plane.
  void pan(float dx, float dy, float height);
  /// Frames the box [lo, hi]: target at its centre, distance so its bounding sphere fills
  /// `fill` of the vertical field of view.
  void frame(Vec3 lo, Vec3 hi, float fill = 0.8f);

  /// The ray through pixel (px, py) of a width x height viewport.
  Ray ray(float px, float py, float width, float height) const;
  /// Where a point lands on a width x height viewport.
  Pixel project(Vec3 p, float width, float height) const;
};

/// The lens shift that centres the target in the wider of the two strips a panel spanning
/// [panel_left, panel_right] px leaves of a `width` px wide viewport; 0 (the middle) where
/// neither strip is a quarter of the width.
float centred_beside(float panel_left, float panel_right, float width);

/// Eases the camera's target after a point that moves smoothly but may jump: the largest drop
/// changing (a split, a new drop as large), following taken up again after a pan or a drag.
/// The point's own motion is followed exactly, and so is the plate's tilt (the point is given
/// in the plate frame); a move of more than `jump` beyond it, and the way from where the
/// camera was when following began, decay with the e-folding time kGlideSeconds of wall time
/// (95 % in three of them) instead of being taken in one frame.
class Follower {
 public:
  static constexpr float kGlideSeconds = 0.25f;  ///< e-folding time of a jump [s]

  /// This frame's target, in the world frame: `point` now and `expected_move`, the point's own
  /// motion since the last call (its velocity times the simulated time), both in the plate
  /// frame, which `to_world` turns into the world's; `shown` the camera's target (where a
  /// glide starts when following begins); `wall_dt` the frame's wall time [s].
  Vec3 update(Vec3 point, Vec3 expected_move, const Mat3& to_world, Vec3 shown, float jump,
              float wall_dt);
  /// The camera holds still (not following): the next update glides from where it is.
  void stop() { active_ = false; }
  bool active() const { return active_; }

 private:
  bool active_ = false;
  Vec3 last_{};    ///< the point at the last update (plate frame)
  Vec3 offset_{};  ///< target minus point, decaying (world frame)
};

/// Intersection of a ray with a plane, only in front of the ray's origin.
std::optional<Vec3> intersect_plane(const Ray& ray, const SurfacePlane& plane);

/// A ray expressed in another frame: origin and direction multiplied by `rot`.
Ray rotate_ray(const Ray& ray, const Mat3& rot);

}  // namespace shizuku::viewer
