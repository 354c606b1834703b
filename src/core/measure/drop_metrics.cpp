// Drop measurements (DESIGN.md §2): largest connected drop, base plane, height, footprint,
// volume, centroid, static and advancing/receding contact angles. The estimators, their
// assumptions and their validation on synthetic spherical caps are in docs/measurements.md;
// the comments here say why each step is done the way it is.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "shizuku/measure.hpp"
#include "shizuku/young_laplace.hpp"

namespace shizuku {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kLinkRadius = 1.5;           // connectivity radius [spacings]
constexpr double kSupport = 2.0;              // neighbour radius of the surface test (SPH h = 2 s)
constexpr double kSurfaceFraction = 0.85;     // surface: filled fraction below this ...
constexpr double kSurfaceMoment = 0.05;       // ... and normalised first moment above this;
constexpr double kSurfaceMomentHigh = 0.09;   // above this moment the fill bound rises ...
constexpr double kSurfaceFillSlope = 2.0;     // ... by this per unit of moment
constexpr double kSlabHalfWidth = 1.25;       // symmetry-plane slab for the apex [spacings]
constexpr double kWedgeHalfAngleDeg = 30;     // azimuthal half-width of a half profile [deg]
constexpr double kLocalHeightFraction = 0.6;  // dynamic angles: profile below this share of H
constexpr double kRestSpeed = 1e-4;           // below this in-plane speed use the hint [m/s]
constexpr double kOutlineSlopeMax = std::numbers::sqrt3;  // |d rho/dz| of a 30 / 150 deg surface

/// A point in the plane frame: a along t1, z along the normal (height), b along t2.
struct Local {
  double a, z, b;
};

/// Orthonormal frame (t1, n, t2) with t1 x n = t2; for the default plane it is (x, y, z).
struct Frame {
  Vec3 t1, n, t2, origin;
  explicit Frame(const SurfacePlane& plane) : origin(plane.point) {
    n = normalized(plane.normal);
    if (length(n) == 0) n = {0, 1, 0};
    const Vec3 seed = std::fabs(n.x) < 0.9f ? Vec3{1, 0, 0} : Vec3{0, 0, 1};
    t1 = normalized(seed - n * dot(seed, n));  // Gram-Schmidt
    t2 = cross(t1, n);
  }
  Local to_local(double x, double y, double z) const {
    const double dx = x - origin.x, dy = y - origin.y, dz = z - origin.z;
    return {dx * t1.x + dy * t1.y + dz * t1.z, dx * n.x + dy * n.y + dz * n.z,
            dx * t2.x + dy * t2.y + dz * t2.z};
  }
};

/// Uniform grid of cell size `cell`, hashed into ~2N buckets (Teschner et al. 2003) and built
/// by counting sort: O(N) to build and to query, whatever the extent of the particle cloud
/// (a stray particle far away does not inflate a dense grid).
class CellHash {
 public:
  using Cell = std::array<std::int64_t, 3>;

  CellHash(const std::vector<Local>& pts, double cell) : pts_(pts), inv_(1.0 / cell) {
    while ((std::size_t{1} << bits_) < 2 * pts.size()) ++bits_;
    const std::size_t size = std::size_t{1} << bits_;
    cells_.resize(pts.size());
    start_.assign(size + 1, 0);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      auto c = [this](double v) {
        return static_cast<std::int64_t>(std::floor(std::clamp(v * inv_, -1e15, 1e15)));
      };
      cells_[i] = {c(pts[i].a), c(pts[i].z), c(pts[i].b)};
      ++start_[bucket(cells_[i]) + 1];
    }
    for (std::size_t k = 0; k < size; ++k) start_[k + 1] += start_[k];
    order_.resize(pts.size());
    std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < pts.size(); ++i) order_[fill[bucket(cells_[i])]++] = i;
  }

  /// Calls f(j, d2) for every j != i with squared distance d2 < r^2 (r <= cell size).
  template <class F>
  void for_each_near(std::size_t i, double r, F&& f) const {
    const Cell& c = cells_[i];
    const Local& p = pts_[i];
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const Cell q{c[0] + dx, c[1] + dy, c[2] + dz};
          const std::size_t b = bucket(q);
          for (std::size_t k = start_[b]; k < start_[b + 1]; ++k) {
            const std::size_t j = order_[k];
            // Several cells may share a bucket: the cell test visits each pair once.
            if (j == i || cells_[j] != q) continue;
            const double ea = pts_[j].a - p.a, ez = pts_[j].z - p.z, eb = pts_[j].b - p.b;
            const double d2 = ea * ea + ez * ez + eb * eb;
            if (d2 < r * r) f(j, d2);
          }
        }
  }

 private:
  std::size_t bucket(const Cell& c) const {
    const std::uint64_t h = (static_cast<std::uint64_t>(c[0]) * 73856093u ^
                             static_cast<std::uint64_t>(c[1]) * 19349663u ^
                             static_cast<std::uint64_t>(c[2]) * 83492791u) *
                            0x9E3779B97F4A7C15u;  // Fibonacci mixing: use the high bits
    return bits_ == 0 ? 0 : static_cast<std::size_t>(h >> (64 - bits_));
  }

  const std::vector<Local>& pts_;
  double inv_;
  int bits_ = 0;
  std::vector<Cell> cells_;
  std::vector<std::size_t> start_, order_;
};

