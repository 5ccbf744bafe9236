#include "subsystems/traction/traction_config.hpp"

#include <algorithm>

namespace hstsim::traction {

double DriverConfig::programme(double s) const {
  const std::vector<double>& y = mode == DriverMode::kTargetSpeed ? target_speed : notch;
  if (s <= at.front()) return y.front();
  if (s >= at.back()) return y.back();
  const auto it = std::upper_bound(at.begin(), at.end(), s);
  const std::size_t i = static_cast<std::size_t>(it - at.begin());
  return y[i - 1] + (y[i] - y[i - 1]) * (s - at[i - 1]) / (at[i] - at[i - 1]);
}

}  // namespace hstsim::traction
