// GLSL 3.30 core sources of the viewer's passes.
#pragma once

namespace shizuku::viewer::shaders {

/// Full-screen triangle from gl_VertexID; uv in [0, 1].
inline constexpr const char* kFullscreenVs = R"(#version 330 core
out vec2 v_uv;
void main() {
  vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
  v_uv = p;
  gl_Position = vec4(p * 2.0 - 1.0, 1.0, 1.0);  // on the far plane (the sky is drawn last)
}
)";

/// Sky: a soft studio gradient (shared with the water's reflections through sky()).
inline constexpr const char* kSkyFunction = R"(
vec3 sky(vec3 d) {
  float t = clamp(d.y * 0.5 + 0.5, 0.0, 1.0);
  vec3 low = vec3(0.17, 0.18, 0.20), high = vec3(0.50, 0.53, 0.58);
  return mix(low, high, smoothstep(0.35, 0.95, t));
}
)";

inline constexpr const char* kSkyFs = R"(
in vec2 v_uv;
uniform mat3 u_inv_view_rot;
uniform vec2 u_tan;    // tan(fov/2) * aspect, tan(fov/2)
uniform float u_shift;  // the camera's lens shift in ndc x (OrbitCamera::shift_x)
out vec4 o_color;
void main() {
  vec3 d = normalize(u_inv_view_rot * vec3((v_uv * 2.0 - 1.0 - vec2(u_shift, 0.0)) * u_tan, -1.0));
  vec3 c = sky(d);
  // vignette
  vec2 q = v_uv - 0.5;
  c *= 1.0 - 0.35 * dot(q, q);
  o_color = vec4(c, 1.0);
}
)";

/// Solids: flat-shaded, with a millimetre grid on faces that look along the plate normal.
inline constexpr const char* kSolidVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_nrm;
uniform mat4 u_model, u_view, u_proj;
out vec3 v_plate_pos;
out vec3 v_plate_nrm;
out vec3 v_world_nrm;
void main() {
  v_plate_pos = a_pos;
  v_plate_nrm = a_nrm;
  v_world_nrm = mat3(u_model) * a_nrm;
  gl_Position = u_proj * u_view * u_model * vec4(a_pos, 1.0);
}
)";

inline constexpr const char* kSolidFs = R"(#version 330 core
in vec3 v_plate_pos;
in vec3 v_plate_nrm;
in vec3 v_world_nrm;
uniform vec3 u_light_world;
uniform float u_grid;  // grid cell [m]
out vec4 o_color;
void main() {
  vec3 n = normalize(v_world_nrm);
  float diff = max(dot(n, u_light_world), 0.0);
  vec3 base = vec3(0.62, 0.60, 0.57);
  if (abs(v_plate_nrm.y) > 0.5) {
    vec2 g = v_plate_pos.xz / u_grid;
    vec2 w = fwidth(g);
    vec2 l = smoothstep(vec2(0.0), w * 1.5, abs(fract(g - 0.5) - 0.5));
    float line = 1.0 - min(l.x, l.y);
    base = mix(base, vec3(0.30, 0.30, 0.32), 0.55 * line);
  } else {
    base *= 0.7;
  }
  vec3 c = base * (0.30 + 0.70 * diff);
  o_color = vec4(c, 1.0);
}
)";

/// Sphere impostors as point sprites: a_pos.xyz in the plate frame, a_pos.w the particle flags.
inline constexpr const char* kSphereVs = R"(#version 330 core
layout(location = 0) in vec4 a_pos;
uniform mat4 u_model, u_view, u_proj;
uniform float u_radius;       // [m]
uniform float u_point_scale;  // proj[1][1] * viewport height / 2
uniform vec3 u_color, u_flag_color;
uniform int u_use_flags;
out vec3 v_center;
out vec3 v_color;
void main() {
  vec4 e = u_view * u_model * vec4(a_pos.xyz, 1.0);
  v_center = e.xyz;
  // The sprite sits at the sphere's front point: every depth the fragment shader writes is
  // then farther (depth_greater), which lets the depth test reject hidden sprites early.
  gl_Position = u_proj * vec4(e.xy, e.z + u_radius, 1.0);
  gl_PointSize = max(1.0, 2.0 * u_radius * u_point_scale / max(-e.z, 1e-9));
  bool flagged = u_use_flags != 0 && (int(a_pos.w + 0.5) & 2) != 0;
  v_color = flagged ? u_flag_color : u_color;
}
)";

