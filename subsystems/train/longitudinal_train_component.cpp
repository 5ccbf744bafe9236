#include "subsystems/train/longitudinal_train_component.hpp"

#include <cmath>

#include "hstsim/core/error.hpp"

namespace hstsim::train {

LongitudinalTrain::LongitudinalTrain(std::string name, const LongitudinalTrainConfig& config)
    : Component(std::move(name)), model_(config), state_(model_.initialState()), snap_(model_.makeSnapshot()) {}

double LongitudinalTrain::pantographPower(std::size_t k) const {
  auto& s = const_cast<LongitudinalTrainState&>(state_);  // stage scratch only
  model_.evaluate(s, snap_);
  return model_.pantographPower(state_, snap_, k);
}

void LongitudinalTrain::initialize(double t0) {
  state_ = model_.initialState();
  state_.time = t0;
  if (!state_.y.empty()) energy0_ = model_.mechanicalEnergy(state_);
}

void LongitudinalTrain::advance(double t, double h) {
  const double dt = model_.config().time_step;
  const long steps = std::lround(h / dt);
  if (steps < 1 || std::abs(static_cast<double>(steps) * dt - h) > 1e-9 * h)
    throw SolverError(name(), t, -1, "the macro step is not a multiple of the train's time_step");
  for (long k = 0; k < steps; ++k) model_.step(state_, dt);
  state_.time = t + h;  // the scheduler's exact instant (no drift from summed sub-steps)
}

void LongitudinalTrain::declareOutputs(OutputRecorder& out) {
  std::vector<std::string> cars, ends;
  for (std::size_t i = 0; i < model_.carCount(); ++i) cars.push_back("car_" + std::to_string(i + 1));
  for (std::size_t e = 0; e < model_.endCount(); ++e) ends.push_back("end_" + std::to_string(e + 1) + "_" + std::to_string(e + 2));
  const std::string p = name() + "/";
  series_x_ = out.declare({p + "car_position", "m", "Chainage of each car's centre", cars});
  series_v_ = out.declare({p + "car_speed", "m/s", "Speed of each car", cars});
  series_a_ = out.declare({p + "car_acceleration", "m/s^2", "Longitudinal acceleration of each car", cars});
  if (model_.endCount() > 0) {
    series_force_ = out.declare({p + "end_force", "N", "Force at each car end, coupler + inter-car dampers (+ compression, - tension)", ends});
    series_deflection_ = out.declare({p + "end_deflection", "m", "Relative displacement at each car end (+ extension)", ends});
  }
  row_.assign(std::max<std::size_t>(model_.carCount(), 1), 0.0);
  if (!model_.hasTraction()) return;
  std::vector<std::string> axles, pantos;
  for (std::size_t a = 0, k = 0; a < model_.axleCount(); ++a, ++k) {
    if (a > 0 && model_.axleCar(a) != model_.axleCar(a - 1)) k = 0;
    axles.push_back("car_" + std::to_string(model_.axleCar(a) + 1) + "_axle_" + std::to_string(k + 1));
  }
  for (std::size_t k = 0; k < model_.pantographCount(); ++k) pantos.push_back("pantograph_" + std::to_string(k + 1));
  const std::string t = p + "traction/";
  s_torque_ = out.declare({t + "motor_torque", "N*m", "Air-gap torque of each motor", axles});
  s_command_ = out.declare({t + "torque_command", "N*m", "Torque command of each motor before the anti-slip factor", axles});
  s_slip_factor_ = out.declare({t + "slip_factor", "-", "Anti-slip torque factor of each axle", axles});
  s_slip_ = out.declare({t + "slip_speed", "m/s", "Slip speed of each motored axle (wheel 1: gear side), w r - v", axles});
  s_creep_ = out.declare({t + "creep_force", "N", "Creep force of each motored axle (both wheels)", axles});
  s_motor_speed_ = out.declare({t + "motor_speed", "rad/s", "Rotor speed of each motor", axles});
  s_reaction_ = out.declare({t + "reaction_torque", "N*m", "Stator reaction torque on the bogie frame at each motor mount", axles});
  if (model_.config().traction->drive.motor_model == traction::MotorModel::kInductionFoc) {
    s_id_ = out.declare({t + "current_d", "A", "Stator current, d axis (rotor-flux frame)", axles});
    s_iq_ = out.declare({t + "current_q", "A", "Stator current, q axis", axles});
    s_flux_ = out.declare({t + "rotor_flux", "Wb", "Rotor flux magnitude", axles});
  }
  s_train_ = out.declare({t + "train", "", "Whole train: tractive effort (N), wheel power (W), pantograph power (W), pneumatic brake force (N), electric brake command (N), notch (-), traction and regeneration limit factors (-)",
                          {"tractive_effort", "wheel_power", "pantograph_power", "pneumatic_force", "electric_brake_command", "notch", "traction_factor", "regeneration_factor"}});
  s_energy_ = out.declare({t + "energy", "J", "Energy integrals and the balance residual ((airgap work) - (stored energy change + resistance + grade + losses + brakes + car ends))",
                           {"airgap_work", "wheel_work", "resistance_work", "grade_work", "gear_loss", "coupling_loss", "axle_loss", "slip_loss", "pneumatic_work", "car_end_work", "pantograph_energy", "mechanical_energy", "balance_residual"}});
  s_panto_power_ = out.declare({t + "pantograph_power", "W", "Power drawn at each pantograph (+ motoring, - regeneration)", pantos});
  s_panto_voltage_ = out.declare({t + "pantograph_voltage", "V", "Supply voltage (RMS) at each pantograph as last set", pantos});
  row_.assign(std::max<std::size_t>({model_.carCount(), model_.axleCount(), std::size_t{16}, model_.pantographCount()}), 0.0);
}

void LongitudinalTrain::recordOutputs(OutputRecorder& out) {
  out.record(series_x_, state_.x);
  out.record(series_v_, state_.v);
  out.record(series_a_, state_.a);
  if (model_.endCount() == 0) return;
  const std::size_t m = model_.endCount();
  for (std::size_t e = 0; e < m; ++e) row_[e] = model_.endForce(state_, e);
  out.record(series_force_, std::span<const double>(row_.data(), m));
  for (std::size_t e = 0; e < m; ++e) row_[e] = model_.endDeflection(state_, e);
  out.record(series_deflection_, std::span<const double>(row_.data(), m));
  recordTraction(out);
}

void LongitudinalTrain::recordTraction(OutputRecorder& out) {
  if (!model_.hasTraction()) return;
  model_.evaluate(state_, snap_);
  const std::size_t na = model_.axleCount();
  auto series = [&](int id, auto&& value) {
    for (std::size_t a = 0; a < na; ++a) row_[a] = value(a);
    out.record(id, std::span<const double>(row_.data(), na));
  };
  auto y = [&](std::size_t a, std::size_t j) { return state_.y[model_.driveOffset(a) + j]; };
  series(s_torque_, [&](std::size_t a) { return snap_.axles[a].motor_torque; });
  series(s_command_, [&](std::size_t a) { return snap_.torque_command[a]; });
  series(s_slip_factor_, [&](std::size_t a) { return y(a, traction::kSlipFactor); });
  series(s_slip_, [&](std::size_t a) { return snap_.axles[a].slip_speed[0]; });
  series(s_creep_, [&](std::size_t a) { return snap_.axles[a].force; });
  series(s_motor_speed_, [&](std::size_t a) { return y(a, traction::kMotorSpeed); });
  series(s_reaction_, [&](std::size_t a) { return snap_.axles[a].reaction_torque; });
  if (s_id_ >= 0) {
    series(s_id_, [&](std::size_t a) { return y(a, traction::kCurrentD); });
    series(s_iq_, [&](std::size_t a) { return y(a, traction::kCurrentQ); });
    series(s_flux_, [&](std::size_t a) { return std::hypot(y(a, traction::kFluxD), y(a, traction::kFluxQ)); });
  }
  const double tr[8] = {snap_.tractive_effort, snap_.wheel_power, snap_.pantograph_power, snap_.pneumatic_force,
                        snap_.electric_command, snap_.notch, snap_.traction_factor, snap_.regeneration_factor};
  out.record(s_train_, std::span<const double>(tr, 8));
  const std::size_t g = model_.globalOffset();
  using M = LongitudinalTrainModel;
  const M::Global keys[11] = {M::kWorkAirgap, M::kWorkWheel, M::kWorkResistance, M::kWorkGrade, M::kLossGear, M::kLossCoupling,
                              M::kLossAxle, M::kLossSlip, M::kWorkPneumatic, M::kWorkEnds, M::kEnergyPantograph};
  for (std::size_t j = 0; j < 11; ++j) row_[j] = state_.y[g + keys[j]];
  row_[11] = model_.mechanicalEnergy(state_);
  row_[12] = model_.energyResidual(state_, energy0_);
  out.record(s_energy_, std::span<const double>(row_.data(), 13));
  const std::size_t np = model_.pantographCount();
  for (std::size_t k = 0; k < np; ++k) row_[k] = model_.pantographPower(state_, snap_, k);
  out.record(s_panto_power_, std::span<const double>(row_.data(), np));
  out.record(s_panto_voltage_, std::span<const double>(state_.supply_voltage.data(), np));
}

void LongitudinalTrain::saveState(StateArchive& archive) const {
  const std::string p = name() + "/";
  archive.putReal(p + "time", state_.time);
  archive.putInt(p + "steps", state_.steps);
  archive.putReals(p + "x", state_.x);
  archive.putReals(p + "v", state_.v);
  archive.putReals(p + "a", state_.a);
  archive.putReals(p + "a_prev", state_.a_prev);
  archive.putReals(p + "stroke", state_.stroke);
  archive.putReals(p + "stroke_rate", state_.stroke_rate);
  archive.putReals(p + "stroke_rate_prev", state_.stroke_rate_prev);
  if (!state_.y.empty()) {
    archive.putReals(p + "ode", state_.y);
    archive.putReal(p + "energy0", energy0_);
  }
  if (model_.hasTraction()) {
    archive.putReals(p + "supply_voltage", state_.supply_voltage);
    archive.putReals(p + "supply_memory", state_.supply_memory);
    archive.putReals(p + "collecting", state_.collecting);
  }
}

void LongitudinalTrain::loadState(const StateArchive& archive) {
  const std::string p = name() + "/";
  const auto n = static_cast<std::int64_t>(model_.carCount()), m = static_cast<std::int64_t>(model_.endCount());
  auto take = [&](const char* key, std::vector<double>& v, std::int64_t size) {
    const auto& r = archive.reals(p + key, size);
    v.assign(r.begin(), r.end());
  };
  state_ = model_.initialState();  // scratch sized
  state_.time = archive.real(p + "time");
  state_.steps = archive.ints(p + "steps", 1)[0];
  take("x", state_.x, n);
  take("v", state_.v, n);
  take("a", state_.a, n);
  take("a_prev", state_.a_prev, n);
  take("stroke", state_.stroke, m);
  take("stroke_rate", state_.stroke_rate, m);
  take("stroke_rate_prev", state_.stroke_rate_prev, m);
  if (!state_.y.empty()) {
    take("ode", state_.y, static_cast<std::int64_t>(state_.y.size()));
    energy0_ = archive.real(p + "energy0");
  }
  if (model_.hasTraction()) {
    const auto k = static_cast<std::int64_t>(model_.pantographCount());
    take("supply_voltage", state_.supply_voltage, k);
    take("supply_memory", state_.supply_memory, k);
    take("collecting", state_.collecting, k);
  }
}

IntegratorStatistics LongitudinalTrain::statistics() const {
  IntegratorStatistics s;
  s.steps = state_.steps;
  s.nonlinear_iterations = state_.sweeps;
  return s;
}

}  // namespace hstsim::train
