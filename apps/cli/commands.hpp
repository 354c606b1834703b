// Subcommands of the `shizuku` program. Each returns the process exit status (kExit* below).
#pragma once

#include <string>
#include <vector>

namespace shizuku::cli {

struct RunOptions {
  std::string scene;
  std::string out;
  std::vector<std::string> sets;
  int threads = -1;  ///< -1 = from the scene (or the checkpoint)
  bool quiet = false;
  std::string resume;              ///< continue the run whose checkpoint is in this directory
  double checkpoint_every = 0;     ///< simulated seconds between checkpoints; 0 = none
  std::string on_instability;      ///< "stop" (default) or "shrink-dt"; empty = as before
  bool allow_outflow = false;      ///< particles leaving the domain are removed, not an error
  long long inject_nan_step = -1;  ///< testing aid (hidden option): NaN into a velocity there
};
int run_command(const RunOptions& options);

struct BenchOptions {
  std::vector<int> particles{150, 400, 1000, 10000, 100000};
  std::vector<int> threads{1, 2};
  std::string json;
  double seconds = 2.0;  ///< timed wall seconds per row (after warm-up)
};
int bench_command(const BenchOptions& options);

struct CalibrateOptions {
  std::vector<float> resolutions{3.3f, 4.924f};  ///< drop radius / particle spacing
  /// --spacing: particle spacings [m] instead of resolutions, R/s = the experiment's drop
  /// radius / S (calibration::kExperimentRadius; kInclineRadius with --k-ca).
  std::vector<float> spacings;
  std::vector<float> k_ift{-0.3f, 0.0f, 0.25f, 0.5f, 0.75f, 1.0f};
  std::vector<float> check;  ///< target angles to verify against the new table
  float beta = 0.9f, c = 15.0f;
  double duration = 0.3;  ///< settling time per run [s]
  std::string out;        ///< CSV to write (e.g. data/contact_angle_calibration.csv)
  int threads = 0;        ///< runs in parallel (each single-threaded); 0 = all cores
  /// Drops per k_ift at other spots of the plate (calibration::placement_offset): the table
  /// holds their mean angle. Single small drops are chaotic (docs/calibration.md).
  int placements = 1;
  bool placements_given = false;
  /// Given: calibrate the kinetic term instead (calibration::kRetentionCurves): the sliding
  /// onset of the incline experiment for each k_ca [gamma s], at one of `resolutions`.
  std::vector<float> k_ca;
  /// With k_ca: the liquid of the incline experiment, "cohesive" (calibration::kRetentionCurves),
  /// "relaxing" (calibration::kRelaxingRetention) or "long_range". With relaxing_betas: the
  /// liquid whose beta table to measure, "relaxing" (unless given) or "long_range".
  std::string liquid = "cohesive";
  bool liquid_given = false;  ///< --liquid was given (only with --k-ca or relaxing_betas)
  /// With k_ca: the static angle of the incline drop [deg]; <= 0: calibration::kinetic_angle,
  /// the angle kRetentionCurves are measured at.
  float angle = -1;
  bool angle_given = false;  ///< --angle was given (only with --k-ca)
  /// Given: calibrate the relaxing liquid instead (data/relaxing_angle_calibration.csv): the
  /// angle of calibration::relaxing_experiment for each beta, the mean over its two caps.
  std::vector<float> relaxing_betas;
  /// Given: the relaxing liquid's colour table instead (data/relaxing_colour_calibration.csv):
  /// the same experiment at calibration::kRelaxingColourBeta for each colour of the solid.
  std::vector<float> relaxing_colours;
  /// Measure each run's angle by the Young–Laplace fit (DropMetrics::young_laplace_angle)
  /// instead of the cap fit the shipped tables were measured with (docs/calibration.md).
  bool young_laplace = false;
  bool duration_given = false;     ///< --duration was given (else each experiment's own)
  bool resolutions_given = false;  ///< --resolutions was given (else each table's own)
  /// Options of the k_ift table given beside --betas or --k-ca (refused there).
  std::vector<std::string> k_ift_table_options;
};
int calibrate_command(const CalibrateOptions& options);

struct RenderOptions {
  std::string input;  ///< run directory or scene file
  std::string out;    ///< PNG
  int width = 640;
  int height = 480;
  int quality = 9;
  double antialias = 0.3;
  std::string label;
  bool ift = false;
  int frame = -1;              ///< run directory: frame index, -1 = last
  double time = 0;             ///< scene: simulate this long before rendering [s]
  std::string fluid = "blob";  ///< scene: blob or mesh
  std::string pov;             ///< scene: keep the .pov here
  std::vector<std::string> sets;
  bool quiet = false;
};
int render_command(const RenderOptions& options);
/// frames/fluid_*.pov in `dir`, in time order.
std::vector<std::string> pov_frames(const std::string& dir);

struct PlotOptions {
  std::string run;  ///< run directory with metrics.csv
  std::string out;  ///< directory for the PNGs (default RUN/plots)
  std::string title;
  int width = 900;
  int height = 540;
  bool quiet = false;
};
int plot_command(const PlotOptions& options);

struct VideoOptions {
  std::string frames;  ///< directory of PNG frames, or of .pov frames (a run's frames/)
  std::string out;     ///< .mp4
  int fps = 25;
  int width = 640;  ///< for .pov frames
  int height = 480;
  int quality = 9;
  double antialias = 0;
  bool ift = false;
  bool quiet = false;
};
int video_command(const VideoOptions& options);

struct SoakOptions {
  std::string scene;         ///< a plate scene (scenes/rain.json)
  std::string out;           ///< soak.csv and summary.json go here
  double wall_seconds = 60;  ///< how long to run [s of wall clock]
  double rain_every = 0.02;  ///< simulated seconds between new drops
  int drop_particles = 60;   ///< particles per raindrop
  double report_every = 5;   ///< wall seconds between rows of soak.csv
  int threads = -1;
  unsigned seed = 1;
};
int soak_command(const SoakOptions& options);

/// Exit statuses (DESIGN.md §4; README "Exit status").
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;        ///< I/O error or another failure
inline constexpr int kExitBadInput = 2;       ///< bad scene, option or checkpoint
inline constexpr int kExitUnstable = 3;       ///< numerical instability (NaN, runaway, CFL)
inline constexpr int kExitInterrupted = 130;  ///< SIGINT: 128 + 2
inline constexpr int kExitTerminated = 143;   ///< SIGTERM: 128 + 15

}  // namespace shizuku::cli
