// The `shizuku` program on bad input: exit status 2, a one-line message that names the file
// and the key (or value), and no summary.json left behind. And one good run end to end.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>

#include "shell.hpp"

namespace {

namespace fs = std::filesystem;

using shizuku::testing::Result;

Result run_shizuku(const std::string& args) {
  return shizuku::testing::shell(shizuku::testing::quoted(SHIZUKU_BINARY) + " " + args);
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("shizuku_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write_scene(const std::string& text, const std::string& name = "scene.json") {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  // Runs a bad scene and checks the contract: exit 2, message names `needle`, no summary.
  void expect_bad(const std::string& scene_text, const std::string& needle,
                  const std::string& extra = "") {
    const std::string scene = write_scene(scene_text);
    const fs::path out = dir_ / "out";
    const Result r = run_shizuku("run " + scene + " --out " + out.string() + " --quiet " + extra);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(needle), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("scene.json"), std::string::npos) << "names the file: " << r.output;
    EXPECT_FALSE(fs::exists(out / "summary.json"));
    // One line of message.
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
  fs::path dir_;
};

const char* kPlate = R"("solids": [ { "shape": "box", "min": [-0.002, -0.0004, -0.002],
                                       "max": [0.002, 0, 0.002] } ])";

TEST_F(Cli, UnknownKeyIsNamed) {
  expect_bad(std::string("{ \"simulation\": { \"particle_spacin\": 2e-4 }, ") + kPlate +
                 ", \"drops\": [ { \"particles\": 50, \"center\": [0, 0.001, 0] } ] }",
             "simulation.particle_spacin");
}

TEST_F(Cli, WrongTypeIsNamed) {
  expect_bad(std::string("{ \"simulation\": { \"duration\": \"long\" }, ") + kPlate +
                 ", \"drops\": [ { \"particles\": 50, \"center\": [0, 0.001, 0] } ] }",
             "simulation.duration");
}

TEST_F(Cli, NegativeSpacingIsNamed) {
  expect_bad(std::string("{ \"simulation\": { \"particle_spacing\": -1e-4 }, ") + kPlate +
                 ", \"drops\": [ { \"particles\": 50, \"center\": [0, 0.001, 0] } ] }",
             "particle_spacing");
}

TEST_F(Cli, DropInsideASolidIsNamed) {
  expect_bad(std::string("{ ") + kPlate +
                 ", \"drops\": [ { \"particles\": 50, \"center\": [0, -0.0002, 0] } ] }",
             "drops[0]");
}

TEST_F(Cli, MissingMeshFileIsNamed) {
  expect_bad(R"({ "solids": [ { "shape": "mesh", "file": "no_such_mesh.obj" } ],
                  "drops": [ { "particles": 50, "center": [0, 0.001, 0] } ] })",
             "no_such_mesh.obj");
}

