// Scene reader (src/io/scene_reader.cpp): defaults, every class of error with its one-line
// message naming the key path, --set overrides, OBJ meshes, and the bundled scenes.

#include "shizuku/io/scene_reader.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "shizuku/calibration.hpp"
#include "shizuku/health.hpp"
#include "shizuku/world.hpp"

namespace shizuku::io {
namespace {

const std::string kData = std::string(SHIZUKU_SOURCE_DIR) + "/tests/data";
const std::string kOrigin = "scenes/x.json";
const std::string kOneDrop = R"("drops": [{}])";

SceneConfig parse(const std::string& text, const std::vector<Override>& overrides = {}) {
  return parse_scene(text, kOrigin, kData, overrides);
}

/// The SceneError message of `action`; fails the test if nothing (or something else) is thrown
/// or if the message is not a single line.
std::string error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const SceneError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << "message is not one line: " << what;
    return what;
  }
  ADD_FAILURE() << "expected a SceneError";
  return {};
}

std::string parse_error(const std::string& text, const std::vector<std::string>& sets = {}) {
  return error_of([&] {
    std::vector<Override> overrides;
    for (const std::string& s : sets) overrides.push_back(parse_override(s));
    parse(text, overrides);
  });
}

std::string with_drop(const std::string& members) {
  return "{" + members + ", " + kOneDrop + "}";
}

std::string one_solid(const std::string& solid_members) {
  return with_drop(
      R"("solids": [{"shape": "box", "min": [-1e-2, -1e-3, -1e-2], "max": [1e-2, 0, 1e-2])" +
      (solid_members.empty() ? "" : ", " + solid_members) + "}]");
}

