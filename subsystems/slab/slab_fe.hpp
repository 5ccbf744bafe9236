#pragma once
// One CRTS II track slab as a Mindlin–Reissner plate (MITC4 bending + plane-stress membrane)
// on a CA-mortar Winkler layer, with the fastener points where the rails act on it
// (subsystems/slab/README.md explains the choices).
//
// SlabFe is the immutable FE model (SecondOrderSystem) plus its inputs (fastener loads, base
// motion), Slab the co-simulation component with state and integrator.
//
// Axes: x along the line (chainage), y lateral (towards the left rail), z up; θx roll about
// +x, θy rotation about +y (so θy = −∂w/∂x in the thin limit). Node n has the five DOFs
// 5n + (u, v, w, θx, θy); nodes are numbered along x first: n = i + (nx + 1)·j, at
// x = start + i·length/nx, y = −width/2 + j·width/ny.
#include <array>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "hstsim/core/cosim.hpp"
#include "hstsim/core/modal.hpp"
#include "hstsim/core/structural_integrator.hpp"
#include "subsystems/slab/plate_element.hpp"
#include "subsystems/slab/slab_config.hpp"

namespace hstsim::slab {

enum Dof : int { kU = 0, kV = 1, kW = 2, kThetaX = 3, kThetaY = 4 };
inline constexpr int kDofsPerNode = 5;

// A fastener seat on the slab's top surface: j = rail·count + k (rail 0 = left = +y).
struct FastenerPoint {
  int rail = 0;
  int index = 0;            // k along the slab
  double x = 0, y = 0;      // chainage and lateral position, m
  std::size_t element = 0;  // element that holds it
  double r = 0, s = 0;      // local coordinates in that element
};

// One sampling point of a rail seat: the seat's load and motion are the weighted sums over
// its points (weights sum to 1; a single point of weight 1 for a point seat).
struct SeatPoint {
  std::size_t element = 0;
  double r = 0, s = 0, weight = 1;
};

// Force of a fastener on the slab, at the top surface: vertical (+z), lateral (+y), the
// moment about +x (roll) and longitudinal (+x). The rail's FastenerForce on the rail, negated,
// is this.
struct FastenerLoad {
  double vertical = 0, lateral = 0, moment = 0;  // N, N, N·m
  double longitudinal = 0;                       // N
};

// Slab motion at a fastener seat (top surface): vertical, lateral (v − t/2·θx), roll θx,
// pitch θy, longitudinal (u + t/2·θy), and their rates. This is what
// RailModal::setSupportBaseMotion takes.
struct SlabPointMotion {
  double vertical = 0, lateral = 0, roll = 0, pitch = 0;
  double vertical_velocity = 0, lateral_velocity = 0, roll_velocity = 0, pitch_velocity = 0;
  double longitudinal = 0, longitudinal_velocity = 0;
};

// Motion of the base under one mortar node (rigid ground: all zero).
struct MortarBaseMotion {
  double longitudinal = 0, lateral = 0, vertical = 0;                            // m
  double longitudinal_velocity = 0, lateral_velocity = 0, vertical_velocity = 0;  // m/s
};

class SlabFe final : public SecondOrderSystem {
 public:
  // Validates the configuration first (InputError naming the key).
  explicit SlabFe(const SlabConfig& config);

  const SparseMatrix& mass() const override { return M_; }
  const SparseMatrix& damping() const override { return C_; }
  const SparseMatrix& stiffness() const override { return K_; }
  // Fastener loads and the base motion's mortar forces, both held constant between setter
  // calls. No allocation.
  void appliedLoad(double t, VectorCRef q, VectorCRef v, Vector& f) const override;

  const SlabConfig& config() const { return config_; }
  Index dofCount() const { return M_.rows(); }
  std::size_t nodeCount() const { return node_xy_.size(); }
  std::size_t elementCount() const { return elements_.size(); }
  Index dof(std::size_t node, int d) const { return static_cast<Index>(node) * kDofsPerNode + d; }
  Eigen::Vector2d nodePosition(std::size_t node) const { return node_xy_.at(node); }  // chainage, y
  const std::array<std::size_t, 4>& elementNodes(std::size_t e) const { return elements_.at(e); }
  Quad elementQuad(std::size_t e) const;
  // Element holding (x chainage, y) and the local coordinates there; throws std::out_of_range
  // outside the slab.
  std::size_t locate(double x, double y, double& r, double& s) const;

