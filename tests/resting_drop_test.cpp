// A drop deposited on a plate comes to rest: density within 1 %, mass conserved, no particle
// under the plate, kinetic energy decaying; a free drop stays together and rounds up; a drop
// thrown at a plate one spacing thick does not pass through it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "drop_fixture.hpp"
#include "shizuku/io/scene_reader.hpp"
#include "shizuku/young_laplace.hpp"

namespace shizuku {
namespace {

using testing::DropOnPlate;
using testing::free_hemisphere;
using testing::hemisphere_aspect;
using testing::run_until;

TEST(RestingDrop, SettlesWithSmallDensityErrorAndNoLeak) {
  DropOnPlate cfg;
  cfg.wetting.k_ift = 0.5f;
  World w(cfg.scene());
  const std::size_t n0 = w.fluid().size();
  const float mass0 = w.total_mass();
  float peak_ke = 0, late_ke = 0, worst_mean_error = 0, late_max_error = 0;
  float lowest = 1e30f;
  while (w.time() < 0.3) {
    w.step();
    peak_ke = std::max(peak_ke, w.kinetic_energy());
    if (w.time() > 0.25) {
      late_ke = std::max(late_ke, w.kinetic_energy());
      worst_mean_error = std::max(worst_mean_error, w.mean_density_error());
      late_max_error = std::max(late_max_error, w.max_density_error());
    }
    for (float y : w.fluid().y) lowest = std::min(lowest, y);
  }
  EXPECT_EQ(w.fluid().size(), n0);
  EXPECT_FLOAT_EQ(w.total_mass(), mass0);
  EXPECT_LT(worst_mean_error, 0.01f) << "mean compression of the resting drop";
  EXPECT_LT(late_max_error, 0.10f) << "no particle badly compressed";
  EXPECT_GE(lowest, 0.0f) << "a particle centre went below the plate surface";
  EXPECT_GT(peak_ke, 0.0f);
  EXPECT_LT(late_ke, 0.01f * peak_ke) << "kinetic energy decays towards rest";
  // ... inside too, well below the capillary speed sqrt(gamma / (rho R)) = 0.3 m/s: 2.0-4.4
  // mm/s at 0.3-0.6 s (the Abe force, which is no potential's gradient, keeps a little motion
  // going). The balanced wall of the relaxing and long-range liquids does work on the contact
  // line: the same drop on the long-range liquid at beta 2 moves at 18-23 mm/s inside
  // (docs/models.md, "What lets drops relax").
  const float internal = w.measure().internal_speed;
  EXPECT_LT(internal, 0.01f) << "the resting drop's particles move about its centroid";
  std::printf(
      "resting drop: mean density error %.3f %%, max particle %.2f %%, KE %.3g -> %.3g J, "
      "internal speed %.3g m/s\n",
      100.0 * worst_mean_error, 100.0 * late_max_error, double(peak_ke), double(late_ke),
      double(internal));
}

/// Two touching 150-particle drops in zero gravity; returns the merged drop's aspect ratio
/// (x extent over y extent) before and after `t`, and checks it stayed whole with its momentum.
std::pair<float, float> merge_two_drops(const FluidConfig& fluid, double t) {
  SceneConfig sc;
  sc.fluid = fluid;
  sc.simulation.gravity = {0, 0, 0};
  const float s = sc.simulation.particle_spacing;
  DropConfig a, b;
  a.particles = b.particles = 150;
  const float r = s * sphere_radius_in_spacings(150);
  // Outermost particle centres of each lattice ball sit about r - s/2 from its centre: place
  // the balls so that their surfaces touch (1 s between the nearest centres).
  a.center = {-(r - 0.25f * s), 0, 0};
  b.center = {r - 0.25f * s, 0, 0};
  sc.drops = {a, b};
  World w(sc);
  auto aspect = [&] {
    const auto& f = w.fluid();
    const auto [x0, x1] = std::minmax_element(f.x.begin(), f.x.end());
    const auto [y0, y1] = std::minmax_element(f.y.begin(), f.y.end());
    return (*x1 - *x0) / (*y1 - *y0);
  };
  const float before = aspect();
  run_until(w, t);
  const float after = aspect();
  double px = 0, py = 0, pz = 0;
  for (std::size_t i = 0; i < w.fluid().size(); ++i) {
    px += w.fluid().vx[i];
    py += w.fluid().vy[i];
    pz += w.fluid().vz[i];
  }
  EXPECT_EQ(w.fluid().size(), 300u) << "the drop stays together";
  // Pair forces are antisymmetric: total momentum stays at round-off level (sum of velocities
  // per particle, m/s).
  EXPECT_LT(std::sqrt(px * px + py * py + pz * pz) / 300.0, 1e-5);
  EXPECT_LT(w.kinetic_energy(), 1e-10f) << "the merged drop comes to rest";
  return {before, after};
}

TEST(FreeDrop, TwoDropsMergeConservingMomentum) {
  // Cohesion alone (the default): the drops merge, but the particle packing jams before the
  // pair is round (aspect 1.86 -> ~1.5, then frozen; docs/models.md). Where it jams is chaotic:
  // moving one drop by 1e-6 spacing (round-off scale) gave 1.44, 1.53, 1.61 and, at 1e-5
  // spacing, 1.68 (docs/performance.md), so the bound sits between that spread and the
  // unmerged pair (>= 1.8), not at one lucky run.
  const auto [before, after] = merge_two_drops(FluidConfig{}, 0.08);
  EXPECT_GT(before, 1.8f);
  EXPECT_LT(after, 1.75f) << "the drops did not merge";
}

TEST(FreeDrop, RelaxingLiquidRoundsTheMergedDropUp) {
  // Half the cohesion and the (central) curvature term: a liquid without the yield stress of
  // cohesion alone (docs/models.md), so the merged pair becomes round (aspect 1.12). At 150
  // particles per drop it needs XSPH 0.1: without it the merge throws out 8 of 300 particles.
  FluidConfig fluid = relaxing_liquid();  // no wall here: only its weights matter
  fluid.xsph = 0.1f;
  const auto [before, after] = merge_two_drops(fluid, 0.15);
  EXPECT_GT(before, 1.8f);
  EXPECT_LT(after, 1.2f) << "merged drop rounds up";
}

TEST(FreeDrop, RelaxingLiquidRoundsAHemisphereIntoASphere) {
  // A free 1 mm hemisphere (1204 particles, no gravity): <r_h^2>/<y^2> is 3.3; a sphere's is
  // 1. With cohesion alone it stops at 2.2 (the validation's `liquid` rows); the relaxing
  // liquid overshoots within a quarter period of its l = 2 oscillation (0.54 at 4 ms; Rayleigh's
  // period for water is 8.2 ms) and is steady from ~30 ms on at 0.96 (0.95 in the ASan build):
  // 2 % between the axes, a tenth of a spacing, the packing of the particles.
  World w(free_hemisphere(relaxing_liquid()));
  auto aspect = [&w] { return hemisphere_aspect(w.fluid()); };
  EXPECT_NEAR(aspect(), 3.3, 0.1);
  testing::run_until(w, 0.005);
  EXPECT_LT(aspect(), 1.15) << "rounds up within a few ms";
  testing::run_until(w, 0.04);
  const double at40 = aspect();
  testing::run_until(w, 0.05);
  EXPECT_NEAR(aspect(), 1.0, 0.07) << "and is round";
  EXPECT_NEAR(aspect(), at40, 0.02) << "and stays so";
  EXPECT_LT(std::sqrt(2 * w.kinetic_energy() / w.total_mass()), 0.01) << "rms speed [m/s]";
}

TEST(FreeDrop, LongerCohesionRoundsAHemisphereIntoASphere) {
  // The default liquid's pair cohesion, at the same Kirkwood-Buff tension, reaching 3 s instead
  // of the kernel's 2 s (fluid.cohesion_range): the free 1 mm hemisphere that the 2 s cohesion
  // freezes at 2.2 overshoots to 0.6 within 5 ms and is round (0.93-0.97) from 20 ms on.
  FluidConfig longer;
  longer.cohesion_range = 3;
  World w(free_hemisphere(longer)), two(free_hemisphere(FluidConfig{}));
  auto aspect = [](const World& x) { return hemisphere_aspect(x.fluid()); };
  EXPECT_NEAR(aspect(w), 3.3, 0.1);
  testing::run_until(w, 0.005);
  EXPECT_LT(aspect(w), 1.0) << "overshoots within a few ms";
  testing::run_until(w, 0.05);
  EXPECT_NEAR(aspect(w), 1.0, 0.1) << "and is round";
  EXPECT_LT(std::sqrt(2 * w.kinetic_energy() / w.total_mass()), 0.01) << "rms speed [m/s]";
  testing::run_until(two, 0.05);
  EXPECT_GT(aspect(two), 2.0) << "where the 2 s cohesion holds the hemisphere";
}

TEST(LongerCohesion, PuddleHasTheYoungLaplaceShapeOfTheMillimetreDropsAngle) {
  // scenes/long_cohesion_puddle.json: the long-range liquid (the cohesion reaching 3 s at weight
  // 2.2 with the relaxing liquid's wall), beta 1.98, and a 6.1 mm drop (Bo 5) at R/s 6.6. Its angle
  // is the one this liquid gives a 1 mm drop at the same R/s (130.3 deg by the Young-Laplace fit at
  // 0.15 s, 2026-12-25). The puddle then has the height and footprint of the Young-Laplace drop of
  // that angle, within 3.5 %. The 2 s cohesion's drops of this size end 2.9-3.0 mm high whatever
  // angle is asked (docs/calibration.md).
  const SceneConfig puddle =
      io::load_scene(std::string(SHIZUKU_SOURCE_DIR) + "/scenes/long_cohesion_puddle.json");
  SceneConfig small = calibration::experiment(6.6f, 0.0f, 1.98f, 15.0f);
  small.fluid = puddle.fluid;
  World drop(small), big(puddle);
  run_until(drop, 0.15);  // both settled from 0.1 s on
  run_until(big, 0.4);
  const float angle = drop.measure().young_laplace_angle;
  EXPECT_NEAR(angle, 132, 5) << "the 1 mm drop";
  const DropMetrics m = big.measure();
  std::printf("1 mm drop: %.1f deg; puddle: height %.3f mm, footprint %.3f mm\n", double(angle),
              1e3 * m.height, 1e3 * m.footprint_radius);
  const auto ref = reference::young_laplace(m.volume, angle, testing::kWaterCapillaryLength, 1e-2);
  EXPECT_NEAR(m.height / ref.height, 1.0, 0.06) << m.height << " m against " << ref.height;
  EXPECT_NEAR(m.footprint_radius / ref.footprint_radius, 1.0, 0.06)
      << m.footprint_radius << " m against " << ref.footprint_radius;
}

TEST(FreeDrop, CurvatureTermConservesAngularMomentum) {
  // The curvature term in its central form (docs/models.md): the relaxing hemisphere's angular
  // momentum about its centroid, relative to sum |r| |v|, stays at round-off (5e-7 over
  // 0.02 s). Akinci's printed form, -gamma s (n_i - n_j), is not along x_ij and gives 0.4.
  FluidConfig fluid = relaxing_liquid();
  World w(free_hemisphere(fluid));
  run_until(w, 0.02);
  const FluidParticles& f = w.fluid();
  const double n = double(f.size());
  double c[3] = {0, 0, 0};
  for (std::size_t i = 0; i < f.size(); ++i) {
    c[0] += f.x[i] / n;
    c[1] += f.y[i] / n;
    c[2] += f.z[i] / n;
  }
  double l[3] = {0, 0, 0}, scale = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double x = f.x[i] - c[0], y = f.y[i] - c[1], z = f.z[i] - c[2];
    l[0] += y * f.vz[i] - z * f.vy[i];
    l[1] += z * f.vx[i] - x * f.vz[i];
    l[2] += x * f.vy[i] - y * f.vx[i];
    scale += std::sqrt(x * x + y * y + z * z) *
             std::sqrt(f.vx[i] * f.vx[i] + f.vy[i] * f.vy[i] + f.vz[i] * f.vz[i]);
  }
  ASSERT_GT(scale, 0.0);
  EXPECT_LT(std::sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]) / scale, 1e-4);
}

