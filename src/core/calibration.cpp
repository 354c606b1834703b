#include "shizuku/calibration.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "contact_angle_calibration_data.hpp"  // k*CalibrationCsv, generated from data/
#include "shizuku/measure.hpp"
#include "surface_tension/wetted_layer.hpp"
#include "wetting/materials.hpp"

namespace shizuku::calibration {
namespace {

/// The angle curve of one resolution, oriented so that the angle grows along it (by value for
/// a k_ift table, against it for a beta table) and made monotone (a running maximum), so that
/// measurement noise cannot fold the inverse.
std::vector<Point> curve(const Table& t, float resolution) {
  std::vector<Point> c;
  for (const Point& p : t.points)
    if (p.resolution == resolution) c.push_back(p);
  std::sort(c.begin(), c.end(), [](const Point& a, const Point& b) { return a.value < b.value; });
  if (t.parameter != Parameter::kKift)
    std::reverse(c.begin(), c.end());  // more beta/colour, less angle
  for (std::size_t i = 1; i < c.size(); ++i) c[i].angle = std::max(c[i].angle, c[i - 1].angle);
  return c;
}

/// Inverts a curve: the value for an angle (clamped to its ends).
float invert(const std::vector<Point>& c, float angle) {
  if (angle <= c.front().angle) return c.front().value;
  for (std::size_t i = 1; i < c.size(); ++i)
    if (angle <= c[i].angle) {
      const float da = c[i].angle - c[i - 1].angle;
      const float u = da > 0 ? (angle - c[i - 1].angle) / da : 0.0f;
      return c[i - 1].value + u * (c[i].value - c[i - 1].value);
    }
  return c.back().value;
}

const char* parameter_name(Parameter p) {
  return p == Parameter::kBeta ? "beta" : p == Parameter::kColour ? "colour" : "k_ift";
}

/// Whether a drop of R/s `r` is the measured resolution `at`: within 1 % in log(R/s). A
/// drop of a calibrated particle count reads off its nominal R/s by up to 5e-4 (scene_resolution
/// gives 4.9237 for 4.924, 9.8499 for 9.85); such a drop takes that measurement alone, not a
/// sliver of the neighbouring one, so that remeasuring one resolution leaves the drops of the
/// others as they were.
bool same_resolution(float r, float at) {
  return std::fabs(std::log(r / at)) < 0.01f;
}

/// The two table resolutions around r and the weight of the upper one (log interpolation); a
/// table resolution alone where r is that one (same_resolution).
struct Bracket {
  float lo, hi, w;
};
Bracket bracket(const Table& t, float r) {
  const std::vector<float> rs = t.resolutions();
  if (rs.empty()) throw std::logic_error("calibration table is empty");
  for (float at : rs)
    if (same_resolution(r, at)) return {at, at, 0};
  if (r <= rs.front()) return {rs.front(), rs.front(), 0};
  if (r >= rs.back()) return {rs.back(), rs.back(), 0};
  for (std::size_t i = 1; i < rs.size(); ++i)
    if (r <= rs[i])
      return {rs[i - 1], rs[i], std::log(r / rs[i - 1]) / std::log(rs[i] / rs[i - 1])};
  return {rs.back(), rs.back(), 0};
}

}  // namespace

std::vector<float> Table::resolutions() const {
  std::vector<float> r;
  for (const Point& p : points) r.push_back(p.resolution);
  std::sort(r.begin(), r.end());
  r.erase(std::unique(r.begin(), r.end()), r.end());
  return r;
}

Table parse_csv(const std::string& text, const std::string& source) {
  Table t;
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  bool header = false, beta_line = false;
  auto fail = [&](const std::string& why) {
    throw std::invalid_argument(source + ", line " + std::to_string(lineno) + ": " + why);
  };
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#') continue;
    if (line.rfind("beta=", 0) == 0 || line.rfind("c=", 0) == 0) {
      const std::size_t eq = line.find('=');
      char* end = nullptr;
      const float v = std::strtof(line.c_str() + eq + 1, &end);
      if (end == line.c_str() + eq + 1) fail("expected a number after '='");
      (line[0] == 'b' ? t.beta : t.c) = v;
      beta_line |= line[0] == 'b';
      continue;
    }
    if (line.rfind("fit=", 0) == 0) {
      const std::string fit = line.substr(4);
      if (fit == fit_name(AngleFit::kYoungLaplace))
        t.fit = AngleFit::kYoungLaplace;
      else if (fit == fit_name(AngleFit::kSphericalCap))
        t.fit = AngleFit::kSphericalCap;
      else
        fail("expected fit=spherical-cap or fit=young-laplace, got '" + line + "'");
      continue;
    }
    if (!header) {
      if (line == "resolution,beta,angle_deg")
        t.parameter = Parameter::kBeta;
      else if (line == "resolution,colour,angle_deg")
        t.parameter = Parameter::kColour;
      else if (line != "resolution,k_ift,angle_deg")
        fail(
            "expected the header resolution,k_ift,angle_deg, resolution,beta,angle_deg or "
            "resolution,colour,angle_deg");
      header = true;
      continue;
    }
    Point p;
    const std::string columns =
        std::string("resolution,") + parameter_name(t.parameter) + ",angle_deg";
    if (std::sscanf(line.c_str(), "%f,%f,%f", &p.resolution, &p.value, &p.angle) != 3)
      fail("expected three numbers " + columns + ", got '" + line + "'");
    if (!(p.resolution > 0) || !(p.angle > 0 && p.angle < 180) || !std::isfinite(p.value) ||
        (t.parameter != Parameter::kKift && !(p.value >= 0)))
      fail("values out of range in '" + line + "'");
    t.points.push_back(p);
  }
  if (t.points.empty()) fail("no rows");
  if (beta_line && t.parameter == Parameter::kBeta)
    fail("a beta table sweeps beta; a 'beta=' line means nothing in it");
  for (float r : t.resolutions()) {
    const std::vector<Point> c = curve(t, r);
    if (c.size() < 2) fail("resolution " + std::to_string(r) + " needs two rows or more");
    if (!(c.back().angle > c.front().angle))
      fail("resolution " + std::to_string(r) + ": the angle must " +
           (t.parameter == Parameter::kKift
                ? "grow with k_ift"
                : std::string("fall as ") + parameter_name(t.parameter) + " grows"));
  }
  return t;
}

