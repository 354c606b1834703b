// A progress line for long runs: percent, simulated time, particle-steps per second and time
// left. On a terminal it rewrites one line; otherwise it prints a line every 10 %.
#pragma once

#include <chrono>
#include <cstdint>

namespace shizuku::cli {

class Progress {
 public:
  Progress(double total_sim_time, bool enabled);
  /// Reports the state; cheap to call every step (prints at most ~4 times a second).
  void update(double sim_time, std::int64_t steps, double particle_steps);
  void finish(double sim_time, std::int64_t steps, double particle_steps);

 private:
  void print(double sim_time, std::int64_t steps, double particle_steps, bool final);
  double total_;
  bool enabled_, tty_;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point start_, last_print_;
};

}  // namespace shizuku::cli
