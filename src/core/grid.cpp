#include "grid.hpp"

#include <stdexcept>
#include <string>

namespace shizuku {

void Grid::setup(Vec3 lo, Vec3 hi, float cell, float radius) {
  lo_ = lo;
  cell_ = cell;
  inv_cell_ = 1.0f / cell;
  reach_ = std::max(1, static_cast<int>(std::ceil(radius / cell - 1e-4f)));
  const float ext[3] = {hi.x - lo.x, hi.y - lo.y, hi.z - lo.z};
  std::size_t total = 1;
  for (int a = 0; a < 3; ++a) {
    dims_[a] = std::max(1, static_cast<int>(std::floor(std::max(ext[a], 0.0f) * inv_cell_)) + 1);
    total *= static_cast<std::size_t>(dims_[a]);
  }
  // 2^31 cells would be ~8 GB of start table: refuse rather than thrash.
  if (total > (std::size_t{1} << 31))
    throw std::length_error("grid of " + std::to_string(total) + " cells is too large");
}

void Grid::sort(const float* x, const float* y, const float* z, std::size_t n,
                std::vector<uint32_t>& order) {
  const std::size_t nc = cells();
  const auto outside = static_cast<uint32_t>(nc);
  keys_.resize(n);
  start_.assign(nc + 2, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const int cx = coord(x[i], 0), cy = coord(y[i], 1), cz = coord(z[i], 2);
    uint32_t key = outside;
    if (cx >= 0 && cy >= 0 && cz >= 0 && cx < dims_[0] && cy < dims_[1] && cz < dims_[2])
      key = static_cast<uint32_t>((static_cast<std::size_t>(cz) * dims_[1] + cy) * dims_[0] + cx);
    keys_[i] = key;
    ++start_[key + 1];
  }
  for (std::size_t c = 0; c < nc + 1; ++c) start_[c + 1] += start_[c];
  const std::size_t kept = start_[nc];
  order.resize(n);
  // Stable scatter; start_[c] is advanced while scattering and restored below.
  for (std::size_t i = 0; i < n; ++i) order[start_[keys_[i]]++] = static_cast<uint32_t>(i);
  for (std::size_t c = nc + 1; c > 0; --c) start_[c] = start_[c - 1];
  start_[0] = 0;
  order.resize(kept);
  start_.resize(nc + 1);
}

}  // namespace shizuku
