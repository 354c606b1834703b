// POV-Ray scene export (docs/exports.md).
//
// Blob. POV-Ray's blob component of radius R and strength 1 adds (1 - r^2/R^2)^2 to a field;
// the surface is where the sum reaches the threshold. On a particle lattice of spacing s the
// interior sum is about (1/s^3) * integral (1 - r^2/R^2)^2 dV = (32 pi / 105) (R/s)^3, so a
// threshold of half that puts the surface half a spacing beyond the outer layer, where the
// fluid's volume ends (the same rule as the surface mesh's iso level 1/2).

#include "shizuku/io/pov_writer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "shizuku/io/results.hpp"
#include "shizuku/io/surface_mesh.hpp"
#include "shizuku/measure.hpp"

namespace shizuku::io {
namespace {

constexpr double kMm = 1000.0;        // POV units per metre
constexpr double kFovDeg = 32.0;      // horizontal field of view
constexpr double kLabelDepth = 0.45;  // caption plane, as a fraction of the camera distance
constexpr double kFramedShare = 0.1;  // drops framed: at least this share of the largest one

struct P3 {
  double x = 0, y = 0, z = 0;
};

/// Scene point [m] -> POV point [mm], z mirrored (right- to left-handed).
P3 pov(Vec3 p) {
  return {kMm * p.x, kMm * p.y, -kMm * p.z};
}

std::string vec(P3 p) {
  char b[96];
  std::snprintf(b, sizeof b, "<%.5f, %.5f, %.5f>", p.x, p.y, p.z);
  return b;
}

std::string num(double v) {
  char b[48];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

/// The solid's surface as triangles in scene coordinates, tilted as the core samples it
/// (src/core/solids.cpp: rotation about the solid's centre; a plane's point stays put).
std::vector<Triangle> solid_triangles(const SolidConfig& sd) {
  const Mat3 r = rotation_xyz_deg(sd.tilt_deg);
  std::vector<Triangle> tris;
  if (sd.shape == SolidShape::kBox) {
    const Vec3 c = solid_centre(sd);
    Vec3 v[8];
    for (int i = 0; i < 8; ++i) {
      const Vec3 p{(i & 1) ? sd.max.x : sd.min.x, (i & 2) ? sd.max.y : sd.min.y,
                   (i & 4) ? sd.max.z : sd.min.z};
      v[i] = c + r * (p - c);
    }
    static constexpr int kFaces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                                         {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
    for (const auto& f : kFaces) {
      tris.push_back({v[f[0]], v[f[1]], v[f[2]]});
      tris.push_back({v[f[0]], v[f[2]], v[f[3]]});
    }
  } else if (sd.shape == SolidShape::kPlane) {
    const Vec3 n = r * normalized(sd.normal);
    const Vec3 helper = std::fabs(n.y) < 0.9f ? Vec3{0, 1, 0} : Vec3{1, 0, 0};
    const Vec3 t1 = normalized(cross(helper, n)) * sd.half_size;
    const Vec3 t2 = normalized(cross(n, t1)) * sd.half_size;
    const Vec3 p = sd.point;
    tris.push_back({p - t1 - t2, p + t1 - t2, p + t1 + t2});
    tris.push_back({p - t1 - t2, p + t1 + t2, p - t1 + t2});
  } else {
    const Vec3 c = solid_centre(sd);
    for (const Triangle& t : sd.triangles)
      tris.push_back({c + r * (t.a - c), c + r * (t.b - c), c + r * (t.c - c)});
  }
  return tris;
}

/// `text` for a `//` comment: a control character (a newline in a scene's name) would end the
/// comment and make the rest POV-Ray code.
std::string comment_text(std::string text) {
  for (char& c : text)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  return text;
}

std::string mesh2(const std::vector<P3>& vertices, const std::vector<P3>& normals,
                  const std::vector<std::uint32_t>& faces, const std::string& body) {
  std::string out = "mesh2 {\n  vertex_vectors { " + std::to_string(vertices.size());
  for (const P3& v : vertices) out += ",\n    " + vec(v);
  out += " }\n";
  if (!normals.empty()) {
    out += "  normal_vectors { " + std::to_string(normals.size());
    for (const P3& n : normals) out += ",\n    " + vec(n);
    out += " }\n";
  }
  out += "  face_indices { " + std::to_string(faces.size() / 3);
  for (std::size_t t = 0; t < faces.size(); t += 3)
    out += ",\n    <" + std::to_string(faces[t]) + ", " + std::to_string(faces[t + 1]) + ", " +
           std::to_string(faces[t + 2]) + ">";
  out += " }\n" + body + "}\n";
  return out;
}

}  // namespace

std::string pov_scene(const SceneConfig& scene, const FluidParticles& f, float spacing, double time,
                      const PovOptions& o) {
  const std::size_t n = f.size();
  const double s = spacing;

  // --- framing: centroid, extent and volume-equivalent radius of the drops ---
  // The drops are the connected ones of at least kFramedShare of the largest one's particles,
  // and each one's extent about its own centroid is read from its second moments (2 rms per
  // axis, a flat disc's radius), not from its outermost particle: spray, and a trail of
  // particles a sliding drop leaves behind, are drawn but do not widen the frame.
  const std::vector<int> label = label_drops(f.x.data(), f.y.data(), f.z.data(), n, spacing);
  struct Moments {
    double count = 0;
    std::array<double, 3> sum{}, sum2{};
  };
  std::vector<Moments> drops;
  for (std::size_t i = 0; i < n; ++i) {
    if (label[i] < 0) continue;
    const std::size_t d = std::size_t(label[i]);
    if (d >= drops.size()) drops.resize(d + 1);
    const std::array<double, 3> p{f.x[i], f.y[i], f.z[i]};
    drops[d].count += 1;
    for (int a = 0; a < 3; ++a) drops[d].sum[a] += p[a], drops[d].sum2[a] += p[a] * p[a];
  }
  while (!drops.empty() && drops.back().count < kFramedShare * drops.front().count)
    drops.pop_back();  // numbered by size: the rest are smaller still
  Vec3 centre{0, 0, 0}, lo{0, 0, 0}, hi{0, 0, 0};
  double n_framed = 0;
  for (const Moments& d : drops) n_framed += d.count;
  if (n_framed > 0) {
    std::array<double, 3> c{};
    for (const Moments& d : drops)
      for (int a = 0; a < 3; ++a) c[a] += d.sum[a] / n_framed;
    centre = {float(c[0]), float(c[1]), float(c[2])};
    bool first = true;
    for (std::size_t i = 0; i < n; ++i) {
      if (label[i] < 0 || std::size_t(label[i]) >= drops.size()) continue;
      const Vec3 p{f.x[i], f.y[i], f.z[i]};
      if (first) lo = hi = p, first = false;
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
  }
  const double r_eq = std::cbrt(3.0 * n_framed * s * s * s / (4.0 * std::numbers::pi));
  double half = o.frame_half_width;
  if (!(half > 0)) {
    double extent = 0;
    for (const Moments& d : drops)
      for (int a : {0, 2}) {
        const double mean = d.sum[a] / d.count;
        const double var = std::max(0.0, d.sum2[a] / d.count - mean * mean);
        const double c = a == 0 ? centre.x : centre.z;
        extent = std::max(extent, std::fabs(mean - c) + 2.0 * std::sqrt(var));
      }
    half = std::max({1.8 * r_eq, 1.2 * (extent + 0.5 * s), 2.0 * s});
  }
  const double el = o.elevation_deg * std::numbers::pi / 180.0;
  const double az = o.azimuth_deg * std::numbers::pi / 180.0;
  const double distance = half / std::tan(0.5 * kFovDeg * std::numbers::pi / 180.0);
  const Vec3 look{centre.x, 0.5f * (lo.y + hi.y), centre.z};
  const Vec3 eye = look + Vec3{float(std::sin(az) * std::cos(el)), float(std::sin(el)),
                               float(std::cos(az) * std::cos(el))} *
                              float(distance);
  const P3 L = pov(eye), A = pov(look);
  // Camera basis in POV coordinates (for the caption): forward, right, up.
  P3 fw{A.x - L.x, A.y - L.y, A.z - L.z};
  const double fl = std::sqrt(fw.x * fw.x + fw.y * fw.y + fw.z * fw.z);
  fw = {fw.x / fl, fw.y / fl, fw.z / fl};
  P3 rt{fw.z, 0, -fw.x};  // cross(y, forward)
  const double rl = std::sqrt(rt.x * rt.x + rt.z * rt.z);
  rt = {rt.x / rl, 0, rt.z / rl};
  const P3 up{fw.y * rt.z - fw.z * rt.y, fw.z * rt.x - fw.x * rt.z, fw.x * rt.y - fw.y * rt.x};

  const double E = kMm * half;  // framed half-width [mm]
  const double check = kMm * 2.0 * s;

  std::string out;
  out.reserve(256 + n * 48);
  out += "// Shizuku frame: scene \"" + comment_text(scene.name) + "\", t = " + num(time) + " s, " +
         std::to_string(n) + " fluid particles, spacing " + num(s) +
         " m. 1 unit = 1 mm; POV z = -scene z.\n";
  out += "// Render: povray +I<this file> +W640 +H480 +Q9 +A0.3\n#version 3.7;\n";
  out += "global_settings { assumed_gamma 1.0 max_trace_level 16 }\n";
  out += "#ifndef (Shizuku_Show_Ift) #declare Shizuku_Show_Ift = 0; #end\n";
  out += "#declare Shizuku_Time = " + num(time) + ";\n\n";
  out += "camera { perspective location " + vec(L) + " look_at " + vec(A) +
         "\n         right x * image_width / image_height up y angle " + num(kFovDeg) + " }\n";
  // Key light: an area light above, in front and to the left; a weak shadowless fill.
  const P3 key = pov(look + Vec3{-1.5f, 4.0f, 2.5f} * float(half));
  out += "light_source { " + vec(key) + " color rgb 1.0\n  area_light <" + num(1.5 * E) +
         ", 0, 0>, <0, 0, " + num(1.5 * E) + ">, 3, 3 adaptive 0 circular orient }\n";
  out += "light_source { " + vec(L) + " color rgb 0.25 shadowless }\n";
  out +=
      "sky_sphere { pigment { gradient y color_map { [0 rgb <0.92, 0.94, 0.97>] "
      "[0.5 rgb <0.55, 0.68, 0.88>] [1 rgb <0.30, 0.45, 0.75>] } } }\n\n";

  out +=
      "#declare Shizuku_Water = material {\n"
      "  texture { pigment { rgbf <0.97, 0.99, 1.0, 0.97> }\n"
      "            finish { ambient 0 diffuse 0.03 specular 0.7 roughness 0.002\n"
      "                     reflection { 0.02, 1.0 fresnel on } conserve_energy } }\n"
      "  interior { ior 1.33 fade_distance " +
      num(4 * E) + " fade_power 1001 fade_color <0.75, 0.9, 1.0> } }\n";
  out +=
      "#declare Shizuku_Solid = texture { pigment { checker rgb <0.93, 0.92, 0.88>, "
      "rgb <0.62, 0.64, 0.68> scale " +
      num(check) + " translate <0, " + num(0.37 * check) +
      ", 0> }\n  finish { ambient 0.05 diffuse 0.8 specular 0.1 } }\n\n";

  // --- fluid ---
  if (n > 0 && o.fluid == PovOptions::Fluid::kBlob) {
    const double radius = o.radius * s;
    const double rs = o.radius;  // R / s
    const double threshold = 0.5 * 32.0 * std::numbers::pi / 105.0 * rs * rs * rs;
    out += "// " + std::to_string(n) + " components of radius " + num(o.radius) +
           " s; threshold = half the interior field (32 pi/105 (R/s)^3)\n";
    out += "blob { threshold " + num(threshold) + "\n";
    const std::string rad = ", " + num(kMm * radius) + ", 1 }\n";
    for (std::size_t i = 0; i < n; ++i)
      out += "  sphere { " + vec(pov({f.x[i], f.y[i], f.z[i]})) + rad;
    out += "  material { Shizuku_Water } }\n\n";
  } else if (n > 0) {
    SurfaceMeshOptions mo;
    mo.spacing = spacing;
    mo.radius = o.radius;
    mo.walls = o.walls;
    const TriangleMesh m = reconstruct_surface(f, mo);
    std::vector<P3> v(m.vertex_count()), nv(m.normals.size() / 3);
    for (std::size_t i = 0; i < v.size(); ++i)
      v[i] = pov({m.vertices[3 * i], m.vertices[3 * i + 1], m.vertices[3 * i + 2]});
    for (std::size_t i = 0; i < nv.size(); ++i)
      nv[i] = {m.normals[3 * i], m.normals[3 * i + 1], -double(m.normals[3 * i + 2])};
    out += "// surface mesh: marching tetrahedra over the colour field (docs/exports.md)\n";
    out += mesh2(v, nv, m.triangles, "  inside_vector <0, 0, 1>\n  material { Shizuku_Water }\n");
    out += "\n";
  }

  // --- solids ---
  for (const SolidConfig& sd : scene.solids) {
    const std::vector<Triangle> tris = solid_triangles(sd);
    if (tris.empty()) continue;
    std::vector<P3> v;
    std::vector<std::uint32_t> faces;
    for (const Triangle& t : tris)
      for (Vec3 p : {t.a, t.b, t.c}) {
        faces.push_back(std::uint32_t(v.size()));
        v.push_back(pov(p));
      }
    out += "// solid \"" + comment_text(sd.name) + "\"\n";
    out += mesh2(v, {}, faces, "  texture { Shizuku_Solid }\n");
  }

  // --- the particles that receive interfacial tension (the paper's red particles) ---
  std::string ift;
  for (std::size_t i = 0; i < n && i < f.flags.size(); ++i)
    if (f.flags[i] & kReceivesIft)
      ift +=
          "  sphere { " + vec(pov({f.x[i], f.y[i], f.z[i]})) + ", " + num(0.3 * kMm * s) + " }\n";
  if (!ift.empty())
    out += "\n#if (Shizuku_Show_Ift)\nunion {\n" + ift +
           "  pigment { rgb <0.9, 0.08, 0.05> } finish { ambient 0.3 diffuse 0.7 } no_shadow }\n"
           "#end\n";

  // --- caption, in a plane in front of the camera ---
  const double depth = kLabelDepth * kMm * distance;
  const P3 t{L.x + depth * fw.x, L.y + depth * fw.y, L.z + depth * fw.z};
  out += "\n#ifdef (Shizuku_Label)\n";
  out += "#local Shizuku_W = " + num(depth) + " * tan(radians(" + num(0.5 * kFovDeg) + "));\n";
  out += "#local Shizuku_H = Shizuku_W * image_height / image_width;\n";
  out +=
      "text { ttf \"timrom.ttf\" Shizuku_Label 0.001, 0\n"
      "  pigment { rgb <0.05, 0.05, 0.12> } finish { ambient 1 diffuse 0 }\n"
      "  no_shadow no_reflection\n"
      "  scale 0.14 * Shizuku_H translate <-0.95 * Shizuku_W, 0.80 * Shizuku_H, 0>\n"
      "  matrix <" +
      num(rt.x) + ", " + num(rt.y) + ", " + num(rt.z) + ", " + num(up.x) + ", " + num(up.y) + ", " +
      num(up.z) + ", " + num(fw.x) + ", " + num(fw.y) + ", " + num(fw.z) + ", " + num(t.x) + ", " +
      num(t.y) + ", " + num(t.z) + "> }\n#end\n";
  return out;
}

void write_pov(const std::string& path, const SceneConfig& scene, const FluidParticles& f,
               float spacing, double time, const PovOptions& options) {
  write_file_atomic(path, pov_scene(scene, f, spacing, time, options));
}

}  // namespace shizuku::io