std::string to_csv(const Table& t, const std::string& comment) {
  std::ostringstream out;
  std::istringstream c(comment);
  for (std::string line; std::getline(c, line);) out << "# " << line << "\n";
  if (t.parameter != Parameter::kBeta) out << "beta=" << t.beta << "\n";
  if (t.fit != AngleFit::kSphericalCap) out << "fit=" << fit_name(t.fit) << "\n";
  out << "c=" << t.c << "\nresolution," << parameter_name(t.parameter) << ",angle_deg\n";
  char buf[96];
  for (const Point& p : t.points) {
    std::snprintf(buf, sizeof buf, "%.3f,%.4f,%.2f\n", double(p.resolution), double(p.value),
                  double(p.angle));
    out << buf;
  }
  return out.str();
}

/// A shipped table, checked for the constant it must sweep.
Table shipped_table(const char* csv, const char* file, Parameter parameter) {
  Table t = parse_csv(csv, file);
  if (t.parameter != parameter)
    throw std::logic_error(std::string(file) + ": expected a table of angle against " +
                           parameter_name(parameter));
  return t;
}

const Table& shipped() {
  static const Table table =
      shipped_table(kCalibrationCsv, "data/contact_angle_calibration.csv", Parameter::kKift);
  return table;
}

const Table& shipped_relaxing() {
  static const Table table = shipped_table(kRelaxingCalibrationCsv,
                                           "data/relaxing_angle_calibration.csv", Parameter::kBeta);
  return table;
}

const Table& shipped_relaxing_colour() {
  static const Table table = [] {
    Table t = shipped_table(kRelaxingColourCalibrationCsv, "data/relaxing_colour_calibration.csv",
                            Parameter::kColour);
    // The colour table continues the beta table below its range: one angle, one fit.
    if (t.fit != shipped_relaxing().fit)
      throw std::logic_error(
          "data/relaxing_colour_calibration.csv and data/relaxing_angle_calibration.csv: "
          "measured by different fits (the fit= line); remeasure one");
    return t;
  }();
  return table;
}

const Table& shipped_long_range() {
  static const Table table = shipped_table(
      kLongRangeCalibrationCsv, "data/long_range_angle_calibration.csv", Parameter::kBeta);
  return table;
}

std::pair<float, float> relaxing_angle_range(float resolution) {
  return {angle_range(shipped_relaxing_colour(), resolution).first,
          angle_range(shipped_relaxing(), resolution).second};
}

RelaxingWetting relaxing_wetting_for(float angle_deg, float resolution) {
  const Table& by_beta = shipped_relaxing();
  if (angle_deg >= angle_range(by_beta, resolution).first)
    return {value_for(by_beta, angle_deg, resolution), 0.0f};
  const Table& by_colour = shipped_relaxing_colour();
  return {by_colour.beta, value_for(by_colour, angle_deg, resolution)};
}

const Table& shipped_for(LiquidModel liquid) {
  switch (liquid) {
    case LiquidModel::kRelaxing:
      return shipped_relaxing();
    case LiquidModel::kLongRange:
      return shipped_long_range();
    case LiquidModel::kCohesive:
      break;
  }
  return shipped();
}

float angle_by(const DropMetrics& m, AngleFit fit) {
  return fit == AngleFit::kYoungLaplace ? m.young_laplace_angle : m.contact_angle;
}

const char* fit_name(AngleFit fit) {
  return fit == AngleFit::kYoungLaplace ? "young-laplace" : "spherical-cap";
}

std::pair<float, float> liquid_angle_range(LiquidModel liquid, float resolution) {
  return liquid == LiquidModel::kRelaxing ? relaxing_angle_range(resolution)
                                          : angle_range(shipped_for(liquid), resolution);
}

std::pair<float, float> angle_range(const Table& t, float resolution) {
  // Each resolution's reachable range (running maximum, as the inversion sees it), then the
  // same log interpolation as value_for.
  const Bracket b = bracket(t, resolution);
  auto range = [&t](float r) {
    const std::vector<Point> c = curve(t, r);
    return std::pair<float, float>{c.front().angle, c.back().angle};
  };
  const auto [lo0, hi0] = range(b.lo);
  const auto [lo1, hi1] = range(b.hi);
  return {lo0 + b.w * (lo1 - lo0), hi0 + b.w * (hi1 - hi0)};
}

