#pragma once
// One car as one integration unit (the train issue's cyclic-variable method advances cars one
// after another): the shared, immutable CarModel of its type plus this car's own state, inputs
// (rail motion under every wheel) and integrator. Two integrators, chosen per case:
//  - zhai: Zhai's new fast explicit method (Zhai 1996; vehicle_wheel_rail.md §8), fixed step,
//      X_{n+1} = X_n + V_n Δt + (½ + ψ) A_n Δt² − ψ A_{n−1} Δt²,
//      V_{n+1} = V_n + (1 + φ) A_n Δt − φ A_{n−1} Δt,   ψ = φ = ½ (0 on the very first step);
//    the first-order internal states (damper strokes, reservoirs) advance like the velocities,
//    z_{n+1} = z_n + ((1 + φ) ż_n − φ ż_{n−1}) Δt (second-order Adams–Bashforth for φ = ½). One
//    evaluation of the equations of motion per step. The step must resolve the wheel–rail
//    contact (≈ 1 kHz, stability ωΔt ≤ 2): 1e-4 s as in vehicle–track practice.
//  - bdf: SUNDIALS CVODE, variable-order BDF with error control and a dense Newton solver
//    (core OdeIntegrator): the implicit alternative, for stiff cases (low speeds, where the creep
//    damping ∝ 1/V becomes stiff) and as the error-controlled reference.
// The explicit method keeps its history (A_{n−1}, ż_{n−1}) across segment boundaries and saves
// it in the checkpoint; CVODE restarts at every segment boundary (as the other components do).
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "hstsim/core/ode_integrator.hpp"
#include "hstsim/core/schema.hpp"
#include "hstsim/core/state_archive.hpp"
#include "subsystems/vehicle/car_model.hpp"

namespace hstsim::line {
class FrictionZones;
}

namespace hstsim::vehicle {

enum class CarIntegration { kZhai, kBdf };

struct CarIntegratorSettings {
  CarIntegration method = CarIntegration::kZhai;
  double step = 1e-4;               // s, zhai
  double rtol = 1e-6;               // bdf
  double atol_displacement = 1e-8;  // m or rad, bdf
  double atol_velocity = 1e-6;      // m/s or rad/s, bdf (also the damper strokes' rates)
  double max_step = 1e-3;           // s, bdf

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.choice("method", method, {{"zhai", CarIntegration::kZhai}, {"bdf", CarIntegration::kBdf}},
             {"-", "zhai: Zhai's explicit two-step method, fixed step; bdf: SUNDIALS CVODE, adaptive BDF with error control"});
    v.optional("step", step, {"s", "zhai: the fixed step (must resolve the ~1 kHz wheel-rail contact)"}, s::Range{0.0, 1e-3, true, false});
    v.optional("rtol", rtol, {"-", "bdf: relative tolerance"}, s::Range{0.0, 1e-2, true, false});
    v.optional("atol_displacement", atol_displacement, {"m", "bdf: absolute tolerance on displacements, rotations and damper strokes"}, s::positive());
    v.optional("atol_velocity", atol_velocity, {"m/s", "bdf: absolute tolerance on velocities"}, s::positive());
    v.optional("max_step", max_step, {"s", "bdf: largest step"}, s::positive());
  }
};

// A derailment (running safety, issue 14): the first accepted state of the car at which a
// wheelset lay beyond the contact's lateral range (its flange-side wheel has climbed over the
// flange: kind kFlangeClimb, value = the wheelset's lateral displacement relative to its rails,
// limit = the range) or a wheel was lifted off its rail by more than the flange height (kWheelLift,
// value = the lift, limit = the flange height). Checked after every accepted step (Zhai: each step;
// bdf: at the end of each advance, CVODE's trial states never count); kept once found (sticky, in
// the checkpoint), so the run loop stops cleanly after the macro step (app/runner.cpp).
struct Derailment {
  enum class Kind { kFlangeClimb, kWheelLift };
  bool occurred = false;
  Kind kind = Kind::kFlangeClimb;
  int wheelset = -1;  // index in CarModel::wheelsets() (0 = the leading wheelset)
  int side = -1;      // 0 left, 1 right
  double time = 0, chainage = 0;  // s; m, the car centre's chainage
  double value = 0, limit = 0;    // m
};

