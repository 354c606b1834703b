// `shizuku calibrate`: regenerates a calibration by running its experiment for every value
// asked, in parallel (one single-threaded run per core):
//  - default: the k_ift table (data/contact_angle_calibration.csv, calibration::experiment) for
//    every resolution and k_ift;
//  - --betas: the relaxing liquid's beta table (data/relaxing_angle_calibration.csv,
//    calibration::relaxing_experiment from both of its caps); --relaxing-colours: its colour
//    table (data/relaxing_colour_calibration.csv, the same experiment at kRelaxingColourBeta);
//  - --k-ca: a sliding-onset curve of calibration::kRetentionCurves, at one --resolutions R/s
//    (500 particles unless given; --liquid relaxing: the same measurement on the relaxing
//    liquid, which has no such curve; docs/calibration.md).
// With --check, each table is checked: for each angle a fresh experiment at the interpolated
// constant, measured against target. With --placements M, each point of the k_ift table (and
// each check) is the mean over M placements of the drop on the plate, each cap of a point
// of the relaxing tables the mean over M placements, and each k_ca's retention the mean of M
// onsets.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "shizuku/calibration.hpp"
#include "shizuku/io/results.hpp"
#include "shizuku/world.hpp"
#include "tools.hpp"

namespace shizuku::cli {
namespace {

using Clock = std::chrono::steady_clock;

/// The fit the table is measured by: the spherical-cap fit, or with --young-laplace the
/// Young–Laplace fit (written into the table's fit= line).
calibration::AngleFit fit_of(const CalibrateOptions& opt) {
  return opt.young_laplace ? calibration::AngleFit::kYoungLaplace
                           : calibration::AngleFit::kSphericalCap;
}

/// A settled drop's angle by the table's fit, and whether it has no single angle (its height or
/// footprint off the fitted Young–Laplace drop's: young_laplace_mismatch; never flagged by the
/// cap fit, which fits no such drop).
struct Reading {
  float angle = 0;
  bool no_single_angle = false;
};

/// The settled drop's reading by that fit (the costly Young–Laplace fit only where it is read).
Reading angle_of(const World& w, const CalibrateOptions& opt) {
  const DropMetrics m = w.measure({}, opt.young_laplace);
  return {calibration::angle_by(m, fit_of(opt)),
          !young_laplace_mismatch(m, w.constants().spacing).empty()};
}

/// " (no single angle)" after a progress line's angle where the drop has none.
const char* shape_mark(const Reading& r) {
  return r.no_single_angle ? " (no single angle)" : "";
}

/// After a table: how many of its drops had no single angle, if any.
void note_no_single_angle(const std::vector<char>& off) {
  const auto n = std::count(off.begin(), off.end(), char(1));
  if (n > 0)
    std::printf(
        "note: %td of %zu drops have no single angle: their height or footprint is more than "
        "10 %% and a spacing off the Young-Laplace drop fitted to them (frozen or still "
        "spreading), so their points are uncertain (docs/measurements.md, section 6b)\n",
        n, off.size());
}

/// The estimator, for the tables' comment lines.
std::string estimator(const CalibrateOptions& opt) {
  return opt.young_laplace ? "the Young-Laplace fit (--young-laplace)" : "the spherical-cap fit";
}

/// False (and says which) where a point has no angle: the Young–Laplace fit found no profile.
bool all_measured(const calibration::Table& table) {
  for (const calibration::Point& p : table.points)
    if (!std::isfinite(p.angle)) {
      std::fprintf(stderr,
                   "shizuku: no table: no Young-Laplace profile fits the drop at R/s %g, %g\n",
                   double(p.resolution), double(p.value));
      return false;
    }
  return true;
}

/// Writes a table to `path` if the library would take it (else says why: false).
bool write_table(const std::string& path, const std::string& csv) {
  try {
    calibration::parse_csv(csv, path);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "shizuku: not written: %s\n", e.what());
    return false;
  }
  io::write_file_atomic(path, csv);
  std::printf("shizuku: wrote %s (rebuild to use it)\n", path.c_str());
  return true;
}

/// Runs one calibration experiment single-threaded and returns the settled drop's reading.
Reading settled_angle(float resolution, float k_ift, const CalibrateOptions& opt,
                      int placement = 0) {
  SceneConfig sc = calibration::experiment(resolution, k_ift, opt.beta, opt.c, placement);
  sc.simulation.duration = float(opt.duration);
  World w(sc);
  w.set_threads(1);
  while (w.time() < opt.duration) w.step(opt.duration - w.time());
  return angle_of(w, opt);
}

/// A progress bar over independent runs, printed as each finishes.
void report(int done, int total, double elapsed, const char* what) {
  const int width = 30, fill = total > 0 ? done * width / total : width;
  const double left = done > 0 ? elapsed / done * (total - done) : 0;
  std::fprintf(stderr, "calibrate [%.*s%.*s] %d/%d  %s  (%.0f s, ~%.0f s left)\n", fill,
               "##############################", width - fill, "..............................",
               done, total, what, elapsed, left);
}

/// --check: for each target angle (clamped to the table's range) at each resolution, a fresh
/// `measure(resolution, constant)` at the constant the table interpolates, against the target.
template <typename Measure>
void check_table(const calibration::Table& table, const std::vector<float>& resolutions,
                 const std::vector<float>& targets, int threads, Measure measure) {
  const char* name = table.parameter == calibration::Parameter::kBeta ? "beta" : "k_ift";
  std::printf("\n%10s %8s %8s %10s %8s\n", "R/s", "target", name, "measured", "error");
  for (float r : resolutions) {
    const auto [lo, hi] = calibration::angle_range(table, r);
    std::vector<float> measured(targets.size(), 0.0f);
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (std::size_t i = 0; i < targets.size(); ++i)
      measured[i] = measure(r, calibration::value_for(table, std::clamp(targets[i], lo, hi), r));
    for (std::size_t i = 0; i < targets.size(); ++i) {
      const float deg = std::clamp(targets[i], lo, hi);
      std::printf("%10.3f %8.1f %8.3f %10.1f %+8.1f\n", double(r), double(deg),
                  double(calibration::value_for(table, deg, r)), double(measured[i]),
                  double(measured[i] - deg));
    }
  }
}

/// The k_ca table (calibration::kRetentionCurves): for each k_ca, the critical tilt of the
/// incline experiment (a 2 mm drop at calibration::kinetic_angle, 500 particles unless
/// --resolutions gives its one R/s) by bisection, and the retention m g sin(alpha_c) / (gamma w)
/// it stands for; with --placements M, the mean over M placements of the drop (their onsets
/// bracketed in 5-50 deg). Prints the table and the fitted curve.
int calibrate_kinetic(const CalibrateOptions& opt) {
  LiquidModel liquid = LiquidModel::kCohesive;
  if (!parse_liquid(opt.liquid, &liquid)) {
    std::fprintf(stderr, "shizuku: --liquid: expected cohesive, relaxing or long_range, got '%s'\n",
                 opt.liquid.c_str());
    return kExitBadInput;
  }
  if (opt.resolutions_given && opt.resolutions.size() != 1) {
    std::fprintf(stderr, "shizuku: --resolutions / --spacing: --k-ca takes one R/s, got %zu\n",
                 opt.resolutions.size());
    return kExitBadInput;
  }
  const float resolution =
      opt.resolutions_given ? opt.resolutions.front() : calibration::kInclineResolution;
  const float angle = opt.angle > 0 ? opt.angle : calibration::kinetic_angle(liquid);
  SceneConfig probe;  // the experiment's drop: an angle the table misses is refused before any run
  try {
    probe = calibration::incline_experiment_with_k_ca(0, liquid, resolution, angle);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "shizuku: --angle: %s\n", e.what());
    return kExitBadInput;
  }
  for (float k : opt.k_ca)
    if (!(k >= 0.0f && k <= 10.0f)) {
      std::fprintf(stderr, "shizuku: --k-ca: must be from 0 to 10 gamma s, got %g\n", double(k));
      return kExitBadInput;
    }
  // One job per k_ca and placement; a k_ca's retention is the mean over its placements.
  const int np = opt.placements;
  const int total = int(opt.k_ca.size()) * np;
  std::vector<calibration::Onset> onsets(static_cast<std::size_t>(total));
  const auto t0 = Clock::now();
  int done = 0;
  const int threads = opt.threads > 0 ? opt.threads : omp_get_max_threads();
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int job = 0; job < total; ++job) {
    const int i = job / np, placement = job % np;
    const SceneConfig sc = calibration::incline_experiment_with_k_ca(
        opt.k_ca[std::size_t(i)], liquid, resolution, angle, placement);
    const float k_ca = sc.solids[0].wetting.k_ca;
    char who[48];
    std::snprintf(who, sizeof who, np > 1 ? "k_ca %.3f (placement %d)" : "k_ca %.3f", double(k_ca),
                  placement);
    onsets[std::size_t(job)] =
        calibration::sliding_onset(sc, 2.5f, 1, [&](const calibration::TiltRun& r) {
#pragma omp critical
          std::fprintf(stderr, "  %s at %4.1f deg: %s (%.2f mm/s)  (%.0f s)\n", who, double(r.tilt),
                       r.slid ? "slid" : "held", 1e3 * r.speed,
                       std::chrono::duration<double>(Clock::now() - t0).count());
        });
#pragma omp critical
    {
      const calibration::Onset& o = onsets[std::size_t(job)];
      char what[128];
      if (o.bracketed)
        std::snprintf(what, sizeof what, "%s -> onset %.1f deg", who, double(o.critical()));
      else
        std::snprintf(what, sizeof what, "%s -> no onset in 5-50 deg (%s)", who,
                      o.runs[0].slid ? "slid at 5" : "held at 50");
      report(++done, total, std::chrono::duration<double>(Clock::now() - t0).count(), what);
    }
  }
  std::printf(
      "sliding onset of the %s liquid: a 2 mm drop at %.0f deg, R/s %.3f (%d particles)%s\n",
      opt.liquid.c_str(), double(angle), double(resolution), probe.drops[0].particles,
      np > 1 ? (", each row the mean of " + std::to_string(np) + " placements").c_str() : "");
  std::printf("%8s %10s %10s %10s %10s %10s %10s\n", "k_ca", "held_deg", "slid_deg", "onset_sd",
              "width_mm", "retention", "placements");
  const float gamma = probe.fluid.surface_tension;
  std::vector<std::pair<float, float>> points;
  int partial = 0;  // k_ca with an onset at some placements only
  for (std::size_t i = 0; i < opt.k_ca.size(); ++i) {
    const auto first = onsets.begin() + std::ptrdiff_t(i) * np;
    const std::vector<calibration::Onset> of_k(first, first + np);
    const calibration::OnsetMean m = calibration::mean_onset(of_k, gamma);
    if (m.bracketed == 0) {
      int slid_at_5 = 0;
      for (const calibration::Onset& o : of_k) slid_at_5 += o.runs[0].slid;
      std::printf("%8.3f  no onset between 5 and 50 deg (%s)\n", double(opt.k_ca[i]),
                  slid_at_5 == np  ? "slid at 5"
                  : slid_at_5 == 0 ? "held at 50"
                                   : "slid at 5 or held at 50");
      continue;
    }
    std::printf("%8.3f %10.2f %10.2f %10.2f %10.3f %10.3f %7d/%d\n", double(opt.k_ca[i]),
                double(m.held), double(m.slid), double(m.sd), 1e3 * m.width, m.retention,
                m.bracketed, np);
    // A point that some placements missed is shown, not fitted (OnsetMean::complete).
    if (m.complete())
      points.push_back({opt.k_ca[i], float(m.retention)});
    else
      ++partial;
  }
  if (partial > 0)
    std::printf(
        "\n(%d k_ca with an onset at only some placements: left out of the fit, since their "
        "mean leaves out the drops that held at 50 deg or slid at 5)\n",
        partial);
  if (points.empty()) {
    std::fprintf(stderr, "shizuku: calibrate --k-ca: no onset measured%s; nothing to fit\n",
                 partial > 0 ? " at every placement" : "");
    return 1;
  }
  if (2 * points.size() < opt.k_ca.size())
    std::printf("\nnote: only %zu of %zu k_ca values have an onset between 5 and 50 deg%s\n",
                points.size(), opt.k_ca.size(), np > 1 ? " at every placement" : "");
  if (points.size() < 2) {  // max (1 - exp(-k / scale)) has two constants: one point fits any
    std::printf("\n(one k_ca to fit: no curve fitted; give two or more)\n");
    return 0;
  }
  const calibration::RetentionCurve fit = calibration::RetentionCurve::fit(points);
  double sse = 0;
  for (const auto& [k, r] : points) sse += (fit.at(k) - r) * (fit.at(k) - r);
  std::printf(
      "\nfit: retention = %.3f (1 - exp(-k_ca / %.3f)), rms residual %.3f, up to k_ca %.3g\n",
      double(fit.max), double(fit.scale), std::sqrt(sse / double(points.size())),
      double(fit.k_ca_max));
  if (liquid != LiquidModel::kCohesive)  // its curves are by angle and resolution
    std::printf(
        "calibration::%s entry: {%.1ff, %.3ff, {%.3ff, %.3ff, %.3gf}}"
        "  (include/shizuku/calibration.hpp)\n",
        liquid == LiquidModel::kRelaxing ? "kRelaxingRetention" : "kLongRangeRetention",
        double(angle), double(resolution), double(fit.max), double(fit.scale),
        double(fit.k_ca_max));
  else if (angle != calibration::kinetic_angle(liquid))
    std::printf("(measured at %.0f deg; calibration::kRetentionCurves are at %.0f deg)\n",
                double(angle), double(calibration::kinetic_angle(liquid)));
  else
    std::printf(
        "calibration::kRetentionCurves entry: {%.3ff, {%.3ff, %.3ff, %.3gf}}"
        "  (include/shizuku/calibration.hpp)\n",
        double(resolution), double(fit.max), double(fit.scale), double(fit.k_ca_max));
  return 0;
}