float value_for(const Table& t, float angle_deg, float resolution) {
  const Bracket b = bracket(t, resolution);
  const float k_lo = invert(curve(t, b.lo), angle_deg);
  const float k_hi = invert(curve(t, b.hi), angle_deg);
  return k_lo + b.w * (k_hi - k_lo);
}

float hysteresis_retention(float static_deg, float hysteresis_deg) {
  const float rad = std::numbers::pi_v<float> / 180.0f;
  const float adv = std::min(180.0f, static_deg + 0.5f * hysteresis_deg);
  const float rec = std::max(0.0f, static_deg - 0.5f * hysteresis_deg);
  return std::cos(rec * rad) - std::cos(adv * rad);
}

float RetentionCurve::at(float k_ca) const {
  return max * (1.0f - std::exp(-k_ca / scale));
}

float RetentionCurve::inverse(float retention) const {
  if (!(retention >= 0.0f && retention <= at(k_ca_max)))
    return std::numeric_limits<float>::quiet_NaN();
  return -scale * std::log1p(-retention / max);
}

RetentionCurve RetentionCurve::fit(const std::vector<std::pair<float, float>>& points) {
  // Linear least squares in `max` for each `scale` (closed form), golden-section in `scale`.
  float k_max = 0;
  for (const auto& p : points) k_max = std::max(k_max, p.first);
  auto best_max = [&](double scale, double* sse) {
    double num = 0, den = 0;
    for (const auto& [k, r] : points) {
      const double b = 1 - std::exp(-k / scale);
      num += b * r;
      den += b * b;
    }
    const double m = den > 0 ? num / den : 0;
    *sse = 0;
    for (const auto& [k, r] : points) {
      const double e = m * (1 - std::exp(-k / scale)) - r;
      *sse += e * e;
    }
    return m;
  };
  double lo = 1e-3, hi = 10.0;
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  for (int i = 0; i < 100; ++i) {
    const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    double ea, eb;
    best_max(a, &ea);
    best_max(b, &eb);
    (ea < eb ? hi : lo) = ea < eb ? b : a;
  }
  double sse;
  const double scale = 0.5 * (lo + hi);
  const double m = best_max(scale, &sse);
  return {float(m), float(scale), k_max};
}

float kinetic_angle(LiquidModel liquid) {
  return liquid == LiquidModel::kCohesive ? kKineticAngle : kKineticAngleRelaxing;
}

