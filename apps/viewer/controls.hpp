// The viewer's GL-free controls: plate tilt as rotated gravity, pushes from keys and mouse
// drags, and the controller that picks simulation substeps per frame. Unit-tested without GL.
#pragma once

#include <cstddef>
#include <vector>

#include "camera.hpp"
#include "shizuku/config.hpp"
#include "shizuku/measure.hpp"
#include "shizuku/vec3.hpp"

namespace shizuku::materials {
struct Material;
}

namespace shizuku::viewer {

/// Tilt of the plate, degrees about the world x and z axes. The simulation never moves its
/// boundary particles: it stays in the plate's frame and gravity turns instead; the renderer
/// draws everything rotated by plate_rotation() so the plate is seen tilted.
struct Tilt {
  float x_deg = 0.0f;  ///< about x: a slope along z
  float z_deg = 0.0f;  ///< about z: a slope along x (positive raises the +x end)
};

/// Rotation from the plate (simulation) frame to the world (drawing) frame.
Mat3 plate_rotation(const Tilt& tilt);
/// Gravity in the plate frame for world gravity `g_world` [m/s^2]: R^T g.
Vec3 plate_gravity(Vec3 g_world, const Tilt& tilt);

/// In-plane unit directions on the plate (simulation frame) for "screen right" and "screen
/// up" (away from the viewer): the camera's axes brought into the plate frame and projected
/// onto the plane with normal `plate_normal`.
struct ScreenAxes {
  Vec3 right;
  Vec3 away;
};
ScreenAxes screen_axes_on_plate(const OrbitCamera& camera, const Tilt& tilt, Vec3 plate_normal);

/// Acceleration from the arrow keys (each -1, 0 or +1), screen-relative, of `magnitude`.
Vec3 key_push(int right, int away, const ScreenAxes& axes, float magnitude);

/// Acceleration pulling the drop's centroid towards the point the mouse drags it to, in the
/// plate's plane: gain * (target - centroid) clipped to `max_accel` [m/s^2].
Vec3 drag_pull(Vec3 target, Vec3 centroid, Vec3 plate_normal, float gain, float max_accel);

/// The "hysteresis [deg]" slider of a scene's drop at a static angle: whether the liquid's
/// sliding-onset calibration covers the drop (the relaxing liquid's curves hold at about
/// 110-670 particles and 100-130 deg, the long-range liquid's at about 360-670 particles and
/// 115-155 deg; the cohesive liquid's wherever its angle table reaches),
/// the slider's end (the most the kinetic term holds there, rounded down to 0.1 deg), and the
/// k_ca a hysteresis maps to.
struct HysteresisSlider {
  bool offered = false;
  float most_deg = 0.0f;
};
HysteresisSlider hysteresis_slider(const SceneConfig& scene, float static_deg);
float hysteresis_k_ca(const SceneConfig& scene, float static_deg, float hysteresis_deg);

/// A material preset (src/core/wetting/materials.hpp) as the panel offers it for a scene's
/// drop: whether the liquid's angle table reaches its static angle here, and the hysteresis
/// the sliders get: its published advancing - receding, down to what the kinetic term holds
/// (hysteresis_slider), 0 where no sliding-onset curves cover the drop.
struct MaterialChoice {
  const materials::Material* material = nullptr;
  bool reachable = false;
  float lo_deg = 0.0f, hi_deg = 0.0f;  ///< the angles the liquid reaches at this resolution
  /// Out of this (cohesive) liquid's reach, but within the relaxing liquid's here: the liquid
  /// is chosen when the world is built, so that takes a restart.
  bool relaxing_reaches = false;
  bool hysteresis_offered = false;  ///< whether sliding-onset curves cover the drop here
  float hysteresis_deg = 0.0f;
  bool hysteresis_clipped = false;  ///< less than its published hysteresis (or none offered)
};
std::vector<MaterialChoice> material_choices(const SceneConfig& scene);

/// Live state of the panel's wetting widgets.
struct WettingUi {
  int model = 0;  ///< 0 abe, 1 abe + kinetic, 2 akinci, 3 none
  bool by_angle = false;
  float angle = 90.0f;
  float hysteresis = 0.0f;        ///< [deg], with "abe + kinetic" by contact angle: sets k_ca
  bool hysteresis_shown = false;  ///< whether the slider was offered this frame (calibrated here)
  float kinetic_k_ca = 0.04f;     ///< remembered while "abe" (k_ca = 0) is selected
  int material = -1;  ///< the preset (materials::kMaterials) the angles came from, -1 none
};

/// The panel's widgets for a scene's wetting. A material gives the angles the world was
/// built with, as resolve_degrees fills them in.
WettingUi wetting_ui_from(WettingConfig w);

/// Chooses how many World::step() calls a frame runs so the frame rate stays interactive:
/// the frame's wall budget minus the measured drawing time (but at least `min_sim_share` of
/// the frame), divided by the measured cost of one step (both smoothed), and no more than
/// keeps the simulation at `speed` x real time.
class SubstepController {
 public:
  double target_frame_seconds = 1.0 / 60.0;  ///< wanted frame period [s]
  double speed = 1.0;        ///< cap: simulated seconds per wall second; <= 0 = no cap
  int max_substeps = 20000;  ///< hard cap per frame
  /// When drawing alone takes longer than a frame, the simulation still gets this share of it.
  double min_sim_share = 0.25;

  /// Substeps for the coming frame. `frame_wall_dt` is the wall time of the last frame [s],
  /// `next_dt` the time step the world will take [s]. Always >= 1.
  int substeps(double frame_wall_dt, double next_dt) const;
  /// Reports that `steps` steps took `seconds` of wall time.
  void record_simulation(int steps, double seconds);
  /// Reports that drawing (and everything else in the frame but the steps) took `seconds`.
  void record_render(double seconds);

  double step_seconds() const { return step_cost_; }
  double render_seconds() const { return render_cost_; }

 private:
  double step_cost_ = 0;    ///< smoothed wall seconds per step, 0 = not measured yet
  double render_cost_ = 0;  ///< smoothed wall seconds of the rest of a frame
};

/// Time series of drop metrics for the plots (bounded: oldest samples dropped).
struct MetricHistory {
  std::size_t capacity = 600;
  std::vector<float> time, advancing, receding, contact, height_mm, footprint_mm;
  void add(float t, const DropMetrics& m);
  void clear();
  std::size_t size() const { return time.size(); }
};

}  // namespace shizuku::viewer