/// Disjoint sets with path halving and union by size.
struct UnionFind {
  std::vector<std::size_t> parent, size;
  explicit UnionFind(std::size_t n) : parent(n), size(n, 1) {
    for (std::size_t i = 0; i < n; ++i) parent[i] = i;
  }
  std::size_t find(std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void unite(std::size_t i, std::size_t j) {
    i = find(i), j = find(j);
    if (i == j) return;
    if (size[i] < size[j]) std::swap(i, j);
    parent[j] = i;
    size[i] += size[j];
  }
};

/// The particles joined by links shorter than kLinkRadius spacings, and each one's link count.
struct Links {
  UnionFind uf;
  std::vector<int> count;
};
Links connect(const std::vector<Local>& pts, double s) {
  Links l{UnionFind(pts.size()), std::vector<int>(pts.size(), 0)};
  const CellHash grid(pts, kLinkRadius * s);
  for (std::size_t i = 0; i < pts.size(); ++i)
    grid.for_each_near(i, kLinkRadius * s, [&](std::size_t j, double) {
      ++l.count[i];
      if (j > i) l.uf.unite(i, j);
    });
  return l;
}

/// Solves the N x N system [A | b] by Gaussian elimination with partial pivoting.
template <int N>
bool solve(std::array<std::array<double, N + 1>, N> m, std::array<double, N>& x) {
  double scale = 0;
  for (const auto& row : m)
    for (int c = 0; c < N; ++c) scale = std::max(scale, std::fabs(row[c]));
  for (int c = 0; c < N; ++c) {
    int piv = c;
    for (int r = c + 1; r < N; ++r)
      if (std::fabs(m[r][c]) > std::fabs(m[piv][c])) piv = r;
    if (!(std::fabs(m[piv][c]) > 1e-12 * scale)) return false;  // degenerate point set
    std::swap(m[c], m[piv]);
    for (int r = c + 1; r < N; ++r)
      for (int k = N; k >= c; --k) m[r][k] -= m[r][c] / m[c][c] * m[c][k];
  }
  for (int r = N - 1; r >= 0; --r) {
    x[r] = m[r][N];
    for (int k = r + 1; k < N; ++k) x[r] -= m[r][k] * x[k];
    x[r] /= m[r][r];
  }
  return true;
}

template <int D>
using Points = std::vector<std::array<double, D>>;

/// Least-squares sphere (D = 3) or circle (D = 2). Starts from the algebraic (Kasa) fit,
/// sum (|p|^2 + g.p + c)^2 -> min, linear in (g, c), centre = -g/2, R^2 = |centre|^2 - c;
/// then Gauss-Newton on the geometric residuals |p - centre| - R, because the algebraic fit
/// alone shrinks the radius and shifts the centre on short arcs (the half profile of a 30 deg
/// cap is a 15 deg arc). Coordinates are centred and scaled by `unit` for conditioning.
template <int D>
bool fit_sphere(const Points<D>& pts, double unit, std::size_t min_points,
                std::array<double, D>& centre, double& radius) {
  if (pts.size() < min_points) return false;
  std::array<double, D> mean{};
  for (const auto& p : pts)
    for (int k = 0; k < D; ++k) mean[k] += p[k] / static_cast<double>(pts.size());
  Points<D> loc(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (int k = 0; k < D; ++k) loc[i][k] = (pts[i][k] - mean[k]) / unit;

  std::array<std::array<double, D + 2>, D + 1> m{};
  for (const auto& p : loc) {
    std::array<double, D + 1> row;
    double r2 = 0;
    for (int k = 0; k < D; ++k) row[k] = p[k], r2 += p[k] * p[k];
    row[D] = 1;
    for (int i = 0; i <= D; ++i) {
      for (int j = 0; j <= D; ++j) m[i][j] += row[i] * row[j];
      m[i][D + 1] -= row[i] * r2;
    }
  }
  std::array<double, D + 1> x{};  // (centre, radius), scaled
  if (!solve<D + 1>(m, x)) return false;
  double r2 = -x[D];
  for (int k = 0; k < D; ++k) x[k] *= -0.5, r2 += x[k] * x[k];
  if (!(r2 > 0) || !std::isfinite(r2)) return false;
  x[D] = std::sqrt(r2);

  auto dist = [](const std::array<double, D>& p, const std::array<double, D + 1>& y) {
    double d2 = 0;
    for (int k = 0; k < D; ++k) d2 += (p[k] - y[k]) * (p[k] - y[k]);
    return std::sqrt(d2);
  };
  auto cost = [&](const std::array<double, D + 1>& y) {
    double e = 0;
    for (const auto& p : loc) {
      const double res = dist(p, y) - y[D];
      e += res * res;
    }
    return e;
  };
  double e = cost(x);
  for (int it = 0; it < 50; ++it) {
    std::array<std::array<double, D + 2>, D + 1> g{};
    for (const auto& p : loc) {
      const double dp = dist(p, x);
      if (!(dp > 0)) continue;
      std::array<double, D + 1> row;  // d(residual) / d(centre, radius)
      for (int k = 0; k < D; ++k) row[k] = -(p[k] - x[k]) / dp;
      row[D] = -1;
      for (int i = 0; i <= D; ++i) {
        for (int j = 0; j <= D; ++j) g[i][j] += row[i] * row[j];
        g[i][D + 1] -= row[i] * (dp - x[D]);
      }
    }
    std::array<double, D + 1> step{}, y = x;
    if (!solve<D + 1>(g, step)) break;
    for (int k = 0; k <= D; ++k) y[k] += step[k];
    const double ey = cost(y);
    if (!(ey < e) || !(y[D] > 0)) break;  // converged, or the step would not help
    x = y, e = ey;
  }
  for (int k = 0; k < D; ++k) centre[k] = mean[k] + x[k] * unit;
  radius = x[D] * unit;
  return true;
}

/// fit_sphere, then up to twice: drop the points farther than one spacing from the fitted
/// surface and fit again. The shell of a lattice lies within ~s/2 of its sphere; what is
/// farther is an interior particle beside a hole of a disordered packing, or a bump.
template <int D>
bool fit_sphere_trimmed(Points<D> pts, double unit, std::size_t min_points,
                        std::array<double, D>& centre, double& radius) {
  if (!fit_sphere<D>(pts, unit, min_points, centre, radius)) return false;
  for (int round = 0; round < 2; ++round) {
    Points<D> kept;
    for (const auto& p : pts) {
      double d2 = 0;
      for (int k = 0; k < D; ++k) d2 += (p[k] - centre[k]) * (p[k] - centre[k]);
      if (std::fabs(std::sqrt(d2) - radius) < unit) kept.push_back(p);
    }
    if (kept.size() == pts.size()) break;
    if (!fit_sphere<D>(kept, unit, min_points, centre, radius)) return false;
    pts.swap(kept);
  }
  return true;
}

/// Moves a circle's centre (radius fixed) to fit `pts` in least squares (Gauss-Newton);
/// leaves it unchanged when fewer than 3 points are given or the iteration fails.
void refit_centre(const Points<2>& pts, double radius, std::array<double, 2>& centre) {
  if (pts.size() < 3) return;
  std::array<double, 2> c = centre;
  for (int it = 0; it < 30; ++it) {
    double a11 = 0, a12 = 0, a22 = 0, b1 = 0, b2 = 0;
    for (const auto& p : pts) {
      const double dx = p[0] - c[0], dy = p[1] - c[1], d = std::hypot(dx, dy);
      if (d < 1e-12) continue;
      const double jx = -dx / d, jy = -dy / d, r = d - radius;  // residual and its gradient
      a11 += jx * jx, a12 += jx * jy, a22 += jy * jy, b1 -= jx * r, b2 -= jy * r;
    }
    const double det = a11 * a22 - a12 * a12;
    if (!(std::fabs(det) > 1e-30)) return;
    const double sx = (a22 * b1 - a12 * b2) / det, sy = (a11 * b2 - a12 * b1) / det;
    c[0] += sx, c[1] += sy;
    if (!std::isfinite(c[0]) || !std::isfinite(c[1])) return;
    if (std::hypot(sx, sy) < 1e-9 * radius) break;
  }
  centre = c;
}

/// Volume of the part above z = 0 of a sphere of radius R centred at height zc.
double cap_volume(double zc, double R) {
  const double h = std::clamp(R + zc, 0.0, 2 * R);
  return kPi * h * h * (3 * R - h) / 3;
}

/// The radius R > |zc| whose cap above z = 0 has volume V (dV/dR = 2 pi h R > 0, so bisection
/// is safe). NaN if none: a centre above the plane needs V > 4/3 pi zc^3.
double radius_for_volume(double zc, double V) {
  double lo = std::fabs(zc), hi = 2 * lo + std::cbrt(V);
  if (!(cap_volume(zc, lo) < V)) return std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < 200 && cap_volume(zc, hi) < V; ++k) hi *= 2;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (cap_volume(zc, mid) < V ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

/// Angle [deg] at which a sphere (circle) of radius R centred at height zc meets z = 0.
double angle_deg(double zc, double R) {
  return std::acos(std::clamp(-zc / R, -1.0, 1.0)) * 180 / kPi;
}

/// Angle [deg] of the spherical cap with volume V and height h: R = V/(pi h^2) + h/3,
/// cos(theta) = 1 - h/R. The fallback when no sphere can be fitted.
double cap_angle_from_height(double V, double h) {
  if (!(h > 0) || !(V > 0)) return 0;
  const double R = V / (kPi * h * h) + h / 3;
  return angle_deg(h - R, R);  // the centre lies h - R above the base
}

/// Signed distance [m] of the point (rho, y) (distance from the axis, height above the base
/// plane) from the profile `d` (apex to contact line), positive inside the drop.
double signed_distance(const reference::SessileDrop& d, double rho, double y) {
  const std::size_t n = d.r.size();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double x0 = d.r[k], y0 = d.height - d.z[k];
    const double ex = d.r[k + 1] - x0, ey = (d.height - d.z[k + 1]) - y0;
    const double len2 = ex * ex + ey * ey;
    const double t =
        len2 > 0 ? std::clamp(((rho - x0) * ex + (y - y0) * ey) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, std::hypot(rho - x0 - t * ex, y - y0 - t * ey));
  }
  // Inside: below the apex and nearer the axis than the profile at that height (the depth z
  // grows monotonically along the profile, so each height has one profile radius).
  bool inside = false;
  if (y < d.height) {
    double r_at = d.footprint_radius;  // below the contact line's height: the contact line
    for (std::size_t k = 0; k + 1 < n; ++k) {
      const double ya = d.height - d.z[k], yb = d.height - d.z[k + 1];
      if (y <= ya && y >= yb) {
        r_at = ya > yb ? d.r[k + 1] + (d.r[k] - d.r[k + 1]) * (y - yb) / (ya - yb) : d.r[k];
        break;
      }
    }
    inside = rho < r_at;
  }
  return inside ? best : -best;
}

/// The contact angle [deg] of the Young–Laplace drop of volume V (capillary length lc) that
/// fits the liquid–air surface particles `pts` (distance from the axis, height above the base)
/// best, with their inset below the liquid surface free: the least-squares residual of the
/// signed distances about their mean, minimised by golden section over the apex radius (one
/// profile integration each; the angle falls as it grows), twice: the second time without the
/// points more than one spacing off the first fit, over the apex radii of +-8 deg about it.
/// The first search spans 20 deg below `guess` (the cap fit's angle, which gravity biases
/// low: by 60 deg for a 150 deg drop of Bond number 2) to 178 deg, and from 2 deg if its best
/// is that lower end (a drop far from any Young–Laplace shape). The fitted drop, or none if no
/// profile fits.
std::optional<reference::SessileDrop> fit_young_laplace(const Points<2>& pts, double V, double lc,
                                                        double s, double guess) {
  constexpr double kStep = 1e-2;  // the fast profile: ~1e-4 relative, a small part of a spacing
  std::vector<char> keep(pts.size(), 1);
  const double inf = std::numeric_limits<double>::infinity();
  auto drop_for_apex = [&](double log_b, reference::SessileDrop& d) {
    try {
      d = reference::young_laplace_for_apex(V, std::exp(log_b), lc, kStep);
      return true;
    } catch (const std::exception&) {
      return false;
    }
  };
  // The residual of the drop of apex radius exp(log_b); with `fitted`, that drop too.
  auto cost = [&](double log_b, double* inset, reference::SessileDrop* fitted) {
    reference::SessileDrop d;
    if (!drop_for_apex(log_b, d)) return inf;
    double sum = 0, sum2 = 0;
    int count = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (!keep[i]) continue;
      const double dist = signed_distance(d, pts[i][0], pts[i][1]);
      sum += dist, sum2 += dist * dist, ++count;
    }
    if (count == 0) return inf;
    if (inset) *inset = sum / count;
    const double residual = sum2 - sum * sum / count;
    if (fitted) *fitted = std::move(d);
    return residual;
  };
  auto golden = [&](double lo, double hi, double tol) {
    const double g = 0.5 * (std::sqrt(5.0) - 1);
    double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    double fa = cost(a, nullptr, nullptr), fb = cost(b, nullptr, nullptr);
    while (hi - lo > tol) {
      if (fa < fb) {
        hi = b, b = a, fb = fa, a = hi - g * (hi - lo), fa = cost(a, nullptr, nullptr);
      } else {
        lo = a, a = b, fa = fb, b = lo + g * (hi - lo), fb = cost(b, nullptr, nullptr);
      }
    }
    return 0.5 * (lo + hi);
  };
  // log of the apex radius of the drop of angle theta (the apex radius falls as theta grows)
  auto log_apex = [&](double theta) {
    return std::log(reference::young_laplace(V, theta, lc, kStep).apex_radius);
  };
  try {
    const double lowest = std::clamp(guess - 20, 2.0, 170.0), log_b_low = log_apex(lowest);
    const double log_b_high = log_apex(178.0);
    double log_b = golden(log_b_high, log_b_low, 1e-4);
    if (log_b > log_b_low - 1e-3 && lowest > 2.0) log_b = golden(log_b_high, log_apex(2.0), 1e-4);
    double inset = 0;
    reference::SessileDrop d;
    if (!std::isfinite(cost(log_b, &inset, &d))) return std::nullopt;
    std::size_t kept = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      keep[i] = std::fabs(signed_distance(d, pts[i][0], pts[i][1]) - inset) <= s;
      kept += keep[i];
    }
    const double theta = d.contact_angle_deg;
    if (kept < 10) return d;
    log_b = golden(log_apex(std::min(178.5, theta + 8)), log_apex(std::max(1.5, theta - 8)), 1e-4);
    if (!std::isfinite(cost(log_b, nullptr, &d))) return std::nullopt;
    return d;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

/// Integral of the weight w(d) = (1 - d^2/r^2)^2 over the part of the ball of radius r that
/// lies more than h below its centre: the "virtual neighbours" of the solid half-space.
/// Slab by slab it is pi r^3/3 * int_{h/r}^1 (1 - u^2)^3 du; the whole ball gives 32 pi r^3/105.
/// (Its first moment, used below, is -pi r^4 (1 - h^2/r^2)^4 / 24 along the normal.)
double solid_weight(double h, double r) {
  auto tail = [r](double u) {  // for 0 <= u <= 1
    const double f = u - u * u * u + 0.6 * std::pow(u, 5) - std::pow(u, 7) / 7;
    return kPi * r * r * r / 3 * (16.0 / 35 - f);
  };
  const double u = std::clamp(h / r, -1.0, 1.0);
  return u >= 0 ? tail(u) : 32 * kPi * r * r * r / 105 - tail(-u);
}

}  // namespace

DropMetrics measure_drop(const MeasureInput& in) {
  DropMetrics m;
  if (in.count == 0 || !(in.spacing > 0) || !in.x || !in.y || !in.z) return m;
  const double s = in.spacing;
  const double pv = in.particle_volume > 0 ? in.particle_volume : s * s * s;
  const Frame frame(in.plane);

  // ---- 1. Largest connected component (links shorter than 1.5 s) ----
  std::vector<std::size_t> src;  // input index of each finite particle
  std::vector<Local> pts;
  for (std::size_t i = 0; i < in.count; ++i) {
    if (!std::isfinite(in.x[i]) || !std::isfinite(in.y[i]) || !std::isfinite(in.z[i])) continue;
    src.push_back(i);
    pts.push_back(frame.to_local(in.x[i], in.y[i], in.z[i]));
  }
  if (pts.empty()) return m;
  Links connected = connect(pts, s);
  UnionFind& uf = connected.uf;
  const std::vector<int>& links = connected.count;
  std::size_t best = uf.find(0);
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const std::size_t r = uf.find(i);
    if (uf.size[r] > uf.size[best] || (uf.size[r] == uf.size[best] && r < best)) best = r;
  }
  std::vector<Local> q;  // the drop, in plane coordinates
  std::vector<int> qlinks;
  std::array<double, 7> sum{};  // position, velocity and squared-speed sums
  const bool has_v = in.vx && in.vy && in.vz;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (uf.find(i) != best) continue;
    q.push_back(pts[i]);
    qlinks.push_back(links[i]);
    const std::size_t k = src[i];
    sum[0] += in.x[k], sum[1] += in.y[k], sum[2] += in.z[k];
    if (has_v) {
      sum[3] += in.vx[k], sum[4] += in.vy[k], sum[5] += in.vz[k];
      sum[6] +=
          double(in.vx[k]) * in.vx[k] + double(in.vy[k]) * in.vy[k] + double(in.vz[k]) * in.vz[k];
    }
  }
  const std::size_t n = q.size();
  for (double& v : sum) v /= static_cast<double>(n);
  auto vec = [](double x, double y, double z) {
    return Vec3{static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)};
  };
  m.particles = static_cast<int>(n);
  const double V = static_cast<double>(n) * pv;
  m.volume = static_cast<float>(V);
  m.centroid = vec(sum[0], sum[1], sum[2]);
  m.centroid_velocity = vec(sum[3], sum[4], sum[5]);
  m.internal_speed = static_cast<float>(
      std::sqrt(std::max(0.0, sum[6] - (sum[3] * sum[3] + sum[4] * sum[4] + sum[5] * sum[5]))));
  const Local c = frame.to_local(sum[0], sum[1], sum[2]);

  // ---- 2. Base plane of the liquid ----
  // Particles rest about one spacing above the boundary particles, so the liquid's base is
  // found from the particles: the bottom layer (within s/2 of the lowest particle) sits s/2
  // above it. Particles with fewer than 3 links (a stray, or a droplet hanging on by a link)
  // take no part, so one bad particle cannot move the plane or the apex.
  const bool any_core = std::any_of(qlinks.begin(), qlinks.end(), [](int l) { return l >= 3; });
  auto core = [&](std::size_t i) { return !any_core || qlinks[i] >= 3; };
  double z_min = std::numeric_limits<double>::infinity(), z_top = -z_min, base_sum = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (core(i)) z_min = std::min(z_min, q[i].z), z_top = std::max(z_top, q[i].z);
  int base_count = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (core(i) && q[i].z < z_min + 0.5 * s) base_sum += q[i].z, ++base_count;
  const double z_b = base_sum / base_count - 0.5 * s;

  // ---- 3. Height: the top particle centre lies s/2 below the surface it stands for ----
  const double height = z_top - z_b + 0.5 * s;
  m.height = static_cast<float>(height);

  // ---- 4. Footprint: the contact line, from the outline of the two bottom slabs ----
  // Where the particles fill the slabs at the rest density, a slab of thickness s holding k
  // particles has area k pv / s, and r^2(z) is nearly linear near the plane, so
  // r0^2 = 1.5 r1^2 - 0.5 r2^2 extrapolates the bottom two slabs' areas to the contact line
  // (the bottom slab alone sees the section at z_b + s/2, off by ~(s/2) cot theta). But the
  // liquid is layered at a wall, and on a weak one its bottom layer is thinned (to 0.7-0.8 of
  // a layer at 150 deg), which a count reads as a smaller disc (docs/measurements.md §4). So
  // the contact line is taken from where the slabs end instead, as a goniometer reads it: in
  // each of N azimuthal sectors about the drop's axis (one per spacing of the count's
  // circumference) the outermost particle of each slab; their mean distances and heights give
  // a line rho(z) through the two slabs, extrapolated to the plane, and the outermost particles
  // sit s/2 inside the surface along its normal, (s/2) sqrt(1 + (drho/dz)^2) across. The count
  // stays where the outline cannot be read: a drop less than two slabs high.
  int slab1 = 0, slab2 = 0;
  for (const Local& p : q) {
    if (p.z < z_b + s)
      ++slab1;
    else if (p.z < z_b + 2 * s)
      ++slab2;
  }
  const double r1sq = slab1 * pv / s / kPi, r2sq = slab2 * pv / s / kPi;
  const double r0sq = slab2 > 0 ? 1.5 * r1sq - 0.5 * r2sq : r1sq;
  const double r_count = std::sqrt(std::max(r0sq, 0.0));
  m.wetted_radius = m.footprint_radius = static_cast<float>(r_count);
  {
    const int sectors = std::max(8, static_cast<int>(std::lround(2 * kPi * r_count / s)));
    std::vector<double> rho(2 * std::size_t(sectors), -1), at(2 * std::size_t(sectors), 0);
    for (std::size_t i = 0; i < n; ++i) {
      const double zz = q[i].z - z_b;
      if (!core(i) || zz < 0 || zz >= 2 * s) continue;
      const double da = q[i].a - c.a, db = q[i].b - c.b, r = std::hypot(da, db);
      const int sector =
          std::min(sectors - 1, static_cast<int>((std::atan2(db, da) + kPi) / (2 * kPi) * sectors));
      const std::size_t k = std::size_t(zz >= s) * std::size_t(sectors) + std::size_t(sector);
      if (r > rho[k]) rho[k] = r, at[k] = zz;
    }
    double mean_r[2] = {0, 0}, mean_z[2] = {0, 0};
    int filled[2] = {0, 0};
    for (int l = 0; l < 2; ++l)
      for (int k = 0; k < sectors; ++k)
        if (const std::size_t j = std::size_t(l * sectors + k); rho[j] >= 0)
          mean_r[l] += rho[j], mean_z[l] += at[j], ++filled[l];
    if (filled[0] > 0 && 2 * filled[1] >= filled[0]) {
      for (int l = 0; l < 2; ++l) mean_r[l] /= filled[l], mean_z[l] /= filled[l];
      if (mean_z[1] - mean_z[0] > 0.5 * s) {
        // Read as a surface between 30 and 150 deg only: a steeper step between the slabs is
        // a film or a foot one layer thick (the cohesive liquid's), whose edge is its outline.
        const double slope = std::clamp((mean_r[1] - mean_r[0]) / (mean_z[1] - mean_z[0]),
                                        -kOutlineSlopeMax, kOutlineSlopeMax);
        const double r0 = mean_r[0] - slope * mean_z[0] + 0.5 * s * std::sqrt(1 + slope * slope);
        if (r0 > 0) m.footprint_radius = static_cast<float>(r0);
      }
    }
  }

  // ---- 5. Liquid-air surface particles ----
  // With w(d) = (1 - d^2/r^2)^2 (zero at r, so lattice ties at d = r do not matter), each
  // particle's neighbourhood is scored by its filled fraction, sum_j w V_j (self included)
  // plus the solid half-space below z_b, over the integral of w on the whole ball, and by its
  // lopsidedness, |sum_j w V_j (x_j - x_i)| plus the solid's share, over (that integral * r).
  // Interior and base-layer particles score ~1 and ~0; the outer layer of a flat free
  // surface 0.79 and 0.11 (more so where convex), the next layer ~1 and ~0.005. Fill alone
  // also flags particles beside holes of a disordered packing; lopsidedness rejects those.
  // Above a lopsidedness of 0.09 the fill bound rises: a settled drop's outer layer, packed
  // tighter than a lattice's (in-plane spacing 0.89 s), fills 0.85-0.88 at a lopsidedness of
  // 0.11-0.12, where interior particles beside holes reach 0.1 at most (docs/measurements.md,
  // section 5).
  const double r = kSupport * s, full = 32 * kPi * r * r * r / 105;
  Points<3> shell;  // surface particle centres (a, z, b)
  std::vector<char> is_surface(n, 0);
  {
    const CellHash grid(q, r);
    for (std::size_t i = 0; i < n; ++i) {
      const double h = std::clamp((q[i].z - z_b) / r, -1.0, 1.0);
      double filled = pv + solid_weight(q[i].z - z_b, r);
      std::array<double, 3> mom{0, -kPi * std::pow(r, 4) * std::pow(1 - h * h, 4) / 24, 0};
      grid.for_each_near(i, r, [&](std::size_t j, double d2) {
        const double wv = (1 - d2 / (r * r)) * (1 - d2 / (r * r)) * pv;
        filled += wv;
        mom[0] += wv * (q[j].a - q[i].a), mom[1] += wv * (q[j].z - q[i].z);
        mom[2] += wv * (q[j].b - q[i].b);
      });
      const double lopsided = std::hypot(mom[0], mom[1], mom[2]) / (full * r);
      const double fill_bound =
          kSurfaceFraction + kSurfaceFillSlope * std::max(0.0, lopsided - kSurfaceMomentHigh);
      if (filled >= fill_bound * full || lopsided < kSurfaceMoment) continue;
      is_surface[i] = 1;
      shell.push_back({q[i].a, q[i].z, q[i].b});
    }
  }

  // ---- 6. Static angle: sphere fit for the centre, volume for the radius ----
  // The fitted sphere is concentric with the liquid surface but smaller by the inset of the
  // particle centres; the cap with the fitted centre height and the drop's volume has the
  // true radius. bias = R_volume - R_fit carries the same correction to the 2D fits below.
  std::array<double, 3> sc{};
  double R_fit = 0, R_vol = std::numeric_limits<double>::quiet_NaN();
  const bool fit_ok = fit_sphere_trimmed<3>(shell, s, 10, sc, R_fit) &&
                      std::isfinite(R_vol = radius_for_volume(sc[1] - z_b, V));
  const double theta_static =
      fit_ok ? angle_deg(sc[1] - z_b, R_vol) : cap_angle_from_height(V, height);
  const double bias = fit_ok ? R_vol - R_fit : 0;
  m.contact_angle = static_cast<float>(theta_static);

  // ---- 6b. Young–Laplace angle: the profile under gravity that fits the surface particles ----
  // A drop flattened by gravity is no cap: the cap fit reads its angle low (a 2 mm drop that
  // matches the 110 deg Young–Laplace drop in height and footprint reads about 97 deg), so the
  // Young–Laplace drop of the measured volume is fitted to the same surface particles, about
  // the sphere fit's axis (docs/measurements.md). Without gravity along the plane's normal the
  // gravity-free drop is the cap, and this is the cap fit's angle; NaN where the fit was not
  // asked for, or where no sphere or no profile fits.
  std::optional<reference::SessileDrop> yl;
  const bool gravity = in.capillary_length > 0;
  if (in.fit_young_laplace && !gravity) {
    yl = reference::spherical_cap(V, theta_static);
  } else if (in.fit_young_laplace && fit_ok) {
    Points<2> profile;
    for (const auto& p : shell)
      profile.push_back({std::hypot(p[0] - sc[0], p[2] - sc[2]), p[1] - z_b});
    yl = fit_young_laplace(profile, V, in.capillary_length, s, theta_static);
  }
  if (yl) {
    m.young_laplace_angle = static_cast<float>(yl->contact_angle_deg);
    m.young_laplace_height = static_cast<float>(yl->height);
    m.young_laplace_footprint_radius = static_cast<float>(yl->footprint_radius);
  } else {
    m.young_laplace_angle = std::numeric_limits<float>::quiet_NaN();
  }

  // ---- 7. Advancing / receding: circle fits to the front and back profiles ----
  const Vec3 v_in = m.centroid_velocity - frame.n * dot(m.centroid_velocity, frame.n);
  const Vec3 hint_in = in.motion_hint - frame.n * dot(in.motion_hint, frame.n);
  Vec3 d = frame.t1;
  m.moving = length(v_in) > kRestSpeed;
  if (m.moving)
    d = normalized(v_in);
  else if (length(normalized(hint_in)) > 0)
    d = normalized(hint_in);
  m.motion_direction = d;
  const Vec3 e = cross(frame.n, d);
  const double da = dot(d, frame.t1), db = dot(d, frame.t2);
  const double ea = dot(e, frame.t1), eb = dot(e, frame.t2);
  std::vector<double> u(n), w(n);  // along d and across it, from the centroid
  for (std::size_t i = 0; i < n; ++i) {
    u[i] = (q[i].a - c.a) * da + (q[i].b - c.b) * db;
    w[i] = (q[i].a - c.a) * ea + (q[i].b - c.b) * eb;
  }
  // Apex: mean u of the top layer of the symmetry-plane slab. The centroid of a drop with
  // hysteresis lies behind its apex, so the profiles are taken from the apex; the fits have a
  // free centre, so an error of a spacing here barely matters.
  auto in_slab = [&](std::size_t i) { return core(i) && std::fabs(w[i]) < kSlabHalfWidth * s; };
  double slab_top = -std::numeric_limits<double>::infinity(), apex_sum = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (in_slab(i)) slab_top = std::max(slab_top, q[i].z);
  int apex_count = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (in_slab(i) && q[i].z > slab_top - s) apex_sum += u[i], ++apex_count;
  const double u_apex = apex_count > 0 ? apex_sum / apex_count : 0;
  // A half profile: the surface particles in a wedge of half-angle 30 deg about the apex
  // axis, as (distance from the axis, height). A one-spacing slab holds too few particles for
  // a stable fit of a short arc; the wedge holds ~4x more and averages the lattice steps of
  // many azimuths, at the price of averaging the angle over +-30 deg of the contact line.
  const double tan_wedge = std::tan(kWedgeHalfAngleDeg * kPi / 180);
  auto half_angle = [&](double sign, double& radius) {
    radius = R_vol;
    Points<2> half;
    for (std::size_t i = 0; i < n; ++i) {
      const double along = sign * (u[i] - u_apex), rho = std::hypot(along, w[i]);
      if (is_surface[i] && (rho < 0.5 * s || std::fabs(w[i]) < tan_wedge * along))
        half.push_back({rho, q[i].z});
    }
    std::array<double, 2> cc{};
    double Rc = 0;
    if (!fit_ok || !fit_sphere_trimmed<2>(half, s, 4, cc, Rc)) return theta_static;
    // A half profile runs from the apex down to the contact line: a circle whose top misses
    // the drop's height is a fit to something else (e.g. a drop only two layers thick).
    if (std::fabs(cc[1] + Rc + bias - z_b - height) > std::max(s, 0.2 * height))
      return theta_static;
    radius = Rc + bias;
    return angle_deg(cc[1] - z_b, Rc + bias);
  };
  // The angle at the contact line, from the profile in the plane of motion: the outermost
  // particle of each layer of the symmetry-plane slab below kLocalHeightFraction of the height
  // (at least 3 layers), moved out by s/2 to the liquid surface, fitted with a circle of the
  // half profile's radius whose centre is free. On a cap this is the cap's own circle; on a
  // moving drop it follows the front and back near the contact line, where a pushed drop
  // deforms (a front bulging over its foot, a back trailing one), which a fit of the whole
  // half profile averages away. Layers describe a surface only where it is steep, so the
  // half-profile fit is kept where it reads below 45 or above 135 degrees, and where the slab
  // holds fewer than 3 layers.
  auto contact_line_angle = [&](double sign) {
    double radius = R_vol;  // the half profile's surface radius where its fit succeeds
    const double fallback = half_angle(sign, radius);
    if (!fit_ok || fallback < 45 || fallback > 135) return fallback;
    const double top = std::max(kLocalHeightFraction * height, 3.0 * s);
    const auto layers = static_cast<std::size_t>(std::ceil(top / s));
    std::vector<double> outer(layers, -std::numeric_limits<double>::infinity()), at(layers, 0);
    for (std::size_t i = 0; i < n; ++i) {
      const double zz = q[i].z - z_b;
      if (!core(i) || std::fabs(w[i]) >= kSlabHalfWidth * s || zz < 0 || zz >= top) continue;
      const auto k = static_cast<std::size_t>(zz / s);
      const double along = sign * (u[i] - u_apex);
      if (k < layers && along > outer[k]) outer[k] = along, at[k] = zz;
    }
    Points<2> profile;
    for (std::size_t k = 0; k < layers; ++k)
      if (std::isfinite(outer[k])) profile.push_back({outer[k] + 0.5 * s, at[k]});
    if (profile.size() < 3) return fallback;
    std::array<double, 2> centre{0, sc[1] - z_b};
    refit_centre(profile, radius, centre);
    return angle_deg(centre[1], radius);
  };
  m.advancing_angle = static_cast<float>(contact_line_angle(+1));
  m.receding_angle = static_cast<float>(contact_line_angle(-1));
  return m;
}

