#pragma once
// Viaduct of simply supported (or continuous) girders as 3D Euler–Bernoulli frame elements on
// bearings and piers, crossed by moving point loads.
//
// ViaductModel is the immutable FE model (matrices, geometry, load distribution); Viaduct is
// the co-simulation component that owns the state and the integrator (Drake's model/context
// split: a copy of the state is a checkpoint).
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hstsim/core/cosim.hpp"
#include "hstsim/core/field_output.hpp"
#include "hstsim/core/frame_element.hpp"
#include "hstsim/core/modal.hpp"
#include "hstsim/core/structural_integrator.hpp"
#include "subsystems/bridge/deck_motion.hpp"
#include "subsystems/bridge/viaduct_config.hpp"
#include "subsystems/ground_motion/ground_motion.hpp"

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

// Linear weights of the motion of a point rigidly attached to the girder's cross-section at
// (chainage x, lateral y, height h above the centroid): u_d = Σ_k w_d[k]·q(dofs[k]) for d = x,
// y, z (constrained DOFs have dofs[k] = -1). u_x = u_x(axis) (the h·r_y eccentricity is
// neglected), u_y = u_y − h·r_x, u_z = u_z + y·r_x: the frame element's shape functions.
struct DeckPointWeights {
  std::array<Index, 12> dofs{};
  std::array<double, 12> wx{}, wy{}, wz{};
};

// Spans [first, first + count) of the configured viaduct (count 0: all of them). The track's
// sliding window models only the spans under its slabs plus a boundary (spanWindow below): the
// window's end supports keep their piers (with only the window's girder ends on them), an end
// of the whole viaduct is an abutment as before. Chainages stay those of the whole viaduct.
struct SpanRange {
  std::size_t first = 0;
  std::size_t count = 0;
  bool operator==(const SpanRange&) const = default;
};

// The span window of a track window [x0, x0 + length] on the viaduct: the span holding x0 and
// the following spans needed to cover the track window wherever it starts in a span, plus
// `boundary` spans at each end, clamped to the viaduct. The count is the same for every x0
// (the largest needed anywhere on the viaduct), so the window's DOF count does not change
// along a uniform viaduct and it moves by one span when x0 passes into the next span.
// Throws InputError for a continuous girder (it cannot be cut at the supports) unless the
// window is the whole viaduct.
SpanRange spanWindow(const ViaductConfig& config, double x0, double length, int boundary);

// A load on the deck that depends on the deck's own motion: the wind's quasi-steady strip
// loads (coupling/aero_deck implements it; the bridge does not see the wind field). It is
// evaluated at every residual call of the viaduct's integrator, so the relative velocity —
// the aerodynamic damping — enters the implicit steps exactly (Newton iterates on it with the
// structural matrix; its derivative is small next to the effective stiffness). Must not
// allocate; called from the viaduct's thread only.
class ViaductModel;
class DeckStateLoad {
 public:
  virtual ~DeckStateLoad() = default;
  // Binds the load to the girder elements of `model` (their DOFs and shape functions), before the
  // model uses it: the track's sliding window rebuilds its viaduct model on every span shift and
  // binds the same load to the new one (allocation allowed here, not in addLoad).
  virtual void attach(const ViaductModel& model) = 0;
  // Adds the load at (t, q, v) to f (global DOFs of the viaduct).
  virtual void addLoad(double t, VectorCRef q, VectorCRef v, Vector& f) const = 0;
  // Adds the time-independent part of the load on the deck at rest in the displaced state q
  // (the mean wind): the static equilibrium the run starts from.
  virtual void addStaticLoad(double t, VectorCRef q, Vector& f) const = 0;
};

class ViaductModel final : public SecondOrderSystem {
 public:
  explicit ViaductModel(const ViaductConfig& config, SpanRange spans = {});

