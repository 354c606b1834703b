// The world and its step. step() reads top to bottom as the list of phases, each timed into
// the StepProfile:
//   1. neighbour search  — drop particles that left the domain, sort by grid cell
//   2. density           — rho (fluid + boundary, Akinci 2012), Tait pressure, N_i, near-solid
//   3. normals           — Akinci 2013 surface normals
//   4. forces            — pressure, viscosity, cohesion + curvature, adhesion, Abe 2009 IFT
//   5. kinetic           — Sato et al. kinetic contact-angle resistance
//   6. integrate         — symplectic Euler, boundary backstop, next time step
// Every per-particle quantity is a gather over neighbours in the grid's fixed order, so one
// and N threads give bitwise the same particles (tests/determinism_test.cpp).
// The density pass scans the grid once and leaves a 192-bit neighbour mask per particle
// (neighbour_mask.hpp); the later passes decode it into a list and run over the list in blocks
// of 16 lanes (vectorised, gathers), each lane adding its neighbours in list order and the
// lanes summed in lane order: a fixed order for any thread count (docs/performance.md).
#include "shizuku/world.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "grid.hpp"
#include "kernel.hpp"
#include "neighbour_mask.hpp"
#include "shizuku/calibration.hpp"
#include "solids.hpp"
#include "sph/wcsph.hpp"
#include "surface_tension/akinci2013.hpp"
#include "surface_tension/wetted_layer.hpp"
#include "wetting/abe2009_interfacial_tension.hpp"
#include "wetting/kinetic_contact_angle.hpp"

namespace shizuku {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Boundary particles are sampled at half the fluid spacing. At the fluid spacing the wall is
/// corrugated on the particle scale and fluid particles lock into its hollows: a 150-particle
/// drop stayed pinned under a 3 m/s^2 push with no hysteresis model at all. At s/2 the wall is
/// smooth enough that pinning comes from the wetting models, where it belongs.
constexpr float kBoundarySpacing = 0.5f;

/// Grid cells of h / 2: a query scans 5^3 cells (~125 s^3 of candidates) instead of 3^3 cells
/// of h (~216 s^3) for the ~33 s^3 inside the support (docs/performance.md).
constexpr float kCellFraction = 0.5f;

/// Wetting parameters of one solid, resolved to SI.
struct SolidWetting {
  WettingModel model = WettingModel::kNone;
  float k_ift = 0;   // [gamma s]
  float c = 0;       // threshold on N_i
  float k_ca = 0;    // [gamma s]
  float band = 0;    // [m]
  float beta = 0;    // Akinci adhesion
  float colour = 0;  // the solid's colour in the surface normals (0: as air)
};

/// Lattice points of a sphere of `radius` centred on `c`, or exactly `count` points closest to
/// the centre when count > 0 (ties broken by lattice index, so the choice is deterministic).
/// With cap_angle_deg >= 0, the points of a spherical cap of that angle and the same volume,
/// lattice layers from `center` upwards (the sphere's centre at -R cos(theta) below the base).
std::vector<Vec3> sample_drop(const DropConfig& d, float s) {
  const float pi = std::numbers::pi_v<float>;
  const float volume = d.particles > 0 ? float(d.particles) * s * s * s
                                       : 4.0f / 3.0f * pi * d.radius * d.radius * d.radius;
  const bool cap = d.cap_angle_deg >= 0;
  float radius = std::cbrt(3.0f * volume / (4.0f * pi));
  Vec3 origin = d.center;  // the sphere's centre
  if (cap) {
    const float ct = std::cos(d.cap_angle_deg * pi / 180.0f);
    radius = std::cbrt(3.0f * volume / (pi * (1 - ct) * (1 - ct) * (2 + ct)));
    // The base layer sits half a spacing above the cap's plane.
    origin = d.center - Vec3{0, radius * ct + 0.5f * s, 0};
  }
  const float reach = radius + 2 * s;
  const int m = static_cast<int>(std::ceil(reach / s)) + 1;
  struct P {
    float r2;
    int i, j, k;
  };
  std::vector<P> pts;
  for (int k = -m; k <= m; ++k)
    for (int j = -m; j <= m; ++j)
      for (int i = -m; i <= m; ++i) {
        Vec3 q{float(i) * s, float(j) * s, float(k) * s};  // offset from d.center
        if (cap && j < 0) continue;
        // Spheres: exact integer lattice distances (ties then break by index, as documented).
        const Vec3 rel = d.center + q - origin;
        const float r2 = cap ? dot(rel, rel) : float(i * i + j * j + k * k) * s * s;
        const float limit = d.particles > 0 ? reach : radius;
        if (r2 <= limit * limit) pts.push_back({r2, i, j, k});
      }
  if (d.particles > 0) {
    std::sort(pts.begin(), pts.end(), [](const P& a, const P& b) {
      if (a.r2 != b.r2) return a.r2 < b.r2;
      if (a.k != b.k) return a.k < b.k;
      if (a.j != b.j) return a.j < b.j;
      return a.i < b.i;
    });
    pts.resize(std::min<std::size_t>(pts.size(), static_cast<std::size_t>(d.particles)));
  }
  std::vector<Vec3> out;
  out.reserve(pts.size());
  for (const P& p : pts) out.push_back(d.center + Vec3{float(p.i), float(p.j), float(p.k)} * s);
  return out;
}

/// Wall pressure [Pa per unit beta] that balances the Akinci adhesion on a fluid particle
/// resting one spacing above a flat boundary lattice. Adhesion pulls the first fluid layer
/// into the wall; without this balance the wall would have to be met by compression
/// (~6 % at beta = 1). With it, a particle at rest height feels no net normal force from the
/// wall and adhesion acts where it should: on the energy of the wetted area, at the contact line.
float adhesion_balance_pressure(const CubicKernel& kernel, float s, float sb, float rho0,
                                float mass, float gamma) {
  const int m = static_cast<int>(std::ceil(kernel.h / sb)) + 1;
  float wsum = 0;  // plane lattice sum for Psi
  for (int j = -m; j <= m; ++j)
    for (int i = -m; i <= m; ++i) wsum += kernel.W(sb * std::sqrt(float(i * i + j * j)));
  const float psi = rho0 / wsum;
  float adh = 0, press = 0;
  for (int j = -m; j <= m; ++j)
    for (int i = -m; i <= m; ++i) {
      const float r = std::sqrt(sb * sb * float(i * i + j * j) + s * s);  // probe at height s
      if (r >= kernel.h) continue;
      const float cos_z = s / r;
      adh += gamma * s / mass * akinci2013::adhesion_force(r / kernel.h, psi / (rho0 * s * s * s)) *
             cos_z;
      press += psi / (rho0 * rho0) * (-kernel.grad_factor(r)) * s;
    }
  return press > 0 ? adh / press : 0.0f;
}

/// Applies one sort permutation to every array given (new[k] = old[order[k]]): the one place
/// through which particles are reordered, so no array can be left unsorted. The gathered copy
/// goes to `scratch`, which is then swapped in: no allocation once the buffers have grown.
template <class T>
void permute(const std::vector<uint32_t>& order, std::vector<T>& v, std::vector<T>& scratch,
             int threads) {
  const auto n = static_cast<std::int64_t>(order.size());
  scratch.resize(order.size());
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::int64_t k = 0; k < n; ++k) scratch[k] = v[order[k]];
  v.swap(scratch);
}

/// Candidates of one particle's grid query: the cell rows it visits and their offsets in the
/// concatenation (Grid::neighbour_rows).
struct Candidates {
  uint32_t begin[Grid::kMaxRows];
  uint32_t offset[Grid::kMaxRows + 1];
  int rows = 0;
  uint32_t total() const { return offset[rows]; }
};

constexpr int kMaskWords = neighbour_mask::kWords;
constexpr uint32_t kMaskBits = neighbour_mask::kBits;

/// Sum of the 16 lane accumulators of a blocked neighbour loop, in lane order. Each lane adds
/// the neighbours q = l, l + 16, ... in list order: a fixed order whatever the vector width.
inline float lane_sum(const float* acc) {
  float s = 0;
  for (int l = 0; l < 16; ++l) s += acc[l];
  return s;
}

/// Pads a neighbour list of particle i to a whole number of 16-lane blocks with i itself
/// (every loop over a list weights i by zero); returns the padded length.
inline int pad_list(uint32_t* list, int count, std::size_t i) {
  const int padded = (count + 15) / 16 * 16;
  for (int q = count; q < padded; ++q) list[q] = static_cast<uint32_t>(i);
  return padded;
}

}  // namespace

struct World::Impl {
  SceneConfig scene;
  Constants k;
  CubicKernel kernel;
  FluidParticles f;
  BoundaryParticles b;
  std::vector<SolidWetting> wetting;
  Grid fluid_grid, boundary_grid;
  Vec3 domain_lo, domain_hi;

