#pragma once
// The longitudinal train as a co-simulation component: it owns the state of
// LongitudinalTrainModel and steps it at the model's own time step inside each macro step.
// Outputs (one row per output instant): car positions, speeds and accelerations, and the
// force and deflection at every car end. The checkpoint holds the whole state, so a restarted
// run continues bitwise.
#include <string>

#include "hstsim/core/cosim.hpp"
#include "subsystems/train/longitudinal_train.hpp"
#include "subsystems/train/pantograph_load.hpp"

namespace hstsim::train {

class LongitudinalTrain final : public Component, public PantographLoad {
 public:
  LongitudinalTrain(std::string name, const LongitudinalTrainConfig& config);

  void initialize(double t0) override;
  void beginSegment(double) override {}  // fixed-step explicit/implicit: nothing to restart
  // Advances by whole model steps; h must be a multiple of the model's time_step (checked by
  // the case), the step count is rounded so restarts land on the same instants.
  void advance(double t, double h) override;
  void declareOutputs(OutputRecorder& out) override;
  void recordOutputs(OutputRecorder& out) override;
  void saveState(StateArchive& archive) const override;
  void loadState(const StateArchive& archive) override;
  IntegratorStatistics statistics() const override;

  // Electrical interface (traction; the power-supply coupling calls these once per exchange).
  const Component& loadComponent() const override { return *this; }
  std::size_t pantographCount() const override { return model_.pantographCount(); }
  double pantographChainage(std::size_t k) const override { return model_.pantographChainage(state_, k); }  // m, now
  double pantographPower(std::size_t k) const override;  // W drawn (+ motoring, − regeneration)
  void setSupplyVoltage(std::size_t k, double volts) override { model_.setSupplyVoltage(state_, k, volts); }  // V RMS, held
  void setCollecting(std::size_t k, bool on) override { model_.setCollecting(state_, k, on); }

  const LongitudinalTrainModel& model() const { return model_; }
  const LongitudinalTrainState& state() const { return state_; }

 private:
  LongitudinalTrainModel model_;
  LongitudinalTrainState state_;
  int series_x_ = -1, series_v_ = -1, series_a_ = -1, series_force_ = -1, series_deflection_ = -1;
  std::vector<double> row_;
  // traction
  void recordTraction(OutputRecorder& out);
  mutable TractionSnapshot snap_;
  double energy0_ = 0.0;  // mechanical energy at t0 (for the balance residual)
  int s_torque_ = -1, s_command_ = -1, s_slip_ = -1, s_creep_ = -1, s_motor_speed_ = -1, s_reaction_ = -1, s_slip_factor_ = -1;
  int s_id_ = -1, s_iq_ = -1, s_flux_ = -1;
  int s_train_ = -1, s_energy_ = -1, s_panto_power_ = -1, s_panto_voltage_ = -1;
};

}  // namespace hstsim::train
