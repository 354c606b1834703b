// Drop measurements (DESIGN.md §2): height, footprint, volume, centroid, contact angles.
// Works on plain particle positions so it can be proven on synthetic spherical caps before it
// is trusted on simulations. The estimators are described in docs/measurements.md.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "shizuku/vec3.hpp"

namespace shizuku {

/// The solid surface the drop sits on: a point on it and its outward unit normal.
struct SurfacePlane {
  Vec3 point{0, 0, 0};
  Vec3 normal{0, 1, 0};
};

struct DropMetrics {
  int particles = 0;  ///< particles in the measured (largest connected) drop
  float height = 0;   ///< apex height above the liquid's base plane [m]
  /// Contact-line radius, read off the outline of the two bottom particle slabs [m]
  float footprint_radius = 0;
  /// Radius of the disc the two bottom slabs' particles cover at the rest density (the slab
  /// count, footprint_radius before 2026-12-23): short where the bottom layer is thinned. The
  /// sliding-onset curves were measured with it as Furmidge's width, so the incline keeps it
  /// (docs/measurements.md §4) [m]
  float wetted_radius = 0;
  float volume = 0;         ///< particles x particle volume [m^3]
  float contact_angle = 0;  ///< static angle from a spherical-cap fit [deg]
  /// Static angle of the Young–Laplace drop of this volume that fits the surface, under the
  /// gravity along the plane's normal (MeasureInput::capillary_length); the cap fit's angle
  /// where there is none; NaN where no profile fits or MeasureInput::fit_young_laplace is off
  /// [deg]
  float young_laplace_angle = 0;
  /// Apex height and footprint radius of the drop young_laplace_angle was read off: the fitted
  /// Young–Laplace drop, or the cap where there is no gravity; NaN where young_laplace_angle is.
  /// Against height and footprint_radius they say whether the drop has the shape of one angle
  /// at all (young_laplace_mismatch) [m]
  float young_laplace_height = std::numeric_limits<float>::quiet_NaN();
  float young_laplace_footprint_radius = std::numeric_limits<float>::quiet_NaN();
  float advancing_angle = 0;  ///< front angle along the direction of motion [deg]
  float receding_angle = 0;   ///< back angle along the direction of motion [deg]
  Vec3 centroid;              ///< [m]
  Vec3 centroid_velocity;     ///< [m/s]
  /// Root-mean-square speed of the drop's particles relative to centroid_velocity [m/s]: how
  /// much the liquid moves inside a drop whose shape may be steady (docs/measurements.md §1).
  float internal_speed = 0;
  Vec3 motion_direction{1, 0, 0};  ///< in-plane unit direction used for advancing/receding
  /// Whether motion_direction is the drop's own (its in-plane speed above 1e-4 m/s); if not it
  /// is MeasureInput::motion_hint or the plane's first axis, and advancing / receding are the
  /// front and back angles of a drop at rest along it.
  bool moving = false;
};

struct MeasureInput {
  const float* x = nullptr;
  const float* y = nullptr;
  const float* z = nullptr;
  const float* vx = nullptr;  ///< may be null (velocity reported as zero)
  const float* vy = nullptr;
  const float* vz = nullptr;
  std::size_t count = 0;
  float spacing = 0;          ///< particle spacing s [m]
  float particle_volume = 0;  ///< volume per particle [m^3] (mass / rest density)
  SurfacePlane plane;
  /// sqrt(gamma / (rho g_n)) [m], g_n the gravity towards the plane along its normal; 0 (no
  /// gravity towards it) makes young_laplace_angle the cap fit's angle.
  float capillary_length = 0;
  /// The Young–Laplace fit costs ~40x the rest (7 ms for 150 particles): callers that do not
  /// read young_laplace_angle (the viewer, the calibrations) may turn it off.
  bool fit_young_laplace = true;
  /// Direction of motion to use for advancing/receding when the drop is (nearly) at rest or
  /// the caller knows better (e.g. the push direction). Zero = derive from centroid velocity.
  Vec3 motion_hint{0, 0, 0};
};

/// Measures the largest connected drop among the particles.
DropMetrics measure_drop(const MeasureInput& in);

/// How far its height and footprint relative errors must both stay within for a drop to
/// have the shape of the Young–Laplace drop its angle was read off: the validation's shape
/// tolerance (docs/calibration.md); a difference of one spacing or less is always within.
inline constexpr float kYoungLaplaceShapeTolerance = 0.10f;

/// The measured height and footprint radius relative to those of the drop young_laplace_angle
/// was read off (measured / fitted - 1); NaN where there is no fit or nothing was measured.
struct YoungLaplaceShapeError {
  double height = std::numeric_limits<double>::quiet_NaN();
  double footprint = std::numeric_limits<double>::quiet_NaN();
};
YoungLaplaceShapeError young_laplace_shape_error(const DropMetrics& m);

/// Where a measured drop is not the Young–Laplace drop its young_laplace_angle was read off
/// (its height or footprint differs from that drop's by more than kYoungLaplaceShapeTolerance
/// and more than `spacing`): a sentence that says by how much, and that the angle is then
/// uncertain; empty where the two agree or there is no fit. A frozen or spreading drop, or a
/// liquid that holds its shape, has no single angle (docs/measurements.md §6b).
std::string young_laplace_mismatch(const DropMetrics& m, float spacing);

/// Share of a drop's capillary speed sqrt(gamma / (rho R)) (R the radius of a sphere of its
/// volume) above which its internal_speed is noted.
inline constexpr float kInternalMotionShare = 0.1f;

/// Where a drop's particles move about its centroid faster than kInternalMotionShare of its
/// capillary speed and twice as fast as the drop itself moves (a sliding drop's own flow is of
/// the order of its speed): a sentence that says so, and why it may be (still settling, or a
/// wall that stirs the contact line, docs/models.md "What lets drops relax"); empty otherwise.
/// `surface_tension` [N/m] and `density` [kg/m^3] are the liquid's.
std::string internal_motion_note(const DropMetrics& m, float surface_tension, float density);

/// The connected drops among `count` particles, joined by links shorter than 1.5 spacings as
/// in measure_drop: for each particle the number of its drop, 0 the largest, then in order of
/// size (equal sizes by their first particle); -1 for a particle whose position is not finite.
std::vector<int> label_drops(const float* x, const float* y, const float* z, std::size_t count,
                             float spacing);

/// Particles of a spherical cap of contact angle `theta_deg` sitting on the plane y = 0,
/// sampled on a cubic lattice of spacing s (centres at y = s/2, 3s/2, ...), with volume as
/// close as the lattice allows to `volume`. For testing the estimators.
struct CapSample {
  std::vector<float> x, y, z;
  float sphere_radius = 0;  ///< R of the analytic cap
  float height = 0;         ///< analytic cap height
  float footprint = 0;      ///< analytic contact-line radius
};
CapSample sample_spherical_cap(float theta_deg, float volume, float spacing);

/// The same for the Young–Laplace drop of that angle and volume under capillary length
/// `capillary_length` (reference::young_laplace); sphere_radius is its apex radius.
CapSample sample_young_laplace_drop(float theta_deg, float volume, float spacing,
                                    float capillary_length);

}  // namespace shizuku
