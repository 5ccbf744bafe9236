#pragma once
// Viaduct of simply supported (or continuous) girders as 3D Euler–Bernoulli frame elements on
// bearings and piers, crossed by moving point loads.
//
// ViaductModel is the immutable FE model (matrices, geometry, load distribution); Viaduct is
// the co-simulation component that owns the state and the integrator (Drake's model/context
// split: a copy of the state is a checkpoint).
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "hstsim/core/cosim.hpp"
#include "hstsim/core/frame_element.hpp"
#include "hstsim/core/modal.hpp"
#include "hstsim/core/structural_integrator.hpp"
#include "subsystems/bridge/viaduct_config.hpp"

namespace hstsim::bridge {

// A load moving along the deck: x(t) = x_ref + speed·(t - t_ref). Forces in global axes
// (x along the line, y lateral, z up); applied at lateral offset `y` from the girder axis and
// `load_height` above the centroid.
struct DeckLoad {
  double x_ref = 0;
  double t_ref = 0;
  double speed = 0;
  double y = 0;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();

  double positionAt(double t) const { return x_ref + speed * (t - t_ref); }
};

struct DeckMotion {
  Eigen::Vector3d displacement = Eigen::Vector3d::Zero();  // of the girder axis, m
  double roll = 0;                                          // rotation about x, rad
};

class ViaductModel final : public SecondOrderSystem {
 public:
  explicit ViaductModel(const ViaductConfig& config);

  const SparseMatrix& mass() const override { return M_; }
  const SparseMatrix& damping() const override { return C_; }
  const SparseMatrix& stiffness() const override { return K_; }
  void appliedLoad(double t, VectorCRef q, VectorCRef v, Vector& f) const override;

  // Input: the loads on the deck; copied into storage reserved by reserveLoads (no allocation
  // while running). Loads off the deck are ignored.
  void reserveLoads(std::size_t n) { loads_.reserve(n); }
  void setLoads(std::span<const DeckLoad> loads);

  const ViaductConfig& config() const { return config_; }
  Index dofCount() const { return M_.rows(); }
  std::size_t spanCount() const { return span_start_.size(); }
  double deckStart() const { return span_start_.front(); }
  double deckEnd() const { return span_end_.back(); }
  double spanStart(std::size_t i) const { return span_start_[i]; }
  double spanEnd(std::size_t i) const { return span_end_[i]; }
  // Global DOF of node-local dof d (0..5: ux uy uz rx ry rz) at the midspan of span i (-1 if constrained).
  Index midspanDof(std::size_t span, int d) const;
  // Motion of the girder axis at chainage x from a state vector.
  DeckMotion deckMotion(double x, VectorCRef q) const;

  // Bearings: one entry per girder end (a pair of bearings), in chainage order.
  std::size_t bearingCount() const { return bearings_.size(); }
  double bearingChainage(std::size_t b) const { return bearings_[b].x; }
  // Vertical force the bearing pair carries (compression positive; dynamic part: self weight
  // equilibrium is not part of the model).
  double bearingVerticalForce(std::size_t b, VectorCRef q, VectorCRef v) const;

  Modes modes(int count) const;
  // "vertical", "lateral", "torsion", "longitudinal", "rotation": the DOF kind with the
  // largest share of the mode's kinetic energy (φᵢ (Mφ)ᵢ summed per kind).
  std::string dominantMotion(VectorCRef shape) const;

 private:
  struct DeckElement {
    std::vector<Index> dofs;  // 12 global DOFs (-1 constrained)
    double x0, length;
  };
  struct Bearing {
    double x;
    Index girder_uz, support_uz;  // global DOFs (-1 = ground / constrained)
    double kz, cz;                // of the pair
  };
  std::size_t elementAt(double x) const;
  void assemble();

  ViaductConfig config_;
  std::vector<double> span_start_, span_end_;
  std::vector<DeckElement> deck_;
  std::vector<std::size_t> span_first_element_;
  std::vector<Bearing> bearings_;
  std::vector<std::vector<Index>> midspan_dofs_;
  SparseMatrix M_, C_, K_;
  std::vector<DeckLoad> loads_;
  std::vector<int> dof_kind_;  // node-local DOF index 0..5 of every global DOF
};

class Viaduct final : public Component {
 public:
  Viaduct(std::string name, const ViaductConfig& config);

  ViaductModel& model() { return model_; }
  const ViaductModel& model() const { return model_; }
  void setLoads(std::span<const DeckLoad> loads) { model_.setLoads(loads); }

  void initialize(double t0) override;
  void beginSegment(double t) override;
  void advance(double t, double h) override;
  void declareOutputs(OutputRecorder& out) override;
  void recordOutputs(OutputRecorder& out) override;
  void saveState(StateArchive& archive) const override;
  void loadState(const StateArchive& archive) override;
  IntegratorStatistics statistics() const override { return integrator_->statistics(); }

  Eigen::Map<const Vector> displacement() const { return integrator_->displacement(); }
  Eigen::Map<const Vector> velocity() const { return integrator_->velocity(); }
  Eigen::Map<const Vector> acceleration() const { return integrator_->acceleration(); }
  double time() const { return integrator_->time(); }

 private:
  ViaductModel model_;
  std::unique_ptr<StructuralIntegrator> integrator_;
  int series_uz_ = -1, series_az_ = -1, series_uy_ = -1, series_bearing_ = -1;
  std::vector<double> row_;
};

}  // namespace hstsim::bridge
