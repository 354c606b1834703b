// The simulation world: fluid and boundary particles, solids, and one step function whose
// phases are timed into a StepProfile. No I/O, no GUI, no globals: worlds are independent.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "shizuku/config.hpp"
#include "shizuku/measure.hpp"
#include "shizuku/vec3.hpp"

namespace shizuku {

/// Per-particle flags (bit set).
enum ParticleFlag : uint8_t {
  kNearSolid = 1,    ///< within the wetting band of a solid
  kReceivesIft = 2,  ///< receives Abe interfacial tension (the red particles)
  /// receives the kinetic contact-angle resistance (k_ca > 0): the kReceivesIft particles,
  /// or where k_ift is 0 (no Abe force: the relaxing liquid) every particle near the solid
  kReceivesKinetic = 4,
};

/// Fluid particles as struct-of-arrays. The state (x, v, id) is what a step advances and what
/// every sort permutes; everything else is derived within a step and valid after it.
struct FluidParticles {
  // --- state ---
  std::vector<float> x, y, z;     ///< position [m]
  std::vector<float> vx, vy, vz;  ///< velocity [m/s]
  std::vector<uint32_t> id;       ///< stable particle id (creation order)
  // --- derived in a step ---
  std::vector<float> density;   ///< [kg/m^3]
  std::vector<float> pressure;  ///< [Pa]
  /// Akinci 2013 surface normal (h * colour gradient) [-]; computed only when the curvature
  /// term that reads it is on (fluid.curvature > 0), zero otherwise.
  std::vector<float> nx, ny, nz;
  std::vector<float> ax, ay, az;              ///< total acceleration of the last step [m/s^2]
  std::vector<float> fift_x, fift_y, fift_z;  ///< Abe interfacial tension force [N]
  std::vector<float> fca_x, fca_y, fca_z;     ///< kinetic contact-angle force applied [N]
  std::vector<uint16_t> neighbours;           ///< N_i: fluid neighbours within h (self excluded)
  std::vector<int16_t> solid;                 ///< nearest solid within h, -1 if none
  std::vector<uint8_t> flags;                 ///< ParticleFlag bits

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n);
  std::size_t bytes() const;
};

/// Boundary particles (Akinci et al. 2012) sampled on the solids' surfaces.
/// Solids are static: a fluid particle's velocity relative to a solid is its own velocity (a
/// moving solid would carry one rigid motion per solid, not a velocity per particle).
struct BoundaryParticles {
  std::vector<float> x, y, z;     ///< position [m]
  std::vector<float> nx, ny, nz;  ///< outward surface normal [-]
  std::vector<float> psi;         ///< Psi_b = rho0 * V_b, V_b = 1 / sum_k W_bk [kg]
  std::vector<int16_t> solid;     ///< owning solid index
  std::size_t size() const { return x.size(); }
  std::size_t bytes() const;
};

/// Wall-clock seconds spent in each phase, accumulated over steps.
struct StepProfile {
  double neighbour_search = 0;  ///< sort by cell + grid build
  double density = 0;           ///< density, pressure, neighbour counts, near-solid test
  double normals = 0;           ///< Akinci surface normals
  double forces = 0;            ///< pressure, viscosity, cohesion, curvature, wetting forces
  double kinetic = 0;           ///< kinetic contact angle (velocity-capped resistance)
  double integrate = 0;         ///< symplectic Euler, solid collision backstop, dt
  std::int64_t steps = 0;
  double total() const {
    return neighbour_search + density + normals + forces + kinetic + integrate;
  }
};

/// Derived constants of a scene, fixed at construction.
struct Constants {
  float spacing = 0;            ///< s [m]
  float h = 0;                  ///< support radius 2 s [m]
  float mass = 0;               ///< particle mass [kg]
  float boundary_spacing = 0;   ///< spacing of boundary particles on solid surfaces [m]
  float rho0 = 0;               ///< rest density [kg/m^3]
  float sound_speed = 0;        ///< c_s [m/s]
  float stiffness = 0;          ///< Tait B = rho0 c_s^2 / 7 [Pa]
  float cohesion_pressure = 0;  ///< background pressure balancing cohesion in the bulk [Pa]
  float adhesion_pressure = 0;  ///< wall background balancing adhesion, per unit beta [Pa]
  float capillary_dt = 0;       ///< sqrt(rho s^3 / (2 pi gamma)) [s] (Brackbill et al. 1992)
  float viscous_dt = 0;         ///< 0.125 h^2 / nu [s]
  float settle_damping = 0;     ///< damping time of simulation.settle_time, resolved [s]; 0 if off
};

