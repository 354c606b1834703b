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
  /// The last line: "done in N s", or with `ending` e.g. "stopped after" for a run that failed
  /// or was interrupted (so the line does not read as a finished run's).
  void finish(double sim_time, std::int64_t steps, double particle_steps,
              const char* ending = "done in");

 private:
  void print(double sim_time, std::int64_t steps, double particle_steps, const char* ending);
  double total_;
  bool enabled_, tty_;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point start_, last_print_;
};

}  // namespace shizuku::cli
