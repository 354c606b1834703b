// `shizuku soak scenes/rain.json --wall-seconds 3600 --out DIR`: the long-run reliability check
// (docs/reliability.md). Raindrops are emitted continuously above the first solid (a tilted
// plate) with World::add_drop; they land, merge, slide off the low end and are removed when
// they fall below the plate (World::set_domain). Every step is health-checked; every
// --report-every wall seconds a row of soak.csv records particles, memory (VmRSS) and speed,
// so a leak or a slowdown shows as a trend. Exit 0, or 3 on numerical instability.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "shizuku/health.hpp"
#include "shizuku/io/resources.hpp"
#include "shizuku/io/results.hpp"
#include "shizuku/io/scene_reader.hpp"
#include "shizuku/world.hpp"

namespace shizuku::cli {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using Clock = std::chrono::steady_clock;

/// Resident set size of this process [MB], from /proc/self/status; -1 if unknown.
double rss_mb() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return -1;
}

}  // namespace

int soak_command(const SoakOptions& o) {
  SceneConfig scene;
  std::unique_ptr<World> world;
  try {
    scene = io::load_scene(o.scene);
    if (o.threads >= 0) scene.simulation.threads = o.threads;
    if (scene.solids.empty() || scene.solids[0].shape != SolidShape::kBox)
      throw io::SceneError(o.scene + ": solids[0]: soak needs a box plate to rain on");
    if (!(o.wall_seconds > 0) || !(o.rain_every > 0) || o.drop_particles <= 0 ||
        !(o.report_every > 0))
      throw io::SceneError(
          "soak: --wall-seconds, --rain-every, --drop-particles and --report-every must be > 0");
    if (std::string m = io::check_memory(scene, io::available_memory_bytes()); !m.empty())
      throw io::SceneError(o.scene + ": " + m);
    world = std::make_unique<World>(scene);
  } catch (const io::SceneError& e) {
    std::fprintf(stderr, "shizuku: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "shizuku: %s: %s\n", o.scene.c_str(), e.what());
    return kExitBadInput;
  }
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec || !fs::is_directory(o.out)) {
    std::fprintf(stderr, "shizuku: --out %s: cannot create directory\n", o.out.c_str());
    return kExitBadInput;
  }
  World& w = *world;
  const SolidConfig& plate = scene.solids[0];

  // Outflow: the domain ends 1 mm below the lowest point of the solids.
  float ymin = 1e30f;
  for (float y : w.boundary().y) ymin = std::min(ymin, y);
  Vec3 lo = w.domain_lo();
  lo.y = ymin - 1e-3f;
  w.set_domain(lo, w.domain_hi());

  // Raindrops start 2 mm above random points of the plate's top face (its central 80 %).
  const Mat3 r = rotation_xyz_deg(plate.tilt_deg);
  const Vec3 centre = (plate.min + plate.max) * 0.5f;
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<float> ux(0.1f, 0.9f), uz(0.1f, 0.9f);
  auto raindrop = [&] {
    const Vec3 local{plate.min.x + ux(rng) * (plate.max.x - plate.min.x), plate.max.y + 2e-3f,
                     plate.min.z + uz(rng) * (plate.max.z - plate.min.z)};
    DropConfig d;
    d.particles = o.drop_particles;
    d.center = centre + r * (local - centre);
    d.velocity = {0, -0.2f, 0};
    return d;
  };

  HealthLimits limits;
  limits.allow_outflow = true;
  std::ostringstream csv;
  csv << "wall_seconds,sim_time,steps,particles,drops,particles_emitted,particles_removed,"
         "rss_mb,particle_steps_per_second,particle_steps_per_cpu_second\n";
  const std::string csv_path = (fs::path(o.out) / "soak.csv").string();
  std::fprintf(stderr, "shizuku soak: %s, %.0f s of wall clock, a %d-particle drop every %g s\n",
               scene.name.c_str(), o.wall_seconds, o.drop_particles, o.rain_every);

  const auto t0 = Clock::now();
  auto wall = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  // CPU time as well as wall time: on a shared machine the wall rate follows the load, the CPU
  // rate follows the code.
  auto cpu = [] { return double(std::clock()) / CLOCKS_PER_SEC; };
  double next_drop = o.rain_every, next_report = 0, window_steps = 0, window_t = 0,
         window_cpu = cpu();
  long long drops = 1, emitted = static_cast<long long>(w.fluid().size()), skipped = 0;
  double rss_first = -1, rss_max = 0, rss_min = 1e30, rate_first = -1, rate_last = 0;
  double cpu_rate_first = -1, cpu_rate_last = 0;
  int rows = 0;
  auto report = [&](double now) {
    const double rate = now > window_t ? window_steps / (now - window_t) : 0;
    const double cpu_now = cpu();
    const double cpu_rate = cpu_now > window_cpu ? window_steps / (cpu_now - window_cpu) : 0;
    const double rss = rss_mb();
    const long long n = static_cast<long long>(w.fluid().size());
    csv << now << ',' << w.time() << ',' << w.steps() << ',' << n << ',' << drops << ',' << emitted
        << ',' << (emitted - n) << ',' << rss << ',' << rate << ',' << cpu_rate << '\n';
    io::write_file_atomic(csv_path, csv.str());
    if (rows > 0) {  // the first row is before any step: no rate yet
      if (rate_first < 0) {
        rate_first = rate;
        cpu_rate_first = cpu_rate;
      }
      rate_last = rate;
      cpu_rate_last = cpu_rate;
    }
    if (rows >= 2) {  // after warm-up: the allocator has reached its working set
      if (rss_first < 0) rss_first = rss;
      rss_max = std::max(rss_max, rss);
      rss_min = std::min(rss_min, rss);
    }
    ++rows;
    std::fprintf(stderr,
                 "  %6.0f s wall  t = %.3f s  %6lld particles  %lld drops  %lld removed  "
                 "RSS %.1f MB  %.3g particle-steps/s (%.3g per CPU s)\n",
                 now, w.time(), n, drops, emitted - n, rss, rate, cpu_rate);
    window_steps = 0;
    window_t = now;
    window_cpu = cpu_now;
  };
  try {
    while (true) {
      const double now = wall();
      if (now >= next_report) {
        report(now);
        next_report += o.report_every;
      }
      if (now >= o.wall_seconds) break;
      w.step();
      window_steps += double(w.fluid().size());
      if (HealthReport h = check_health(w, limits); !h.ok()) {
        std::fprintf(stderr, "shizuku soak: numerical instability: %s\n", h.message().c_str());
        return kExitUnstable;
      }
      if (w.time() >= next_drop) {
        next_drop += o.rain_every;
        try {
          emitted += static_cast<long long>(w.add_drop(raindrop()));
          ++drops;
        } catch (const std::invalid_argument&) {
          ++skipped;  // would overlap the plate: skip this one
        }
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shizuku soak: failed: %s\n", e.what());
    return kExitFailure;
  }
  if (window_steps > 0) report(wall());  // the steps since the last row: a short soak has a rate
  // What a soak too short to measure did not see is null, not a number that reads as one.
  auto measured = [](double v, bool seen) { return seen ? json(v) : json(); };
  const json summary = {
      {"scene", scene.name},
      {"wall_seconds", wall()},
      {"sim_time", w.time()},
      {"steps", w.steps()},
      {"drops", drops},
      {"drops_skipped", skipped},
      {"particles_emitted", emitted},
      {"particles_removed", emitted - static_cast<long long>(w.fluid().size())},
      {"particles_at_end", w.fluid().size()},
      {"rss_mb_after_warmup", measured(rss_first, rss_first >= 0)},
      {"rss_mb_min", measured(rss_min, rss_first >= 0)},
      {"rss_mb_max", measured(rss_max, rss_first >= 0)},
      {"particle_steps_per_second_first", measured(rate_first, rate_first >= 0)},
      {"particle_steps_per_second_last", measured(rate_last, rate_first >= 0)},
      {"particle_steps_per_cpu_second_first", measured(cpu_rate_first, rate_first >= 0)},
      {"particle_steps_per_cpu_second_last", measured(cpu_rate_last, rate_first >= 0)},
      {"health", "ok"}};
  io::write_file_atomic((fs::path(o.out) / "summary.json").string(), summary.dump(2) + "\n");
  std::fprintf(stderr, "shizuku soak: done; %s\n", summary.dump().c_str());
  return kExitOk;
}

}  // namespace shizuku::cli
