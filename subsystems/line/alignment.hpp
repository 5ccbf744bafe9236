#pragma once
// The line's geometry by chainage s: horizontal alignment (straights, clothoid transitions,
// circular curves), cant with its linear ramps on the transitions, and the vertical profile
// (gradients joined by parabolic vertical curves). It gives the track-following frame of the
// vehicle model: position, heading ψ, curvature κ and dκ/ds, cant angle φ and dφ/ds, grade.
//
// Conventions: plan x, y with y to the LEFT of the direction of travel at s = 0, heading ψ from
// the x axis (left positive); curvature and radius positive for a LEFT-hand curve; cant is the
// height of the outer rail over the inner one (m, ≥ 0, outer = right for a left-hand curve),
// φ = asin(cant / rail-centre distance) positive rolling towards the curve's centre.
#include <cmath>
#include <string>
#include <vector>

#include "hstsim/core/schema.hpp"

namespace hstsim::line {

enum class AlignmentElementType { kStraight, kTransition, kCurve };

struct AlignmentElement {
  AlignmentElementType type = AlignmentElementType::kStraight;
  double length = 100.0;  // m
  double radius = 0.0;    // m, curves only: signed (+ left), |R| > 0
  double cant = 0.0;      // m, curves only: the curve's cant (transitions ramp it linearly)

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.choice("type", type, {{"straight", AlignmentElementType::kStraight}, {"transition", AlignmentElementType::kTransition},
                            {"curve", AlignmentElementType::kCurve}},
             {"-", "straight; transition (clothoid: curvature and cant linear between the neighbours); curve (circular)"}, true);
    v.required("length", length, {"m", "Length of the element"}, s::positive());
    v.optional("radius", radius, {"m", "curve: radius, + for a left-hand curve"});
    v.optional("cant", cant, {"m", "curve: cant (outer rail over inner rail)"}, s::between(0.0, 0.25));
    v.check(type != AlignmentElementType::kCurve || std::abs(radius) >= 100.0, "radius", "a curve needs |radius| >= 100 m");
    v.check(type == AlignmentElementType::kCurve || (radius == 0.0 && cant == 0.0), "radius",
            "radius and cant belong to curves (transitions take them from their neighbours)");
  }
};

// A point of vertical intersection: the gradients meet here, rounded by a parabolic vertical
// curve of the given radius (0 at the first and last point).
struct VerticalPoint {
  double chainage = 0.0;   // m
  double elevation = 0.0;  // m
  double radius = 0.0;     // m, vertical-curve radius (≥ 0)

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.required("chainage", chainage, {"m", "Chainage of the point of vertical intersection"});
    v.required("elevation", elevation, {"m", "Elevation there"});
    v.optional("radius", radius, {"m", "Radius of the parabolic vertical curve at this point (0: none)"}, s::nonNegative());
  }
};

struct AlignmentConfig {
  double start = 0.0;                   // m, chainage at the start of the first element
  double rail_distance = 1.5;           // m, between the rails' centres (for the cant angle)
  std::vector<AlignmentElement> elements;  // from the start on; empty = straight and level
  std::vector<VerticalPoint> vertical;     // ascending chainage; empty = level

  // "" when the elements and vertical points make a line, else "<key>: <problem>" from the
  // Alignment constructor (neighbouring transitions, transitions between curves of opposite
  // hand, overlapping vertical curves, a cant as large as the rail distance): the reader reports
  // it with file:line:column instead of the run failing after the case was accepted.
  std::string geometryError() const;

  template <class V>
  void visit(V& v);
};

struct AlignmentPoint {
  double x = 0, y = 0, heading = 0;   // m, m, rad
  double curvature = 0;               // 1/m, + left
  double curvature_rate = 0;          // 1/m², dκ/ds
  double cant = 0;                    // m
  double cant_angle = 0;              // rad, + towards the curve centre (left for a left-hand curve)
  double cant_angle_rate = 0;         // rad/m, dφ/ds
  double elevation = 0;               // m
  double grade = 0;                   // -, dz/ds
  double vertical_curvature = 0;      // 1/m, d²z/ds² (+ sag)
};

class Alignment {
 public:
  explicit Alignment(const AlignmentConfig& config);  // throws InputError naming the key
  // Geometry at chainage s; beyond the ends the first/last element continues. No allocation.
  AlignmentPoint at(double s) const;
  // The vertical profile alone (what at() reports as elevation, grade, vertical_curvature), for
  // users that need no plan geometry. No allocation.
  struct Vertical {
    double elevation = 0, grade = 0, curvature = 0;  // m, -, 1/m
  };
  Vertical vertical(double s) const;
  double start() const { return start_; }
  double end() const { return seg_.empty() ? start_ : seg_.back().s1; }

 private:
  struct Segment {
    double s0, s1, k0, k1, c0, c1;  // chainage, curvature and cant at both ends
    double x0, y0, psi0;            // plan state at s0
  };
  void plan(const Segment& g, double ds, double& x, double& y, double& psi) const;
  double start_ = 0, rail_distance_ = 1.5;
  std::vector<Segment> seg_;
  std::vector<VerticalPoint> vpi_;
};

template <class V>
void AlignmentConfig::visit(V& v) {
  namespace s = schema;
  v.optional("start", start, {"m", "Chainage at the start of the first element"});
  v.optional("rail_distance", rail_distance, {"m", "Distance between the rails' centres (cant angle = asin(cant / it))"}, s::positive());
  v.list("elements", elements, {"", "Horizontal alignment from the start on (empty: straight)"});
  v.list("vertical", vertical, {"", "Points of vertical intersection, ascending chainage (empty: level)"});
  bool ascending = true;
  for (std::size_t i = 1; i < vertical.size(); ++i) ascending = ascending && vertical[i].chainage > vertical[i - 1].chainage;
  v.check(ascending, "vertical", "chainages must be strictly ascending");
  v.check(vertical.size() != 1, "vertical", "needs at least two points (or none)");
  if (ascending && vertical.size() != 1) {
    const std::string e = geometryError();
    v.check(e.empty(), e.rfind("vertical", 0) == 0 ? "vertical" : "elements", e);
  }
}

}  // namespace hstsim::line
