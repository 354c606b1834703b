// The viewer's front end: options, the GL context, input -> Session calls, the ImGui panel,
// and the frame loop (interactive, or headless for a fixed number of frames).
#include "view_command.hpp"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "gl/context.hpp"
#include "gl/renderer.hpp"
#include "png.hpp"
#include "session.hpp"
#include "shizuku/calibration.hpp"
#include "shizuku/io/resources.hpp"
#include "shizuku/io/scene_reader.hpp"
#include "wetting/materials.hpp"

namespace shizuku::viewer {

namespace {

constexpr int kExitBadInput = 2;
constexpr std::size_t kSingleThreadBelow = 5000;  // particles
constexpr float kDeg = 3.14159265f / 180.0f;
/// The colour of a Drop-panel readout that the measurement flags (no single angle, stirred).
const ImVec4 kFlaggedColour(1.0f, 0.7f, 0.3f, 1.0f);

/// Where the panel's text wraps [px from the panel's left edge]: a long note makes the panel
/// taller, not wider (ImGui::TextWrapped wraps at the panel's edge, and the panel's width
/// follows its content), so it leaves the drop most of the window.
constexpr float kPanelWrap = 400.0f;

void panel_text(const char* fmt, ...) IM_FMTARGS(1);
void panel_text(const char* fmt, ...) {
  ImGui::PushTextWrapPos(kPanelWrap);
  va_list args;
  va_start(args, fmt);
  ImGui::TextV(fmt, args);
  va_end(args);
  ImGui::PopTextWrapPos();
}

/// CPU seconds of the whole process (all threads: OpenMP workers, llvmpipe's rasterisers).
/// On a shared machine this, unlike wall time, does not count the time others hold the cores.
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double now_seconds() {
  using clock = std::chrono::steady_clock;
  return std::chrono::duration<double>(clock::now().time_since_epoch()).count();
}

struct Stats {
  double fps = 0;
  double frame_seconds = 0;  ///< smoothed wall time per frame
  double draw_seconds = 0;   ///< smoothed wall time of drawing + UI
  double particle_steps_per_second = 0;
  double real_time_factor = 0;
  // totals for the closing line
  long long frames = 0;
  double total_wall = 0, total_draw = 0, total_sim_wall = 0, total_sim_time = 0;
  long long total_steps = 0, total_particle_steps = 0;

  void add(double frame_dt, double draw_dt, const Session& s) {
    const double a = frames == 0 ? 1.0 : 0.1;
    frame_seconds += a * (frame_dt - frame_seconds);
    draw_seconds += a * (draw_dt - draw_seconds);
    fps = frame_seconds > 0 ? 1.0 / frame_seconds : 0;
    if (s.last_substeps > 0 && s.last_sim_seconds > 0) {
      const double ps =
          double(s.last_substeps) * double(s.world().fluid().size()) / s.last_sim_seconds;
      particle_steps_per_second += a * (ps - particle_steps_per_second);
    }
    const double rtf = frame_dt > 0 ? s.last_sim_advance / frame_dt : 0;
    real_time_factor += a * (rtf - real_time_factor);
    ++frames;
    total_wall += frame_dt;
    total_draw += draw_dt;
    total_sim_wall += s.last_sim_seconds;
    total_sim_time += s.last_sim_advance;
    total_steps += s.last_substeps;
    total_particle_steps += (long long)s.last_substeps * (long long)s.world().fluid().size();
  }
};

class App {
 public:
  App(const ViewOptions& opt, SceneConfig scene)
      : opt_(opt), session_(std::move(scene)), wet_ui_(wetting_ui_from(session_.wetting())) {
    session_.paused = opt.paused;
    // Small drops run on one thread unless told otherwise: their steps are too short for
    // OpenMP to pay, and idle OpenMP workers spinning at barriers take the cores from
    // llvmpipe's rasteriser threads (measured: 80 ms per frame instead of 4, docs/viewer.md).
    if (opt.threads < 0 && session_.scene().simulation.threads == 0 &&
        session_.world().fluid().size() < kSingleThreadBelow)
      session_.set_threads(1);
    if (opt.tilt.size() == 2) session_.tilt = {opt.tilt[0], opt.tilt[1]};
    settings_.mode = opt.mode == "water" ? DrawMode::kWater : DrawMode::kParticles;
    show_ui_ = !opt.no_ui;
    settings_.cull_buried = !opt.no_cull;
    camera_ = default_camera(session_.world(), session_.tilt);
    if (opt.camera.size() == 3) {
      camera_.yaw = opt.camera[0] * kDeg;
      camera_.pitch = opt.camera[1] * kDeg;
      camera_.distance = opt.camera[2];
    }
    follow_ = !opt.no_follow;
  }

