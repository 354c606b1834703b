// Long validation of wetting physics (label `validation`, `bash scripts/validate.sh`):
//  - angles in degrees: the same target at two resolutions 2x apart in spacing;
//  - drop shapes against the Young–Laplace (Bashforth–Adams) profile solved in the project,
//    for the same volume, angle and capillary length, over a grid of angles and Bond numbers;
//  - the puddle height against 2 l_c sin(theta / 2).
// Each case is printed as a row (measured, reference, error, tolerance); with
// SHIZUKU_VALIDATION_REPORT set, the rows are also written there as a Markdown table.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "drop_fixture.hpp"
#include "report.hpp"
#include "shizuku/calibration.hpp"
#include "shizuku/young_laplace.hpp"
#include "wetting/materials.hpp"

namespace shizuku {
namespace {

using validation::record;

/// How a drop is put down. Both start as a sphere one spacing above the plate:
///  - kDropped: it falls and spreads freely, inertia and all (the cohesive liquid's tables
///    were measured so);
///  - kGentle: for the first half of the run its velocities are damped with a time of half
///    its capillary time, sqrt(rho R^3 / gamma) / 2 (1.9 ms for 1 mm, 28 ms for 6.1 mm), then it
///    moves freely (simulation.settle_time, with settle_damping "auto"). A dropped drop spreads
///    past its footprint by inertia; where the contact line has a hysteresis it stops at the
///    receding end of it instead of at the static angle. (The relaxing liquid's colour-set
///    angles had one at fine resolution until the wetted layer, docs/models.md; dropped, its
///    45 deg drop at 4003 particles now ends at 40.7 deg with a flat top, gently at 44.0.)
enum class Deposit { kDropped, kGentle };

/// A water drop of radius R at resolution R/s with a target static angle, settled on a plate.
/// With `profile`, also its outline: (distance from the axis, height of the top particle + s)
/// in bins one spacing wide. `placement` puts it at another spot of the plate's boundary
/// lattice (calibration::placement_offset). With `material`, the solid is that preset (its
/// published static angle and hysteresis) instead of `angle_deg`.
DropMetrics settle(float radius, float resolution, float angle_deg, float duration,
                   std::vector<std::pair<double, double>>* profile = nullptr,
                   const FluidConfig& fluid = FluidConfig{}, int placement = 0,
                   Deposit deposit = Deposit::kDropped, const std::string& material = {}) {
  const SceneConfig sc = testing::sessile_drop(radius, resolution, angle_deg, duration, fluid,
                                               deposit == Deposit::kGentle, placement, material);
  const float s = radius / resolution;
  World w(sc);
  testing::run_until(w, duration);
  const DropMetrics m = w.measure();
  if (profile) {
    const FluidParticles& f = w.fluid();
    const float y0 = *std::min_element(f.y.begin(), f.y.end());
    std::vector<double> top(std::size_t(8 * radius / s) + 1, -1);
    for (std::size_t i = 0; i < f.size(); ++i) {
      const double d = std::hypot(f.x[i] - m.centroid.x, f.z[i] - m.centroid.z);
      const std::size_t bin = std::size_t(d / s);
      if (bin < top.size()) top[bin] = std::max(top[bin], double(f.y[i] - y0 + s));
    }
    for (std::size_t b = 0; b < top.size(); ++b)
      if (top[b] > 0) profile->push_back({(double(b) + 0.5) * s, top[b]});
  }
  return m;
}

const double kLc = testing::kWaterCapillaryLength;

/// A settled drop's angle as the liquid's tables measure it (calibration::AngleFit): the angle
/// its target means. And the row's name for it.
calibration::AngleFit table_fit(const FluidConfig& fluid) {
  return calibration::shipped_for(fluid.liquid).fit;
}
float table_angle(const DropMetrics& m, const FluidConfig& fluid) {
  return calibration::angle_by(m, table_fit(fluid));
}
const char* table_angle_name(const FluidConfig& fluid) {
  return table_fit(fluid) == calibration::AngleFit::kYoungLaplace ? "angle (Young-Laplace fit)"
                                                                  : "angle";
}

// The fast case CI runs (ctest test `validation_fast`): 75 deg at 1200 particles (74.95 deg
// in the native build, docs/validation.md; an ASan build of an earlier table gave 74.8, and
// 90 deg gave 88.4 and 93.9). (Not 150:
// single 150-particle runs are chaotic, and a build with another summation order, the ASan
// one, settled the same drop at 75.8 deg instead of 88.8.)
TEST(WettingValidation, FastAngleAt1200Particles) {
  const DropMetrics m = settle(1.0e-3f, 6.6f, 75.0f, 0.3f);
  record({"resolution", "target 75 deg, R/s 6.6 (fast, CI)", "angle", m.contact_angle, 75, 5.0,
          false});
}

// Single small drops are chaotic: at 150 particles, k_ift 0.24 / 0.245 / 0.25 / 0.255 / 0.26
// settled at 83.0 / 75.0 / 65.1 / 80.3 / 66.3 deg (sd 7.6; 2.5 at 500 particles). So the angle
// a resolution gives is the mean over drops put down at other spots of the plate (the
// calibration table's placements), and the row names their sd: what one drop may be off by.
/// Mean settled angle (and its sd, and the drop's particle count) of `placements` drops put
/// down at placements 32 and up, spots the calibration tables (placements 0-19) were not
/// measured at.
struct PlacementMean {
  float mean, sd;
  int particles;
};
PlacementMean placement_mean(float resolution, float target, int placements,
                             const FluidConfig& fluid) {
  constexpr int kFirstPlacement = 32;
  std::vector<float> angles;
  int particles = 0;
  for (int p = 0; p < placements; ++p) {
    const DropMetrics m =
        settle(1.0e-3f, resolution, target, 0.3f, nullptr, fluid, kFirstPlacement + p);
    angles.push_back(table_angle(m, fluid));
    particles = m.particles;
  }
  const auto [mean, sd] = calibration::mean_and_sd(angles);
  return {mean, sd, particles};
}

void same_angle_rows(float resolution, int placements) {
  for (float target : {75.0f, 90.0f}) {
    const PlacementMean a = placement_mean(resolution, target, placements, FluidConfig{});
    char name[96];
    std::snprintf(name, sizeof name, "target %.0f deg, R/s %.1f (%d p), mean of %d, sd %.1f deg",
                  double(target), double(resolution), a.particles, placements, double(a.sd));
    record({"resolution", name, "angle", a.mean, target, 5.0, false});
  }
}

// ~150 and ~1200 particles: spacing 2x apart; fewer placements where runs cost more and scatter
// less. At 150 particles single drops scatter by sd 3-7 deg, so the mean of twenty (standard
// error ~1.3 deg, against a table row of twenty means) makes the 5 deg tolerance a test of the
// calibration rather than of luck: with ten on each side the 75 deg row read 77.8 and 80.85 in
// two runs that differed only in thread count. At 1200 particles single drops scatter by sd
// 3-4 deg near 90 (35 placements at k_ift 0.08-0.15: sd 3.4-3.7), and a mean of three against a
// table point of four (sd 7.7 at k_ift 0.1) left their difference a standard error of ~4 deg;
// eight, against the table's 35 placements there (sd 4-5 per drop), leave ~2 deg: 74.9 and
// 88.9 deg for 75 and 90 (2026-12-24). Two tests, so that ctest runs them side by side.
TEST(WettingValidation, SameAngleAtTwoResolutions150Particles) {
  same_angle_rows(3.3f, 20);
}
TEST(WettingValidation, SameAngleAtTwoResolutions1200Particles) {
  same_angle_rows(6.6f, 8);
}

// Is the particle liquid a liquid? Two cases that need no wetting model to interpret:
//  - a free hemisphere (no gravity, no solid near) must round up into a sphere: its second
//    moments <x^2> / <y^2> go from 3.3 to 1 within a few capillary times (t_c = 3.7 ms for a
//    1 mm drop; it is run for 0.1 s);
//  - a drop's settled shape must not depend on how it was put down: the same drop at the same
//    target angle, deposited as spherical caps of 45 and 110 deg, must settle to the same angle.
// A liquid with a yield stress (a "soft solid") fails both: it keeps whatever shape its
// momentum ran out in. These are the cases behind the shape rows (docs/calibration.md).
/// <r_h^2>/<y^2> of a free 1 mm hemisphere (1204 particles, no gravity) after 0.1 s.
double free_hemisphere_aspect(const FluidConfig& fluid) {
  World w(testing::free_hemisphere(fluid));
  testing::run_until(w, 0.1);
  return testing::hemisphere_aspect(w.fluid());
}

TEST(WettingValidation, FreeHemisphereRoundsUpIntoASphere) {
  record({"liquid", "free hemisphere, 0.1 s (1204 p)", "<r_h^2>/<y^2>",
          free_hemisphere_aspect(FluidConfig{}), 1.0, 0.1, false, ""});
  record({"liquid", "same, relaxing liquid (cohesion 0.5, curvature 0.19)", "<r_h^2>/<y^2>",
          free_hemisphere_aspect(relaxing_liquid()), 1.0, 0.1, false, ""});
  record({"liquid", "same, long-range liquid (cohesion 2.2 reaching 3 s)", "<r_h^2>/<y^2>",
          free_hemisphere_aspect(long_range_liquid()), 1.0, 0.1, false, ""});
}

/// The drop of `sc` deposited as a cap of `cap_deg` (its base one spacing above the plate at
/// the origin), settled for `duration`.
DropMetrics settle_from_cap(SceneConfig sc, float cap_deg, double duration) {
  sc.drops[0].cap_angle_deg = cap_deg;
  sc.drops[0].center = {0, sc.simulation.particle_spacing, 0};  // base one spacing up
  World w(sc);
  testing::run_until(w, duration);
  return w.measure();
}

/// Settled angle of a 1 mm drop (1204 particles) deposited as a cap of `cap_deg`, by the fit
/// of the liquid's tables.
float settled_from_cap(const SceneConfig& sc, float cap_deg) {
  const float a = table_angle(settle_from_cap(sc, cap_deg, 0.3), sc.fluid);
  std::printf("deposited as a %.0f deg cap: settled at %.1f deg\n", double(cap_deg), double(a));
  return a;
}

/// The "liquid" row of a 1 mm drop of `fluid` asked for `angle` at R/s 6.6 (1204 particles): the
/// angle it settles at put down as a cap of 110 deg, less that from a cap of 45 deg.
void deposit_row(const char* name, const FluidConfig& fluid, float angle) {
  SceneConfig sc = calibration::experiment(6.6f, 0.0f, 0.9f, 15.0f);
  sc.fluid = fluid;
  sc.solids[0].wetting.contact_angle_deg = angle;
  record({"liquid", name, "angle difference", settled_from_cap(sc, 110) - settled_from_cap(sc, 45),
          0.0, 5.0, false});
}

TEST(WettingValidation, SettledAngleDoesNotDependOnTheDeposit) {
  // 75 deg: put down as caps of 45 and 110 deg instead of a sphere one spacing above the plate.
  deposit_row("75 deg, deposited at 110 vs 45 deg (1204 p)", FluidConfig{}, 75);
  // The relaxing liquid at 120 deg (its beta table; the table's own runs are at these caps
  // too, so this row is about the deposit, and the next group about the angle).
  deposit_row("relaxing liquid, 120 deg: at 110 vs 45 deg", relaxing_liquid(), 120);
}

TEST(LongRangeValidation, SettledAngleDoesNotDependOnTheDeposit) {
  // The long-range liquid at 120 deg (its beta table, measured from these caps too).
  deposit_row("long-range liquid, 120 deg: at 110 vs 45 deg", long_range_liquid(), 120);
}

TEST(RelaxingValidation, LowAngleDoesNotDependOnTheDeposit) {
  // The relaxing liquid at 60 deg, set by the solid's colour (below its beta table).
  deposit_row("relaxing liquid, 60 deg (colour): at 110 vs 45 deg", relaxing_liquid(), 60);
}

// The relaxing liquid in degrees (its beta table, data/relaxing_angle_calibration.csv),
// deposited the third way, as a sphere one spacing above the plate, at R/s 4.924 and 9.85
// (500 and 4000 particles: spacing 2x apart), each angle by the fit the tables were measured
// with (table_angle). Single 500-particle drops scatter (150 deg, placements 0-7: 146.7-157.4
// deg by the cap fit, sd 3.6, 2026-12-17), so
// that row is the mean of eight placements, 32 and up as in same_angle_rows; the 4000-particle
// row is one drop (placement 32).
TEST(RelaxingValidation, SameAngleAtTwoResolutions) {
  for (float target : {110.0f, 125.0f, 150.0f}) {
    for (const auto& [res, placements] : {std::pair{4.924f, 8}, std::pair{9.85f, 1}}) {
      const PlacementMean a = placement_mean(res, target, placements, relaxing_liquid());
      char name[96];
      if (placements > 1)
        std::snprintf(name, sizeof name,
                      "relaxing, target %.0f deg, R/s %.2f (%d p), mean of %d, sd %.1f deg",
                      double(target), double(res), a.particles, placements, double(a.sd));
      else
        std::snprintf(name, sizeof name, "relaxing, target %.0f deg, R/s %.2f (%d p)",
                      double(target), double(res), a.particles);
      record({"relaxing", name, table_angle_name(relaxing_liquid()), a.mean, target, 5.0, false});
    }
  }
}

// And at the paper's scale, about 150 particles (R/s 3.3, its tables' coarsest row, measured
// at placements 0-7): the mean of twenty placements from 32 on, as for the cohesive liquid's
// 150-particle rows, since single drops this small scatter; three angles of the beta table
// and one below it, by the solid's colour.
TEST(RelaxingValidation, SameAngleAt150Particles) {
  for (float target : {75.0f, 110.0f, 125.0f, 150.0f}) {
    const PlacementMean a = placement_mean(3.3f, target, 20, relaxing_liquid());
    char name[96];
    std::snprintf(name, sizeof name,
                  "relaxing, target %.0f deg, R/s 3.3 (%d p), mean of 20, sd %.1f deg",
                  double(target), a.particles, double(a.sd));
    record({"relaxing", name, table_angle_name(relaxing_liquid()), a.mean, target, 5.0, false});
  }
}

// The long-range liquid in degrees (data/long_range_angle_calibration.csv), dropped as a
// sphere one spacing above the plate (its table was measured from caps; it has no deposit
// history), at R/s 4.924 (the mean of eight placements from 32 on) and 9.85 (one drop), and at
// the paper's scale, R/s 3.3 (the mean of twenty), each by the Young-Laplace fit.
void long_range_angle_rows(float resolution, int placements) {
  const FluidConfig fluid = long_range_liquid();
  for (float target : {100.0f, 130.0f}) {
    const PlacementMean a = placement_mean(resolution, target, placements, fluid);
    char name[112];
    if (placements > 1)
      std::snprintf(name, sizeof name,
                    "long-range, target %.0f deg, R/s %.3g (%d p), mean of %d, sd %.1f deg",
                    double(target), double(resolution), a.particles, placements, double(a.sd));
    else
      std::snprintf(name, sizeof name, "long-range, target %.0f deg, R/s %.3g (%d p)",
                    double(target), double(resolution), a.particles);
    record({"long-range", name, table_angle_name(fluid), a.mean, target, 5.0, false});
  }
}
TEST(LongRangeValidation, SameAngleAtTwoResolutions) {
  long_range_angle_rows(4.924f, 8);
  long_range_angle_rows(9.85f, 1);
}
TEST(LongRangeValidation, SameAngleAt150Particles) {
  long_range_angle_rows(3.3f, 20);
}

// A low angle, set by the solid's colour, at the same two resolutions, deposited gently (as the
// shape rows). Before the wetted layer a colour-set angle had a hysteresis at fine resolution
// (at 4000 particles, 45 deg asked, the drop stayed anywhere from 30.6 to 47.7 deg), and this
// row read 67.2 deg at 4003 particles; with it, 59.7 (docs/models.md, "The wetted layer").
TEST(RelaxingValidation, LowAngleAtTwoResolutions) {
  for (float res : {4.924f, 9.85f}) {
    const DropMetrics m =
        settle(1.0e-3f, res, 60.0f, 0.3f, nullptr, relaxing_liquid(), 0, Deposit::kGentle);
    char name[80];
    std::snprintf(name, sizeof name, "relaxing (gentle), target 60 deg (colour), R/s %.2f (%d p)",
                  double(res), m.particles);
    record({"relaxing", name, table_angle_name(relaxing_liquid()),
            table_angle(m, relaxing_liquid()), 60.0, 5.0, false});
  }
}

/// The Young–Laplace rows of one settled drop (R/s 9.85, 4000 particles): two comparisons with
/// the Young–Laplace drop of the same volume and capillary length:
///  - at the target angle (young-laplace rows): the shape the user asked for;
///  - at the angle whose footprint is the measured one (shape rows): whether the height that
///    gravity and surface tension give a drop of that footprint is right, whatever its angle.
/// The sphere-fit angle is compared with the target only for small drops, where the drop is
/// a spherical cap; a flattened drop is not, and its cap-fit angle means nothing. Writes the
/// outline to <prefix>profile_<target>_<10 R in mm>.dat for the plots. `where` is the drop's
/// resolution R/s, the solid's material (none: `target` through the liquid's table) and the
/// group its young-laplace and shape rows are filed under.
struct Where {
  float resolution = 9.85f;
  std::string material;
  std::string group = "young-laplace", shape_group = "shape";
};
DropMetrics shape_rows(float target, float radius, const FluidConfig& fluid, Deposit deposit,
                       const std::string& tag, const std::string& prefix, const Where& where = {}) {
  const float duration = radius < 2e-3f ? 0.3f : 0.5f;
  std::vector<std::pair<double, double>> outline;
  const DropMetrics m = settle(radius, where.resolution, target, duration, &outline, fluid, 0,
                               deposit, where.material);
  const double v = m.volume;
  const double bond = reference::bond_number(v, kLc);
  const reference::SessileDrop yl = reference::young_laplace(v, target, kLc);
  const double theta_a = reference::angle_for_footprint(v, m.footprint_radius, kLc);
  const reference::SessileDrop same_footprint = reference::young_laplace(v, theta_a, kLc);
  char name[160];
  std::snprintf(name, sizeof name, "%sBo %.2f, target %.0f deg (%d p)", tag.c_str(), bond,
                double(target), m.particles);
  record({where.group, name, "height", m.height, yl.height, 0.10, true});
  record({where.group, name, "footprint", m.footprint_radius, yl.footprint_radius, 0.10, true});
  char q[64];
  std::snprintf(q, sizeof q, "height at %.0f deg", theta_a);
  if (theta_a < reference::kFootprintAngleMaxDeg - 0.1)
    record({where.shape_group, name, q, m.height, same_footprint.height, 0.10, true});
  else  // the bisection's end: no drop of this volume has so small a footprint
    std::printf(
        "%s: no shape row: the footprint %.3g mm is below that of every Young-Laplace "
        "drop of this volume (up to %.0f deg); the footprint row says by how much\n",
        name, 1e3 * double(m.footprint_radius), reference::kFootprintAngleMaxDeg);
  // The angle of the Young–Laplace drop that fits the surface particles, at every size (the
  // cap fit reads a drop flattened by gravity low: measure_test.cpp, docs/measurements.md).
  record(
      {where.group, name, "angle (Young-Laplace fit)", m.young_laplace_angle, target, 5.0, false});
  // Small drops: the spherical cap of the same volume and target angle, where the Young-Laplace
  // drop is one within 5 % in height and footprint (a 1 mm drop up to 110 deg: at 125 deg its
  // footprint is 5.1 % wider than the cap's, at 150 deg 17 %).
  const reference::SessileDrop cap = reference::spherical_cap(v, target);
  if (std::fabs(cap.height / yl.height - 1) < 0.05 &&
      std::fabs(cap.footprint_radius / yl.footprint_radius - 1) < 0.05) {
    record({"spherical-cap", name, "height", m.height, cap.height, 0.10, true});
    record(
        {"spherical-cap", name, "footprint", m.footprint_radius, cap.footprint_radius, 0.10, true});
    record({"spherical-cap", name, "angle", m.contact_angle, target, 5.0, false});
  } else if (bond < 0.5) {
    std::printf(
        "%s: no spherical-cap rows: the Young-Laplace drop is %+.1f %% / %+.1f %% off "
        "the cap's height / footprint\n",
        name, 100 * (cap.height / yl.height - 1),
        100 * (cap.footprint_radius / yl.footprint_radius - 1));
  }
  if (radius > 5e-3f)  // R > 2 l_c: on the way to a puddle
    record({"puddle", name, "height", m.height, reference::puddle_height(target, kLc), 0.15, true});
  const std::string path =
      validation::data_path(prefix + "profile_" + std::to_string(std::lround(target)) + "_" +
                            std::to_string(std::lround(radius * 1e4)) + ".dat");
  if (!path.empty()) {  // the drop's outline, then the Young–Laplace profiles [mm]
    std::ofstream out(path);
    out << "# " << name << ": measured outline (r, height)\n";
    for (const auto& [rr, hh] : outline) out << 1e3 * rr << " " << 1e3 * hh << "\n";
    for (const reference::SessileDrop* d : {&yl, &same_footprint}) {
      out << "\n\n# Young-Laplace (r, height)\n";
      for (std::size_t i = 0; i < d->r.size(); ++i)
        out << 1e3 * d->r[i] << " " << 1e3 * (d->height - d->z[i]) << "\n";
    }
  }
  return m;
}

// The shape rows of one target angle at Bond numbers 0.14, 1 and 5 (R = 1, 2.7, 6.1 mm); the
// settled puddle (6.1 mm) is returned.
DropMetrics shapes_at(float target, const FluidConfig& fluid, Deposit deposit,
                      const std::string& tag, const std::string& prefix) {
  DropMetrics puddle;
  for (float radius : {1.0e-3f, 2.7e-3f, 6.1e-3f})
    puddle = shape_rows(target, radius, fluid, deposit, tag, prefix);
  return puddle;
}

// The cohesive liquid at four angles (45-125 deg, within the range its table reaches at 4000
// particles), dropped as a sphere, the protocol its table was measured with. One test per
// angle (about 7 min each on one core), so that ctest -j runs them side by side and none nears
// the validation tests' one-hour time limit.
void cohesive_shapes(float target) {
  shapes_at(target, {}, Deposit::kDropped, "", "");
}
TEST(WettingValidation, ShapesMatchYoungLaplaceAt45Deg) {
  cohesive_shapes(45.0f);
}
TEST(WettingValidation, ShapesMatchYoungLaplaceAt75Deg) {
  cohesive_shapes(75.0f);
}
TEST(WettingValidation, ShapesMatchYoungLaplaceAt100Deg) {
  cohesive_shapes(100.0f);
}
TEST(WettingValidation, ShapesMatchYoungLaplaceAt125Deg) {
  cohesive_shapes(125.0f);
}

// The relaxing liquid. Its drops are deposited gently (Deposit): its tables were measured from
// caps, not from a dropped sphere, and below the beta table a dropped drop lands with a flat top
// (45 deg, 4003 p: height -18.5 %; docs/scene_format.md, "When to settle").
DropMetrics relaxing_shapes(float target) {
  return shapes_at(target, relaxing_liquid(), Deposit::kGentle, "relaxing (gentle), ", "relaxing_");
}

// Whether the relaxing puddle (6.1 mm, Bo 5) of a colour-set angle keeps its deposit: the
// puddle of the shape rows, put down gently as a sphere, against the same drop put down gently
// as a spherical cap whose footprint is 8 % wider than the Young-Laplace drop's at the target,
// so that it has to recede. A liquid with no history settles both at one angle, as the 1 mm
// drops of the colour table nearly do (its caps of 45 and 110 deg within 3.1 deg at 37 of its
// 39 points; at 45 deg asked, caps of 25 and 70 deg within 1.8 deg). The probes of
// 2026-12-24 (docs/calibration.md, "Puddles of the colour-set angles"): at 45 deg 56.7 and
// 46.5 deg at 0.5 s (54.6 and 44.0 at 1.5 s, both at rest), at 75 deg 83.6 and 83.3.
void puddle_deposit_row(float target, const DropMetrics& from_sphere) {
  const double v = from_sphere.volume;
  const double wide = 1.08 * reference::young_laplace(v, target, kLc).footprint_radius;
  double lo = 5, hi = target;  // the cap's footprint shrinks as its angle grows
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (lo + hi);
    (reference::spherical_cap(v, mid).footprint_radius > wide ? lo : hi) = mid;
  }
  const float cap = float(0.5 * (lo + hi));
  constexpr float kRadius = 6.1e-3f, kDuration = 0.5f;
  const DropMetrics m = settle_from_cap(
      testing::sessile_drop(kRadius, 9.85f, target, kDuration, relaxing_liquid(), true), cap,
      kDuration);
  char name[200];
  std::snprintf(name, sizeof name,
                "relaxing (gentle), Bo %.2f, target %.0f deg (%d p): from a sphere %.1f deg, from "
                "a %.1f deg cap 8 %% wider %.1f deg",
                reference::bond_number(v, kLc), double(target), m.particles,
                double(from_sphere.young_laplace_angle), double(cap),
                double(m.young_laplace_angle));
  record({"puddle", name, "angle difference (Young-Laplace fit)",
          from_sphere.young_laplace_angle - m.young_laplace_angle, 0.0, 5.0, false});
}

// At two angles of its beta table.
TEST(RelaxingValidation, ShapesMatchYoungLaplace) {
  relaxing_shapes(110.0f);
  relaxing_shapes(125.0f);
}

// And at two angles below it, set by the solid's colour (data/relaxing_colour_calibration.csv);
// one test each, so that ctest -j runs them side by side.
TEST(RelaxingValidation, ShapesMatchYoungLaplaceAt45Deg) {
  puddle_deposit_row(45.0f, relaxing_shapes(45.0f));
}
TEST(RelaxingValidation, ShapesMatchYoungLaplaceAt75Deg) {
  puddle_deposit_row(75.0f, relaxing_shapes(75.0f));
}

// And at 150 deg (beta about 0.5 by the Young-Laplace fit), the end of the 45-150 deg grid.
TEST(RelaxingValidation, ShapesMatchYoungLaplaceAt150Deg) {
  relaxing_shapes(150.0f);
}

// The long-range liquid, dropped as a sphere (its 1 mm drops have no deposit history), at two
// angles of its table; one test each, so that ctest -j runs them side by side. At 100 deg its
// puddle (6.1 mm, Bo 5) also settles from a gentle deposit, which does not overshoot its
// footprint: at R/s 6.6 the dropped one spread to 10.4 mm and stayed there (3.2 mm high, 89 deg
// by the fit), the gentle one stood at 9.6 mm (4.8 mm high, 106 deg), where Young-Laplace at
// 100 deg is 9.7 mm and 4.4 mm (probes of 2026-12-25). The row says how far apart the two end.
void long_range_puddle_deposit_row(float target, const DropMetrics& dropped) {
  constexpr float kRadius = 6.1e-3f, kDuration = 0.5f;
  const DropMetrics gentle =
      settle(kRadius, 9.85f, target, kDuration, nullptr, long_range_liquid(), 0, Deposit::kGentle);
  char name[200];
  std::snprintf(name, sizeof name,
                "long-range, Bo %.2f, target %.0f deg (%d p): dropped %.1f deg (%.2f mm high), "
                "gently %.1f deg (%.2f mm high)",
                reference::bond_number(dropped.volume, kLc), double(target), gentle.particles,
                double(dropped.young_laplace_angle), 1e3 * double(dropped.height),
                double(gentle.young_laplace_angle), 1e3 * double(gentle.height));
  record({"puddle", name, "angle difference (Young-Laplace fit)",
          dropped.young_laplace_angle - gentle.young_laplace_angle, 0.0, 5.0, false});
}
TEST(LongRangeValidation, ShapesMatchYoungLaplaceAt100Deg) {
  long_range_puddle_deposit_row(100.0f, shapes_at(100.0f, long_range_liquid(), Deposit::kDropped,
                                                  "long-range, ", "long_range_"));
}
TEST(LongRangeValidation, ShapesMatchYoungLaplaceAt130Deg) {
  shapes_at(130.0f, long_range_liquid(), Deposit::kDropped, "long-range, ", "long_range_");
}

// "A 2 mm water drop on PTFE set by its published angle behaves like one" (issue 3): the drop
// of the sliding-onset rows (R 2 mm, Bond number 0.54) against the Young-Laplace drop of its
// volume at PTFE's static 110 deg, at the resolution those rows use (R/s 5.3, 624 p, the
// coarsest that reaches 110 deg with PTFE's 26 deg of hysteresis) and at the shape grid's (9.85,
// 4003 p). The paper's liquid by the preset ("material": "ptfe": k_ift and, for the
// hysteresis, k_ca) at 5.3, where the table holds that hysteresis, and by the static angle at
// 9.85, where it does not; dropped, as its tables were measured. The relaxing liquid by the
// static angle (it takes no hysteresis in degrees), put down gently, as its shape rows are.
TEST(WettingValidation, PtfeDropHasItsPublishedShape) {
  const materials::Material* ptfe = materials::find("ptfe");
  ASSERT_NE(ptfe, nullptr);
  const float theta = ptfe->static_deg;
  for (float res : {5.3f, 9.85f}) {
    const bool preset = res < 6;
    const std::string how = preset ? "ptfe (preset)" : "ptfe's static angle";
    char tag[96];
    std::snprintf(tag, sizeof tag, "R 2.0 mm, %s, R/s %.3g, ", how.c_str(), double(res));
    const std::string r10 = preset ? "53" : "985";  // the plot's file names
    shape_rows(theta, 2.0e-3f, {}, Deposit::kDropped, tag, "ptfe_cohesive_" + r10 + "_",
               {res, preset ? "ptfe" : "", "material", "material shape"});
    std::snprintf(tag, sizeof tag, "relaxing (gentle), R 2.0 mm, ptfe's static angle, R/s %.3g, ",
                  double(res));
    shape_rows(theta, 2.0e-3f, relaxing_liquid(), Deposit::kGentle, tag,
               "ptfe_relaxing_" + r10 + "_", {res, "", "material", "material shape"});
  }
}

// The same on the long-range liquid, by the static angle (it takes no hysteresis in degrees
// yet), dropped, at the shape grid's resolution.
TEST(LongRangeValidation, PtfeDropHasItsPublishedShape) {
  const materials::Material* ptfe = materials::find("ptfe");
  ASSERT_NE(ptfe, nullptr);
  shape_rows(ptfe->static_deg, 2.0e-3f, long_range_liquid(), Deposit::kDropped,
             "long-range, R 2.0 mm, ptfe's static angle, R/s 9.85, ", "ptfe_long_range_985_",
             {9.85f, "", "material", "material shape"});
}

}  // namespace
}  // namespace shizuku