class Car final : private FirstOrderSystem {
 public:
  // start: chainage of the car centre at t = 0; speed at t = 0 and a constant deceleration
  // (m/s², ≥ 0; the ramp-down method): V(t) = speed − deceleration·t, s(t) = start + speed·t −
  // deceleration·t²/2.
  // irregularity_ramp (m): the irregularity fades in over the first this many metres the car
  // runs (half-cosine), so that a car started in its equilibrium on perfect rails is not struck
  // by the rails' offsets at t = 0 (a 1 mm step is 1.5 MN of Hertz force); 0 = none.
  Car(std::string name, const CarModel& model, const line::Alignment& alignment, const line::TrackIrregularity* irregularity,
      double start, double speed, const CarIntegratorSettings& settings, double deceleration = 0.0, double irregularity_ramp = 0.0);

  const std::string& name() const { return name_; }
  const CarModel& model() const { return model_; }
  double speedAt(double t) const {
    return free_.on ? free_.speed + free_.acceleration * (t - free_.t0) : speed_ - deceleration_ * t;
  }
  double chainageAt(double t) const {
    if (free_.on) {
      const double tau = t - free_.t0;
      return free_.chainage + (free_.speed + 0.5 * free_.acceleration * tau) * tau;
    }
    return start_ + (speed_ - 0.5 * deceleration_ * t) * t;
  }
  // The frames' tangential acceleration dV/dt at any t (m/s²).
  double frameAcceleration() const { return free_.on ? free_.acceleration : -deceleration_; }
  // A train whose speed is free (its drives and brakes decide it, subsystems/train) moves the
  // car's frames from t0 on at the constant acceleration `acceleration` from `chainage` (the car
  // centre's) and `speed`; the user sets a new piece at every macro step from the train's
  // state. The equations of motion carry the frames' acceleration exactly (car_model.hpp), so
  // the piece is a choice of reference, not an approximation. In the checkpoint once set.
  void setFrameMotion(double t0, double chainage, double speed, double acceleration);
  bool frameMotionFree() const { return free_.on; }
  // Factor on the contact's friction under each wheelset (a low-adhesion stretch), held over a
  // step like the rail motion; 1 by default.
  std::span<double> frictionScale() { return friction_scale_; }
  // The line's adhesion zones (line/line_sections.hpp; null: none): the contact's friction under
  // wheelset w is then frictionScale()[w] × the zone's scale at the wheelset's own chainage
  // (car centre + its x0) at each evaluation's time — the product of a drive's low-adhesion input
  // and the line's zone. Outside every zone the factor is 1 exactly (the same bits as without
  // zones). The zones must outlive the car; they are input, not state (not in the checkpoint).
  void setFrictionZones(const line::FrictionZones* zones);
  // The factors the contact used at the last evaluation (frictionScale() × the zone's), per wheelset.
  std::span<const double> contactFrictionScale() const { return zones_ ? std::span<const double>(friction_effective_) : std::span<const double>(friction_scale_); }

  // Rail motion under each wheel (2 per wheelset: left, right), added to the irregularity; held
  // over a step. Zero on rigid track.
  std::span<RailMotion> railInput() { return rail_input_; }
  // Loads from outside the car on each body (a train's car-end connections), held over a step
  // like the rail motion; zero for a car on its own.
  std::span<BodyLoad> externalLoad() { return external_; }
  // The same loads' generalised forces on the flexible carbody's modes (one per mode; empty for
  // a rigid carbody): Σ Φ_k(P)·F over the points P where they act.
  std::span<double> externalModalLoad() { return external_modal_; }
  // Loads from couplings outside the component that integrates the car (a pantograph's base
  // reaction on the roof, coupling/pantograph_car; the aerodynamic loads, coupling/aero_car; a
  // fluid side, coupling/fsi), per body in its own axes (force, moment about the CoG) and per
  // carbody mode, held over a macro step and added to the external loads (which the car's own
  // component — the train's car ends — overwrites). Each coupling owns a named slot: it asks for
  // it once (attachedSlot, at its construction: allocates), then writes only that slot's loads at
  // its exchanges, so several couplings combine. The car adds the slots in the order they were
  // created (a fixed order: the same bits for any thread count and after a restart), and each
  // slot is in the checkpoint. A car without slots adds nothing (same bits as before); with one
  // slot the sum is that slot's loads bitwise.
  int attachedSlot(const std::string& owner);
  std::span<BodyLoad> attachedLoad(int slot) { return slots_.at(static_cast<std::size_t>(slot)).loads; }
  std::span<double> attachedModalLoad(int slot) { return slots_.at(static_cast<std::size_t>(slot)).modal; }
  const std::vector<BodyLoad>& attachedLoad(int slot) const { return slots_.at(static_cast<std::size_t>(slot)).loads; }
  const std::vector<double>& attachedModalLoad(int slot) const { return slots_.at(static_cast<std::size_t>(slot)).modal; }
  std::size_t attachedSlotCount() const { return slots_.size(); }
  const std::string& attachedSlotName(int slot) const { return slots_.at(static_cast<std::size_t>(slot)).owner; }
  // The sum over the slots (what the equations of motion add), per body and per carbody mode.
  const std::vector<BodyLoad>& attachedLoads() const;
  const std::vector<double>& attachedModalLoads() const;

