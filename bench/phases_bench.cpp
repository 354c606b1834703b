// Google Benchmark micro-benchmarks of the step and its phases on the standard drop scene
// (scenes/bench_drop.json, resized), the same scene `shizuku bench` uses. Build with
//   cmake --build build --target shizuku_bench && ./build/shizuku_bench
#include <benchmark/benchmark.h>

#include "shizuku/io/scene_reader.hpp"
#include "shizuku/world.hpp"

namespace {

shizuku::SceneConfig scene_with(int particles) {
  return shizuku::resized_bench_scene(
      shizuku::io::load_scene(std::string(SHIZUKU_SOURCE_DIR) + "/scenes/bench_drop.json"),
      particles);
}

// Whole step, with the phases reported as counters (ms per step).
void BM_Step(benchmark::State& state) {
  shizuku::World w(scene_with(static_cast<int>(state.range(0))));
  w.set_threads(static_cast<int>(state.range(1)));
  for (int i = 0; i < 20; ++i) w.step();
  w.reset_profile();
  for (auto _ : state) w.step();
  const auto& p = w.profile();
  const double per = 1e3 / double(p.steps);
  state.counters["nsearch_ms"] = per * p.neighbour_search;
  state.counters["density_ms"] = per * p.density;
  state.counters["normals_ms"] = per * p.normals;
  state.counters["forces_ms"] = per * p.forces;
  state.counters["kinetic_ms"] = per * p.kinetic;
  state.counters["integrate_ms"] = per * p.integrate;
  state.counters["particle_steps/s"] = benchmark::Counter(
      double(w.fluid().size()) * double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Step)
    ->ArgsProduct({{400, 10000, 100000}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
