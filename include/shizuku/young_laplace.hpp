// Reference shapes of sessile drops, for validation: the spherical cap (no gravity) and the
// axisymmetric Young–Laplace (Bashforth–Adams) profile under gravity, solved numerically.
#pragma once

#include <vector>

namespace shizuku::reference {

/// An axisymmetric sessile drop resting on a horizontal plane, lengths in metres.
struct SessileDrop {
  double height = 0;             ///< apex above the plane
  double footprint_radius = 0;   ///< radius of the wetted disc
  double volume = 0;             ///< [m^3]
  double apex_radius = 0;        ///< radius of curvature at the apex, b
  double contact_angle_deg = 0;  ///< where the profile ends (young_laplace: the angle asked)
  /// Profile from apex to contact line: (r, z) with z the depth below the apex.
  std::vector<double> r, z;
};

/// Spherical cap of `volume` [m^3] and contact angle `theta_deg` (gravity-free drop).
SessileDrop spherical_cap(double volume, double theta_deg);

/// Young–Laplace sessile drop of `volume` [m^3], contact angle `theta_deg` (1 to 179) and
/// capillary length `capillary_length` = sqrt(gamma / (rho g)) [m]. Integrates the
/// Bashforth–Adams equations in arc length,
///   dr/ds = cos(phi), dz/ds = sin(phi), dphi/ds = 2/b + z/l_c^2 - sin(phi)/r,
/// from the apex to phi = theta, and finds the apex radius b that gives the volume by
/// bisection. Relative accuracy ~1e-6 in height and footprint.
SessileDrop young_laplace(double volume, double theta_deg, double capillary_length);

/// The arc-length step of young_laplace above, in units of min(b, l_c), and the largest one
/// the variants below take.
inline constexpr double kReferenceStep = 2e-4, kMaxStep = 0.1;
/// The same with another step (0 < step <= kMaxStep, else std::invalid_argument): 1e-2 is
/// ~50x faster, with a relative accuracy of ~1e-4 (for a fit to particles, whose surface is
/// known to a fraction of a spacing). The profile keeps a point about every 0.01 min(b, l_c)
/// of arc, or every step where the step is longer.
SessileDrop young_laplace(double volume, double theta_deg, double capillary_length, double step);

/// The Young–Laplace drop of `volume` whose apex radius is `apex_radius` [m]: one integration
/// from the apex until the profile holds the volume; its angle is where it ends (the angle falls
/// as the apex radius grows). Throws where the profile closes first (the angle would pass 179.5
/// deg). For fits, which search the apex radius instead of bisecting it at every angle.
SessileDrop young_laplace_for_apex(double volume, double apex_radius, double capillary_length,
                                   double step);

/// Bond number of a drop: rho g R^2 / gamma with R the radius of the sphere of the same volume.
double bond_number(double volume, double capillary_length);

/// The range angle_for_footprint searches [deg]: a footprint outside what these angles give
/// returns an end of it.
inline constexpr double kFootprintAngleMinDeg = 1.0, kFootprintAngleMaxDeg = 179.0;
/// The contact angle [deg] of the Young–Laplace drop of `volume` whose footprint has radius
/// `footprint_radius` (bisection; clamped to kFootprintAngleMinDeg-kFootprintAngleMaxDeg).
double angle_for_footprint(double volume, double footprint_radius, double capillary_length);
/// The contact angle [deg] of the Young–Laplace drop of `volume` whose apex is `height` above
/// the plane (bisection: the height grows with the angle; clamped to the same range).
double angle_for_height(double volume, double height, double capillary_length);

/// Limit of a large puddle: height 2 l_c sin(theta / 2).
double puddle_height(double theta_deg, double capillary_length);

}  // namespace shizuku::reference
