#include "subsystems/traction/adhesion.hpp"

#include <cmath>

namespace hstsim::traction {

double curtiusKniffler(double speed) { return 7.5 / (3.6 * std::abs(speed) + 44.0) + 0.161; }

double slipCurve(double dv, double mu, double k) { return 2.0 * k * mu * mu * dv / (mu * mu * dv * dv + k * k); }

double AdhesionConfig::scaleAt(double x) const {
  for (const AdhesionSection& s : sections)
    if (x >= s.from && x < s.to) return s.friction_scale;
  return friction_scale;
}

double AdhesionConfig::coefficient(double dv, double v, double x) const {
  return slipCurve(dv, scaleAt(x) * curtiusKniffler(v), k);
}

}  // namespace hstsim::traction
