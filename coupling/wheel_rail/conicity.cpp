#include "coupling/wheel_rail/conicity.hpp"

#include <cmath>
#include <numbers>

#include "hstsim/core/error.hpp"

namespace hstsim::wheel_rail {

KinematicPoint kinematicAt(const ContactTable& table, double y) {
  const ContactState s = table.lookup(y);
  const ContactPoint &l = s.wheel[0].points[0], &r = s.wheel[1].points[0];
  KinematicPoint k{y, l.radius - r.radius, l.angle - r.angle, std::tan(l.angle) - std::tan(r.angle), s.pose.roll, 0.0};
  const double b0 = table.nominalHalfSpan();
  if (std::abs(y) > 1e-6) {
    k.rollCoefficient = b0 * s.pose.roll / y;
  } else {  // the limit y → 0: central difference over ±10 µm
    const double h = 1e-5;
    k.rollCoefficient = b0 * (table.lookup(h).pose.roll - table.lookup(-h).pose.roll) / (2 * h);
  }
  return k;
}

double equivalentConicity(const ContactTable& table, double amplitude, int samples) {
  if (!(amplitude > 0.0) || samples < 8) throw InputError("equivalentConicity: amplitude must be > 0");
  double sum = 0.0;
  for (int k = 0; k < samples; ++k) {
    const double th = 2.0 * std::numbers::pi * (k + 0.5) / samples, st = std::sin(th);
    const ContactState s = table.lookup(amplitude * st);
    sum += (s.wheel[0].points[0].radius - s.wheel[1].points[0].radius) * st;
  }
  return sum / (samples * amplitude);  // 1/(2πA) · Σ Δr sinθ · 2π/N
}

}  // namespace hstsim::wheel_rail