  int run() {
    const bool headless = opt_.frames > 0 && !opt_.window;
    try {
      context_ = headless ? GlContext::headless()
                          : GlContext::window(opt_.width, opt_.height, "shizuku view");
    } catch (const std::runtime_error& e) {
      std::fprintf(stderr, "shizuku view: %s\n", e.what());
      return 1;
    }
    renderer_ = std::make_unique<Renderer>();
    renderer_->resize(opt_.width, opt_.height);
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ImGui::StyleColorsDark();
    ImGui::GetStyle().WindowRounding = 4.0f;
    ImGui::GetStyle().Colors[ImGuiCol_WindowBg].w = 0.82f;
    if (!headless) {
      // Key presses are queued by our own callback (ImGui's backend chains to it): ImGui 1.86
      // samples key state once a frame, and a tap shorter than a slow frame would be lost.
      glfwSetWindowUserPointer(context_->glfw(), this);
      glfwSetKeyCallback(context_->glfw(), [](GLFWwindow* w, int key, int, int action, int) {
        if (action == GLFW_PRESS)
          static_cast<App*>(glfwGetWindowUserPointer(w))->pressed_.push_back(key);
      });
      ImGui_ImplGlfw_InitForOpenGL(context_->glfw(), true);
    }
    ImGui_ImplOpenGL3_Init("#version 330 core");
    std::fprintf(stderr, "shizuku view: %s, %zu particles, OpenGL renderer %s\n",
                 opt_.scene.c_str(), session_.world().fluid().size(), context_->renderer().c_str());

    if (!opt_.record.empty()) std::filesystem::create_directories(opt_.record);
    const double sim_per_frame =
        opt_.sim_per_frame >= 0 ? opt_.sim_per_frame : (opt_.frames > 0 ? 1.0 / 60.0 : 0.0);
    const double t_start = session_.world().time();
    double last = now_seconds();
    cpu_start_ = cpu_seconds();
    double frame_dt = 1.0 / 60.0;
    int rc = 0;
    try {
      for (long long f = 0; opt_.frames <= 0 || f < opt_.frames; ++f) {
        if (context_->glfw()) {
          if (glfwWindowShouldClose(context_->glfw())) break;
          glfwPollEvents();
        }
        if (sim_per_frame > 0) {
          if (!session_.paused)
            session_.advance_to(t_start + double(f + 1) * sim_per_frame);
          else
            session_.last_substeps = 0, session_.last_sim_advance = 0,
            session_.last_sim_seconds = 0;
        } else {
          session_.advance_frame(frame_dt);
        }
        if (!session_.failure.empty()) {
          if (headless) throw std::runtime_error(session_.failure);  // no frames of a dead run
          message_ = session_.failure;
        } else if (message_.rfind("the simulation blew up", 0) == 0) {
          message_.clear();  // reset since
        }
        const double d0 = now_seconds();
        // Frames of fixed simulated time (recordings, tests) are shown as 60 per second, so
        // that what eases over wall time (the camera's glide) comes out the same every run.
        draw_frame(headless, frame_dt, sim_per_frame > 0 ? 1.0 / 60.0 : frame_dt);
        if (!opt_.record.empty()) {
          char name[32];
          std::snprintf(name, sizeof name, "frame_%05lld.png", f);
          save((std::filesystem::path(opt_.record) / name).string());
        }
        if (context_->glfw()) glfwSwapBuffers(context_->glfw());
        glFinish();
        const double now = now_seconds();
        const double draw_dt = now - d0;
        session_.controller.record_render(draw_dt);
        frame_dt = now - last;
        last = now;
        stats_.add(frame_dt, draw_dt, session_);
        if (quit_) break;
        if (session_.paused && !headless && frame_dt < 1.0 / 60.0)
          std::this_thread::sleep_for(std::chrono::duration<double>(1.0 / 60.0 - frame_dt));
      }
      cpu_loop_ = cpu_seconds() - cpu_start_;
      if (!opt_.screenshot.empty()) save(opt_.screenshot);
    } catch (const std::runtime_error& e) {
      std::fprintf(stderr, "shizuku view: %s\n", e.what());
      rc = 1;
    }
    print_summary();
    ImGui_ImplOpenGL3_Shutdown();
    if (!headless) ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    renderer_.reset();
    context_.reset();
    return rc;
  }

 private:
  void save(const std::string& path) {
    std::vector<std::uint8_t> px;
    renderer_->read_rgba(&px);
    write_png(path, renderer_->width(), renderer_->height(), px);
  }

