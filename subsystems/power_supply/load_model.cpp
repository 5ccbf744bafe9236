#include "subsystems/power_supply/load_model.hpp"

#include <algorithm>
#include <cmath>

namespace hstsim::power_supply {

LimitCurve::LimitCurve(const LimitCurveConfig& c) : u_(c.voltage), f_(c.fraction) {
  rising_ = f_.back() >= f_.front();
  full_voltage_ = rising_ ? u_.back() : u_.front();
  if (rising_) {
    for (std::size_t i = 0; i < f_.size(); ++i)
      if (f_[i] >= 1.0) {
        full_voltage_ = u_[i];
        break;
      }
  } else {
    for (std::size_t i = f_.size(); i-- > 0;)
      if (f_[i] >= 1.0) {
        full_voltage_ = u_[i];
        break;
      }
  }
}

double LimitCurve::operator()(double u) const {
  if (u <= u_.front()) return f_.front();
  if (u >= u_.back()) return f_.back();
  const auto it = std::upper_bound(u_.begin(), u_.end(), u);
  const std::size_t i = static_cast<std::size_t>(it - u_.begin()) - 1;
  const double s = (u - u_[i]) / (u_[i + 1] - u_[i]);
  return f_[i] + s * (f_[i + 1] - f_[i]);
}

double LimitCurve::hysteretic(double previous, double u, double hysteresis) const {
  const double on = (*this)(u);
  const double recover = (*this)(rising_ ? u - hysteresis : u + hysteresis);
  return std::clamp(previous, recover, on);
}

LoadModelEvaluator::LoadModelEvaluator(const LoadConfig& c, double nominal_voltage)
    : config_(c), nominal_(nominal_voltage), traction_(c.traction_limit), regeneration_(c.regeneration_limit) {
  tan_phi_ = std::sqrt(std::max(0.0, 1.0 - c.power_factor * c.power_factor)) / c.power_factor;
  if (c.leading) tan_phi_ = -tan_phi_;
}

double LoadModelEvaluator::fraction(const PantographLoad& load, Complex u) const {
  if (!config_.limitation || load.power == 0.0) return 1.0;
  const double a = std::abs(u);
  return load.power > 0 ? traction_.hysteretic(load.traction_fraction, a, config_.hysteresis)
                        : regeneration_.hysteretic(load.regeneration_fraction, a, config_.hysteresis);
}

Complex LoadModelEvaluator::current(const PantographLoad& load, Complex u) const {
  if (!load.collecting || load.power == 0.0) return {};
  // S = P + j|P| tan φ: lagging (inductive) by default, in motoring and regeneration alike.
  const Complex s(load.power, std::abs(load.power) * tan_phi_);
  const double mag_s = std::abs(s);
  if (config_.model == LoadModel::kConstantCurrent) {
    // A fixed phasor against the substations' reference angle: linear.
    return fraction(load, u) * std::conj(s) / nominal_;
  }
  // Constant power: i = conj(S/U); the voltage floored at 1 V so a collapsing iterate stays finite.
  const double a = std::max(std::abs(u), 1.0);
  const Complex uu = std::abs(u) >= 1.0 ? u : Complex(1.0, 0.0);
  Complex i = std::conj(s / uu);
  if (config_.limitation) {
    if (load.power > 0) {
      // Motoring: I_max(U) = f(U)·I_full, I_full = |S|/U_full the current the demand needs where
      // the limitation begins (19 kV); above U_full the demand |S|/U is below I_full.
      const double i_max = fraction(load, u) * mag_s / traction_.fullVoltage();
      const double mag = mag_s / a;
      if (mag > i_max) i *= i_max / mag;
    } else {
      // Regeneration: the demand's current scaled by f(U) (1 up to 27.5 kV, 0 at 29 kV); at lower
      // voltages the returned current is the demand's |S|/U, unlimited.
      i *= fraction(load, u);
    }
  }
  return i;
}

void LoadModelEvaluator::commit(PantographLoad& load, Complex u) const {
  if (!config_.limitation || load.power == 0.0 || !load.collecting) return;
  if (load.power > 0) load.traction_fraction = traction_.hysteretic(load.traction_fraction, std::abs(u), config_.hysteresis);
  else load.regeneration_fraction = regeneration_.hysteretic(load.regeneration_fraction, std::abs(u), config_.hysteresis);
}

}  // namespace hstsim::power_supply