/// A scratch file, removed when the test ends.
class TempFile {
 public:
  TempFile(const std::string& name, const std::string& content)
      : path_((std::filesystem::temp_directory_path() /
               ("shizuku_scene_test_" + std::to_string(::getpid()) + "_" + name))
                  .string()) {
    std::ofstream(path_) << content;
  }
  ~TempFile() { std::filesystem::remove(path_); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// --- valid scenes ------------------------------------------------------------------------------

TEST(SceneReader, MinimalSceneTakesTheStructDefaults) {
  const SceneConfig s = parse("{" + kOneDrop + "}");
  const SceneConfig d;
  const DropConfig dd;
  EXPECT_EQ(s.name, d.name);
  EXPECT_EQ(s.simulation.particle_spacing, d.simulation.particle_spacing);
  EXPECT_EQ(s.simulation.duration, d.simulation.duration);
  EXPECT_EQ(s.simulation.time_step, d.simulation.time_step);
  EXPECT_EQ(s.simulation.cfl, d.simulation.cfl);
  EXPECT_EQ(s.simulation.gravity.y, d.simulation.gravity.y);
  EXPECT_EQ(s.simulation.threads, d.simulation.threads);
  EXPECT_EQ(s.fluid.density, d.fluid.density);
  EXPECT_EQ(s.fluid.surface_tension, d.fluid.surface_tension);
  EXPECT_EQ(s.fluid.viscosity, d.fluid.viscosity);
  EXPECT_EQ(s.fluid.artificial_viscosity, d.fluid.artificial_viscosity);
  EXPECT_EQ(s.fluid.sound_speed, d.fluid.sound_speed);
  EXPECT_EQ(s.fluid.curvature, d.fluid.curvature);
  EXPECT_TRUE(s.solids.empty());
  EXPECT_TRUE(s.forces.empty());
  ASSERT_EQ(s.drops.size(), 1u);
  EXPECT_EQ(s.drops[0].radius, dd.radius);
  EXPECT_EQ(s.drops[0].particles, dd.particles);
  EXPECT_EQ(s.drops[0].center.y, dd.center.y);
  EXPECT_EQ(s.output.every, d.output.every);
  EXPECT_EQ(s.output.vtk, d.output.vtk);
  EXPECT_EQ(s.output.pov, d.output.pov);
}

TEST(SceneReader, DesignExampleParses) {
  const SceneConfig s = parse(R"({
    "name": "push-left",
    "simulation": { "particle_spacing": 2.0e-4, "duration": 1.0, "time_step": "auto",
                    "gravity": [0, -9.81, 0], "threads": 0 },
    "fluid":  { "density": 1000, "surface_tension": 0.0728, "viscosity": 0.001 },
    "solids": [ { "name": "plate", "shape": "box", "min": [-0.01, -0.001, -0.01],
                  "max": [0.01, 0, 0.01], "tilt_deg": [0, 0, 15],
                  "wetting": { "model": "abe", "contact_angle_deg": 90, "k_ca": 0.5 } } ],
    "drops":  [ { "center": [0, 0.0012, 0], "radius": 1.0e-3 } ],
    "forces": [ { "acceleration": [-3.0, 0, 0], "start": 0.2, "end": 0.8 } ],
    "output": { "every": 0.01, "vtk": true, "pov": false }
  })");
  EXPECT_EQ(s.name, "push-left");
  EXPECT_FLOAT_EQ(s.simulation.particle_spacing, 2.0e-4f);
  EXPECT_EQ(s.simulation.time_step, 0.0f);
  EXPECT_FLOAT_EQ(s.simulation.gravity.y, -9.81f);
  ASSERT_EQ(s.solids.size(), 1u);
  const SolidConfig& plate = s.solids[0];
  EXPECT_EQ(plate.name, "plate");
  EXPECT_EQ(plate.shape, SolidShape::kBox);
  EXPECT_FLOAT_EQ(plate.min.y, -0.001f);
  EXPECT_FLOAT_EQ(plate.max.x, 0.01f);
  EXPECT_FLOAT_EQ(plate.tilt_deg.z, 15.0f);
  EXPECT_EQ(plate.wetting.model, WettingModel::kAbe);
  EXPECT_FLOAT_EQ(plate.wetting.contact_angle_deg, 90.0f);
  EXPECT_FLOAT_EQ(plate.wetting.k_ca, 0.5f);
  EXPECT_FLOAT_EQ(plate.wetting.hysteresis_deg, -1.0f);  // not given
  ASSERT_EQ(s.forces.size(), 1u);
  EXPECT_FLOAT_EQ(s.forces[0].acceleration.x, -3.0f);
  EXPECT_FLOAT_EQ(s.forces[0].start, 0.2f);
  EXPECT_FLOAT_EQ(s.forces[0].end, 0.8f);
  EXPECT_TRUE(s.output.vtk);
  EXPECT_FALSE(s.output.pov);
}

TEST(SceneReader, NumbersOrAuto) {
  SceneConfig s = parse(with_drop(R"("simulation": {"time_step": 1e-5},
                                     "fluid": {"sound_speed": "auto"})"));
  EXPECT_FLOAT_EQ(s.simulation.time_step, 1e-5f);
  EXPECT_EQ(s.fluid.sound_speed, 0.0f);
  s = parse(with_drop(R"("simulation": {"time_step": "auto"}, "fluid": {"sound_speed": 3})"));
  EXPECT_EQ(s.simulation.time_step, 0.0f);
  EXPECT_FLOAT_EQ(s.fluid.sound_speed, 3.0f);
}

TEST(SceneReader, SettleTimeAndDamping) {
  SceneConfig s =
      parse(with_drop(R"("simulation": {"settle_time": 0.1, "settle_damping": 0.002})"));
  EXPECT_FLOAT_EQ(s.simulation.settle_time, 0.1f);
  EXPECT_FLOAT_EQ(s.simulation.settle_damping, 0.002f);
  s = parse(with_drop(R"("simulation": {"settle_time": 0.1, "settle_damping": "auto"})"));
  EXPECT_EQ(s.simulation.settle_damping, 0.0f);
  EXPECT_EQ(parse(with_drop(R"("name": "x")")).simulation.settle_time, 0.0f);  // off by default
}

TEST(SceneReaderErrors, SettleValuesAreChecked) {
  std::string e = parse_error(with_drop(R"("simulation": {"settle_time": -1})"));
  EXPECT_NE(e.find("simulation.settle_time: must be >= 0 s, got -1"), std::string::npos) << e;
  e = parse_error(with_drop(R"("simulation": {"settle_time": 0.1, "settle_damping": -2})"));
  EXPECT_NE(e.find("simulation.settle_damping: must be \"auto\" or a positive time in s"),
            std::string::npos)
      << e;
  e = parse_error(
      with_drop(R"("simulation": {"settle_time": 0.1}, "fluid": {"surface_tension": 0})"));
  EXPECT_NE(e.find("simulation.settle_damping: \"auto\" is half the largest drop's capillary "
                   "time, which needs fluid.surface_tension > 0"),
            std::string::npos)
      << e;
}

TEST(SceneReader, FluidSection) {
  const SceneConfig s = parse(with_drop(R"("fluid": {"density": 998, "surface_tension": 0.07,
      "viscosity": 0.002, "artificial_viscosity": 0.1, "cohesion": 0.5, "curvature": 0.5})"));
  EXPECT_FLOAT_EQ(s.fluid.density, 998.0f);
  EXPECT_FLOAT_EQ(s.fluid.cohesion, 0.5f);
  EXPECT_FLOAT_EQ(FluidConfig{}.cohesion, 1.0f) << "the default";
  const std::string e = parse_error(with_drop(R"("fluid": {"cohesion": -1})"));
  EXPECT_NE(e.find("fluid.cohesion: must be in [0, 10], got -1"), std::string::npos) << e;
  EXPECT_FLOAT_EQ(s.fluid.cohesion_range, 2.0f) << "the default, the kernel's h";
  EXPECT_FLOAT_EQ(parse(with_drop(R"("fluid": {"cohesion_range": 3})")).fluid.cohesion_range, 3);
  for (const char* bad : {"1.5", "4.5"}) {
    const std::string r =
        parse_error(with_drop(std::string(R"("fluid": {"cohesion_range": )") + bad + "}"));
    EXPECT_NE(
        r.find(std::string("fluid.cohesion_range: must be in [2, 4] particle spacings, got ") +
               bad),
        std::string::npos)
        << r;
  }
  EXPECT_FLOAT_EQ(s.fluid.surface_tension, 0.07f);
  EXPECT_FLOAT_EQ(s.fluid.viscosity, 0.002f);
  EXPECT_FLOAT_EQ(s.fluid.artificial_viscosity, 0.1f);
  EXPECT_FLOAT_EQ(s.fluid.curvature, 0.5f);
  EXPECT_EQ(s.fluid.liquid, LiquidModel::kCohesive) << "the default";
}

TEST(SceneReader, RelaxingLiquidSetsItsWeightsUnlessGiven) {
  const SceneConfig r = parse(with_drop(R"("fluid": {"liquid": "relaxing"})"));
  EXPECT_EQ(r.fluid.liquid, LiquidModel::kRelaxing);
  EXPECT_FLOAT_EQ(r.fluid.cohesion, kRelaxingCohesion);
  EXPECT_FLOAT_EQ(r.fluid.curvature, kRelaxingCurvature);
  const SceneConfig o = parse(with_drop(R"("fluid": {"cohesion": 0.7, "liquid": "relaxing"})"));
  EXPECT_FLOAT_EQ(o.fluid.cohesion, 0.7f) << "a weight given explicitly wins, in any order";
  EXPECT_FLOAT_EQ(o.fluid.curvature, kRelaxingCurvature);
  const std::string e = parse_error(with_drop(R"("fluid": {"liquid": "honey"})"));
  EXPECT_NE(e.find("fluid.liquid"), std::string::npos) << e;
  EXPECT_NE(e.find("relaxing"), std::string::npos) << "names what is expected: " << e;
}

TEST(SceneReader, LongRangeLiquidSetsItsWeightsAndRangeUnlessGiven) {
  const SceneConfig r = parse(with_drop(R"("fluid": {"liquid": "long_range"})"));
  EXPECT_EQ(r.fluid.liquid, LiquidModel::kLongRange);
  EXPECT_FLOAT_EQ(r.fluid.cohesion, kLongRangeCohesion);
  EXPECT_FLOAT_EQ(r.fluid.cohesion_range, kLongRangeCohesionRange);
  EXPECT_FLOAT_EQ(r.fluid.curvature, 0.0f);
  EXPECT_TRUE(wall_balances_all(r.fluid.liquid)) << "the relaxing liquid's wall";
  EXPECT_FALSE(wall_balances_all(LiquidModel::kCohesive));
  const SceneConfig o =
      parse(with_drop(R"("fluid": {"cohesion_range": 2.5, "liquid": "long_range"})"));
  EXPECT_FLOAT_EQ(o.fluid.cohesion_range, 2.5f) << "a range given explicitly wins";
  EXPECT_FLOAT_EQ(o.fluid.cohesion, kLongRangeCohesion);
  const std::string e = parse_error(with_drop(R"("fluid": {"liquid": "honey"})"));
  EXPECT_NE(e.find("long_range"), std::string::npos) << "names what is expected: " << e;
  for (LiquidModel l : {LiquidModel::kCohesive, LiquidModel::kRelaxing, LiquidModel::kLongRange}) {
    LiquidModel back = LiquidModel::kCohesive;
    ASSERT_TRUE(parse_liquid(liquid_name(l), &back)) << liquid_name(l);
    EXPECT_EQ(back, l);
    const std::string fluid = "\"fluid\": {\"liquid\": \"" + std::string(liquid_name(l)) + "\"}";
    EXPECT_EQ(parse(with_drop(fluid)).fluid.liquid, l) << "the scene's name is the summary's";
  }
  LiquidModel unchanged = LiquidModel::kRelaxing;
  EXPECT_FALSE(parse_liquid("long-range", &unchanged));
  EXPECT_EQ(unchanged, LiquidModel::kRelaxing);
}

TEST(SceneReader, PlaneAndDropByParticleCount) {
  const SceneConfig s = parse(R"({
    "solids": [{"shape": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "half_size": 0.005,
                "wetting": {"model": "none"}}],
    "drops": [{"particles": 150, "velocity": [0.1, 0, 0]}, {"radius": 5e-4}]
  })");
  ASSERT_EQ(s.solids.size(), 1u);
  EXPECT_EQ(s.solids[0].shape, SolidShape::kPlane);
  EXPECT_FLOAT_EQ(s.solids[0].half_size, 0.005f);
  EXPECT_EQ(s.solids[0].wetting.model, WettingModel::kNone);
  ASSERT_EQ(s.drops.size(), 2u);
  EXPECT_EQ(s.drops[0].particles, 150);
  EXPECT_FLOAT_EQ(s.drops[0].velocity.x, 0.1f);
  EXPECT_FLOAT_EQ(s.drops[1].radius, 5e-4f);
}

TEST(SceneReader, WholeNumbersWrittenAsFloatsAreIntegers) {
  const SceneConfig s =
      parse(R"({"simulation": {"threads": 2.0}, "drops": [{"particles": 150.0}]})");
  EXPECT_EQ(s.simulation.threads, 2);
  EXPECT_EQ(s.drops[0].particles, 150);
}

TEST(SceneReader, WettingAnglesAreRecorded) {
  SceneConfig s = parse(one_solid(
      R"("wetting": {"material": "glass", "contact_angle_deg": 60,
                     "k_ift": -2e-6, "c": 18, "band": 1e-4, "beta": 0.5, "colour": 1.2})"));
  const WettingConfig& w = s.solids[0].wetting;
  EXPECT_FLOAT_EQ(w.colour, 1.2f);
  EXPECT_EQ(w.material, "glass");
  EXPECT_FLOAT_EQ(w.contact_angle_deg, 60.0f);
  EXPECT_FLOAT_EQ(w.k_ift, -2e-6f);
  EXPECT_FLOAT_EQ(w.c, 18.0f);
  EXPECT_FLOAT_EQ(w.band, 1e-4f);
  EXPECT_FLOAT_EQ(w.beta, 0.5f);
}

TEST(SceneReader, RawConstantsThatAnglesReplaceAreNoted) {
  // `--set ...contact_angle_deg=95` on a scene written with k_ift: the angle sets k_ift (and c
  // and beta), and the run says which of the values given it replaced, instead of dropping them
  // silently. The notes read the scene as the run has it: its angles resolved to constants.
  auto resolved = [](const std::string& wetting, const std::string& more = "") {
    SceneConfig sc = parse(with_drop(
        R"("solids": [{"shape": "box", "min": [-1e-2, -1e-3, -1e-2], "max": [1e-2, 0, 1e-2],)"
        R"( "name": "plate", "wetting": )" +
        wetting + "}]" + (more.empty() ? "" : ", " + more)));
    for (SolidConfig& solid : sc.solids)
      EXPECT_EQ(calibration::resolve_degrees(solid.wetting, sc.fluid,
                                             calibration::scene_resolution(sc), "w"),
                "");
    return sc;
  };
  auto notes_of = [&](const std::string& wetting, const std::string& more = "") {
    return calibration::wetting_notes(resolved(wetting, more));
  };
  const SceneConfig given = resolved(R"({"k_ift": 0.5, "k_ca": 0.1, "band": 1e-4})");
  const auto& raw = given.solids[0].wetting.raw_given;
  ASSERT_EQ(raw.size(), 2u);
  EXPECT_EQ(raw[0].key, "k_ift");
  EXPECT_EQ(raw[0].value, 0.5f);
  EXPECT_EQ(raw[1].key, "k_ca");
  EXPECT_EQ(raw[1].value, 0.1f);
  EXPECT_TRUE(calibration::wetting_notes(given).empty()) << "constants alone: nothing replaced";

  // k_ift replaced; c and beta given as the table's own (15, 0.9) are not named; k_ca is kept
  // (no hysteresis asked)
  std::vector<std::string> n =
      notes_of(R"({"k_ift": 0.5, "c": 15, "beta": 0.9, "k_ca": 0.1, "contact_angle_deg": 80})");
  ASSERT_EQ(n.size(), 1u);
  EXPECT_TRUE(n[0].starts_with("solids[0] (plate): the angles in degrees set k_ift 0.5 -> "))
      << n[0];
  EXPECT_TRUE(
      n[0].ends_with(", in place of the values given (summary.json's \"wetting\" has "
                     "the ones used)"))
      << n[0];
  EXPECT_EQ(n[0].find("beta"), std::string::npos) << n[0];
  EXPECT_EQ(n[0].find("k_ca"), std::string::npos) << n[0];
  n = notes_of(R"({"c": 3, "k_ca": 0.1, "contact_angle_deg": 90, "hysteresis_deg": 10})");
  ASSERT_EQ(n.size(), 1u);
  EXPECT_NE(n[0].find("set c 3 -> 15, k_ca 0.1 -> "), std::string::npos) << n[0];
  // a material brings its hysteresis, so it sets k_ca too
  n = notes_of(R"({"k_ca": 0.3, "material": "car_paint_wax"})");
  ASSERT_EQ(n.size(), 1u);
  EXPECT_NE(n[0].find("material 'car_paint_wax' set k_ca 0.3 -> "), std::string::npos) << n[0];
  // the relaxing liquid's angles set beta (and below its table the colour), on either model
  // that has adhesion, and not c
  const std::string relaxing = R"("fluid": {"liquid": "relaxing"})";
  n = notes_of(R"({"model": "akinci", "beta": 0.3, "c": 3, "contact_angle_deg": 120})", relaxing);
  ASSERT_EQ(n.size(), 1u);
  EXPECT_NE(n[0].find("set beta 0.3 -> "), std::string::npos) << n[0];
  EXPECT_EQ(n[0].find(" c "), std::string::npos) << n[0];
  EXPECT_TRUE(notes_of(R"({"band": 1e-4, "contact_angle_deg": 80})").empty());
}

TEST(SceneReader, HysteresisAndMaterialsResolveToConstants) {
  // Advancing/receding are read as static = their mean, hysteresis = their difference, and
  // resolved to k_ift (angle table) and k_ca (Furmidge rim friction, calibration.hpp).
  const SceneConfig a =
      parse(one_solid(R"("wetting": {"advancing_deg": 100, "receding_deg": 80})"));
  const SceneConfig b =
      parse(one_solid(R"("wetting": {"contact_angle_deg": 90, "hysteresis_deg": 20})"));
  EXPECT_FLOAT_EQ(a.solids[0].wetting.contact_angle_deg, 90.0f);
  EXPECT_FLOAT_EQ(a.solids[0].wetting.hysteresis_deg, 20.0f);
  EXPECT_FLOAT_EQ(b.solids[0].wetting.hysteresis_deg, 20.0f);
  // Hysteresis without a static angle has nothing to centre on.
  std::string e = parse_error(one_solid(R"("wetting": {"hysteresis_deg": 10})"));
  EXPECT_NE(e.find("solids[0].wetting.hysteresis_deg"), std::string::npos) << e;
  EXPECT_NE(e.find("contact_angle_deg"), std::string::npos) << e;
  // A static angle outside the calibrated range is refused.
  e = parse_error(one_solid(R"("wetting": {"contact_angle_deg": 30})"));
  EXPECT_NE(e.find("outside the calibrated range"), std::string::npos) << e;
  // Materials: a known preset is accepted; one beyond the model's reach is refused with its
  // value; an unknown name lists the known ones.
  EXPECT_EQ(
      parse(one_solid(R"("wetting": {"material": "car_paint_wax"})")).solids[0].wetting.material,
      "car_paint_wax");
  // Names are read in any case, with spaces or '-' for '_', and "teflon" is PTFE.
  const SceneConfig waxed = parse(one_solid(R"("wetting": {"material": "Car Paint-Wax"})"));
  WettingConfig w = waxed.solids[0].wetting;
  EXPECT_EQ(
      calibration::resolve_degrees(w, waxed.fluid, calibration::scene_resolution(waxed), "wetting"),
      "");
  EXPECT_EQ(w.material, "car_paint_wax");
  EXPECT_FLOAT_EQ(w.contact_angle_deg, 90.0f);
  EXPECT_FLOAT_EQ(w.hysteresis_deg, 25.0f);
  e = parse_error(one_solid(R"("wetting": {"material": "Teflon"})"));
  EXPECT_NE(e.find("110 deg is outside the calibrated range"), std::string::npos) << e;
  EXPECT_NE(e.find("(material 'ptfe')"), std::string::npos) << e;
  e = parse_error(one_solid(R"("wetting": {"material": "lotus_leaf"})"));
  EXPECT_NE(e.find("160 deg is outside the calibrated range"), std::string::npos) << e;
  EXPECT_NE(e.find("lotus_leaf"), std::string::npos) << e;
  // ... and, where the relaxing liquid's table reaches the angle, the error says so
  EXPECT_NE(e.find(R"(the relaxing liquid ("fluid": {"liquid": "relaxing"}) reaches)"),
            std::string::npos)
      << e;
  // but not past the end of that table too
  e = parse_error(one_solid(R"("wetting": {"contact_angle_deg": 179})"));
  EXPECT_NE(e.find("179 deg is outside the calibrated range"), std::string::npos) << e;
  EXPECT_EQ(e.find("relaxing"), std::string::npos) << e;
  e = parse_error(one_solid(R"("wetting": {"material": "unobtainium"})"));
  EXPECT_NE(e.find("solids[0].wetting.material: unknown material 'unobtainium'"), std::string::npos)
      << e;
  EXPECT_NE(e.find("ptfe"), std::string::npos) << e;
  EXPECT_NE(e.find("(also teflon, lotus"), std::string::npos) << e;
}

// --- errors: keys, types, values ---------------------------------------------------------------

TEST(SceneReaderErrors, UnknownKeyAtTopLevel) {
  const std::string e = parse_error(with_drop(R"("outptu": {})"));
  EXPECT_NE(e.find("scenes/x.json: outptu: unknown key (expected one of: name, simulation, "
                   "fluid, solids, drops, forces, output)"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("did you mean \"output\"?"), std::string::npos) << e;
}

TEST(SceneReaderErrors, UnknownKeyInSection) {
  const std::string e = parse_error(with_drop(R"("simulation": {"partcle_spacing": 1e-4})"));
  EXPECT_NE(e.find("scenes/x.json: simulation.partcle_spacing: unknown key (expected one of: "
                   "particle_spacing, duration, time_step, cfl, gravity, threads, settle_time, "
                   "settle_damping)"),
            std::string::npos)
      << e;
}

TEST(SceneReaderErrors, ColourOutOfRangeIsNamed) {
  for (const char* bad : {"-0.5", "3.5"}) {
    const std::string e =
        parse_error(one_solid(std::string(R"("wetting": {"k_ift": 0, "colour": )") + bad + "}"));
    EXPECT_NE(e.find(std::string("solids[0].wetting.colour: expected 0 (the solid as air) to 3, "
                                 "got ") +
                     bad),
              std::string::npos)
        << e;
  }
}

TEST(SceneReaderErrors, UnknownKeyDeepInsideAnArray) {
  std::string e = parse_error(one_solid(R"("wetting": {"k_cax": 1})"));
  EXPECT_NE(e.find("scenes/x.json: solids[0].wetting.k_cax: unknown key (expected one of: model, "
                   "contact_angle_deg, hysteresis_deg, advancing_deg, receding_deg, material, "
                   "k_ift, c, k_ca, band, beta, colour); did you mean \"k_ca\"?"),
            std::string::npos)
      << e;

  e = parse_error(R"({"drops": [{}, {"colour": "blue"}]})");
  EXPECT_NE(e.find("scenes/x.json: drops[1].colour: unknown key"), std::string::npos) << e;
  EXPECT_EQ(e.find("did you mean"), std::string::npos) << "no close key, no guess: " << e;

  e = parse_error(with_drop(R"("forces": [{"acceleration": [1, 0, 0], "stop": 1}])"));
  EXPECT_NE(e.find("forces[0].stop: unknown key (expected one of: acceleration, start, end)"),
            std::string::npos)
      << e;
}

TEST(SceneReaderErrors, WrongType) {
  std::string e = parse_error(with_drop(R"("simulation": {"particle_spacing": "abc"})"));
  EXPECT_EQ(e,
            R"(scenes/x.json: simulation.particle_spacing: expected a number, got string "abc")");

  e = parse_error(with_drop(R"("simulation": {"time_step": "fast"})"));
  EXPECT_EQ(
      e, R"(scenes/x.json: simulation.time_step: expected a number or "auto", got string "fast")");

  e = parse_error(with_drop(R"("output": {"vtk": 1})"));
  EXPECT_EQ(e, "scenes/x.json: output.vtk: expected true or false, got number 1");

  e = parse_error(with_drop(R"("name": ["a"])"));
  EXPECT_EQ(e, "scenes/x.json: name: expected a string, got array of 1 element(s)");

  e = parse_error(with_drop(R"("fluid": 5)"));
  EXPECT_EQ(e, "scenes/x.json: fluid: expected an object, got number 5");

  e = parse_error(R"({"drops": {"radius": 1e-3}})");
  EXPECT_EQ(e, "scenes/x.json: drops: expected an array, got object");
}

TEST(SceneReaderErrors, Vectors) {
  std::string e = parse_error(with_drop(R"("simulation": {"gravity": [0, -9.81]})"));
  EXPECT_EQ(e,
            "scenes/x.json: simulation.gravity: expected an array of 3 numbers, got array of 2 "
            "element(s)");
  e = parse_error(R"({"drops": [{"center": [0, "up", 0]}]})");
  EXPECT_EQ(e, R"(scenes/x.json: drops[0].center[1]: expected a number, got string "up")");
}

TEST(SceneReaderErrors, BadEnumStrings) {
  std::string e = parse_error(with_drop(R"("solids": [{"shape": "sphere"}])"));
  EXPECT_EQ(
      e,
      R"(scenes/x.json: solids[0].shape: expected one of "plane", "box", "mesh", got string "sphere")");
  e = parse_error(one_solid(R"("wetting": {"model": "young"})"));
  EXPECT_EQ(
      e,
      R"(scenes/x.json: solids[0].wetting.model: expected one of "abe", "akinci", "none", got string "young")");
}

TEST(SceneReaderErrors, NumbersMustBeFiniteFloatsAndIntegersWhole) {
  // Too small for a float: it would read as 0, which keys such as viscosity take silently.
  EXPECT_EQ(parse_error(with_drop(R"("fluid": {"viscosity": 1e-45})")),
            "scenes/x.json: fluid.viscosity: expected 0 or a number within 32-bit float range "
            "(magnitude about 1.2e-38 or more), got number 1e-45");
  EXPECT_EQ(
      parse(with_drop(R"("fluid": {"viscosity": 0}, "simulation": {"gravity": [0, -0.0, 1e-30]})"))
          .fluid.viscosity,
      0.0f);  // 0 itself, -0 and small normal floats are fine
  std::string e = parse_error(with_drop(R"("simulation": {"duration": 1e300})"));
  EXPECT_NE(e.find("simulation.duration: expected a finite number within 32-bit float range"),
            std::string::npos)
      << e;
  e = parse_error(R"({"drops": [{"particles": 150.5}]})");
  EXPECT_EQ(e,
            "scenes/x.json: drops[0].particles: expected a whole number from 0 to 2147483647, "
            "got number 150.5");
  e = parse_error(R"({"drops": [{"particles": 1e12}]})");
  EXPECT_NE(e.find("drops[0].particles: expected a whole number"), std::string::npos) << e;
}

TEST(SceneReaderErrors, DropsAreRequired) {
  EXPECT_EQ(parse_error("{}"), "scenes/x.json: drops: at least one drop is required");
  EXPECT_EQ(parse_error(R"({"drops": []})"), "scenes/x.json: drops: at least one drop is required");
}

TEST(SceneReaderErrors, DropByRadiusOrParticlesNotBoth) {
  EXPECT_EQ(parse_error(R"({"drops": [{"radius": 1e-3, "particles": 150}]})"),
            "scenes/x.json: drops[0]: give radius or particles, not both");
}

TEST(SceneReaderErrors, BadDropIsNamedBeforeAnAngleNeedsItsResolution) {
  // An angle in degrees maps to constants at the drop's resolution R/s; a bad radius must be
  // reported as such, not as an angle outside the range calibrated at R/s 0.
  const std::string solid =
      R"("solids": [{"shape": "box", "min": [-1e-2, -1e-3, -1e-2], "max": [1e-2, 0, 1e-2],)"
      R"( "wetting": {"material": "ptfe"}}])";
  EXPECT_EQ(parse_error("{" + solid + R"(, "drops": [{"radius": -1e-3}]})"),
            "scenes/x.json: drops[0].radius: must be > 0 m (or give particles), got -0.001");
  const std::string e = parse_error("{" + solid + R"(, "drops": [{"radius": 1e-6}]})");
  EXPECT_NE(e.find("drops[0].radius: 1e-06 m is smaller than particle_spacing"), std::string::npos)
      << e;
}

TEST(SceneReaderErrors, RangeErrorsGiveTheValueGiven) {
  EXPECT_EQ(parse_error(
                with_drop(R"("solids": [{"shape": "box", "min": [0, 0, 0], "max": [-1, 1, 1]}])")),
            "scenes/x.json: solids[0].max: must be >= min on every axis, got min [0, 0, 0], "
            "max [-1, 1, 1]");
  EXPECT_EQ(parse_error(
                with_drop(R"("forces": [{"acceleration": [1, 0, 0], "start": 0.5, "end": 0.2}])")),
            "scenes/x.json: forces[0].end: must be >= start (0.5 s), got 0.2");
  const std::string threads =
      "simulation.threads: expected a whole number from 0 (all hardware threads) to 1024, got ";
  EXPECT_EQ(parse_error(with_drop(R"("simulation": {"threads": -1})")),
            "scenes/x.json: " + threads + "number -1");
  EXPECT_EQ(parse_error(with_drop(R"("simulation": {"threads": 2000})")),
            "scenes/x.json: " + threads + "number 2000");
  const std::string e = parse_error(one_solid(
      R"("wetting": {"contact_angle_deg": 90, "advancing_deg": 190, "receding_deg": 20})"));
  EXPECT_NE(e.find("advancing_deg: expected an angle from 0 to 180 degrees, got number 190"),
            std::string::npos)
      << e;
}

TEST(SceneReaderErrors, ShapeGeometryKeys) {
  std::string e = parse_error(with_drop(R"("solids": [{"shape": "box", "max": [1, 0, 1]}])"));
  EXPECT_EQ(e, R"(scenes/x.json: solids[0].min: required for shape "box")");
  e = parse_error(with_drop(R"("solids": [{"shape": "mesh"}])"));
  EXPECT_EQ(e, R"(scenes/x.json: solids[0].file: required for shape "mesh")");
  e = parse_error(with_drop(R"("solids": [{"shape": "plane", "min": [0, 0, 0]}])"));
  EXPECT_EQ(
      e,
      R"(scenes/x.json: solids[0].min: not used by shape "plane" (its geometry keys: point, normal, half_size))");
}

TEST(SceneReaderErrors, AdvancingAndRecedingAngles) {
  std::string e = parse_error(one_solid(R"("wetting": {"advancing_deg": 100})"));
  EXPECT_EQ(e,
            "scenes/x.json: solids[0].wetting.advancing_deg: advancing_deg and receding_deg "
            "must be given together");
  e = parse_error(one_solid(R"("wetting": {"advancing_deg": 70, "receding_deg": 80})"));
  EXPECT_NE(e.find("solids[0].wetting.advancing_deg: must be >= receding_deg"), std::string::npos)
      << e;
  e = parse_error(
      one_solid(R"("wetting": {"advancing_deg": 100, "receding_deg": 80, "hysteresis_deg": 5})"));
  EXPECT_NE(e.find("solids[0].wetting.hysteresis_deg: give hysteresis_deg or "
                   "advancing_deg/receding_deg, not both"),
            std::string::npos)
      << e;
  e = parse_error(one_solid(R"("wetting": {"advancing_deg": 190, "receding_deg": 80})"));
  EXPECT_NE(e.find("solids[0].wetting.advancing_deg: expected an angle from 0 to 180 degrees"),
            std::string::npos)
      << e;
}

// The config keeps -1 for "not given": a negative angle must be refused, not read as absent.
TEST(SceneReaderErrors, NegativeAnglesAreRefusedNotDropped) {
  std::string e = parse_error(one_solid(R"("wetting": {"contact_angle_deg": -90})"));
  EXPECT_EQ(e,
            "scenes/x.json: solids[0].wetting.contact_angle_deg: expected an angle from 0 to 180 "
            "degrees, got number -90");
  e = parse_error(one_solid(R"("wetting": {"contact_angle_deg": 90, "hysteresis_deg": -10})"));
  EXPECT_NE(e.find("solids[0].wetting.hysteresis_deg: expected an angle from 0 to 90 degrees, "
                   "got number -10"),
            std::string::npos)
      << e;
  // more hysteresis than 90 deg is refused by the reader, named as the user wrote it
  e = parse_error(one_solid(R"("wetting": {"contact_angle_deg": 90, "hysteresis_deg": 120})"));
  EXPECT_NE(e.find("hysteresis_deg: expected an angle from 0 to 90 degrees, got number 120"),
            std::string::npos)
      << e;
  e = parse_error(one_solid(R"("wetting": {"advancing_deg": 170, "receding_deg": 20})"));
  EXPECT_NE(e.find("solids[0].wetting.advancing_deg: at most 90 degrees above receding_deg (the "
                   "hysteresis asked), got number 170 against number 20"),
            std::string::npos)
      << e;
  e = parse_error(one_solid(R"("wetting": {"contact_angle_deg": 181})"));
  EXPECT_NE(e.find("solids[0].wetting.contact_angle_deg: expected an angle"), std::string::npos)
      << e;
  e = parse_error(R"({"drops": [{"radius": 1e-3, "cap_angle_deg": -5}]})");
  EXPECT_EQ(e,
            "scenes/x.json: drops[0].cap_angle_deg: expected an angle from 10 to 170 degrees, "
            "got number -5");
}

// The nearest boundary particle is looked for within 2 spacings: a wider band would be capped
// silently at 1.5 spacings from a particle's surface.
TEST(SceneReaderErrors, BandWiderThanTheSearchIsRefused) {
  const std::string e = parse_error(
      R"({"simulation": {"particle_spacing": 2e-4}, "drops": [{"radius": 1e-3}],
          "solids": [{"shape": "box", "min": [-0.004, -0.0006, -0.004], "max": [0.004, 0, 0.004],
                      "wetting": {"band": 4e-4}}]})");
  EXPECT_NE(e.find("solids[0].wetting.band: at most 1.5 particle spacings (0.0003 m)"),
            std::string::npos)
      << e;
  // 1.5 spacings itself, as written in decimal, is accepted.
  EXPECT_EQ(parse(R"({"simulation": {"particle_spacing": 2e-4}, "drops": [{"radius": 1e-3}],
          "solids": [{"shape": "box", "min": [-0.004, -0.0006, -0.004], "max": [0.004, 0, 0.004],
                      "wetting": {"band": 3e-4}}]})")
                .solids[0]
                .wetting.band,
            3e-4f);
}