TEST(ThinPlate, DropThrownAtPlateOneSpacingThickDoesNotPassThrough) {
  DropOnPlate cfg;
  cfg.particles = 300;
  cfg.plate_thickness = cfg.spacing;
  cfg.gap = 3.0f;
  SceneConfig sc = cfg.scene();
  sc.drops[0].velocity = {0, -1.0f, 0};  // a 1 m/s impact (a drop falling ~5 cm)
  World w(sc);
  float lowest = 1e30f;
  while (w.time() < 0.05) {
    w.step();
    for (std::size_t i = 0; i < w.fluid().size(); ++i)
      if (std::fabs(w.fluid().x[i]) < cfg.plate_half && std::fabs(w.fluid().z[i]) < cfg.plate_half)
        lowest = std::min(lowest, w.fluid().y[i]);
  }
  EXPECT_GE(lowest, 0.0f) << "a particle entered or crossed the plate";
  EXPECT_EQ(w.fluid().size(), 300u);
}

TEST(MeshSolid, DropLandsOnAnObjCubeAndStaysOnTop) {
  // tests/data/cube.obj: a 2 mm cube with its top face at y = 2 mm; a 1 mm drop above it.
  SceneConfig sc = io::load_scene(std::string(SHIZUKU_SOURCE_DIR) + "/tests/data/mesh_scene.json");
  World w(sc);
  ASSERT_GT(w.boundary().size(), 1000u);
  // Outward normals on the top face.
  int up = 0;
  for (std::size_t i = 0; i < w.boundary().size(); ++i)
    if (w.boundary().y[i] > 1.999e-3f && w.boundary().ny[i] > 0.99f) ++up;
  EXPECT_GT(up, 300);
  run_until(w, 0.05);
  float lowest = 1e30f;
  for (std::size_t i = 0; i < w.fluid().size(); ++i)
    if (std::fabs(w.fluid().x[i]) < 9e-4f && std::fabs(w.fluid().z[i]) < 9e-4f)
      lowest = std::min(lowest, w.fluid().y[i]);
  EXPECT_GE(lowest, 2.0e-3f) << "a particle went into the mesh";
  EXPECT_GT(w.ift_particle_count(), 0) << "the drop wets the top face";
}

}  // namespace
}  // namespace shizuku
