// `shizuku calibrate`: regenerates the contact-angle table (data/contact_angle_calibration.csv)
// by running the calibration experiment (calibration::experiment) for every resolution and
// k_ift asked, then optionally checks the new table: for each --check angle it runs the
// experiment with the interpolated k_ift and prints measured against target.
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

namespace shizuku::cli {
namespace {

using Clock = std::chrono::steady_clock;

/// Runs one calibration experiment single-threaded and returns the settled angle.
float settled_angle(float resolution, float k_ift, const CalibrateOptions& opt) {
  SceneConfig sc = calibration::experiment(resolution, k_ift, opt.beta, opt.c);
  sc.simulation.duration = float(opt.duration);
  World w(sc);
  w.set_threads(1);
  while (w.time() < opt.duration) w.step(opt.duration - w.time());
  return w.measure().contact_angle;
}

/// A progress bar over independent runs, printed as each finishes.
void report(int done, int total, double elapsed, const char* what) {
  const int width = 30, fill = total > 0 ? done * width / total : width;
  const double left = done > 0 ? elapsed / done * (total - done) : 0;
  std::fprintf(stderr, "calibrate [%.*s%.*s] %d/%d  %s  (%.0f s, ~%.0f s left)\n", fill,
               "##############################", width - fill, "..............................",
               done, total, what, elapsed, left);
}

/// The k_ca table (calibration::kRetention): for each k_ca, the critical tilt of the incline
/// experiment (a 2 mm, 90 deg, 500-particle drop) by bisection, and the retention
/// m g sin(alpha_c) / (gamma w) it stands for. Prints the table and the fitted curve.
int calibrate_kinetic(const CalibrateOptions& opt) {
  for (float k : opt.k_ca)
    if (!(k >= 0.0f && k <= 10.0f)) {
      std::fprintf(stderr, "shizuku: --k-ca: must be from 0 to 10 gamma s, got %g\n", double(k));
      return kExitBadInput;
    }
  const int total = int(opt.k_ca.size());
  std::vector<calibration::Onset> onsets(opt.k_ca.size());
  const auto t0 = Clock::now();
  int done = 0;
  const int threads = opt.threads > 0 ? opt.threads : omp_get_max_threads();
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int i = 0; i < total; ++i) {
    const SceneConfig sc = calibration::incline_experiment_with_k_ca(opt.k_ca[std::size_t(i)]);
    onsets[std::size_t(i)] = calibration::sliding_onset(sc, 2.5f, 1);
#pragma omp critical
    {
      const calibration::Onset& o = onsets[std::size_t(i)];
      char what[96];
      std::snprintf(what, sizeof what, "k_ca %.3f -> %s %.1f deg",
                    double(sc.solids[0].wetting.k_ca),
                    o.bracketed ? "onset" : "no onset in 5-50, last", double(o.critical()));
      report(++done, total, std::chrono::duration<double>(Clock::now() - t0).count(), what);
    }
  }
  std::printf("%8s %10s %10s %10s %10s\n", "k_ca", "held_deg", "slid_deg", "width_mm", "retention");
  const float gamma = calibration::incline_experiment(90.0f, -1.0f).fluid.surface_tension;
  std::vector<std::pair<float, float>> points;
  for (std::size_t i = 0; i < onsets.size(); ++i) {
    const calibration::Onset& o = onsets[i];
    if (!o.bracketed) {
      std::printf("%8.3f  no onset between 5 and 50 deg (%s)\n", double(opt.k_ca[i]),
                  o.runs[0].slid ? "slid at 5" : "held at 50");
      continue;
    }
    const double ret = o.retention(gamma);
    std::printf("%8.3f %10.2f %10.2f %10.3f %10.3f\n", double(opt.k_ca[i]), double(o.held.tilt),
                double(o.slid.tilt), 1e3 * o.held.width, ret);
    points.push_back({opt.k_ca[i], float(ret)});
  }
  if (points.empty()) {
    std::fprintf(stderr, "shizuku: calibrate --k-ca: no onset measured; nothing to fit\n");
    return 1;
  }
  const calibration::RetentionCurve fit = calibration::RetentionCurve::fit(points);
  double sse = 0;
  for (const auto& [k, r] : points) sse += (fit.at(k) - r) * (fit.at(k) - r);
  std::printf(
      "\nfit: retention = %.3f (1 - exp(-k_ca / %.3f)), rms residual %.3f, up to k_ca %.3g\n"
      "calibration::kRetention{%.3ff, %.3ff, %.3gf}  (include/shizuku/calibration.hpp)\n",
      double(fit.max), double(fit.scale), std::sqrt(sse / double(points.size())),
      double(fit.k_ca_max), double(fit.max), double(fit.scale), double(fit.k_ca_max));
  return 0;
}

}  // namespace