TEST(SceneReaderErrors, SpacingBelowTheKernelsFloatRangeIsRefused) {
  const std::string e =
      parse_error(R"({"simulation": {"particle_spacing": 1e-8}, "drops": [{"radius": 1e-6}]})");
  EXPECT_NE(e.find("simulation.particle_spacing: at least 1e-7 m"), std::string::npos) << e;
}

TEST(SceneReaderErrors, DuplicateKeysNameTheirPath) {
  EXPECT_EQ(parse_error(R"({"drops": [{"radius": 1e-3, "radius": 2e-3}]})"),
            "scenes/x.json: drops[0].radius: duplicate key");
  // The element index must survive nested arrays and objects before the duplicate.
  EXPECT_EQ(parse_error(R"({"drops": [{"center": [0, 1, 0]},
                                      {"velocity": [0, 0, 0], "radius": 1, "radius": 2}]})"),
            "scenes/x.json: drops[1].radius: duplicate key");
  EXPECT_EQ(parse_error(R"({"drops": [{}], "drops": [{}]})"),
            "scenes/x.json: drops: duplicate key");
}

TEST(SceneReaderErrors, InvalidJsonAndTopLevel) {
  std::string e = parse_error("{\n  \"drops\": [{}],\n  \"name\" \"x\"\n}");
  EXPECT_EQ(e.rfind("scenes/x.json: invalid JSON at line 3, column ", 0), 0u) << e;
  e = parse_error("[1, 2]");
  EXPECT_EQ(e, "scenes/x.json: expected a JSON object at the top level, got array of 2 element(s)");
}