YoungLaplaceShapeError young_laplace_shape_error(const DropMetrics& m) {
  const double fit_h = m.young_laplace_height, fit_r = m.young_laplace_footprint_radius;
  if (!(fit_h > 0) || !(fit_r > 0) || !(m.height > 0) || !(m.footprint_radius > 0)) return {};
  return {m.height / fit_h - 1, m.footprint_radius / fit_r - 1};
}

std::string internal_motion_note(const DropMetrics& m, float surface_tension, float density) {
  if (!(m.volume > 0) || !(surface_tension > 0) || !(density > 0)) return "";
  const double radius = std::cbrt(3.0 * m.volume / (4.0 * std::numbers::pi));
  const double capillary = std::sqrt(surface_tension / (density * radius));
  const double inside = m.internal_speed, speed = length(m.centroid_velocity);
  if (!(inside > kInternalMotionShare * capillary) || !(inside > 2 * speed)) return "";
  char line[512];
  std::snprintf(line, sizeof line,
                "the drop's particles move at %.3g m/s rms about its centroid (%.0f %% of its "
                "capillary speed sqrt(gamma / (rho R)), %.3g m/s; the drop itself at %.3g m/s): "
                "it is still settling, or its wall stirs its contact line, as the relaxing and "
                "long-range liquids' wall does, more at higher beta (docs/models.md, \"What "
                "lets drops relax\")",
                inside, 100 * inside / capillary, capillary, speed);
  return line;
}

