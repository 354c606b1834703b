// shizuku: command-line front end (DESIGN.md §4). Subcommands live in their own files.
#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <system_error>

#include "commands.hpp"
#include "shizuku/config.hpp"
#ifdef SHIZUKU_HAVE_VIEWER
#include "view_command.hpp"
#endif

namespace {

/// The ranged options' check, worded as the commands' own ("--threads: must be an integer
/// from 0 to 1024, got abc"; CLI11's Range said "Value abc not in range 0 to 1024" of a word).
CLI::Validator integer_from(long long lo, long long hi) {
  const std::string want =
      "must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
  return {[lo, hi, want](std::string& text) {
            long long v = 0;
            const char* end = text.data() + text.size();
            const auto [ptr, ec] = std::from_chars(text.data(), end, v);
            return ec == std::errc{} && ptr == end && v >= lo && v <= hi ? std::string()
                                                                         : want + ", got " + text;
          },
          "INT in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]"};
}

CLI::Validator number_from(double lo, double hi) {
  char range[64];
  std::snprintf(range, sizeof range, "%g to %g", lo, hi);
  const std::string want = std::string("must be a number from ") + range;
  return {[lo, hi, want](std::string& text) {
            char* end = nullptr;
            const double v = std::strtod(text.c_str(), &end);
            const bool whole = !text.empty() && end == text.c_str() + text.size();
            return whole && std::isfinite(v) && v >= lo && v <= hi ? std::string()
                                                                   : want + ", got " + text;
          },
          std::string("NUMBER in [") + range + "]"};
}

}  // namespace