  void setInitialState(const Vector& q, const Vector& v);  // default zero: the static equilibrium on straight track
  void initialize(double t0);
  void beginSegment(double t);
  void advanceTo(double t_end);  // throws SolverError naming the car and the time
  // zhai: one step in two halves, for a train whose cars exchange car-end loads within the step.
  // Zhai's new displacements and velocities depend on the car's own step-start state only, so
  // every car predicts first (predictStep, to the new time t_new); the car-end loads are then
  // computed from all new states (externalLoad) and each car finishes the step by evaluating
  // its accelerations there (finishStep). advanceTo is the two halves back to back.
  void predictStep(double t_new);
  void finishStep();
  // The equations of motion of this car at (t, q, v, z) with its current rail motion and the
  // given external loads (one per body, and one per carbody mode or null) into a and zdot; the
  // workspace holds the evaluation. Throws SolverError.
  void evaluate(double t, const double* q, const double* v, const double* z, const BodyLoad* external, const double* external_modal, double* a,
                double* zdot) const;
  // Sets the state at time t (a train integrated as one system) and evaluates the car there
  // with its current inputs.
  void setState(double t, const double* q, const double* v, const double* z);

  double time() const { return t_; }
  const Vector& q() const { return q_; }
  const Vector& v() const { return v_; }
  const Vector& a() const { return a_; }        // accelerations at time()
  const Vector& internal() const { return z_; }
  // Evaluation (contact forces, suspension loads) at the current state.
  const CarWorkspace& workspace() const { return ws_; }
  // Running safety: the derailment, if one has occurred (see Derailment).
  const Derailment& derailment() const { return derailment_; }
  // Wheel lift of wheel `side` of wheelset w at the current state: the vertical separation from its
  // rail (−approach) while it carries no normal force, else 0 (m).
  double wheelLift(std::size_t w, int side) const;

  void saveState(StateArchive& archive, const std::string& prefix) const;
  void loadState(const StateArchive& archive, const std::string& prefix);
  IntegratorStatistics statistics() const;

 private:
  Index size() const override { return 2 * model_.dofCount() + model_.internalCount(); }
  void rhs(double t, const double* y, double* ydot) const override;
  void evaluateAt(double t, const double* q, const double* v, const double* z, double* a, double* zdot) const;
  void zhaiStep(double t_new);
  void pullState();  // bdf: state vector → q, v, z; re-evaluates a and the workspace
  void checkDerailment();  // after an accepted state: records the first derailment

  std::string name_;
  const CarModel& model_;
  const line::Alignment& alignment_;
  const line::TrackIrregularity* irregularity_;
  double start_, speed_, deceleration_, ramp_;
  struct FreeMotion {
    bool on = false;
    double t0 = 0, chainage = 0, speed = 0, acceleration = 0;
  } free_;
  std::vector<double> friction_scale_;
  const line::FrictionZones* zones_ = nullptr;
  mutable std::vector<double> friction_effective_;  // sized with the zones: no allocation per step
  const double* frictionAt(double t) const;
  void rampAt(double t, double& f, double& df) const;
  CarIntegratorSettings settings_;
  std::vector<RailMotion> rail_input_;
  std::vector<BodyLoad> external_;
  std::vector<double> external_modal_;
  struct AttachedSlot {
    std::string owner;
    std::vector<BodyLoad> loads;
    std::vector<double> modal;
  };
  std::vector<AttachedSlot> slots_;
  // The slots' sum (attachedLoads), formed on demand (sized once: no allocation per step).
  mutable std::vector<BodyLoad> attached_;
  mutable std::vector<double> attached_modal_;
  void sumAttached() const;
  // external + attached, formed in evaluate() (sized once: no allocation per step).
  mutable std::vector<BodyLoad> combined_;
  mutable std::vector<double> combined_modal_;
  double t_ = 0;
  Vector q_, v_, z_, a_, zdot_, a_prev_, zdot_prev_;
  bool has_previous_ = false;
  long steps_ = 0;
  mutable CarWorkspace ws_;
  Derailment derailment_;
  std::unique_ptr<OdeIntegrator> ode_;
  Vector y_;  // bdf work vector
};

}  // namespace hstsim::vehicle
