#include "renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "../solid_mesh.hpp"
#include "../visibility.hpp"
#include "shaders.hpp"

namespace shizuku::viewer {

namespace {

GLuint compile(GLenum type, std::initializer_list<const char*> sources) {
  const GLuint s = glCreateShader(type);
  std::vector<const char*> src(sources);
  glShaderSource(s, GLsizei(src.size()), src.data(), nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("shader compile failed: ") + log);
  }
  return s;
}

GLuint link(GLuint vs, GLuint fs) {
  const GLuint p = glCreateProgram();
  glAttachShader(p, vs);
  glAttachShader(p, fs);
  glLinkProgram(p);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("shader link failed: ") + log);
  }
  glDeleteShader(vs);
  glDeleteShader(fs);
  return p;
}

constexpr const char* kVersion = "#version 330 core\n";

GLint loc(GLuint p, const char* name) {
  return glGetUniformLocation(p, name);
}
void set_mat4(GLuint p, const char* name, const Mat4& m) {
  glUniformMatrix4fv(loc(p, name), 1, GL_FALSE, m.m);
}
void set_mat3(GLuint p, const char* name, const Mat3& r) {
  // Mat3 is row-major; GL wants column-major, so transpose on upload.
  glUniformMatrix3fv(loc(p, name), 1, GL_TRUE, &r.m[0][0]);
}
void set_vec3(GLuint p, const char* name, Vec3 v) {
  glUniform3f(loc(p, name), v.x, v.y, v.z);
}

GLuint make_texture(GLint internal, GLenum format, GLenum type, int w, int h) {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexImage2D(GL_TEXTURE_2D, 0, internal, w, h, 0, format, type, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return t;
}

GLuint make_fbo(GLuint color, GLuint depth_tex, GLuint depth_rb) {
  GLuint f = 0;
  glGenFramebuffers(1, &f);
  glBindFramebuffer(GL_FRAMEBUFFER, f);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color, 0);
  if (depth_tex)
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth_tex, 0);
  if (depth_rb)
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("framebuffer incomplete");
  return f;
}

}  // namespace

Renderer::Renderer() {
  using namespace shaders;
  auto fullscreen = [] { return compile(GL_VERTEX_SHADER, {kFullscreenVs}); };
  sky_prog_ = link(fullscreen(), compile(GL_FRAGMENT_SHADER, {kVersion, kSkyFunction, kSkyFs}));
  solid_prog_ =
      link(compile(GL_VERTEX_SHADER, {kSolidVs}), compile(GL_FRAGMENT_SHADER, {kSolidFs}));
  auto sphere_vs = [] { return compile(GL_VERTEX_SHADER, {kSphereVs}); };
  sphere_lit_prog_ = link(sphere_vs(), compile(GL_FRAGMENT_SHADER, {kSphereFsHead, kSphereLitFs}));
  sphere_depth_prog_ =
      link(sphere_vs(), compile(GL_FRAGMENT_SHADER, {kSphereFsHead, kSphereDepthFs}));
  sphere_thick_prog_ =
      link(sphere_vs(), compile(GL_FRAGMENT_SHADER, {kSphereFsHead, kSphereThicknessFs}));
  smooth_prog_ = link(fullscreen(), compile(GL_FRAGMENT_SHADER, {kSmoothFs}));
  composite_prog_ =
      link(fullscreen(), compile(GL_FRAGMENT_SHADER, {kVersion, kSkyFunction, kCompositeFs}));

  glGenVertexArrays(1, &empty_vao_);
  auto make_points = [](GLuint* vao, GLuint* vbo) {
    glGenVertexArrays(1, vao);
    glGenBuffers(1, vbo);
    glBindVertexArray(*vao);
    glBindBuffer(GL_ARRAY_BUFFER, *vbo);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, 4 * sizeof(float), nullptr);
  };
  make_points(&fluid_vao_, &fluid_vbo_);
  make_points(&boundary_vao_, &boundary_vbo_);
  glGenVertexArrays(1, &solid_vao_);
  glGenBuffers(1, &solid_vbo_);
  glBindVertexArray(solid_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, solid_vbo_);
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(SolidVertex), nullptr);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(SolidVertex),
                        reinterpret_cast<void*>(sizeof(Vec3)));
  glBindVertexArray(0);
  glEnable(GL_PROGRAM_POINT_SIZE);
  light_world_ = normalized(Vec3{-0.45f, 1.0f, 0.55f});
}

