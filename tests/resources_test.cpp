// The memory estimate refuses absurd scenes before allocation and agrees with real worlds.
#include "shizuku/io/resources.hpp"

#include <gtest/gtest.h>

#include "drop_fixture.hpp"

namespace shizuku {
namespace {

TEST(Resources, EstimateMatchesTheWorldItDescribes) {
  testing::DropOnPlate cfg;
  cfg.particles = 0;
  SceneConfig sc = cfg.scene();
  sc.drops[0].particles = 0;
  sc.drops[0].radius = 1.0e-3f;
  sc.drops[0].center = {0, 1.3e-3f, 0};
  const io::MemoryEstimate e = io::estimate_memory(sc);
  World w(sc);
  EXPECT_GT(e.fluid_particles, 0.9 * double(w.fluid().size()));
  EXPECT_LT(e.fluid_particles, 1.5 * double(w.fluid().size()));
  EXPECT_GT(e.boundary_particles, 0.9 * double(w.boundary().size()));
  EXPECT_LT(e.boundary_particles, 1.3 * double(w.boundary().size()));
  EXPECT_EQ(io::check_memory(sc, 8ull << 30), "");
}

// The estimate is an upper side: a world after its first steps (every buffer of the step
// allocated, the wetted layer's share too on the relaxing liquid over a coloured solid) uses
// no more, and not five times less (its grid is sized for any tilt of the plate).
TEST(Resources, EstimateBoundsTheMemoryOfASteppedWorld) {
  for (const bool relaxing : {false, true}) {
    testing::DropOnPlate cfg;
    cfg.particles = 500;
    if (relaxing) cfg.wetting.colour = 1.5f;
    SceneConfig sc = cfg.scene();
    if (relaxing) sc.fluid = relaxing_liquid();
    World w(sc);
    for (int k = 0; k < 3; ++k) w.step();
    const double used = double(w.memory_bytes());
    const double estimate = io::estimate_memory(sc).bytes;
    EXPECT_GE(estimate, used) << (relaxing ? "relaxing" : "cohesive");
    EXPECT_LT(estimate, 5.0 * used) << (relaxing ? "relaxing" : "cohesive");
  }
}

// Each mesh solid is padded by its own bounding sphere (for any tilt), not by the box of the
// scene so far: a plate given as four meshes needs the grid of one.
TEST(Resources, MeshSolidsArePaddedByTheirOwnSize) {
  auto tile = [](float x0, float z0, float side) {
    SolidConfig sd;
    sd.shape = SolidShape::kMesh;
    const Vec3 a{x0, 0, z0}, b{x0 + side, 0, z0}, c{x0 + side, 0, z0 + side}, d{x0, 0, z0 + side};
    sd.triangles = {{a, b, c}, {a, c, d}};
    return sd;
  };
  testing::DropOnPlate cfg;
  SceneConfig one = cfg.scene();
  one.solids = {tile(-0.005f, -0.005f, 0.01f)};
  SceneConfig four = one;
  four.solids.clear();
  for (float x : {-0.005f, 0.0f})
    for (float z : {-0.005f, 0.0f}) four.solids.push_back(tile(x, z, 0.005f));
  const double g1 = io::estimate_memory(one).grid_cells, g4 = io::estimate_memory(four).grid_cells;
  EXPECT_GT(g1, 0);
  EXPECT_LT(g4, 1.2 * g1) << "one mesh " << g1 << " cells, four quarters " << g4;
}

// A frame is built whole in memory before it is written; the estimate counts the largest.
TEST(Resources, FrameExportsAreCounted) {
  testing::DropOnPlate cfg;
  SceneConfig sc = cfg.scene();
  const io::MemoryEstimate bare = io::estimate_memory(sc);
  EXPECT_EQ(bare.output_bytes, 0);
  sc.output.vtk = true;
  const io::MemoryEstimate vtk = io::estimate_memory(sc);
  EXPECT_DOUBLE_EQ(vtk.output_bytes, bare.fluid_particles * io::kBytesPerParticleVtkFrame);
  EXPECT_DOUBLE_EQ(vtk.bytes - bare.bytes, vtk.output_bytes);
  sc.output.mesh = MeshFormat::kPly;
  EXPECT_DOUBLE_EQ(io::estimate_memory(sc).output_bytes,
                   bare.fluid_particles * io::kBytesPerParticleMesh);
}

TEST(Resources, AbsurdSceneIsRefusedWithTheNumbers) {
  testing::DropOnPlate cfg;
  SceneConfig sc = cfg.scene();
  sc.drops[0].particles = 0;
  sc.drops[0].radius = 0.3f;  // a 30 cm drop at 0.2 mm spacing: 1.4e10 particles
  sc.drops[0].center = {0, 0.4f, 0};
  const std::string m = io::check_memory(sc, 24ull * 1000 * 1000 * 1000);
  EXPECT_NE(m.find("this scene needs"), std::string::npos) << m;
  EXPECT_NE(m.find("raise simulation.particle_spacing"), std::string::npos) << m;
  sc.drops[0].radius = 0.05f;  // 6.5e7 particles, ~13 GB
  const std::string m2 = io::check_memory(sc, 1000ull * 1000 * 1000);
  EXPECT_NE(m2.find("1.0 GB are available"), std::string::npos) << m2;
  EXPECT_NE(m2.find("GB of memory"), std::string::npos) << m2;
}

TEST(Resources, HumanBytes) {
  EXPECT_EQ(io::human_bytes(41e9), "41 GB");
  EXPECT_EQ(io::human_bytes(512), "512 B");
  EXPECT_EQ(io::human_bytes(2.5e6), "2.5 MB");
}

}  // namespace
}  // namespace shizuku
