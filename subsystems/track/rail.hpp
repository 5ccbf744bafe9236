#pragma once
// The rails of a track window as a co-simulation component: owns the modal state and its
// StructuralIntegrator (the model/state split of bridge::Viaduct).
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "hstsim/core/cosim.hpp"
#include "subsystems/track/rail_modal.hpp"
#include "subsystems/track/rail_stepper.hpp"

namespace hstsim::track {

class Rail final : public Component {
 public:
  Rail(std::string name, const RailConfig& config);

  RailModal& model() { return model_; }
  const RailModal& model() const { return model_; }

  // Inputs (set by couplings at the exchange; the wheel loads are evaluated at x(t) inside
  // the step).
  void reserveLoads(std::size_t n) { model_.reserveLoads(n); }
  void setLoads(std::span<const RailLoad> loads) { model_.setLoads(loads); }
  void setSupportBaseMotion(int rail, std::span<const SupportBaseMotion> all) { model_.setSupportBaseMotion(rail, all); }

  // Outputs of the current state.
  RailPointMotion railMotion(int rail, double x) const { return model_.railMotion(rail, x, displacement(), velocity()); }
  void railMotionBoth(double x, RailPointMotion out[2]) const { model_.railMotionBoth(x, displacement(), velocity(), out); }
  // Both rails at many chainages (RailModal::railMotionAt): what the wheel couplings use.
  void railMotionAt(std::span<const double> x, std::span<RailPointMotion> out, bool vertical_only = false) const {
    model_.railMotionAt(x, displacement(), velocity(), out, vertical_only);
  }
  FastenerForce fastenerForce(int rail, std::size_t support) const {
    return model_.fastenerForce(rail, support, displacement(), velocity());
  }
  void fastenerForces(int rail, std::span<FastenerForce> out) const { model_.fastenerForces(rail, displacement(), velocity(), out); }

  // Restarts from an arbitrary modal state at t (e.g. projected from the previous window of
  // a sliding window), with the consistent acceleration of the current inputs.
  void resetState(double t, const Vector& q, const Vector& v);
  // Sliding window: shifts the window by whole support spacings at time t (a segment
  // boundary, where the integrator restarts anyway) and restarts from the projected state.
  void shiftWindow(double t, int supports);

  void initialize(double t0) override;
  void beginSegment(double t) override;
  void advance(double t, double h) override;
  // Series (name/...): rail_vertical_displacement, rail_lateral_displacement, rail_roll at the
  // output points (columns left_x_<x>, right_x_<x>), fastener_vertical_force_max (the
  // largest fastener compression on each rail, N) and support_vertical_displacement_min (the
  // most depressed rail point over the supports of each rail, m), window_start (m);
  // rail_longitudinal_displacement at the output points, fastener_longitudinal_force_max (the
  // largest |F_x| of a fastener on each rail, N) and fastener_longitudinal_force_sum (Σ F_x over
  // the supports of each rail, on the seats, N).
  void declareOutputs(OutputRecorder& out) override;
  void recordOutputs(OutputRecorder& out) override;
  // name/time, name/q, name/v, name/a.
  void saveState(StateArchive& archive) const override;
  void loadState(const StateArchive& archive) override;
  IntegratorStatistics statistics() const override { return stepper_ ? stepper_->statistics() : integrator_->statistics(); }

  Eigen::Map<const Vector> displacement() const { return stepper_ ? stepper_->displacement() : integrator_->displacement(); }
  Eigen::Map<const Vector> velocity() const { return stepper_ ? stepper_->velocity() : integrator_->velocity(); }
  Eigen::Map<const Vector> acceleration() const { return stepper_ ? stepper_->acceleration() : integrator_->acceleration(); }
  double time() const { return stepper_ ? stepper_->time() : integrator_->time(); }
  // The mode-group stepper (stepping: mode_groups), else nullptr.
  const RailModalStepper* stepper() const { return stepper_.get(); }

 private:
  RailModal model_;
  // One of the two: the SUNDIALS integrator (stepping: implicit) or the mode-group stepper.
  std::unique_ptr<StructuralIntegrator> integrator_;
  std::unique_ptr<RailModalStepper> stepper_;
  std::vector<double> points_;
  int series_w_ = -1, series_v_ = -1, series_phi_ = -1, series_fmax_ = -1, series_wmin_ = -1, series_start_ = -1;
  int series_u_ = -1, series_fx_max_ = -1, series_fx_sum_ = -1;
  std::vector<double> row_;
  std::vector<FastenerForce> forces_;  // scratch of the outputs: all supports of one rail
  Vector support_w_;                   // scratch of the outputs: a rail's vertical displacement at every support
};

}  // namespace hstsim::track
