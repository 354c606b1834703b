// Contact angle in degrees -> wetting constants: the calibration tables and the experiments
// behind them.
//
// A table holds, for drops of a few resolutions R/s (drop radius over particle spacing), the
// angle measured for each value of one constant in a calibration experiment
// (docs/calibration.md): a water drop of radius 1 mm on a flat plate, angle from the sphere
// fit of measure_drop. For the cohesive (default) liquid the constant is Abe k_ift (the drop
// deposited one spacing above the plate, settled for 0.3 s: data/contact_angle_calibration.csv);
// for the relaxing liquid it is the adhesion beta (deposited as caps of 45 and 110 deg, 0.2 s:
// data/relaxing_angle_calibration.csv). Both are embedded in the library at build time, and
// `shizuku calibrate` regenerates them.
#pragma once

#include <functional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "shizuku/config.hpp"

namespace shizuku {
struct DropMetrics;
}

namespace shizuku::calibration {

/// The wetting constant a table sweeps: Abe k_ift (the cohesive liquid, at a fixed beta) or the
/// adhesion beta (the relaxing liquid, k_ift = 0) or the solid's colour in the surface normals
/// (the relaxing liquid below its beta table, at a fixed beta).
enum class Parameter { kKift, kBeta, kColour };

struct Point {
  float resolution = 0;  ///< R / s of the calibration drop
  float value = 0;       ///< the swept constant: k_ift [gamma s] or beta [-]
  float angle = 0;       ///< measured static angle [deg]; a mean over placements where measured so
};

/// How a table's angles were read off the settled drops: by the spherical-cap fit
/// (DropMetrics::contact_angle) or by the Young–Laplace fit (DropMetrics::young_laplace_angle,
/// `shizuku calibrate --young-laplace`). A drop the table sets to an angle has that angle by
/// that fit; the two differ where gravity flattens the drop (docs/measurements.md).
enum class AngleFit { kSphericalCap, kYoungLaplace };

struct Table {
  Parameter parameter = Parameter::kKift;
  AngleFit fit = AngleFit::kSphericalCap;  ///< the line "fit=young-laplace"; cap fit without
  float beta = 0.9f;  ///< Akinci adhesion a k_ift or colour table was measured with
  float c = 15.0f;    ///< Abe threshold
  std::vector<Point> points;
  /// The resolutions present, increasing.
  std::vector<float> resolutions() const;
};

/// The tables shipped in data/: contact_angle_calibration.csv (the cohesive liquid, angle
/// against k_ift) and relaxing_angle_calibration.csv (the relaxing liquid, angle against beta).
const Table& shipped();
const Table& shipped_relaxing();
/// relaxing_colour_calibration.csv: the relaxing liquid's angles below its beta table, against
/// the solid's colour at the table's fixed beta (docs/calibration.md).
const Table& shipped_relaxing_colour();

/// long_range_angle_calibration.csv: the long-range liquid's angle against beta (k_ift 0).
const Table& shipped_long_range();

/// The relaxing liquid's constants for an angle: beta from its beta table where that reaches
/// (colour 0), below it the colour table's beta and colour.
struct RelaxingWetting {
  float beta = 0;
  float colour = 0;
};
RelaxingWetting relaxing_wetting_for(float angle_deg, float resolution);
/// Angles the relaxing liquid reaches at `resolution`: the colour table's lowest to the beta
/// table's highest.
std::pair<float, float> relaxing_angle_range(float resolution);
/// The table for a liquid.
const Table& shipped_for(LiquidModel liquid);
/// The angle of a settled drop as a table with `fit` reads it: its contact_angle or its
/// young_laplace_angle.
float angle_by(const DropMetrics& m, AngleFit fit);
/// "spherical-cap" or "young-laplace", as in the table's fit= line and summary.json.
const char* fit_name(AngleFit fit);

/// Parses the CSV form (comment lines '#', "beta=..", "c=..", "fit=spherical-cap" or
/// "fit=young-laplace" (how its angles were measured; the cap fit if absent), the header
/// resolution,k_ift,angle_deg or resolution,beta,angle_deg, rows; each resolution's angle
/// must grow with k_ift or fall as beta grows). Throws std::invalid_argument naming `source`
/// and the line on bad input.
Table parse_csv(const std::string& text, const std::string& source = "calibration table");
std::string to_csv(const Table& table, const std::string& comment);

/// Angles reachable at `resolution`: each table resolution's range, interpolated in log(R/s)
/// as value_for does.
std::pair<float, float> angle_range(const Table& table, float resolution);
/// Angles a liquid's calibration reaches at `resolution`: the cohesive k_ift table's range,
/// relaxing_angle_range, or the long-range beta table's range.
std::pair<float, float> liquid_angle_range(LiquidModel liquid, float resolution);

/// The constant (k_ift or beta) that gives `angle_deg` for a drop of `resolution` R/s: the
/// angle curve of each table resolution is inverted (piecewise linear, made monotone: a running
/// maximum along growing k_ift or falling beta), then interpolated linearly in log(resolution);
/// resolutions outside the table use the nearest one, and one within 1 % of a table resolution
/// uses that one alone (as retention() does). Angles outside angle_range are clamped
/// (validate() refuses them first).
float value_for(const Table& table, float angle_deg, float resolution);

/// R/s of the sliding experiment's drop unless given: 500 particles.
inline constexpr float kInclineResolution = 4.924f;
/// The drops' radii [m]: the angle tables' experiment (and relaxing_experiment) and the sliding
/// experiment's. `shizuku calibrate --spacing S` asks for R/s = radius / S.
inline constexpr float kExperimentRadius = 1.0e-3f;
inline constexpr float kInclineRadius = 2.0e-3f;

/// Hysteresis -> Sato et al. k_ca, by the sliding onset. Furmidge's relation says what a
/// hysteresis holds on an incline: m g sin(alpha_c) = gamma w (cos th_R - cos th_A). The
/// kinetic term is what holds a drop in this model (without it a drop slides at 5 deg), so
/// k_ca is calibrated on what it holds: for each k_ca, the critical tilt alpha_c of a 2 mm
/// water drop (500 particles, 90 deg) gives the retention m g sin(alpha_c) / (gamma w) that a
/// hysteresis with that cos th_R - cos th_A would give (docs/calibration.md). Regenerated by
/// `shizuku calibrate --k-ca ...` (incline_experiment, sliding_onset), and remeasured by
/// SlidingValidation.RetentionCurveReproduces in tests/validation/sliding_test.cpp.
/// Single onsets scatter by about +-14 % about a smooth curve (a 500-particle drop's creep is
/// chaotic), so the calibration is the least-squares fit of the measured points to
///   retention(k_ca) = max (1 - exp(-k_ca / scale)),
/// used up to the largest k_ca measured; it is inverted in closed form.
struct RetentionCurve {
  float max;       ///< retention k_ca tends to [-]
  float scale;     ///< k_ca of 63 % of it [gamma s]
  float k_ca_max;  ///< the largest k_ca measured: the curve is not used beyond [gamma s]
  float at(float k_ca) const;
  /// k_ca that retains `retention`; NaN beyond at(k_ca_max).
  float inverse(float retention) const;
  /// The least-squares fit to measured (k_ca, retention) points (with (0, 0) implied), for
  /// `shizuku calibrate --k-ca`; k_ca_max is the largest k_ca given.
  static RetentionCurve fit(const std::vector<std::pair<float, float>>& points);
};
/// Measured 2026-12-17, `shizuku calibrate --k-ca 0.1,0.145,0.2,0.285,0.35,0.5,0.65,0.8`
/// (docs/calibration.md), with the angle table's eight-placement row for R/s 4.92: rms
/// residual 0.016. At R/s 4.92 (500 particles).
inline constexpr RetentionCurve kRetention{0.622f, 0.308f, 0.8f};
/// The same k_ca holds a coarser drop more and a finer one less (docs/calibration.md, "At other
/// resolutions"): at 4003 particles any k_ca from 0.1 to 0.8 holds the drop to 14-16 deg and no
/// further. So the curve is measured at four resolutions, `calibrate --k-ca ... --resolutions
/// R` (the 4003-particle one takes about 55 min per k_ca on one core).
struct RetentionAt {
  float resolution;  ///< R/s of the incline experiment's drop
  RetentionCurve curve;
};
inline constexpr RetentionAt kRetentionCurves[] = {
    {3.300f, {1.215f, 0.574f, 0.5f}},  // 151 particles, 2026-12-17, rms residual 0.012
    {4.924f, kRetention},
    {5.800f, {0.383f, 0.159f, 0.8f}},  // 817 particles, 2026-12-17, rms residual 0.017
    {9.850f, {0.215f, 0.030f, 0.8f}},  // 4003 particles, 2026-12-16, rms residual 0.008
};
/// What k_ca holds depends on the drop's static angle too (docs/calibration.md, "At other
/// angles"): kRetentionCurves are measured on 90 deg drops, and a 110 deg drop holds a third to
/// a half of what they promise (a 70 deg one about as much). These curves are measured on drops
/// of other angles, each at one resolution, by `calibrate --k-ca ... --angle A --resolutions R`.
struct RetentionAtAngle {
  float angle;       ///< static angle of the incline drop [deg]; sorted, not 90
  float resolution;  ///< R/s it was measured at; sorted within an angle
  RetentionCurve curve;
};
inline constexpr RetentionAtAngle kRetentionAtAngles[] = {
    // 500 particles, k_ift of 70 deg, 2026-12-17, rms 0.020: within 10 % of the 90 deg curve
    {70.0f, 4.924f, {0.521f, 0.198f, 0.8f}},
    {105.0f, 4.924f, {0.535f, 0.348f, 0.8f}},  // 500 particles, k_ift 0.63, 2026-12-17, rms 0.024
    // 624 particles, k_ift 1.27, 2026-12-17, rms 0.023: near linear (the fit's scale is at its
    // bound), from k_ca 0.444 / 0.8 / 1.2; 1.6 and more hold the drop at 50 deg
    {110.0f, 5.300f, {3.742f, 10.0f, 1.2f}},
    // 817 particles, k_ift of 110 deg, 2026-12-17, rms 0.001: 25-46 % more than the 5.3 curve
    // carried here by the 90 deg curves' ratio gives (docs/calibration.md, "At other angles")
    {110.0f, 5.800f, {0.595f, 1.083f, 1.2f}},
};
/// The retention k_ca gives a drop of `resolution` R/s and static angle `angle_deg`.
/// At 90 deg: the curves of kRetentionCurves interpolated linearly in log(R/s), the nearest one
/// outside them, one within 1 % of `resolution` alone. At other angles: linearly in angle
/// between that and the kRetentionAtAngles about it (the first below them, the last beyond
/// them). An angle measured at two resolutions or more is interpolated the same way between
/// them; outside them (or with one resolution), its nearest curve is carried from the
/// resolution it was measured at to `resolution` by the ratio of the 90 deg curves there (an
/// assumption, which the 110 deg curves at R/s 5.3 and 5.8 do not bear out: docs/calibration.md).
float retention(float k_ca, float resolution, float angle_deg = 90.0f);
/// The largest k_ca measured at `resolution` and `angle_deg`: the smallest of the measured
/// k_ca ranges of the curves retention() weighs (the 90 deg curves only where they are weighed
/// themselves, not where they carry another angle's curve to a resolution).
float k_ca_max(float resolution, float angle_deg = 90.0f);
/// The static angle of the sliding experiment of each liquid [deg]: 90 for the cohesive liquid
/// (kRetention); 120 for the relaxing liquid, whose beta table starts near 102 deg, and for the
/// long-range liquid.
inline constexpr float kKineticAngle = 90.0f;
inline constexpr float kKineticAngleRelaxing = 120.0f;
float kinetic_angle(LiquidModel liquid);
/// cos th_R - cos th_A for a static angle and hysteresis (th_A,R = static +- H/2, in 0-180).
float hysteresis_retention(float static_deg, float hysteresis_deg);
/// k_ca for advancing/receding angles th_A = static + H/2, th_R = static - H/2 on a drop of
/// `resolution` R/s and that static angle: the inverse of retention(); NaN where the hysteresis
/// asks for more than it holds.
float k_ca_for(float static_deg, float hysteresis_deg, float resolution = kInclineResolution);
/// The largest hysteresis [deg] around `static_deg` that k_ca can hold on a drop of `resolution`
/// and that static angle (retention() at k_ca_max()).
float max_hysteresis_deg(float static_deg, float resolution = kInclineResolution);

/// The relaxing liquid's sliding-onset curves (its kinetic term acts on every particle near
/// the solid: kinetic_contact_angle::receives_resistance), measured at R/s 4.924 (500
/// particles) by `calibrate --k-ca 0.1,0.2,0.3,0.4,0.5,0.6(,0.8) --liquid relaxing --angle A
/// --placements 4` (2026-12-22, 10 and 13 min on 2 cores) and at R/s 3.3 (151 particles, the
/// paper's scale) by `calibrate --k-ca 0.1,0.15,...,0.5(,0.55,0.6,0.7,0.8) --liquid relaxing
/// --angle A --resolutions 3.3 --placements 4` (2026-12-21, 9 and 15 min on 2 cores): each
/// point the mean of four placements, fitted where all four had an onset (docs/calibration.md).
/// Sorted by angle, then by resolution.
inline constexpr RetentionAtAngle kRelaxingRetention[] = {
    {110.0f, 3.300f, {1.585f, 0.885f, 0.35f}},  // rms 0.012; at 0.4, 0.45 two of four held
    {110.0f, 4.924f, {1.065f, 0.623f, 0.5f}},   // rms 0.030; at 0.6 two of four had an onset
    {120.0f, 3.300f, {1.058f, 0.828f, 0.6f}},   // rms 0.019; at 0.7, 0.8 two of four held
    {120.0f, 4.924f, {0.803f, 0.651f, 0.8f}},   // rms 0.025; at 0.1 three of four had an onset
};
/// The long-range liquid's sliding-onset curves, measured as the relaxing liquid's are (the
/// 2 mm drop, `calibrate --k-ca 0.05,0.1,...,0.35 --liquid long_range --angle A [--resolutions
/// 3.3] --placements 4`, 2026-12-25; docs/calibration.md, "The long-range liquid on an
/// incline"), at 500 particles only: at 151 particles, and at 110 deg and below, the onset is a
/// switch (the drop runs at 5 deg up to a k_ca that then holds it to 40-50 deg), not a curve.
/// Sorted by angle, then by resolution.
inline constexpr RetentionAtAngle kLongRangeRetention[] = {
    // rms 0.014; linear (about 2.8 k_ca: the fit's scale at its bound, max / scale the slope)
    // up to 0.25, where the drop holds to 42 deg; at 0.05 and 0.3 two of four had an onset
    {120.0f, 4.924f, {27.783f, 10.0f, 0.25f}},
    {130.0f, 4.924f, {1.348f, 0.475f, 0.35f}},  // rms 0.034; at 0.05 one of four had an onset
    {140.0f, 4.924f, {0.689f, 0.391f, 0.4f}},   // rms 0.018; at 0.05 and 0.1 it ran at 5 deg
    // rms 0.003, from k_ca 0.3, 0.4 and 0.5 alone: up to 0.15 it ran at 5 deg, at 0.2 three of
    // four did (below 0.3 the fit, through (0, 0), is not measured)
    {150.0f, 4.924f, {0.706f, 0.563f, 0.5f}},
};
/// The curves of a liquid whose angle beta sets: kRelaxingRetention or kLongRangeRetention;
/// none for the cohesive liquid (its curves are kRetentionCurves and kRetentionAtAngles).
std::span<const RetentionAtAngle> retention_curves(LiquidModel liquid);
/// Where those are used: static angles within retention_angle_span() of a measured one, and
/// drops from 10 % below the coarsest resolution an angle was measured at to 10 % above its
/// finest; a hysteresis elsewhere is refused for those liquids (a drop of another resolution
/// holds another share, as the cohesive liquid's curves show). The span is 10 deg for the
/// relaxing liquid and 5 for the long-range one, whose onset changes in kind within 10 deg:
/// at 110 deg and below its drop runs at 5 deg up to a k_ca that then holds it to 40-50 deg
/// (docs/calibration.md, "The long-range liquid on an incline").
inline constexpr float kRetentionResolutionSpan = 0.10f;
inline constexpr float kRetentionAngleSpan = 10.0f;
inline constexpr float kLongRangeRetentionAngleSpan = 5.0f;
float retention_angle_span(LiquidModel liquid);
/// Whether a liquid's sliding-onset curves cover a drop of `resolution` at `static_deg`
/// (always, for the cohesive liquid: its curves are carried to any resolution and angle).
bool retention_covers(LiquidModel liquid, float static_deg, float resolution);
/// The retention k_ca gives a drop of `liquid` of `resolution` R/s at `static_deg`. For the
/// cohesive liquid, retention() above; for the others, each measured angle's curves linearly in
/// log(R/s) between the two about `resolution` (the nearest outside them), then linearly in
/// angle between the two measured angles about `static_deg` (the nearest outside them). NaN (as
/// below) for a liquid without curves.
float retention(LiquidModel liquid, float k_ca, float static_deg,
                float resolution = kInclineResolution);
/// k_ca for a hysteresis on a drop of `liquid` (the inverse of that retention); NaN where it
/// asks for more than the curves hold.
float k_ca_for(LiquidModel liquid, float static_deg, float hysteresis_deg,
               float resolution = kInclineResolution);
/// The largest hysteresis [deg] around `static_deg` a liquid's curves hold at `resolution`.
float max_hysteresis_deg(LiquidModel liquid, float static_deg,
                         float resolution = kInclineResolution);

/// Resolves the angles a user gives (material, contact_angle_deg, hysteresis_deg) into model
/// constants for a drop of `resolution` of `fluid`: fills k_ift, c, beta and k_ca (the cohesive
/// liquid) or beta with k_ift = 0 and k_ca (the relaxing and long-range liquids,
/// kRelaxingRetention and kLongRangeRetention), and the angles from the material when they were not
/// given. Returns an error message (naming the key under `key`) or an empty string.
std::string resolve_degrees(WettingConfig& w, const FluidConfig& fluid, float resolution,
                            const std::string& key);

/// R / s of the largest drop of a scene: the resolution its wetting is calibrated for.
float scene_resolution(const SceneConfig& scene);

/// The sliding experiment behind kRetention: a water drop of `radius` (default 2 mm, Bond
/// number 0.54) at `resolution` R/s (default 4.92, 500 particles) with a static angle and
/// hysteresis in degrees (hysteresis < 0: none given; set k_ca yourself), one spacing above a plate
/// that runs from -3 radii to 30 radii along +x, the downhill direction; of the cohesive liquid or,
/// with `liquid` kRelaxing or kLongRange, of relaxing_liquid() or long_range_liquid(). `placement`
/// > 0 moves the drop across the plate's boundary lattice (placement_offset; 0, the centre, is
/// where kRetention was measured).
SceneConfig incline_experiment(float angle_deg, float hysteresis_deg, float radius = kInclineRadius,
                               LiquidModel liquid = LiquidModel::kCohesive,
                               float resolution = kInclineResolution, int placement = 0);
/// The drop a liquid's sliding onset is measured on (kRetention: the cohesive one): the incline
/// experiment at kinetic_angle(liquid), or at `angle_deg` if > 0, (k_ift or beta from the angle
/// table) with k_ca given directly, the drop at `placement` (incline_experiment). Throws
/// std::invalid_argument if the table misses that angle.
SceneConfig incline_experiment_with_k_ca(float k_ca, LiquidModel liquid = LiquidModel::kCohesive,
                                         float resolution = kInclineResolution,
                                         float angle_deg = -1.0f, int placement = 0);

/// One tilt of the sliding experiment: settled 0.2 s on the level plate, tilted (gravity
/// turned about z, downhill +x), `transient` for the transient (kTiltTransient, 0.15 s, unless
/// given), then measured over a 0.3 s window in 30 frames (shortened if the drop nears the plate's
/// end). It counts as sliding if its centroid moved downhill more than half a spacing over the
/// window (0.67 mm/s for the 2 mm drop): drops held by the kinetic term creep at 1-3 mm/s before
/// they run, so the definition of sliding matters to a few degrees, and the table and the
/// validation share this one.
struct TiltRun {
  float tilt = 0;  ///< [deg]
  bool slid = false;
  double speed = 0;                    ///< mean downhill centroid speed over the window [m/s]
  double adv = 0, rec = 0, width = 0;  ///< window means: angles [deg], 2 x footprint radius [m]
  double weight = 0;                   ///< m g of the drop [N]
  double k_ca = 0;                     ///< the kinetic constant the run used [gamma s]
};
/// The transient before the window that sliding_onset and the sliding-onset curves use [s].
inline constexpr double kTiltTransient = 0.15;
/// A transient long enough for the angles of a creeping drop [s]: its advancing - receding
/// keeps growing for 0.3-0.5 s after the tilt (the relaxing PTFE drop just above its onset:
/// 3-7 deg over the first 0.2 s, 18 deg from 0.3 s on; docs/calibration.md, "Sliding onsets
/// as means"), so Furmidge's k is formed from a run with this one.
inline constexpr double kSteadyTiltTransient = 0.6;
TiltRun tilt_run(const SceneConfig& scene, float tilt_deg, int threads = 0,
                 double transient = kTiltTransient);

/// The critical tilt by bisection between 5 and 50 deg until the bracket is under
/// `precision_deg`: `held` is the steepest run that held, `slid` the gentlest that slid.
/// `bracketed` is false if the drop slid at 5 deg or held at 50 (then the bisection stops).
struct Onset {
  TiltRun held, slid;
  std::vector<TiltRun> runs;  ///< every tilt run, in the order run
  bool bracketed = false;
  float critical() const { return 0.5f * (held.tilt + slid.tilt); }
  /// m g sin(alpha_c) / (gamma w), w the width of the steepest drop that held.
  double retention(float gamma) const;
};
/// The onsets of one drop at several placements (incline_experiment's `placement`), as one
/// point of a sliding-onset curve: means over the placements that bracketed an onset.
struct OnsetMean {
  int placements = 0, bracketed = 0;
  float held = 0, slid = 0;  ///< mean tilts [deg]
  float sd = 0;              ///< of the critical tilts [deg]
  double width = 0;          ///< mean width of the steepest drops that held [m]
  double retention = 0;      ///< mean Onset::retention
  /// Every placement bracketed an onset. Otherwise the means leave out the drops that held at
  /// 50 deg (or slid at 5) and are biased: such a point is not fitted.
  bool complete() const { return placements > 0 && bracketed == placements; }
};
OnsetMean mean_onset(const std::vector<Onset>& onsets, float gamma);
/// `on_run`, if given, is called after every tilt run (a progress line: at 4000 particles each
/// takes minutes).
Onset sliding_onset(const SceneConfig& scene, float precision_deg = 2.5f, int threads = 0,
                    const std::function<void(const TiltRun&)>& on_run = {});

/// The calibration experiment as a scene: a 1 mm water drop at `resolution` R/s on a plate,
/// wetting abe with the table's beta and c and the given k_ift. `placement` > 0 puts the same
/// drop at another spot of the plate's boundary lattice (placement_offset); 0 is the centre.
SceneConfig experiment(float resolution, float k_ift, float beta, float c, int placement = 0);

/// Where placement p puts the calibration drop's centre, in x and z, as fractions of the
/// particle spacing s: points of the additive sequence (p a1, p a2) mod 1 with the plastic
/// number's a1, a2 (Roberts' R2 sequence), scaled to [0, 1/2), the boundary lattice's cell
/// (solids are sampled at s / 2). Placement 0 gives (0, 0).
std::pair<float, float> placement_offset(int placement);

/// Mean and standard deviation (n - 1) of settled angles; sd 0 for one value.
std::pair<float, float> mean_and_sd(const std::vector<float>& angles);

/// The relaxing liquid's calibration experiment: the same drop and plate, the relaxing liquid,
/// adhesion `beta` with k_ift = 0, deposited as a spherical cap of `cap_deg` one spacing above
/// the plate and settled for 0.2 s. The table holds the mean over caps of 45 and 110 deg (a
/// liquid without history settles to the same angle from both; docs/calibration.md).
/// `placement` puts the drop at another spot of the plate's boundary lattice
/// (placement_offset; 0: the table's single runs at R/s 4.924-9.85).
/// With `liquid` kLongRange, the long-range liquid's experiment instead (long_range_liquid(),
/// colour 0, settled for kLongRangeSettle: its beta table).
SceneConfig relaxing_experiment(float resolution, float beta, float cap_deg, float colour = 0,
                                int placement = 0, LiquidModel liquid = LiquidModel::kRelaxing);
/// How long the long-range liquid's calibration drops settle [s]: its first beta curve's drops
/// settled in 0.3 s (docs/models.md); the relaxing liquid's settle in 0.2.
inline constexpr float kLongRangeSettle = 0.3f;
/// The fixed beta of the relaxing liquid's colour table: its beta table's 0.9 row, so that
/// the colour table's colour-0 row is that row's experiment.
inline constexpr float kRelaxingColourBeta = 0.9f;
inline constexpr float kRelaxingCaps[2] = {45.0f, 110.0f};
/// The relaxing liquid's colour-set angles that the wetted layer cuts (colour above 0.7,
/// wetted_layer::kCutFromColour: below about 90 deg at R/s 9.85) are noted for drops of Bond
/// number kColourNoteBond and more (wetting_notes). At Bo 5, put down as a sphere, 45, 60 and
/// 75 deg settle at 57, 63 and 83 deg, while 90 and 100 deg (colours 0.65 and 0.51, uncut)
/// settle within 4 deg; at Bo 1 the validation's 45 and 75 deg drops are within 1 deg
/// (docs/calibration.md, "Puddles of the colour-set angles"). Until 2026-12-24 the note began at
/// colour 1.25 (about 60 deg), measured before the cut grew with the colour; since then 75 deg had
/// settled at 83 deg unnoted.
inline constexpr float kColourNoteColour = 0.7f;
inline constexpr double kColourNoteBond = 2.0;
/// The long-range liquid's puddles below about 115 deg keep how they were put down (its 1 mm
/// drops do not): at Bo 5 and 100 deg, 4003 particles, dropped as a sphere it stayed as far as
/// it spread (84 deg by the Young-Laplace fit, 23 % low), put down gently it stood steeper
/// (100.7 deg, 4.70 mm high: 7.7 % above Young-Laplace at 100 deg); at 130 deg the dropped puddle
/// is within 2 % of Young-Laplace. Noted (wetting_notes) for beta above kLongRangeNoteBeta (about
/// 115 deg) on drops of Bond number kColourNoteBond and more.
inline constexpr float kLongRangeNoteBeta = 2.8f;
/// Bond number rho g R^2 / gamma of a scene's largest drop (R from scene_resolution), with the
/// magnitude of its gravity.
double scene_bond_number(const SceneConfig& scene);
/// The Bond number from which the cohesive liquid's drops are noted as missing their angle
/// (wetting_notes): at 0.54 (PTFE's 2 mm drop) the validation's drop set to 110 deg settles at
/// 75-82 deg, at 0.98 and 5 the drops set to 45-125 deg at 19-76 deg.
inline constexpr double kCohesiveNoteBond = 0.5;
/// One line per solid whose wetting does not give what was asked for a known reason, measured:
/// on the cohesive liquid, an angle in degrees (contact_angle_deg or a material) for a drop of
/// Bond number kCohesiveNoteBond or more (its yield stress: such drops settle tens of degrees
/// off); on a liquid with a curvature term, a colour above kColourNoteColour on a drop of
/// Bond number kColourNoteBond or more (it settles steeper), naming the solid and its colour;
/// on the long-range liquid, a beta above kLongRangeNoteBeta on such a drop (it keeps its
/// deposit) unless the scene settles it gently (simulation.settle_time > 0);
/// and, on a resolved scene (World::scene(), whose angles in degrees have set their constants),
/// each raw constant the scene gave (WettingConfig::raw_given) that the angles replaced, with
/// both values. Empty for every other scene.
std::vector<std::string> wetting_notes(const SceneConfig& scene);

}  // namespace shizuku::calibration
