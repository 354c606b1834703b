// The viewer's GL-free logic: orbit camera and projection, picking a point on the plate from
// the mouse, tilt as rotated gravity, pushes, the substep controller, and the session.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "camera.hpp"
#include "controls.hpp"
#include "session.hpp"
#include "shizuku/calibration.hpp"
#include "shizuku/io/scene_reader.hpp"
#include "solid_mesh.hpp"
#include "visibility.hpp"
#include "wetting/materials.hpp"

namespace shizuku::viewer {
namespace {

constexpr float kPi = 3.14159265f;

void expect_near(Vec3 a, Vec3 b, float tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(ViewerCamera, AxesAreOrthonormalAndLookAtTheTarget) {
  OrbitCamera c;
  c.target = {0.001f, 0.002f, -0.003f};
  c.yaw = 0.7f;
  c.pitch = 0.4f;
  c.distance = 0.02f;
  EXPECT_NEAR(length(c.forward()), 1.0f, 1e-6f);
  EXPECT_NEAR(dot(c.forward(), c.right()), 0.0f, 1e-6f);
  EXPECT_NEAR(dot(c.forward(), c.up()), 0.0f, 1e-6f);
  EXPECT_GT(c.up().y, 0.0f);
  EXPECT_NEAR(length(c.eye() - c.target), 0.02f, 1e-6f);
  // Positive pitch looks down: the eye is above the target.
  EXPECT_GT(c.eye().y, c.target.y);
  // The view matrix maps the target onto the -z axis at `distance`.
  const Vec4 t = transform(c.view(), c.target);
  EXPECT_NEAR(t.x, 0.0f, 1e-6f);
  EXPECT_NEAR(t.y, 0.0f, 1e-6f);
  EXPECT_NEAR(t.z, -0.02f, 1e-6f);
}

TEST(ViewerCamera, RayThroughAProjectedPointHitsIt) {
  OrbitCamera c;
  c.yaw = -0.3f;
  c.pitch = 0.5f;
  c.distance = 0.01f;
  const Vec3 p{0.001f, 0.0005f, -0.002f};
  const Pixel px = c.project(p, 800, 600);
  ASSERT_TRUE(px.visible);
  const Ray r = c.ray(px.x, px.y, 800, 600);
  // p lies on the ray: its distance to the ray is ~0.
  const Vec3 d = p - r.origin;
  const Vec3 off = d - r.dir * dot(d, r.dir);
  EXPECT_LT(length(off), 1e-7f);
  // The screen centre is the target; the projection agrees with the GL matrices.
  const Pixel centre = c.project(c.target, 800, 600);
  EXPECT_NEAR(centre.x, 400.0f, 1e-3f);
  EXPECT_NEAR(centre.y, 300.0f, 1e-3f);
  const Vec4 clip = transform(c.projection(800.0f / 600.0f) * c.view(), p);
  EXPECT_NEAR((clip.x / clip.w * 0.5f + 0.5f) * 800.0f, px.x, 0.05f);
  EXPECT_NEAR((0.5f - clip.y / clip.w * 0.5f) * 600.0f, px.y, 0.05f);
  // A point behind the camera is not visible.
  EXPECT_FALSE(c.project(c.eye() - c.forward() * 0.001f, 800, 600).visible);
}

TEST(ViewerCamera, LensShiftMovesTheTargetOnScreenAndPickingFollows) {
  OrbitCamera c;
  c.yaw = 0.4f;
  c.pitch = 0.5f;
  c.distance = 0.01f;
  c.shift_x = 0.3f;
  const Vec3 forward = c.forward();
  // The target is drawn at ndc x 0.3, i.e. 65 % across, at the vertical middle.
  const Pixel centre = c.project(c.target, 1000, 500);
  ASSERT_TRUE(centre.visible);
  EXPECT_NEAR(centre.x, 650.0f, 1e-3f);
  EXPECT_NEAR(centre.y, 250.0f, 1e-3f);
  // The view direction is unchanged: the ray through that pixel is the forward axis.
  const Ray axis = c.ray(650, 250, 1000, 500);
  expect_near(axis.dir, forward, 1e-6f);
  // Picking and the GL matrices agree with the shifted projection.
  const Vec3 p{0.0012f, 0.0004f, -0.0015f};
  const Pixel px = c.project(p, 1000, 500);
  ASSERT_TRUE(px.visible);
  const Ray r = c.ray(px.x, px.y, 1000, 500);
  const Vec3 d = p - r.origin;
  EXPECT_LT(length(d - r.dir * dot(d, r.dir)), 1e-7f);
  const Vec4 clip = transform(c.projection(2.0f) * c.view(), p);
  EXPECT_NEAR((clip.x / clip.w * 0.5f + 0.5f) * 1000.0f, px.x, 0.05f);
  EXPECT_NEAR((0.5f - clip.y / clip.w * 0.5f) * 500.0f, px.y, 0.05f);
}

TEST(ViewerCamera, TheTargetIsCentredInWhatThePanelLeaves) {
  // A panel at the left, 10-430 px of 1280: the middle of 430-1280 is 855 px.
  EXPECT_NEAR(centred_beside(10, 430, 1280), 2.0f * 855.0f / 1280.0f - 1.0f, 1e-6f);
  // Dragged to the right, 900-1270 px: the middle of 0-900.
  EXPECT_NEAR(centred_beside(900, 1270, 1280), 2.0f * 450.0f / 1280.0f - 1.0f, 1e-6f);
  // No panel, or one that leaves less than a quarter of a small window: the middle.
  EXPECT_EQ(centred_beside(0, 0, 1280), 0.0f);
  EXPECT_EQ(centred_beside(10, 440, 320), 0.0f);
  // And the shift does put the target there.
  OrbitCamera c;
  c.shift_x = centred_beside(10, 430, 1280);
  EXPECT_NEAR(c.project(c.target, 1280, 720).x, 855.0f, 1e-2f);
}

TEST(ViewerCamera, TheFollowerTracksMotionExactlyAndGlidesOverJumps) {
  Follower f;
  const float dt = 1.0f / 60.0f, jump = 3e-4f;
  const Mat3 I;  // the plate untilted
  // Following begins where the camera looks: the way from there to the point is a glide.
  Vec3 p{0.01f, 0, 0};
  Vec3 t = f.update(p, {}, I, {0, 0, 0}, jump, dt);
  EXPECT_GT(length(t - p), 0.9f * 0.01f);  // one frame takes up e^(-dt / 0.25 s), 6.5 %
  for (int i = 0; i < 60; ++i) t = f.update(p, {}, I, t, jump, dt);  // one second
  EXPECT_LT(length(t - p), 0.02f * 0.01f);                           // e^-4
  // Settled, the point's own motion, however fast, is followed exactly...
  for (int i = 0; i < 300; ++i) t = f.update(p, {}, I, t, jump, dt);
  const Vec3 v{0.0f, -2e-3f, 0.0f};  // 2 mm per frame: a falling drop
  for (int i = 0; i < 10; ++i) {
    p = p + v;
    t = f.update(p, v, I, t, jump, dt);
  }
  EXPECT_LT(length(t - p), 1e-6f);
  // ... and so are small corrections of it (a new measurement), where a jump beyond `jump`
  // (the largest drop changing) is eased.
  p = p + Vec3{1e-4f, 0, 0};
  t = f.update(p, {}, I, t, jump, dt);
  EXPECT_LT(length(t - p), 1e-6f);
  const Vec3 before = t;
  p = p + Vec3{0, 0, 5e-3f};
  t = f.update(p, {}, I, t, jump, dt);
  EXPECT_LT(length(t - before), 0.1f * 5e-3f);
  for (int i = 0; i < 60; ++i) t = f.update(p, {}, I, t, jump, dt);
  EXPECT_LT(length(t - p), 0.02f * 5e-3f);
  // Stopped (a pan, a drag) and taken up again, it glides from where the camera was left.
  f.stop();
  const Vec3 panned = p + Vec3{0.02f, 0, 0};
  t = f.update(p, {}, I, panned, jump, dt);
  EXPECT_GT(length(t - p), 0.9f * 0.02f);
  // Tilting the plate moves the point in the world but not on the plate: no glide, the
  // target turns with it.
  for (int i = 0; i < 300; ++i) t = f.update(p, {}, I, t, jump, dt);
  const Mat3 tilted = rotation_xyz_deg({0, 0, 30});
  t = f.update(p, {}, tilted, t, jump, dt);
  EXPECT_LT(length(t - tilted * p), 1e-6f) << "moved " << length(tilted * p - p);
  // A frame of no wall time (or a NaN one) holds the glide where it is, and keeps it finite.
  p = p + Vec3{0, 0, 5e-3f};
  t = f.update(p, {}, tilted, t, jump, std::numeric_limits<float>::quiet_NaN());
  EXPECT_TRUE(std::isfinite(t.x) && std::isfinite(t.y) && std::isfinite(t.z));
  EXPECT_NEAR(length(t - tilted * p), 5e-3f, 1e-6f);
}

TEST(ViewerCamera, RotateZoomPanAndFrame) {
  OrbitCamera c;
  const float yaw = c.yaw, d = c.distance;
  c.rotate(100, 0, 600);
  EXPECT_LT(c.yaw, yaw);  // dragging right turns the scene right (camera left)
  c.rotate(0, 1e6f, 600);
  EXPECT_LT(c.pitch, kPi / 2);  // clamped short of the pole
  c.zoom(1);
  EXPECT_NEAR(c.distance, 0.85f * d, 1e-7f);
  c.zoom(-1);
  EXPECT_NEAR(c.distance, d, 1e-7f);
  const Vec3 t0 = c.target;
  c.pan(50, 0, 600);  // drag right: the target moves to the left on the screen's axis
  EXPECT_LT(dot(c.target - t0, c.right()), 0.0f);
  c.frame({-0.001f, 0, -0.001f}, {0.001f, 0.001f, 0.001f}, 0.5f);
  expect_near(c.target, {0, 0.0005f, 0}, 1e-7f);
  // The bounding sphere then spans half the vertical field of view.
  const float radius = 0.5f * length(Vec3{0.002f, 0.001f, 0.002f});
  EXPECT_NEAR(std::asin(radius / c.distance), 0.25f * c.fovy, 1e-4f);
}

TEST(ViewerPicking, MouseRayMeetsThePlateWhereThePointProjects) {
  OrbitCamera c;
  c.yaw = 0.3f;
  c.pitch = 0.6f;
  c.distance = 0.01f;
  const SurfacePlane plate{{0, 0, 0}, {0, 1, 0}};
  const Vec3 on_plate{0.0015f, 0.0f, -0.001f};
  const Pixel px = c.project(on_plate, 1280, 720);
  ASSERT_TRUE(px.visible);
  const auto hit = intersect_plane(c.ray(px.x, px.y, 1280, 720), plate);
  ASSERT_TRUE(hit.has_value());
  expect_near(*hit, on_plate, 1e-7f);
  // Looking up at the sky from above the plate: no hit.
  c.pitch = -0.6f;
  c.target = {0, 0.01f, 0};
  EXPECT_FALSE(intersect_plane(c.ray(640, 100, 1280, 720), plate).has_value());
}

TEST(ViewerPicking, TiltedPlateIsPickedInItsOwnFrame) {
  // The plate is drawn rotated; a world ray is brought into the plate frame with R^T.
  const Tilt tilt{0.0f, 20.0f};
  const Mat3 r = plate_rotation(tilt);
  const Vec3 plate_point{0.002f, 0.0f, 0.0005f};  // plate frame
  const Vec3 world_point = r * plate_point;
  OrbitCamera c;
  c.distance = 0.012f;
  c.pitch = 0.5f;
  const Pixel px = c.project(world_point, 640, 480);
  ASSERT_TRUE(px.visible);
  const Ray plate_ray = rotate_ray(c.ray(px.x, px.y, 640, 480), transpose(r));
  const auto hit = intersect_plane(plate_ray, {{0, 0, 0}, {0, 1, 0}});
  ASSERT_TRUE(hit.has_value());
  expect_near(*hit, plate_point, 2e-7f);
}

TEST(ViewerTilt, GravityTurnsIntoThePlateFrame) {
  const Vec3 g{0, -9.81f, 0};
  expect_near(plate_gravity(g, {}), g, 1e-6f);
  // Raising the +x end by 30 degrees: gravity pulls along -x in the plate frame with g sin 30.
  const Vec3 gp = plate_gravity(g, {0.0f, 30.0f});
  EXPECT_NEAR(gp.x, -9.81f * 0.5f, 1e-4f);
  EXPECT_NEAR(gp.y, -9.81f * std::cos(30.0f * kPi / 180.0f), 1e-4f);
  EXPECT_NEAR(gp.z, 0.0f, 1e-6f);
  EXPECT_NEAR(length(gp), 9.81f, 1e-4f);
  // About x: a slope along z.
  const Vec3 gx = plate_gravity(g, {10.0f, 0.0f});
  EXPECT_NEAR(gx.x, 0.0f, 1e-6f);
  EXPECT_NEAR(std::fabs(gx.z), 9.81f * std::sin(10.0f * kPi / 180.0f), 1e-4f);
}

TEST(ViewerPush, ArrowKeysPushAlongTheScreenOnThePlate) {
  OrbitCamera c;  // yaw 0: screen right is +x, "away" is -z
  c.pitch = 0.5f;
  const ScreenAxes a = screen_axes_on_plate(c, {}, {0, 1, 0});
  expect_near(a.right, {1, 0, 0}, 1e-6f);
  expect_near(a.away, {0, 0, -1}, 1e-6f);
  expect_near(key_push(-1, 0, a, 6.0f), {-6.0f, 0, 0}, 1e-5f);
  const Vec3 diag = key_push(1, 1, a, 6.0f);
  EXPECT_NEAR(length(diag), 6.0f, 1e-5f);
  expect_near(key_push(0, 0, a, 6.0f), {}, 0.0f);
  // Looking straight down, "away" is the screen's up direction on the plate.
  c.pitch = kPi / 2;
  const ScreenAxes down = screen_axes_on_plate(c, {}, {0, 1, 0});
  EXPECT_NEAR(length(down.away), 1.0f, 1e-5f);
  EXPECT_NEAR(down.away.y, 0.0f, 1e-6f);
}

TEST(ViewerPush, DragPullsInThePlaneAndIsClipped) {
  const Vec3 a = drag_pull({0.001f, 0.0f, 0}, {0, 0.0008f, 0}, {0, 1, 0}, 4000.0f, 10.0f);
  expect_near(a, {4.0f, 0, 0}, 1e-5f);  // the normal offset is ignored
  const Vec3 b = drag_pull({0.01f, 0, 0.01f}, {}, {0, 1, 0}, 4000.0f, 10.0f);
  EXPECT_NEAR(length(b), 10.0f, 1e-4f);
}

TEST(ViewerWetting, HysteresisSliderSpansWhatTheCalibrationHolds) {
  // The cohesive 1 mm drop of rest.json (R/s 5, 524 particles) at 90 deg: offered up to what
  // the kinetic term holds there, and a hysteresis maps to the scene's own k_ca.
  SceneConfig sc = io::load_scene(std::string(SHIZUKU_SOURCE_DIR) + "/scenes/rest.json");
  const float res = calibration::scene_resolution(sc);
  HysteresisSlider h = hysteresis_slider(sc, 90);
  ASSERT_TRUE(h.offered);
  EXPECT_NEAR(h.most_deg, calibration::max_hysteresis_deg(90, res), 0.1f);
  EXPECT_LE(h.most_deg, calibration::max_hysteresis_deg(90, res)) << "rounded down";
  EXPECT_FLOAT_EQ(hysteresis_k_ca(sc, 90, 20), calibration::k_ca_for(90, 20, res));
  WettingConfig w = sc.solids[0].wetting;  // the same, as a scene would resolve it
  w.contact_angle_deg = 90;
  w.hysteresis_deg = 20;
  ASSERT_EQ(calibration::resolve_degrees(w, sc.fluid, res, "w"), "");
  EXPECT_FLOAT_EQ(hysteresis_k_ca(sc, 90, 20), w.k_ca);
  // The relaxing liquid: its own curves at this resolution and 100-130 deg, none outside.
  sc.fluid = relaxing_liquid();
  h = hysteresis_slider(sc, 120);
  ASSERT_TRUE(h.offered);
  EXPECT_NEAR(h.most_deg, calibration::max_hysteresis_deg(LiquidModel::kRelaxing, 120, res), 0.1f);
  EXPECT_FLOAT_EQ(hysteresis_k_ca(sc, 120, 10),
                  calibration::k_ca_for(LiquidModel::kRelaxing, 120, 10, res));
  EXPECT_FALSE(hysteresis_slider(sc, 150).offered) << "no relaxing curve near 150 deg";
  // The long-range liquid: its curves at this resolution (R/s 5, within 10 % of 4.924).
  sc.fluid = long_range_liquid();
  h = hysteresis_slider(sc, 120);
  ASSERT_TRUE(h.offered);
  EXPECT_NEAR(h.most_deg, calibration::max_hysteresis_deg(LiquidModel::kLongRange, 120, res), 0.1f);
  EXPECT_FLOAT_EQ(hysteresis_k_ca(sc, 120, 10),
                  calibration::k_ca_for(LiquidModel::kLongRange, 120, 10, res));
  sc.fluid = relaxing_liquid();
  sc.simulation.particle_spacing *= 0.75f;  // R/s 6.7: beyond the relaxing curves
  EXPECT_FALSE(hysteresis_slider(sc, 120).offered);
  sc.fluid = long_range_liquid();
  EXPECT_FALSE(hysteresis_slider(sc, 120).offered) << "and the long-range ones";
}

TEST(ViewerWetting, MaterialsAreOfferedWhereTheLiquidReachesThem) {
  // rest.json's 1 mm drop (R/s 5): the cohesive liquid reaches about 54-109 deg there, so of
  // the presets only car paint's 90 deg; its 25 deg of hysteresis down to what the kinetic
  // term holds.
  SceneConfig sc = io::load_scene(std::string(SHIZUKU_SOURCE_DIR) + "/scenes/rest.json");
  auto by_name = [](const std::vector<MaterialChoice>& cs, std::string_view name) {
    for (const MaterialChoice& c : cs)
      if (c.material->name == name) return c;
    ADD_FAILURE() << name;
    return MaterialChoice{};
  };
  std::vector<MaterialChoice> cs = material_choices(sc);
  ASSERT_EQ(cs.size(), materials::kMaterials.size());
  int reachable = 0;
  for (const MaterialChoice& c : cs) reachable += c.reachable;
  EXPECT_EQ(reachable, 1);
  MaterialChoice wax = by_name(cs, "car_paint_wax");
  EXPECT_TRUE(wax.reachable);
  const HysteresisSlider h = hysteresis_slider(sc, 90);
  ASSERT_TRUE(h.offered);
  EXPECT_GT(h.most_deg, 25.0f);
  EXPECT_FLOAT_EQ(wax.hysteresis_deg, 25.0f) << "held in full (docs/viewer.md)";
  EXPECT_FALSE(wax.hysteresis_clipped);
  EXPECT_TRUE(wax.hysteresis_offered);
  const MaterialChoice ptfe = by_name(cs, "ptfe");
  EXPECT_FALSE(ptfe.reachable) << ptfe.lo_deg << "-" << ptfe.hi_deg;
  EXPECT_LT(ptfe.hi_deg, 110.0f);
  EXPECT_EQ(ptfe.hysteresis_deg, 0.0f);
  EXPECT_TRUE(ptfe.relaxing_reaches) << "the list says the relaxing liquid reaches PTFE";
  EXPECT_FALSE(by_name(cs, "clean_glass").relaxing_reaches) << "5 deg: neither liquid";
  // The relaxing liquid reaches all but clean glass's 5 deg; a hysteresis only near its
  // sliding-onset curves (100-130 deg): PTFE's, not the superhydrophobic coating's.
  sc.fluid = relaxing_liquid();
  cs = material_choices(sc);
  reachable = 0;
  for (const MaterialChoice& c : cs) reachable += c.reachable;
  EXPECT_EQ(reachable, 5);
  EXPECT_FALSE(by_name(cs, "clean_glass").reachable);
  EXPECT_FALSE(by_name(cs, "clean_glass").relaxing_reaches) << "already the relaxing liquid";
  const MaterialChoice rp = by_name(cs, "ptfe");
  EXPECT_TRUE(rp.reachable);
  EXPECT_FLOAT_EQ(rp.hysteresis_deg, 26.0f) << "held in full (docs/viewer.md)";
  const MaterialChoice sh = by_name(cs, "superhydrophobic");
  EXPECT_TRUE(sh.reachable);
  EXPECT_EQ(sh.hysteresis_deg, 0.0f);
  EXPECT_TRUE(sh.hysteresis_clipped);
  EXPECT_FALSE(sh.hysteresis_offered);
}

TEST(ViewerWetting, ThePanelShowsTheAnglesOfTheScenesMaterial) {
  // A scene that names a material is built with its angles: the panel shows them (it had
  // shown the raw constants, which the world did not use).
  WettingConfig w;
  w.material = "Car Paint Wax";
  WettingUi u = wetting_ui_from(w);
  EXPECT_TRUE(u.by_angle);
  EXPECT_FLOAT_EQ(u.angle, 90.0f);
  EXPECT_FLOAT_EQ(u.hysteresis, 25.0f);
  EXPECT_EQ(u.model, 1) << "abe + kinetic: the hysteresis needs the kinetic term";
  ASSERT_GE(u.material, 0);
  EXPECT_EQ(materials::kMaterials[std::size_t(u.material)].name, "car_paint_wax");
  // Angles given beside the material win, as in the scene reader.
  w.contact_angle_deg = 80;
  w.hysteresis_deg = 0;
  u = wetting_ui_from(w);
  EXPECT_FLOAT_EQ(u.angle, 80.0f);
  EXPECT_EQ(u.model, 0);
  EXPECT_EQ(u.material, -1) << "not the preset's angles: the list does not name it";
  w.contact_angle_deg = -1;  // the preset's angle, another hysteresis
  u = wetting_ui_from(w);
  EXPECT_FLOAT_EQ(u.angle, 90.0f);
  EXPECT_EQ(u.material, -1);
  // No material: the raw constants.
  u = wetting_ui_from(WettingConfig{});
  EXPECT_FALSE(u.by_angle);
  EXPECT_EQ(u.material, -1);
}

TEST(ViewerSubsteps, FillsTheFrameBudgetAndAdapts) {
  SubstepController c;
  c.speed = 0;                               // no real-time cap
  EXPECT_EQ(c.substeps(1.0 / 60, 1e-5), 1);  // nothing measured yet
  c.record_render(0.004);
  for (int i = 0; i < 50; ++i) c.record_simulation(100, 100 * 1e-4);  // 0.1 ms per step
  // (1/60 - 4 ms) / 0.1 ms = 126 steps.
  EXPECT_NEAR(c.substeps(1.0 / 60, 1e-5), 126, 1);
  // Steps get 10x dearer: the controller follows within a few frames.
  for (int i = 0; i < 30; ++i) c.record_simulation(10, 10 * 1e-3);
  EXPECT_NEAR(c.substeps(1.0 / 60, 1e-5), 12, 1);
  // Drawing alone overruns the frame (100 ms): the simulation keeps a quarter of the longer
  // frame, 100 / 3 ms = 33 steps of 1 ms.
  for (int i = 0; i < 80; ++i) c.record_render(0.1);
  EXPECT_EQ(c.substeps(1.0 / 60, 1e-5), 33);
  for (int i = 0; i < 50; ++i) c.record_simulation(1, 1.0);
  EXPECT_EQ(c.substeps(1.0 / 60, 1e-5), 1);
}

TEST(ViewerSubsteps, NeverRunsAheadOfRealTime) {
  SubstepController c;
  c.speed = 1.0;
  c.record_render(0.001);
  for (int i = 0; i < 50; ++i) c.record_simulation(1000, 1000 * 1e-7);  // very cheap steps
  // A 1/60 s frame at dt = 1e-4 s: 167 steps keep real time, though the budget allows more.
  EXPECT_EQ(c.substeps(1.0 / 60, 1e-4), 167);
  c.speed = 0.5;
  EXPECT_EQ(c.substeps(1.0 / 60, 1e-4), 84);
  // A stall (a 5 s frame) counts as 0.1 s, not as a burst of 5 s of steps.
  c.speed = 1.0;
  EXPECT_EQ(c.substeps(5.0, 1e-4), 1000);
  c.max_substeps = 300;
  EXPECT_EQ(c.substeps(5.0, 1e-4), 300);
}

TEST(ViewerSolids, BoxTrianglesCoverTheBoxWithOutwardNormals) {
  SolidConfig box;
  box.min = {-0.01f, -0.001f, -0.002f};
  box.max = {0.01f, 0.0f, 0.002f};
  const auto tris = solid_triangles(box);
  ASSERT_EQ(tris.size(), 36u);
  const Vec3 centre = (box.min + box.max) * 0.5f;
  for (std::size_t i = 0; i < tris.size(); i += 3) {
    const Vec3 c = (tris[i].position + tris[i + 1].position + tris[i + 2].position) / 3.0f;
    EXPECT_GT(dot(tris[i].normal, c - centre), 0.0f) << "triangle " << i / 3;
    // Counter-clockwise seen from outside: the winding agrees with the normal.
    const Vec3 w =
        cross(tris[i + 1].position - tris[i].position, tris[i + 2].position - tris[i].position);
    EXPECT_GT(dot(w, tris[i].normal), 0.0f);
  }
  Vec3 lo, hi;
  solid_bounds({box}, &lo, &hi);
  expect_near(lo, box.min, 1e-7f);
  expect_near(hi, box.max, 1e-7f);
  // Tilted about z by 90 degrees around its centre: x extent becomes y extent.
  box.tilt_deg = {0, 0, 90};
  solid_bounds({box}, &lo, &hi);
  EXPECT_NEAR(hi.y - lo.y, 0.02f, 1e-6f);
  EXPECT_NEAR(hi.x - lo.x, 0.001f, 1e-6f);
}

SceneConfig push_left_scene() {
  return io::load_scene(std::string(SHIZUKU_SOURCE_DIR) + "/scenes/push_left.json");
}

TEST(ViewerSession, AdvanceToLandsOnTheTimeAndMeasures) {
  Session s(push_left_scene());
  s.world().set_threads(1);
  const int n = s.advance_to(0.002);
  EXPECT_GT(n, 10);
  EXPECT_NEAR(s.world().time(), 0.002, 1e-9);
  EXPECT_GE(s.history.size(), 2u);
  EXPECT_GT(s.last_metrics.particles, 100);
  // Pausing stops interactive frames.
  s.paused = true;
  EXPECT_EQ(s.advance_frame(1.0 / 60), 0);
  EXPECT_NEAR(s.world().time(), 0.002, 1e-9);
  s.paused = false;
  EXPECT_GE(s.advance_frame(1.0 / 60), 1);
}

TEST(ViewerSession, FitsTheYoungLaplaceAngleNowAndThen) {
  // The Young-Laplace fit costs ~40x the rest of a measurement: the session refits it every
  // young_laplace_every simulated seconds and carries it in between.
  Session s(push_left_scene());
  s.world().set_threads(1);
  s.young_laplace_every = 0.002;
  s.reset();           // the schedule starts again with the new interval
  s.advance_to(0.03);  // the drop has met the plate: refitted every 2 ms
  const float at_30ms = s.last_metrics.young_laplace_angle;
  EXPECT_GT(at_30ms, 0.0f);
  EXPECT_LT(at_30ms, 180.0f);
  s.young_laplace_every = 1.0;  // the next fit (by 32 ms) is the last for a second
  s.advance_to(0.032);
  const float carried = s.last_metrics.young_laplace_angle;
  const float carried_height = s.last_metrics.young_laplace_height;
  ASSERT_TRUE(std::isfinite(carried));
  ASSERT_TRUE(std::isfinite(carried_height));
  s.advance_to(0.05);
  EXPECT_GE(s.history.size(), 20u);
  EXPECT_EQ(s.last_metrics.young_laplace_angle, carried) << "carried between fits";
  EXPECT_EQ(s.last_metrics.young_laplace_height, carried_height) << "the fitted drop with it";
  const float now = s.world().measure({}, true).young_laplace_angle;
  EXPECT_NE(now, carried) << "the drop moved on: a fit now would differ";
  s.reset();  // fits again at once
  EXPECT_NE(s.last_metrics.young_laplace_angle, carried);
}

TEST(ViewerSession, TheFollowedCentreMovesOnBetweenMeasurements) {
  // The camera follows drop_centre_now(): between two measurements it carries the measured
  // centroid on by the measured velocity, so a pushed drop's centre moves every frame.
  Session s(push_left_scene());
  s.world().set_threads(1);
  s.measure_every = 0.01;
  s.reset();  // the schedule starts again with the new interval
  s.key_accel = {-6.0f, 0, 0};
  s.advance_to(0.1);
  const double measured = s.last_measure_time;  // the next measurement is 10 ms later
  s.advance_to(measured + 0.008);
  ASSERT_EQ(s.last_measure_time, measured);
  const Vec3 truth = s.world().measure({}, false).centroid;
  const float spacing = s.world().constants().spacing;
  const float lag = length(s.last_metrics.centroid - truth);
  const float now = length(s.drop_centre_now() - truth);
  std::printf("8 ms after the measurement: measured centroid %.3f s off, carried on %.3f s\n",
              lag / spacing, now / spacing);
  EXPECT_GT(lag, 0.1f * spacing) << "the drop moves between measurements";
  EXPECT_LT(now, 0.5f * lag);  // 0.54 and 0.16 spacings when written (the push accelerates it)
}

TEST(ViewerSession, ADropThatLeavesThePlateIsNotFollowed) {
  // push_left's plate; its drop is over it, but not once it is carried past the plate's end
  // by more than its radius, nor below the plate.
  SceneConfig sc = push_left_scene();
  Session s(sc);
  s.single_step();
  EXPECT_TRUE(s.drop_over_plate()) << "deposited above it";
  Vec3 lo, hi;
  solid_bounds(sc.solids, &lo, &hi);
  const float r = std::cbrt(3.0f * s.last_metrics.volume / (4.0f * kPi));
  s.last_metrics.centroid = {hi.x + 0.9f * r, hi.y, 0.5f * (lo.z + hi.z)};
  s.last_metrics.centroid_velocity = {};
  EXPECT_TRUE(s.drop_over_plate()) << "at the edge, partly over the plate";
  s.last_metrics.centroid.x = hi.x + 1.1f * r;
  EXPECT_FALSE(s.drop_over_plate());
  s.last_metrics.centroid = {0.5f * (lo.x + hi.x), lo.y - 1.1f * r, 0.5f * (lo.z + hi.z)};
  EXPECT_FALSE(s.drop_over_plate()) << "fallen below it";
  s.last_metrics.volume = 0;  // no drop left (every particle left the domain)
  EXPECT_FALSE(s.drop_over_plate());
  // With no solids there is nothing to leave: the drop is followed.
  sc.solids.clear();
  Session free(sc);
  free.single_step();
  EXPECT_TRUE(free.drop_over_plate());
}

TEST(ViewerSession, TiltPushWettingDropAndReset) {
  Session s(push_left_scene());
  s.world().set_threads(1);
  const std::size_t n0 = s.world().fluid().size();
  s.tilt = {0.0f, 30.0f};
  s.key_accel = {-6.0f, 0, 0};
  s.single_step();
  // Gravity and the push reached the world: with both along -x every particle accelerates
  // to -x on average.
  double ax = 0;
  for (float a : s.world().fluid().ax) ax += a;
  EXPECT_LT(ax / double(n0), -5.0);
  WettingConfig w = s.wetting();
  w.k_ift = 0.8f;
  s.set_wetting(w);
  EXPECT_FLOAT_EQ(s.wetting().k_ift, 0.8f);
  WettingConfig bad = w;
  bad.c = -3;
  EXPECT_THROW(s.set_wetting(bad), std::invalid_argument);
  EXPECT_FLOAT_EQ(s.wetting().c, w.c);  // the previous one is kept
  std::string err;
  ASSERT_TRUE(s.drop_at({-0.01f, 0.0f, 0.0f}, &err)) << err;
  EXPECT_EQ(s.world().fluid().size(), 2 * n0);
  // A drop inside the plate is refused with a message.
  EXPECT_FALSE(s.drop_at({-0.01f, -0.0012f, 0.0f}, &err));
  EXPECT_FALSE(err.empty());
  // Off the plate (it ends at x = 3 mm): refused, nothing added.
  EXPECT_FALSE(s.drop_at({0.01f, 0.0f, 0.0f}, &err));
  EXPECT_NE(err.find("off the plate"), std::string::npos) << err;
  EXPECT_EQ(s.world().fluid().size(), 2 * n0);
  s.reset();
  EXPECT_EQ(s.world().fluid().size(), n0);
  EXPECT_EQ(s.world().time(), 0.0);
  EXPECT_FLOAT_EQ(s.world().scene().solids[0].wetting.k_ift, 0.8f);  // kept across reset
}

TEST(ViewerSession, ABlowUpPausesWithAMessageUntilReset) {
  // A state without a finite time step (World::step throws): the session pauses and says why
  // instead of ending the viewer; R (reset) starts again.
  Session s(push_left_scene());
  s.world().set_threads(1);
  s.advance_to(0.0005);
  WorldState bad = s.world().save_state();
  bad.max_speed = std::numeric_limits<float>::quiet_NaN();
  s.world().restore_state(bad);
  const double t = s.world().time();
  EXPECT_EQ(s.advance_frame(1.0 / 60), 0);
  EXPECT_TRUE(s.paused);
  EXPECT_NE(s.failure.find("the simulation blew up: step "), std::string::npos) << s.failure;
  EXPECT_EQ(s.world().time(), t);
  s.single_step();  // does not step a dead run
  EXPECT_EQ(s.advance_to(t + 0.001), 0);
  EXPECT_EQ(s.world().time(), t);
  s.reset();
  EXPECT_TRUE(s.failure.empty());
  EXPECT_FALSE(s.paused);
  EXPECT_GE(s.advance_frame(1.0 / 60), 1);
  EXPECT_GT(s.world().time(), 0.0);
}

TEST(ViewerVisibility, BuriedParticlesGoLastAndFlaggedOnesAlwaysShow) {
  FluidParticles f;
  f.resize(4);
  for (std::size_t i = 0; i < 4; ++i) {
    f.x[i] = float(i);
    f.y[i] = f.z[i] = 0;
    f.flags[i] = 0;
  }
  f.neighbours = {33, 24, uint16_t(kBuriedNeighbours), 35};
  f.flags[3] = kNearSolid;  // its kernel sphere is cut by the solid: it may show
  std::vector<float> out;
  ASSERT_EQ(pack_visible_first(f, true, &out), 2u);
  ASSERT_EQ(out.size(), 16u);
  EXPECT_EQ(out[0], 1.0f);  // the surface particle, then the one beside the solid
  EXPECT_EQ(out[4], 3.0f);
  EXPECT_EQ(out[7], float(kNearSolid));
  EXPECT_EQ(out[8] + out[12], 2.0f);  // the buried ones (0 and 2) fill the rest
  EXPECT_EQ(pack_visible_first(f, false, &out), 4u);
  EXPECT_EQ(out[0], 0.0f);    // unculled: in particle order
  f.neighbours.assign(4, 0);  // before the first step: nothing is buried
  EXPECT_EQ(pack_visible_first(f, true, &out), 4u);
}

}  // namespace
}  // namespace shizuku::viewer