  void print_summary() const {
    const double n = double(std::max<long long>(stats_.frames, 1));
    std::printf(
        "frames %lld, %zu particles (%zu drawn), %.1f fps (%.2f ms draw + UI, %.2f ms simulation "
        "per "
        "frame), %.1f steps/frame, %.3g particle-steps/s, real-time factor %.3g, "
        "%.2f ms CPU per frame (all threads)\n",
        stats_.frames, session_.world().fluid().size(), renderer_->drawn_particles(),
        stats_.total_wall > 0 ? n / stats_.total_wall : 0.0, 1e3 * stats_.total_draw / n,
        1e3 * stats_.total_sim_wall / n, double(stats_.total_steps) / n,
        stats_.total_sim_wall > 0 ? double(stats_.total_particle_steps) / stats_.total_sim_wall
                                  : 0.0,
        stats_.total_wall > 0 ? stats_.total_sim_time / stats_.total_wall : 0.0,
        1e3 * cpu_loop_ / n);
  }

  /// `glide_dt` is the time the camera's glide advances by: the frame's wall time, or 1/60 s
  /// for frames of fixed simulated time.
  void draw_frame(bool headless, double frame_dt, double glide_dt) {
    int fbw = opt_.width, fbh = opt_.height;
    if (context_->glfw()) {
      glfwGetFramebufferSize(context_->glfw(), &fbw, &fbh);
      fbw = std::max(fbw, 1);
      fbh = std::max(fbh, 1);
      renderer_->resize(fbw, fbh);
    }
    ImGui_ImplOpenGL3_NewFrame();
    if (headless) {
      ImGuiIO& io = ImGui::GetIO();
      io.DisplaySize = ImVec2(float(fbw), float(fbh));
      io.DeltaTime = float(std::max(frame_dt, 1e-4));
      io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
    } else {
      ImGui_ImplGlfw_NewFrame();
    }
    ImGui::NewFrame();
    if (!headless) handle_input(float(fbw), float(fbh), frame_dt);
    if (show_ui_) panel();
    ImGui::Render();
    // What the camera looks at is drawn in the middle of what the panel leaves.
    const float ui_to_fb = float(fbw) / std::max(ImGui::GetIO().DisplaySize.x, 1.0f);
    camera_.shift_x =
        show_ui_ ? centred_beside(panel_x_[0] * ui_to_fb, panel_x_[1] * ui_to_fb, float(fbw))
                 : 0.0f;
    // Not while the drop is dragged: the pull is towards the point under the mouse, which a
    // following camera would carry along with the drop.
    // Nor once the drop has left the plate: the camera holds where it fell off. A jump of the
    // followed centre (the largest drop changing) is a glide, not a cut.
    if (follow_ && !dragging_ && session_.drop_over_plate()) {
      const Vec3 move = session_.last_metrics.centroid_velocity * float(session_.last_sim_advance);
      camera_.target = follower_.update(
          session_.drop_centre_now(), move, plate_rotation(session_.tilt), camera_.target,
          3.0f * session_.world().constants().spacing, float(glide_dt));
    } else {
      follower_.stop();
    }
    renderer_->draw(session_.world(), camera_, session_.tilt, settings_);
    renderer_->bind_final();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (context_->glfw()) renderer_->blit_to_window(fbw, fbh);
  }

  /// The mouse ray's point on the plate, in the plate (simulation) frame.
  std::optional<Vec3> plate_point(float mx, float my, float w, float h) const {
    const Ray world_ray = camera_.ray(mx, my, w, h);
    const Ray plate_ray = rotate_ray(world_ray, transpose(plate_rotation(session_.tilt)));
    return intersect_plane(plate_ray, session_.plate_plane());
  }

  void frame_drop() {
    Vec3 lo, hi;
    fluid_bounds(session_.world(), session_.tilt, &lo, &hi);
    // 0.6 of the height, and no more than the strip beside the panel is wide: its half-width
    // is 1 - |shift_x| in ndc, aspect times that of the height's.
    const float aspect = float(renderer_->width()) / float(std::max(renderer_->height(), 1));
    const float strip = (1.0f - std::fabs(camera_.shift_x)) * aspect;
    camera_.frame(lo, hi, 0.6f * std::min(1.0f, strip));
    if (!opt_.no_follow) follow_ = true;  // framing the drop takes it up again
    follower_.stop();                     // from the framed target, which is the drop's
  }