int calibrate_command(const CalibrateOptions& opt) {
  if (!opt.k_ca.empty()) return calibrate_kinetic(opt);
  for (float r : opt.resolutions)
    if (!(r >= 2.0f && r <= 40.0f)) {
      std::fprintf(stderr, "shizuku: --resolutions: R/s must be from 2 to 40, got %g\n", double(r));
      return kExitBadInput;
    }
  if (opt.k_ift.size() < 2) {
    std::fprintf(stderr, "shizuku: --k-ift: give at least two values\n");
    return kExitBadInput;
  }
  if (!(opt.duration > 0)) {
    std::fprintf(stderr, "shizuku: --duration: must be > 0 s\n");
    return kExitBadInput;
  }
  calibration::Table table;
  table.beta = opt.beta;
  table.c = opt.c;
  for (float r : opt.resolutions)
    for (float k : opt.k_ift) table.points.push_back({r, k, 0});
  const int total = int(table.points.size());
  const auto t0 = Clock::now();
  int done = 0;
  // Runs are independent: one per thread, each single-threaded (results do not depend on it).
  const int threads = opt.threads > 0 ? opt.threads : omp_get_max_threads();
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int i = 0; i < total; ++i) {
    calibration::Point& p = table.points[std::size_t(i)];
    p.angle = settled_angle(p.resolution, p.k_ift, opt);
#pragma omp critical
    {
      char what[96];
      std::snprintf(what, sizeof what, "R/s %.2f  k_ift %+.3f -> %.1f deg", double(p.resolution),
                    double(p.k_ift), double(p.angle));
      report(++done, total, std::chrono::duration<double>(Clock::now() - t0).count(), what);
    }
  }
  std::printf("%10s %8s %10s\n", "R/s", "k_ift", "angle_deg");
  for (const auto& p : table.points)
    std::printf("%10.3f %8.3f %10.2f\n", double(p.resolution), double(p.k_ift), double(p.angle));
  if (!opt.out.empty()) {
    const std::string comment =
        "Static contact angle of the calibration experiment (include/shizuku/calibration.hpp)\n"
        "against Abe k_ift [gamma s], for drops of resolution R/s. Written by `shizuku "
        "calibrate`\n(duration " +
        std::to_string(opt.duration) + " s); rebuild to embed it.";
    io::write_file_atomic(opt.out, calibration::to_csv(table, comment));
    std::printf("shizuku: wrote %s (rebuild to use it)\n", opt.out.c_str());
  }
  // Check: the interpolated table against fresh runs.
  if (!opt.check.empty()) {
    std::printf("\n%10s %8s %8s %10s %8s\n", "R/s", "target", "k_ift", "measured", "error");
    for (float r : opt.resolutions) {
      const auto [lo, hi] = calibration::angle_range(table, r);
      std::vector<float> measured(opt.check.size(), 0.0f);
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
      for (std::size_t i = 0; i < opt.check.size(); ++i) {
        const float deg = std::clamp(opt.check[i], lo, hi);
        measured[i] = settled_angle(r, calibration::k_ift_for(table, deg, r), opt);
      }
      for (std::size_t i = 0; i < opt.check.size(); ++i) {
        const float deg = std::clamp(opt.check[i], lo, hi);
        std::printf("%10.3f %8.1f %8.3f %10.1f %+8.1f\n", double(r), double(deg),
                    double(calibration::k_ift_for(table, deg, r)), double(measured[i]),
                    double(measured[i] - deg));
      }
    }
  }
  return 0;
}

}  // namespace shizuku::cli