std::string young_laplace_mismatch(const DropMetrics& m, float spacing) {
  const YoungLaplaceShapeError e = young_laplace_shape_error(m);
  if (!std::isfinite(e.height) || !std::isfinite(e.footprint)) return "";
  const double fit_h = m.young_laplace_height, fit_r = m.young_laplace_footprint_radius;
  // A relative difference if it is past both the shape tolerance and a spacing; 0 where it is
  // within either.
  auto off = [spacing](double rel, double fitted) {
    return std::fabs(rel) > kYoungLaplaceShapeTolerance && std::fabs(rel * fitted) > spacing ? rel
                                                                                             : 0.0;
  };
  const double dh = off(e.height, fit_h), dr = off(e.footprint, fit_r);
  if (dh == 0 && dr == 0) return "";
  std::string what;
  auto say = [&what](double d, const char* more, const char* less) {
    if (d == 0) return;
    char part[64];
    std::snprintf(part, sizeof part, "%.0f %% %s", 100 * std::fabs(d), d > 0 ? more : less);
    what += (what.empty() ? "" : " and ") + std::string(part);
  };
  say(dh, "taller", "lower");
  say(dr, "wider", "narrower");
  char line[512];
  std::snprintf(line, sizeof line,
                "the drop is %s than the Young-Laplace drop its angle of %.1f deg was fitted "
                "with (height %.3g m against %.3g m, footprint radius %.3g m against %.3g m): "
                "it does not have the shape of a single contact angle (it is frozen, still "
                "spreading, or held by its liquid), so that angle is uncertain; its height and "
                "footprint are the lengths to trust",
                what.c_str(), double(m.young_laplace_angle), double(m.height), fit_h,
                double(m.footprint_radius), fit_r);
  return line;
}

