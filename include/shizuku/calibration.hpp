// Contact angle in degrees -> Abe k_ift: the calibration table and the experiment behind it.
//
// The table holds, for drops of a few resolutions R/s (drop radius over particle spacing), the
// angle measured for each k_ift in the calibration experiment (docs/calibration.md): a water
// drop of radius 1 mm deposited one spacing above a flat plate, settled for 0.3 s, angle from
// the sphere fit of measure_drop. It ships as data/contact_angle_calibration.csv, embedded in
// the library at build time, and `shizuku calibrate` regenerates it.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "shizuku/config.hpp"

namespace shizuku::calibration {

struct Point {
  float resolution = 0;  ///< R / s of the calibration drop
  float k_ift = 0;       ///< [gamma s]
  float angle = 0;       ///< measured static angle [deg]
};

struct Table {
  float beta = 0.9f;  ///< Akinci adhesion the table was measured with
  float c = 15.0f;    ///< Abe threshold
  std::vector<Point> points;
  /// The resolutions present, increasing.
  std::vector<float> resolutions() const;
};

/// The table shipped in data/contact_angle_calibration.csv.
const Table& shipped();

/// Parses the CSV form (comment lines '#', "beta=..", "c=..", header, rows
/// resolution,k_ift,angle). Throws std::invalid_argument naming the line on bad input.
Table parse_csv(const std::string& text);
std::string to_csv(const Table& table, const std::string& comment);

/// Angles reachable at `resolution`: each table resolution's range, interpolated in log(R/s).
std::pair<float, float> angle_range(const Table& table, float resolution);

/// k_ift that gives `angle_deg` for a drop of `resolution` R/s: the angle(k_ift) curve of each
/// table resolution is inverted (piecewise linear, monotone), then interpolated linearly in
/// log(resolution); resolutions outside the table use the nearest one. Angles outside
/// angle_range are clamped (validate() refuses them first).
float k_ift_for(const Table& table, float angle_deg, float resolution);

/// Hysteresis -> Sato et al. k_ca, by the sliding onset. Furmidge's relation says what a
/// hysteresis holds on an incline: m g sin(alpha_c) = gamma w (cos th_R - cos th_A). The
/// kinetic term is what holds a drop in this model (without it a drop slides at 5 deg), so
/// k_ca is calibrated on what it holds: for each k_ca, the critical tilt alpha_c of a 2 mm
/// water drop (500 particles, 90 deg) gives the retention m g sin(alpha_c) / (gamma w) that a
/// hysteresis with that cos th_R - cos th_A would give (docs/calibration.md; remeasured by
/// SlidingValidation.RetentionTableReproduces in tests/validation/sliding_test.cpp).
struct RetentionPoint {
  float k_ca;     ///< [gamma s]
  float retains;  ///< m g sin(alpha_c) / (gamma w): the cos th_R - cos th_A it stands for
};
/// Measured 2026-12-13. Past k_ca = 0.5 the retention falls (k_ca 0.8 held 0.45): the table
/// stops at its maximum.
inline constexpr RetentionPoint kRetention[] = {
    {0.0f, 0.0f}, {0.145f, 0.254f}, {0.285f, 0.390f}, {0.5f, 0.555f}};
/// cos th_R - cos th_A for a static angle and hysteresis (th_A,R = static +- H/2, in 0-180).
float hysteresis_retention(float static_deg, float hysteresis_deg);
/// k_ca for advancing/receding angles th_A = static + H/2, th_R = static - H/2: the inverse of
/// kRetention, piecewise linear; NaN where the hysteresis asks for more than it holds.
float k_ca_for(float static_deg, float hysteresis_deg);
/// The largest hysteresis [deg] around `static_deg` that k_ca can hold (kRetention's maximum).
float max_hysteresis_deg(float static_deg);

/// Resolves the angles a user gives (material, contact_angle_deg, hysteresis_deg) into model
/// constants for a drop of `resolution`: fills k_ift, c, beta and k_ca, and the angles from
/// the material when they were not given. Returns an error message (naming the key under
/// `key`) or an empty string.
std::string resolve_degrees(WettingConfig& w, float resolution, const std::string& key);

/// R / s of the largest drop of a scene: the resolution its wetting is calibrated for.
float scene_resolution(const SceneConfig& scene);

/// The calibration experiment as a scene: a 1 mm water drop at `resolution` R/s on a plate,
/// wetting abe with the table's beta and c and the given k_ift.
SceneConfig experiment(float resolution, float k_ift, float beta, float c);

}  // namespace shizuku::calibration