/// Common head of the sphere fragment shaders: the sphere's eye-space point and depth.
inline constexpr const char* kSphereFsHead = R"(#version 330 core
#extension GL_ARB_conservative_depth : enable
#ifdef GL_ARB_conservative_depth
layout(depth_greater) out float gl_FragDepth;
#endif
in vec3 v_center;
in vec3 v_color;
uniform mat4 u_proj;
uniform float u_radius;
vec3 sphere_normal() {
  vec2 c = gl_PointCoord * 2.0 - 1.0;
  c.y = -c.y;
  float r2 = dot(c, c);
  if (r2 > 1.0) discard;
  return vec3(c, sqrt(1.0 - r2));
}
float write_depth(vec3 p) {
  vec4 clip = u_proj * vec4(p, 1.0);
  gl_FragDepth = clip.z / clip.w * 0.5 + 0.5;
  return -p.z;
}
)";

inline constexpr const char* kSphereLitFs = R"(
uniform vec3 u_light_eye;
out vec4 o_color;
void main() {
  vec3 n = sphere_normal();
  vec3 p = v_center + n * u_radius;
  write_depth(p);
  float diff = max(dot(n, u_light_eye), 0.0);
  vec3 h = normalize(u_light_eye + normalize(-p));
  float spec = pow(max(dot(n, h), 0.0), 48.0);
  float rim = pow(1.0 - n.z, 3.0);
  vec3 c = v_color * (0.22 + 0.78 * diff) + vec3(0.45) * spec + v_color * 0.25 * rim;
  o_color = vec4(c, 1.0);
}
)";

/// Screen-space fluid, pass 1 (van der Laan et al. 2009 §4.1): eye-space depth of the nearest
/// sphere surface, into an R32F target (0 = no fluid).
inline constexpr const char* kSphereDepthFs = R"(
out float o_depth;
void main() {
  vec3 n = sphere_normal();
  o_depth = write_depth(v_center + n * u_radius);
}
)";

/// Pass 2 (§4.4): thickness, additive, the chord of each sphere, depth-tested against solids.
inline constexpr const char* kSphereThicknessFs = R"(
out float o_thickness;
void main() {
  vec3 n = sphere_normal();
  o_thickness = 2.0 * u_radius * n.z;
}
)";

/// Pass 3 (§4.2, a Gaussian in place of curvature flow, with the depth range of Truong &
/// Yuksel's narrow-range filter, i3D 2018): one separable direction; the kernel's width is a
/// fixed size in metres so the smoothing does not depend on zoom. A sample nearer than the
/// range is another surface in front and is left out; one behind it, or no fluid at all,
/// counts as a surface just behind this one (u_clamp_m). Leaving out the fluid's edge instead,
/// as a bilateral filter does, smooths each row or column near a silhouette towards its inside
/// by a different amount, and at the grazing top of a drop those differences are streaks of
/// sky in the mirror.
inline constexpr const char* kSmoothFs = R"(#version 330 core
in vec2 v_uv;
uniform sampler2D u_src;
uniform ivec2 u_axis;        // (1, 0) or (0, 1): the filter direction
uniform float u_px_per_m;    // pixels per metre at unit depth
uniform float u_sigma_m;     // spatial sigma [m]
uniform float u_range_m;     // half-width of the depth range taken as this surface [m]
uniform float u_clamp_m;     // how far behind it what lies beyond the range counts [m]
out float o_depth;
// Every texel within 2 sigma is taken: a strided kernel aliases the creases between spheres
// into a stippled pattern.
void main() {
  ivec2 q = ivec2(gl_FragCoord.xy);
  float d = texelFetch(u_src, q, 0).r;
  if (d <= 0.0) { o_depth = 0.0; return; }
  float sigma = clamp(u_sigma_m * u_px_per_m / d, 0.5, 10.0);
  int taps = int(ceil(2.0 * sigma));
  float sum = d, wsum = 1.0;
  ivec2 last = textureSize(u_src, 0) - 1;  // reads past the window's edge are undefined
  for (int i = -taps; i <= taps; ++i) {
    if (i == 0) continue;
    float x = float(i);
    float s = texelFetch(u_src, clamp(q + u_axis * i, ivec2(0), last), 0).r;
    if (s > 0.0 && s < d - u_range_m) continue;
    if (s <= 0.0 || s > d + u_range_m) s = d + u_clamp_m;
    float w = exp(-0.5 * x * x / (sigma * sigma));
    sum += s * w;
    wsum += w;
  }
  o_depth = sum / wsum;
}
)";

