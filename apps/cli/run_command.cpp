// `shizuku run SCENE --out DIR`: headless run writing metrics.csv, VTK frames and, last,
// summary.json (DESIGN.md §5). Bad input is reported before anything is written.
//
// Reliability (docs/reliability.md): every step is followed by a health check (NaN/Inf,
// particles leaving the domain, runaway density error or speed, CFL); on trouble the run stops
// with exit status 3 and writes the last good state as a checkpoint, or with
// --on-instability=shrink-dt restores it and retries the step with half the time step.
// --checkpoint-every T writes DIR/checkpoint.bin atomically; --resume DIR continues from it and
// ends bitwise identical to the uninterrupted run. SIGINT/SIGTERM finish the step, write a
// checkpoint and a summary marked "interrupted", and exit 130/143.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.hpp"
#include "progress.hpp"
#include "shizuku/calibration.hpp"
#include "shizuku/health.hpp"
#include "shizuku/io/checkpoint.hpp"
#include "shizuku/io/pov_writer.hpp"
#include "shizuku/io/resources.hpp"
#include "shizuku/io/results.hpp"
#include "shizuku/io/scene_reader.hpp"
#include "shizuku/io/surface_mesh.hpp"
#include "shizuku/world.hpp"

namespace shizuku::cli {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

json vec(Vec3 v) {
  return json::array({v.x, v.y, v.z});
}

/// The in-plane push direction of the scene's forces active at time t (the motion hint for the
/// advancing/receding angles while a drop is being pushed); zero when none is active.
Vec3 active_push(const SceneConfig& sc, double t) {
  Vec3 a;
  for (const ForceConfig& f : sc.forces)
    if (t >= f.start && t < f.end) a += f.acceleration;
  return a;
}

json drop_json(const DropMetrics& m, float spacing, const FluidConfig& fluid) {
  json d = {{"particles", m.particles},
            {"height", m.height},
            {"footprint_radius", m.footprint_radius},
            {"volume", m.volume},
            {"contact_angle", m.contact_angle},
            {"young_laplace_angle", m.young_laplace_angle},
            {"young_laplace_height", m.young_laplace_height},
            {"young_laplace_footprint_radius", m.young_laplace_footprint_radius},
            {"advancing_angle", m.advancing_angle},
            {"receding_angle", m.receding_angle},
            {"centroid", vec(m.centroid)},
            {"centroid_velocity", vec(m.centroid_velocity)},
            {"internal_speed", m.internal_speed},
            {"motion_direction", vec(m.motion_direction)}};
  // null where the drop has the shape of its fitted angle (or there is no fit)
  const std::string mismatch = young_laplace_mismatch(m, spacing);
  d["young_laplace_mismatch"] = mismatch.empty() ? json(nullptr) : json(mismatch);
  // null where the drop is at rest inside (or moves as a whole)
  const std::string stirred = internal_motion_note(m, fluid.surface_tension, fluid.density);
  d["internal_motion"] = stirred.empty() ? json(nullptr) : json(stirred);
  return d;
}

json profile_json(const StepProfile& p) {
  const double n = p.steps > 0 ? double(p.steps) : 1.0;
  return {{"neighbour_search_ms", 1e3 * p.neighbour_search / n},
          {"density_ms", 1e3 * p.density / n},
          {"normals_ms", 1e3 * p.normals / n},
          {"forces_ms", 1e3 * p.forces / n},
          {"kinetic_ms", 1e3 * p.kinetic / n},
          {"integrate_ms", 1e3 * p.integrate / n}};
}

// --- signals: the handler only records the signal; the loop acts on it between steps. ---
volatile std::sig_atomic_t g_signal = 0;
extern "C" void record_signal(int sig) {
  g_signal = sig;
}

/// Installs the SIGINT/SIGTERM handlers for the run and restores the previous ones after it.
/// SA_RESETHAND: a second Ctrl-C while the checkpoint is written kills the process as usual.
class SignalGuard {
 public:
  SignalGuard() {
    g_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = record_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~SignalGuard() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  SignalGuard(const SignalGuard&) = delete;
  SignalGuard& operator=(const SignalGuard&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

/// The run loop's own state: what a checkpoint must carry besides the world for the resumed run
/// to take exactly the same steps and write the same files.
struct LoopState {
  std::int64_t next_frame = 1;
  float worst_mean_error = 0;
  double particle_steps = 0;
  double wall_seconds = 0;  // before this session
  double next_checkpoint = 0;
  double dt_cap = 0;  // shrink-dt: cap on dt after a retry (0 = none)
  int good_since_shrink = 0;
  int retries = 0;
  int sessions = 1;
  std::vector<double> frame_times;  // VTK series
  // options the resumed run keeps unless the command line gives them again
  double checkpoint_every = 0;
  std::string on_instability = "stop";
  bool allow_outflow = false;
  int threads = -1;
};

json to_json(const LoopState& s) {
  return {{"next_frame", s.next_frame},
          {"worst_mean_error", s.worst_mean_error},
          {"particle_steps", s.particle_steps},
          {"wall_seconds", s.wall_seconds},
          {"next_checkpoint", s.next_checkpoint},
          {"dt_cap", s.dt_cap},
          {"good_since_shrink", s.good_since_shrink},
          {"retries", s.retries},
          {"sessions", s.sessions},
          {"frame_times", s.frame_times},
          {"checkpoint_every", s.checkpoint_every},
          {"on_instability", s.on_instability},
          {"allow_outflow", s.allow_outflow},
          {"threads", s.threads}};
}

LoopState loop_from_json(const std::string& text) {
  const json j = json::parse(text);
  LoopState s;
  s.next_frame = j.at("next_frame").get<std::int64_t>();
  s.worst_mean_error = j.at("worst_mean_error").get<float>();
  s.particle_steps = j.at("particle_steps").get<double>();
  s.wall_seconds = j.at("wall_seconds").get<double>();
  s.next_checkpoint = j.at("next_checkpoint").get<double>();
  s.dt_cap = j.at("dt_cap").get<double>();
  s.good_since_shrink = j.at("good_since_shrink").get<int>();
  s.retries = j.at("retries").get<int>();
  s.sessions = j.at("sessions").get<int>();
  s.frame_times = j.at("frame_times").get<std::vector<double>>();
  s.checkpoint_every = j.at("checkpoint_every").get<double>();
  s.on_instability = j.at("on_instability").get<std::string>();
  s.allow_outflow = j.at("allow_outflow").get<bool>();
  s.threads = j.at("threads").get<int>();
  return s;
}

/// Leftovers of a killed writer (name.tmp.PID), in the run directory and its frames/: never a
/// result, removed before a run starts or resumes.
void remove_temporaries(const fs::path& dir) {
  std::error_code ec;
  for (const fs::path& d : {dir, dir / "frames"})
    for (const auto& e : fs::directory_iterator(d, ec))
      if (e.path().filename().string().find(".tmp.") != std::string::npos) fs::remove(e.path(), ec);
}

/// An earlier run's results in `dir`, which must not survive to look like this one's: its
/// frames (frames/fluid.pvd, boundary.vtu, fluid_NNNNNN.vtu/.pov/.obj/.ply) and the plots
/// `shizuku plot` made of it (plots/angles.png, shape.png). Other files there are the user's
/// and are left alone.
void remove_earlier_frames_and_plots(const fs::path& dir) {
  std::error_code ec;
  auto is_frame = [](const std::string& name) {
    return name == "fluid.pvd" || name == "boundary.vtu" || io::is_frame_file_name(name);
  };
  std::vector<fs::path> frames;
  for (const auto& e : fs::directory_iterator(dir / "frames", ec))
    if (e.is_regular_file(ec) && is_frame(e.path().filename().string())) frames.push_back(e.path());
  for (const fs::path& f : frames) fs::remove(f, ec);
  for (const char* plot : {"angles.png", "shape.png"}) fs::remove(dir / "plots" / plot, ec);
}

constexpr int kMaxHalvings = 20;  // shrink-dt: dt / 2^20 ~ 1e-6 dt, then give up
constexpr int kRelaxSteps = 16;   // shrink-dt: good steps before the cap is doubled

}  // namespace

int run_command(const RunOptions& opt) {
  const bool resuming = !opt.resume.empty();
  auto bad = [](const std::string& msg) {
    std::fprintf(stderr, "shizuku: %s\n", msg.c_str());
    return kExitBadInput;
  };
  if (resuming && !opt.scene.empty()) return bad("run: give a scene or --resume DIR, not both");
  if (!resuming && opt.scene.empty()) return bad("run: a scene file is required (or --resume DIR)");
  if (!resuming && opt.out.empty()) return bad("run: --out DIR is required");
  if (resuming && !opt.out.empty() && fs::path(opt.out) != fs::path(opt.resume))
    return bad("run: --resume " + opt.resume + " writes into that directory; drop --out " +
               opt.out);
  if (resuming && !opt.sets.empty())
    return bad("run: --resume " + opt.resume + " continues the run with its own scene and --set " +
               "values; drop --set " + opt.sets.front() + " (or start a new run)");
  if (opt.checkpoint_every < 0 || !std::isfinite(opt.checkpoint_every))
    return bad("--checkpoint-every: expected a simulated time in s >= 0");
  if (!opt.on_instability.empty() && opt.on_instability != "stop" &&
      opt.on_instability != "shrink-dt")
    return bad("--on-instability: expected \"stop\" or \"shrink-dt\", got \"" + opt.on_instability +
               "\"");
  const fs::path out(resuming ? opt.resume : opt.out);
  const std::string checkpoint_path = (out / "checkpoint.bin").string();

  SceneConfig scene;
  std::unique_ptr<World> world;
  io::Checkpoint ck;
  LoopState loop;
  std::string origin = opt.scene;
  try {
    if (resuming) {
      ck = io::read_checkpoint(checkpoint_path);
      try {
        loop = loop_from_json(ck.run_json);
      } catch (const json::exception& e) {
        throw io::CheckpointError(checkpoint_path + ": corrupt checkpoint: run state: " + e.what());
      }
      ++loop.sessions;
      origin = ck.scene_origin;
      scene = io::parse_scene(ck.scene_text, ck.scene_origin, ck.base_dir, ck.overrides);
    } else {
      for (const std::string& s : opt.sets) ck.overrides.push_back(io::parse_override(s));
      // Read once, for the scene and its checkpoint: a piped scene cannot be read again.
      ck.scene_text = io::read_scene_text(opt.scene);
      ck.scene_origin = opt.scene;
      ck.base_dir = fs::absolute(opt.scene).parent_path().string();
      scene = io::parse_scene(ck.scene_text, opt.scene, ck.base_dir, ck.overrides);
    }
    if (opt.threads >= 0) loop.threads = opt.threads;
    if (loop.threads >= 0) scene.simulation.threads = loop.threads;
    if (opt.checkpoint_every > 0) loop.checkpoint_every = opt.checkpoint_every;
    if (!opt.on_instability.empty()) loop.on_instability = opt.on_instability;
    if (opt.allow_outflow) loop.allow_outflow = true;
    if (std::string m = io::check_memory(scene, io::available_memory_bytes()); !m.empty())
      throw io::SceneError(origin + ": " + m);
    world = std::make_unique<World>(scene);
    if (resuming) {
      if (io::world_fingerprint(*world) != ck.fingerprint)
        throw io::CheckpointError(
            checkpoint_path +
            ": the scene's solids or constants differ from the checkpoint's (a mesh file "
            "changed, or another version of shizuku wrote it)");
      try {
        world->restore_state(ck.state);
      } catch (const std::invalid_argument& e) {
        throw io::CheckpointError(checkpoint_path + ": " + e.what());
      }
    } else {
      ck.fingerprint = io::world_fingerprint(*world);
    }
  } catch (const io::CheckpointError& e) {
    return bad(e.what());
  } catch (const io::SceneError& e) {
    return bad(e.what());
  } catch (const std::invalid_argument& e) {
    return bad(origin + ": " + e.what());
  } catch (const std::length_error& e) {
    return bad(origin + ": " + e.what());
  } catch (const std::bad_alloc&) {
    return bad(origin +
               ": out of memory while building the scene; raise "
               "simulation.particle_spacing");
  }

  // Results of an earlier run in the same directory must not survive to look like this one's.
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out)) {
    std::fprintf(stderr, "shizuku: --out %s: cannot create directory (%s)\n", out.string().c_str(),
                 ec.message().c_str());
    return kExitBadInput;
  }
  fs::remove(out / "summary.json", ec);
  fs::remove(out / "metrics.csv", ec);
  remove_temporaries(out);
  if (!resuming) {
    remove_earlier_frames_and_plots(out);
    fs::remove(checkpoint_path, ec);
  }