std::vector<int> label_drops(const float* x, const float* y, const float* z, std::size_t count,
                             float spacing) {
  std::vector<int> label(count, -1);
  if (count == 0 || !(spacing > 0) || !x || !y || !z) return label;
  std::vector<std::size_t> src;
  std::vector<Local> pts;
  for (std::size_t i = 0; i < count; ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]) || !std::isfinite(z[i])) continue;
    src.push_back(i);
    pts.push_back({x[i], y[i], z[i]});
  }
  if (pts.empty()) return label;
  Links connected = connect(pts, spacing);
  // Drops in order of size, largest first; equal sizes by their first particle.
  std::vector<std::size_t> roots;
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (connected.uf.find(i) == i) roots.push_back(i);
  std::vector<std::size_t> first(pts.size(), pts.size());
  for (std::size_t i = pts.size(); i-- > 0;) first[connected.uf.find(i)] = i;
  std::sort(roots.begin(), roots.end(), [&](std::size_t a, std::size_t b) {
    const std::size_t na = connected.uf.size[a], nb = connected.uf.size[b];
    return na != nb ? na > nb : first[a] < first[b];
  });
  std::vector<int> rank(pts.size(), -1);
  for (std::size_t k = 0; k < roots.size(); ++k) rank[roots[k]] = static_cast<int>(k);
  for (std::size_t i = 0; i < pts.size(); ++i) label[src[i]] = rank[connected.uf.find(i)];
  return label;
}