/// Pass 4 (§4.3-4.5): normals from depth, Fresnel mix of refracted background (Beer-Lambert
/// through the thickness) and reflected sky, specular highlight.
inline constexpr const char* kCompositeFs = R"(
in vec2 v_uv;
uniform sampler2D u_depth, u_thickness, u_background;
uniform vec2 u_texel;
uniform vec2 u_ssf_scale;  // fluid-pass resolution / full resolution
uniform vec2 u_tan;
uniform float u_shift;
uniform mat3 u_inv_view_rot;
uniform vec3 u_light_eye;
uniform float u_spacing;
out vec4 o_color;
vec3 eye_pos(vec2 uv, float d) {
  return vec3((uv * 2.0 - 1.0 - vec2(u_shift, 0.0)) * u_tan * d, -d);
}
// Fluid depth at a full-resolution pixel centre, bilinear from exact half-resolution texels
// where all four hold fluid, else the nearest texel (0 = no fluid).
float fluid_depth(vec2 frag) {
  vec2 p = frag * u_ssf_scale - 0.5;
  ivec2 i = ivec2(floor(p));
  vec2 f = p - vec2(i);
  float a = texelFetch(u_depth, i, 0).r, b = texelFetch(u_depth, i + ivec2(1, 0), 0).r;
  float c = texelFetch(u_depth, i + ivec2(0, 1), 0).r, e = texelFetch(u_depth, i + ivec2(1, 1), 0).r;
  if (a > 0.0 && b > 0.0 && c > 0.0 && e > 0.0) return mix(mix(a, b, f.x), mix(c, e, f.x), f.y);
  return f.y < 0.5 ? (f.x < 0.5 ? a : b) : (f.x < 0.5 ? c : e);
}
void main() {
  // Exact texels (texelFetch): llvmpipe's linear filtering has 8-bit weights, and a tiny
  // blend across a steep depth step shows up as a stippled normal.
  ivec2 q = ivec2(gl_FragCoord.xy);
  vec2 fc = vec2(q) + 0.5;
  vec2 uv = fc * u_texel;
  float d = fluid_depth(fc);
  vec3 bg = texelFetch(u_background, q, 0).rgb;
  if (d <= 0.0) { o_color = vec4(bg, 1.0); return; }
  vec3 p = eye_pos(uv, d);
  vec2 tx = vec2(u_texel.x, 0.0), ty = vec2(0.0, u_texel.y);
  float dxp = fluid_depth(fc + vec2(1, 0)), dxm = fluid_depth(fc - vec2(1, 0));
  float dyp = fluid_depth(fc + vec2(0, 1)), dym = fluid_depth(fc - vec2(0, 1));
  vec3 ddx = eye_pos(uv + tx, dxp) - p, ddx2 = p - eye_pos(uv - tx, dxm);
  if (dxp <= 0.0 || (dxm > 0.0 && abs(ddx2.z) < abs(ddx.z))) ddx = ddx2;
  vec3 ddy = eye_pos(uv + ty, dyp) - p, ddy2 = p - eye_pos(uv - ty, dym);
  if (dyp <= 0.0 || (dym > 0.0 && abs(ddy2.z) < abs(ddy.z))) ddy = ddy2;
  vec3 n = normalize(cross(ddx, ddy));
  vec3 v = normalize(-p);
  if (dot(n, v) < 0.0) n = -n;

  float t = texture(u_thickness, uv).r / u_spacing;  // thickness in particle spacings
  vec3 absorb = vec3(0.060, 0.022, 0.010);
  vec3 trans = exp(-absorb * t);
  vec2 ruv = clamp(uv - n.xy * 0.006 * min(t, 12.0), vec2(0.0), vec2(1.0));
  vec3 deep = vec3(0.04, 0.20, 0.32);
  vec3 refr = texture(u_background, ruv).rgb * trans + deep * (1.0 - trans);

  vec3 r = u_inv_view_rot * reflect(-v, n);
  // The sky plus a soft overhead light box, as in a studio photograph of a drop.
  vec3 refl = sky(r) * 1.1 + vec3(1.0) * smoothstep(0.8, 1.0, r.y) * 0.15;
  float F = 0.02 + 0.98 * pow(1.0 - max(dot(n, v), 0.0), 5.0);
  // On the silhouette's last pixel the one-sided differences are unreliable: no mirror there.
  bool rim = dxp <= 0.0 || dxm <= 0.0 || dyp <= 0.0 || dym <= 0.0;
  if (rim) F = min(F, 0.25);
  // Near the silhouette the smoothed depth turns away steeply and its normals streak; the
  // fluid is thin there (a spacing or two), so fade the mirror in with the thickness.
  F *= smoothstep(0.5, 3.0, t);
  vec3 h = normalize(u_light_eye + v);
  float spec = pow(max(dot(n, h), 0.0), 90.0) * 0.9;
  vec3 c = mix(refr, refl, F) + vec3(rim ? 0.0 : spec);
  o_color = vec4(c, 1.0);
}
)";

}  // namespace shizuku::viewer::shaders