/// The full dynamic state of a World: everything a step reads that a step or the live-editing
/// calls change. A world built from the same scene and given this state continues bitwise as
/// the world it was saved from (checkpoints, retries after an instability). Derived
/// per-particle data (density, forces, flags) is not part of it: the next step recomputes it.
struct WorldState {
  std::vector<float> x, y, z;          ///< fluid positions, in the world's current order [m]
  std::vector<float> vx, vy, vz;       ///< fluid velocities [m/s]
  std::vector<uint32_t> id;            ///< stable particle ids
  double time = 0;                     ///< simulated time [s]
  std::int64_t steps = 0;              ///< steps taken
  double last_dt = 0;                  ///< the last step's dt [s]
  float max_speed = 0;                 ///< largest speed of the last step (feeds the next dt) [m/s]
  float max_accel = 0;                 ///< largest acceleration of the last step [m/s^2]
  Vec3 user_acceleration;              ///< set_user_acceleration [m/s^2]
  Vec3 gravity;                        ///< set_gravity / the scene's gravity [m/s^2]
  uint32_t next_id = 0;                ///< id of the next particle add_drop creates
  Vec3 domain_lo, domain_hi;           ///< set_domain / grown by add_drop [m]
  std::vector<WettingConfig> wetting;  ///< per solid, as set by the scene or set_wetting
  std::vector<DropConfig> drops;       ///< the scene's drops plus those add_drop added
};

class World {
 public:
  /// Builds the world: validates the scene (throws std::invalid_argument with a message that
  /// names the key), samples solids into boundary particles and drops into fluid particles.
  explicit World(const SceneConfig& scene);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  /// Advances by one time step (automatic or fixed, see SimulationConfig::time_step).
  /// `max_dt` clips the step, e.g. to land exactly on an output time; max_dt <= 0 does
  /// nothing. Throws std::runtime_error, naming the step, where the state gives no time step
  /// (a speed or acceleration that is NaN or Inf), rather than returning without advancing.
  void step(double max_dt = 1e30);

  /// Computes the derived per-particle data (density, pressure, neighbour counts, flags,
  /// forces) for the current state without advancing time.
  void refresh();

  double time() const;
  std::int64_t steps() const;
  double last_dt() const;
  /// The time step the next step() would take (before clipping).
  double next_dt() const;

  const SceneConfig& scene() const;
  const Constants& constants() const;
  const FluidParticles& fluid() const;
  const BoundaryParticles& boundary() const;
  const StepProfile& profile() const;
  void reset_profile();

  /// Threads used by the parallel loops (0 = all). Results do not depend on it.
  void set_threads(int threads);
  int threads() const;

  /// Extra uniform acceleration applied to the fluid from now on (viewer pushes) [m/s^2].
  void set_user_acceleration(Vec3 a);

  /// Replaces the wetting of solid `solid` from now on (viewer sliders, calibration). Degrees
  /// are resolved to constants as at construction. Throws std::invalid_argument on bad values.
  void set_wetting(std::size_t solid, const WettingConfig& wetting);
  /// Gravity from now on [m/s^2]. Tilting a plate is the same as turning gravity.
  void set_gravity(Vec3 g);
  /// Adds a drop's particles (sampled as at construction) with fresh ids and returns how many.
  /// The domain grows to hold them; the time-step constants (sound speed) stay those of the
  /// scene. Throws std::invalid_argument if the drop is invalid or overlaps a solid.
  std::size_t add_drop(const DropConfig& drop);
  /// Fluid particles outside [domain_lo, domain_hi] are removed at the next step [m].
  Vec3 domain_lo() const;
  Vec3 domain_hi() const;
  void set_domain(Vec3 lo, Vec3 hi);

  /// Copies the dynamic state into `out` (reusing its capacity: cheap enough for every step).
  void save_state(WorldState& out) const;
  WorldState save_state() const {
    WorldState s;
    save_state(s);
    return s;
  }
  /// Replaces the dynamic state with one saved from a world built from the same scene. Throws
  /// std::invalid_argument (and changes nothing) if the arrays disagree in size or the number
  /// of solids differs. Derived data is stale until the next step() or refresh().
  void restore_state(const WorldState& state);

  /// Fluid particles that received Abe interfacial tension in the last step.
  int ift_particle_count() const;
  /// Largest (rho - rho0) / rho0 over fluid particles in the last step.
  float max_density_error() const;
  /// Mean of max(0, rho - rho0) / rho0 over fluid particles in the last step.
  float mean_density_error() const;
  /// Bytes of memory the world holds: fluid and boundary particles, both grids, the neighbour
  /// masks and the per-step scratch (capacities, i.e. what is allocated).
  std::size_t memory_bytes() const;
  float kinetic_energy() const;  ///< [J]
  float total_mass() const;      ///< [kg]

  /// The plane of the solid the drop rests on (the solid with most fluid particles in its band;
  /// the first solid if none). For measurements.
  SurfacePlane contact_plane() const;
  /// Measures the largest drop on its contact plane (see measure.hpp); without
  /// `fit_young_laplace` its young_laplace_angle is NaN, and the measurement ~40x cheaper.
  DropMetrics measure(Vec3 motion_hint = {}, bool fit_young_laplace = true) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace shizuku