/// Settled drop's reading of the relaxing (or long-range) liquid's experiment from one cap,
/// single-threaded.
Reading relaxing_angle(float resolution, float beta, float cap_deg, const CalibrateOptions& opt,
                       float colour = 0, int placement = 0,
                       LiquidModel liquid = LiquidModel::kRelaxing) {
  SceneConfig sc =
      calibration::relaxing_experiment(resolution, beta, cap_deg, colour, placement, liquid);
  if (opt.duration_given) sc.simulation.duration = float(opt.duration);
  World w(sc);
  w.set_threads(1);
  const double end = sc.simulation.duration;
  while (w.time() < end) w.step(end - w.time());
  return angle_of(w, opt);
}

/// The relaxing liquid's tables: for each resolution and beta (data/relaxing_angle_calibration.csv)
/// or colour at kRelaxingColourBeta (data/relaxing_colour_calibration.csv), the angles settled
/// from both caps of calibration::kRelaxingCaps, and their mean. With --liquid long_range, the
/// long-range liquid's beta table (data/long_range_angle_calibration.csv) the same way.
int calibrate_relaxing(const CalibrateOptions& opt) {
  const std::vector<float> resolutions =
      opt.resolutions_given ? opt.resolutions : std::vector<float>{4.924f, 6.6f, 9.85f};
  const bool by_colour = !opt.relaxing_colours.empty();
  const LiquidModel liquid =
      opt.liquid == "long_range" && !by_colour ? LiquidModel::kLongRange : LiquidModel::kRelaxing;
  const bool long_range = liquid == LiquidModel::kLongRange;
  const std::vector<float>& values = by_colour ? opt.relaxing_colours : opt.relaxing_betas;
  const char* name = by_colour ? "colour" : "beta";
  const std::string option = by_colour ? "--relaxing-colours" : "--betas";
  // The long-range liquid's adhesion is scaled with its cohesion (beta / weight 0.9 is about
  // 130 deg), so its betas reach further.
  const float most = by_colour ? 3.0f : long_range ? 10.0f : 5.0f;
  for (float b : values)
    if (!(b >= 0.0f && b <= most)) {
      std::fprintf(stderr, "shizuku: %s: %s must be from 0 to %g, got %g\n", option.c_str(), name,
                   double(most), double(b));
      return kExitBadInput;
    }
  if (values.size() < 2) {
    std::fprintf(stderr, "shizuku: %s: give at least two values\n", option.c_str());
    return kExitBadInput;
  }
  const int np = opt.placements;
  struct Job {
    std::size_t point;
    int cap, placement;
  };
  calibration::Table table;
  table.parameter = by_colour ? calibration::Parameter::kColour : calibration::Parameter::kBeta;
  table.beta = calibration::kRelaxingColourBeta;  // written only for the colour table
  table.fit = fit_of(opt);
  // the experiment at one point: beta swept, or the colour at the fixed beta
  auto run = [&opt, by_colour, liquid](float r, float value, float cap, int placement = 0) {
    return by_colour
               ? relaxing_angle(r, calibration::kRelaxingColourBeta, cap, opt, value, placement)
               : relaxing_angle(r, value, cap, opt, 0.0f, placement, liquid);
  };
  // One job per point, cap and placement, in that order: job (point q, cap c, placement k) is
  // number (2 q + c) np + k.
  std::vector<Job> jobs;
  for (float r : resolutions)
    for (float b : values) {
      for (int c = 0; c < 2; ++c)
        for (int k = 0; k < np; ++k) jobs.push_back({table.points.size(), c, k});
      table.points.push_back({r, b, 0});
    }
  std::vector<float> angle(jobs.size(), 0.0f);
  std::vector<char> off(jobs.size(), 0);  // drops of no single angle
  const int total = int(jobs.size());
  const int threads = opt.threads > 0 ? opt.threads : omp_get_max_threads();
  const auto t0 = Clock::now();
  int done = 0;
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int i = 0; i < total; ++i) {
    const Job& j = jobs[std::size_t(i)];
    const calibration::Point& p = table.points[j.point];
    const float cap = calibration::kRelaxingCaps[j.cap];
    const Reading got = run(p.resolution, p.value, cap, j.placement);
    angle[std::size_t(i)] = got.angle;
    off[std::size_t(i)] = got.no_single_angle;
#pragma omp critical
    {
      char what[144];
      std::snprintf(what, sizeof what, "R/s %.2f  %s %.3f  cap %.0f  placement %d -> %.1f deg%s",
                    double(p.resolution), name, double(p.value), double(cap), j.placement,
                    double(got.angle), shape_mark(got));
      report(++done, total, std::chrono::duration<double>(Clock::now() - t0).count(), what);
    }
  }
  std::printf("%10s %8s %10s %10s %10s %8s\n", "R/s", name, "from_45", "from_110", "angle_deg",
              "spread");
  int spread = 0;  // points whose two deposits differ by more than 5 deg
  auto cap_mean = [&angle, np](std::size_t q, int c) {  // over the placements
    const auto first = angle.begin() + std::ptrdiff_t((2 * q + std::size_t(c)) * std::size_t(np));
    return calibration::mean_and_sd(std::vector<float>(first, first + np)).first;
  };
  for (std::size_t i = 0; i < table.points.size(); ++i) {
    calibration::Point& p = table.points[i];
    const float a45 = cap_mean(i, 0), a110 = cap_mean(i, 1);
    p.angle = 0.5f * (a45 + a110);
    spread += std::fabs(a110 - a45) > 5.0f;
    std::printf("%10.3f %8.3f %10.2f %10.2f %10.2f %+8.2f\n", double(p.resolution), double(p.value),
                double(a45), double(a110), double(p.angle), double(a110 - a45));
  }
  if (spread > 0)
    std::printf("note: at %d point(s) the two deposits differ by more than 5 deg\n", spread);
  note_no_single_angle(off);
  if (!all_measured(table)) return 1;
  if (!opt.out.empty() && !long_range && table.fit != calibration::shipped_relaxing().fit)
    // The colour table continues the beta table: the library takes the pair only by one fit.
    std::printf(
        "shizuku: note: the shipped relaxing tables are measured by the %s fit and this one by "
        "the %s fit; the library refuses the pair until both are measured by one: remeasure "
        "the other table (%s)%s too\n",
        calibration::fit_name(calibration::shipped_relaxing().fit),
        calibration::fit_name(table.fit), by_colour ? "--betas" : "--relaxing-colours",
        opt.young_laplace ? " with --young-laplace" : " without --young-laplace");
  if (!opt.out.empty()) {
    std::string command = (long_range ? "--liquid long_range " : "") + option + " ", res;
    for (float b : values) command += std::to_string(b).substr(0, 5) + ",";
    for (float r : resolutions) res += std::to_string(r).substr(0, 5) + ",";
    const std::string against =
        by_colour ? "against the solid's colour at beta " + std::to_string(table.beta).substr(0, 3)
                  : std::string("against the adhesion beta");
    const std::string comment =
        std::string("Static contact angle of the ") + liquid_name(liquid) +
        " liquid (calibration::relaxing_experiment)\n" + against +
        " (k_ift 0), for drops of resolution R/s: the mean of the\n" +
        "angles settled from caps of 45 and 110 deg" +
        (np > 1 ? " (each the mean of " + std::to_string(np) + " placements)" : std::string()) +
        ", by " + estimator(opt) + ". Written by `shizuku calibrate " +
        command.substr(0, command.size() - 1) + " --resolutions " + res.substr(0, res.size() - 1) +
        (np > 1 ? " --placements " + std::to_string(np) : std::string()) +
        (opt.young_laplace ? " --young-laplace" : "") + "`\n(" +
        (opt.duration_given ? std::to_string(opt.duration) + " s"
         : long_range       ? std::to_string(calibration::kLongRangeSettle).substr(0, 3) + " s"
                            : "0.2 s") +
        " per run); rebuild to embed it.";
    if (!write_table(opt.out, calibration::to_csv(table, comment))) return 1;
  }
  if (!opt.check.empty())
    check_table(table, resolutions, opt.check, threads, [&run](float r, float value) {
      return 0.5f * (run(r, value, calibration::kRelaxingCaps[0]).angle +
                     run(r, value, calibration::kRelaxingCaps[1]).angle);
    });
  return 0;
}

}  // namespace

