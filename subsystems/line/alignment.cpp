#include "subsystems/line/alignment.hpp"

#include <algorithm>
#include <array>

#include "hstsim/core/error.hpp"

namespace hstsim::line {
namespace {

// 16-point Gauss–Legendre on [0, 1] (nodes and weights), exact for polynomials of degree 31:
// cos and sin of a clothoid's heading (a quadratic with a small range) to rounding.
constexpr std::array<double, 8> kGlX = {0.0950125098376374, 0.2816035507792589, 0.4580167776572274, 0.6178762444026438,
                                        0.7554044083550030, 0.8656312023878318, 0.9445750230732326, 0.9894009349916499};
constexpr std::array<double, 8> kGlW = {0.1894506104550685, 0.1826034150449236, 0.1691565193950025, 0.1495959888165767,
                                        0.1246289712555339, 0.0951585116824928, 0.0622535239386479, 0.0271524594117541};

[[noreturn]] void bad(const std::string& key, const std::string& what) { throw InputError("alignment." + key + ": " + what); }

}  // namespace

std::string AlignmentConfig::geometryError() const {
  try {
    const Alignment line(*this);
  } catch (const InputError& e) {
    const std::string m = e.what(), prefix = "alignment.";
    return m.rfind(prefix, 0) == 0 ? m.substr(prefix.size()) : m;
  }
  return {};
}

Alignment::Alignment(const AlignmentConfig& c) : start_(c.start), rail_distance_(c.rail_distance), vpi_(c.vertical) {
  if (!(c.rail_distance > 0)) bad("rail_distance", "must be > 0");
  const auto& e = c.elements;
  auto endCurvature = [&](std::size_t i) {  // curvature and cant an element presents to a transition
    if (e[i].type == AlignmentElementType::kCurve) return std::pair{1.0 / e[i].radius, e[i].cant};
    return std::pair{0.0, 0.0};
  };
  double s = c.start, x = 0, y = 0, psi = 0;
  for (std::size_t i = 0; i < e.size(); ++i) {
    const std::string key = "elements[" + std::to_string(i) + "]";
    if (!(e[i].length > 0)) bad(key + ".length", "must be > 0");
    Segment g{s, s + e[i].length, 0, 0, 0, 0, x, y, psi};
    switch (e[i].type) {
      case AlignmentElementType::kStraight: break;
      case AlignmentElementType::kCurve:
        if (!(std::abs(e[i].radius) >= 100.0)) bad(key + ".radius", "a curve needs |radius| >= 100 m");
        g.k0 = g.k1 = 1.0 / e[i].radius;
        g.c0 = g.c1 = e[i].cant;
        break;
      case AlignmentElementType::kTransition: {
        const bool prev_t = i > 0 && e[i - 1].type == AlignmentElementType::kTransition;
        const bool next_t = i + 1 < e.size() && e[i + 1].type == AlignmentElementType::kTransition;
        if (prev_t || next_t) bad(key + ".type", "a transition must lie between straights or curves, not next to another transition");
        const auto [k0, c0] = i > 0 ? endCurvature(i - 1) : std::pair{0.0, 0.0};
        const auto [k1, c1] = i + 1 < e.size() ? endCurvature(i + 1) : std::pair{0.0, 0.0};
        if (k0 * k1 < 0) bad(key + ".type", "a transition between curves of opposite hand needs a straight between them");
        g.k0 = k0, g.k1 = k1, g.c0 = c0, g.c1 = c1;
        break;
      }
    }
    if (std::max(g.c0, g.c1) >= rail_distance_) bad(key + ".cant", "must be smaller than rail_distance");
    seg_.push_back(g);
    plan(g, e[i].length, x, y, psi);
    s += e[i].length;
  }
  // Vertical curves must fit between their neighbours' tangent points.
  for (std::size_t j = 1; j + 1 < vpi_.size(); ++j) {
    const double g0 = (vpi_[j].elevation - vpi_[j - 1].elevation) / (vpi_[j].chainage - vpi_[j - 1].chainage);
    const double g1 = (vpi_[j + 1].elevation - vpi_[j].elevation) / (vpi_[j + 1].chainage - vpi_[j].chainage);
    const double half = 0.5 * vpi_[j].radius * std::abs(g1 - g0);
    auto halfAt = [&](std::size_t k) {
      if (k == 0 || k + 1 >= vpi_.size()) return 0.0;
      const double a = (vpi_[k].elevation - vpi_[k - 1].elevation) / (vpi_[k].chainage - vpi_[k - 1].chainage);
      const double b = (vpi_[k + 1].elevation - vpi_[k].elevation) / (vpi_[k + 1].chainage - vpi_[k].chainage);
      return 0.5 * vpi_[k].radius * std::abs(b - a);
    };
    if (vpi_[j].chainage - half < vpi_[j - 1].chainage + halfAt(j - 1) || vpi_[j].chainage + half > vpi_[j + 1].chainage - halfAt(j + 1))
      bad("vertical[" + std::to_string(j) + "].radius", "the vertical curve overlaps its neighbour's (tangent length " + std::to_string(half) + " m)");
  }
  if (!vpi_.empty()) {
    if (vpi_.front().radius != 0.0 || vpi_.back().radius != 0.0) bad("vertical", "the first and last points take no vertical curve (radius 0)");
  }
}

void Alignment::plan(const Segment& g, double ds, double& x, double& y, double& psi) const {
  const double L = g.s1 - g.s0, dk = (g.k1 - g.k0) / L;
  const double x0 = g.x0, y0 = g.y0, p0 = g.psi0;
  if (g.k0 == 0.0 && g.k1 == 0.0) {
    x = x0 + ds * std::cos(p0), y = y0 + ds * std::sin(p0), psi = p0;
  } else if (dk == 0.0) {
    const double k = g.k0;
    psi = p0 + k * ds;
    x = x0 + (std::sin(psi) - std::sin(p0)) / k;
    y = y0 - (std::cos(psi) - std::cos(p0)) / k;
  } else {
    double cx = 0, cy = 0;
    for (std::size_t i = 0; i < kGlX.size(); ++i)
      for (double u : {0.5 - 0.5 * kGlX[i], 0.5 + 0.5 * kGlX[i]}) {
        const double t = u * ds, ph = p0 + g.k0 * t + 0.5 * dk * t * t;
        cx += 0.5 * kGlW[i] * std::cos(ph);
        cy += 0.5 * kGlW[i] * std::sin(ph);
      }
    x = x0 + ds * cx, y = y0 + ds * cy;
    psi = p0 + g.k0 * ds + 0.5 * dk * ds * ds;
  }
}

AlignmentPoint Alignment::at(double s) const {
  AlignmentPoint p;
  if (seg_.empty()) {
    p.x = s - start_;
  } else {
    // The segment containing s; before the start the first one, beyond the end the last one
    // continue (a straight or a curve continues as itself; a transition's ramp is held).
    auto it = std::upper_bound(seg_.begin(), seg_.end(), s, [](double v, const Segment& g) { return v < g.s1; });
    const Segment& g = it == seg_.end() ? seg_.back() : *it;
    const double L = g.s1 - g.s0;
    const double ds = std::clamp(s - g.s0, 0.0, L), extra = s - g.s0 - ds;
    plan(g, ds, p.x, p.y, p.heading);
    const double u = ds / L;
    p.curvature = g.k0 + (g.k1 - g.k0) * u;
    p.cant = g.c0 + (g.c1 - g.c0) * u;
    const bool inside = extra == 0.0;
    p.curvature_rate = inside ? (g.k1 - g.k0) / L : 0.0;
    if (extra != 0.0) {  // continue along the end state
      const Segment tail{g.s0 + ds, g.s0 + ds + std::abs(extra) + 1.0, p.curvature, p.curvature, p.cant, p.cant, p.x, p.y, p.heading};
      plan(tail, extra, p.x, p.y, p.heading);
    }
    const double hand = (g.k0 != 0.0 ? g.k0 : g.k1) >= 0.0 ? 1.0 : -1.0;
    p.cant_angle = hand * std::asin(p.cant / rail_distance_);
    const double dc = inside ? (g.c1 - g.c0) / L : 0.0;
    p.cant_angle_rate = hand * dc / std::sqrt(rail_distance_ * rail_distance_ - p.cant * p.cant);
  }
  const Vertical v = vertical(s);
  p.elevation = v.elevation, p.grade = v.grade, p.vertical_curvature = v.curvature;
  return p;
}

Alignment::Vertical Alignment::vertical(double s) const {
  Vertical out;
  if (vpi_.size() < 2) return out;
  // Grade line through the points of intersection, rounded by parabolas of radius R.
  const auto grade = [&](std::size_t k) {  // grade between points k and k+1
    return (vpi_[k + 1].elevation - vpi_[k].elevation) / (vpi_[k + 1].chainage - vpi_[k].chainage);
  };
  std::size_t k = 0;
  while (k + 2 < vpi_.size() && s > vpi_[k + 1].chainage) ++k;
  // Tangent line of segment k, then the vertical curves at its two ends if s lies in them.
  double z = vpi_[k].elevation + grade(k) * (s - vpi_[k].chainage), g = grade(k), curv = 0.0;
  for (std::size_t j : {k, k + 1}) {
    if (j == 0 || j + 1 >= vpi_.size() || vpi_[j].radius == 0.0) continue;
    const double g0 = grade(j - 1), g1 = grade(j), half = 0.5 * vpi_[j].radius * std::abs(g1 - g0);
    const double d = s - (vpi_[j].chainage - half);
    if (d < 0.0 || d > 2.0 * half || half == 0.0) continue;
    const double c = (g1 - g0) / (2.0 * half);  // d²z/ds² = Δg / T
    z = vpi_[j].elevation + g0 * (s - vpi_[j].chainage) + 0.5 * c * d * d;
    g = g0 + c * d;
    curv = c;
  }
  out.elevation = z, out.grade = g, out.curvature = curv;
  return out;
}

}  // namespace hstsim::line