  const SparseMatrix& mass() const override { return M_; }
  const SparseMatrix& damping() const override { return C_; }
  const SparseMatrix& stiffness() const override { return K_; }
  void appliedLoad(double t, VectorCRef q, VectorCRef v, Vector& f) const override;
  // The moving deck loads and the ground motion read the time only: ARKODE may deduce each
  // stage's derivative from its stage equation (one [K C] product per stage saved).
  // A state-dependent deck load (the wind) makes it false.
  bool loadIndependentOfState() const override { return state_load_ == nullptr; }

  // The deck's state-dependent load (nullptr: none). The object must outlive the model.
  void setStateLoad(const DeckStateLoad* load) { state_load_ = load; }
  const DeckStateLoad* stateLoad() const { return state_load_; }

  // The girder elements (in chainage order over the modelled spans): start chainage, length,
  // and their 12 global DOFs (-1 constrained), for loads distributed over the deck.
  std::size_t deckElementCount() const { return deck_.size(); }
  double deckElementStart(std::size_t e) const { return deck_[e].x0; }
  double deckElementLength(std::size_t e) const { return deck_[e].length; }
  std::span<const Index> deckElementDofs(std::size_t e) const { return deck_[e].dofs; }

  // Input: the loads on the deck; copied into storage reserved by reserveLoads (no allocation
  // while running). Loads off the deck are ignored.
  void reserveLoads(std::size_t n) { loads_.reserve(n); }
  void setLoads(std::span<const DeckLoad> loads);

  const ViaductConfig& config() const { return config_; }
  Index dofCount() const { return M_.rows(); }
  std::size_t spanCount() const { return span_start_.size(); }
  // The modelled spans within the configured viaduct (first, count).
  SpanRange spanRange() const { return range_; }
  // Identity of DOF i independent of the span window (girder node k of span s, node k of the
  // pier at support j, and the node-local DOF), so that the state of the spans and piers two
  // windows share can be mapped from one model to the other.
  std::int64_t dofKey(Index i) const { return dof_key_[static_cast<std::size_t>(i)]; }
  double deckStart() const { return span_start_.front(); }
  double deckEnd() const { return span_end_.back(); }
  double spanStart(std::size_t i) const { return span_start_[i]; }
  double spanEnd(std::size_t i) const { return span_end_[i]; }
  // Global DOF of node-local dof d (0..5: ux uy uz rx ry rz) at the midspan of span i (-1 if constrained).
  Index midspanDof(std::size_t span, int d) const;
  // Motion of the girder axis at chainage x interpolated from the state vector alone
  // (constrained DOFs taken as 0): absolute without an earthquake; with one, use the
  // three-argument form (this one gives the relative motion in the relative formulation and
  // ignores the motion of rigidly pinned girder ends in the absolute one).
  DeckMotion deckMotion(double x, VectorCRef q) const;
  // Absolute motion of the girder axis at time t (both formulations; ground motion included).
  DeckMotion deckMotion(double x, VectorCRef q, double t) const;
  // Its time derivative of order `derivative` (0, 1, 2) from the state's derivative of that
  // order (q, v or a): the ground's displacement, velocity or acceleration enters likewise.
  DeckMotion deckMotion(double x, VectorCRef y, double t, int derivative) const;
  // Interpolation weights of a point on the cross-section (for models resting on the deck).
  DeckPointWeights deckPointWeights(double x, double y, double h) const;
  // True when some deck DOF is prescribed (rigid bearings pin the girder ends).
  bool deckHasConstrainedDofs() const;

