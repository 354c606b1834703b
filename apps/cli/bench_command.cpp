// `shizuku bench`: the particles-versus-speed table (the paper's FPS figure, Fig. 6) on the
// standard drop scene (scenes/bench_drop.json) with the full model: SPH + cohesion + Abe
// interfacial tension + kinetic contact angle. Each row warms up, then times whole steps.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "shizuku/io/resources.hpp"
#include "shizuku/io/results.hpp"
#include "shizuku/io/scene_reader.hpp"
#include "shizuku/world.hpp"
#include "tools.hpp"

#ifndef SHIZUKU_SCENES_DIR
#define SHIZUKU_SCENES_DIR "scenes"
#endif

namespace shizuku::cli {

int bench_command(const BenchOptions& opt) {
  using json = nlohmann::json;
  using Clock = std::chrono::steady_clock;
  SceneConfig base;
  const std::string path = std::string(SHIZUKU_SCENES_DIR) + "/bench_drop.json";
  try {
    base = io::load_scene(path);
  } catch (const io::SceneError& e) {
    std::fprintf(stderr, "shizuku: %s\n", e.what());
    return kExitBadInput;
  }
  for (int n : opt.particles)
    if (n <= 0) {
      std::fprintf(stderr, "shizuku: --particles: counts must be > 0, got %d\n", n);
      return kExitBadInput;
    }
  for (int n : opt.particles)
    if (const std::string m = io::check_memory(
            resized_bench_scene(base, n), io::available_memory_bytes(), "ask for fewer particles");
        !m.empty()) {
      std::fprintf(stderr, "shizuku: --particles %d: %s\n", n, m.c_str());
      return kExitBadInput;
    }
  if (!opt.json.empty())  // refused now, not after the whole bench
    if (const std::string why = unwritable_file(opt.json); !why.empty()) {
      std::fprintf(stderr, "shizuku: --json %s: %s\n", opt.json.c_str(), why.c_str());
      return kExitBadInput;
    }

  json rows = json::array();
  std::printf("%9s %7s %7s %9s %12s %8s | %7s %7s %7s %7s %7s %7s | %6s\n", "particles", "threads",
              "steps", "steps/s", "p-steps/s", "ms/step", "nsearch", "density", "normals", "forces",
              "kinetic", "integr", "B/p");
  for (int n : opt.particles) {
    World w(resized_bench_scene(base, n));
    for (int t : opt.threads) {
      w.set_threads(t);
      for (int i = 0; i < 20; ++i) w.step();  // warm-up: caches, first sorts, thread pool
      w.reset_profile();
      const auto t0 = Clock::now();
      double wall = 0;
      std::int64_t steps = 0;
      double psteps = 0;
      do {
        w.step();
        ++steps;
        psteps += double(w.fluid().size());
        wall = std::chrono::duration<double>(Clock::now() - t0).count();
      } while (wall < opt.seconds || steps < 10);
      const StepProfile& p = w.profile();
      const double per = 1e3 / double(steps);
      const std::size_t bytes = w.memory_bytes();  // everything, boundary and grids included
      const double bpp = double(bytes) / double(w.fluid().size());
      std::printf(
          "%9zu %7d %7lld %9.0f %12.3g %8.3f | %7.3f %7.3f %7.3f %7.3f %7.3f %7.3f | %6.0f\n",
          w.fluid().size(), w.threads(), static_cast<long long>(steps), double(steps) / wall,
          psteps / wall, 1e3 * wall / double(steps), per * p.neighbour_search, per * p.density,
          per * p.normals, per * p.forces, per * p.kinetic, per * p.integrate, bpp);
      std::fflush(stdout);
      rows.push_back({{"particles", w.fluid().size()},
                      {"boundary_particles", w.boundary().size()},
                      {"threads", w.threads()},
                      {"steps", steps},
                      {"wall_seconds", wall},
                      {"steps_per_second", double(steps) / wall},
                      {"particle_steps_per_second", psteps / wall},
                      {"bytes_per_particle", bpp},
                      {"ms_per_step",
                       {{"neighbour_search", per * p.neighbour_search},
                        {"density", per * p.density},
                        {"normals", per * p.normals},
                        {"forces", per * p.forces},
                        {"kinetic", per * p.kinetic},
                        {"integrate", per * p.integrate}}}});
    }
  }
  if (!opt.json.empty()) {
    try {
      io::write_file_atomic(opt.json, rows.dump(2) + "\n");
    } catch (const std::exception& e) {
      std::fprintf(stderr, "shizuku: --json %s: cannot write: %s\n", opt.json.c_str(), e.what());
      return 1;
    }
  }
  return 0;
}

}  // namespace shizuku::cli
