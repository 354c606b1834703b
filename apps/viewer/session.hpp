// A viewer session without any drawing: the World built from the scene, and what the user
// changes live (pause, tilt, pushes, wetting, new drops). The GL front end (view_command.cpp)
// only translates input into calls on this class and draws its world. Unit-tested without GL.
#pragma once

#include <memory>
#include <string>

#include "controls.hpp"
#include "shizuku/config.hpp"
#include "shizuku/world.hpp"

namespace shizuku::viewer {

class Session {
 public:
  /// Builds the world (throws std::invalid_argument as World does).
  explicit Session(SceneConfig scene);

  World& world() { return *world_; }
  const World& world() const { return *world_; }
  const SceneConfig& scene() const { return scene_; }

  /// Rebuilds the world from the scene; keeps tilt and the wetting chosen in the session.
  void reset();
  /// Threads of the simulation from now on, also after a reset (0 = all).
  void set_threads(int threads);

  bool paused = false;
  Tilt tilt;
  Vec3 key_accel;   ///< from the arrow keys, plate frame [m/s^2]
  Vec3 drag_accel;  ///< from a mouse drag, plate frame [m/s^2]

  /// The wetting of solid 0 as edited live (starts as the scene's).
  const WettingConfig& wetting() const { return wetting_; }
  /// Applies a new wetting to every solid (throws std::invalid_argument on bad values, and
  /// then keeps the previous one).
  void set_wetting(const WettingConfig& w);

  /// Adds a drop of the scene's first drop's size whose lowest point sits one spacing above
  /// `surface_point` (plate frame). Returns false with `error` set when the point is off the
  /// solids' extent in x and z or the world refuses (overlap with a solid).
  bool drop_at(Vec3 surface_point, std::string* error);

  /// Interactive frame: as many steps as the controller allows for a frame that took
  /// `frame_wall_dt` [s]; returns the steps taken (0 when paused).
  int advance_frame(double frame_wall_dt);
  /// Deterministic frame for headless use: steps until the world time reaches `t` [s],
  /// clipping the last step to land on it. Returns the steps taken.
  int advance_to(double t);
  /// One step (the "step" button while paused).
  void single_step();

  /// Why the simulation stopped: a step that threw (a blow-up: no finite time step); empty
  /// while it runs. Once set, the session is paused and does not step until reset().
  std::string failure;

  SubstepController controller;

  /// Measures the drop every `measure_every` simulated seconds into `history`.
  MetricHistory history;
  DropMetrics last_metrics;
  double last_measure_time = 0;  ///< the world's time of last_metrics [s]
  double measure_every = 2e-3;
  /// The measured drop's centroid carried to the world's time by its measured velocity, in
  /// the plate frame: what the camera follows, moving every frame although the drop is
  /// measured only every `measure_every`.
  Vec3 drop_centre_now() const;
  /// Whether that centre is over the solids: within their extent in x and z grown by the
  /// drop's radius, and not below them by more than that (above them, falling onto them, is
  /// over). A drop that slid or fell off the plate is not followed; with no solids, always.
  bool drop_over_plate() const;
  /// last_metrics.young_laplace_angle, the angle the relaxing liquid's tables promise, is
  /// refitted at most every `young_laplace_every` simulated seconds, as the fit costs ~40x the
  /// rest of a measurement (7 ms at 150 particles, 34 ms at 4,200), and carried in between.
  double young_laplace_every = 0.05;

  /// Figures of the last frame, for the readouts.
  int last_substeps = 0;
  double last_sim_seconds = 0;  ///< wall time of the last frame's steps
  double last_sim_advance = 0;  ///< simulated time advanced in the last frame [s]

  /// The plane of the plate the drops sit on (plate frame).
  SurfacePlane plate_plane() const;

 private:
  void apply_inputs();
  void maybe_measure();
  /// One world step; on failure sets `failure`, pauses and returns false.
  bool step_world(double max_dt);

  SceneConfig scene_;
  WettingConfig wetting_;
  std::unique_ptr<World> world_;
  Vec3 solids_lo_, solids_hi_;  ///< the solids' extent (plate frame)
  double next_measure_ = 0;
  double next_fit_ = 0;
};

/// Bounds of the fluid in the world (drawing) frame, the plate tilted by `tilt`.
void fluid_bounds(const World& world, const Tilt& tilt, Vec3* lo, Vec3* hi);

/// The camera a session opens with: from the front-right and a little above, the drops
/// filling about 40 % of the height so the plate around them is seen. Fixed afterwards, so
/// frames of a recording share one view.
OrbitCamera default_camera(const World& world, const Tilt& tilt);

}  // namespace shizuku::viewer