  // Earthquake input (before the run; throws InputError for a relative formulation with wave
  // passage). Without it the ground is at rest.
  void setGroundMotion(GroundExcitation excitation);
  bool hasGroundMotion() const { return excitation_.lateral.has_value() || excitation_.vertical.has_value(); }
  const GroundExcitation& groundExcitation() const { return excitation_; }
  // Ground motion at the base of support j (0 = first abutment .. spanCount() = last), in
  // direction d (1 lateral, 2 vertical): the value the model prescribes on that support's
  // ground DOF (wave passage delay included).
  double supportChainage(std::size_t j) const { return j < span_start_.size() ? span_start_[j] : span_end_.back(); }
  ground_motion::GroundState supportGroundMotion(std::size_t j, int d, double t) const;
  // Ground DOFs (fixed DOFs with a prescribed motion) and the coupling blocks.
  Index groundDofCount() const { return static_cast<Index>(ground_.size()); }
  const SparseMatrix& stiffnessFreeGround() const { return K_fg_; }
  // Initial state: quasi-static with the ground at time t (absolute: q = −K_ff⁻¹ K_fg u_g,
  // v likewise; relative: zero).
  void initialState(double t, Vector& q, Vector& v) const;
  // The static equilibrium under the static part of the state load (the mean wind), iterated
  // from q (the initial state) in place; nothing without a state load.
  void staticEquilibrium(double t, Vector& q) const;

  // Bearings: one entry per girder end (a pair of bearings), in chainage order.
  std::size_t bearingCount() const { return bearings_.size(); }
  double bearingChainage(std::size_t b) const { return bearings_[b].x; }
  // Vertical force the bearing pair carries (compression positive; dynamic part: self weight
  // equilibrium is not part of the model).
  double bearingVerticalForce(std::size_t b, VectorCRef q, VectorCRef v) const;
  // The same with the ground motion at time t (absolute formulation: the ground side of an
  // abutment bearing moves), and the lateral force (N, girder pushed towards +y positive).
  double bearingVerticalForce(std::size_t b, VectorCRef q, VectorCRef v, double t) const;
  double bearingLateralForce(std::size_t b, VectorCRef q, VectorCRef v, double t) const;
  // Longitudinal: the force the bearing pair passes from its girder end to the support (N, + the
  // support pushed forward, along +x: the load a braking train puts on the pier), k_x (u_girder −
  // u_support). Fixed bearings only: sliding ones are frictionless in this model (0), and rigid
  // bearings have no element to report (0). The ground has no longitudinal motion here.
  double bearingLongitudinalForce(std::size_t b, VectorCRef q) const;
  bool bearingFixed(std::size_t b) const { return bearings_[b].fixed; }
  // The support the pair rests on, 0 (the window's first abutment or pier) .. spanCount().
  std::size_t bearingSupport(std::size_t b) const { return bearings_[b].support; }

  Modes modes(int count) const;
  // "vertical", "lateral", "torsion", "longitudinal", "rotation": the DOF kind with the
  // largest share of the mode's kinetic energy (φᵢ (Mφ)ᵢ summed per kind).
  std::string dominantMotion(VectorCRef shape) const;

 private:
  struct DeckElement {
    std::vector<Index> dofs;    // 12 global DOFs (-1 constrained)
    std::vector<Index> ground;  // 12 ground-DOF indices of the constrained ones (-1 none)
    double x0, length;
  };
  struct Bearing {
    double x;
    Index girder_uz, support_uz;  // global DOFs (-1 = ground / constrained)
    Index ground_uz;              // ground DOF of the support side (-1 none)
    double kz, cz;                // of the pair
    Index girder_uy, support_uy, ground_uy;
    double ky, cy;
    Index girder_ux = -1, support_ux = -1;  // -1: fixed (ground or rigid bearing)
    double kx = 0;                          // of the pair; 0 for a sliding bearing
    bool fixed = false;
    std::size_t support = 0;
  };
  struct GroundDof {
    int kind;  // 1 lateral, 2 vertical
    double x;  // chainage
  };
  std::size_t elementAt(double x) const;
  void assemble();
  ground_motion::GroundState groundState(int kind, double t, double x) const;
  double groundDisplacement(Index g, double t) const;
  // One side of a spring between a free DOF (or none) and a ground DOF (or none).
  double sideValue(Index free, Index ground, VectorCRef x, double t, bool velocity) const;
  // Force of one bearing spring–damper, k (u_support − u_girder) + c (v_support − v_girder), the
  // support side being a pier DOF, the moving ground or fixed; 0 for a rigid bearing.
  double bearingSpringForce(Index girder, Index support, Index ground, double k, double c, VectorCRef q, VectorCRef v,
                            double t) const;

