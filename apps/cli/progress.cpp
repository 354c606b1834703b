#include "progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace shizuku::cli {

using Clock = std::chrono::steady_clock;

Progress::Progress(double total_sim_time, bool enabled)
    : total_(total_sim_time),
      enabled_(enabled),
      tty_(::isatty(STDERR_FILENO) != 0),
      start_(Clock::now()),
      last_print_(start_) {}

void Progress::update(double sim_time, std::int64_t steps, double particle_steps) {
  if (!enabled_) return;
  const auto now = Clock::now();
  if (tty_) {
    if (now - last_print_ < std::chrono::milliseconds(250)) return;
  } else {
    const int decile = total_ > 0 ? static_cast<int>(10.0 * sim_time / total_) : 10;
    // The last decile is finish()'s line, which says how long it took.
    if (decile == last_decile_ || decile >= 10) return;
    last_decile_ = decile;
  }
  last_print_ = now;
  print(sim_time, steps, particle_steps, nullptr);
}

void Progress::finish(double sim_time, std::int64_t steps, double particle_steps,
                      const char* ending) {
  if (enabled_) print(sim_time, steps, particle_steps, ending);
}

void Progress::print(double sim_time, std::int64_t steps, double particle_steps,
                     const char* ending) {
  const double wall = std::chrono::duration<double>(Clock::now() - start_).count();
  const double frac = total_ > 0 ? std::clamp(sim_time / total_, 0.0, 1.0) : 1.0;
  const double rate = wall > 0 ? particle_steps / wall : 0;
  const double left = frac > 0 ? wall * (1 - frac) / frac : 0;
  std::fprintf(stderr, "%s[%3.0f%%] t = %.4f / %.4f s  %lld steps  %.2f M particle-steps/s  ",
               tty_ ? "\r" : "", 100 * frac, sim_time, total_, static_cast<long long>(steps),
               rate * 1e-6);
  if (ending)
    std::fprintf(stderr, "%s %.1f s\n", ending, wall);
  else
    std::fprintf(stderr, "%.0f s left%s", left, tty_ ? "   " : "\n");
  std::fflush(stderr);
}

}  // namespace shizuku::cli
