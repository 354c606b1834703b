// Sampling solids into boundary particles (Akinci et al. 2012, "Versatile rigid-fluid coupling
// for incompressible SPH"): one layer of particles on the surface at about the fluid spacing,
// each with an outward normal. Psi_b = rho0 / sum_k W_bk is computed by the world.
#pragma once

#include <vector>

#include "shizuku/config.hpp"

namespace shizuku {

struct SurfaceSample {
  std::vector<Vec3> position;
  std::vector<Vec3> normal;
};

/// Samples one solid (tilt applied about its own centre) at spacing s.
SurfaceSample sample_solid(const SolidConfig& solid, float spacing);

/// Signed distance of p to the (tilted) box, negative inside. For plane/mesh: +inf.
float box_signed_distance(const SolidConfig& solid, Vec3 p);

}  // namespace shizuku