  // Fasteners.
  std::size_t fastenerCount() const { return fasteners_.size(); }
  const FastenerPoint& fastenerPoint(std::size_t j) const { return fasteners_.at(j); }
  // The seat's sampling points (a 4 × 4 midpoint grid over seat_length × seat_width).
  std::span<const SeatPoint> seatPoints(std::size_t j) const;
  // Adds the consistent nodal loads of a fastener force, spread uniformly over the seat, to
  // `f` (size dofCount()). No allocation.
  void addFastenerForce(std::size_t j, const FastenerLoad& load, Vector& f) const;
  // Slab motion averaged over the seat (the work-conjugate of a uniformly spread force).
  SlabPointMotion fastenerMotion(std::size_t j, VectorCRef q, VectorCRef v) const;

  // Inputs. Fastener loads: one per fastener (fastenerCount()), copied into fixed storage.
  void setFastenerLoads(std::span<const FastenerLoad> loads);
  void setFastenerLoad(std::size_t j, const FastenerLoad& load) { loads_.at(j) = load; }
  // Base motion under every mortar node (nodeCount() entries), e.g. the bridge deck's motion
  // at the nodes' positions. Held until the next call.
  void setBaseMotion(std::span<const MortarBaseMotion> base);
  const std::vector<MortarBaseMotion>& baseMotion() const { return base_; }

  // Consistent nodal forces the mortar exerts on the base under each node (+x, +y, +z; a
  // slab pressed down pushes the base down: negative z), written into `out` (3·nodeCount():
  // node n → out[3n..3n+2]). No allocation.
  void mortarForces(VectorCRef q, VectorCRef v, std::span<double> out) const;
  Eigen::Vector3d mortarTotalForce(VectorCRef q, VectorCRef v) const;
  // (mortarForces, mortarTotalForce and setBaseMotion use scratch storage of the model: call
  // them from one thread at a time, as the scheduler does.)

  // Slab matrices without the mortar (free slab), for studies and tests.
  const SparseMatrix& slabStiffness() const { return Ks_; }
  // ∫ N_a N_b dA over the nodes (nodeCount × nodeCount): times a stiffness per unit area it is
  // the mortar layer's consistent matrix (for models that couple the slab to a moving base).
  const SparseMatrix& nodalAreaMatrix() const { return area_; }
  double mass_total() const { return config_.density * config_.length * config_.width * config_.thickness; }
  Modes modes(int count) const { return lowestModes(K_, M_, count); }

 private:
  void assemble();
  void updateBaseLoad();

  SlabConfig config_;
  PlateMaterial material_;
  std::vector<Eigen::Vector2d> node_xy_;
  std::vector<std::array<std::size_t, 4>> elements_;
  std::vector<FastenerPoint> fasteners_;
  std::vector<SeatPoint> seat_points_;  // seat_per_fastener_ per fastener, fastener by fastener
  std::size_t seat_per_fastener_ = 1;
  SparseMatrix Ks_, M_, C_, K_;
  SparseMatrix area_;  // ∫ N Nᵀ dA over the nodes (nodeCount²)
  std::vector<FastenerLoad> loads_;
  std::vector<MortarBaseMotion> base_;
  Vector base_load_;            // mortar forces on the slab from the base motion (dofCount)
  mutable Vector rel_, rel_v_;  // scratch (nodeCount) for mortarForces
  mutable Vector tmp_, tmp_v_;
  mutable std::vector<double> reaction_scratch_;  // mortarTotalForce (3·nodeCount)
};

class Slab final : public Component {
 public:
  Slab(std::string name, const SlabConfig& config);

  SlabFe& model() { return model_; }
  const SlabFe& model() const { return model_; }
  void setFastenerLoads(std::span<const FastenerLoad> loads) { model_.setFastenerLoads(loads); }
  void setBaseMotion(std::span<const MortarBaseMotion> base) { model_.setBaseMotion(base); }
  SlabPointMotion fastenerMotion(std::size_t j) const { return model_.fastenerMotion(j, displacement(), velocity()); }
  void mortarForces(std::span<double> out) const { model_.mortarForces(displacement(), velocity(), out); }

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
  SlabFe model_;
  std::unique_ptr<StructuralIntegrator> integrator_;
  int series_w_ = -1, series_v_ = -1, series_mortar_ = -1;
  std::vector<double> row_;
};

}  // namespace hstsim::slab
