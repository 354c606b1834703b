// OpenGL 3.3 core renderer of a World: sky, solids, particles as lit sphere impostors (point
// sprites; the particles that receive interfacial tension in red), or the "water" look,
// screen-space fluid rendering after van der Laan, Green & Sainz (2009). Everything is drawn
// into an offscreen target so windowed and headless (EGL) frames are the same pixels.
#pragma once

#include <epoxy/gl.h>

#include <cstdint>
#include <vector>

#include "../camera.hpp"
#include "../controls.hpp"
#include "shizuku/world.hpp"

namespace shizuku::viewer {

enum class DrawMode { kParticles, kWater };

struct DrawSettings {
  DrawMode mode = DrawMode::kParticles;
  bool show_ift = true;         ///< red particles where kReceivesIft is set
  bool show_boundary = false;   ///< draw the boundary particles too
  float particle_scale = 0.5f;  ///< sprite radius in spacings (particles mode)
  float water_scale = 1.2f;     ///< sprite radius in spacings (water mode)
  float smoothing = 2.0f;       ///< water depth-smoothing width in spacings
  int smoothing_iterations = 2;
  bool cull_buried = true;  ///< skip particles buried under two layers (visibility.hpp)
};

class Renderer {
 public:
  Renderer();  ///< needs a current GL 3.3 core context; throws std::runtime_error
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// (Re)allocates the offscreen targets.
  void resize(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }

  /// Draws the world into the final target (left bound for ImGui to draw on top).
  void draw(const World& world, const OrbitCamera& camera, const Tilt& tilt,
            const DrawSettings& settings);
  /// Binds the final target (for ImGui) with its viewport.
  void bind_final();
  /// Copies the final target to the window's framebuffer.
  void blit_to_window(int window_width, int window_height);
  /// Reads the final target as RGBA8, top row first.
  void read_rgba(std::vector<std::uint8_t>* pixels);
  /// Fluid particles drawn as sprites in the last frame (the ones not buried).
  std::size_t drawn_particles() const { return visible_; }

 private:
  void upload_particles(const World& world, bool cull);
  void draw_spheres(GLuint program, GLuint vao, GLsizei count, float radius, Vec3 color,
                    bool use_flags, const Mat4& model, const Mat4& view, const Mat4& proj,
                    float point_scale);
  void draw_sky(const OrbitCamera& camera);
  void draw_solids(const World& world, const Mat4& model, const Mat4& view, const Mat4& proj);
  void free_targets();

  int width_ = 0, height_ = 0;
  float point_scale_ = 1.0f;
  Vec3 light_world_;
  Vec3 light_eye_;
  Mat3 inv_view_rot_;
  float tan_x_ = 1, tan_y_ = 1;
  float shift_x_ = 0;  ///< the camera's lens shift (OrbitCamera::shift_x)

  GLuint sky_prog_ = 0, solid_prog_ = 0, sphere_lit_prog_ = 0, sphere_depth_prog_ = 0,
         sphere_thick_prog_ = 0, smooth_prog_ = 0, composite_prog_ = 0;
  GLuint empty_vao_ = 0;
  GLuint fluid_vao_ = 0, fluid_vbo_ = 0;
  GLuint boundary_vao_ = 0, boundary_vbo_ = 0;
  GLuint solid_vao_ = 0, solid_vbo_ = 0;
  GLsizei solid_vertices_ = 0;
  std::size_t solid_key_ = 0;
  std::size_t boundary_count_ = 0;
  const void* boundary_owner_ = nullptr;
  std::vector<float> staging_;
  std::size_t visible_ = 0;  ///< the first visible_ particles of the buffer can be seen

  // Targets: final colour + depth; background colour + depth texture; fluid depth ping-pong;
  // thickness.
  GLuint final_fbo_ = 0, final_color_ = 0, final_depth_ = 0;
  GLuint bg_fbo_ = 0, bg_color_ = 0, bg_depth_ = 0;
  GLuint depth_fbo_[2] = {0, 0}, depth_tex_[2] = {0, 0};
  GLuint thick_fbo_ = 0, thick_tex_ = 0;
  GLuint ssf_depth_rb_ = 0;  ///< depth of the half-resolution fluid passes
  int ssf_w_ = 0, ssf_h_ = 0;
};

}  // namespace shizuku::viewer