  ViaductConfig config_;
  SpanRange range_;
  std::vector<std::int64_t> dof_key_;
  std::vector<double> span_start_, span_end_;
  std::vector<DeckElement> deck_;
  std::vector<std::size_t> span_first_element_;
  std::vector<Bearing> bearings_;
  std::vector<std::vector<Index>> midspan_dofs_;
  SparseMatrix M_, C_, K_;
  SparseMatrix M_fg_, C_fg_, K_fg_;  // free × ground coupling blocks
  std::vector<GroundDof> ground_;
  std::vector<std::array<Index, 3>> support_ground_;  // per support: ground DOF of uy (1), uz (2)
  Vector influence_y_, influence_z_;                  // M_ff r + M_fg 1 per direction
  GroundExcitation excitation_;
  mutable Vector ug_, vg_, ag_;                       // scratch: ground state (no allocation per call)
  std::vector<DeckLoad> loads_;
  const DeckStateLoad* state_load_ = nullptr;
  std::vector<int> dof_kind_;  // node-local DOF index 0..5 of every global DOF
};

class Viaduct final : public Component, public FieldSource, public DeckMotionSource {
 public:
  Viaduct(std::string name, const ViaductConfig& config);

  ViaductModel& model() { return model_; }
  const ViaductModel& model() const { return model_; }
  void setLoads(std::span<const DeckLoad> loads) { model_.setLoads(loads); }
  void setGroundMotion(GroundExcitation excitation) { model_.setGroundMotion(std::move(excitation)); }
  // The deck's state-dependent load (the wind, coupling/aero_deck), before initialize(): the run
  // then starts from the static equilibrium under its static part.
  void setStateLoad(const DeckStateLoad* load) { model_.setStateLoad(load); }

  void initialize(double t0) override;
  void beginSegment(double t) override;
  void advance(double t, double h) override;
  void declareOutputs(OutputRecorder& out) override;
  void recordOutputs(OutputRecorder& out) override;
  void saveState(StateArchive& archive) const override;
  void loadState(const StateArchive& archive) override;
  IntegratorStatistics statistics() const override { return integrator_->statistics(); }
  // Snapshots (ParaView): each span's girder axis as a polyline through its element nodes, in
  // absolute motion (the ground's included during an earthquake).
  std::vector<FieldMesh> fieldMeshes() const override;
  void fieldDisplacement(std::size_t mesh, std::span<double> out) const override;

  Eigen::Map<const Vector> displacement() const { return integrator_->displacement(); }
  Eigen::Map<const Vector> velocity() const { return integrator_->velocity(); }
  Eigen::Map<const Vector> acceleration() const { return integrator_->acceleration(); }
  double time() const { return integrator_->time(); }

  // DeckMotionSource: the modelled deck is the whole configured one.
  const ViaductConfig& deckConfig() const override { return model_.config(); }
  double deckTime() const override { return time(); }
  DeckMotion deckMotionAt(double x, int derivative) const override;
  const GroundExcitation* deckGroundExcitation() const override { return model_.hasGroundMotion() ? &model_.groundExcitation() : nullptr; }

 private:
  ViaductModel model_;
  std::unique_ptr<StructuralIntegrator> integrator_;
  int series_uz_ = -1, series_az_ = -1, series_uy_ = -1, series_bearing_ = -1;
  int series_ground_d_ = -1, series_ground_a_ = -1, series_bearing_y_ = -1;
  int series_ay_ = -1, series_roll_ = -1;  // with a deck wind load
  std::vector<double> row_;
};

}  // namespace hstsim::bridge