namespace {

/// The two curves of kRetentionCurves about `resolution` and the weight of the upper, in
/// log(R/s); both the nearest outside them, or the one within 1 % of it.
struct RetentionBracket {
  const RetentionCurve *lo, *hi;
  float w;
};

/// The k_ca in [0, k_max] at which `retention` (growing with k_ca) reaches `want`, by
/// bisection; NaN where it does not reach it there.
template <class Retention>
float invert_retention(const Retention& retention, float want, float k_max) {
  if (want == 0) return 0;
  if (!(want >= 0 && want <= retention(k_max))) return std::numeric_limits<float>::quiet_NaN();
  float lo = 0, hi = k_max;
  for (int i = 0; i < 40; ++i) {
    const float mid = 0.5f * (lo + hi);
    (retention(mid) < want ? lo : hi) = mid;
  }
  return 0.5f * (lo + hi);
}

/// The largest hysteresis [deg] around `static_deg` whose cos th_R - cos th_A is within `most`.
float hysteresis_holding(float static_deg, float most) {
  float lo = 0, hi = 180;
  for (int i = 0; i < 40; ++i) {
    const float mid = 0.5f * (lo + hi);
    (hysteresis_retention(static_deg, mid) <= most ? lo : hi) = mid;
  }
  return lo;
}

RetentionBracket retention_bracket(float resolution) {
  const auto& c = kRetentionCurves;
  const std::size_t n = std::size(c);
  for (const RetentionAt& at : c)
    if (same_resolution(resolution, at.resolution)) return {&at.curve, &at.curve, 0};
  if (!(resolution > c[0].resolution)) return {&c[0].curve, &c[0].curve, 0};
  for (std::size_t i = 1; i < n; ++i)
    if (resolution <= c[i].resolution) {
      const float w = std::log(resolution / c[i - 1].resolution) /
                      std::log(c[i].resolution / c[i - 1].resolution);
      return {&c[i - 1].curve, &c[i].curve, w};
    }
  return {&c[n - 1].curve, &c[n - 1].curve, 0};
}

/// The 90 deg curves blended at `resolution`.
float retention_90(float k_ca, float resolution) {
  const RetentionBracket b = retention_bracket(resolution);
  return (1 - b.w) * b.lo->at(k_ca) + b.w * b.hi->at(k_ca);
}

float k_ca_max_90(float resolution) {
  const RetentionBracket b = retention_bracket(resolution);
  return std::min(b.lo->k_ca_max, b.hi->k_ca_max);
}

/// One measured angle: its curves in kRetentionAtAngles (consecutive, by resolution); none for
/// 90 deg, whose curves are kRetentionCurves.
struct AngleNode {
  float angle;
  const RetentionAtAngle* first;
  std::size_t count;
};

/// The angles about `angle_deg` and the weight of the upper, linear in angle; beyond the first
/// or the last angle, that one.
struct AngleBracket {
  AngleNode lo, hi;
  float w;
};

/// The angles of a table of curves sorted by angle and then resolution (kRetentionAtAngles,
/// retention_curves()), each with its consecutive curves.
std::vector<AngleNode> angle_nodes(std::span<const RetentionAtAngle> curves) {
  std::vector<AngleNode> nodes;
  for (const RetentionAtAngle& a : curves)
    if (!nodes.empty() && nodes.back().angle == a.angle)
      ++nodes.back().count;
    else
      nodes.push_back({a.angle, &a, 1});
  return nodes;
}

/// An angle's two curves about `resolution` (strictly above its first, up to its last),
/// linearly in log(R/s): their retention at k_ca in `*out`; false outside them.
bool blend_inside(const AngleNode& a, float k_ca, float resolution, float* out) {
  const RetentionAtAngle* c = a.first;
  if (!(resolution > c[0].resolution)) return false;
  for (std::size_t i = 1; i < a.count; ++i)
    if (resolution <= c[i].resolution) {
      const float w = std::log(resolution / c[i - 1].resolution) /
                      std::log(c[i].resolution / c[i - 1].resolution);
      *out = (1 - w) * c[i - 1].curve.at(k_ca) + w * c[i].curve.at(k_ca);
      return true;
    }
  return false;
}

/// The nodes about `angle_deg` and the weight of the upper, linear in angle; beyond the first or
/// the last, that one alone.
AngleBracket bracket_of(const std::vector<AngleNode>& nodes, float angle_deg) {
  if (!(angle_deg > nodes.front().angle)) return {nodes.front(), nodes.front(), 0};
  for (std::size_t i = 1; i < nodes.size(); ++i)
    if (angle_deg <= nodes[i].angle)
      return {nodes[i - 1], nodes[i],
              (angle_deg - nodes[i - 1].angle) / (nodes[i].angle - nodes[i - 1].angle)};
  return {nodes.back(), nodes.back(), 1.0f};
}

AngleBracket angle_bracket(float angle_deg) {
  // The measured angles in order, with 90 deg (kRetentionCurves) among them.
  std::vector<AngleNode> nodes = angle_nodes(kRetentionAtAngles);
  const auto above =
      std::find_if(nodes.begin(), nodes.end(), [](const AngleNode& n) { return n.angle > 90.0f; });
  nodes.insert(above, {90.0f, nullptr, 0});
  return bracket_of(nodes, angle_deg);
}

/// A curve carried to `resolution` by the 90 deg curves' ratio there.
float carried(const RetentionAtAngle& e, float k_ca, float resolution) {
  if (k_ca <= 0) return 0;
  return e.curve.at(k_ca) * retention_90(k_ca, resolution) / retention_90(k_ca, e.resolution);
}

/// An angle's curves at `resolution`: between two of its resolutions, the two linearly in
/// log(R/s); outside them, the nearest carried by the 90 deg curves' ratio.
float retention_at(const AngleNode& a, float k_ca, float resolution) {
  if (!a.first) return retention_90(k_ca, resolution);
  const RetentionAtAngle* c = a.first;
  if (float r; blend_inside(a, k_ca, resolution, &r)) return r;
  return carried(resolution > c[0].resolution ? c[a.count - 1] : c[0], k_ca, resolution);
}

/// The largest k_ca an angle's curves were measured to about `resolution`.
float k_ca_max_at(const AngleNode& a, float resolution) {
  if (!a.first) return k_ca_max_90(resolution);
  const RetentionAtAngle* c = a.first;
  for (std::size_t i = 1; i < a.count; ++i)
    if (resolution > c[i - 1].resolution && resolution <= c[i].resolution)
      return std::min(c[i - 1].curve.k_ca_max, c[i].curve.k_ca_max);
  return (resolution > c[0].resolution ? c[a.count - 1] : c[0]).curve.k_ca_max;
}

}  // namespace

float retention(float k_ca, float resolution, float angle_deg) {
  const AngleBracket b = angle_bracket(angle_deg);
  if (b.w <= 0) return retention_at(b.lo, k_ca, resolution);
  if (b.w >= 1) return retention_at(b.hi, k_ca, resolution);
  return (1 - b.w) * retention_at(b.lo, k_ca, resolution) +
         b.w * retention_at(b.hi, k_ca, resolution);
}

float k_ca_max(float resolution, float angle_deg) {
  const AngleBracket b = angle_bracket(angle_deg);
  if (b.w <= 0) return k_ca_max_at(b.lo, resolution);
  if (b.w >= 1) return k_ca_max_at(b.hi, resolution);
  return std::min(k_ca_max_at(b.lo, resolution), k_ca_max_at(b.hi, resolution));
}

float k_ca_for(float static_deg, float hysteresis_deg, float resolution) {
  const float want = hysteresis_retention(static_deg, hysteresis_deg);
  // At 90 deg alone (no other angle's curve weighed) and a measured resolution (or outside
  // them): one curve, inverted in closed form.
  const RetentionBracket b = retention_bracket(resolution);
  const AngleBracket a = angle_bracket(static_deg);
  const bool only_90 =
      (a.w <= 0 && !a.lo.first) || (a.w >= 1 && !a.hi.first) || (!a.lo.first && !a.hi.first);
  if (b.lo == b.hi && only_90) return b.lo->inverse(want);
  return invert_retention([&](float k) { return retention(k, resolution, static_deg); }, want,
                          k_ca_max(resolution, static_deg));
}

float max_hysteresis_deg(float static_deg, float resolution) {
  return hysteresis_holding(static_deg,
                            retention(k_ca_max(resolution, static_deg), resolution, static_deg));
}

