#pragma once
// The substructure of a ballastless track window as ONE implicit system: the row of FE slabs
// (subsystems/slab), their CA mortar, and what it rests on — the viaduct's girder FE
// (subsystems/bridge) or an embankment (a concrete base plate per slab on a subgrade
// spring–damper layer, both SlabFe plates). The rails (RailModal) are a separate component
// joined at the fastener seats (coupling/track); README.md says why.
//
// DOF layout: [slab 0 | slab 1 | … | foundation], each slab slabDofs() DOFs (SlabFe's node
// layout), the foundation either the viaduct's DOFs or one base plate per slab.
//
// Mortar between slab and foundation: under slab node a, the base moves by b_a = Σ_m T_am β_m
// (β the foundation's DOFs, T its interpolation: the girder's frame shape functions at the
// node's chainage with the cross-section rigid, u_z + y·r_x, u_y − h·r_x; or the base plate's
// bilinear shape functions). With A = ∫NNᵀ of the slab and k the layer's stiffness per area,
// the layer's energy ½k(s − Tβ)ᵀA(s − Tβ) gives the blocks k·A (slab, already in SlabFe),
// −k·A·T, −k·TᵀA and k·TᵀAT; the same with the damping per area.
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hstsim/core/cosim.hpp"
#include "hstsim/core/structural_integrator.hpp"
#include "subsystems/bridge/viaduct.hpp"
#include "subsystems/slab/slab_fe.hpp"
#include "subsystems/track/track_config.hpp"

namespace hstsim::track {

class TrackStructureModel final : public SecondOrderSystem {
 public:
  // `viaduct` is required for foundation viaduct and ignored for embankment; `spans` the
  // modelled spans of it (default: all). Throws InputError (key under track.) when the slabs
  // do not lie on the modelled spans.
  TrackStructureModel(const TrackConfig& config, const bridge::ViaductConfig* viaduct, bridge::SpanRange spans = {});

  const SparseMatrix& mass() const override { return M_; }
  const SparseMatrix& damping() const override { return C_; }
  const SparseMatrix& stiffness() const override { return K_; }
  // Fastener loads on the slabs (held between exchanges) and the viaduct's ground-motion
  // loads (absolute formulation). No allocation.
  void appliedLoad(double t, VectorCRef q, VectorCRef v, Vector& f) const override;
  // The held fastener loads and the viaduct's moving and ground-motion loads read t only; a
  // state load on the girders (the deck wind) reads the state.
  bool loadIndependentOfState() const override { return !viaduct_ || viaduct_->loadIndependentOfState(); }

  // The girders' state-dependent load (bridge::DeckStateLoad, the deck wind of coupling/aero_deck),
  // already attached to viaduct(); evaluated in appliedLoad through the viaduct model. nullptr: none.
  void setDeckStateLoad(const bridge::DeckStateLoad* load);
  // The static equilibrium under the static part of that load (the mean wind on the girders at
  // rest), iterated in place from q (the initial state, the ground's quasi-static part kept):
  // q = q₀ + K⁻¹ f_s(q). Nothing without a state load.
  void staticEquilibrium(double t, Vector& q) const;
  // Adds the static part of the state load at the structure's state q to f (both of dofCount()).
  void addStaticDeckLoad(double t, VectorCRef q, Vector& f) const;

  // Earthquake at the viaduct's supports (absolute formulation only: the track is then in
  // absolute coordinates too and the wheels feel its absolute motion).
  void setGroundMotion(bridge::GroundExcitation excitation);
  // Quasi-static state with the ground at time t (zero without an earthquake).
  void initialState(double t, Vector& q, Vector& v) const;

  const TrackConfig& config() const { return config_; }
  Index dofCount() const { return M_.rows(); }
  int slabCount() const { return static_cast<int>(slabs_.size()); }
  const slab::SlabFe& slab(int j) const { return *slabs_.at(j); }
  Index slabDofs() const { return slab_dofs_; }
  Index slabOffset(int j) const { return j * slab_dofs_; }
  Index foundationOffset() const { return foundation_offset_; }
  const bridge::ViaductModel* viaduct() const { return viaduct_.get(); }