Renderer::~Renderer() {
  free_targets();
  for (GLuint p : {sky_prog_, solid_prog_, sphere_lit_prog_, sphere_depth_prog_, sphere_thick_prog_,
                   smooth_prog_, composite_prog_})
    glDeleteProgram(p);
  GLuint vaos[] = {empty_vao_, fluid_vao_, boundary_vao_, solid_vao_};
  glDeleteVertexArrays(4, vaos);
  GLuint bufs[] = {fluid_vbo_, boundary_vbo_, solid_vbo_};
  glDeleteBuffers(3, bufs);
}

void Renderer::free_targets() {
  GLuint fbos[] = {final_fbo_, bg_fbo_, depth_fbo_[0], depth_fbo_[1], thick_fbo_};
  glDeleteFramebuffers(5, fbos);
  GLuint texs[] = {final_color_, bg_color_, bg_depth_, depth_tex_[0], depth_tex_[1], thick_tex_};
  glDeleteTextures(6, texs);
  glDeleteRenderbuffers(1, &final_depth_);
  glDeleteRenderbuffers(1, &ssf_depth_rb_);
  final_fbo_ = bg_fbo_ = depth_fbo_[0] = depth_fbo_[1] = thick_fbo_ = 0;
}

void Renderer::resize(int width, int height) {
  if (width == width_ && height == height_) return;
  free_targets();
  width_ = width;
  height_ = height;
  final_color_ = make_texture(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, width, height);
  glGenRenderbuffers(1, &final_depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, final_depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  final_fbo_ = make_fbo(final_color_, 0, final_depth_);

  bg_color_ = make_texture(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, width, height);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  bg_depth_ =
      make_texture(GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, width, height);
  bg_fbo_ = make_fbo(bg_color_, bg_depth_, 0);
  // The fluid passes run at half resolution: the smoothing kernel then spans half as many
  // pixels and can sample every one of them (a strided kernel aliases the creases between
  // spheres into a stippled pattern), at a quarter of the cost on a software rasteriser.
  ssf_w_ = (width + 1) / 2;
  ssf_h_ = (height + 1) / 2;
  glGenRenderbuffers(1, &ssf_depth_rb_);
  glBindRenderbuffer(GL_RENDERBUFFER, ssf_depth_rb_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, ssf_w_, ssf_h_);
  for (int i = 0; i < 2; ++i) {
    depth_tex_[i] = make_texture(GL_R32F, GL_RED, GL_FLOAT, ssf_w_, ssf_h_);
    depth_fbo_[i] = make_fbo(depth_tex_[i], 0, i == 0 ? ssf_depth_rb_ : 0);
  }
  thick_tex_ = make_texture(GL_R16F, GL_RED, GL_HALF_FLOAT, ssf_w_, ssf_h_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  thick_fbo_ = make_fbo(thick_tex_, 0, ssf_depth_rb_);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void Renderer::upload_particles(const World& world, bool cull) {
  visible_ = pack_visible_first(world.fluid(), cull, &staging_);
  glBindBuffer(GL_ARRAY_BUFFER, fluid_vbo_);
  // Orphan, then fill: no stall on the previous frame's buffer.
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(staging_.size() * sizeof(float)), nullptr,
               GL_STREAM_DRAW);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(staging_.size() * sizeof(float)), staging_.data(),
               GL_STREAM_DRAW);

  const BoundaryParticles& b = world.boundary();
  if (boundary_owner_ != &b || boundary_count_ != b.size()) {
    std::vector<float> bs(4 * b.size());
    for (std::size_t i = 0; i < b.size(); ++i) {
      bs[4 * i] = b.x[i];
      bs[4 * i + 1] = b.y[i];
      bs[4 * i + 2] = b.z[i];
      bs[4 * i + 3] = 0;
    }
    glBindBuffer(GL_ARRAY_BUFFER, boundary_vbo_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(bs.size() * sizeof(float)), bs.data(), GL_STATIC_DRAW);
    std::vector<SolidVertex> tris;
    for (const SolidConfig& s : world.scene().solids) {
      const auto t = solid_triangles(s);
      tris.insert(tris.end(), t.begin(), t.end());
    }
    glBindBuffer(GL_ARRAY_BUFFER, solid_vbo_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(tris.size() * sizeof(SolidVertex)), tris.data(),
                 GL_STATIC_DRAW);
    solid_vertices_ = GLsizei(tris.size());
    boundary_owner_ = &b;
    boundary_count_ = b.size();
  }
}

void Renderer::draw_sky(const OrbitCamera&) {
  // Drawn after the opaque geometry, on the far plane: only uncovered pixels are shaded.
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glUseProgram(sky_prog_);
  set_mat3(sky_prog_, "u_inv_view_rot", inv_view_rot_);
  glUniform2f(loc(sky_prog_, "u_tan"), tan_x_, tan_y_);
  glUniform1f(loc(sky_prog_, "u_shift"), shift_x_);
  glBindVertexArray(empty_vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
}

void Renderer::draw_solids(const World& world, const Mat4& model, const Mat4& view,
                           const Mat4& proj) {
  glUseProgram(solid_prog_);
  set_mat4(solid_prog_, "u_model", model);
  set_mat4(solid_prog_, "u_view", view);
  set_mat4(solid_prog_, "u_proj", proj);
  set_vec3(solid_prog_, "u_light_world", light_world_);
  // 1 mm grid for millimetre drops; scales with the particle spacing for other scenes.
  const float s = world.constants().spacing;
  glUniform1f(loc(solid_prog_, "u_grid"), std::pow(10.0f, std::round(std::log10(5.0f * s))));
  glBindVertexArray(solid_vao_);
  glDrawArrays(GL_TRIANGLES, 0, solid_vertices_);
}

void Renderer::draw_spheres(GLuint program, GLuint vao, GLsizei count, float radius, Vec3 color,
                            bool use_flags, const Mat4& model, const Mat4& view, const Mat4& proj,
                            float point_scale) {
  glUseProgram(program);
  set_mat4(program, "u_model", model);
  set_mat4(program, "u_view", view);
  set_mat4(program, "u_proj", proj);
  glUniform1f(loc(program, "u_radius"), radius);
  glUniform1f(loc(program, "u_point_scale"), point_scale);
  set_vec3(program, "u_color", color);
  set_vec3(program, "u_flag_color", {0.92f, 0.10f, 0.08f});
  glUniform1i(loc(program, "u_use_flags"), use_flags ? 1 : 0);
  set_vec3(program, "u_light_eye", light_eye_);
  glBindVertexArray(vao);
  glDrawArrays(GL_POINTS, 0, count);
}

void Renderer::draw(const World& world, const OrbitCamera& camera, const Tilt& tilt,
                    const DrawSettings& st) {
  upload_particles(world, st.cull_buried);
  const float aspect = float(width_) / float(height_);
  const Mat4 model = mat4_from(plate_rotation(tilt));
  const Mat4 view = camera.view();
  const Mat4 proj = camera.projection(aspect);
  point_scale_ = proj.at(1, 1) * 0.5f * float(height_);
  tan_y_ = std::tan(0.5f * camera.fovy);
  tan_x_ = tan_y_ * aspect;
  shift_x_ = camera.shift_x;
  Mat3 view_rot;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) view_rot.m[i][j] = view.at(i, j);
  inv_view_rot_ = transpose(view_rot);
  light_eye_ = normalized(view_rot * light_world_);

  const float s = world.constants().spacing;
  const GLsizei n = GLsizei(world.fluid().size());
  const GLsizei visible = GLsizei(visible_);  // sprites that can show; thickness needs all n
  const Vec3 blue{0.22f, 0.50f, 0.92f};

  glViewport(0, 0, width_, height_);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  glBindFramebuffer(GL_FRAMEBUFFER, st.mode == DrawMode::kWater ? bg_fbo_ : final_fbo_);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  draw_solids(world, model, view, proj);
  if (st.show_boundary)
    draw_spheres(sphere_lit_prog_, boundary_vao_, GLsizei(boundary_count_),
                 0.35f * world.constants().boundary_spacing, {0.55f, 0.55f, 0.52f}, false, model,
                 view, proj, point_scale_);
  if (st.mode == DrawMode::kParticles) {
    draw_spheres(sphere_lit_prog_, fluid_vao_, visible, st.particle_scale * s, blue, st.show_ift,
                 model, view, proj, point_scale_);
    draw_sky(camera);
    return;
  }
  draw_sky(camera);

  const float radius = st.water_scale * s;
  // The full-screen passes run only on the fluid's screen rectangle (scissor): llvmpipe pays
  // for every pixel of a pass whatever the shader's early exits.
  const float half_scale = point_scale_ * float(ssf_h_) / float(height_);
  int rx0 = ssf_w_, ry0 = ssf_h_, rx1 = 0, ry1 = 0;
  {
    const Mat4 mvp = proj * view * model;
    const FluidParticles& f = world.fluid();
    float pad_m = radius + 3.0f * st.smoothing * s;
    for (std::size_t i = 0; i < f.size(); ++i) {
      const Vec4 c = transform(mvp, {f.x[i], f.y[i], f.z[i]});
      if (c.w <= 1e-12f) {  // behind the eye: give up on the rectangle
        rx0 = ry0 = 0;
        rx1 = ssf_w_;
        ry1 = ssf_h_;
        break;
      }
      const float px = (c.x / c.w * 0.5f + 0.5f) * float(ssf_w_);
      const float py = (c.y / c.w * 0.5f + 0.5f) * float(ssf_h_);
      const float pad = pad_m * half_scale / c.w + 2.0f;
      rx0 = std::min(rx0, int(px - pad));
      ry0 = std::min(ry0, int(py - pad));
      rx1 = std::max(rx1, int(px + pad) + 1);
      ry1 = std::max(ry1, int(py + pad) + 1);
    }
    rx0 = std::clamp(rx0, 0, ssf_w_);
    ry0 = std::clamp(ry0, 0, ssf_h_);
    rx1 = std::clamp(rx1, rx0, ssf_w_);
    ry1 = std::clamp(ry1, ry0, ssf_h_);
  }
  // The background goes to the final target whole; the water is composited on the rectangle.
  glBindFramebuffer(GL_READ_FRAMEBUFFER, bg_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, final_fbo_);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  if (rx1 <= rx0 || ry1 <= ry0) return;
  // The solids' depth, halved, so the fluid hides behind them.
  glBindFramebuffer(GL_READ_FRAMEBUFFER, bg_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, thick_fbo_);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, ssf_w_, ssf_h_, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  glViewport(0, 0, ssf_w_, ssf_h_);
  glEnable(GL_SCISSOR_TEST);
  glScissor(rx0, ry0, rx1 - rx0, ry1 - ry0);
  // Thickness: additive, tested against the solids' depth but not writing it.
  glBindFramebuffer(GL_FRAMEBUFFER, thick_fbo_);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glDepthMask(GL_FALSE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  draw_spheres(sphere_thick_prog_, fluid_vao_, n, radius, blue, false, model, view, proj,
               half_scale);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  // Nearest surface depth, into the solids' depth buffer (no longer needed afterwards).
  glBindFramebuffer(GL_FRAMEBUFFER, depth_fbo_[0]);
  glClear(GL_COLOR_BUFFER_BIT);
  draw_spheres(sphere_depth_prog_, fluid_vao_, visible, radius, blue, false, model, view, proj,
               half_scale);
  // Narrow-range smoothing, separable, ping-pong 0 -> 1 -> 0.
  glDisable(GL_DEPTH_TEST);
  glUseProgram(smooth_prog_);
  glUniform1f(loc(smooth_prog_, "u_px_per_m"), half_scale);
  glUniform1f(loc(smooth_prog_, "u_sigma_m"), st.smoothing * s);
  // Within 6 spacings the depth is this surface; beyond, it is pushed one sprite radius back.
  glUniform1f(loc(smooth_prog_, "u_range_m"), 6.0f * s);
  glUniform1f(loc(smooth_prog_, "u_clamp_m"), radius);
  glUniform1i(loc(smooth_prog_, "u_src"), 0);
  glActiveTexture(GL_TEXTURE0);
  glBindVertexArray(empty_vao_);
  for (int it = 0; it < st.smoothing_iterations; ++it) {
    for (int pass = 0; pass < 2; ++pass) {
      glBindFramebuffer(GL_FRAMEBUFFER, depth_fbo_[1 - pass]);
      glBindTexture(GL_TEXTURE_2D, depth_tex_[pass]);
      glUniform2i(loc(smooth_prog_, "u_axis"), pass == 0 ? 1 : 0, pass == 0 ? 0 : 1);
      glDrawArrays(GL_TRIANGLES, 0, 3);
    }
  }
  // Composite onto the background, at full resolution.
  glBindFramebuffer(GL_FRAMEBUFFER, final_fbo_);
  glViewport(0, 0, width_, height_);
  glScissor(2 * rx0, 2 * ry0, 2 * (rx1 - rx0), 2 * (ry1 - ry0));
  glUseProgram(composite_prog_);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, depth_tex_[0]);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, thick_tex_);
  glActiveTexture(GL_TEXTURE2);
  glBindTexture(GL_TEXTURE_2D, bg_color_);
  glActiveTexture(GL_TEXTURE0);
  glUniform1i(loc(composite_prog_, "u_depth"), 0);
  glUniform1i(loc(composite_prog_, "u_thickness"), 1);
  glUniform1i(loc(composite_prog_, "u_background"), 2);
  glUniform2f(loc(composite_prog_, "u_texel"), 1.0f / float(width_), 1.0f / float(height_));
  glUniform2f(loc(composite_prog_, "u_ssf_scale"), float(ssf_w_) / float(width_),
              float(ssf_h_) / float(height_));
  glUniform2f(loc(composite_prog_, "u_tan"), tan_x_, tan_y_);
  glUniform1f(loc(composite_prog_, "u_shift"), shift_x_);
  set_mat3(composite_prog_, "u_inv_view_rot", inv_view_rot_);
  set_vec3(composite_prog_, "u_light_eye", light_eye_);
  glUniform1f(loc(composite_prog_, "u_spacing"), s);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_SCISSOR_TEST);
}

void Renderer::bind_final() {
  glBindFramebuffer(GL_FRAMEBUFFER, final_fbo_);
  glViewport(0, 0, width_, height_);
}

void Renderer::blit_to_window(int window_width, int window_height) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, final_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, window_width, window_height, GL_COLOR_BUFFER_BIT,
                    GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void Renderer::read_rgba(std::vector<std::uint8_t>* pixels) {
  const std::size_t row = std::size_t(width_) * 4;
  std::vector<std::uint8_t> raw(row * std::size_t(height_));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, final_fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
  pixels->resize(raw.size());
  for (int y = 0; y < height_; ++y)  // GL's first row is the bottom one
    std::memcpy(pixels->data() + std::size_t(y) * row,
                raw.data() + std::size_t(height_ - 1 - y) * row, row);
}

}  // namespace shizuku::viewer