  // Per-step scratch (not state): nearest boundary particle of each fluid particle.
  std::vector<int32_t> nearest;
  // ... and its share c_i of the wetted layer (wetted_layer.hpp), held only while a solid's
  // colour takes a part of the cut and the curvature term is on (layer_cut; empty otherwise).
  std::vector<float> layer_share;
  bool layer_cut = false;
  std::vector<uint32_t> order;
  std::vector<float> scratch_f;      // permutation scratch
  std::vector<uint32_t> scratch_u;   // permutation scratch
  std::vector<uint64_t> fluid_mask;  // kMaskWords per particle: fluid neighbours within h
  bool normals_zero = false;         // f.nx, ny, nz hold zeros (curvature off)

  double t = 0;
  std::int64_t steps = 0;
  double last_dt = 0;
  float max_speed = 0;  // from the last step, for the CFL condition
  float max_accel = 0;  // from the last step, for the force condition
  int threads = 0;
  Vec3 user_accel;
  StepProfile profile;

  explicit Impl(const SceneConfig& sc);
  void resolve_wetting(std::size_t si);
  void check_clear_of_solids(const std::vector<Vec3>& pos, std::size_t first, std::size_t count,
                             std::size_t drop_index) const;
  uint32_t next_id = 0;
  int thread_count() const { return threads > 0 ? threads : omp_get_max_threads(); }
  Vec3 body_acceleration(double time) const;
  double compute_dt() const;

  /// Writes the fluid particles within h of fluid particle i (i included) to js, in the grid's
  /// fixed order, and returns how many: decoded from the mask phase_density built, or by a
  /// scan where i had more candidates than a mask holds. Valid from phase_density until the
  /// positions change. js grows as needed (one per thread, reused).
  int fluid_neighbour_list(std::size_t i, std::vector<uint32_t>& js) const {
    Candidates c;
    const float xi = f.x[i], yi = f.y[i], zi = f.z[i];
    c.rows = fluid_grid.neighbour_rows(xi, yi, zi, c.begin, c.offset);
    if (js.size() < c.total() + neighbour_mask::kPad) js.resize(c.total() + neighbour_mask::kPad);
    uint32_t* list = js.data();
    int n = 0;
    if (c.total() <= kMaskBits) {
      const uint64_t* mask = &fluid_mask[i * kMaskWords];
      for (int r = 0; r < c.rows; ++r)
        n = neighbour_mask::decode_row(mask, c.begin[r], c.offset[r + 1] - c.offset[r], c.offset[r],
                                       list, n);
    } else {
      uint64_t unused[kMaskWords] = {};
      for (int r = 0; r < c.rows; ++r)
        n = neighbour_mask::scan_row(f.x.data(), f.y.data(), f.z.data(), c.begin[r],
                                     c.offset[r + 1] - c.offset[r], c.offset[r], xi, yi, zi,
                                     kernel.h2, unused, list, n);
    }
    return n;
  }

  void phase_neighbour_search();
  void phase_density();
  void phase_normals();
  void phase_forces(float dt);
  void add_long_range_cohesion(float cohesion_accel);
  void phase_kinetic(float dt);
  /// Sum of unit(x_j - x_i) over i's fluid neighbours: the direction of the Abe force on i
  /// (valid from phase_density until the positions change).
  Vec3 abe_direction(std::size_t i, std::vector<uint32_t>& js) const;
  /// Sato/Moriya/Takahashi resistance on particle i, whose Abe direction is `fdir`.
  void kinetic_resistance(std::size_t i, float k_ca, Vec3 fdir, float gamma, float s, float m,
                          float dt);
  Vec3 sum_tangential_ift_force() const;
  void phase_integrate(float dt);
};

Vec3 World::Impl::body_acceleration(double time) const {
  Vec3 a = scene.simulation.gravity + user_accel;
  for (const ForceConfig& fc : scene.forces)
    if (time >= fc.start && time < fc.end) a += fc.acceleration;
  return a;
}

World::Impl::Impl(const SceneConfig& sc) : scene(sc) {
  if (std::string msg = validate(sc); !msg.empty()) throw std::invalid_argument(msg);
  const auto& sim = sc.simulation;
  const float s = sim.particle_spacing;
  k.spacing = s;
  k.h = 2.0f * s;
  k.rho0 = sc.fluid.density;
  k.mass = k.rho0 * s * s * s;
  k.boundary_spacing = kBoundarySpacing * s;
  kernel = CubicKernel(k.h);
  threads = sim.threads;

  // --- solids -> boundary particles ---
  wetting.resize(sc.solids.size());
  for (std::size_t si = 0; si < sc.solids.size(); ++si) {
    const SolidConfig& sd = sc.solids[si];
    SurfaceSample smp = sample_solid(sd, k.boundary_spacing);
    for (std::size_t i = 0; i < smp.position.size(); ++i) {
      b.x.push_back(smp.position[i].x);
      b.y.push_back(smp.position[i].y);
      b.z.push_back(smp.position[i].z);
      b.nx.push_back(smp.normal[i].x);
      b.ny.push_back(smp.normal[i].y);
      b.nz.push_back(smp.normal[i].z);
      b.solid.push_back(static_cast<int16_t>(si));
    }
    resolve_wetting(si);
  }
  const std::size_t nb = b.x.size();
  b.psi.assign(nb, 0);

  // --- drops -> fluid particles ---
  std::vector<Vec3> pos, vel;
  for (const DropConfig& d : sc.drops)
    for (Vec3 p : sample_drop(d, s)) {
      pos.push_back(p);
      vel.push_back(d.velocity);
    }
  f.resize(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i) {
    f.x[i] = pos[i].x;
    f.y[i] = pos[i].y;
    f.z[i] = pos[i].z;
    f.vx[i] = vel[i].x;
    f.vy[i] = vel[i].y;
    f.vz[i] = vel[i].z;
    f.id[i] = static_cast<uint32_t>(i);
  }

  // --- domain: solids and drops, with room for the drop to move and fall a little ---
  Vec3 lo{1e30f, 1e30f, 1e30f}, hi{-1e30f, -1e30f, -1e30f};
  auto grow = [&](float x, float y, float z) {
    lo = {std::min(lo.x, x), std::min(lo.y, y), std::min(lo.z, z)};
    hi = {std::max(hi.x, x), std::max(hi.y, y), std::max(hi.z, z)};
  };
  for (std::size_t i = 0; i < nb; ++i) grow(b.x[i], b.y[i], b.z[i]);
  for (Vec3 p : pos) grow(p.x, p.y, p.z);
  const Vec3 ext = hi - lo;
  const float margin = std::max({ext.x, ext.y, ext.z}) * 0.25f + 10.0f * k.h;
  domain_lo = lo - Vec3{margin, margin, margin};
  domain_hi = hi + Vec3{margin, margin, margin};

  // --- boundary grid and volumes: Psi_b = rho0 / sum_k W_bk (Akinci 2012, Eq. 4) ---
  if (nb > 0) {
    // Over the boundary particles alone: a query from outside finds no cells, and the start
    // table does not span the drop (84 B per fluid particle at 100k in the bench scene).
    Vec3 blo{1e30f, 1e30f, 1e30f}, bhi{-1e30f, -1e30f, -1e30f};
    for (std::size_t i = 0; i < nb; ++i) {
      blo = {std::min(blo.x, b.x[i]), std::min(blo.y, b.y[i]), std::min(blo.z, b.z[i])};
      bhi = {std::max(bhi.x, b.x[i]), std::max(bhi.y, b.y[i]), std::max(bhi.z, b.z[i])};
    }
    boundary_grid.setup(blo - Vec3{k.h, k.h, k.h}, bhi + Vec3{k.h, k.h, k.h}, kCellFraction * k.h,
                        k.h);
    std::vector<uint32_t> border;  // not `order`: it would keep nb entries of capacity
    boundary_grid.sort(b.x.data(), b.y.data(), b.z.data(), nb, border);
    {
      std::vector<float> sf;
      std::vector<int16_t> si;
      for (auto* v : {&b.x, &b.y, &b.z, &b.nx, &b.ny, &b.nz}) permute(border, *v, sf, 1);
      permute(border, b.solid, si, 1);
    }
    for (std::size_t i = 0; i < nb; ++i) {
      float sum = 0;
      boundary_grid.for_each_neighbour_range(b.x[i], b.y[i], b.z[i], [&](uint32_t j0, uint32_t j1) {
        for (uint32_t j = j0; j < j1; ++j) {
          const float dx = b.x[i] - b.x[j], dy = b.y[i] - b.y[j], dz = b.z[i] - b.z[j];
          const float r2 = dx * dx + dy * dy + dz * dz;
          if (r2 < kernel.h2) sum += kernel.W(std::sqrt(r2));
        }
      });
      b.psi[i] = k.rho0 / sum;
    }
  }

  // --- a drop must not start inside a solid ---
  for (std::size_t di = 0, first = 0; di < sc.drops.size(); ++di) {
    const std::size_t count = sample_drop(sc.drops[di], s).size();
    check_clear_of_solids(pos, first, count, di);
    first += count;
  }
  next_id = static_cast<uint32_t>(pos.size());

  // --- speed of sound and time-step limits (docs/models.md) ---
  const float gamma = sc.fluid.surface_tension;
  float r_min = 1e30f, r_max = 0;
  for (const DropConfig& d : sc.drops) {
    const float r = equivalent_radius(d, s);
    r_min = std::min(r_min, r);
    r_max = std::max(r_max, r);
  }
  // Capillary velocity and the Laplace pressure of the smallest drop; gravity over the drop's
  // size. c_s >= 10 v keeps density variations ~1 %; the Laplace term keeps the compression
  // from surface tension near 0.5 %.
  const float g = length(sim.gravity);
  const float v_cap = std::sqrt(2.0f * gamma / (k.rho0 * r_min));
  const float v_grav = std::sqrt(2.0f * g * 2.0f * r_min);
  const float laplace = 2.0f * gamma / r_min;
  k.sound_speed =
      sc.fluid.sound_speed > 0
          ? sc.fluid.sound_speed
          : std::max({10.0f * v_cap, 10.0f * v_grav, std::sqrt(laplace / (k.rho0 * 0.005f)), 0.5f});
  k.stiffness = k.rho0 * k.sound_speed * k.sound_speed / 7.0f;
  // Values validate() passes can still give an infinite sound speed or stiffness (gravity near
  // float's limit), which would end the run at its first step as if it had gone unstable.
  if (!std::isfinite(k.sound_speed) || !std::isfinite(k.stiffness))
    throw std::invalid_argument(
        "simulation.gravity, fluid.density, fluid.surface_tension, fluid.sound_speed: the sound "
        "speed they give, or its stiffness rho0 c_s^2 / 7, overflows 32-bit floats");
  k.cohesion_pressure =
      scene.fluid.cohesion * akinci2013::cohesive_pressure(gamma, s, scene.fluid.cohesion_range);
  k.adhesion_pressure =
      adhesion_balance_pressure(kernel, s, k.boundary_spacing, k.rho0, k.mass, gamma);
  k.capillary_dt = gamma > 0
                       ? std::sqrt(k.rho0 * s * s * s / (2.0f * std::numbers::pi_v<float> * gamma))
                       : 1e30f;
  const float nu =
      sc.fluid.viscosity / k.rho0 +
      wcsph::artificial_kinematic_viscosity(sc.fluid.artificial_viscosity, k.sound_speed, k.h);
  k.viscous_dt = nu > 0 ? 0.125f * s * s / nu : 1e30f;
  // The settle's damping: "auto" is half the largest drop's capillary time sqrt(rho R^3 / gamma)
  // (validate() refuses "auto" without surface tension).
  if (sim.settle_time > 0)
    k.settle_damping = sim.settle_damping > 0
                           ? sim.settle_damping
                           : 0.5f * std::sqrt(k.rho0 * r_max * r_max * r_max / gamma);

  nearest.assign(f.size(), -1);
  max_accel = length(body_acceleration(0));
  for (std::size_t i = 0; i < f.size(); ++i)
    max_speed = std::max(max_speed, length(Vec3{f.vx[i], f.vy[i], f.vz[i]}));
}