CapSample sample_spherical_cap(float theta_deg, float volume, float spacing) {
  CapSample out;
  if (!(spacing > 0) || !(volume > 0) || !(theta_deg > 0 && theta_deg <= 180)) return out;
  const double th = theta_deg * kPi / 180, ct = std::cos(th), s = spacing;
  // V = pi R^3 (2 - 3 cos theta + cos^3 theta) / 3; the sphere's centre is at y = -R cos theta.
  const double R = std::cbrt(3.0 * volume / (kPi * (2 - 3 * ct + ct * ct * ct)));
  const double yc = -R * ct, h = R * (1 - ct);
  out.sphere_radius = static_cast<float>(R);
  out.height = static_cast<float>(h);
  out.footprint = static_cast<float>(R * std::sin(th));  // the contact line, for every theta
  // The widest section is the contact line for theta <= 90 deg, the equator (R) above.
  const int nxz = static_cast<int>(std::ceil((th <= kPi / 2 ? R * std::sin(th) : R) / s));
  for (int j = 0; (j + 0.5) * s <= h; ++j)
    for (int i = -nxz; i <= nxz; ++i)
      for (int k = -nxz; k <= nxz; ++k) {
        const double x = i * s, y = (j + 0.5) * s, z = k * s;
        if (x * x + (y - yc) * (y - yc) + z * z > R * R) continue;
        out.x.push_back(static_cast<float>(x));
        out.y.push_back(static_cast<float>(y));
        out.z.push_back(static_cast<float>(z));
      }
  return out;
}

