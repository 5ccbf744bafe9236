#pragma once
// The pantograph as a co-simulation component: owns the state (q, v, a), its
// StructuralIntegrator (settings from the config's `integrator` section) and the inputs a
// coupling sets before each advance (contact forces, base motion), which are held over the step.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "hstsim/core/cosim.hpp"
#include "hstsim/core/structural_integrator.hpp"
#include "subsystems/pantograph/pantograph_model.hpp"

namespace hstsim::pantograph {

class Pantograph final : public Component {
 public:
  // Component name = config.name.
  explicit Pantograph(const PantographConfig& config);

  PantographModel& model() { return model_; }
  const PantographModel& model() const { return model_; }

  // Inputs (held over the coming step; no allocation).
  void setContactForces(std::span<const double> forces) { model_.setContactForces(forces); }
  void setContactLateral(std::span<const double> y) { model_.setContactLateral(y); }
  void setAirSpeed(std::span<const double> v) { model_.setAirSpeed(v); }
  void setBaseMotion(double z, double zdot) { model_.setBaseMotion(z, zdot); }
  void setBaseLateral(double y) { model_.setBaseLateral(y); }

  // Initial state used by initialize(); default zero (the reference position at rest). E.g.
  // model().staticEquilibrium(...).q to start pressed against the wire. Sizes must match.
  void setInitialState(const Vector& q, const Vector& v);

  void initialize(double t0) override;
  void beginSegment(double t) override;
  void advance(double t, double h) override;
  // Series under name()/: head_displacement (m), head_pitch (rad, four_mass only),
  // strip_displacement (m, per strip), contact_force (N, per strip, as given, compression
  // positive), contact_lateral (m, the wire's lateral position on each strip, as set),
  // frame_displacement (m, the stages below the head), position (m, head chainage); on a car
  // also base_motion (m: vertical, lateral) and base_force (N, on the pantograph, up).
  void declareOutputs(OutputRecorder& out) override;
  void recordOutputs(OutputRecorder& out) override;
  // name()/time, q, v, a, contact_force, base_motion ([z, ż]).
  void saveState(StateArchive& archive) const override;
  void loadState(const StateArchive& archive) override;
  IntegratorStatistics statistics() const override { return integrator_->statistics(); }

  double time() const { return integrator_->time(); }
  Eigen::Map<const Vector> displacement() const { return integrator_->displacement(); }
  Eigen::Map<const Vector> velocity() const { return integrator_->velocity(); }
  Eigen::Map<const Vector> acceleration() const { return integrator_->acceleration(); }
  double headDisplacement() const { return displacement()(model_.headDof()); }
  double stripDisplacement(std::size_t i) const { return model_.stripDisplacement(i, displacement()); }
  double stripVelocity(std::size_t i) const { return model_.stripVelocity(i, velocity()); }
  double position() const { return model_.position(time()); }

 private:
  PantographModel model_;
  std::unique_ptr<StructuralIntegrator> integrator_;
  Vector q0_, v0_;
  int series_head_ = -1, series_pitch_ = -1, series_strip_ = -1, series_force_ = -1, series_lateral_ = -1,
      series_frame_ = -1, series_position_ = -1, series_base_ = -1, series_base_force_ = -1;
  std::vector<double> row_;
};

}  // namespace hstsim::pantograph