  void handle_input(float w, float h, double frame_dt) {
    ImGuiIO& io = ImGui::GetIO();
    // Window pixels may differ from framebuffer pixels (HiDPI): use the window's for the mouse.
    const float sx = w / std::max(io.DisplaySize.x, 1.0f);
    const float mx = io.MousePos.x * sx, my = io.MousePos.y * sx;
    const Vec3 plate_normal = session_.plate_plane().normal;
    session_.drag_accel = {};
    dragging_ = !io.WantCaptureMouse && ImGui::IsMouseDown(1);
    if (!io.WantCaptureMouse) {
      if (ImGui::IsMouseDoubleClicked(0)) frame_drop();
      if (io.MouseWheel != 0) camera_.zoom(io.MouseWheel);
      if (ImGui::IsMouseDown(0) && io.KeyCtrl) {
        if (ImGui::IsMouseClicked(0)) {
          if (auto p = plate_point(mx, my, w, h)) {
            std::string err;
            if (!session_.drop_at(*p, &err))
              message_ = "new drop refused: " + err;
            else
              message_.clear();
          }
        }
      } else if (ImGui::IsMouseDown(2) || (ImGui::IsMouseDown(0) && io.KeyShift)) {
        camera_.pan(io.MouseDelta.x * sx, io.MouseDelta.y * sx, h);
        if (io.MouseDelta.x != 0 || io.MouseDelta.y != 0) follow_ = false;  // looking elsewhere
      } else if (ImGui::IsMouseDown(0)) {
        camera_.rotate(io.MouseDelta.x * sx, io.MouseDelta.y * sx, h);
      }
      if (ImGui::IsMouseDown(1)) {
        if (auto p = plate_point(mx, my, w, h))
          session_.drag_accel = drag_pull(*p, session_.last_metrics.centroid, plate_normal,
                                          drag_gain_, push_strength_ * 2.0f);
      }
    }
    std::vector<int> pressed;
    pressed.swap(pressed_);
    if (io.WantCaptureKeyboard) {
      session_.key_accel = {};
      return;
    }
    auto was_pressed = [&](int key) {
      return std::find(pressed.begin(), pressed.end(), key) != pressed.end();
    };
    const int right = int(ImGui::IsKeyDown(GLFW_KEY_RIGHT)) - int(ImGui::IsKeyDown(GLFW_KEY_LEFT));
    const int away = int(ImGui::IsKeyDown(GLFW_KEY_UP)) - int(ImGui::IsKeyDown(GLFW_KEY_DOWN));
    session_.key_accel = key_push(
        right, away, screen_axes_on_plate(camera_, session_.tilt, plate_normal), push_strength_);
    const float tilt_rate = float(20.0 * std::min(frame_dt, 0.1));  // degrees per second
    if (ImGui::IsKeyDown(GLFW_KEY_J)) session_.tilt.z_deg += tilt_rate;
    if (ImGui::IsKeyDown(GLFW_KEY_L)) session_.tilt.z_deg -= tilt_rate;
    if (ImGui::IsKeyDown(GLFW_KEY_I)) session_.tilt.x_deg -= tilt_rate;
    if (ImGui::IsKeyDown(GLFW_KEY_K)) session_.tilt.x_deg += tilt_rate;
    session_.tilt.x_deg = std::clamp(session_.tilt.x_deg, -90.0f, 90.0f);
    session_.tilt.z_deg = std::clamp(session_.tilt.z_deg, -90.0f, 90.0f);
    if (was_pressed(GLFW_KEY_0)) session_.tilt = {};
    if (was_pressed(GLFW_KEY_SPACE)) session_.paused = !session_.paused;
    if (was_pressed(GLFW_KEY_N) && session_.paused) session_.single_step();
    if (was_pressed(GLFW_KEY_R)) session_.reset();
    if (was_pressed(GLFW_KEY_W))
      settings_.mode = settings_.mode == DrawMode::kWater ? DrawMode::kParticles : DrawMode::kWater;
    if (was_pressed(GLFW_KEY_B)) settings_.show_boundary = !settings_.show_boundary;
    if (was_pressed(GLFW_KEY_F)) frame_drop();
    if (was_pressed(GLFW_KEY_H)) show_ui_ = !show_ui_;
    if (was_pressed(GLFW_KEY_ESCAPE)) quit_ = true;
  }