void World::Impl::resolve_wetting(std::size_t si) {
  const WettingConfig& w = scene.solids[si].wetting;
  SolidWetting& rw = wetting[si];
  rw.model = w.model;
  rw.k_ift = w.k_ift;
  rw.c = w.c;
  rw.k_ca = w.k_ca;
  rw.band = w.band < 0 ? k.spacing : w.band;
  rw.beta = w.model == WettingModel::kNone ? 0.0f : w.beta;
  rw.colour = w.model == WettingModel::kNone ? 0.0f : w.colour;  // none: the wall only repels
  if (w.contact_angle_deg >= 0 || !w.material.empty()) {         // the user's word, in degrees
    WettingConfig& used = scene.solids[si].wetting;              // what summary.json reports
    calibration::resolve_degrees(used, scene.fluid, calibration::scene_resolution(scene),
                                 "");  // validated
    rw.k_ift = used.k_ift;
    rw.c = used.c;
    rw.beta = used.beta;
    rw.colour = used.colour;
    rw.k_ca = used.k_ca;
  }
}

void World::Impl::check_clear_of_solids(const std::vector<Vec3>& pos, std::size_t first,
                                        std::size_t count, std::size_t di) const {
  const float s = k.spacing;
  for (std::size_t i = first; i < first + count; ++i) {
    for (std::size_t si = 0; si < scene.solids.size(); ++si) {
      if (box_signed_distance(scene.solids[si], pos[i]) < 0.5f * s)
        throw std::invalid_argument("drops[" + std::to_string(di) + "]: the drop overlaps solid '" +
                                    scene.solids[si].name + "'; move drops[" + std::to_string(di) +
                                    "].center");
    }
    if (b.size() == 0) continue;
    bool overlap = false;
    boundary_grid.for_each_neighbour_range(pos[i].x, pos[i].y, pos[i].z,
                                           [&](uint32_t j0, uint32_t j1) {
                                             for (uint32_t j = j0; j < j1; ++j) {
                                               const Vec3 d = pos[i] - Vec3{b.x[j], b.y[j], b.z[j]};
                                               if (dot(d, d) < 0.25f * s * s) overlap = true;
                                             }
                                           });
    if (overlap)
      throw std::invalid_argument("drops[" + std::to_string(di) +
                                  "]: the drop overlaps a solid surface; move drops[" +
                                  std::to_string(di) + "].center");
  }
}

double World::Impl::compute_dt() const {
  if (scene.simulation.time_step > 0) return scene.simulation.time_step;
  const double s = k.spacing;
  const double cfl = scene.simulation.cfl * s / (k.sound_speed + max_speed);
  const double force = max_accel > 0 ? 0.25 * std::sqrt(s / max_accel) : 1e30;
  return std::min({cfl, force, double(k.viscous_dt), double(k.capillary_dt)});
}

// ---------------------------------------------------------------------------------------------
// 1. Neighbour search: remove particles that left the domain, sort the rest by grid cell.
// ---------------------------------------------------------------------------------------------
void World::Impl::phase_neighbour_search() {
  const std::size_t n = f.size();
  Vec3 lo = domain_hi, hi = domain_lo;
  for (std::size_t i = 0; i < n; ++i) {
    lo = {std::min(lo.x, f.x[i]), std::min(lo.y, f.y[i]), std::min(lo.z, f.z[i])};
    hi = {std::max(hi.x, f.x[i]), std::max(hi.y, f.y[i]), std::max(hi.z, f.z[i])};
  }
  lo = {std::max(lo.x, domain_lo.x), std::max(lo.y, domain_lo.y), std::max(lo.z, domain_lo.z)};
  hi = {std::min(hi.x, domain_hi.x), std::min(hi.y, domain_hi.y), std::min(hi.z, domain_hi.z)};
  fluid_grid.setup(lo, hi, kCellFraction * k.h, k.h);
  fluid_grid.sort(f.x.data(), f.y.data(), f.z.data(), n, order);
  // The state is what a permutation must carry; derived arrays are recomputed below.
  const int th = thread_count();
  for (auto* v : {&f.x, &f.y, &f.z, &f.vx, &f.vy, &f.vz}) permute(order, *v, scratch_f, th);
  permute(order, f.id, scratch_u, th);
  if (order.size() != n) f.resize(order.size());
  nearest.resize(order.size());
  fluid_mask.resize(order.size() * kMaskWords);
}

