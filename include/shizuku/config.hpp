// Scene configuration: plain structs with SI units and defaults (DESIGN.md §3).
// The io layer fills them from JSON; the core validates and consumes them. Nothing here
// touches files: a mesh solid carries its triangles, already loaded.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "shizuku/vec3.hpp"

namespace shizuku {

/// Which wetting model acts between a solid and the liquid.
enum class WettingModel {
  kAbe,     ///< Abe et al. 2009 interfacial tension (+ Sato et al. kinetic contact angle)
  kAkinci,  ///< Akinci et al. 2013 adhesion (comparison model)
  kNone,    ///< no wetting force: the boundary only repels
};

struct WettingConfig {
  WettingModel model = WettingModel::kAbe;
  /// Abe strength k_ift in units of gamma * s (surface tension x particle spacing, the
  /// capillary force on one particle). Positive pulls contact-line particles towards their
  /// neighbours (raises the contact angle); negative pushes them outward (lowers it).
  float k_ift = 0.0f;
  /// Abe neighbour threshold c: the force acts only where N_i < c (N_i = fluid neighbours
  /// within the support radius). 0 disables the threshold (every near-solid particle).
  float c = 15.0f;
  /// Kinetic contact angle strength k_ca in units of gamma * s (Sato, Moriya & Takahashi);
  /// 0 = off.
  float k_ca = 0.0f;
  /// Width of the near-solid band [m], measured from a particle's surface (centre distance
  /// minus half a spacing) to the nearest boundary particle. Negative = one particle spacing.
  float band = -1.0f;
  /// Adhesion coefficient beta [-] (Akinci 2013 adhesion kernel): the wetting base of the abe
  /// model and the whole of the akinci model. beta = 1 is about where complete wetting begins
  /// without Abe forces; 0.9 with k_ift = 0 gives about 70 degrees (docs/models.md).
  float beta = 0.9f;
  /// The solid's colour in the surface normals of the curvature term [-], 0-3: its particles
  /// join the colour field with this weight (by their volume Psi_b / rho0). 0 (the default, as
  /// in Akinci 2013) counts the solid as air, so the liquid-solid interface carries the
  /// curvature term's share of the tension as if it were a free surface; more lowers the
  /// angle (the normal on a flat wall vanishes near 0.7). Past 0.7 it also takes the curvature
  /// force out of the liquid's first layers on the solid, a share growing to all of it at 1.2
  /// (the wetted layer, surface_tension/wetted_layer.hpp). It acts only with
  /// fluid.curvature > 0; the relaxing liquid's angles below its beta table are set by it
  /// (docs/models.md).
  float colour = 0.0f;
  /// Target static contact angle [deg] when given in degrees (< 0 when raw constants are used).
  float contact_angle_deg = -1.0f;
  /// Hysteresis (advancing - receding) target [deg], < 0 when not given.
  float hysteresis_deg = -1.0f;
  /// Name of the material preset the angles came from, if any.
  std::string material;
  /// The raw constants (kRawWettingKeys) the scene gave, with the values it gave: where angles in
  /// degrees set one of them to another value, calibration::wetting_notes says so.
  struct Given {
    std::string key;
    float value = 0;
  };
  std::vector<Given> raw_given;
};

/// The wetting constants a scene may give raw, all of which angles in degrees may set.
inline constexpr const char* kRawWettingKeys[] = {"k_ift", "c", "beta", "colour", "k_ca"};
/// The value of one of kRawWettingKeys in `w`; NaN for another key.
float raw_wetting_value(const WettingConfig& w, std::string_view key);

enum class SolidShape { kPlane, kBox, kMesh };

struct Triangle {
  Vec3 a, b, c;
};

struct SolidConfig {
  std::string name = "solid";
  SolidShape shape = SolidShape::kBox;
  // box: axis-aligned extent before tilting [m]
  Vec3 min{-0.01f, -0.001f, -0.01f};
  Vec3 max{0.01f, 0.0f, 0.01f};
  // plane: a square patch through `point` with unit `normal`, half-size `half_size` [m]
  Vec3 point{0, 0, 0};
  Vec3 normal{0, 1, 0};
  float half_size = 0.01f;
  // mesh: triangles in scene coordinates [m] (loaded by io from `file`)
  std::string file;
  std::vector<Triangle> triangles;
  /// Rotation about the solid's own centre, degrees about x, y, z applied in that order.
  Vec3 tilt_deg{0, 0, 0};
  WettingConfig wetting;
};

/// The centre `tilt_deg` rotates a solid about: a box's centre, a plane's point, a mesh's
/// bounding-box centre (the origin for a mesh without triangles). The core samples the solid
/// and the exporters draw it tilted about this point.
Vec3 solid_centre(const SolidConfig& solid);

struct DropConfig {
  Vec3 center{0, 0.0012f, 0};
  /// Radius [m]; used when `particles` is 0.
  float radius = 1.0e-3f;
  /// Exact particle count (the paper's 150-particle drops); 0 = use radius.
  int particles = 0;
  Vec3 velocity{0, 0, 0};
  /// < 0: a sphere around `center`. Otherwise the drop is deposited as a spherical cap with
  /// this contact angle [deg] and the same volume (radius or particle count), its flat base's
  /// lowest particle layer at `center` and its axis along +y.
  float cap_angle_deg = -1.0f;
};

/// Radius, in spacings, of the sphere that `particles` particles of volume s^3 fill.
float sphere_radius_in_spacings(int particles);

/// The drop's radius [m] at particle spacing `spacing`: the sphere its particle count fills,
/// or `radius` when it is given by radius (particles 0).
float equivalent_radius(const DropConfig& d, float spacing);

/// A uniform acceleration [m/s^2] applied to all fluid particles for start <= t < end [s].
struct ForceConfig {
  Vec3 acceleration{0, 0, 0};
  float start = 0.0f;
  float end = 1e30f;
};

/// Which particle liquid the fluid is (docs/models.md, "A liquid that relaxes").
enum class LiquidModel {
  /// Akinci 2013 pair cohesion at full weight: the default, with the Abe k_ift table. It has a
  /// yield stress: drops keep what their spreading left (docs/calibration.md).
  kCohesive,
  /// Half the cohesion with the central curvature term (cohesion 0.5, curvature 0.19), and a
  /// wall that balances adhesion on every particle at rest height, whatever its density: drops
  /// relax to one angle, set by beta (its own table, about 102-175 deg; below, by
  /// the solid's colour).
  kRelaxing,
  /// The cohesion reaching 3 spacings at 2.2 times its weight, no curvature term, and the
  /// relaxing liquid's balanced wall: no yield stress, so drops from 1 mm to puddles take the
  /// Young-Laplace shape of one angle, set by beta (its own table; docs/models.md, "A longer
  /// cohesion").
  kLongRange,
};

struct FluidConfig {
  /// The particle liquid. kRelaxing and kLongRange also set the defaults of cohesion, curvature
  /// and cohesion_range (the scene reader applies them; in code, start from relaxing_liquid()
  /// or long_range_liquid()).
  LiquidModel liquid = LiquidModel::kCohesive;
  float density = 1000.0f;          ///< rest density rho0 [kg/m^3]
  float surface_tension = 0.0728f;  ///< gamma [N/m], drives the Akinci 2013 cohesion
  float viscosity = 0.001f;         ///< dynamic viscosity mu [Pa s]
  /// Artificial (Monaghan) viscosity alpha [-], for stability of the weakly compressible solver.
  float artificial_viscosity = 0.05f;
  /// Speed of sound [m/s]; <= 0 chooses it from the scene (see docs/models.md).
  float sound_speed = 0.0f;
  /// Weight of the Akinci 2013 cohesion relative to gamma [-]. 1 (the default) makes gamma the
  /// cohesion's Kirkwood-Buff tension; the cohesion alone gives the liquid a yield stress
  /// (docs/calibration.md). The relaxing liquid uses 0.5 with curvature 0.19.
  float cohesion = 1.0f;
  /// Support of the Akinci 2013 cohesion in particle spacings [-], 2 (the SPH kernel's h) to
  /// kMaxCohesionRange, at the same tension (the force scaled by (2 / range)^5). At 3 the free
  /// hemisphere that the default liquid freezes rounds into a sphere; the angle tables are
  /// measured at 2, so angles in degrees need 2 (docs/models.md).
  float cohesion_range = 2.0f;
  /// Weight of the Akinci 2013 curvature term relative to gamma s [-], projected on the pair
  /// direction (central). Off by default (docs/models.md).
  float curvature = 0.0f;
  /// XSPH velocity averaging epsilon [-] (Monaghan 1989), applied as a viscosity; 0 = off.
  float xsph = 0.0f;
};

/// The kernel's support in spacings (h = 2 s), where the cohesion reaches by default, and the
/// farthest fluid.cohesion_range (the neighbour grid's cells are one spacing: four cells).
inline constexpr float kKernelSupportInSpacings = 2.0f;
inline constexpr float kMaxCohesionRange = 4.0f;

/// Cohesion and curvature weights of the relaxing liquid, which its beta table is measured at.
/// With half the cohesion, the curvature weight sets the tension a puddle feels: 0.19 carries
/// about gamma (0.1 carried 0.55 gamma; docs/models.md).
inline constexpr float kRelaxingCohesion = 0.5f;
inline constexpr float kRelaxingCurvature = 0.19f;

/// The relaxing liquid (water otherwise): LiquidModel::kRelaxing with its weights.
inline FluidConfig relaxing_liquid() {
  FluidConfig f;
  f.liquid = LiquidModel::kRelaxing;
  f.cohesion = kRelaxingCohesion;
  f.curvature = kRelaxingCurvature;
  return f;
}

/// Cohesion weight and range of the long-range liquid, which its beta table is measured at. At
/// range 3 the yield stress is gone (a free hemisphere rounds up); the weight 2.2 makes a puddle
/// feel gamma (at 1 it felt about half; docs/models.md).
inline constexpr float kLongRangeCohesion = 2.2f;
inline constexpr float kLongRangeCohesionRange = 3.0f;

/// The long-range liquid (water otherwise): LiquidModel::kLongRange with its weights.
inline FluidConfig long_range_liquid() {
  FluidConfig f;
  f.liquid = LiquidModel::kLongRange;
  f.cohesion = kLongRangeCohesion;
  f.curvature = 0.0f;
  f.cohesion_range = kLongRangeCohesionRange;
  return f;
}

/// A liquid with the weights its tables are measured at: FluidConfig{} (cohesive),
/// relaxing_liquid() or long_range_liquid().
inline FluidConfig named_liquid(LiquidModel liquid) {
  if (liquid == LiquidModel::kRelaxing) return relaxing_liquid();
  if (liquid == LiquidModel::kLongRange) return long_range_liquid();
  return FluidConfig{};
}

/// Whether a liquid's wall balances adhesion on every particle at rest height, whatever its
/// density (the relaxing and long-range liquids; the cohesive liquid's wall, Akinci's, only on
/// particles at rest density).
inline bool wall_balances_all(LiquidModel liquid) {
  return liquid != LiquidModel::kCohesive;
}

/// The liquid's name in scenes and summary.json: "cohesive", "relaxing" or "long_range".
const char* liquid_name(LiquidModel liquid);
/// The liquid named `name` (as liquid_name writes it) into `out`; false for another name.
bool parse_liquid(std::string_view name, LiquidModel* out);

/// The most worker threads a scene or --threads may ask for (OpenMP allocates per thread).
inline constexpr int kMaxThreads = 1024;

struct SimulationConfig {
  float particle_spacing = 2.0e-4f;  ///< s [m]; support radius h = 2 s
  float duration = 1.0f;             ///< simulated time [s]
  float time_step = 0.0f;            ///< fixed dt [s]; <= 0 means "auto"
  float cfl = 0.4f;                  ///< CFL number for the automatic time step
  Vec3 gravity{0, -9.81f, 0};        ///< [m/s^2]
  int threads = 0;                   ///< 0 = all hardware threads; at most kMaxThreads
  /// A gentle deposit: until this time the fluid's velocities are multiplied by
  /// exp(-dt / settle_damping) after each step, so a drop spreads onto its solid without the
  /// inertia that would carry it past its footprint; then it moves freely [s]. 0 = off.
  float settle_time = 0.0f;
  /// Damping time of the settle [s]; 0 means "auto": half the capillary time
  /// sqrt(rho R^3 / gamma) of the scene's largest drop (negative values are refused).
  float settle_damping = 0.0f;
};

/// Surface-mesh files written per output frame.
enum class MeshFormat { kNone, kObj, kPly };

struct OutputConfig {
  float every = 0.01f;                  ///< interval between output frames [s]
  bool vtk = false;                     ///< write ParaView frames
  bool pov = false;                     ///< write POV-Ray scenes
  MeshFormat mesh = MeshFormat::kNone;  ///< write the reconstructed fluid surface
};

struct SceneConfig {
  std::string name = "scene";
  SimulationConfig simulation;
  FluidConfig fluid;
  std::vector<SolidConfig> solids;
  std::vector<DropConfig> drops;
  std::vector<ForceConfig> forces;
  OutputConfig output;
};

/// The benchmark scene resized to `particles`: its first drop gets that many particles and sits
/// one spacing above its first solid, which becomes a plate three drop radii wide, so the
/// boundary grows with the drop as in a real scene. Shared by `shizuku bench` and bench/.
SceneConfig resized_bench_scene(const SceneConfig& base, int particles);

/// Checks physical sanity of a configuration. Returns an empty string when valid, otherwise
/// one message naming the key path (e.g. "simulation.particle_spacing: must be > 0, got -1").
std::string validate(const SceneConfig& scene);

}  // namespace shizuku