  /// Material presets: one turns "by contact angle" on and sets the angle and the hysteresis
  /// sliders to its published values (the hysteresis down to what the kinetic term holds
  /// here), on the abe model; those this liquid's table does not reach at this resolution are
  /// listed greyed, with the range in their tooltip.
  void material_combo(const SceneConfig& scene, bool* changed) {
    const std::vector<MaterialChoice> choices = material_choices(scene);
    const char* shown =
        wet_ui_.material >= 0 ? choices[wet_ui_.material].material->name.data() : "(none)";
    if (ImGui::BeginCombo("material", shown)) {
      if (ImGui::Selectable("(none)", wet_ui_.material < 0)) wet_ui_.material = -1;
      for (int i = 0; i < int(choices.size()); ++i) {
        const MaterialChoice& c = choices[i];
        const materials::Material& m = *c.material;
        char label[96];
        std::snprintf(label, sizeof label, "%s  %.0f deg (%.0f-%.0f)%s", m.name.data(),
                      double(m.static_deg), double(m.receding_deg), double(m.advancing_deg),
                      c.relaxing_reaches ? "  relaxing liquid" : "");
        if (ImGui::Selectable(label, wet_ui_.material == i,
                              c.reachable ? 0 : ImGuiSelectableFlags_Disabled)) {
          wet_ui_.material = i;
          wet_ui_.by_angle = true;
          wet_ui_.angle = m.static_deg;
          wet_ui_.hysteresis = c.hysteresis_deg;
          // The angles in degrees are Abe's: abe + kinetic where there is a hysteresis.
          if (c.hysteresis_deg > 0)
            wet_ui_.model = 1;
          else if (wet_ui_.model > 1)
            wet_ui_.model = 0;
          *changed = true;
        }
        if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
          if (c.reachable)
            ImGui::SetTooltip("%s", m.source.data());
          else
            ImGui::SetTooltip(
                "%.0f deg is outside the %.0f-%.0f deg this liquid reaches here%s",
                double(m.static_deg), double(c.lo_deg), double(c.hi_deg),
                c.relaxing_reaches
                    ? "; the relaxing liquid reaches it (restart with --set fluid.liquid=relaxing)"
                    : "");
        }
      }
      ImGui::EndCombo();
    }
    if (wet_ui_.material >= 0 && choices[wet_ui_.material].hysteresis_clipped) {
      const MaterialChoice& c = choices[wet_ui_.material];
      const float published = c.material->hysteresis_deg();
      if (c.hysteresis_offered)
        panel_text(
            "%s: %.0f deg of hysteresis published, %.1f here (what the kinetic term holds "
            "for this drop)",
            c.material->name.data(), double(published), double(c.hysteresis_deg));
      else
        panel_text(
            "%s: %.0f deg of hysteresis published, none here (no sliding-onset curves for "
            "this liquid near %.0f deg at this drop's resolution)",
            c.material->name.data(), double(published), double(c.material->static_deg));
    }
  }

  void apply_wetting(WettingConfig w) {
    switch (wet_ui_.model) {
      case 0:
        w.model = WettingModel::kAbe;
        w.k_ca = 0;
        break;
      case 1:
        w.model = WettingModel::kAbe;
        if (w.k_ca <= 0) w.k_ca = wet_ui_.kinetic_k_ca;
        wet_ui_.kinetic_k_ca = w.k_ca;
        break;
      case 2:
        w.model = WettingModel::kAkinci;
        break;
      default:
        w.model = WettingModel::kNone;
        break;
    }
    w.contact_angle_deg = wet_ui_.by_angle ? wet_ui_.angle : -1.0f;
    // The angle and hysteresis are given: a scene's material would fill in its published
    // hysteresis where the slider is not offered.
    w.material.clear();
    // The hysteresis slider sets k_ca through the calibration (resolve_degrees) where offered.
    w.hysteresis_deg = wet_ui_.by_angle && wet_ui_.model == 1 && wet_ui_.hysteresis_shown
                           ? wet_ui_.hysteresis
                           : -1.0f;
    try {
      session_.set_wetting(w);
      message_.clear();
    } catch (const std::invalid_argument& e) {
      message_ = e.what();
    }
  }