TEST(SceneReaderErrors, ValidationMessageIsPrefixedWithTheOrigin) {
  // shizuku::validate() checks physical sanity; its message is reported after the origin.
  const std::string e = parse_error(with_drop(R"("simulation": {"particle_spacing": -1})"));
  EXPECT_EQ(e.rfind("scenes/x.json: ", 0), 0u) << e;
  EXPECT_NE(e.find("simulation.particle_spacing"), std::string::npos) << e;
}

TEST(SceneReaderErrors, MissingSceneFile) {
  const std::string e = error_of([] { load_scene(kData + "/no_such_scene.json"); });
  EXPECT_EQ(e, kData + "/no_such_scene.json: cannot open scene file: No such file or directory");
}

// --- --set overrides ---------------------------------------------------------------------------

TEST(SceneReaderOverride, ParseOverride) {
  const Override o = parse_override("drops.0.center=[0,0.001,0]");
  EXPECT_EQ(o.path, "drops.0.center");
  EXPECT_EQ(o.value, "[0,0.001,0]");
  EXPECT_EQ(parse_override("name=a=b").value, "a=b");  // only the first '=' splits
  EXPECT_EQ(parse_override("name=").value, "");

  EXPECT_EQ(error_of([] { parse_override("simulation.duration"); }),
            "--set simulation.duration: expected key.path=value");
  EXPECT_EQ(error_of([] { parse_override("=2"); }), "--set =2: expected key.path=value");
  EXPECT_EQ(error_of([] { parse_override("solids..k_ca=2"); }),
            R"(--set solids..k_ca=2: empty key in "solids..k_ca" (expected key.path=value))");
  // The bracket form the error messages print is answered with the dotted form to type.
  EXPECT_EQ(error_of([] { parse_override("solids[0].wetting.k_ca=0.1"); }),
            "--set solids[0].wetting.k_ca=0.1: an element index is a path segment: write "
            "solids.0.wetting.k_ca=0.1");
}