  SignalGuard signals;
  try {
    World& w = *world;
    const double duration = scene.simulation.duration;
    const double every = scene.output.every;
    std::unique_ptr<io::MetricsCsv> csv =
        resuming ? std::make_unique<io::MetricsCsv>((out / "metrics.csv").string(), ck.metrics_csv)
                 : std::make_unique<io::MetricsCsv>((out / "metrics.csv").string());
    std::unique_ptr<io::VtkSeries> vtk;
    if (scene.output.vtk) {
      vtk = std::make_unique<io::VtkSeries>((out / "frames").string());
      if (resuming)
        vtk->resume(loop.frame_times);
      else
        vtk->write_boundary(w.boundary());
    }
    std::fprintf(stderr,
                 "shizuku: %s: %zu fluid + %zu boundary particles, spacing %.3g m, c_s %.3g m/s, "
                 "dt %.3g s, %d threads%s\n",
                 scene.name.c_str(), w.fluid().size(), w.boundary().size(),
                 double(w.constants().spacing), double(w.constants().sound_speed), w.next_dt(),
                 w.threads(), resuming ? ", resumed" : "");
    // The caveats of this scene, printed here and kept in summary.json.
    std::vector<std::string> notes = calibration::wetting_notes(w.scene());
    if (w.scene().solids.empty() && length(w.scene().simulation.gravity) > 0 && !loop.allow_outflow)
      notes.emplace_back(
          "the scene has no solid: under gravity its drops fall, and a run long enough for them "
          "to leave the domain stops there as unstable (add a solid, or set "
          "simulation.gravity to [0, 0, 0] for a free drop)");
    for (const std::string& note : notes) std::fprintf(stderr, "shizuku: note: %s\n", note.c_str());
    if (resuming)
      std::fprintf(stderr, "shizuku: resuming at step %lld, t = %.6g s from %s\n",
                   static_cast<long long>(w.steps()), w.time(), checkpoint_path.c_str());

    // POV-Ray frames sit beside the VTK ones: frames/fluid_NNNNNN.pov (shizuku render / video);
    // surface meshes frames/fluid_NNNNNN.obj or .ply, the base cut at the contact plane while
    // the drop touches a solid (docs/exports.md). A resumed run continues the numbering.
    int pov_frames = resuming ? int(loop.next_frame) : 0;
    int mesh_frames = pov_frames;
    if (scene.output.pov || scene.output.mesh != MeshFormat::kNone)
      fs::create_directories(out / "frames");
    auto write_mesh_frame = [&] {
      io::SurfaceMeshOptions mo;
      mo.spacing = w.constants().spacing;
      mo.walls = io::contact_walls(w);
      const io::TriangleMesh m = io::reconstruct_surface(w.fluid(), mo);
      const bool obj = scene.output.mesh == MeshFormat::kObj;
      const std::string path =
          (out / "frames" / io::frame_file_name(std::size_t(mesh_frames++), obj ? "obj" : "ply"))
              .string();
      if (obj)
        io::write_obj(path, m);
      else
        io::write_ply(path, m);
    };

    DropMetrics last;
    double last_time = -1;  // simulated time `last` was measured at
    auto frame = [&] {
      last = w.measure(active_push(scene, w.time()));
      last_time = w.time();
      loop.worst_mean_error = std::max(loop.worst_mean_error, w.mean_density_error());
      csv->append(w.time(), w.steps(), last, w.ift_particle_count(), w.max_density_error(),
                  w.kinetic_energy());
      if (vtk) {
        vtk->write_frame(w.fluid(), w.time());
        loop.frame_times = vtk->times();
      }
      if (scene.output.pov) {
        const std::string name = io::frame_file_name(std::size_t(pov_frames++), "pov");
        io::write_pov((out / "frames" / name).string(), w.scene(), w.fluid(), w.constants().spacing,
                      w.time());
      }
      if (scene.output.mesh != MeshFormat::kNone) write_mesh_frame();
    };

    HealthLimits limits;
    limits.allow_outflow = loop.allow_outflow;
    const bool shrink = loop.on_instability == "shrink-dt";
    WorldState last_good;
    const auto t0 = std::chrono::steady_clock::now();
    auto wall = [&] {
      return loop.wall_seconds +
             std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    auto save_checkpoint = [&](const WorldState& state) {
      io::Checkpoint c;
      c.scene_text = ck.scene_text;
      c.scene_origin = ck.scene_origin;
      c.base_dir = ck.base_dir;
      c.overrides = ck.overrides;
      LoopState ls = loop;
      ls.wall_seconds = wall();
      c.run_json = to_json(ls).dump();
      c.metrics_csv = csv->text();
      c.fingerprint = ck.fingerprint;
      c.state = state;
      io::write_checkpoint(checkpoint_path, c);
    };
    auto write_summary = [&](const std::string& status, const json& extra) {
      const double wall_s = wall();
      const Constants& k = w.constants();
      // At the end of the run: an interrupted run stops between frames.
      if (last_time != w.time()) last = w.measure(active_push(scene, w.time()));
      json summary = {
          {"scene", scene.name},
          {"status", status},
          {"interrupted", status == "interrupted"},
          {"particles", w.fluid().size()},
          {"boundary_particles", w.boundary().size()},
          {"steps", w.steps()},
          {"sim_time", w.time()},
          {"wall_seconds", wall_s},
          {"particle_steps_per_second", wall_s > 0 ? loop.particle_steps / wall_s : 0.0},
          {"threads", w.threads()},
          {"max_density_error", loop.worst_mean_error},
          {"final_mean_density_error", w.mean_density_error()},
          {"final_max_particle_density_error", w.max_density_error()},
          {"ift_particles", w.ift_particle_count()},
          {"drop", drop_json(last, k.spacing, w.scene().fluid)},
          {"state_hash", io::hex64(io::state_hash(w))},
          {"dt_retries", loop.retries},
          {"sessions", loop.sessions},
          {"liquid", liquid_name(w.scene().fluid.liquid)},
          {"constants",
           {{"spacing", k.spacing},
            {"support_radius", k.h},
            {"cohesion_radius", w.scene().fluid.cohesion_range * k.spacing},
            {"particle_mass", k.mass},
            {"sound_speed", k.sound_speed},
            {"cohesion_pressure", k.cohesion_pressure},
            {"capillary_dt", k.capillary_dt},
            {"mean_dt", w.steps() > 0 ? w.time() / double(w.steps()) : 0.0}}},
          {"profile_ms_per_step", profile_json(w.profile())},
      };
      summary.update(extra);
      json targets = json::array();
      for (const SolidConfig& s : w.scene().solids) {
        json t = {{"solid", s.name},        {"k_ift", s.wetting.k_ift},
                  {"c", s.wetting.c},       {"k_ca", s.wetting.k_ca},
                  {"beta", s.wetting.beta}, {"colour", s.wetting.colour}};
        if (s.wetting.contact_angle_deg >= 0) {
          t["target_contact_angle"] = s.wetting.contact_angle_deg;
          t["measured_contact_angle"] = last.contact_angle;
          t["measured_young_laplace_angle"] = last.young_laplace_angle;
          // How the table that set the angle measured it: the angle to compare with the target.
          t["calibrated_by"] =
              calibration::fit_name(calibration::shipped_for(w.scene().fluid.liquid).fit);
          t["resolution"] = calibration::scene_resolution(w.scene());
        }
        if (!s.wetting.material.empty()) t["material"] = s.wetting.material;
        if (s.wetting.hysteresis_deg >= 0) {
          const float st = s.wetting.contact_angle_deg, hy = s.wetting.hysteresis_deg;
          t["target_hysteresis"] = hy;
          t["target_advancing_angle"] = st + 0.5f * hy;
          t["target_receding_angle"] = st - 0.5f * hy;
          t["measured_advancing_angle"] = last.advancing_angle;
          t["measured_receding_angle"] = last.receding_angle;
        }
        targets.push_back(t);
      }
      summary["wetting"] = targets;
      summary["notes"] = notes;  // as printed at the start
      io::write_file_atomic((out / "summary.json").string(), summary.dump(2) + "\n");
    };

    Progress progress(duration, !opt.quiet);
    double session_particle_steps = 0;
    if (!resuming) {
      w.refresh();  // densities and flags for frame 0, nothing moves
      if (HealthReport r = check_health(w, limits); !r.ok()) {
        std::fprintf(stderr, "shizuku: %s: the initial state is unhealthy: %s\n", origin.c_str(),
                     r.message().c_str());
        return kExitBadInput;
      }
      frame();
      if (loop.checkpoint_every > 0) loop.next_checkpoint = loop.checkpoint_every;
    }
    w.save_state(last_good);
    bool injected = false;
    int attempts = 0;
    // Frame times are k * every; the last frame is at `duration`. The tolerance absorbs the
    // round-off of summing time steps, so no frame is written twice.
    const double tol = 1e-6 * std::min(every, std::max(duration, 1e-9));
    while (w.time() < duration - tol) {
      const double target = std::min(duration, double(loop.next_frame) * every);
      const double max_step = target - w.time();
      w.step(loop.dt_cap > 0 ? std::min(max_step, loop.dt_cap) : max_step);
      if (w.steps() == opt.inject_nan_step && !injected) {  // fault injection (tests)
        injected = true;
        WorldState s = w.save_state();
        if (!s.vy.empty()) s.vy[s.vy.size() / 2] = std::numeric_limits<float>::quiet_NaN();
        w.restore_state(s);
      }
      if (HealthReport r = check_health(w, limits); !r.ok()) {
        const double failed_dt = w.last_dt();
        w.restore_state(last_good);
        if (shrink && attempts < kMaxHalvings) {
          ++attempts;
          ++loop.retries;
          loop.dt_cap = 0.5 * failed_dt;
          loop.good_since_shrink = 0;
          std::fprintf(stderr, "\nshizuku: %s; retrying from t = %.6g s with dt = %.3g s\n",
                       r.message().c_str(), w.time(), loop.dt_cap);
          continue;
        }
        progress.finish(w.time(), w.steps(), session_particle_steps, "stopped after");
        save_checkpoint(last_good);
        csv->finish();
        write_summary("unstable", {{"instability",
                                    {{"message", r.message()},
                                     {"step", r.step},
                                     {"time", r.time},
                                     {"particle", r.particle},
                                     {"quantity", r.quantity},
                                     {"value", std::isfinite(r.value) ? json(r.value) : json()},
                                     {"limit", r.limit}}}});
        std::fprintf(stderr,
                     "\nshizuku: numerical instability: %s; the last good state (step %lld, t = "
                     "%.6g s) is in %s%s\n",
                     r.message().c_str(), static_cast<long long>(w.steps()), w.time(),
                     checkpoint_path.c_str(),
                     r.problem == HealthProblem::kLeftDomain
                         ? "; if the liquid is meant to leave the domain (a drop falling off "
                           "the plate), run with --allow-outflow"
                     : shrink ? " (the time step was halved 20 times without success)"
                              : "; try --on-instability=shrink-dt or a smaller simulation.cfl");
        return kExitUnstable;
      }
      attempts = 0;
      if (loop.dt_cap > 0 && ++loop.good_since_shrink >= kRelaxSteps) {
        loop.dt_cap *= 2;  // relax towards the automatic step again
        loop.good_since_shrink = 0;
        if (loop.dt_cap >= w.next_dt()) loop.dt_cap = 0;
      }
      loop.particle_steps += double(w.fluid().size());
      session_particle_steps += double(w.fluid().size());
      if (w.time() >= target - tol) {
        frame();
        ++loop.next_frame;
      }
      w.save_state(last_good);
      if (loop.checkpoint_every > 0 && w.time() >= loop.next_checkpoint - tol) {
        loop.next_checkpoint =
            (std::floor(w.time() / loop.checkpoint_every + 1e-9) + 1) * loop.checkpoint_every;
        save_checkpoint(last_good);
      }
      progress.update(w.time(), w.steps(), session_particle_steps);
      if (w.fluid().size() == 0) throw std::runtime_error("every particle left the domain");
      if (g_signal != 0) {
        const int sig = g_signal;
        progress.finish(w.time(), w.steps(), session_particle_steps, "interrupted after");
        save_checkpoint(last_good);
        csv->finish();
        write_summary("interrupted", {{"signal", sig == SIGINT ? "SIGINT" : "SIGTERM"}});
        std::fprintf(stderr,
                     "\nshizuku: interrupted by %s at step %lld, t = %.6g s; checkpoint in %s "
                     "(continue with: shizuku run --resume %s)\n",
                     sig == SIGINT ? "SIGINT" : "SIGTERM", static_cast<long long>(w.steps()),
                     w.time(), checkpoint_path.c_str(), out.string().c_str());
        return sig == SIGINT ? kExitInterrupted : kExitTerminated;
      }
    }
    progress.finish(w.time(), w.steps(), session_particle_steps);
    csv->finish();
    write_summary("completed", json::object());
    char yl[32] = "none";  // no profile fits the drop
    if (std::isfinite(last.young_laplace_angle))
      std::snprintf(yl, sizeof yl, "%.1f", double(last.young_laplace_angle));
    // A drop at rest has no advancing or receding side: its front and back angles are read
    // along the push or the plane's first axis, and a shape frozen asymmetric shows there.
    char dynamic[96];
    const Vec3 d = last.motion_direction;
    if (last.moving)
      std::snprintf(dynamic, sizeof dynamic, "advancing %.1f, receding %.1f",
                    double(last.advancing_angle), double(last.receding_angle));
    else
      std::snprintf(dynamic, sizeof dynamic,
                    "at rest: front %.1f, back %.1f along (%.2g, %.2g, %.2g)",
                    double(last.advancing_angle), double(last.receding_angle), double(d.x),
                    double(d.y), double(d.z));
    std::fprintf(stderr,
                 "shizuku: drop: contact %.1f deg (Young-Laplace fit %s), %s, height %.3g m, "
                 "footprint %.3g m, internal speed %.3g m/s rms; density error %.2f %%; "
                 "results in %s\n",
                 double(last.contact_angle), yl, dynamic, double(last.height),
                 double(last.footprint_radius), double(last.internal_speed),
                 100.0 * loop.worst_mean_error, out.string().c_str());
    if (const std::string mismatch = young_laplace_mismatch(last, w.constants().spacing);
        !mismatch.empty())
      std::fprintf(stderr, "shizuku: note: %s\n", mismatch.c_str());
    const FluidConfig& fluid = w.scene().fluid;
    if (const std::string stirred =
            internal_motion_note(last, fluid.surface_tension, fluid.density);
        !stirred.empty())
      std::fprintf(stderr, "shizuku: note: %s\n", stirred.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\nshizuku: run failed: %s\n", e.what());
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace shizuku::cli
