#include "subsystems/wind/wind_field.hpp"

#include <cmath>
#include <numbers>

#include "hstsim/core/error.hpp"

namespace hstsim::wind {

ApparentWind apparentWind(double speed, const AirVelocity& air, double lateral_velocity) {
  ApparentWind a;
  a.wx = air.x - speed;
  a.wy = air.y - lateral_velocity;
  a.wz = air.z;
  a.speed = std::hypot(a.wx, a.wy);
  a.yaw = std::atan2(std::abs(a.wy), -a.wx);
  a.from_left = a.wy <= 0.0;
  return a;
}

double meanSpeedAt(const MeanWindConfig& m, double z) {
  switch (m.profile) {
    case HeightProfile::kUniform:
      return m.speed;
    case HeightProfile::kPowerLaw:
      return z > 0 ? m.speed * std::pow(z / m.reference_height, m.exponent) : 0.0;
    case HeightProfile::kLogLaw:
      // Below the roughness length the log law has no meaning: still air.
      return z > m.roughness_length ? m.speed * std::log(z / m.roughness_length) / std::log(m.reference_height / m.roughness_length) : 0.0;
  }
  return m.speed;
}

SteadyWind::SteadyWind(const MeanWindConfig& mean) : config_(mean) {
  const double b = mean.direction * std::numbers::pi / 180.0;
  cos_ = std::cos(b);
  sin_ = std::sin(b);
}

AirVelocity SteadyWind::mean(double, double z) const {
  const double u = meanSpeedAt(config_, z);
  return {-u * cos_, -u * sin_, 0.0};
}

AirVelocity SteadyWind::velocity(double, double s, double z) const { return mean(s, z); }

std::vector<std::pair<std::string, std::string>> SteadyWind::describe() const {
  const char* profile = config_.profile == HeightProfile::kUniform ? "uniform" : config_.profile == HeightProfile::kPowerLaw ? "power_law" : "log_law";
  return {{"wind_model", "steady"},
          {"wind_speed", std::to_string(config_.speed)},
          {"wind_reference_height", std::to_string(config_.reference_height)},
          {"wind_direction_deg", std::to_string(config_.direction)},
          {"wind_profile", profile}};
}

std::unique_ptr<WindField> makeWindField(const WindConfig& config) { return std::make_unique<SteadyWind>(config.mean); }

}  // namespace hstsim::wind
