// Uniform grid over an axis-aligned box. Particles are sorted by cell (counting sort, stable,
// x fastest) so that the particles of a row of cells along x are contiguous: a neighbour query
// visits at most (2 reach + 1)^2 contiguous index ranges (25 with the world's cells of h / 2),
// in a fixed order, which is what makes the sums independent of the thread count.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "shizuku/vec3.hpp"

namespace shizuku {

class Grid {
 public:
  /// Covers [lo, hi] with cells of size `cell`; queries find every point within `radius`
  /// (cell = radius / k for an integer k >= 1). Cheap; call before sort().
  void setup(Vec3 lo, Vec3 hi, float cell, float radius);

  /// Computes the stable permutation that sorts the points by cell: after it, point k of the
  /// sorted order is old point order[k]. Points outside the grid are dropped (they do not
  /// appear in `order`). Fills the cell start table for the sorted order.
  void sort(const float* x, const float* y, const float* z, std::size_t n,
            std::vector<uint32_t>& order);

  /// Calls f(begin, end) for each contiguous range of sorted indices of the cells within the
  /// search radius of p's cell (rows along x are contiguous), in a fixed order.
  template <class F>
  void for_each_neighbour_range(float px, float py, float pz, F&& f) const {
    for_each_range_within(px, py, pz, reach_, f);
  }

  /// for_each_neighbour_range with `k` cells searched on each side instead of reach(): every
  /// point within k * cell_size() of p is visited.
  template <class F>
  void for_each_range_within(float px, float py, float pz, int k, F&& f) const {
    const int cx = coord(px, 0), cy = coord(py, 1), cz = coord(pz, 2);
    const int x0 = std::max(cx - k, 0), x1 = std::min(cx + k, dims_[0] - 1);
    if (x0 > x1) return;
    const int y0 = std::max(cy - k, 0), y1 = std::min(cy + k, dims_[1] - 1);
    const int z0 = std::max(cz - k, 0), z1 = std::min(cz + k, dims_[2] - 1);
    for (int iz = z0; iz <= z1; ++iz) {
      for (int iy = y0; iy <= y1; ++iy) {
        const std::size_t row = (static_cast<std::size_t>(iz) * dims_[1] + iy) * dims_[0];
        const uint32_t b = start_[row + x0], e = start_[row + x1 + 1];
        if (b < e) f(b, e);
      }
    }
  }

  /// Most ranges a query can visit when the search reaches two cells to each side
  /// (cell = radius / 2, as the world uses): 5 x 5 rows along x.
  static constexpr int kMaxRows = 25;

  /// The non-empty ranges for_each_neighbour_range would visit, in the same order: range r is
  /// [begin[r], begin[r] + (offset[r + 1] - offset[r])), and offset[r] is the position of its
  /// first candidate in the concatenation of all ranges (offset[0] = 0). Returns the number of
  /// ranges; needs reach() <= 2 (arrays of kMaxRows and kMaxRows + 1 entries).
  int neighbour_rows(float px, float py, float pz, uint32_t* begin, uint32_t* offset) const {
    const int cx = coord(px, 0), cy = coord(py, 1), cz = coord(pz, 2), k = reach_;
    offset[0] = 0;
    const int x0 = std::max(cx - k, 0), x1 = std::min(cx + k, dims_[0] - 1);
    if (x0 > x1) return 0;
    const int y0 = std::max(cy - k, 0), y1 = std::min(cy + k, dims_[1] - 1);
    const int z0 = std::max(cz - k, 0), z1 = std::min(cz + k, dims_[2] - 1);
    int rows = 0;
    for (int iz = z0; iz <= z1; ++iz) {
      for (int iy = y0; iy <= y1; ++iy) {
        const std::size_t row = (static_cast<std::size_t>(iz) * dims_[1] + iy) * dims_[0];
        const uint32_t b = start_[row + x0], e = start_[row + x1 + 1];
        if (b < e) {
          begin[rows] = b;
          offset[rows + 1] = offset[rows] + (e - b);
          ++rows;
        }
      }
    }
    return rows;
  }

  int reach() const { return reach_; }
  int dim(int axis) const { return dims_[axis]; }
  std::size_t cells() const { return static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2]; }
  float cell_size() const { return cell_; }
  Vec3 origin() const { return lo_; }
  std::size_t bytes() const { return start_.capacity() * sizeof(uint32_t); }

 private:
  /// Cell coordinate along `axis`, unclamped (may be < 0 or >= dim for outside points).
  int coord(float v, int axis) const {
    const float o = axis == 0 ? lo_.x : (axis == 1 ? lo_.y : lo_.z);
    const float c = std::floor((v - o) * inv_cell_);
    // Clamp into int range before converting; far-away points map outside the grid.
    return static_cast<int>(std::clamp(c, -2.0f, 1.0e8f));
  }

  Vec3 lo_;
  float cell_ = 1, inv_cell_ = 1;
  int reach_ = 1;  // cells searched on each side
  int dims_[3] = {0, 0, 0};
  /// Cell of a point, or cells() if it is outside the grid.
  uint32_t key(float x, float y, float z) const {
    const int cx = coord(x, 0), cy = coord(y, 1), cz = coord(z, 2);
    if (cx >= 0 && cy >= 0 && cz >= 0 && cx < dims_[0] && cy < dims_[1] && cz < dims_[2])
      return static_cast<uint32_t>((static_cast<std::size_t>(cz) * dims_[1] + cy) * dims_[0] + cx);
    return static_cast<uint32_t>(cells());
  }

  std::vector<uint32_t> start_;  // cells() + 1 entries: first sorted index of each cell
};

}  // namespace shizuku