  void panel() {
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(340, 0), ImGuiCond_FirstUseEver);
    ImGui::Begin("shizuku view", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    ImGui::PushItemWidth(150.0f);
    World& world = session_.world();
    ImGui::Text("%s | %zu particles | t = %.4f s", session_.scene().name.c_str(),
                world.fluid().size(), world.time());
    ImGui::Text("%.1f fps   %d steps/frame   draw %.1f ms", stats_.fps, session_.last_substeps,
                1e3 * stats_.draw_seconds);
    ImGui::Text("%.3g particle-steps/s   real time x %.3g", stats_.particle_steps_per_second,
                stats_.real_time_factor);
    ImGui::Text("dt %.2e s   red (receive IFT) %d   drawn %zu", world.next_dt(),
                world.ift_particle_count(), renderer_->drawn_particles());

    if (ImGui::Button(session_.paused ? "Run (space)" : "Pause (space)"))
      session_.paused = !session_.paused;
    ImGui::SameLine();
    if (ImGui::Button("Step (N)")) session_.single_step();
    ImGui::SameLine();
    if (ImGui::Button("Reset (R)")) session_.reset();
    ImGui::SameLine();
    if (ImGui::Button("Frame (F)")) frame_drop();
    ImGui::SameLine();
    ImGui::Checkbox("follow", &follow_);

    int mode = settings_.mode == DrawMode::kWater ? 1 : 0;
    ImGui::RadioButton("particles", &mode, 0);
    ImGui::SameLine();
    ImGui::RadioButton("water (W)", &mode, 1);
    ImGui::SameLine();
    ImGui::Checkbox("boundary (B)", &settings_.show_boundary);
    ImGui::SameLine();
    ImGui::Checkbox("skip buried", &settings_.cull_buried);
    settings_.mode = mode == 1 ? DrawMode::kWater : DrawMode::kParticles;
    if (ImGui::CollapsingHeader("Speed")) {
      float target_fps = float(1.0 / session_.controller.target_frame_seconds);
      if (ImGui::SliderFloat("target fps", &target_fps, 10.0f, 120.0f, "%.0f"))
        session_.controller.target_frame_seconds = 1.0 / double(target_fps);
      bool capped = session_.controller.speed > 0;
      if (ImGui::Checkbox("no faster than real time", &capped))
        session_.controller.speed = capped ? 1.0 : 0.0;
      ImGui::Text("step %.3f ms, draw %.2f ms", 1e3 * session_.controller.step_seconds(),
                  1e3 * session_.controller.render_seconds());
    }

    if (ImGui::CollapsingHeader("Push and tilt", ImGuiTreeNodeFlags_DefaultOpen)) {
      ImGui::SliderFloat("push [m/s2]", &push_strength_, 0.5f, 30.0f, "%.1f");
      ImGui::SliderFloat("tilt about z [deg]", &session_.tilt.z_deg, -90.0f, 90.0f, "%.1f");
      ImGui::SliderFloat("tilt about x [deg]", &session_.tilt.x_deg, -90.0f, 90.0f, "%.1f");
      const Vec3 a = session_.key_accel + session_.drag_accel;
      ImGui::Text("user accel. (%.1f, %.1f, %.1f) m/s2", a.x, a.y, a.z);
    }

    if (ImGui::CollapsingHeader("Wetting (all solids)", ImGuiTreeNodeFlags_DefaultOpen)) {
      WettingConfig w = session_.wetting();
      bool changed = false;
      const char* models[] = {"abe", "abe + kinetic", "akinci", "none"};
      bool by_hand = ImGui::Combo("model", &wet_ui_.model, models, 4);
      by_hand |= ImGui::Checkbox("by contact angle", &wet_ui_.by_angle);
      // As `shizuku run` notes it (calibration::wetting_notes): a colour-set angle below about
      // 90 deg on a drop this large settles steeper.
      auto puddle_note = [this](float colour) {  // model none (3) ignores the colour
        const double bond = calibration::scene_bond_number(session_.world().scene());
        if (wet_ui_.model != 3 && colour > calibration::kColourNoteColour &&
            bond >= calibration::kColourNoteBond)
          panel_text(
              "Bond number %.2g: a drop this large settles steeper than a colour-set angle below "
              "about 90 deg (at Bo 5: 75 deg asked settles at 83, 45 at 57 from a sphere)",
              bond);
      };
      material_combo(session_.world().scene(), &changed);
      if (wet_ui_.by_angle) {
        // The calibrated range and constant for this scene's liquid and drop resolution
        // (calibration.md).
        const SceneConfig& scene = session_.world().scene();
        const calibration::Table& table = calibration::shipped_for(scene.fluid.liquid);
        const float res = calibration::scene_resolution(scene);
        const bool relaxing = scene.fluid.liquid == LiquidModel::kRelaxing;
        const auto [lo, hi] = calibration::liquid_angle_range(scene.fluid.liquid, res);
        by_hand |= ImGui::SliderFloat("angle [deg]", &wet_ui_.angle, lo, hi, "%.0f");
        if (relaxing) {
          const calibration::RelaxingWetting rw =
              calibration::relaxing_wetting_for(wet_ui_.angle, res);
          panel_text("-> beta %.3f, colour %.3f (relaxing liquid, tables at R/s %.1f)",
                     double(rw.beta), double(rw.colour), double(res));
          puddle_note(rw.colour);
        } else if (scene.fluid.liquid == LiquidModel::kLongRange) {
          panel_text("-> beta %.3f (long-range liquid, table at R/s %.1f)",
                     double(calibration::value_for(table, wet_ui_.angle, res)), double(res));
        } else {
          panel_text("-> k_ift %.3f (table at R/s %.1f, beta %.2f, c %.0f)",
                     double(calibration::value_for(table, wet_ui_.angle, res)), double(res),
                     double(table.beta), double(table.c));
          // The liquid is fixed for a session; say which one reaches beyond this slider (as
          // the scene reader's error does).
          const auto [rlo, rhi] = calibration::relaxing_angle_range(res);
          panel_text(
              "the relaxing liquid reaches %.0f-%.0f deg here (restart with --set "
              "fluid.liquid=relaxing)",
              double(rlo), double(rhi));
          // As `shizuku run` notes it (calibration::wetting_notes): large drops of this liquid
          // settle far from the angle asked.
          const double bond = calibration::scene_bond_number(scene);
          if (bond >= calibration::kCohesiveNoteBond)
            panel_text(
                "Bond number %.2g: at this size the cohesive liquid settles far from the angle "
                "asked (24-84 deg for 45-125 deg); the long-range liquid holds 130 deg "
                "within 3 %%, the relaxing liquid 110-125 deg",
                bond);
        }
      } else {
        changed |= ImGui::SliderFloat("k_ift [gamma s]", &w.k_ift, -0.5f, 1.5f, "%.3f");
        changed |= ImGui::SliderFloat("c", &w.c, 0.0f, 40.0f, "%.1f");
        if (session_.world().scene().fluid.curvature > 0) {
          changed |= ImGui::SliderFloat("colour", &w.colour, 0.0f, 2.5f, "%.2f");
          puddle_note(w.colour);
        }
        // By angle the calibration sets beta (the line above shows it), so its slider is one of
        // the raw constants.
        changed |= ImGui::SliderFloat("beta", &w.beta, 0.0f, 1.2f, "%.2f");
      }
      wet_ui_.hysteresis_shown = false;
      if (wet_ui_.model == 1 && wet_ui_.by_angle) {
        // Hysteresis in degrees: k_ca from the sliding-onset calibration (calibration.md), up
        // to what the kinetic term holds at this resolution and angle; none where the liquid
        // has no curves for this drop (the relaxing liquid outside about 110-670 particles).
        const SceneConfig& scene = session_.world().scene();
        const float res = calibration::scene_resolution(scene);
        const HysteresisSlider slider = hysteresis_slider(scene, wet_ui_.angle);
        if (slider.offered) {
          wet_ui_.hysteresis_shown = true;
          wet_ui_.hysteresis = std::min(wet_ui_.hysteresis, slider.most_deg);
          by_hand |= ImGui::SliderFloat("hysteresis [deg]", &wet_ui_.hysteresis, 0.0f,
                                        slider.most_deg, "%.1f");
          panel_text("-> k_ca %.3f (sliding-onset curves, R/s %.1f)",
                     double(hysteresis_k_ca(scene, wet_ui_.angle, wet_ui_.hysteresis)),
                     double(res));
        } else {
          panel_text("no hysteresis calibration for this drop (R/s %.1f, %.0f deg): k_ca directly",
                     double(res), double(wet_ui_.angle));
        }
      }
      if (wet_ui_.model == 1 && !wet_ui_.hysteresis_shown)
        changed |= ImGui::SliderFloat("k_ca [gamma s]", &w.k_ca, 0.0f, 0.5f, "%.3f");
      if (by_hand) wet_ui_.material = -1;  // a slider moved off the preset
      if (changed || by_hand) apply_wetting(w);
    }

    if (ImGui::CollapsingHeader("Drop", ImGuiTreeNodeFlags_DefaultOpen)) {
      const DropMetrics& m = session_.last_metrics;
      if (m.moving)
        ImGui::Text("angle %.0f  adv %.0f  rec %.0f deg", m.contact_angle, m.advancing_angle,
                    m.receding_angle);
      else  // no advancing side: the front and back along the push or the plate's first axis
        ImGui::Text("angle %.0f  front %.0f  back %.0f deg (at rest)", m.contact_angle,
                    m.advancing_angle, m.receding_angle);
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "spherical-cap fit; advancing and receding along the motion, or at rest "
            "the front and back along the push or the plate's first axis");
      if (std::isfinite(m.young_laplace_angle))
        ImGui::Text("Young-Laplace fit %.0f deg", m.young_laplace_angle);
      else
        ImGui::Text("Young-Laplace fit -");
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "the angle of the Young-Laplace drop that fits the surface (refitted "
            "every %.2f s of simulated time); the relaxing liquid's angle tables "
            "are measured by it, the cohesive liquid's by the cap fit",
            session_.young_laplace_every);
      if (const std::string off = young_laplace_mismatch(m, session_.world().constants().spacing);
          !off.empty()) {
        const YoungLaplaceShapeError e = young_laplace_shape_error(m);
        ImGui::TextColored(kFlaggedColour, "  no single angle: height %+.0f %%, footprint %+.0f %%",
                           100.0 * e.height, 100.0 * e.footprint);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", off.c_str());
      }
      ImGui::Text("height %.2f  footprint %.2f mm", m.height * 1e3f, m.footprint_radius * 1e3f);
      const FluidConfig& fluid = session_.world().scene().fluid;
      const std::string stirred = internal_motion_note(m, fluid.surface_tension, fluid.density);
      const ImVec4 colour =
          stirred.empty() ? ImGui::GetStyleColorVec4(ImGuiCol_Text) : kFlaggedColour;
      ImGui::TextColored(colour, "speed %.1f mm/s, inside %.1f mm/s",
                         length(m.centroid_velocity) * 1e3f, m.internal_speed * 1e3f);
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("%s", stirred.empty()
                                    ? "the drop's centroid speed, and its particles' rms speed "
                                      "about it: a drop whose shape is steady can still move "
                                      "inside (docs/measurements.md, section 1)"
                                    : stirred.c_str());
      const MetricHistory& hst = session_.history;
      const int n = int(hst.size());
      const ImVec2 size(150, 34);
      if (n > 1) {
        ImGui::PlotLines("##adv", hst.advancing.data(), n, 0, "advancing", 0.0f, 180.0f, size);
        ImGui::SameLine();
        ImGui::PlotLines("##rec", hst.receding.data(), n, 0, "receding", 0.0f, 180.0f, size);
        ImGui::PlotLines("##h", hst.height_mm.data(), n, 0, "height", 0.0f, FLT_MAX, size);
        ImGui::SameLine();
        ImGui::PlotLines("##fp", hst.footprint_mm.data(), n, 0, "footprint", 0.0f, FLT_MAX, size);
        ImGui::TextDisabled("angles 0-180 deg; height, footprint radius [mm]");
      }
    }
    if (!message_.empty()) ImGui::TextColored(ImVec4(1, 0.5f, 0.3f, 1), "%s", message_.c_str());
    if (ImGui::CollapsingHeader("Controls")) {
      ImGui::TextDisabled("drag: orbit   shift/middle: pan (stops following)");
      ImGui::TextDisabled("wheel: zoom   double-click, F: frame and follow");
      ImGui::TextDisabled("arrows: push  right-drag: drag drop");
      ImGui::TextDisabled("ctrl+click: new drop  J/L, I/K: tilt");
      ImGui::TextDisabled("0: level  W: water  B: boundary");
      ImGui::TextDisabled("space: pause  N: step  R: reset");
      ImGui::TextDisabled("H: hide panel  Esc: quit");
    }
    ImGui::PopItemWidth();
    panel_x_[0] = ImGui::GetWindowPos().x;
    panel_x_[1] = panel_x_[0] + ImGui::GetWindowWidth();
    ImGui::End();
  }

  ViewOptions opt_;
  Session session_;
  WettingUi wet_ui_;
  DrawSettings settings_;
  OrbitCamera camera_;
  std::unique_ptr<GlContext> context_;
  std::unique_ptr<Renderer> renderer_;
  Stats stats_;
  std::string message_;
  bool show_ui_ = true;
  bool follow_ = true;         ///< the camera's target is the drop's centroid
  bool dragging_ = false;      ///< the right button drags the drop (follow holds still)
  Follower follower_;          ///< eases the target after the followed centre's jumps
  float panel_x_[2] = {0, 0};  ///< the panel's left and right edge [ImGui px]
  bool quit_ = false;
  float push_strength_ = 6.0f;  // the paper's push-left acceleration [m/s^2]
  float drag_gain_ = 4000.0f;   // [1/s^2]: 1 mm off pulls with 4 m/s^2
  double cpu_start_ = 0, cpu_loop_ = 0;
  std::vector<int> pressed_;  ///< keys pressed since the last frame (GLFW callback)
};

}  // namespace