  // Fasteners: rail support s of rail r (RailModal numbering) ↔ slab s / count, seat
  // r·count + s % count.
  std::size_t supportCount() const { return slabs_.size() * static_cast<std::size_t>(config_.slab.fasteners.count); }
  void setFastenerLoad(int rail, std::size_t support, const slab::FastenerLoad& load);
  // The slabs' nodal loads of the fastener forces set above, assembled once (they are held
  // between exchanges; appliedLoad adds the assembled vector). Call after setting them.
  void assembleFastenerLoads();
  const Vector& fastenerLoad() const { return fastener_load_; }  // as assembled, on the slab DOFs (the head)
  slab::SlabPointMotion seatMotion(int rail, std::size_t support, VectorCRef q, VectorCRef v) const;

  // Mortar: vertical compression stress k·Δw + c·Δẇ at slab node a of slab j (Pa, compression
  // positive), Δ = base − slab. Largest over all nodes; and the total vertical force the
  // mortar layers transmit to the foundation (N, downward positive).
  double maxMortarPressure(VectorCRef q, VectorCRef v) const;
  double mortarVerticalForce(VectorCRef q, VectorCRef v) const;
  // Foundation reactions: sum of the bearings' vertical forces (viaduct; compression
  // positive) or of the subgrade under the base plates (downward positive), N.
  double foundationVerticalReaction(VectorCRef q, VectorCRef v, double t) const;
  // Longitudinal: the force the slabs push their mortar (and so the deck or the base plates)
  // with, +x, N; and the base plates' push on the subgrade (embankment; 0 on the deck — the
  // girders' fixed bearings take it there). For outputs and tests.
  double mortarLongitudinalForce(VectorCRef q, VectorCRef v) const;
  double subgradeLongitudinalReaction(VectorCRef q, VectorCRef v) const;
  // What the foundation passes on along the line, +x, N: the girders' bearings to their piers
  // and abutments (viaduct: Σ ViaductModel::bearingLongitudinalForce, the fixed bearings; the
  // sliding ones are frictionless) plus the subgrade under the base plates (embankment).
  double foundationLongitudinalReaction(VectorCRef q, VectorCRef v) const;

  // Sliding window: the state of slab j resting on the foundation without deformation of the
  // mortar (its mid-plane nodes follow the deck or base plate under them; rotations zero) —
  // how a slab enters the window (track_bridge.md §5: entering elements at rest on what
  // carries them).
  void restingSlabState(int j, VectorCRef foundation_q, VectorCRef foundation_v, Eigen::Ref<Vector> q, Eigen::Ref<Vector> v) const;

 private:
  void assemble();
  void mortarGap(int j, VectorCRef q, VectorCRef v) const;
  SparseMatrix interpolation(int j, int direction) const;  // T of slab j: nodes × foundation DOFs

  TrackConfig config_;
  std::vector<std::unique_ptr<slab::SlabFe>> slabs_;
  std::unique_ptr<bridge::ViaductModel> viaduct_;
  // Base plates (embankment), one per slab that rests on the embankment; base_of_[j] is slab
  // j's base plate (−1: on the deck). Foundation DOFs: the base plates first, the viaduct last.
  std::vector<std::unique_ptr<slab::SlabFe>> bases_;
  std::vector<int> base_of_;
  Index baseOffset(int k) const { return foundation_offset_ + k * base_dofs_; }
  Index slab_dofs_ = 0, base_dofs_ = 0, foundation_offset_ = 0, foundation_dofs_ = 0;
  SparseMatrix M_, C_, K_;
  std::vector<SparseMatrix> t_z_;  // vertical interpolation per slab (nodes × foundation DOFs)
  std::vector<SparseMatrix> t_x_;  // longitudinal interpolation per slab
  mutable Vector slab_f_, found_f_, rel_, rel_v_;  // scratch
  Vector fastener_load_;                            // assembled by assembleFastenerLoads
  Vector zero_slab_;                                // a slab's zero state (SlabFe's load needs one)
};

// On a viaduct also the deck that the catenary's masts stand on (bridge::DeckMotionSource): the
// girders' part of the state, read like bridge::Viaduct's deck. Over the configured viaduct but
// outside the span window (unmodelled spans) the deck is taken at rest in its static position
// moving rigidly with the ground (the earthquake's translation at that chainage, no rotation) —
// the state an entering span starts from under uniform excitation, so a mast's base enters the
// window continuously in displacement and velocity (README "The deck as a mast foundation").
class TrackStructure final : public Component, public bridge::DeckMotionSource {
 public:
  TrackStructure(std::string name, const TrackConfig& config, const bridge::ViaductConfig* viaduct);