int main(int argc, char** argv) {
  using namespace shizuku::cli;
  CLI::App app{"Shizuku - SPH water drops on solid surfaces"};
  app.require_subcommand(1);

  RunOptions run;
  auto* run_cmd = app.add_subcommand("run", "Run a scene headless, write results into --out");
  run_cmd->add_option("scene", run.scene, "Scene file (JSON)");
  run_cmd->add_option("--out", run.out, "Output directory");
  run_cmd->add_option("--set", run.sets, "Override a scene value: key.path=value (repeatable)");
  run_cmd->add_option("--threads", run.threads, "Worker threads (0 = all)")
      ->check(integer_from(0, shizuku::kMaxThreads));
  run_cmd->add_flag("--quiet", run.quiet, "No progress line");
  run_cmd->add_option("--checkpoint-every", run.checkpoint_every,
                      "Write DIR/checkpoint.bin every T simulated seconds");
  run_cmd->add_option("--resume", run.resume,
                      "Continue the run whose checkpoint is in DIR (instead of SCENE --out)");
  run_cmd->add_option("--on-instability", run.on_instability,
                      "stop (default: exit 3, last good state in DIR/checkpoint.bin) or "
                      "shrink-dt (halve the time step and retry)");
  run_cmd->add_flag("--allow-outflow", run.allow_outflow,
                    "Particles leaving the domain are removed silently instead of stopping");
  run_cmd
      ->add_option("--inject-nan-at-step", run.inject_nan_step,
                   "Testing aid: put a NaN into one velocity after step N")
      ->group("");  // hidden

  BenchOptions bench;
  auto* bench_cmd = app.add_subcommand("bench", "Particles-versus-speed table, full model");
  bench_cmd->add_option("--particles", bench.particles, "Particle counts")->delimiter(',');
  bench_cmd->add_option("--threads", bench.threads, "Thread counts")
      ->check(integer_from(0, shizuku::kMaxThreads))
      ->delimiter(',');
  bench_cmd->add_option("--json", bench.json, "Write the rows as JSON");
  bench_cmd->add_option("--seconds", bench.seconds, "Timed seconds per row");

  CalibrateOptions cal;
  auto* cal_cmd = app.add_subcommand(
      "calibrate",
      "Regenerate a calibration: angle against k_ift per resolution (default), against beta "
      "for the relaxing liquid (--betas; below that table, against the solid's colour: "
      "--relaxing-colours), or the sliding onset per k_ca (--k-ca)");
  auto* resolutions_opt =
      cal_cmd->add_option("--resolutions", cal.resolutions, "Drop radius / spacing values")
          ->delimiter(',');
  cal_cmd
      ->add_option("--spacing", cal.spacings,
                   "Particle spacings [m] instead of --resolutions: R/s = the experiment's drop "
                   "radius / S (1 mm; 2 mm with --k-ca)")
      ->delimiter(',')
      ->excludes(resolutions_opt);
  cal_cmd->add_option("--k-ift", cal.k_ift, "k_ift values [gamma s]")->delimiter(',');
  cal_cmd->add_option("--check", cal.check, "Target angles to verify with the new table [deg]")
      ->delimiter(',');
  cal_cmd->add_option("--beta", cal.beta, "Akinci adhesion of the wetting base");
  cal_cmd->add_option("--c", cal.c, "Abe threshold on the neighbour count");
  cal_cmd->add_option("--duration", cal.duration, "Settling time per run [s]");
  cal_cmd->add_option("--out", cal.out,
                      "Write the table (CSV), e.g. data/contact_angle_calibration.csv");
  cal_cmd->add_option("--threads", cal.threads, "Runs in parallel (0 = all cores)")
      ->check(integer_from(0, shizuku::kMaxThreads));
  cal_cmd->add_flag("--young-laplace", cal.young_laplace,
                    "Angle tables: measure each drop by the Young-Laplace fit instead of the "
                    "spherical-cap fit the shipped tables were measured with");
  cal_cmd->add_option("--placements", cal.placements,
                      "Drops per point (per cap of the relaxing tables, per k_ca with --k-ca) at "
                      "other spots of the plate; a point is their mean (default 1)");
  cal_cmd
      ->add_option("--k-ca", cal.k_ca,
                   "Calibrate hysteresis instead: sliding onset for each k_ca [gamma s], at one "
                   "--resolutions R/s (default 4.924, 500 particles)")
      ->delimiter(',');
  cal_cmd->add_option("--angle", cal.angle,
                      "With --k-ca: the static angle of the drop [deg] (default 90 for the "
                      "cohesive liquid, 120 for the relaxing one)");
  cal_cmd->add_option("--liquid", cal.liquid,
                      "With --k-ca: the liquid whose sliding onset to measure (cohesive, "
                      "relaxing, long_range); with --betas: whose beta table (relaxing, "
                      "long_range: data/long_range_angle_calibration.csv)");
  cal_cmd
      ->add_option("--betas,--relaxing-betas", cal.relaxing_betas,
                   "Calibrate the relaxing liquid (or with --liquid long_range the long-range "
                   "one) instead: angle for each beta (table data/relaxing_angle_calibration.csv "
                   "or data/long_range_angle_calibration.csv; resolutions 4.924,6.6,9.85 unless "
                   "given). --relaxing-betas is its older name")
      ->delimiter(',');
  cal_cmd
      ->add_option("--relaxing-colours", cal.relaxing_colours,
                   "The relaxing liquid's low angles instead: angle for each colour of the "
                   "solid at beta 0.9 (table data/relaxing_colour_calibration.csv)")
      ->delimiter(',');

#ifdef SHIZUKU_HAVE_VIEWER
  shizuku::viewer::ViewOptions view;
  std::string view_size;
  auto* view_cmd = app.add_subcommand("view", "Interactive viewer (push, tilt, tune drops live)");
  view_cmd->add_option("scene", view.scene, "Scene file (JSON)")->required();
  view_cmd->add_option("--set", view.sets, "Override a scene value: key.path=value (repeatable)");
  view_cmd->add_option("--threads", view.threads, "Worker threads (0 = all)")
      ->check(integer_from(0, shizuku::kMaxThreads));
  view_cmd->add_option("--particles", view.particles,
                       "Resize the first drop to N particles on a plate 3 radii wide");
  view_cmd->add_option("--frames", view.frames, "Run N frames, then exit (headless, EGL)")
      ->check(integer_from(1, 100000000));
  view_cmd->add_option("--screenshot", view.screenshot, "Write the last frame as PNG");
  view_cmd->add_option("--record", view.record, "Write every frame as PNG into this directory");
  view_cmd->add_option("--size", view_size, "Framebuffer size WIDTHxHEIGHT (1280x720)");
  view_cmd->add_option("--mode", view.mode, "particles | water");
  view_cmd->add_flag("--no-ui", view.no_ui, "Hide the control panel");
  view_cmd->add_flag("--no-cull", view.no_cull,
                     "Draw every particle, also those buried under two layers of others");
  view_cmd->add_flag("--window", view.window, "With --frames: a window (X, e.g. xvfb-run)");
  view_cmd->add_flag("--paused", view.paused, "Start paused");
  view_cmd->add_flag("--no-follow", view.no_follow,
                     "Keep the camera still instead of following the drop");
  view_cmd
      ->add_option("--sim-per-frame", view.sim_per_frame,
                   "Simulated seconds per frame (0 = substep controller; default 1/60 "
                   "with --frames, the controller otherwise)")
      ->check(number_from(0.0, 1.0));
  view_cmd->add_option("--camera", view.camera, "yaw_deg,pitch_deg,distance_m")->delimiter(',');
  view_cmd->add_option("--tilt", view.tilt, "Plate tilt x_deg,z_deg")->delimiter(',');
#endif

  RenderOptions render;
  auto* render_cmd =
      app.add_subcommand("render", "POV-Ray picture of a run's last frame or of a scene");
  render_cmd->add_option("input", render.input, "Run directory or scene file (JSON)")->required();
  render_cmd->add_option("--out", render.out, "PNG to write")->required();
  render_cmd->add_option("--width", render.width, "Image width [px]");
  render_cmd->add_option("--height", render.height, "Image height [px]");
  render_cmd->add_option("--quality", render.quality, "POV-Ray quality 0-11 (8+ refracts)");
  render_cmd->add_option("--antialias", render.antialias, "POV-Ray +A threshold, 0 = off");
  render_cmd->add_option("--label", render.label, "Caption in the top-left corner");
  render_cmd->add_flag("--ift", render.ift, "Mark particles receiving interfacial tension");
  render_cmd->add_option("--frame", render.frame, "Run directory: frame index (default last)");
  render_cmd->add_option("--time", render.time, "Scene: simulate T seconds first (default 0)");
  render_cmd->add_option("--fluid", render.fluid, "Scene: blob (default) or mesh");
  render_cmd->add_option("--pov", render.pov, "Scene: keep the POV-Ray scene in this file");
  render_cmd->add_option("--set", render.sets, "Scene: override a value (repeatable)");
  render_cmd->add_flag("--quiet", render.quiet, "No message on success");

  PlotOptions plot;
  auto* plot_cmd = app.add_subcommand("plot", "gnuplot PNGs of a run's metrics.csv");
  plot_cmd->add_option("run", plot.run, "Run directory")->required();
  plot_cmd->add_option("--out", plot.out, "Directory for the PNGs (default RUN/plots)");
  plot_cmd->add_option("--title", plot.title, "Title (default: the run directory)");
  plot_cmd->add_option("--width", plot.width, "Image width [px]");
  plot_cmd->add_option("--height", plot.height, "Image height [px]");
  plot_cmd->add_flag("--quiet", plot.quiet, "No message on success");

  VideoOptions video;
  auto* video_cmd = app.add_subcommand("video", "H.264 video of PNG or POV-Ray frames (ffmpeg)");
  video_cmd->add_option("frames", video.frames, "Directory of PNG or .pov frames, or a run")
      ->required();
  video_cmd->add_option("--out", video.out, "MP4 to write")->required();
  video_cmd->add_option("--fps", video.fps, "Frames per second");
  video_cmd->add_option("--width", video.width, ".pov frames: image width [px]");
  video_cmd->add_option("--height", video.height, ".pov frames: image height [px]");
  video_cmd->add_option("--quality", video.quality, ".pov frames: POV-Ray quality");
  video_cmd->add_option("--antialias", video.antialias, ".pov frames: +A threshold, 0 = off");
  video_cmd->add_flag("--ift", video.ift, ".pov frames: mark interfacial-tension particles");
  video_cmd->add_flag("--quiet", video.quiet, "No progress");
  SoakOptions soak;
  auto* soak_cmd = app.add_subcommand(
      "soak",
      "Long-run check: raindrops on a tilted plate for --wall-seconds (docs/reliability.md)");
  soak_cmd->add_option("scene", soak.scene, "Plate scene (scenes/rain.json)")->required();
  soak_cmd->add_option("--out", soak.out, "Output directory (soak.csv, summary.json)")->required();
  soak_cmd->add_option("--wall-seconds", soak.wall_seconds, "Wall-clock seconds to run");
  soak_cmd->add_option("--rain-every", soak.rain_every, "Simulated seconds between drops");
  soak_cmd->add_option("--drop-particles", soak.drop_particles, "Particles per raindrop");
  soak_cmd->add_option("--report-every", soak.report_every, "Wall seconds between soak.csv rows");
  soak_cmd->add_option("--threads", soak.threads, "Worker threads (0 = all)")
      ->check(integer_from(0, shizuku::kMaxThreads));
  soak_cmd->add_option("--seed", soak.seed, "Random seed of the drop positions");

  // Usage errors read as every other error does: one line, "shizuku: " first.
  app.failure_message([](const CLI::App* a, const CLI::Error& e) {
    const auto used = a->get_subcommands();  // the subcommand given, whose --help explains it
    std::string what = e.what();
    // CLI11 words a word given to a numeric option "Could not convert: --seconds = abc".
    const std::string cannot = "Could not convert: ";
    if (const std::size_t eq = what.find(" = ");
        what.rfind(cannot, 0) == 0 && eq != std::string::npos)
      what = what.substr(cannot.size(), eq - cannot.size()) + ": expected a number, got " +
             what.substr(eq + 3);
    return "shizuku: " + what + " (see shizuku " +
           (used.empty() ? std::string() : used.front()->get_name() + " ") + "--help)\n";
  });
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Usage errors are bad input too: exit 2 (CLI11 prints the message).
    const int rc = app.exit(e);
    return rc == 0 ? 0 : kExitBadInput;
  }
  // A command reports its own errors; this catches what escapes one (a simulation that blew up
  // in a loop without a health check, say), so that it ends with a message, not abort().
  try {
    if (*run_cmd) return run_command(run);
    if (*bench_cmd) return bench_command(bench);
    if (*cal_cmd) {
      cal.duration_given = cal_cmd->count("--duration") > 0;
      cal.resolutions_given =
          cal_cmd->count("--resolutions") > 0 || cal_cmd->count("--spacing") > 0;
      cal.liquid_given = cal_cmd->count("--liquid") > 0;
      cal.angle_given = cal_cmd->count("--angle") > 0;
      for (const char* o : {"--k-ift", "--beta", "--c"})
        if (cal_cmd->count(o) > 0) cal.k_ift_table_options.push_back(o);
      cal.placements_given = cal_cmd->count("--placements") > 0;
      return calibrate_command(cal);
    }
#ifdef SHIZUKU_HAVE_VIEWER
    if (*view_cmd) {
      if (!view_size.empty() &&
          std::sscanf(view_size.c_str(), "%dx%d", &view.width, &view.height) != 2) {
        std::fprintf(stderr, "shizuku view: --size: expected WIDTHxHEIGHT, got '%s'\n",
                     view_size.c_str());
        return kExitBadInput;
      }
      return shizuku::viewer::view_command(view);
    }
#endif
    if (*render_cmd) return render_command(render);
    if (*plot_cmd) return plot_command(plot);
    if (*video_cmd) return video_command(video);
    if (*soak_cmd) return soak_command(soak);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shizuku: error: %s\n", e.what());
    return kExitFailure;
  }
  return kExitBadInput;
}