namespace {

/// One angle's curves of a by-beta liquid at `resolution`: one that is it alone
/// (same_resolution), else the two about it linearly in log(R/s), the nearest outside them; the
/// retention at k_ca and the smaller k_ca_max of the curves weighed.
std::pair<float, float> by_beta_at(const AngleNode& a, float k_ca, float resolution) {
  const RetentionAtAngle* c = a.first;
  for (std::size_t i = 0; i < a.count; ++i)
    if (same_resolution(resolution, c[i].resolution))
      return {c[i].curve.at(k_ca), c[i].curve.k_ca_max};
  if (float r; blend_inside(a, k_ca, resolution, &r)) return {r, k_ca_max_at(a, resolution)};
  const RetentionCurve& nearest = (resolution > c[0].resolution ? c[a.count - 1] : c[0]).curve;
  return {nearest.at(k_ca), nearest.k_ca_max};
}

/// The two measured angles of a by-beta liquid's curves about `static_deg` (bracket_of).
AngleBracket by_beta_bracket(LiquidModel liquid, float static_deg) {
  return bracket_of(angle_nodes(retention_curves(liquid)), static_deg);
}

float by_beta_retention(LiquidModel liquid, float k_ca, float static_deg, float resolution) {
  const AngleBracket b = by_beta_bracket(liquid, static_deg);
  return (1 - b.w) * by_beta_at(b.lo, k_ca, resolution).first +
         b.w * by_beta_at(b.hi, k_ca, resolution).first;
}

float by_beta_k_ca_max(LiquidModel liquid, float static_deg, float resolution) {
  const AngleBracket b = by_beta_bracket(liquid, static_deg);
  return std::min(by_beta_at(b.lo, 0, resolution).second, by_beta_at(b.hi, 0, resolution).second);
}

}  // namespace

std::span<const RetentionAtAngle> retention_curves(LiquidModel liquid) {
  switch (liquid) {
    case LiquidModel::kRelaxing:
      return kRelaxingRetention;
    case LiquidModel::kLongRange:
      return kLongRangeRetention;
    case LiquidModel::kCohesive:
      break;
  }
  return {};
}

float retention_angle_span(LiquidModel liquid) {
  return liquid == LiquidModel::kLongRange ? kLongRangeRetentionAngleSpan : kRetentionAngleSpan;
}

bool retention_covers(LiquidModel liquid, float static_deg, float resolution) {
  if (liquid == LiquidModel::kCohesive) return true;
  for (const AngleNode& a : angle_nodes(retention_curves(liquid))) {
    const float lo = a.first[0].resolution, hi = a.first[a.count - 1].resolution;
    if (std::fabs(static_deg - a.angle) <= retention_angle_span(liquid) &&
        resolution >= lo * (1 - kRetentionResolutionSpan) &&
        resolution <= hi * (1 + kRetentionResolutionSpan))
      return true;
  }
  return false;
}

float retention(LiquidModel liquid, float k_ca, float static_deg, float resolution) {
  if (liquid == LiquidModel::kCohesive) return retention(k_ca, resolution, static_deg);
  if (retention_curves(liquid).empty()) return std::numeric_limits<float>::quiet_NaN();
  return by_beta_retention(liquid, k_ca, static_deg, resolution);
}

float k_ca_for(LiquidModel liquid, float static_deg, float hysteresis_deg, float resolution) {
  if (liquid == LiquidModel::kCohesive) return k_ca_for(static_deg, hysteresis_deg, resolution);
  if (retention_curves(liquid).empty()) return std::numeric_limits<float>::quiet_NaN();
  return invert_retention(
      [&](float k) { return by_beta_retention(liquid, k, static_deg, resolution); },
      hysteresis_retention(static_deg, hysteresis_deg),
      by_beta_k_ca_max(liquid, static_deg, resolution));
}

float max_hysteresis_deg(LiquidModel liquid, float static_deg, float resolution) {
  if (liquid == LiquidModel::kCohesive) return max_hysteresis_deg(static_deg, resolution);
  if (retention_curves(liquid).empty()) return std::numeric_limits<float>::quiet_NaN();
  return hysteresis_holding(
      static_deg, by_beta_retention(liquid, by_beta_k_ca_max(liquid, static_deg, resolution),
                                    static_deg, resolution));
}