TEST(SceneReaderOverride, SetsObjectKeysAndArrayElements) {
  const std::string scene = one_solid(R"("wetting": {"k_ca": 0})");
  const SceneConfig s = parse(
      scene, {parse_override("simulation.duration=0.2"), parse_override("solids.0.wetting.k_ca=2"),
              parse_override("drops.0.center=[0,0.001,0]"), parse_override("output.every=0.5"),
              parse_override("output.every=0.25")});  // last one wins
  EXPECT_FLOAT_EQ(s.simulation.duration, 0.2f);
  EXPECT_FLOAT_EQ(s.solids[0].wetting.k_ca, 2.0f);
  EXPECT_FLOAT_EQ(s.drops[0].center.y, 0.001f);
  EXPECT_FLOAT_EQ(s.output.every, 0.25f);  // "output" was absent: created by the override
}

TEST(SceneReaderOverride, ValueIsJsonWhereItParsesElseString) {
  // Not JSON -> a string: enum names and names need no quotes.
  SceneConfig s = parse(one_solid(""), {parse_override("solids.0.wetting.model=none"),
                                        parse_override("name=my-run")});
  EXPECT_EQ(s.solids[0].wetting.model, WettingModel::kNone);
  EXPECT_EQ(s.name, "my-run");
  // JSON: 123 is a number, so a string key rejects it; quoted, it is a string.
  EXPECT_EQ(parse_error(one_solid(""), {"name=123"}),
            "scenes/x.json: name (from --set name=123): expected a string, got number 123");
  s = parse(one_solid(""), {parse_override("name=\"123\"")});
  EXPECT_EQ(s.name, "123");
  // JSON true is a boolean; a number where a boolean is expected names the override.
  s = parse(one_solid(""), {parse_override("output.vtk=true")});
  EXPECT_TRUE(s.output.vtk);
  EXPECT_EQ(parse_error(one_solid(""), {"simulation.duration=abc"}),
            "scenes/x.json: simulation.duration (from --set simulation.duration=abc): expected a "
            "number, got string \"abc\"");
  // An error inside an overridden object names the override too.
  EXPECT_EQ(parse_error(one_solid(""), {R"(drops.0={"center":[0,"x",0]})"}),
            "scenes/x.json: drops[0].center[1] (from --set drops.0={\"center\":[0,\"x\",0]}): "
            "expected a number, got string \"x\"");
}