// ---------------------------------------------------------------------------------------------
// 2. Density by summation over fluid and boundary neighbours, Tait pressure, neighbour count
//    N_i and the nearest boundary particle (near-solid test for the wetting models).
// ---------------------------------------------------------------------------------------------
void World::Impl::phase_density() {
  const auto n = static_cast<std::int64_t>(f.size());
  const float h2 = kernel.h2, m = k.mass, half_s = 0.5f * k.spacing;
  const bool has_boundary = b.size() > 0;
  // The wetted layer's share: needs the height above the solid up to kNoneAbove spacings, which
  // is past h, so a particle with no boundary neighbour within h searches further.
  layer_cut = has_boundary && scene.fluid.curvature != 0;
  if (layer_cut) {
    bool coloured = false;
    for (const SolidWetting& w : wetting) coloured |= wetted_layer::colour_weight(w.colour) > 0;
    layer_cut = coloured;
  }
  if (layer_cut) {
    layer_share.resize(f.size());
  } else if (!layer_share.empty()) {
    layer_share.clear();
    layer_share.shrink_to_fit();
  }
  const float inv_s = 1.0f / k.spacing;
  const float layer_r = wetted_layer::kNoneAbove * k.spacing, layer_r2 = layer_r * layer_r;
  const int layer_reach = static_cast<int>(std::ceil(layer_r / boundary_grid.cell_size() - 1e-4f));
#pragma omp parallel num_threads(thread_count())
  {
    std::vector<uint32_t> js(kMaskBits + neighbour_mask::kPad);
#pragma omp for schedule(static)
    for (std::int64_t ii = 0; ii < n; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      const float xi = f.x[i], yi = f.y[i], zi = f.z[i];
      // Scan the candidates once: mark those within h (the mask the later passes decode) and
      // list them.
      Candidates c;
      c.rows = fluid_grid.neighbour_rows(xi, yi, zi, c.begin, c.offset);
      if (js.size() < c.total() + neighbour_mask::kPad) js.resize(c.total() + neighbour_mask::kPad);
      uint32_t* list = js.data();
      int count = 0;
      uint64_t mask[kMaskWords] = {};
      for (int r = 0; r < c.rows; ++r)
        count = neighbour_mask::scan_row(f.x.data(), f.y.data(), f.z.data(), c.begin[r],
                                         c.offset[r + 1] - c.offset[r], c.offset[r], xi, yi, zi, h2,
                                         mask, list, count);
      for (int w = 0; w < kMaskWords; ++w) fluid_mask[i * kMaskWords + w] = mask[w];
      const int padded = pad_list(list, count, i);
      float acc[16] = {};
      for (int q0 = 0; q0 < padded; q0 += 16) {
#pragma omp simd
        for (int l = 0; l < 16; ++l) {  // vectorised (gathers), lanes independent
          const auto j = static_cast<int32_t>(list[q0 + l]);  // signed: a dword gather
          const float dx = xi - f.x[j], dy = yi - f.y[j], dz = zi - f.z[j];
          const float w = kernel.W_in(std::sqrt(dx * dx + dy * dy + dz * dz));
          acc[l] += q0 + l < count ? w : 0.0f;
        }
      }
      const float wsum = lane_sum(acc);
      float rho = m * wsum;  // includes self (r = 0)
      --count;               // N_i excludes self
      float best = h2;
      int32_t near = -1;
      if (has_boundary) {
        float bsum = 0;
        boundary_grid.for_each_neighbour_range(xi, yi, zi, [&](uint32_t j0, uint32_t j1) {
          for (uint32_t j = j0; j < j1; ++j) {
            const float dx = xi - b.x[j], dy = yi - b.y[j], dz = zi - b.z[j];
            const float r2 = dx * dx + dy * dy + dz * dz;
            if (r2 < h2) {
              bsum += b.psi[j] * kernel.W(std::sqrt(r2));
              if (r2 < best) {
                best = r2;
                near = static_cast<int32_t>(j);
              }
            }
          }
        });
        rho += bsum;
      }
      if (layer_cut) {
        int32_t j = near;
        if (j < 0) {  // none within h: the nearest within layer_r (the plane is what counts)
          float best2 = layer_r2;
          boundary_grid.for_each_range_within(
              xi, yi, zi, layer_reach, [&](uint32_t j0, uint32_t j1) {
                for (uint32_t q = j0; q < j1; ++q) {
                  const float dx = xi - b.x[q], dy = yi - b.y[q], dz = zi - b.z[q];
                  const float r2 = dx * dx + dy * dy + dz * dz;
                  if (r2 < best2) {
                    best2 = r2;
                    j = static_cast<int32_t>(q);
                  }
                }
              });
        }
        float share = 0;
        if (j >= 0) {
          const auto q = static_cast<std::size_t>(j);
          const float colour = wetting[static_cast<std::size_t>(b.solid[q])].colour;
          const float d =
              (xi - b.x[q]) * b.nx[q] + (yi - b.y[q]) * b.ny[q] + (zi - b.z[q]) * b.nz[q];
          share = wetted_layer::share(std::max(0.0f, d) * inv_s, colour);
        }
        layer_share[i] = share;
      }
      f.density[i] = rho;
      f.pressure[i] = wcsph::tait_pressure(rho, k.rho0, k.stiffness, k.cohesion_pressure);
      f.neighbours[i] = static_cast<uint16_t>(std::min(count, 65535));
      nearest[i] = near;
      uint8_t flags = 0;
      int16_t solid = -1;
      if (near >= 0) {
        solid = b.solid[static_cast<std::size_t>(near)];
        const SolidWetting& w = wetting[static_cast<std::size_t>(solid)];
        if (std::sqrt(best) - half_s <= w.band) {
          flags |= kNearSolid;
          // Abe 2009: who receives the interfacial tension is known once N_i is (the force
          // scale k_ift gamma s / N_i is formed in phase_forces). With k_ca > 0 they are marked
          // even where k_ift is 0 (the relaxing liquid), so they show red as the contact line;
          // they then receive a zero Abe force. Who receives the kinetic term:
          // kinetic_contact_angle::receives_resistance.
          if (w.model == WettingModel::kAbe && (w.k_ift != 0 || w.k_ca > 0) &&
              abe2009::receives_force(count, w.c))
            flags |= kReceivesIft;
          if (w.model == WettingModel::kAbe && w.k_ca > 0 &&
              kinetic_contact_angle::receives_resistance(flags & kReceivesIft, w.k_ift))
            flags |= kReceivesKinetic;
        }
      }
      f.solid[i] = solid;
      f.flags[i] = flags;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// 3. Akinci 2013 surface normals n_i = h sum_j (m_j / rho_j) grad W_ij over the fluid, plus
//    h sum_b colour_b (Psi_b / rho0) grad W_ib over the solids whose colour is not 0.
// ---------------------------------------------------------------------------------------------
void World::Impl::phase_normals() {
  const auto n = static_cast<std::int64_t>(f.size());
  // Only the curvature term reads the normals; with it off (the default) the pass is skipped
  // and the normals stay zero (docs/performance.md).
  if (scene.fluid.curvature == 0) {
    if (!normals_zero) {
      std::fill(f.nx.begin(), f.nx.end(), 0.0f);
      std::fill(f.ny.begin(), f.ny.end(), 0.0f);
      std::fill(f.nz.begin(), f.nz.end(), 0.0f);
      normals_zero = true;
    }
    return;
  }
  normals_zero = false;
  const float hm = k.h * k.mass;
  // boundary terms in units of the fluid's: (Psi_b / rho0) / (m / rho_j) without the 1 / rho_j
  const float inv_rho0_m = 1.0f / (k.rho0 * k.mass);
  bool coloured = false;
  for (const SolidWetting& w : wetting) coloured |= w.colour != 0;
  coloured &= b.size() > 0;
#pragma omp parallel num_threads(thread_count())
  {
    // private copies: the vectoriser cannot analyse loads through the shared-variable block
    const float *px = f.x.data(), *py = f.y.data(), *pz = f.z.data(), *rho = f.density.data();
    const CubicKernel kern = kernel;
    std::vector<uint32_t> js(kMaskBits + neighbour_mask::kPad);
#pragma omp for schedule(static)
    for (std::int64_t ii = 0; ii < n; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      const float xi = f.x[i], yi = f.y[i], zi = f.z[i];
      const int padded = pad_list(js.data(), fluid_neighbour_list(i, js), i);
      const uint32_t* list = js.data();
      const auto ui = static_cast<int32_t>(i);
      float ax[16] = {}, ay[16] = {}, az[16] = {};
      for (int q0 = 0; q0 < padded; q0 += 16) {
#pragma omp simd
        for (int l = 0; l < 16; ++l) {  // vectorised (gathers), lanes independent
          const auto j = static_cast<int32_t>(list[q0 + l]);  // signed: a dword gather
          const float dx = xi - px[j], dy = yi - py[j], dz = zi - pz[j];
          const float r = std::sqrt(dx * dx + dy * dy + dz * dz);
          const float gj = kern.grad_factor_in(r, 1.0f / r) / rho[j];
          const float g = j != ui ? gj : 0.0f;
          ax[l] += g * dx;
          ay[l] += g * dy;
          az[l] += g * dz;
        }
      }
      float sx = lane_sum(ax), sy = lane_sum(ay), sz = lane_sum(az);
      if (coloured) {
        // The solid's particles join the colour field with the weight `colour`: the normal of a
        // particle resting on the wall shrinks (it vanishes near colour 0.7, as the boundary
        // volumes over-count a flat wall by ~40 %), so the liquid-solid interface carries less
        // of the curvature term's tension, and at the contact line the normal tilts towards
        // the wall (docs/models.md, "Low angles").
        boundary_grid.for_each_neighbour_range(xi, yi, zi, [&](uint32_t j0, uint32_t j1) {
          for (uint32_t j = j0; j < j1; ++j) {
            const float colour = wetting[static_cast<std::size_t>(b.solid[j])].colour;
            const float dx = xi - b.x[j], dy = yi - b.y[j], dz = zi - b.z[j];
            const float r2 = dx * dx + dy * dy + dz * dz;
            if (r2 >= kernel.h2 || r2 <= 0 || colour == 0) continue;
            const float r = std::sqrt(r2);
            const float g = colour * b.psi[j] * inv_rho0_m * kernel.grad_factor(r);
            sx += g * dx;
            sy += g * dy;
            sz += g * dz;
          }
        });
      }
      f.nx[i] = hm * sx;
      f.ny[i] = hm * sy;
      f.nz[i] = hm * sz;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// 4. Forces: WCSPH pressure and viscosity (fluid and boundary), Akinci 2013 cohesion and
//    curvature, Akinci 2013 adhesion (model akinci), Abe 2009 interfacial tension (model abe).
// ---------------------------------------------------------------------------------------------
void World::Impl::phase_forces(float dt) {
  const auto n = static_cast<std::int64_t>(f.size());
  const float h2 = kernel.h2, m = k.mass, inv_m = 1.0f / k.mass, rho0 = k.rho0;
  const float inv_h = 1.0f / k.h, eps = 0.01f * h2;
  const float gamma = scene.fluid.surface_tension, s = k.spacing;
  const float gs_over_m = gamma * s * inv_m;  // a force of gamma s as an acceleration
  const float inv_s3 = 1.0f / (s * s * s);
  const float curv = gs_over_m * scene.fluid.curvature;
  // The cohesion pair force per gamma s, in the pair loop below where it reaches h; a longer
  // one is added by add_long_range_cohesion.
  const bool long_cohesion = scene.fluid.cohesion_range != kKernelSupportInSpacings;
  const float cohesion = gs_over_m * scene.fluid.cohesion;
  const float coh_scale = long_cohesion ? 0.0f : cohesion;
  // XSPH (Monaghan 1989) as a velocity-averaging viscosity, a_i += (eps/dt) sum_j V_ij
  // (v_j - v_i) W_ij: it damps particle-scale relative motion and leaves bulk flow alone.
  const float xsph = dt > 0 ? scene.fluid.xsph / dt : 0.0f;
  const float visc = 10.0f * (scene.fluid.viscosity / rho0 +
                              wcsph::artificial_kinematic_viscosity(
                                  scene.fluid.artificial_viscosity, k.sound_speed, k.h));
  const Vec3 body = body_acceleration(t);
  const bool has_boundary = b.size() > 0;
  const bool with_curvature = curv != 0, with_xsph = xsph > 0;
  const bool with_cut = with_curvature && layer_cut;  // the wetted layer (phase_density)
  const bool balanced_wall = wall_balances_all(scene.fluid.liquid);
  const float vol = m / rho0;  // V = m / rho0 [m^3]
  const float h = k.h;
#pragma omp parallel num_threads(thread_count())
  {
    // private copies: the vectoriser cannot analyse loads through the shared-variable block
    const float *px = f.x.data(), *py = f.y.data(), *pz = f.z.data();
    const float *pvx = f.vx.data(), *pvy = f.vy.data(), *pvz = f.vz.data();
    const float *pnx = f.nx.data(), *pny = f.ny.data(), *pnz = f.nz.data();
    const float *rho = f.density.data(), *pres = f.pressure.data();
    const float* pls = layer_share.data();
    const CubicKernel kern = kernel;
    std::vector<uint32_t> js(kMaskBits + neighbour_mask::kPad);
#pragma omp for schedule(static)
    for (std::int64_t ii = 0; ii < n; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      const float xi = f.x[i], yi = f.y[i], zi = f.z[i];
      const float lsi = layer_cut ? layer_share[i] : 0.0f;
      const float vxi = f.vx[i], vyi = f.vy[i], vzi = f.vz[i];
      const float rhoi = f.density[i];
      const float pi_r2 = f.pressure[i] / (rhoi * rhoi);
      // The wall pushes only with the compression part of the pressure: the background
      // P_coh stands for the pull of fluid neighbours, which a solid does not have. On the
      // cohesive liquid a density deficit (a surface particle) makes that part negative and
      // eats into the background beta P_adh that balances adhesion at rest height, so the
      // contact line is pulled into the plate; the relaxing liquid takes the part at >= 0, so
      // that adhesion is balanced on every particle (p_w = max(0, p - P_coh) + beta P_adh, as
      // P_adh >= 0; docs/models.md).
      const float pcomp = f.pressure[i] - k.cohesion_pressure;
      const float pwall = balanced_wall ? std::max(0.0f, pcomp) : pcomp;
      const float inv_rhoi2 = 1.0f / (rhoi * rhoi);
      const float nxi = f.nx[i], nyi = f.ny[i], nzi = f.nz[i];
      const int padded = pad_list(js.data(), fluid_neighbour_list(i, js), i);
      const uint32_t* list = js.data();
      // Blocks of 16 neighbours, vectorised (gathers, lanes independent): no branches, i itself
      // (and the padding) weighted 0.
      const auto ui = static_cast<int32_t>(i);
      // The optional terms are compile-time switches so that the loop has no branches; the
      // lambda captures by value so that every pointer is a local the vectoriser can follow.
      struct Sums {
        float ax, ay, az, ux, uy, uz;
      };
      auto fluid_pairs = [=](auto curv_on, auto xsph_on, auto cut_on) {
        float lax[16] = {}, lay[16] = {}, laz[16] = {};  // accelerations from pair forces
        float lux[16] = {}, luy[16] = {}, luz[16] = {};  // Abe: sum of unit(x_j - x_i)
        for (int q0 = 0; q0 < padded; q0 += 16) {
#pragma omp simd
          for (int l = 0; l < 16; ++l) {
            const auto j = static_cast<int32_t>(list[q0 + l]);  // signed: a dword gather
            const bool other = j != ui;
            const float dx = xi - px[j], dy = yi - py[j], dz = zi - pz[j];
            const float r2 = dx * dx + dy * dy + dz * dz;
            const float r = other ? std::sqrt(r2) : h;  // i itself: any r > 0, weighted by zero
            const float inv_r = 1.0f / r;
            const float gf = kern.grad_factor_in(r, inv_r);
            const float rhoj = rho[j];
            // pressure (Becker & Teschner 2007, Eq. 5)
            const float pterm = -m * (pi_r2 + pres[j] / (rhoj * rhoj)) * gf;
            // viscosity (Laplacian form with nu_eff)
            const float vdotx = (vxi - pvx[j]) * dx + (vyi - pvy[j]) * dy + (vzi - pvz[j]) * dz;
            const float kij = 2.0f * rho0 / (rhoi + rhoj);
            // volume m / rho_ij with the mean density: symmetric, so momentum is conserved
            const float vterm = visc * vol * kij * vdotx / (r2 + eps) * gf;
            // cohesion (attraction > 0 pulls i towards j), symmetrised by K_ij
            const float coh = -kij * coh_scale * akinci2013::cohesion_force_in(r * inv_h) * inv_r;
            const float s_pair = other ? pterm + vterm + coh : 0.0f;
            float ex = s_pair * dx, ey = s_pair * dy, ez = s_pair * dz;
            if constexpr (decltype(curv_on)::value) {  // Akinci 2013 curvature, by K_ij,
              // projected on x_ij (central: conserves angular momentum; docs/models.md), and
              // weighted 1 - c_i c_j in the wetted layer of a coloured solid (wetted_layer.hpp)
              float kc = other ? kij * curv : 0.0f;
              if constexpr (decltype(cut_on)::value) kc *= 1.0f - lsi * pls[j];
              const float dn =
                  ((nxi - pnx[j]) * dx + (nyi - pny[j]) * dy + (nzi - pnz[j]) * dz) * inv_r * inv_r;
              ex -= kc * dn * dx;
              ey -= kc * dn * dy;
              ez -= kc * dn * dz;
            }
            if constexpr (decltype(xsph_on)::value) {
              const float xw = other ? xsph * kij * vol * kern.W_in(r) : 0.0f;
              ex += xw * (pvx[j] - vxi);
              ey += xw * (pvy[j] - vyi);
              ez += xw * (pvz[j] - vzi);
            }
            lax[l] += ex;
            lay[l] += ey;
            laz[l] += ez;
            const float u = other ? inv_r : 0.0f;
            lux[l] -= dx * u;
            luy[l] -= dy * u;
            luz[l] -= dz * u;
          }
        }
        return Sums{lane_sum(lax), lane_sum(lay), lane_sum(laz),
                    lane_sum(lux), lane_sum(luy), lane_sum(luz)};
      };
      constexpr std::true_type on{};
      constexpr std::false_type off{};
      const Sums sum = with_cut && with_xsph         ? fluid_pairs(on, on, on)
                       : with_cut                    ? fluid_pairs(on, off, on)
                       : with_curvature && with_xsph ? fluid_pairs(on, on, off)
                       : with_curvature              ? fluid_pairs(on, off, off)
                       : with_xsph                   ? fluid_pairs(off, on, off)
                                                     : fluid_pairs(off, off, off);
      float ax = sum.ax, ay = sum.ay, az = sum.az;
      const float ux = sum.ux, uy = sum.uy, uz = sum.uz;
      if (has_boundary) {
        boundary_grid.for_each_neighbour_range(xi, yi, zi, [&](uint32_t j0, uint32_t j1) {
          for (uint32_t j = j0; j < j1; ++j) {
            const float dx = xi - b.x[j], dy = yi - b.y[j], dz = zi - b.z[j];
            const float r2 = dx * dx + dy * dy + dz * dz;
            if (r2 >= h2) continue;
            const float r = std::sqrt(r2);
            const float gf = kernel.grad_factor(r);
            const float psi = b.psi[j];
            // pressure (Akinci 2012, Eq. 10) and boundary viscosity with V_b = Psi_b / rho0
            const SolidWetting& w = wetting[static_cast<std::size_t>(b.solid[j])];
            // ... and with the background that balances this solid's adhesion at rest height.
            const float pw = std::max(0.0f, pwall + w.beta * k.adhesion_pressure) * inv_rhoi2;
            const float pterm = -psi * pw * gf;
            const float vdotx = vxi * dx + vyi * dy + vzi * dz;  // solids are static
            const float vterm = visc * (psi / rho0) * vdotx / (r2 + eps) * gf;
            float s_pair = pterm + vterm;
            if (w.beta > 0 && r > 0)
              s_pair -= w.beta * gs_over_m *
                        akinci2013::adhesion_force(r * inv_h, psi * inv_s3 / rho0) / r;
            ax += s_pair * dx;
            ay += s_pair * dy;
            az += s_pair * dz;
          }
        });
      }
      // Abe et al. 2009 interfacial tension at the contact line (Eq. 3). Its net over the liquid
      // is removed in phase_kinetic (see there).
      float scale = 0;  // the Abe force scale k_ift gamma s / N_i where i receives it
      if (f.flags[i] & kReceivesIft)
        scale = abe2009::force_scale(wetting[static_cast<std::size_t>(f.solid[i])].k_ift, gamma, s,
                                     f.neighbours[i]);
      const float fx = scale * ux, fy = scale * uy, fz = scale * uz;
      f.fift_x[i] = fx;
      f.fift_y[i] = fy;
      f.fift_z[i] = fz;
      f.ax[i] = body.x + ax + fx * inv_m;
      f.ay[i] = body.y + ay + fy * inv_m;
      f.az[i] = body.z + az + fz * inv_m;
    }
  }
  if (long_cohesion) add_long_range_cohesion(cohesion);
}

// The Akinci 2013 cohesion with a support of a s beyond the kernel's h = 2 s
// (fluid.cohesion_range): the same pair force in q = r / (a s), scaled by (2 / a)^5 so that gamma
// stays its Kirkwood-Buff tension. The fluid grid's cells are one spacing, so ceil(a) cells on
// each side hold every neighbour. Each particle gathers those candidates in the grid's fixed
// order and sums them in blocks of 16 lanes (vectorised; i itself and the padding weighted 0),
// the lanes added in lane order: the same float result for any thread count. `cohesion_accel`
// is a pair force of gamma s as an acceleration, times fluid.cohesion (phase_forces has it).
void World::Impl::add_long_range_cohesion(float cohesion_accel) {
  const auto n = static_cast<std::int64_t>(f.size());
  const float range = scene.fluid.cohesion_range, s = k.spacing, rho0 = k.rho0;
  const float hc = range * s, hc2 = hc * hc, inv_hc = 1.0f / hc;
  const float scale = cohesion_accel * akinci2013::cohesion_range_factor(range);
  const int reach = static_cast<int>(std::ceil(hc / fluid_grid.cell_size() - 1e-4f));
#pragma omp parallel num_threads(thread_count())
  {
    const float *px = f.x.data(), *py = f.y.data(), *pz = f.z.data(), *rho = f.density.data();
    std::vector<uint32_t> cand;
#pragma omp for schedule(static)
    for (std::int64_t ii = 0; ii < n; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      const float xi = px[i], yi = py[i], zi = pz[i], rhoi = rho[i];
      cand.clear();
      fluid_grid.for_each_range_within(xi, yi, zi, reach, [&](uint32_t j0, uint32_t j1) {
        for (uint32_t j = j0; j < j1; ++j) cand.push_back(j);
      });
      const int count = static_cast<int>(cand.size());
      cand.resize(static_cast<std::size_t>(count) + 16);
      const int padded = pad_list(cand.data(), count, i);
      const uint32_t* list = cand.data();
      const auto ui = static_cast<int32_t>(i);
      float lax[16] = {}, lay[16] = {}, laz[16] = {};
      for (int q0 = 0; q0 < padded; q0 += 16) {
#pragma omp simd
        for (int l = 0; l < 16; ++l) {
          const auto j = static_cast<int32_t>(list[q0 + l]);  // signed: a dword gather
          const float dx = xi - px[j], dy = yi - py[j], dz = zi - pz[j];
          const float r2 = dx * dx + dy * dy + dz * dz;
          const bool within = r2 < hc2 && j != ui;
          const float r = within ? std::sqrt(r2) : hc;  // outside: any r > 0, weighted by zero
          const float kij = 2.0f * rho0 / (rhoi + rho[j]);
          const float coh =
              within ? -kij * scale * akinci2013::cohesion_force_in(r * inv_hc) / r : 0.0f;
          lax[l] += coh * dx;
          lay[l] += coh * dy;
          laz[l] += coh * dz;
        }
      }
      f.ax[i] += lane_sum(lax);
      f.ay[i] += lane_sum(lay);
      f.az[i] += lane_sum(laz);
    }
  }
}

/// Sum of the tangential parts of the Abe forces (along the solid), in blocks of fixed size
/// added in block order: the same float result for any thread count.
Vec3 World::Impl::sum_tangential_ift_force() const {
  constexpr std::size_t kBlock = 4096;
  const std::size_t n = f.size(), blocks = (n + kBlock - 1) / kBlock;
  std::vector<Vec3> partial(blocks);
#pragma omp parallel for schedule(static) num_threads(thread_count())
  for (std::int64_t bb = 0; bb < static_cast<std::int64_t>(blocks); ++bb) {
    const auto b0 = static_cast<std::size_t>(bb) * kBlock;
    Vec3 acc;
    for (std::size_t i = b0; i < std::min(n, b0 + kBlock); ++i) {
      if (!(f.flags[i] & kReceivesIft)) continue;
      // tangential part with respect to the nearest boundary particle's normal
      const auto j = static_cast<std::size_t>(nearest[i]);
      const Vec3 nb{b.nx[j], b.ny[j], b.nz[j]};
      const Vec3 fi{f.fift_x[i], f.fift_y[i], f.fift_z[i]};
      acc += fi - nb * dot(fi, nb);
    }
    partial[static_cast<std::size_t>(bb)] = acc;
  }
  Vec3 total;
  for (const Vec3& p : partial) total += p;
  return total;
}

// ---------------------------------------------------------------------------------------------
// 5. Kinetic contact angle (Sato, Moriya & Takahashi, Eq. 4) on the particles that received the
//    Abe force, as a velocity-capped resistance on the predicted relative velocity.
// ---------------------------------------------------------------------------------------------
void World::Impl::phase_kinetic(float dt) {
  const auto n = static_cast<std::int64_t>(f.size());
  const float gamma = scene.fluid.surface_tension, s = k.spacing, m = k.mass;
  // The Abe force is a pull of the solid on the contact line; on a drop whose contact line is
  // longer at the back than at the front its sum has a forward part, and the drop propels
  // itself (measured before this correction: a drop drifted at 14 mm/s with no push, and its
  // contact-line particles ran at 0.12 m/s while the drop moved at 0.015 m/s). The net part
  // along the solid is therefore spread evenly over the liquid: the model shapes the drop and
  // the solid may still pull it normally (that part sets the contact angle), but it exerts no
  // net force along the surface; resistance to sliding comes from the kinetic term alone.
  const Vec3 net = sum_tangential_ift_force();
  const Vec3 net_acc = n > 0 ? net * (1.0f / (m * float(n))) : Vec3{};
#pragma omp parallel num_threads(thread_count())
  {
    std::vector<uint32_t> js;  // neighbour lists, for abe_direction
#pragma omp for schedule(static)
    for (std::int64_t ii = 0; ii < n; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      f.ax[i] -= net_acc.x;
      f.ay[i] -= net_acc.y;
      f.az[i] -= net_acc.z;
      f.fca_x[i] = f.fca_y[i] = f.fca_z[i] = 0;
      if (!(f.flags[i] & kReceivesKinetic)) continue;
      const SolidWetting& w = wetting[static_cast<std::size_t>(f.solid[i])];
      // f^_ift: the direction of the Abe force, or where k_ift is 0 (no force to read it
      // from) the direction it would have, the sum of unit(x_j - x_i).
      const Vec3 fdir = w.k_ift != 0 ? normalized(Vec3{f.fift_x[i], f.fift_y[i], f.fift_z[i]})
                                     : normalized(abe_direction(i, js));
      kinetic_resistance(i, w.k_ca, fdir, gamma, s, m, dt);
    }
  }
}

Vec3 World::Impl::abe_direction(std::size_t i, std::vector<uint32_t>& js) const {
  const int count = fluid_neighbour_list(i, js);
  const float xi = f.x[i], yi = f.y[i], zi = f.z[i];
  Vec3 u;
  for (int q = 0; q < count; ++q) {
    const uint32_t j = js[static_cast<std::size_t>(q)];
    if (j == i) continue;
    const Vec3 d{f.x[j] - xi, f.y[j] - yi, f.z[j] - zi};
    const float r = length(d);
    if (r > 0) u = u + d * (1.0f / r);
  }
  return u;
}

void World::Impl::kinetic_resistance(std::size_t i, float k_ca, Vec3 fdir, float gamma, float s,
                                     float m, float dt) {
  if (length(fdir) == 0) return;
  // Relative to the solid, which is static.
  const Vec3 vnow{f.vx[i], f.vy[i], f.vz[i]};
  const Vec3 vpred = vnow + Vec3{f.ax[i], f.ay[i], f.az[i]} * dt;
  // Direction: the particle's velocity (Eq. 4); at rest, the velocity this step's other
  // forces would give it, so that the term acts as static friction.
  const bool moving = length(vnow) > kinetic_contact_angle::kRestSpeed;
  const Vec3 vhat = normalized(moving ? vnow : vpred);
  if (length(vhat) == 0) return;
  const float along = dot(vpred, vhat);  // what the step would leave along v^
  if (along <= 0) return;
  const float dv =
      kinetic_contact_angle::velocity_reduction(along, dot(vhat, fdir), k_ca, gamma, s, m, dt);
  const Vec3 acc = vhat * (-dv / dt);
  f.ax[i] += acc.x;
  f.ay[i] += acc.y;
  f.az[i] += acc.z;
  f.fca_x[i] = m * acc.x;
  f.fca_y[i] = m * acc.y;
  f.fca_z[i] = m * acc.z;
}

// ---------------------------------------------------------------------------------------------
// 6. Symplectic Euler, then a backstop against tunnelling: a particle found behind the tangent
//    plane of its nearest boundary particle is put back on it and loses its inward velocity.
// ---------------------------------------------------------------------------------------------
void World::Impl::phase_integrate(float dt) {
  const auto n = static_cast<std::int64_t>(f.size());
  float vmax = 0, amax = 0;
#pragma omp parallel for schedule(static) num_threads(thread_count()) reduction(max : vmax, amax)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    float vx = f.vx[i] + dt * f.ax[i], vy = f.vy[i] + dt * f.ay[i], vz = f.vz[i] + dt * f.az[i];
    float x = f.x[i] + dt * vx, y = f.y[i] + dt * vy, z = f.z[i] + dt * vz;
    if (nearest[i] >= 0) {
      const auto j = static_cast<std::size_t>(nearest[i]);
      const float nx = b.nx[j], ny = b.ny[j], nz = b.nz[j];
      const float d = (x - b.x[j]) * nx + (y - b.y[j]) * ny + (z - b.z[j]) * nz;
      if (d < 0) {
        x -= d * nx;
        y -= d * ny;
        z -= d * nz;
        const float vn = vx * nx + vy * ny + vz * nz;  // static solid
        if (vn < 0) {
          vx -= vn * nx;
          vy -= vn * ny;
          vz -= vn * nz;
        }
      }
    }
    f.vx[i] = vx;
    f.vy[i] = vy;
    f.vz[i] = vz;
    f.x[i] = x;
    f.y[i] = y;
    f.z[i] = z;
    vmax = std::max(vmax, vx * vx + vy * vy + vz * vz);
    amax = std::max(amax, f.ax[i] * f.ax[i] + f.ay[i] * f.ay[i] + f.az[i] * f.az[i]);
  }
  max_speed = std::sqrt(vmax);
  max_accel = std::sqrt(amax);
}

// ---------------------------------------------------------------------------------------------

World::World(const SceneConfig& scene) : impl_(std::make_unique<Impl>(scene)) {}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

void World::step(double max_dt) {
  Impl& w = *impl_;
  if (!(max_dt > 0)) return;
  const double dt = std::min(w.compute_dt(), max_dt);
  // A state whose speed or acceleration is not finite gives no time step; returning would
  // leave every `while (time < end) step(end - time)` loop spinning at the same time.
  if (!(dt > 0))
    throw std::runtime_error("step " + std::to_string(w.steps) + ", t = " + std::to_string(w.t) +
                             " s: no time step (largest speed " + std::to_string(w.max_speed) +
                             " m/s, acceleration " + std::to_string(w.max_accel) +
                             " m/s^2): the state is not finite");
  const auto dtf = static_cast<float>(dt);
  auto t0 = Clock::now();
  w.phase_neighbour_search();
  w.profile.neighbour_search += seconds_since(t0);
  t0 = Clock::now();
  w.phase_density();
  w.profile.density += seconds_since(t0);
  t0 = Clock::now();
  w.phase_normals();
  w.profile.normals += seconds_since(t0);
  t0 = Clock::now();
  w.phase_forces(dtf);
  w.profile.forces += seconds_since(t0);
  t0 = Clock::now();
  w.phase_kinetic(dtf);
  w.profile.kinetic += seconds_since(t0);
  t0 = Clock::now();
  w.phase_integrate(dtf);
  w.profile.integrate += seconds_since(t0);
  w.t += dt;
  w.last_dt = dt;
  ++w.steps;
  ++w.profile.steps;
  // simulation.settle_time: a gentle deposit. The step's own speed limit (max_speed) is the
  // undamped one, so the next dt is, if anything, a little conservative.
  if (w.t <= w.scene.simulation.settle_time) {
    const auto damp = static_cast<float>(std::exp(-dt / double(w.k.settle_damping)));
    for (std::vector<float>* v : {&w.f.vx, &w.f.vy, &w.f.vz})
      for (float& c : *v) c *= damp;
  }
}

void World::refresh() {
  Impl& w = *impl_;
  w.phase_neighbour_search();
  w.phase_density();
  w.phase_normals();
  w.phase_forces(static_cast<float>(w.compute_dt()));
}

double World::time() const {
  return impl_->t;
}
std::int64_t World::steps() const {
  return impl_->steps;
}
double World::last_dt() const {
  return impl_->last_dt;
}
double World::next_dt() const {
  return impl_->compute_dt();
}
const SceneConfig& World::scene() const {
  return impl_->scene;
}
const Constants& World::constants() const {
  return impl_->k;
}
const FluidParticles& World::fluid() const {
  return impl_->f;
}
const BoundaryParticles& World::boundary() const {
  return impl_->b;
}
const StepProfile& World::profile() const {
  return impl_->profile;
}
void World::reset_profile() {
  impl_->profile = {};
}
void World::set_threads(int threads) {
  impl_->threads = std::max(0, threads);
}
int World::threads() const {
  return impl_->thread_count();
}
void World::set_user_acceleration(Vec3 a) {
  impl_->user_accel = a;
}

int World::ift_particle_count() const {
  int c = 0;
  for (uint8_t fl : impl_->f.flags) c += (fl & kReceivesIft) ? 1 : 0;
  return c;
}

float World::max_density_error() const {
  float e = 0;
  for (float rho : impl_->f.density) e = std::max(e, (rho - impl_->k.rho0) / impl_->k.rho0);
  return e;
}

float World::mean_density_error() const {
  const auto& d = impl_->f.density;
  if (d.empty()) return 0;
  double e = 0;
  for (float rho : d) e += std::max(0.0f, (rho - impl_->k.rho0) / impl_->k.rho0);
  return static_cast<float>(e / double(d.size()));
}

std::size_t World::memory_bytes() const {
  const Impl& w = *impl_;
  auto cap = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  return w.f.bytes() + w.b.bytes() + w.fluid_grid.bytes() + w.boundary_grid.bytes() +
         cap(w.nearest) + cap(w.layer_share) + cap(w.order) + cap(w.scratch_f) + cap(w.scratch_u) +
         cap(w.fluid_mask);
}

float World::kinetic_energy() const {
  const auto& f = impl_->f;
  double e = 0;
  for (std::size_t i = 0; i < f.size(); ++i)
    e += double(f.vx[i]) * f.vx[i] + double(f.vy[i]) * f.vy[i] + double(f.vz[i]) * f.vz[i];
  return static_cast<float>(0.5 * impl_->k.mass * e);
}

float World::total_mass() const {
  return impl_->k.mass * static_cast<float>(impl_->f.size());
}

SurfacePlane World::contact_plane() const {
  const Impl& w = *impl_;
  const std::size_t ns = w.scene.solids.size();
  if (ns == 0) return {};
  // The solid with most near-solid fluid particles; its plane from the boundary particles
  // those fluid particles are nearest to (mean position and mean normal).
  std::vector<int> votes(ns, 0);
  for (std::size_t i = 0; i < w.f.size(); ++i)
    if ((w.f.flags[i] & kNearSolid) && w.f.solid[i] >= 0) ++votes[w.f.solid[i]];
  const auto best =
      static_cast<int16_t>(std::max_element(votes.begin(), votes.end()) - votes.begin());
  Vec3 p, nrm;
  int count = 0;
  for (std::size_t i = 0; i < w.f.size(); ++i) {
    if (!(w.f.flags[i] & kNearSolid) || w.f.solid[i] != best || w.nearest[i] < 0) continue;
    const auto j = static_cast<std::size_t>(w.nearest[i]);
    p += Vec3{w.b.x[j], w.b.y[j], w.b.z[j]};
    nrm += Vec3{w.b.nx[j], w.b.ny[j], w.b.nz[j]};
    ++count;
  }
  if (count == 0) {
    // Nothing touches yet: the solid's top face through its centre after tilt.
    const SolidConfig& sd = w.scene.solids[static_cast<std::size_t>(best)];
    const Mat3 r = rotation_xyz_deg(sd.tilt_deg);
    if (sd.shape == SolidShape::kPlane) return {sd.point, r * normalized(sd.normal)};
    const Vec3 c = solid_centre(sd);
    const Vec3 up = r * Vec3{0, 1, 0};
    return {c + up * (0.5f * (sd.max.y - sd.min.y)), up};
  }
  return {p / float(count), normalized(nrm)};
}

DropMetrics World::measure(Vec3 motion_hint, bool fit_young_laplace) const {
  const Impl& w = *impl_;
  MeasureInput in;
  in.x = w.f.x.data();
  in.y = w.f.y.data();
  in.z = w.f.z.data();
  in.vx = w.f.vx.data();
  in.vy = w.f.vy.data();
  in.vz = w.f.vz.data();
  in.count = w.f.size();
  in.spacing = w.k.spacing;
  in.particle_volume = w.k.mass / w.k.rho0;
  in.plane = contact_plane();
  in.motion_hint = motion_hint;
  in.fit_young_laplace = fit_young_laplace;
  // Gravity towards the plane sets the Young–Laplace shape the angle is fitted with.
  const float g_n = -dot(w.scene.simulation.gravity, normalized(in.plane.normal));
  if (g_n > 0) in.capillary_length = std::sqrt(w.scene.fluid.surface_tension / (w.k.rho0 * g_n));
  return measure_drop(in);
}

void World::set_wetting(std::size_t solid, const WettingConfig& wetting) {
  Impl& w = *impl_;
  if (solid >= w.scene.solids.size())
    throw std::invalid_argument("solids[" + std::to_string(solid) +
                                "]: no such solid (the scene has " +
                                std::to_string(w.scene.solids.size()) + ")");
  SceneConfig trial = w.scene;
  trial.solids[solid].wetting = wetting;
  if (std::string msg = validate(trial); !msg.empty()) throw std::invalid_argument(msg);
  w.scene.solids[solid].wetting = wetting;
  w.resolve_wetting(solid);
}

void World::set_gravity(Vec3 g) {
  impl_->scene.simulation.gravity = g;
}

std::size_t World::add_drop(const DropConfig& drop) {
  Impl& w = *impl_;
  SceneConfig trial = w.scene;
  trial.drops.push_back(drop);
  if (std::string msg = validate(trial); !msg.empty()) throw std::invalid_argument(msg);
  const std::vector<Vec3> pos = sample_drop(drop, w.k.spacing);
  w.check_clear_of_solids(pos, 0, pos.size(), w.scene.drops.size());
  w.scene.drops.push_back(drop);
  const std::size_t n0 = w.f.size();
  w.f.resize(n0 + pos.size());
  w.nearest.resize(w.f.size(), -1);
  for (std::size_t k = 0; k < pos.size(); ++k) {
    const std::size_t i = n0 + k;
    w.f.x[i] = pos[k].x;
    w.f.y[i] = pos[k].y;
    w.f.z[i] = pos[k].z;
    w.f.vx[i] = drop.velocity.x;
    w.f.vy[i] = drop.velocity.y;
    w.f.vz[i] = drop.velocity.z;
    w.f.id[i] = w.next_id++;
    const float m = 2.0f * w.k.h;  // keep the new particles inside the domain
    w.domain_lo = {std::min(w.domain_lo.x, pos[k].x - m), std::min(w.domain_lo.y, pos[k].y - m),
                   std::min(w.domain_lo.z, pos[k].z - m)};
    w.domain_hi = {std::max(w.domain_hi.x, pos[k].x + m), std::max(w.domain_hi.y, pos[k].y + m),
                   std::max(w.domain_hi.z, pos[k].z + m)};
  }
  w.max_speed = std::max(w.max_speed, length(drop.velocity));
  return pos.size();
}

Vec3 World::domain_lo() const {
  return impl_->domain_lo;
}
Vec3 World::domain_hi() const {
  return impl_->domain_hi;
}

void World::set_domain(Vec3 lo, Vec3 hi) {
  impl_->domain_lo = lo;
  impl_->domain_hi = hi;
}

// ---------------------------------------------------------------------------------------------
// State save / restore (checkpoints, retries). Self-contained: reads and writes Impl fields only.
// ---------------------------------------------------------------------------------------------

void World::save_state(WorldState& out) const {
  const Impl& w = *impl_;
  out.x = w.f.x;
  out.y = w.f.y;
  out.z = w.f.z;
  out.vx = w.f.vx;
  out.vy = w.f.vy;
  out.vz = w.f.vz;
  out.id = w.f.id;
  out.time = w.t;
  out.steps = w.steps;
  out.last_dt = w.last_dt;
  out.max_speed = w.max_speed;
  out.max_accel = w.max_accel;
  out.user_acceleration = w.user_accel;
  out.gravity = w.scene.simulation.gravity;
  out.next_id = w.next_id;
  out.domain_lo = w.domain_lo;
  out.domain_hi = w.domain_hi;
  out.wetting.resize(w.scene.solids.size());
  for (std::size_t i = 0; i < w.scene.solids.size(); ++i)
    out.wetting[i] = w.scene.solids[i].wetting;
  out.drops = w.scene.drops;
}

void World::restore_state(const WorldState& s) {
  Impl& w = *impl_;
  const std::size_t n = s.x.size();
  if (s.y.size() != n || s.z.size() != n || s.vx.size() != n || s.vy.size() != n ||
      s.vz.size() != n || s.id.size() != n)
    throw std::invalid_argument("world state: particle arrays differ in length");
  if (s.wetting.size() != w.scene.solids.size())
    throw std::invalid_argument("world state: " + std::to_string(s.wetting.size()) +
                                " solids, the scene has " + std::to_string(w.scene.solids.size()));
  SceneConfig trial = w.scene;
  for (std::size_t i = 0; i < s.wetting.size(); ++i) trial.solids[i].wetting = s.wetting[i];
  trial.drops = s.drops;
  trial.simulation.gravity = s.gravity;
  if (std::string msg = validate(trial); !msg.empty())
    throw std::invalid_argument("world state: " + msg);
  w.scene = std::move(trial);
  for (std::size_t i = 0; i < w.scene.solids.size(); ++i) w.resolve_wetting(i);
  w.f.resize(n);
  w.f.x = s.x;
  w.f.y = s.y;
  w.f.z = s.z;
  w.f.vx = s.vx;
  w.f.vy = s.vy;
  w.f.vz = s.vz;
  w.f.id = s.id;
  w.nearest.assign(n, -1);
  w.t = s.time;
  w.steps = s.steps;
  w.last_dt = s.last_dt;
  w.max_speed = s.max_speed;
  w.max_accel = s.max_accel;
  w.user_accel = s.user_acceleration;
  w.next_id = s.next_id;
  w.domain_lo = s.domain_lo;
  w.domain_hi = s.domain_hi;
}

}  // namespace shizuku
