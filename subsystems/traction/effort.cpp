#include "subsystems/traction/effort.hpp"

#include <algorithm>
#include <cmath>

namespace hstsim::traction {

double EffortEnvelope::at(double speed) const {
  const double v = std::abs(speed);
  // The first piece whose range contains v (ranges are (previous up_to, up_to]).
  for (const EffortPiece& p : pieces) {
    if (v <= p.up_to || &p == &pieces.back()) {
      const double f = p.a + p.b * v + (p.c != 0.0 ? p.c / std::max(v, 1e-9) : 0.0);
      return scale * std::max(f, 0.0);
    }
  }
  return 0.0;
}

double LimitTable::at(double u) const {
  if (voltage.empty()) return 1.0;
  if (u <= voltage.front()) return factor.front();
  if (u >= voltage.back()) return factor.back();
  const auto it = std::upper_bound(voltage.begin(), voltage.end(), u);
  const std::size_t i = static_cast<std::size_t>(it - voltage.begin());
  return factor[i - 1] + (factor[i] - factor[i - 1]) * (u - voltage[i - 1]) / (voltage[i] - voltage[i - 1]);
}

double playOperator(double memory, double input, double band) {
  const double half = 0.5 * band;
  if (input > memory + half) return input - half;
  if (input < memory - half) return input + half;
  return memory;
}

double dcLinkHoldUp(double capacitance, double voltage, double min_voltage, double power) {
  if (power <= 0.0) return std::numeric_limits<double>::infinity();
  return capacitance * (voltage * voltage - min_voltage * min_voltage) / (2.0 * power);
}

}  // namespace hstsim::traction