TEST(SceneReaderOverride, UnknownKeyCreatedBySetIsReported) {
  const std::string e = parse_error(one_solid(""), {"solids.0.wetting.k_cax=2"});
  EXPECT_NE(e.find("scenes/x.json: solids[0].wetting.k_cax (from --set solids.0.wetting.k_cax=2): "
                   "unknown key (expected one of: model,"),
            std::string::npos)
      << e;
}

TEST(SceneReaderOverride, BadPaths) {
  const std::string scene = one_solid("");
  EXPECT_EQ(parse_error(scene, {"solids.5.wetting.k_ca=2"}),
            "--set solids.5.wetting.k_ca=2: solids has 1 element(s)");
  // Appending (index == size) is not allowed either.
  EXPECT_EQ(parse_error(scene, {"drops.1.radius=1e-3"}),
            "--set drops.1.radius=1e-3: drops has 1 element(s)");
  EXPECT_EQ(
      parse_error(scene, {"solids.first.name=a"}),
      R"(--set solids.first.name=a: solids is an array: expected an element index, got "first")");
  EXPECT_EQ(parse_error(scene, {"forces.0.start=1"}),
            "--set forces.0.start=1: forces does not exist, so it has no element 0 (to add "
            "elements, set the whole array: forces=[...])");
  EXPECT_EQ(
      parse_error(scene, {"solids.0.min.x=1"}),
      R"(--set solids.0.min.x=1: solids[0].min is an array: expected an element index, got "x")");
  // A missing key followed by a key is created as an object; the converter then rejects the
  // object where a string belongs, and still names the override that made it.
  EXPECT_EQ(parse_error(scene, {"name.first=a"}),
            "scenes/x.json: name (from --set name.first=a): expected a string, got object");
}