int view_command(const ViewOptions& opt) {
  SceneConfig scene;
  try {
    std::vector<io::Override> overrides;
    for (const std::string& s : opt.sets) overrides.push_back(io::parse_override(s));
    scene = io::load_scene(opt.scene, overrides);
    if (opt.particles > 0) scene = resized_bench_scene(scene, opt.particles);
    if (opt.threads >= 0) scene.simulation.threads = opt.threads;
    if (std::string m = io::check_memory(scene, io::available_memory_bytes()); !m.empty())
      throw io::SceneError(opt.scene + ": " + m);
    if (opt.mode != "particles" && opt.mode != "water")
      throw io::SceneError("--mode: expected particles or water, got '" + opt.mode + "'");
    if (!opt.camera.empty() && opt.camera.size() != 3)
      throw io::SceneError("--camera: expected yaw_deg,pitch_deg,distance_m");
    if (!opt.tilt.empty() && opt.tilt.size() != 2)
      throw io::SceneError("--tilt: expected x_deg,z_deg");
    if (opt.width < 16 || opt.height < 16 || opt.width > 8192 || opt.height > 8192)
      throw io::SceneError("--size: expected WIDTHxHEIGHT between 16 and 8192");
    App app(opt, scene);
    return app.run();
  } catch (const io::SceneError& e) {
    std::fprintf(stderr, "shizuku view: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "shizuku view: %s: %s\n", opt.scene.c_str(), e.what());
    return kExitBadInput;
  }
}

}  // namespace shizuku::viewer