  TrackStructureModel& model() { return *model_; }
  const TrackStructureModel& model() const { return *model_; }
  void setGroundMotion(bridge::GroundExcitation e);
  // The girders' state load (the deck wind), before initialize(): attached to the viaduct model
  // now and to every span window's model after a shift. Must outlive this object.
  void setDeckStateLoad(bridge::DeckStateLoad* load);

  // Sliding window (nested: slabs enter and leave whole, and on a viaduct with
  // window.span_window the spans under them, bridge::spanWindow): moves the slab row by
  // `slabs` slabs at time t (a segment boundary), the span window by whole spans when the
  // slabs need it. Slabs still in the window keep their state, entering ones rest on the
  // foundation, the base plates of an embankment move with their slabs; girder and pier DOFs
  // the old and new span windows share keep theirs (mapped by ViaductModel::dofKey), those of
  // an entering span and pier start at rest (under an earthquake quasi-statically with the
  // ground at t, as the whole structure does at t0). The model is rebuilt (one new
  // factorisation).
  void shiftWindow(double t, int slabs);
  double windowStart() const { return model_->config().start; }
  // The modelled spans (all of the viaduct without a span window; {0, 0} on an embankment).
  bridge::SpanRange spanRange() const { return spans_; }

  void initialize(double t0) override;
  // Restarts from (q, v) at t with the consistent acceleration of the current inputs (the
  // fastener loads are assembled first): the coupled static preload's state.
  void resetState(double t, const Vector& q, const Vector& v);
  void beginSegment(double t) override;
  // Multirate: integrates only every substructure_interval calls, over that many macro steps
  // (the rails' coupling exchanges at the same rate, so its inputs are constant meanwhile).
  void advance(double t, double h) override;
  int advanceInterval() const override { return model_->config().substructure_interval; }
  // Series (name/...): seat_vertical_displacement (most depressed seat, left/right),
  // mortar_pressure_max, mortar_vertical_force, foundation_vertical_reaction; on a viaduct
  // midspan_displacement and midspan_lateral_displacement per span of the configured viaduct
  // (absolute; 0 for a span outside the span window) and span_window (the modelled deck's
  // start and end chainage).
  void declareOutputs(OutputRecorder& out) override;
  void recordOutputs(OutputRecorder& out) override;
  void saveState(StateArchive& archive) const override;
  void loadState(const StateArchive& archive) override;
  IntegratorStatistics statistics() const override {
    IntegratorStatistics s = carried_;
    return s += integrator_->statistics();
  }

  Eigen::Map<const Vector> displacement() const { return integrator_->displacement(); }
  Eigen::Map<const Vector> velocity() const { return integrator_->velocity(); }
  Eigen::Map<const Vector> acceleration() const { return integrator_->acceleration(); }
  double time() const { return integrator_->time(); }

  // DeckMotionSource (on a viaduct: hasDeck(); deckConfig() throws std::logic_error otherwise).
  bool hasDeck() const { return model_->viaduct() != nullptr; }
  const bridge::ViaductConfig& deckConfig() const override;
  double deckTime() const override { return time(); }
  bridge::DeckMotion deckMotionAt(double x, int derivative) const override;
  const bridge::GroundExcitation* deckGroundExcitation() const override;

 private:
  IntegratorStatistics carried_;  // of the integrators before window shifts
  void rebuild(const TrackConfig& config, bridge::SpanRange spans);
  // The span window the slab row of `config` needs (the whole viaduct without window.span_window).
  bridge::SpanRange spanWindowFor(const TrackConfig& config) const;

  bridge::SpanRange spans_;
  std::optional<bridge::ViaductConfig> viaduct_config_;
  std::optional<bridge::GroundExcitation> ground_;
  bridge::DeckStateLoad* deck_load_ = nullptr;
  std::unique_ptr<TrackStructureModel> model_;
  std::unique_ptr<StructuralIntegrator> integrator_;
  int series_seat_ = -1, series_pressure_ = -1, series_mortar_ = -1, series_reaction_ = -1, series_midspan_ = -1, series_midspan_y_ = -1, series_spans_ = -1;
  int series_reaction_x_ = -1, series_bearing_x_ = -1;
  std::vector<double> row_;
};

}  // namespace hstsim::track
