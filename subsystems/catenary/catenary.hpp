#pragma once
// The catenary as a co-simulation component: owns the state and the integrator of a
// CatenaryFe model (the model holds no state; a copy of q, v, a is a checkpoint).
//
// Initialised from the static (dead-load) equilibrium, so that with no contact loads and
// no wind or pole motion nothing moves. Inputs: setContactLoads (pantographs) and
// setPoleBaseMotion (viaduct); both are held over the macro step.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "hstsim/core/cosim.hpp"
#include "hstsim/core/field_output.hpp"
#include "subsystems/catenary/catenary_fe.hpp"

namespace hstsim::catenary {

class Catenary final : public Component, public FieldSource {
 public:
  // `wind`: the case's wind field (outlives the component) or nullptr (CatenaryFe).
  Catenary(std::string name, const CatenaryConfig& config, const wind::WindField* wind = nullptr);
  // A tension section of a sectioned line: also records `contact_force`, the vertical force the
  // pantographs press on this section's contact wire (sum over the contact loads, N), so the
  // force each wire of an overlap carries is in the output.
  void recordContactForce(bool on) { record_contact_force_ = on; }

  CatenaryFe& model() { return model_; }
  const CatenaryFe& model() const { return model_; }
  void setContactLoads(std::span<const WireLoad> loads) { model_.setContactLoads(loads); }
  void setPoleBaseMotion(std::size_t pole, const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
    model_.setPoleBaseMotion(pole, u, v);
  }

  void initialize(double t0) override;
  void beginSegment(double t) override;
  void advance(double t, double h) override;
  int advanceInterval() const override { return advance_interval_; }
  // Series (under name()/): steady_arm_uplift (contact wire at each steady arm, from the
  // static equilibrium, m), midspan_uplift (contact wire at each midspan, m),
  // dropper_force (every dropper, N), dropper_slack_count (-).
  void declareOutputs(OutputRecorder& out) override;
  void recordOutputs(OutputRecorder& out) override;
  void saveState(StateArchive& archive) const override;
  void loadState(const StateArchive& archive) override;
  IntegratorStatistics statistics() const override { return integrator_->statistics(); }
  // Snapshots (ParaView): the contact wire and the messenger as polylines through their nodes,
  // the droppers as lines between them (a dropper hung from a stitch wire is drawn from the
  // messenger node above it: the stitch wire itself is not drawn).
  std::vector<FieldMesh> fieldMeshes() const override;
  void fieldDisplacement(std::size_t mesh, std::span<double> out) const override;

  Eigen::Map<const Vector> displacement() const { return integrator_->displacement(); }
  Eigen::Map<const Vector> velocity() const { return integrator_->velocity(); }
  Eigen::Map<const Vector> acceleration() const { return integrator_->acceleration(); }
  double time() const { return integrator_->time(); }
  const Vector& staticState() const { return q_static_; }
  // Contact-wire uplift at chainage x from the static equilibrium (m, up positive).
  double contactWireUplift(double x) const;

 private:
  CatenaryFe model_;
  Vector q_static_;
  std::unique_ptr<StructuralIntegrator> integrator_;
  std::vector<std::size_t> arm_supports_;
  int advance_interval_ = 1;
  int series_arm_ = -1, series_mid_ = -1, series_dropper_ = -1, series_slack_ = -1, series_contact_ = -1;
  bool record_contact_force_ = false;
  std::vector<double> row_;
};

}  // namespace hstsim::catenary