std::string resolve_degrees(WettingConfig& w, const FluidConfig& fluid, float resolution,
                            const std::string& key) {
  auto num = [](float v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", double(v));
    return std::string(b);
  };
  auto fixed1 = [](float v, const char* format = "%.1f") {  // table means, not exact values
    char b[32];
    std::snprintf(b, sizeof b, format, double(v));
    return std::string(b);
  };
  if (!w.material.empty()) {
    const materials::Material* m = materials::find(w.material);
    if (!m) {
      std::string names;
      for (const auto& mm : materials::kMaterials)
        names += (names.empty() ? "" : ", ") + std::string(mm.name);
      std::string aliases;
      for (const auto& a : materials::kAliases)
        aliases += (aliases.empty() ? "" : ", ") + std::string(a[0]);
      return key + ".material: unknown material '" + w.material + "'; expected one of " + names +
             " (also " + aliases + ")";
    }
    w.material = std::string(m->name);  // "Teflon" is reported as the preset it means
    materials::fill_in(*m, &w.contact_angle_deg, &w.hysteresis_deg);
  }
  if (w.hysteresis_deg >= 0 && w.contact_angle_deg < 0)
    return key + ".hysteresis_deg: needs the static angle too; give contact_angle_deg";
  if (w.contact_angle_deg < 0) return {};
  if (w.hysteresis_deg > 90)
    return key + ".hysteresis_deg: " + num(w.hysteresis_deg) + " deg; expected 0 to 90";
  const bool relaxing = fluid.liquid == LiquidModel::kRelaxing;
  const bool long_range = fluid.liquid == LiquidModel::kLongRange;
  const bool by_beta = relaxing || long_range;  // beta sets the angle; the Abe force is off
  const FluidConfig base = named_liquid(fluid.liquid);
  if (fluid.cohesion != base.cohesion || fluid.curvature != base.curvature ||
      fluid.cohesion_range != base.cohesion_range)
    return key + ".contact_angle_deg: the " + liquid_name(fluid.liquid) + " liquid's " +
           (by_beta ? "beta" : "k_ift") + " table is measured at fluid.cohesion " +
           num(base.cohesion) + ", fluid.curvature " + num(base.curvature) +
           " and fluid.cohesion_range " + num(base.cohesion_range) + ", got " +
           num(fluid.cohesion) + ", " + num(fluid.curvature) + " and " + num(fluid.cohesion_range) +
           (by_beta ? " (or give beta)" : " (give k_ift and beta, or \"liquid\": \"relaxing\")");
  if (by_beta && w.model == WettingModel::kNone)
    return key + ".contact_angle_deg: the none model has no adhesion to set an angle with";
  if (!by_beta && w.model != WettingModel::kAbe)
    return key + ".contact_angle_deg: only the abe model is calibrated in degrees";
  if (by_beta && w.hysteresis_deg >= 0 &&
      !retention_covers(fluid.liquid, w.contact_angle_deg, resolution)) {
    // Its sliding onset is measured at a few resolutions and angles (retention_curves).
    std::string where;
    for (const AngleNode& a : angle_nodes(retention_curves(fluid.liquid))) {
      where += (where.empty() ? "" : ", ") + fixed1(a.angle, "%.0f") + " deg at R/s ";
      for (std::size_t i = 0; i < a.count; ++i)
        where += (i ? " and " : "") + fixed1(a.first[i].resolution, "%.3g");
    }
    const std::string what = std::string(" of hysteresis: the ") + liquid_name(fluid.liquid) +
                             " liquid's sliding onset is measured at " + where + ", used within " +
                             fixed1(retention_angle_span(fluid.liquid), "%.0f") +
                             " deg of those angles and from " +
                             fixed1(100 * kRetentionResolutionSpan, "%.0f") +
                             " % below an angle's coarsest resolution to as much above its "
                             "finest; this drop is R/s " +
                             fixed1(resolution, "%.3g") + " at " + num(w.contact_angle_deg) +
                             " deg (docs/calibration.md; k_ca may still be given)";
    if (!w.material.empty())
      return key + ".material: '" + w.material + "' has " + num(w.hysteresis_deg) + " deg" + what +
             "; or remove the material and give its static angle, contact_angle_deg " +
             num(w.contact_angle_deg);
    return key + ".hysteresis_deg: " + num(w.hysteresis_deg) + " deg" + what;
  }
  const Table& t = shipped_for(fluid.liquid);
  const auto [lo, hi] = liquid_angle_range(fluid.liquid, resolution);
  if (w.contact_angle_deg < lo || w.contact_angle_deg > hi) {
    // The cohesive table stops near 110-130 deg; where the relaxing liquid's reaches the angle,
    // say so, since that is the one-key way to get it (PTFE, superhydrophobic coatings).
    std::string other;
    if (!relaxing) {
      const auto [rlo, rhi] = relaxing_angle_range(resolution);
      if (w.contact_angle_deg >= rlo && w.contact_angle_deg <= rhi)
        other = "; the relaxing liquid (\"fluid\": {\"liquid\": \"relaxing\"}) reaches " +
                fixed1(rlo) + "-" + fixed1(rhi) + " deg there";
    }
    return key + ".contact_angle_deg: " + num(w.contact_angle_deg) +
           " deg is outside the calibrated range " + fixed1(lo) + "-" + fixed1(hi) +
           " deg for drops of R/s = " + fixed1(resolution, "%.3g") +
           (by_beta ? std::string(" of the ") + liquid_name(fluid.liquid) + " liquid" : "") +
           (w.material.empty() ? "" : " (material '" + w.material + "')") +
           (relaxing     ? " (or give beta and colour instead of an angle)"
            : long_range ? " (or give beta instead of an angle)"
                         : " (or give k_ift and beta instead of an angle)") +
           other;
  }
  if (by_beta) {
    if (long_range) {
      w.beta = value_for(t, w.contact_angle_deg, resolution);
    } else {
      const RelaxingWetting rw = relaxing_wetting_for(w.contact_angle_deg, resolution);
      w.beta = rw.beta;
      w.colour = rw.colour;
    }
    w.k_ift = 0;
    if (w.hysteresis_deg >= 0) {
      w.k_ca = k_ca_for(fluid.liquid, w.contact_angle_deg, w.hysteresis_deg, resolution);
      if (!(w.k_ca >= 0))
        return key + ".hysteresis_deg: " + num(w.hysteresis_deg) + " deg around " +
               num(w.contact_angle_deg) + " deg is more than the kinetic model holds on the " +
               liquid_name(fluid.liquid) + " liquid; at most " +
               fixed1(std::floor(
                          10 * max_hysteresis_deg(fluid.liquid, w.contact_angle_deg, resolution)) /
                      10) +
               " deg (docs/calibration.md, sliding onset)" +
               (w.material.empty() ? "" : " (material '" + w.material + "')");
    }
    return {};
  }
  w.k_ift = value_for(t, w.contact_angle_deg, resolution);
  w.c = t.c;
  w.beta = t.beta;
  if (w.hysteresis_deg >= 0) {
    w.k_ca = k_ca_for(w.contact_angle_deg, w.hysteresis_deg, resolution);
    if (!(w.k_ca >= 0))
      return key + ".hysteresis_deg: " + num(w.hysteresis_deg) + " deg around " +
             num(w.contact_angle_deg) + " deg is more than the kinetic model holds; at most " +
             // rounded down: 25.96 is not "at most 26" when 26 was refused
             fixed1(std::floor(10 * max_hysteresis_deg(w.contact_angle_deg, resolution)) / 10) +
             " deg at this resolution (R/s " + fixed1(resolution, "%.3g") +
             "; docs/calibration.md, sliding onset)" +
             (w.material.empty() ? "" : " (material '" + w.material + "')");
  }
  return {};
}