int calibrate_command(const CalibrateOptions& options) {
  CalibrateOptions opt = options;
  // --spacing S names R/s = radius / S of the experiment's drop: the incline's with --k-ca
  const float radius =
      opt.k_ca.empty() ? calibration::kExperimentRadius : calibration::kInclineRadius;
  if (!opt.spacings.empty()) {
    opt.resolutions.clear();
    for (float s : opt.spacings) {
      // 1 mm / 2.5e-5 m is 40 only up to float rounding: the bounds named are accepted
      const float r = radius / s;
      if (!(s > 0) || !(r >= 2.0f * (1 - 1e-6f) && r <= 40.0f * (1 + 1e-6f))) {
        std::fprintf(stderr,
                     "shizuku: --spacing: the %g mm drop's R/s = radius / S must be from 2 to 40 "
                     "(S from %g to %g m), got S = %g m\n",
                     double(radius) * 1e3, double(radius) / 40.0, double(radius) / 2.0, double(s));
        return kExitBadInput;
      }
      opt.resolutions.push_back(std::clamp(r, 2.0f, 40.0f));
    }
  }
  const int modes = int(!opt.k_ca.empty()) + int(!opt.relaxing_betas.empty()) +
                    int(!opt.relaxing_colours.empty());
  if (modes > 1) {
    std::fprintf(stderr,
                 "shizuku: --k-ca, --betas and --relaxing-colours: give one calibration "
                 "at a time\n");
    return kExitBadInput;
  }
  if (modes > 0 && !opt.k_ift_table_options.empty()) {
    std::fprintf(stderr, "shizuku: %s: only for the k_ift table, not with %s\n",
                 opt.k_ift_table_options.front().c_str(),
                 !opt.k_ca.empty()            ? "--k-ca"
                 : opt.relaxing_betas.empty() ? "--relaxing-colours"
                                              : "--betas");
    return kExitBadInput;
  }
  if (opt.placements < 1 || opt.placements > 64) {
    std::fprintf(stderr, "shizuku: --placements: must be from 1 to 64, got %d\n", opt.placements);
    return kExitBadInput;
  }
  if (opt.duration_given && !(opt.duration > 0)) {
    std::fprintf(stderr, "shizuku: --duration: must be > 0 s, got %g\n", opt.duration);
    return kExitBadInput;
  }
  if (opt.angle_given && opt.k_ca.empty()) {
    std::fprintf(stderr,
                 "shizuku: --angle: only with --k-ca (the k_ift table's angles are what it "
                 "measures; give --check to verify targets)\n");
    return kExitBadInput;
  }
  if (opt.angle_given && !(opt.angle > 0.0f && opt.angle < 180.0f)) {
    std::fprintf(stderr, "shizuku: --angle: must be between 0 and 180 deg, got %g\n",
                 double(opt.angle));
    return kExitBadInput;
  }
  if (opt.young_laplace && !opt.k_ca.empty()) {
    std::fprintf(stderr,
                 "shizuku: --young-laplace: only for the angle tables (--k-ca measures sliding "
                 "onsets, not angles)\n");
    return kExitBadInput;
  }
  if (opt.liquid_given && opt.k_ca.empty() && opt.relaxing_betas.empty()) {
    std::fprintf(stderr,
                 "shizuku: --liquid: only with --k-ca or --betas (the default is the "
                 "cohesive liquid's k_ift table, --relaxing-colours the relaxing liquid's)\n");
    return kExitBadInput;
  }
  if (opt.liquid_given && !opt.relaxing_betas.empty() && opt.liquid != "relaxing" &&
      opt.liquid != "long_range") {
    std::fprintf(stderr,
                 "shizuku: --liquid: with --betas, expected relaxing or long_range, got "
                 "'%s' (the cohesive liquid's table is against k_ift: --k-ift)\n",
                 opt.liquid.c_str());
    return kExitBadInput;
  }
  for (float r : opt.resolutions)
    if (!(r >= 2.0f && r <= 40.0f)) {
      std::fprintf(stderr, "shizuku: --resolutions: R/s must be from 2 to 40, got %g\n", double(r));
      return kExitBadInput;
    }
  // Values a run would refuse are refused before any run: a World that throws inside the
  // parallel loop would abort the program there (--k-ca and the relaxing tables check theirs
  // below).
  auto refused = [](const char* option, const std::vector<float>& values, float lo, float hi,
                    const char* expected) {
    for (float v : values)
      if (!(v >= lo && v <= hi)) {
        std::fprintf(stderr, "shizuku: %s: expected %s, got %g\n", option, expected, double(v));
        return true;
      }
    return false;
  };
  constexpr float kHuge = 1e30f;
  if (refused("--k-ift", opt.k_ift, -kHuge, kHuge, "finite values [gamma s]") ||
      refused("--beta", {opt.beta}, 0, kHuge, "a finite value >= 0") ||
      refused("--c", {opt.c}, 0, kHuge, "a finite value >= 0 (0 disables the threshold)") ||
      refused("--check", opt.check, 1e-3f, 180 - 1e-3f, "angles between 0 and 180 deg"))
    return kExitBadInput;
  for (const std::vector<float>* values :
       {&opt.k_ift, &opt.k_ca, &opt.relaxing_betas, &opt.relaxing_colours}) {
    std::vector<float> sorted = *values;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
      std::fprintf(stderr, "shizuku: %g is given twice: a table's values must differ\n",
                   double(*std::adjacent_find(sorted.begin(), sorted.end())));
      return kExitBadInput;
    }
  }
  if (!opt.out.empty())  // refused now, not after the hours of runs
    if (const std::string why = unwritable_file(opt.out); !why.empty()) {
      std::fprintf(stderr, "shizuku: --out %s: %s\n", opt.out.c_str(), why.c_str());
      return kExitBadInput;
    }

  for (std::size_t i = 0; i < opt.spacings.size(); ++i)
    std::printf("spacing %g m is R/s %.4g for the %g mm drop\n", double(opt.spacings[i]),
                double(opt.resolutions[i]), 1e3 * double(radius));
  std::fflush(stdout);  // before the progress bar on stderr
  if (!opt.k_ca.empty()) return calibrate_kinetic(opt);
  if (!opt.relaxing_betas.empty() || !opt.relaxing_colours.empty()) return calibrate_relaxing(opt);
  if (opt.k_ift.size() < 2) {
    std::fprintf(stderr, "shizuku: --k-ift: give at least two values\n");
    return kExitBadInput;
  }
  if (!(opt.duration > 0)) {
    std::fprintf(stderr, "shizuku: --duration: must be > 0 s\n");
    return kExitBadInput;
  }
  const int np = opt.placements;
  calibration::Table table;
  table.beta = opt.beta;
  table.c = opt.c;
  table.fit = fit_of(opt);
  for (float r : opt.resolutions)
    for (float k : opt.k_ift) table.points.push_back({r, k, 0});
  // One job per point and placement; a point's angle is the mean over its placements.
  std::vector<float> angle(table.points.size() * std::size_t(np), 0.0f);
  std::vector<char> off(angle.size(), 0);  // drops of no single angle
  const int total = int(angle.size());
  const auto t0 = Clock::now();
  int done = 0;
  // Runs are independent: one per thread, each single-threaded (results do not depend on it).
  const int threads = opt.threads > 0 ? opt.threads : omp_get_max_threads();
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int i = 0; i < total; ++i) {
    const calibration::Point& p = table.points[std::size_t(i / np)];
    const Reading got = settled_angle(p.resolution, p.value, opt, i % np);
    angle[std::size_t(i)] = got.angle;
    off[std::size_t(i)] = got.no_single_angle;
#pragma omp critical
    {
      char what[128];
      std::snprintf(what, sizeof what, "R/s %.2f  k_ift %+.3f  placement %d -> %.1f deg%s",
                    double(p.resolution), double(p.value), i % np, double(got.angle),
                    shape_mark(got));
      report(++done, total, std::chrono::duration<double>(Clock::now() - t0).count(), what);
    }
  }
  std::printf("%10s %8s %10s %8s\n", "R/s", "k_ift", "angle_deg", "sd");
  for (std::size_t q = 0; q < table.points.size(); ++q) {
    calibration::Point& p = table.points[q];
    const auto first = angle.begin() + std::ptrdiff_t(q) * np;
    const auto [mean, sd] = calibration::mean_and_sd(std::vector<float>(first, first + np));
    p.angle = mean;
    std::printf("%10.3f %8.3f %10.2f %8.2f\n", double(p.resolution), double(p.value),
                double(p.angle), double(sd));
  }
  note_no_single_angle(off);
  if (!all_measured(table)) return 1;
  if (!opt.out.empty()) {
    const std::string comment =
        "Static contact angle of the calibration experiment (include/shizuku/calibration.hpp)\n"
        "against Abe k_ift [gamma s], for drops of resolution R/s, by " +
        estimator(opt) +
        ". Written by `shizuku "
        "calibrate`\n(duration " +
        std::to_string(opt.duration) + " s, mean of " + std::to_string(np) +
        " placement(s) per point); rebuild to embed it.";
    if (!write_table(opt.out, calibration::to_csv(table, comment))) return 1;
  }
  // Check: the interpolated table against fresh runs.
  if (!opt.check.empty())
    check_table(table, opt.resolutions, opt.check, threads, [&opt, np](float r, float k) {
      std::vector<float> a;
      for (int q = 0; q < np; ++q) a.push_back(settled_angle(r, k, opt, q).angle);
      return calibration::mean_and_sd(a).first;
    });
  return 0;
}

}  // namespace shizuku::cli