CapSample sample_young_laplace_drop(float theta_deg, float volume, float spacing,
                                    float capillary_length) {
  CapSample out;
  if (!(spacing > 0) || !(volume > 0) || !(capillary_length > 0) ||
      !(theta_deg > 1 && theta_deg < 179))
    return out;
  const reference::SessileDrop d = reference::young_laplace(volume, theta_deg, capillary_length);
  const double s = spacing;
  out.sphere_radius = static_cast<float>(d.apex_radius);
  out.height = static_cast<float>(d.height);
  out.footprint = static_cast<float>(d.footprint_radius);
  const double widest = *std::max_element(d.r.begin(), d.r.end());
  const int nxz = static_cast<int>(std::ceil(widest / s));
  // The profile's segment at the current height: the depth below the apex grows along the
  // profile, and the layers go up, so the segment moves back from the contact line.
  std::size_t k = d.z.size() - 2;
  for (int j = 0; (j + 0.5) * s <= d.height; ++j) {
    const double y = (j + 0.5) * s, depth = d.height - y;
    while (k > 0 && d.z[k] > depth) --k;
    const double f = std::clamp((depth - d.z[k]) / (d.z[k + 1] - d.z[k]), 0.0, 1.0);
    const double r = d.r[k] + f * (d.r[k + 1] - d.r[k]);
    for (int i = -nxz; i <= nxz; ++i)
      for (int l = -nxz; l <= nxz; ++l) {
        const double x = i * s, z = l * s;
        if (x * x + z * z > r * r) continue;
        out.x.push_back(static_cast<float>(x));
        out.y.push_back(static_cast<float>(y));
        out.z.push_back(static_cast<float>(z));
      }
  }
  return out;
}

}  // namespace shizuku
