#include "subsystems/wind/wind_field.hpp"

#include <cmath>
#include <numbers>

#include "hstsim/core/error.hpp"
#include "hstsim/core/schema_validation.hpp"
#include "subsystems/wind/gust.hpp"
#include "subsystems/wind/turbulent_field.hpp"

#include <cstdio>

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

CaseWind::CaseWind(const WindConfig& config) : config_(config), shape_(config.mean), steady_(config.mean) {
  shape_.speed = 1.0;
  beta_ = config.mean.direction * std::numbers::pi / 180.0;
  cos_ = std::cos(beta_);
  sin_ = std::sin(beta_);
  if (config.gust) gust_ = std::make_unique<Gust>(*config.gust, config.mean);
  if (config.turbulence) turbulence_ = std::make_unique<TurbulentField>(*config.turbulence, config.mean);
}

CaseWind::~CaseWind() = default;

AirVelocity CaseWind::mean(double s, double z) const { return steady_.mean(s, z); }

AirVelocity CaseWind::velocity(double t, double s, double z) const {
  AirVelocity a = steady_.mean(s, z);
  if (gust_) {
    const Gust::Value g = gust_->at(t, s);
    const double f = meanSpeedAt(shape_, z);
    if (g.direction == 0.0) {
      a.x -= g.speed * f * cos_;
      a.y -= g.speed * f * sin_;
    } else {
      const double speed = meanSpeedAt(config_.mean, z) + g.speed * f, b = beta_ + g.direction;
      a.x = -speed * std::cos(b);
      a.y = -speed * std::sin(b);
    }
  }
  if (turbulence_) {
    double w[3];
    turbulence_->at(t, s, z, w);
    // e_u = −(cos β, sin β), e_v = (sin β, −cos β).
    a.x += -w[0] * cos_ + w[1] * sin_;
    a.y += -w[0] * sin_ - w[1] * cos_;
    a.z += w[2];
  }
  return a;
}

std::vector<std::pair<std::string, std::string>> CaseWind::describe() const {
  std::vector<std::pair<std::string, std::string>> d = steady_.describe();
  std::string model = "steady";
  if (gust_) {
    model += " + gust";
    gust_->describe(d);
  }
  if (turbulence_) {
    model += " + turbulence";
    const TurbulenceConfig& t = turbulence_->config();
    char b[512];
    std::snprintf(b, sizeof b,
                  "%s spectra, I_u = %.6g, sigma_v/sigma_u = %.6g, sigma_w/sigma_u = %.6g, Davenport C across/along/vertical = %.6g/%.6g/%.6g; "
                  "%zu points from %.9g m every %.9g m at %zu level(s); %zu samples every %.9g s (period %.9g s); Shinozuka-Deodatis, "
                  "generated in %.3g s",
                  t.spectrum == TurbulenceSpectrum::kKaimal ? "Kaimal (IEC 61400-1)" : "von Karman", t.intensity, t.sigma_ratio_v, t.sigma_ratio_w,
                  t.coherence_decay, t.coherence_decay_along, t.coherence_decay_vertical, turbulence_->pointCount(), t.start, t.spacing,
                  turbulence_->levelCount(), turbulence_->sampleCount(), turbulence_->timeStep(), t.duration, turbulence_->generationSeconds());
    d.emplace_back("wind_turbulence", b);
    d.emplace_back("wind_turbulence_seed", std::to_string(t.seed) + " (random phases from a 64-bit Mersenne twister)");
  }
  d.front().second = model;
  return d;
}

std::unique_ptr<WindField> makeWindField(const WindConfig& config) {
  WindConfig c = config;
  schema::validate(c, "wind");
  if (!c.gust && !c.turbulence) return std::make_unique<SteadyWind>(c.mean);
  return std::make_unique<CaseWind>(c);
}

}  // namespace hstsim::wind
