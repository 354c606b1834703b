// Neighbour search: the grid's cell ranges find exactly the brute-force neighbours, including
// at cell borders and at the edges of the grid.
#include "grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

namespace shizuku {
namespace {

void expect_matches_brute_force(const std::vector<float>& x0, const std::vector<float>& y0,
                                const std::vector<float>& z0, Vec3 lo, Vec3 hi, float h,
                                float cell = 0) {
  Grid g;
  g.setup(lo, hi, cell > 0 ? cell : h, h);
  std::vector<uint32_t> order;
  g.sort(x0.data(), y0.data(), z0.data(), x0.size(), order);
  ASSERT_EQ(order.size(), x0.size());
  std::vector<float> x, y, z;
  for (uint32_t o : order) {
    x.push_back(x0[o]);
    y.push_back(y0[o]);
    z.push_back(z0[o]);
  }
  const float h2 = h * h;
  for (std::size_t i = 0; i < x.size(); ++i) {
    std::set<uint32_t> found, expected;
    g.for_each_neighbour_range(x[i], y[i], z[i], [&](uint32_t b, uint32_t e) {
      for (uint32_t j = b; j < e; ++j) {
        const float dx = x[i] - x[j], dy = y[i] - y[j], dz = z[i] - z[j];
        if (dx * dx + dy * dy + dz * dz < h2) {
          EXPECT_TRUE(found.insert(j).second) << "twice";
        }
      }
    });
    for (uint32_t j = 0; j < x.size(); ++j) {
      const float dx = x[i] - x[j], dy = y[i] - y[j], dz = z[i] - z[j];
      if (dx * dx + dy * dy + dz * dz < h2) expected.insert(j);
    }
    ASSERT_EQ(found, expected) << "particle " << i;
  }
}

/// 3000 random points in [0,1] x [0,0.5] x [0,1].
void random_points(unsigned seed, std::vector<float>& x, std::vector<float>& y,
                   std::vector<float>& z) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int i = 0; i < 3000; ++i) {
    x.push_back(u(rng));
    y.push_back(0.5f * u(rng));
    z.push_back(u(rng));
  }
}

TEST(Grid, MatchesBruteForceOnRandomPoints) {
  std::vector<float> x, y, z;
  random_points(7, x, y, z);
  expect_matches_brute_force(x, y, z, {0, 0, 0}, {1, 0.5f, 1}, 0.07f);
}

TEST(Grid, MatchesBruteForceWithCellsOfHalfTheRadius) {
  // The simulator's grids use cells of h / 2 and search two cells on each side.
  std::vector<float> x, y, z;
  random_points(11, x, y, z);
  expect_matches_brute_force(x, y, z, {0, 0, 0}, {1, 0.5f, 1}, 0.07f, 0.035f);
}

TEST(Grid, MatchesBruteForceOnCellBordersAndGridEdges) {
  // Points exactly on cell faces and on the grid's bounding faces.
  const float h = 0.25f;
  std::vector<float> x, y, z;
  for (int k = 0; k <= 8; ++k)
    for (int j = 0; j <= 8; ++j)
      for (int i = 0; i <= 8; ++i) {
        x.push_back(0.125f * float(i));
        y.push_back(0.125f * float(j));
        z.push_back(0.125f * float(k));
      }
  expect_matches_brute_force(x, y, z, {0, 0, 0}, {1, 1, 1}, h);
  expect_matches_brute_force(x, y, z, {0, 0, 0}, {1, 1, 1}, h, 0.5f * h);
}

TEST(Grid, WiderReachFindsEveryPointWithinIt) {
  // for_each_range_within(k) visits every point within k cells, also from query points outside
  // the grid (the wetted layer's height search: a particle up to 2.5 s above a plate whose grid
  // ends h = 2 s above it).
  std::vector<float> x0, y0, z0;
  random_points(13, x0, y0, z0);
  const float cell = 0.035f, reach = 3 * cell;
  Grid g;
  g.setup({0, 0, 0}, {1, 0.5f, 1}, cell, 2 * cell);
  std::vector<uint32_t> order;
  g.sort(x0.data(), y0.data(), z0.data(), x0.size(), order);
  std::vector<float> x, y, z;
  for (uint32_t o : order) {
    x.push_back(x0[o]);
    y.push_back(y0[o]);
    z.push_back(z0[o]);
  }
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int q = 0; q < 300; ++q) {
    // inside, and up to 0.1 above the top and below the bottom of the grid
    const float px = u(rng), py = -0.1f + 0.7f * u(rng), pz = u(rng);
    std::set<uint32_t> found, expected;
    g.for_each_range_within(px, py, pz, 3, [&](uint32_t b, uint32_t e) {
      for (uint32_t j = b; j < e; ++j) {
        const float dx = px - x[j], dy = py - y[j], dz = pz - z[j];
        if (dx * dx + dy * dy + dz * dz < reach * reach) {
          EXPECT_TRUE(found.insert(j).second) << "twice";
        }
      }
    });
    for (uint32_t j = 0; j < x.size(); ++j) {
      const float dx = px - x[j], dy = py - y[j], dz = pz - z[j];
      if (dx * dx + dy * dy + dz * dz < reach * reach) expected.insert(j);
    }
    ASSERT_EQ(found, expected) << "query " << q << " at y " << py;
  }
}

TEST(Grid, SortIsStableAndDropsOutsidePoints) {
  Grid g;
  g.setup({0, 0, 0}, {1, 1, 1}, 0.5f, 0.5f);
  const std::vector<float> x{0.1f, 0.9f, 0.2f, 5.0f, 0.15f};
  const std::vector<float> y{0.1f, 0.1f, 0.1f, 0.1f, 0.1f};
  const std::vector<float> z{0.1f, 0.1f, 0.1f, 0.1f, 0.1f};
  std::vector<uint32_t> order;
  g.sort(x.data(), y.data(), z.data(), x.size(), order);
  // Cell 0 holds points 0, 2, 4 in input order, cell 1 holds point 1; point 3 is outside.
  EXPECT_EQ(order, (std::vector<uint32_t>{0, 2, 4, 1}));
}

}  // namespace
}  // namespace shizuku
