// `shizuku run` under faults: an injected NaN, SIGTERM, SIGKILL at random moments, truncated
// checkpoints, absurd sizes. The contract (docs/reliability.md): every file in the output
// directory is complete and valid or absent (temporaries carry .tmp. or .part in their name),
// and a resumed run ends bitwise identical to the uninterrupted one.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "shell.hpp"
#include "shizuku/io/checkpoint.hpp"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// 60 particles on a small plate: ~0.4 s of CPU for 0.05 s simulated.
const char* kScene = R"({ "simulation": { "duration": 0.05, "threads": 1 },
  "output": { "every": 0.002, "vtk": true },
  "solids": [ { "shape": "box", "min": [-0.002, -0.0004, -0.002], "max": [0.002, 0, 0.002] } ],
  "drops": [ { "particles": 60, "center": [0, 0.0007, 0] } ] })";

/// Starts shizuku with `args`, output to `log`; returns the pid.
pid_t spawn(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::FILE* f = std::fopen(log.c_str(), "a");
    if (f) {
      ::dup2(::fileno(f), 1);
      ::dup2(::fileno(f), 2);
    }
    std::vector<char*> argv;
    std::string bin = SHIZUKU_BINARY;
    argv.push_back(bin.data());
    std::vector<std::string> copy = args;
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(bin.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

/// Waits for the child; returns its exit status, or 128 + signal if a signal ended it.
int wait_for(pid_t pid) {
  int st = 0;
  ::waitpid(pid, &st, 0);
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

int run(const std::vector<std::string>& args, const fs::path& log) {
  return wait_for(spawn(args, log));
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

json summary_of(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  return json::parse(in);
}

class Reliability : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("shizuku_rel_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    scene_ = (dir_ / "scene.json").string();
    std::ofstream(scene_) << kScene;
    log_ = dir_ / "log.txt";
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  std::string out(const std::string& name) const { return (dir_ / name).string(); }
  std::string log() const { return slurp(log_); }

  /// The uninterrupted reference run's summary and metrics.
  void reference() {
    ASSERT_EQ(run({"run", scene_, "--out", out("ref"), "--quiet"}, log_), 0) << log();
    ref_hash_ = summary_of(out("ref"))["state_hash"];
    ref_csv_ = slurp(fs::path(out("ref")) / "metrics.csv");
  }

  /// Every file under `dir` with a final name is complete and valid.
  void expect_only_valid_files(const fs::path& dir) {
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
      if (!e.is_regular_file()) continue;
      const std::string name = e.path().filename().string();
      if (name.find(".tmp.") != std::string::npos || name.ends_with(".part")) continue;
      SCOPED_TRACE(e.path().string());
      if (name == "checkpoint.bin") {
        EXPECT_NO_THROW(shizuku::io::read_checkpoint(e.path().string()));
      } else if (name == "summary.json") {
        const json s = summary_of(dir);
        EXPECT_TRUE(s.contains("state_hash") && s.contains("drop") && s.contains("status"));
      } else if (name == "metrics.csv") {
        const std::string csv = slurp(e.path());
        EXPECT_TRUE(csv.starts_with("time,step,")) << csv.substr(0, 40);
        EXPECT_TRUE(csv.ends_with("\n"));
      } else if (name.ends_with(".vtu") || name.ends_with(".pvd")) {
        const std::string x = slurp(e.path());
        EXPECT_NE(x.find("</VTKFile>"), std::string::npos) << "incomplete VTK file";
      } else {
        ADD_FAILURE() << "unexpected file " << name;
      }
    }
  }

  fs::path dir_, log_;
  std::string scene_;
  std::string ref_hash_, ref_csv_;
};

TEST_F(Reliability, InjectedNanStopsWithStatusThreeAndTheLastGoodState) {
  const int rc =
      run({"run", scene_, "--out", out("a"), "--quiet", "--inject-nan-at-step", "40"}, log_);
  EXPECT_EQ(rc, 3) << log();
  const std::string text = log();
  EXPECT_NE(text.find("numerical instability: step 40, t = "), std::string::npos) << text;
  EXPECT_NE(text.find(": particle "), std::string::npos) << text;
  EXPECT_NE(text.find("vy is nan"), std::string::npos) << text;
  const json s = summary_of(out("a"));
  EXPECT_EQ(s["status"], "unstable");
  EXPECT_EQ(s["instability"]["quantity"], "vy");
  EXPECT_EQ(s["instability"]["step"], 40);
  const auto ck = shizuku::io::read_checkpoint(out("a") + "/checkpoint.bin");
  EXPECT_EQ(ck.state.steps, 39);  // the last good state, before the bad step
  for (float v : ck.state.vy) EXPECT_TRUE(std::isfinite(v));
}

// A drop with no solid under it falls out of the domain: the run says at the start why it will
// stop, and its progress line does not end in "done" when it stops unstable.
TEST_F(Reliability, ASceneWithoutASolidIsNotedAndItsStopIsNotDone) {
  const std::string scene = out("no_solid.json");
  std::ofstream(scene) << R"({"drops": [{"particles": 60}], "simulation": {"duration": 0.05}})";
  EXPECT_EQ(run({"run", scene, "--out", out("a")}, log_), 3) << log();
  const std::string text = log();
  const std::string note =
      "the scene has no solid: under gravity its drops fall, and a run long enough for them to "
      "leave the domain stops there as unstable";
  EXPECT_NE(text.find("shizuku: note: " + note), std::string::npos) << text;
  EXPECT_NE(text.find("left the domain"), std::string::npos) << text;
  EXPECT_NE(text.find("stopped after"), std::string::npos) << text;
  EXPECT_EQ(text.find("done in"), std::string::npos) << text;
  const json s = summary_of(out("a"));
  EXPECT_EQ(s["status"], "unstable");
  ASSERT_EQ(s["notes"].size(), 1u) << s["notes"];
  EXPECT_NE(s["notes"][0].get<std::string>().find(note), std::string::npos);
  // Without gravity it is a free drop, and nothing is noted.
  EXPECT_EQ(run({"run", scene, "--out", out("b"), "--set", "simulation.gravity=[0,0,0]", "--set",
                 "simulation.duration=0.002"},
                log_),
            0)
      << log();
  EXPECT_TRUE(summary_of(out("b"))["notes"].empty());
  EXPECT_NE(log().find("done in"), std::string::npos) << log();
}

// A soak too short to see a warm allocator reports its rate (the steps after the last row are
// a row too) and null, not -1 or 0, for what it could not measure.
TEST_F(Reliability, AShortSoakReportsItsRateAndNullForWhatItDidNotSee) {
  const std::string scene = std::string(SHIZUKU_SOURCE_DIR) + "/scenes/rain.json";
  ASSERT_EQ(
      run({"soak", scene, "--out", out("soak"), "--wall-seconds", "1", "--threads", "1"}, log_), 0)
      << log();
  const json s = summary_of(out("soak"));
  EXPECT_GT(s["steps"].get<double>(), 0);
  EXPECT_GT(s["particle_steps_per_second_first"].get<double>(), 0) << s;
  EXPECT_GT(s["particle_steps_per_cpu_second_last"].get<double>(), 0) << s;
  EXPECT_TRUE(s["rss_mb_after_warmup"].is_null()) << s;  // two rows in 1 s: no warm-up row
  EXPECT_TRUE(s["rss_mb_min"].is_null()) << s;
  EXPECT_EQ(s["health"], "ok");
}

TEST_F(Reliability, ShrinkDtRetriesTheStepAndCompletes) {
  const int rc = run({"run", scene_, "--out", out("a"), "--quiet", "--inject-nan-at-step", "40",
                      "--on-instability=shrink-dt"},
                     log_);
  EXPECT_EQ(rc, 0) << log();
  const json s = summary_of(out("a"));
  EXPECT_EQ(s["status"], "completed");
  EXPECT_EQ(s["dt_retries"], 1);
  EXPECT_NE(log().find("retrying from t = "), std::string::npos) << log();
}

TEST_F(Reliability, SigtermWritesInterruptedSummaryAndResumeIsBitwiseIdentical) {
  reference();
  const pid_t pid =
      spawn({"run", scene_, "--out", out("a"), "--quiet", "--checkpoint-every", "0.005"}, log_);
  // Wait until the run is in its loop (its first checkpoint exists), then interrupt it.
  for (int i = 0; i < 2000 && !fs::exists(out("a") + "/checkpoint.bin"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(pid, SIGTERM);
  const int rc = wait_for(pid);
  if (rc == 0) GTEST_SKIP() << "the run finished before the signal arrived";  // never seen
  ASSERT_EQ(rc, 143) << log();
  const json s = summary_of(out("a"));
  EXPECT_EQ(s["interrupted"], true);
  EXPECT_EQ(s["status"], "interrupted");
  EXPECT_LT(s["sim_time"].get<double>(), 0.05);
  const auto ck = shizuku::io::read_checkpoint(out("a") + "/checkpoint.bin");
  EXPECT_EQ(ck.state.steps, s["steps"].get<std::int64_t>());  // the checkpoint is that state
  ASSERT_EQ(run({"run", "--resume", out("a"), "--quiet"}, log_), 0) << log();
  const json r = summary_of(out("a"));
  EXPECT_EQ(r["status"], "completed");
  EXPECT_EQ(r["sessions"], 2);
  EXPECT_EQ(r["state_hash"], ref_hash_);
  EXPECT_EQ(slurp(fs::path(out("a")) / "metrics.csv"), ref_csv_);
  EXPECT_EQ(slurp(fs::path(out("a")) / "frames/fluid_000025.vtu"),
            slurp(fs::path(out("ref")) / "frames/fluid_000025.vtu"));
}

TEST_F(Reliability, SigkillAtRandomMomentsLeavesOnlyValidFilesAndResumeMatches) {
  reference();
  std::random_device rd;
  const unsigned seed = rd();
  std::mt19937 rng(seed);
  SCOPED_TRACE("seed " + std::to_string(seed));
  // Checkpoints every 0.5 ms of simulated time: ~100 writes, most of the wall time is spent
  // writing and syncing them, so the kills land inside writes as often as between them.
  std::uniform_int_distribution<int> delay_ms(20, 300);
  int killed = 0, mid_write = 0;
  for (int k = 0; k < 8; ++k) {
    const bool resume = fs::exists(out("a") + "/checkpoint.bin");
    const pid_t pid =
        resume
            ? spawn({"run", "--resume", out("a"), "--quiet"}, log_)
            : spawn({"run", scene_, "--out", out("a"), "--quiet", "--checkpoint-every", "0.0005"},
                    log_);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms(rng)));
    ::kill(pid, SIGKILL);
    const int rc = wait_for(pid);
    killed += rc == 128 + SIGKILL;
    ASSERT_TRUE(rc == 128 + SIGKILL || rc == 0) << log();
    if (!fs::exists(out("a"))) continue;  // killed before it created the directory
    for (const auto& e : fs::directory_iterator(out("a")))  // a kill inside an atomic write
      mid_write += e.path().filename().string().find(".tmp.") != std::string::npos;
    expect_only_valid_files(out("a"));
    if (rc == 0) break;
  }
  EXPECT_GT(killed, 0);
  std::printf("%d kills, %d of them inside an atomic write (seed %u)\n", killed, mid_write, seed);
  if (!fs::exists(out("a") + "/summary.json")) {
    const bool resume = fs::exists(out("a") + "/checkpoint.bin");
    const int rc = resume ? run({"run", "--resume", out("a"), "--quiet"}, log_)
                          : run({"run", scene_, "--out", out("a"), "--quiet"}, log_);
    ASSERT_EQ(rc, 0) << log();
  }
  expect_only_valid_files(out("a"));
  EXPECT_EQ(summary_of(out("a"))["state_hash"], ref_hash_);
  EXPECT_EQ(slurp(fs::path(out("a")) / "metrics.csv"), ref_csv_);
}

TEST_F(Reliability, TruncatedCheckpointIsRejectedWithAMessage) {
  ASSERT_EQ(run({"run", scene_, "--out", out("a"), "--quiet", "--checkpoint-every", "0.01"}, log_),
            0);
  const fs::path ck = fs::path(out("a")) / "checkpoint.bin";
  fs::resize_file(ck, fs::file_size(ck) / 2);
  fs::remove(fs::path(out("a")) / "summary.json");
  fs::remove(log_);
  EXPECT_EQ(run({"run", "--resume", out("a"), "--quiet"}, log_), 2);
  EXPECT_NE(log().find("checkpoint.bin: truncated checkpoint"), std::string::npos) << log();
  EXPECT_FALSE(fs::exists(fs::path(out("a")) / "summary.json"));
  fs::remove(ck);
  fs::remove(log_);
  EXPECT_EQ(run({"run", "--resume", out("a"), "--quiet"}, log_), 2);
  EXPECT_NE(log().find("cannot open checkpoint"), std::string::npos) << log();
}

TEST_F(Reliability, AbsurdSceneIsRefusedBeforeAllocation) {
  std::ofstream(scene_) << R"({ "drops": [ { "radius": 0.5, "center": [0, 1, 0] } ] })";
  EXPECT_EQ(run({"run", scene_, "--out", out("a"), "--quiet"}, log_), 2);
  EXPECT_NE(log().find("scene.json: this scene needs"), std::string::npos) << log();
  EXPECT_NE(log().find("raise simulation.particle_spacing"), std::string::npos) << log();
  EXPECT_FALSE(fs::exists(out("a")));
}

TEST_F(Reliability, BadRunOptionsExitTwo) {
  EXPECT_EQ(run({"run", scene_, "--out", out("a"), "--on-instability=explode"}, log_), 2);
  EXPECT_EQ(run({"run", scene_, "--resume", out("a")}, log_), 2);
  EXPECT_EQ(run({"run", scene_}, log_), 2);
  EXPECT_NE(log().find("--on-instability"), std::string::npos) << log();
  // Thread counts OpenMP would fail to allocate, or a negative one read as "all".
  EXPECT_EQ(run({"run", scene_, "--out", out("a"), "--threads", "2147483647"}, log_), 2);
  EXPECT_EQ(run({"run", scene_, "--out", out("a"), "--threads", "-5"}, log_), 2);
  EXPECT_EQ(run({"run", scene_, "--out", out("a"), "--set", "simulation.threads=5000"}, log_), 2);
  EXPECT_NE(log().find("simulation.threads (from --set simulation.threads=5000): expected a "
                       "whole number from 0 (all hardware threads) to 1024, got number 5000"),
            std::string::npos)
      << log();
  // A device is no scene file: refused, not read forever.
  EXPECT_EQ(run({"run", "/dev/zero", "--out", out("a")}, log_), 2);
  EXPECT_NE(log().find("/dev/zero: not a scene file: more than 64 MiB"), std::string::npos)
      << log();
  EXPECT_FALSE(fs::exists(out("a")));
}

TEST_F(Reliability, ResumeRefusesSetAndAPipedSceneResumes) {
  // The scene through a pipe: read once, for the run and its checkpoint.
  const std::string cmd = "cat " + scene_ + " | " + shizuku::testing::quoted(SHIZUKU_BINARY) +
                          " run " + "/dev/stdin --out " + out("a") +
                          " --quiet --checkpoint-every 0.005 --set simulation.duration=0.01";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(run({"run", "--resume", out("a"), "--set", "simulation.duration=0.02"}, log_), 2);
  EXPECT_NE(log().find("drop --set simulation.duration=0.02"), std::string::npos) << log();
  // A killed writer's leftover in frames/ is removed on resume, as in the run directory.
  const fs::path leftover = fs::path(out("a")) / "frames" / "fluid_000001.vtu.tmp.99999";
  std::ofstream(leftover) << "half a frame";
  ASSERT_TRUE(fs::exists(leftover));
  ASSERT_EQ(run({"run", "--resume", out("a"), "--quiet"}, log_), 0) << log();
  EXPECT_EQ(summary_of(out("a"))["sessions"], 2);
  EXPECT_FALSE(fs::exists(leftover));
}

}  // namespace