float scene_resolution(const SceneConfig& sc) {
  const float s = sc.simulation.particle_spacing;
  float r = 0;
  for (const DropConfig& d : sc.drops)
    r = std::max(r, d.particles > 0 ? sphere_radius_in_spacings(d.particles) : d.radius / s);
  return r;
}

double scene_bond_number(const SceneConfig& sc) {
  const double radius = double(scene_resolution(sc)) * sc.simulation.particle_spacing;
  return double(sc.fluid.density) * length(sc.simulation.gravity) * radius * radius /
         sc.fluid.surface_tension;
}

std::vector<std::string> wetting_notes(const SceneConfig& sc) {
  std::vector<std::string> notes;
  // Angles in degrees set the constants they map to; a constant the scene gave another value
  // (a --set contact_angle_deg on a scene written with k_ift, say) is replaced, and that should
  // not be silent. On a resolved scene (World::scene()) the constants are the ones used.
  for (std::size_t i = 0; i < sc.solids.size(); ++i) {
    const WettingConfig& w = sc.solids[i].wetting;
    std::string replaced;
    for (const WettingConfig::Given& g : w.raw_given) {
      const float used = raw_wetting_value(w, g.key);
      if (used == g.value) continue;
      char change[96];
      std::snprintf(change, sizeof change, "%s %.4g -> %.4g", g.key.c_str(), double(g.value),
                    double(used));
      replaced += (replaced.empty() ? "" : ", ") + std::string(change);
    }
    if (replaced.empty()) continue;
    notes.push_back("solids[" + std::to_string(i) + "] (" + sc.solids[i].name + "): " +
                    (w.material.empty() ? std::string("the angles in degrees")
                                        : "material '" + w.material + "'") +
                    " set " + replaced +
                    ", in place of the values given (summary.json's \"wetting\" has the ones "
                    "used)");
  }
  if (sc.fluid.liquid == LiquidModel::kCohesive) {
    // The paper's liquid has a yield stress: its drops of Bond number 0.5 and more miss the angle
    // asked by tens of degrees (docs/validation.md, the young-laplace and material rows).
    const double radius = double(scene_resolution(sc)) * sc.simulation.particle_spacing;
    const double bond = scene_bond_number(sc);
    for (std::size_t i = 0; i < sc.solids.size() && bond >= kCohesiveNoteBond; ++i) {
      const WettingConfig& w = sc.solids[i].wetting;
      if (w.model != WettingModel::kAbe || (w.contact_angle_deg < 0 && w.material.empty()))
        continue;
      char line[1024];
      std::snprintf(
          line, sizeof line,
          "solids[%zu] (%s): a drop of the cohesive liquid this large (R %.3g mm, Bond "
          "number %.2g) does not settle at the angle asked: in the validation its drops "
          "of Bond number 0.5-5 set to 45-125 deg settled at 24-84 deg by the "
          "Young-Laplace fit (its yield stress; docs/validation.md, docs/calibration.md). "
          "The long-range liquid (\"fluid\": {\"liquid\": \"long_range\"}) holds its "
          "Young-Laplace shape within 3 %% at 130 deg up to Bond number 5 (below about 115 "
          "deg, put such a drop down gently), the relaxing liquid (\"liquid\": "
          "\"relaxing\") 110-125 deg at these sizes",
          i, sc.solids[i].name.c_str(), 1e3 * radius, bond);
      notes.emplace_back(line);
    }
    return notes;
  }
  // The relaxing liquid's low angles (the solid's colour) hold for drops up to about Bo 1; a
  // puddle whose colour the wetted layer cuts (below about 90 deg) settles steeper
  // (docs/calibration.md, "Puddles of the colour-set angles": at Bo 5, 45 deg asked settled at
  // 57 deg from a sphere and 44-47 deg from a cap spread past its footprint, 75 deg at 80-84 deg
  // from either).
  static_assert(kColourNoteColour == wetted_layer::kCutFromColour, "the note starts with the cut");
  const double bond = scene_bond_number(sc);
  if (sc.fluid.liquid == LiquidModel::kLongRange) {
    // Its puddles below about 115 deg keep their deposit (docs/calibration.md, "The long-range
    // liquid's table"); a scene that settles its drops gently has done what the note advises.
    const bool gentle = sc.simulation.settle_time > 0;
    for (std::size_t i = 0; i < sc.solids.size() && bond >= kColourNoteBond && !gentle; ++i) {
      const WettingConfig& w = sc.solids[i].wetting;
      if (w.model == WettingModel::kNone || !(w.beta > kLongRangeNoteBeta)) continue;
      char line[512];
      std::snprintf(line, sizeof line,
                    "solids[%zu] (%s): beta %.3g sets an angle below about 115 deg, and a drop of "
                    "the long-range liquid this large (Bond number %.2g) keeps how it was put "
                    "down: at Bond number 5 and 100 deg, dropped as a sphere it stayed as far as "
                    "it spread (77 deg, 23 %% low), put down gently it settled at 108 deg, 8 %% "
                    "high; put it down gently (\"settle_time\") (docs/calibration.md, \"The "
                    "long-range liquid's table\")",
                    i, sc.solids[i].name.c_str(), double(w.beta), bond);
      notes.emplace_back(line);
    }
    return notes;
  }
  if (!(sc.fluid.curvature > 0)) return notes;  // the colour only enters the curvature's normals
  for (std::size_t i = 0; i < sc.solids.size() && bond >= kColourNoteBond; ++i) {
    const WettingConfig& w = sc.solids[i].wetting;
    if (w.model == WettingModel::kNone || !(w.colour > kColourNoteColour)) continue;
    char line[512];
    std::snprintf(line, sizeof line,
                  "solids[%zu] (%s): colour %.3g sets an angle below about 90 deg, and a drop "
                  "this large (Bond number %.2g) settles steeper than that: at Bond number 5, "
                  "75 deg asked settled at 83 deg, and 45 deg at 57 deg put down as a sphere "
                  "but at 44-47 deg put down spread past its footprint (\"cap_angle_deg\": 20) "
                  "(docs/calibration.md, \"Puddles of the colour-set angles\")",
                  i, sc.solids[i].name.c_str(), double(w.colour), bond);
    notes.emplace_back(line);
  }
  return notes;
}