TEST(SceneReaderOverride, LateChecksAndDuplicateKeysNameTheOverride) {
  // A value refused by the checks after conversion names the --set that wrote it.
  std::string e = parse_error(R"({"drops": [{"radius": 1e-3}]})", {"simulation.duration=-1"});
  EXPECT_EQ(e,
            "scenes/x.json: simulation.duration (from --set simulation.duration=-1): must be >= 0 "
            "s, got -1");
  // An angle a material brought, refused, names the --set that set the material.
  e = parse_error(R"({"drops": [{"particles": 500}], "solids": [{"shape": "box",
                      "min": [-0.004, -0.0006, -0.004], "max": [0.004, 0, 0.004]}]})",
                  {"solids.0.wetting.material=ptfe"});
  EXPECT_NE(e.find("solids[0].wetting.contact_angle_deg (from --set "
                   "solids.0.wetting.material=ptfe): 110 deg is outside"),
            std::string::npos)
      << e;
  // A key repeated in an object given whole is refused, as in a file.
  e = parse_error(R"({"drops": [{"radius": 1e-3}]})", {R"(drops.0={"radius":1e-3,"radius":2e-3})"});
  EXPECT_EQ(e, R"(--set drops.0={"radius":1e-3,"radius":2e-3}: radius: duplicate key)");
}

