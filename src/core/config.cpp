#include "shizuku/config.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "shizuku/calibration.hpp"

namespace shizuku {

float sphere_radius_in_spacings(int particles) {
  return std::cbrt(3.0f * float(particles) / (4.0f * std::numbers::pi_v<float>));
}

float equivalent_radius(const DropConfig& d, float spacing) {
  return d.particles > 0 ? spacing * sphere_radius_in_spacings(d.particles) : d.radius;
}

Mat3 rotation_xyz_deg(Vec3 a) {
  const float k = std::numbers::pi_v<float> / 180.0f;
  const float cx = std::cos(a.x * k), sx = std::sin(a.x * k);
  const float cy = std::cos(a.y * k), sy = std::sin(a.y * k);
  const float cz = std::cos(a.z * k), sz = std::sin(a.z * k);
  Mat3 rx, ry, rz;
  rx.m[1][1] = cx;
  rx.m[1][2] = -sx;
  rx.m[2][1] = sx;
  rx.m[2][2] = cx;
  ry.m[0][0] = cy;
  ry.m[0][2] = sy;
  ry.m[2][0] = -sy;
  ry.m[2][2] = cy;
  rz.m[0][0] = cz;
  rz.m[0][1] = -sz;
  rz.m[1][0] = sz;
  rz.m[1][1] = cz;
  // x first, then y, then z: v' = Rz Ry Rx v
  return rz * (ry * rx);
}

namespace {

bool finite(Vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

std::string num(float v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string vec(Vec3 v) {
  std::ostringstream s;
  s << '[' << v.x << ", " << v.y << ", " << v.z << ']';
  return s.str();
}

}  // namespace

const char* liquid_name(LiquidModel liquid) {
  switch (liquid) {
    case LiquidModel::kCohesive:
      return "cohesive";
    case LiquidModel::kRelaxing:
      return "relaxing";
    case LiquidModel::kLongRange:
      return "long_range";
  }
  return "cohesive";
}

bool parse_liquid(std::string_view name, LiquidModel* out) {
  for (LiquidModel l : {LiquidModel::kCohesive, LiquidModel::kRelaxing, LiquidModel::kLongRange})
    if (name == liquid_name(l)) {
      *out = l;
      return true;
    }
  return false;
}

float raw_wetting_value(const WettingConfig& w, std::string_view key) {
  if (key == "k_ift") return w.k_ift;
  if (key == "c") return w.c;
  if (key == "beta") return w.beta;
  if (key == "colour") return w.colour;
  if (key == "k_ca") return w.k_ca;
  return std::numeric_limits<float>::quiet_NaN();
}

SceneConfig resized_bench_scene(const SceneConfig& base, int particles) {
  SceneConfig sc = base;
  const float s = sc.simulation.particle_spacing;
  const float r = s * sphere_radius_in_spacings(particles);
  sc.drops.resize(1);
  sc.drops[0].particles = particles;
  sc.drops[0].center = {0, r + s, 0};
  if (!sc.solids.empty()) {
    const float half = std::max(3.0f * r, 10.0f * s);
    sc.solids[0].shape = SolidShape::kBox;
    sc.solids[0].min = {-half, -2 * s, -half};
    sc.solids[0].max = {half, 0, half};
  }
  return sc;
}

std::string validate(const SceneConfig& sc) {
  const auto& sim = sc.simulation;
  if (!(sim.particle_spacing > 0) || !std::isfinite(sim.particle_spacing))
    return "simulation.particle_spacing: must be a positive length in m, got " +
           num(sim.particle_spacing);
  // The kernel gradient grows as 1 / s^5 and passes the float range below about 1.5e-8 m.
  if (sim.particle_spacing < 1e-7f)
    return "simulation.particle_spacing: at least 1e-7 m (the kernel's gradient, ~0.24 / s^5, "
           "overflows 32-bit floats below about 1.5e-8 m), got " +
           num(sim.particle_spacing);
  if (!(sim.duration >= 0) || !std::isfinite(sim.duration))
    return "simulation.duration: must be >= 0 s, got " + num(sim.duration);
  if (!(sim.time_step >= 0) || !std::isfinite(sim.time_step))
    return "simulation.time_step: must be \"auto\" or a positive time in s, got " +
           num(sim.time_step);
  if (!(sim.cfl > 0 && sim.cfl <= 1))
    return "simulation.cfl: must be in (0, 1], got " + num(sim.cfl);
  if (!finite(sim.gravity)) return "simulation.gravity: must be finite";
  // Finite components can still overflow the magnitude the time step is built from.
  if (!std::isfinite(length(sim.gravity)))
    return "simulation.gravity: its magnitude overflows 32-bit floats";
  if (sim.threads < 0 || sim.threads > kMaxThreads)
    return "simulation.threads: expected a whole number from 0 (all hardware threads) to " +
           std::to_string(kMaxThreads) + ", got " + std::to_string(sim.threads);
  if (!(sim.settle_time >= 0) || !std::isfinite(sim.settle_time))
    return "simulation.settle_time: must be >= 0 s, got " + num(sim.settle_time);
  if (!(sim.settle_damping >= 0) || !std::isfinite(sim.settle_damping))
    return "simulation.settle_damping: must be \"auto\" or a positive time in s, got " +
           num(sim.settle_damping);
  if (sim.settle_time > 0 && !(sim.settle_damping > 0) && !(sc.fluid.surface_tension > 0))
    return "simulation.settle_damping: \"auto\" is half the largest drop's capillary time, "
           "which needs fluid.surface_tension > 0; give a time in s";

  const auto& fl = sc.fluid;
  if (!(fl.density > 0)) return "fluid.density: must be > 0 kg/m^3, got " + num(fl.density);
  if (const float mass = fl.density * std::pow(sim.particle_spacing, 3.0f);
      !(mass >= std::numeric_limits<float>::min()) || !std::isfinite(mass))
    return "fluid.density: the particle mass it gives, rho0 s^3 at simulation.particle_spacing " +
           num(sim.particle_spacing) + " m, is outside 32-bit floats; got " + num(fl.density);
  if (!(fl.surface_tension >= 0))
    return "fluid.surface_tension: must be >= 0 N/m, got " + num(fl.surface_tension);
  if (!(fl.viscosity >= 0)) return "fluid.viscosity: must be >= 0 Pa s, got " + num(fl.viscosity);
  if (!(fl.artificial_viscosity >= 0))
    return "fluid.artificial_viscosity: must be >= 0, got " + num(fl.artificial_viscosity);
  if (!(fl.sound_speed >= 0))
    return "fluid.sound_speed: must be \"auto\" or > 0 m/s, got " + num(fl.sound_speed);
  if (!(fl.cohesion >= 0 && fl.cohesion <= 10))
    return "fluid.cohesion: must be in [0, 10], got " + num(fl.cohesion);
  if (!(fl.cohesion_range >= kKernelSupportInSpacings && fl.cohesion_range <= kMaxCohesionRange))
    return "fluid.cohesion_range: must be in [" + num(kKernelSupportInSpacings) + ", " +
           num(kMaxCohesionRange) + "] particle spacings, got " + num(fl.cohesion_range);
  if (!(fl.curvature >= 0)) return "fluid.curvature: must be >= 0, got " + num(fl.curvature);
  if (!(fl.xsph >= 0 && fl.xsph <= 1)) return "fluid.xsph: must be in [0, 1], got " + num(fl.xsph);

  for (std::size_t i = 0; i < sc.solids.size(); ++i) {
    const auto& s = sc.solids[i];
    const std::string key = "solids[" + std::to_string(i) + "]";
    if (s.shape == SolidShape::kBox &&
        !(s.max.x >= s.min.x && s.max.y >= s.min.y && s.max.z >= s.min.z))
      return key + ".max: must be >= min on every axis, got min " + vec(s.min) + ", max " +
             vec(s.max);
    if (s.shape == SolidShape::kPlane) {
      if (!(length(s.normal) > 0)) return key + ".normal: must be a non-zero vector";
      if (!(s.half_size > 0)) return key + ".half_size: must be > 0 m, got " + num(s.half_size);
    }
    if (s.shape == SolidShape::kMesh && s.triangles.empty())
      return key + ".file: mesh has no triangles";
    if (!finite(s.tilt_deg)) return key + ".tilt_deg: must be finite";
    const auto& w = s.wetting;
    if (!std::isfinite(w.k_ift)) return key + ".wetting.k_ift: must be finite";
    if (!(w.c >= 0)) return key + ".wetting.c: must be >= 0 (0 disables), got " + num(w.c);
    if (!(w.k_ca >= 0)) return key + ".wetting.k_ca: must be >= 0, got " + num(w.k_ca);
    if (!(w.beta >= 0)) return key + ".wetting.beta: must be >= 0, got " + num(w.beta);
    // The nearest boundary particle is looked for within the support h = 2 s, so no band can
    // reach past h - s/2 from a particle's surface.
    if (w.band > 1.5f * sim.particle_spacing * (1 + 1e-6f))  // 1.5 s itself, as written, passes
      return key + ".wetting.band: at most 1.5 particle spacings (" +
             num(1.5f * sim.particle_spacing) + " m): the nearest boundary particle is looked " +
             "for within the kernel's support, 2 spacings; got " + num(w.band);
    if (!(w.colour >= 0 && w.colour <= 3))
      return key + ".wetting.colour: expected 0 (the solid as air) to 3, got " + num(w.colour);
  }

  if (sc.drops.empty()) return "drops: at least one drop is needed";
  for (std::size_t i = 0; i < sc.drops.size(); ++i) {
    const auto& d = sc.drops[i];
    const std::string key = "drops[" + std::to_string(i) + "]";
    if (!finite(d.center)) return key + ".center: must be finite";
    if (d.particles < 0) return key + ".particles: must be >= 0, got " + num(float(d.particles));
    if (d.particles == 0 && !(d.radius > 0))
      return key + ".radius: must be > 0 m (or give particles), got " + num(d.radius);
    if (d.particles == 0 && d.radius < sim.particle_spacing)
      return key + ".radius: " + num(d.radius) + " m is smaller than particle_spacing " +
             num(sim.particle_spacing) + " m";
    if (d.cap_angle_deg >= 0 && !(d.cap_angle_deg >= 10 && d.cap_angle_deg <= 170))
      return key + ".cap_angle_deg: expected an angle from 10 to 170 degrees, got " +
             num(d.cap_angle_deg);
  }
  for (std::size_t i = 0; i < sc.forces.size(); ++i) {
    const auto& f = sc.forces[i];
    const std::string key = "forces[" + std::to_string(i) + "]";
    if (!finite(f.acceleration)) return key + ".acceleration: must be finite";
    if (!(f.end >= f.start))
      return key + ".end: must be >= start (" + num(f.start) + " s), got " + num(f.end);
  }
  if (!(sc.output.every > 0)) return "output.every: must be > 0 s, got " + num(sc.output.every);

  // Last: the angles in degrees must map to constants at the drops' resolution, which needs
  // the drops checked first (a negative radius would otherwise read as R/s 0 and be reported
  // as an angle outside the calibrated range).
  for (std::size_t i = 0; i < sc.solids.size(); ++i) {
    WettingConfig resolved = sc.solids[i].wetting;
    if (std::string msg =
            calibration::resolve_degrees(resolved, sc.fluid, calibration::scene_resolution(sc),
                                         "solids[" + std::to_string(i) + "].wetting");
        !msg.empty())
      return msg;
  }
  return {};
}

}  // namespace shizuku