std::pair<float, float> placement_offset(int placement) {
  // R2: a1 = 1/g, a2 = 1/g^2 with g^3 = g + 1 (Roberts 2018); well spread for any count.
  constexpr double a1 = 0.7548776662466927, a2 = 0.5698402909980532;
  const double p = placement;
  return {float(0.5 * (p * a1 - std::floor(p * a1))), float(0.5 * (p * a2 - std::floor(p * a2)))};
}

std::pair<float, float> mean_and_sd(const std::vector<float>& angles) {
  if (angles.empty()) return {0.0f, 0.0f};
  double sum = 0;
  for (float a : angles) sum += a;
  const double mean = sum / double(angles.size());
  double ss = 0;
  for (float a : angles) ss += (a - mean) * (a - mean);
  const double sd = angles.size() > 1 ? std::sqrt(ss / double(angles.size() - 1)) : 0.0;
  return {float(mean), float(sd)};
}

SceneConfig experiment(float resolution, float k_ift, float beta, float c, int placement) {
  constexpr float kRadius = kExperimentRadius;
  const float s = kRadius / resolution;
  SceneConfig sc;
  sc.name = "contact-angle-calibration";
  sc.simulation.particle_spacing = s;
  sc.simulation.duration = 0.3f;
  SolidConfig plate;
  plate.name = "plate";
  plate.min = {-3 * kRadius, -std::max(3 * s, 6e-4f), -3 * kRadius};
  plate.max = {3 * kRadius, 0, 3 * kRadius};
  plate.wetting.model = WettingModel::kAbe;
  plate.wetting.k_ift = k_ift;
  plate.wetting.beta = beta;
  plate.wetting.c = c;
  sc.solids.push_back(plate);
  DropConfig d;
  d.particles = static_cast<int>(
      std::lround(4.0 / 3.0 * std::numbers::pi * std::pow(double(resolution), 3.0)));
  const float r = equivalent_radius(d, s);
  const auto [ox, oz] = placement_offset(placement);
  d.center = {ox * s, r + s, oz * s};  // one spacing above the plate
  sc.drops.push_back(d);
  sc.output.every = 0.3f;
  return sc;
}

SceneConfig relaxing_experiment(float resolution, float beta, float cap_deg, float colour,
                                int placement, LiquidModel liquid) {
  const bool long_range = liquid == LiquidModel::kLongRange;
  SceneConfig sc = experiment(resolution, 0.0f, beta, 15.0f);
  sc.solids[0].wetting.colour = colour;
  sc.name = long_range ? "long-range-angle-calibration" : "relaxing-angle-calibration";
  sc.fluid = long_range ? long_range_liquid() : relaxing_liquid();
  sc.simulation.duration = long_range ? kLongRangeSettle : 0.2f;
  sc.output.every = sc.simulation.duration;
  sc.drops[0].cap_angle_deg = cap_deg;
  const float s = sc.simulation.particle_spacing;
  const auto [ox, oz] = placement_offset(placement);
  sc.drops[0].center = {ox * s, s, oz * s};  // base one spacing up
  return sc;
}

}  // namespace shizuku::calibration