TEST(SceneReaderOverride, PathThroughAScalar) {
  const std::string e =
      parse_error(with_drop(R"("simulation": {"duration": 1})"), {"simulation.duration.max=2"});
  EXPECT_EQ(
      e,
      R"(--set simulation.duration.max=2: simulation.duration is number 1, so it has no key or index "max")");
}

TEST(SceneReaderOverride, SetOnArrayIndexReplacesTheElement) {
  const SceneConfig s = parse(
      R"({"drops": [{"radius": 1e-3}, {"radius": 2e-3}]})",
      {parse_override("drops.1={\"particles\": 150}"), parse_override("drops.0.radius=5e-4")});
  ASSERT_EQ(s.drops.size(), 2u);
  EXPECT_FLOAT_EQ(s.drops[0].radius, 5e-4f);
  EXPECT_EQ(s.drops[1].particles, 150);
}

// --- meshes ------------------------------------------------------------------------------------

TEST(SceneReaderObj, CubeGivesTwelveTriangles) {
  const std::vector<Triangle> triangles = load_obj_triangles(kData + "/cube.obj");
  ASSERT_EQ(triangles.size(), 12u);
  // Positions survive: the faces cover the cube's 6 * (2 mm)^2 surface.
  double area = 0;
  for (const Triangle& t : triangles) area += 0.5 * length(cross(t.b - t.a, t.c - t.a));
  EXPECT_NEAR(area, 2.4e-5, 1e-9);
  // Triangulation keeps the winding, which gives the solid's outward normals.
  const Vec3 centre{0, 0.001f, 0};
  for (const Triangle& t : triangles) {
    EXPECT_GT(dot(cross(t.b - t.a, t.c - t.a), (t.a + t.b + t.c) / 3.0f - centre), 0.0f);
  }
}

TEST(SceneReaderObj, MeshSceneLoadsRelativeToTheSceneFile) {
  const SceneConfig s = load_scene(kData + "/mesh_scene.json");
  ASSERT_EQ(s.solids.size(), 1u);
  EXPECT_EQ(s.solids[0].shape, SolidShape::kMesh);
  EXPECT_EQ(s.solids[0].file, "cube.obj");
  EXPECT_EQ(s.solids[0].triangles.size(), 12u);
}

TEST(SceneReaderObj, MissingMeshNamesTheFileAndTheKey) {
  const std::string e =
      parse_error(with_drop(R"("solids": [{"shape": "mesh", "file": "meshes/missing.obj"}])"));
  EXPECT_EQ(e, "scenes/x.json: solids[0].file: cannot load mesh: " + kData +
                   "/meshes/missing.obj: cannot open: No such file or directory");
}

TEST(SceneReaderObj, EmptyAndBrokenMeshes) {
  const TempFile empty("empty.obj", "# nothing here\nv 0 0 0\n");
  std::string e = error_of([&] { load_obj_triangles(empty.path()); });
  EXPECT_EQ(e, empty.path() + ": no triangles (the mesh has no faces)");

  const TempFile bad_index("bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  e = error_of([&] { load_obj_triangles(bad_index.path()); });
  EXPECT_EQ(e, bad_index.path() + ": a face refers to vertex 9 but the file has 3");

  // Through a scene, the same error is reported under the solid's key.
  e = parse_error(with_drop(R"("solids": [{"shape": "mesh", "file": ")" + empty.path() + "\"}]"));
  EXPECT_NE(
      e.find("scenes/x.json: solids[0].file: cannot load mesh: " + empty.path() + ": no triangles"),
      std::string::npos)
      << e;
}

TEST(SceneReader, EveryBundledSceneLoadsAndBuildsItsWorld) {
  // The scenes users start from (README, "Scenes"): each parses, resolves its wetting (degrees
  // included) and builds a world that `shizuku run` accepts, so none is left broken by a change
  // of keys or tables.
  int scenes = 0;
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(SHIZUKU_SOURCE_DIR) + "/scenes")) {
    if (e.path().extension() != ".json") continue;
    ++scenes;
    SCOPED_TRACE(e.path().string());
    const SceneConfig sc = load_scene(e.path().string());
    World w(sc);
    EXPECT_GT(w.boundary().size(), 0u);
    w.refresh();  // what `shizuku run` checks before its first step: no drop inside a solid
    const HealthReport health = check_health(w);
    EXPECT_TRUE(health.ok()) << health.message();
    for (const SolidConfig& solid : w.scene().solids)
      EXPECT_GE(solid.wetting.k_ca, 0.0f) << "k_ca negative or NaN";
    if (sc.name == "flat-push") {  // 20 deg of hysteresis at 90 deg: the incline sweep's k_ca
      EXPECT_NEAR(w.scene().solids[0].wetting.k_ca, 0.25f, 0.01f);
    }
  }
  EXPECT_GE(scenes, 10) << "the README lists ten scenes";
}

}  // namespace
}  // namespace shizuku::io
