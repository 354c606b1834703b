// Static contact angle -> Abe k_ift, measured (docs/models.md): a 1 mm water drop (515
// particles at s = 0.2 mm) deposited on a plate with the default wetting base (beta = 0.9,
// c = 15), angle after 0.3 s. Interpolated linearly. This is a first, single-resolution
// calibration; `shizuku calibrate` and the resolution study are issue #3.
#pragma once

#include <array>
#include <utility>

namespace shizuku::contact_angle_table {

inline constexpr float kBeta = 0.9f;  ///< the wetting base the table was measured with
inline constexpr float kThreshold = 15.0f;

/// (angle [deg], k_ift [gamma s]) in increasing angle.
inline constexpr std::array<std::pair<float, float>, 7> kTable{{
    {45.0f, -0.30f},
    {60.0f, -0.15f},
    {71.0f, 0.00f},
    {91.0f, 0.25f},
    {101.0f, 0.50f},
    {110.0f, 0.75f},
    {115.0f, 1.00f},
}};

inline constexpr float min_angle() {
  return kTable.front().first;
}
inline constexpr float max_angle() {
  return kTable.back().first;
}

/// k_ift for a static angle within [min_angle(), max_angle()].
inline float k_ift_for(float angle_deg) {
  for (std::size_t i = 1; i < kTable.size(); ++i) {
    if (angle_deg <= kTable[i].first) {
      const auto [a0, k0] = kTable[i - 1];
      const auto [a1, k1] = kTable[i];
      const float t = (angle_deg - a0) / (a1 - a0);
      return k0 + t * (k1 - k0);
    }
  }
  return kTable.back().second;
}

}  // namespace shizuku::contact_angle_table
