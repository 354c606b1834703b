// The same-speed reference of the kinetic model's validation rows (sliding_test.cpp's sweep,
// kinetic_hysteresis_test.cpp's push-left ensemble): a drop without the term has more dynamic
// hysteresis the faster it moves, and the term slows the drop, so a kinetic drop is compared
// with the least-squares line of the free drops' advancing - receding over their speed, at its
// own speed, and only within the speeds the line was fitted over (no extrapolation).
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace shizuku::validation {

struct SpeedLine {
  double intercept = 0;         ///< [deg]
  double slope = 0;             ///< [deg per m/s]
  double v_min = 0, v_max = 0;  ///< the speeds fitted over [m/s]
  std::size_t points = 0;
  double at(double speed) const { return intercept + slope * speed; }
  bool covers(double speed) const { return speed >= v_min && speed <= v_max; }
};

/// The line d = intercept + slope v through (v[i], d[i]). The caller asks for enough points (at
/// least three) at distinct speeds; at a single speed the slope is not finite.
inline SpeedLine fit_speed_line(const std::vector<double>& v, const std::vector<double>& d) {
  SpeedLine line;
  line.points = v.size();
  if (v.empty() || v.size() != d.size()) return line;
  const double n = double(v.size());
  double sv = 0, sd = 0, svv = 0, svd = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    sv += v[i];
    sd += d[i];
    svv += v[i] * v[i];
    svd += v[i] * d[i];
  }
  line.slope = (n * svd - sv * sd) / (n * svv - sv * sv);
  line.intercept = (sd - line.slope * sv) / n;
  line.v_min = *std::min_element(v.begin(), v.end());
  line.v_max = *std::max_element(v.begin(), v.end());
  return line;
}

}  // namespace shizuku::validation
