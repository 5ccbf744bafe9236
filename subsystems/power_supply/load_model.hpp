#pragma once
// The train as an electrical load at its pantograph (traction_power.md §10): constant power or
// constant current, the current limitation under low voltage (motoring) and high voltage
// (regeneration) as piecewise-linear curves of the admitted fraction f(U), with a hysteresis
// (play operator): motoring I ≤ I_max(U) = f(U)·|S|/U_full (U_full = 19 kV by default, so the
// demand's current is admitted down to there), regeneration I = f(U)·|S|/U.
#include "subsystems/power_supply/line_impedance.hpp"
#include "subsystems/power_supply/power_supply_config.hpp"

namespace hstsim::power_supply {

class LimitCurve {
 public:
  explicit LimitCurve(const LimitCurveConfig& c);
  // Fraction at |U| (linear in between, held beyond the table).
  double operator()(double u) const;
  bool rising() const { return rising_; }
  // Where the full current ends: the lowest voltage with fraction 1 of a rising curve (traction),
  // the highest of a falling one (regeneration).
  double fullVoltage() const { return full_voltage_; }
  // The play operator: the fraction follows the curve when the voltage moves towards more
  // limitation and holds until the curve shifted by `hysteresis` (towards recovery) catches up:
  // f = clamp(previous, c(U ∓ h), c(U)).
  double hysteretic(double previous, double u, double hysteresis) const;

 private:
  std::vector<double> u_, f_;
  bool rising_ = true;
  double full_voltage_ = 0;
};

// One pantograph's load and its limiter state.
struct PantographLoad {
  double power = 0.0;      // W, + motoring, − regeneration (demand)
  bool collecting = false;
  double traction_fraction = 1.0;      // committed limiter states
  double regeneration_fraction = 1.0;
};

class LoadModelEvaluator {
 public:
  explicit LoadModelEvaluator(const LoadConfig& c, double nominal_voltage);
  // The current drawn (from the contact wire into the rail) at port voltage u, with the limiter
  // evaluated from the load's committed state.
  Complex current(const PantographLoad& load, Complex u) const;
  // The limiter states after a converged solve at u.
  void commit(PantographLoad& load, Complex u) const;
  // The fraction of the full current admitted at u (1 without limitation).
  double fraction(const PantographLoad& load, Complex u) const;
  const LoadConfig& config() const { return config_; }

 private:
  LoadConfig config_;
  double nominal_;
  LimitCurve traction_, regeneration_;
  double tan_phi_;
};

}  // namespace hstsim::power_supply