TEST_F(Cli, BadOverrideIsNamedAndLeavesNoSummary) {
  const std::string scene = write_scene(std::string("{ ") + kPlate +
                                        ", \"drops\": [ { \"particles\": 50, \"center\": [0, "
                                        "0.001, 0] } ] }");
  const fs::path out = dir_ / "out";
  const Result r =
      run_shizuku("run " + scene + " --out " + out.string() + " --set solids.3.wetting.k_ca=2");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("solids.3"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}

TEST_F(Cli, MissingSceneFileIsNamed) {
  const Result r =
      run_shizuku("run " + (dir_ / "absent.json").string() + " --out " + (dir_ / "out").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("absent.json"), std::string::npos) << r.output;
}

TEST_F(Cli, UsageErrorExitsTwo) {
  EXPECT_EQ(run_shizuku("run").status, 2);
  EXPECT_EQ(run_shizuku("frobnicate").status, 2);
  // Checked before anything starts: --frames 0 had opened the interactive viewer (status 1
  // without a display), a negative --sim-per-frame ran.
  // A word where a number goes says so, not that it is out of range.
  const std::pair<const char*, const char*> ranged[] = {
      {"view scenes/push_left.json --frames 0",
       "--frames: must be an integer from 1 to 100000000, got 0"},
      {"view scenes/push_left.json --frames 1 --sim-per-frame -1",
       "--sim-per-frame: must be a number from 0 to 1, got -1"},
      {"view scenes/push_left.json --frames 1 --sim-per-frame fast",
       "--sim-per-frame: must be a number from 0 to 1, got fast"},
      {"bench --threads 2000", "--threads: must be an integer from 0 to 1024, got 2000"},
      {"bench --threads 1,two", "--threads: must be an integer from 0 to 1024, got two"},
      {"run scenes/rest.json --out x --threads abc",
       "--threads: must be an integer from 0 to 1024, got abc"},
      {"run scenes/rest.json --out x --threads 1.5",
       "--threads: must be an integer from 0 to 1024, got 1.5"},
      {"bench --particles 500,many", "--particles: expected a number, got 500,many"},
      {"bench --seconds soon", "--seconds: expected a number, got soon"}};
  for (const auto& [args, message] : ranged) {
    const Result r = run_shizuku(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
  }
  // A bench too large for memory is refused before it allocates (it threw bad_alloc).
  const Result big = run_shizuku("bench --particles 2000000000");
  EXPECT_EQ(big.status, 2) << big.output;
  EXPECT_NE(big.output.find("more than 32-bit indices can address; ask for fewer particles"),
            std::string::npos)
      << big.output;
}

TEST_F(Cli, BadCalibrationValuesAreNamed) {
  // (arguments, what the message must say); each exits 2
  const std::pair<const char*, const char*> cases[] = {
      {"calibrate --k-ca 0.2,-1", "--k-ca: must be from 0 to 10 gamma s, got -1"},
      {"calibrate --k-ca 0.2 --young-laplace", "--young-laplace: only for the angle tables"},
      {"calibrate --resolutions 1", "--resolutions: R/s must be from 2 to 40, got 1"},
      {"calibrate --betas 0.5,-0.2", "--betas: beta must be from 0 to 5, got -0.2"},
      {"calibrate --betas 0.5,0.9 --duration 0", "--duration: must be > 0 s, got 0"},
      {"calibrate --betas 0.5,0.9 --k-ift 0,1",
       "--k-ift: only for the k_ift table, not with --betas"},
      {"calibrate --k-ca 0.2 --liquid water",
       "--liquid: expected cohesive, relaxing or long_range, got 'water'"},
      {"calibrate --relaxing-colours 0.5,0.9 --liquid relaxing",
       "--liquid: only with --k-ca or --betas"},
      {"calibrate --betas 0.5,0.9 --liquid cohesive",
       "--liquid: with --betas, expected relaxing or long_range, got 'cohesive'"},
      {"calibrate --betas 0.5,11 --liquid long_range",
       "--betas: beta must be from 0 to 10, got 11"},
      // its older name still works
      {"calibrate --relaxing-betas 0.5,11 --liquid long_range",
       "--betas: beta must be from 0 to 10, got 11"},
      {"calibrate --resolutions 3.3 --angle 100", "--angle: only with --k-ca"},
      {"calibrate --k-ca 0.2 --angle 180", "--angle: must be between 0 and 180 deg, got 180"},
      {"calibrate --k-ca 0.2 --angle 150",
       "--angle: the incline experiment: wetting.contact_angle_deg: 150 deg is outside the "
       "calibrated range"},
      {"calibrate --k-ca 0.2 --resolutions 3.3,4.924",
       "--resolutions / --spacing: --k-ca takes one R/s, got 2"},
      {"calibrate --k-ca 0.2 --resolutions 50", "--resolutions: R/s must be from 2 to 40, got 50"},
      {"calibrate --resolutions 3.3 --placements 0", "--placements: must be from 1 to 64, got 0"},
      {"calibrate --betas 0.5,0.9 --placements 0", "--placements: must be from 1 to 64, got 0"},
      {"calibrate --k-ca 0.2 --placements 65", "--placements: must be from 1 to 64, got 65"},
      {"calibrate --relaxing-colours 0.5,3.5",
       "--relaxing-colours: colour must be from 0 to 3, got 3.5"},
      {"calibrate --relaxing-colours 1", "--relaxing-colours: give at least two values"},
      {"calibrate --relaxing-colours 0.5,1 --beta 0.5",
       "--beta: only for the k_ift table, not with --relaxing-colours"},
      {"calibrate --relaxing-colours 0.5,1 --betas 0.5,0.9",
       "--k-ca, --betas and --relaxing-colours: give one calibration at a time"},
      // Refused before any run (they aborted inside the parallel runs), and an --out that
      // cannot be written before hours of runs.
      {"calibrate --resolutions 3.3 --k-ift nan,0.5", "--k-ift: expected finite values"},
      {"calibrate --resolutions 3.3 --beta -5", "--beta: expected a finite value >= 0, got -5"},
      {"calibrate --resolutions 3.3 --c -3", "--c: expected a finite value >= 0"},
      {"calibrate --resolutions 3.3 --k-ift 0.5,0.5", "0.5 is given twice"},
      {"calibrate --resolutions 3.3 --check 0", "--check: expected angles between 0 and 180"},
      {"calibrate --resolutions 3.3 --out /no/such/dir/t.csv",
       "--out /no/such/dir/t.csv: its directory does not exist"},
      {"calibrate --resolutions 3.3 --threads 5000",
       "--threads: must be an integer from 0 to 1024, got 5000"},
  };
  for (const auto& [args, message] : cases) {
    const Result r = run_shizuku(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
  }
}

TEST_F(Cli, GoodRunWritesTheResultFiles) {
  const std::string scene = write_scene(
      std::string("{ \"simulation\": { \"duration\": 0.004 }, \"output\": { \"every\": 0.002, "
                  "\"vtk\": true }, ") +
      kPlate + ", \"drops\": [ { \"particles\": 60, \"center\": [0, 0.0007, 0] } ] }");
  const fs::path out = dir_ / "out";
  // A stale summary, frames and plots from an earlier run must not survive; the user's own
  // files beside them must.
  fs::create_directories(out / "frames");
  fs::create_directories(out / "plots");
  std::ofstream(out / "summary.json") << "{\"stale\": true}";
  for (const char* stale : {"frames/fluid_000009.vtu", "frames/fluid_000009.pov",
                            "frames/fluid_0000012.ply", "plots/angles.png", "plots/shape.png"})
    std::ofstream(out / stale) << "stale";
  for (const char* own : {"frames/my_render.png", "frames/fluid_notes.txt", "plots/mine.png"})
    std::ofstream(out / own) << "the user's";
  const Result r = run_shizuku("run " + scene + " --out " + out.string() +
                               " --quiet --set simulation.duration=0.006");
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(out / "summary.json");
  const auto s = nlohmann::json::parse(in);
  for (const char* key :
       {"particles", "boundary_particles", "steps", "sim_time", "wall_seconds", "liquid",
        "particle_steps_per_second", "max_density_error", "ift_particles"})
    EXPECT_TRUE(s.contains(key)) << key;
  for (const char* key :
       {"height", "footprint_radius", "volume", "contact_angle", "young_laplace_angle",
        "young_laplace_height", "young_laplace_footprint_radius", "young_laplace_mismatch",
        "advancing_angle", "receding_angle", "centroid", "centroid_velocity", "internal_speed",
        "internal_motion"})
    EXPECT_TRUE(s["drop"].contains(key)) << key;
  // A drop off the shape of its fitted angle is named in summary.json and on the terminal, or
  // in neither. (Here: a ball 6 ms after it was put down, still spreading.)
  const bool off_shape = s["drop"]["young_laplace_mismatch"].is_string();
  EXPECT_EQ(off_shape, r.output.find("shizuku: note: the drop is ") != std::string::npos)
      << r.output;
  // So is one that moves inside: this one, still settling (0.067 m/s, 17 % of its capillary
  // speed, 2026-12-25).
  const bool stirred = s["drop"]["internal_motion"].is_string();
  EXPECT_TRUE(stirred) << s["drop"].dump();
  EXPECT_EQ(stirred,
            r.output.find("shizuku: note: the drop's particles move at") != std::string::npos)
      << r.output;
  if (stirred) {
    EXPECT_NE(r.output.find(s["drop"]["internal_motion"].get<std::string>()), std::string::npos);
  }
  EXPECT_EQ(s["particles"], 60);
  EXPECT_TRUE(s["notes"].empty()) << "the default liquid and plate have nothing to note";
  EXPECT_NEAR(s["sim_time"].get<double>(), 0.006, 1e-6);  // --set took effect
  EXPECT_FALSE(s.contains("stale"));
  const auto& k = s["constants"];
  EXPECT_NEAR(k["cohesion_radius"].get<double>(), 2 * k["spacing"].get<double>(), 1e-9)
      << "the cohesion reaches the kernel's h by default";
  // metrics.csv: header + frames at 0, 0.002, 0.004, 0.006.
  std::ifstream csv(out / "metrics.csv");
  std::string line;
  int lines = 0;
  while (std::getline(csv, line)) ++lines;
  EXPECT_EQ(lines, 5);
  EXPECT_TRUE(fs::exists(out / "frames" / "fluid.pvd"));
  EXPECT_TRUE(fs::exists(out / "frames" / "fluid_000003.vtu"));
  EXPECT_FALSE(fs::exists(out / "frames" / "fluid_000004.vtu"));
  for (const char* stale : {"frames/fluid_000009.vtu", "frames/fluid_000009.pov",
                            "frames/fluid_0000012.ply", "plots/angles.png", "plots/shape.png"})
    EXPECT_FALSE(fs::exists(out / stale)) << stale;
  for (const char* own : {"frames/my_render.png", "frames/fluid_notes.txt", "plots/mine.png"})
    EXPECT_TRUE(fs::exists(out / own)) << own;
}

// --young-laplace: the table holds the Young–Laplace fit's angles and says so. On the
// 150-particle calibration drop that fit reads 2-3 deg above the cap fit (measured 87.4 vs
// 84.7 at k_ift 0.5 after 0.1 s): gravity flattens even a 0.65 mm drop.
TEST_F(Cli, CalibrateByTheYoungLaplaceFit) {
  auto table = [&](const std::string& flag, const std::string& name) {
    const fs::path csv = dir_ / name;
    const Result r = run_shizuku("calibrate --resolutions 3.3 --k-ift 0.25,0.5 --duration 0.1 " +
                                 flag + " --threads 2 --out " + csv.string());
    EXPECT_EQ(r.status, 0) << r.output;
    std::ifstream in(csv);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string yl = table("--young-laplace", "yl.csv"), cap = table("", "cap.csv");
  EXPECT_NE(yl.find("by the Young-Laplace fit"), std::string::npos) << yl;
  EXPECT_NE(cap.find("by the spherical-cap fit"), std::string::npos) << cap;
  // and the line the library reads (the cap fit's table has none: the default)
  EXPECT_NE(yl.find("\nfit=young-laplace\n"), std::string::npos) << yl;
  EXPECT_EQ(cap.find("fit="), std::string::npos) << cap;
  // The last row (k_ift 0.5): "3.3...,0.5...,ANGLE".
  auto last_angle = [](const std::string& t) {
    const std::string row = t.substr(t.rfind('\n', t.size() - 2) + 1);
    return std::stod(row.substr(row.rfind(',') + 1));
  };
  EXPECT_GT(last_angle(yl), last_angle(cap) + 0.5) << yl << cap;
  EXPECT_LT(last_angle(yl), last_angle(cap) + 10) << yl << cap;
}

// A calibration by the Young-Laplace fit says which of its drops have no single angle (on the
// progress line) and how many (after the table): drops caught 4 ms into their settling, still
// spreading, of which some are off the fitted drop's shape.
TEST_F(Cli, CalibrateNamesItsDropsOfNoSingleAngle) {
  const Result r = run_shizuku(
      "calibrate --betas 1,2 --resolutions 3.3 --duration 0.004 --young-laplace "
      "--threads 2");
  ASSERT_EQ(r.status, 0) << r.output;
  std::size_t marked = 0;
  for (std::size_t at = r.output.find("(no single angle)"); at != std::string::npos;
       at = r.output.find("(no single angle)", at + 1))
    ++marked;
  const std::size_t note = r.output.find("note: ");
  int counted = 0, drops = 0;
  ASSERT_NE(r.output.find("drops have no single angle"), std::string::npos) << r.output;
  const std::size_t line = r.output.find(" drops have no single angle");
  const std::size_t start = r.output.rfind("note: ", line) + 6;
  ASSERT_EQ(std::sscanf(r.output.c_str() + start, "%d of %d", &counted, &drops), 2) << r.output;
  EXPECT_NE(note, std::string::npos);
  EXPECT_EQ(drops, 4) << "two betas, two caps";
  EXPECT_GE(counted, 1);
  EXPECT_EQ(std::size_t(counted), marked) << r.output;
}

// --spacing S names the experiment's resolution by its particle spacing (the issue's
// `calibrate --spacing S`): R/s = 1 mm / S, so 0.3 mm is the 150-particle row, R/s 3.333.
TEST_F(Cli, CalibrateTakesSpacingsForResolutions) {
  const fs::path csv = dir_ / "spacing.csv";
  // k_ift far apart (61.6 and 108.9 deg): a 0.1 s run of about 150 particles scatters by
  // degrees, and the table refuses an angle that falls as k_ift grows (0.25 and 0.5 did so).
  const Result r = run_shizuku(
      "calibrate --spacing 3e-4 --k-ift 0,1 --duration 0.1 "
      "--threads 2 --out " +
      csv.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("spacing 0.0003 m is R/s 3.333 for the 1 mm drop"), std::string::npos)
      << r.output;
  std::ifstream in(csv);
  const std::string table{std::istreambuf_iterator<char>(in), {}};
  EXPECT_NE(table.find("\n3.333"), std::string::npos) << table;  // the R/s column

  const std::pair<const char*, const char*> bad[] = {
      {"calibrate --spacing 1e-2",
       "--spacing: the 1 mm drop's R/s = radius / S must be from 2 to 40 (S from 2.5e-05 to "
       "0.0005 m), got S = 0.01 m"},
      {"calibrate --spacing -2e-4", "--spacing: the 1 mm drop's R/s"},
      {"calibrate --k-ca 0.2 --spacing 2e-5", "--spacing: the 2 mm drop's R/s"},
      {"calibrate --k-ca 0.2 --spacing 4e-4,2e-4", "--k-ca takes one R/s, got 2"},
      {"calibrate --spacing 2e-4 --resolutions 5",
       "shizuku: --resolutions excludes --spacing (see shizuku calibrate --help)"},
      {"calibrate --spacing 2.5e-5 --duration 0", "--duration: must be > 0 s"},  // 40 accepted
  };
  for (const auto& [args, message] : bad) {
    const Result b = run_shizuku(args);
    EXPECT_EQ(b.status, 2) << args << "\n" << b.output;
    EXPECT_NE(b.output.find(message), std::string::npos) << args << "\n" << b.output;
  }
}

// The relaxing liquid's two tables continue each other, so the library takes them only by one
// fit: a table written by the other fit says which table to remeasure with it. (A few
// milliseconds per run: the table itself may not come out monotone, which is not the point.)
TEST_F(Cli, RelaxingTableByTheOtherFitSaysToRemeasureItsPartner) {
  const std::string csv = (dir_ / "relaxing.csv").string();
  const Result r = run_shizuku(
      "calibrate --betas 0.5,0.9 --resolutions 3.3 --duration 0.002 --threads 2 --out " + csv);
  EXPECT_NE(r.output.find("shizuku: note: the shipped relaxing tables are measured by the "
                          "young-laplace fit and this one by the spherical-cap fit"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("remeasure the other table (--relaxing-colours) without "
                          "--young-laplace too"),
            std::string::npos)
      << r.output;
}

// calibrate --k-ca --placements: each k_ca's onset is the mean over drops put down at other
// spots of the plate. A 65-particle drop (R/s 2.5, about 10 s on 2 threads): the two
// placements' onsets differ (the sd is not 0), so the second drop did stand elsewhere.
TEST_F(Cli, SlidingOnsetAsAMeanOverPlacements) {
  const Result r = run_shizuku("calibrate --k-ca 0.3 --resolutions 2.5 --placements 2 --threads 2");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("(65 particles), each row the mean of 2 placements"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("k_ca 0.300 (placement 1) -> onset"), std::string::npos) << r.output;
  const std::size_t row = r.output.find("\n   0.300 ");
  ASSERT_NE(row, std::string::npos) << r.output;
  std::istringstream in(r.output.substr(row + 1));
  double k_ca, held, slid, sd, width, retention;
  std::string count;
  in >> k_ca >> held >> slid >> sd >> width >> retention >> count;
  EXPECT_EQ(count, "2/2") << r.output;
  EXPECT_GT(sd, 0.1) << r.output;
  EXPECT_LT(held, slid) << r.output;
  EXPECT_GT(retention, 0.1) << r.output;
  EXPECT_NE(r.output.find("no curve fitted"), std::string::npos) << r.output;
}

TEST_F(Cli, ColourSetPuddleIsNoted) {
  // The relaxing liquid at 45 deg takes its angle from the solid's colour; on a puddle (a 6 mm
  // drop, Bond number 4.9) such an angle settles steeper, and the run says so, at the start and
  // in summary.json.
  const std::string scene = write_scene(
      std::string("{ \"simulation\": { \"duration\": 0.0004, \"particle_spacing\": 1.2e-3 }, "
                  "\"fluid\": { \"liquid\": \"relaxing\" }, \"output\": { \"every\": 0.0002 }, "
                  "\"solids\": [ { \"name\": \"plate\", \"shape\": \"box\", "
                  "\"min\": [-0.02, -0.0024, -0.02], \"max\": [0.02, 0, 0.02], "
                  "\"wetting\": { \"contact_angle_deg\": 45 } } ], ") +
      "\"drops\": [ { \"radius\": 0.006, \"center\": [0, 0.0012, 0], \"cap_angle_deg\": 45 } ] }");
  const fs::path out = dir_ / "out";
  const Result r = run_shizuku("run " + scene + " --out " + out.string() + " --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("shizuku: note: solids[0] (plate): colour "), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("settles steeper than that"), std::string::npos) << r.output;
  std::ifstream in(out / "summary.json");
  const auto s = nlohmann::json::parse(in);
  ASSERT_EQ(s["notes"].size(), 1u);
  EXPECT_NE(s["notes"][0].get<std::string>().find("solids[0] (plate)"), std::string::npos);
  EXPECT_GE(s["wetting"][0]["colour"].get<double>(), 0.7);  // kColourNoteColour
  // The relaxing liquid's tables are measured by the Young-Laplace fit: that is the angle its
  // target means.
  EXPECT_EQ(s["wetting"][0]["calibrated_by"], "young-laplace");
}

}  // namespace
