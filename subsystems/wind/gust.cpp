#include "subsystems/wind/gust.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hstsim::wind {
namespace {
constexpr double kPi = std::numbers::pi;
std::string num(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", x);
  return b;
}
}  // namespace

double iecEogShape(double xi) {
  if (!(xi >= 0.0 && xi <= 1.0)) return 0.0;
  return -0.37 * std::sin(3.0 * kPi * xi) * (1.0 - std::cos(2.0 * kPi * xi)) / 0.74;
}

double oneMinusCosineShape(double xi) {
  if (!(xi >= 0.0 && xi <= 1.0)) return 0.0;
  return 0.5 * (1.0 - std::cos(2.0 * kPi * xi));
}

Gust::Gust(const GustConfig& c, const MeanWindConfig& mean) : config_(c), mean_speed_(mean.speed) {
  switch (c.shape) {
    case GustShape::kChineseHat: {
      const ChineseHatConfig& h = c.chinese_hat;
      amplitude_ = c.amplitude > 0 ? c.amplitude : h.peak_factor * h.intensity * mean_speed_;
      a_t_ = h.time_decay * 2.0 * kPi * h.characteristic_frequency;
      a_s_ = mean_speed_ > 0 ? h.space_decay * 2.0 * kPi * h.characteristic_frequency / mean_speed_ : 0.0;
      break;
    }
    case GustShape::kTable:
      amplitude_ = c.table_speed.empty() ? 0.0 : *std::max_element(c.table_speed.begin(), c.table_speed.end());
      for (double d : c.table_direction) table_direction_rad_.push_back(d * kPi / 180.0);
      break;
    case GustShape::kOneMinusCosine:
    case GustShape::kIecEog:
      amplitude_ = c.amplitude;
      length_ = c.length > 0 ? c.length : mean_speed_ * c.duration;  // s = ū τ
      break;
  }
}

Gust::Value Gust::at(double t, double s) const {
  const GustConfig& c = config_;
  const double ds = s - c.centre, tau = t - c.peak_time;
  switch (c.shape) {
    case GustShape::kChineseHat: {
      const double at = c.stationary ? 0.0 : a_t_ * tau, as = a_s_ * ds;
      return {amplitude_ * std::exp(-std::sqrt(at * at + as * as)), 0.0};
    }
    case GustShape::kOneMinusCosine:
    case GustShape::kIecEog: {
      const double xi = c.stationary ? ds / length_ + 0.5 : tau / c.duration + 0.5;
      return {amplitude_ * (c.shape == GustShape::kIecEog ? iecEogShape(xi) : oneMinusCosineShape(xi)), 0.0};
    }
    case GustShape::kTable: {
      const std::vector<double>& x = c.table_position;
      if (!(ds >= x.front() && ds <= x.back())) return {};
      const auto i = std::min(static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), ds) - x.begin()), x.size() - 1) - 1;
      const double r = (ds - x[i]) / (x[i + 1] - x[i]);
      Value v;
      v.speed = (1 - r) * c.table_speed[i] + r * c.table_speed[i + 1];
      if (!table_direction_rad_.empty()) v.direction = (1 - r) * table_direction_rad_[i] + r * table_direction_rad_[i + 1];
      return v;
    }
  }
  return {};
}

void Gust::describe(std::vector<std::pair<std::string, std::string>>& out) const {
  const GustConfig& c = config_;
  const char* names[] = {"chinese_hat", "table", "one_minus_cosine", "iec_eog"};
  out.emplace_back("wind_gust_shape", names[static_cast<int>(c.shape)]);
  out.emplace_back("wind_gust_centre", num(c.centre));
  out.emplace_back("wind_gust_stationary", c.stationary ? "true" : "false");
  if (!c.stationary) out.emplace_back("wind_gust_peak_time", num(c.peak_time));
  out.emplace_back("wind_gust_peak_increment", num(amplitude_));
  if (c.shape == GustShape::kChineseHat) {
    const ChineseHatConfig& h = c.chinese_hat;
    const ChineseHatConfig d;
    const bool defaults = h.peak_factor == d.peak_factor && h.intensity == d.intensity &&
                          h.characteristic_frequency == d.characteristic_frequency && h.time_decay == d.time_decay &&
                          h.space_decay == d.space_decay;
    out.emplace_back("wind_gust_chinese_hat",
                     "A = " + num(h.peak_factor) + ", I_u = " + num(h.intensity) + ", f_c = " + num(h.characteristic_frequency) +
                         " Hz, C_t = " + num(h.time_decay) + ", C_s = " + num(h.space_decay) +
                         (defaults ? " (the defaults: chosen - not EN 14067-6 Annex values)" : " (from the case)"));
  }
  if (c.shape == GustShape::kOneMinusCosine || c.shape == GustShape::kIecEog) {
    if (c.stationary) out.emplace_back("wind_gust_length", num(length_));
    else out.emplace_back("wind_gust_duration", num(c.duration));
  }
  if (c.shape == GustShape::kTable)
    out.emplace_back("wind_gust_table", std::to_string(c.table_position.size()) + " points over [" + num(c.table_position.front()) + ", " +
                                            num(c.table_position.back()) + "] m from the centre" +
                                            (c.table_direction.empty() ? "" : ", with a direction turn"));
}

double gustExtent(const WindConfig& w) {
  if (!w.gust) return 0.0;
  const GustConfig& g = *w.gust;
  if (!g.stationary && g.shape != GustShape::kChineseHat) return 0.0;
  switch (g.shape) {
    case GustShape::kChineseHat: {
      const ChineseHatConfig& h = g.chinese_hat;
      return w.mean.speed > 0 ? 2.0 * std::log(100.0) * w.mean.speed / (2.0 * kPi * h.characteristic_frequency * h.space_decay) : 0.0;
    }
    case GustShape::kTable:
      return g.table_position.size() >= 2 ? g.table_position.back() - g.table_position.front() : 0.0;
    case GustShape::kOneMinusCosine:
    case GustShape::kIecEog:
      return g.length > 0 ? g.length : w.mean.speed * g.duration;
  }
  return 0.0;
}

}  // namespace hstsim::wind
