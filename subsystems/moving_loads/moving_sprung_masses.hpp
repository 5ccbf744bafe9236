#pragma once
// A train of moving sprung masses: per axle a wheelset mass on two linearised Hertz springs
// (one per rail) and a sprung mass above it on the primary spring–damper, all vertical, moving
// at constant speed. The simplest vehicle that feels the track: its interface is the one the
// full vehicles will use (rail motion at the wheels in, wheel forces out; coupling/track).
//
// Per axle i the DOFs are z_w (wheelset) and z_s (sprung mass), up positive, absolute. The
// contact force on wheel r (0 left, 1 right), up positive, from the compression δ = w_r − z_w
// (w_r the rail's vertical displacement under the wheel; δ = 0 where wheel and undeflected rail
// just touch):
//   contact: hertz (default)   F = (max(δ, 0)/G)^{3/2} — Zhai's nonlinear Hertz law with loss of
//                              contact (F = 0, never tension, when the wheel leaves the rail);
//                              an internal force with its tangent (3/2)·F/δ for the integrator;
//   contact: linearised        F = k_H·(δ − δ_0) + P_0 = k_H·(w_r − z_w) about the static state,
//                              which also pulls (the minimum contact force shows where contact
//                              would be lost). Linear system: one Newton iteration per stage.
// Inside a macro step the rail motion is the value of the last exchange extrapolated linearly
// with its total rate dw/dt = ∂w/∂t + V·∂w/∂x (a predictor; the rail gets the force of the
// exchange instant, coupling/track README).
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hstsim/core/cosim.hpp"
#include "hstsim/core/schema.hpp"
#include "hstsim/core/structural_integrator.hpp"
#include "subsystems/ground_motion/ground_motion.hpp"
#include "subsystems/moving_loads/moving_load_train.hpp"

namespace hstsim::moving_loads {

struct SprungMassAxle {
  // CRH380A of shared/reference/vehicle_wheel_rail.md §1: wheelset 1901.8 kg [seen]; sprung
  // mass per axle = half a bogie frame + a quarter carbody, 2280/2 + 40840/4 = 11350 kg
  // [computed]; primary suspension per axle = two axleboxes, 2 × 1.176 MN/m and
  // 2 × (10 + 19.6) kN·s/m (coil + linear range of the vertical damper) [computed].
  double wheel_mass = 1901.8;           // kg
  double sprung_mass = 11350.0;         // kg
  double suspension_stiffness = 2.352e6;  // N/m
  double suspension_damping = 5.92e4;     // N·s/m
  // Zhai's Hertz law P = (δ/G)^1.5, G = 3.86e-8·R^-0.115 (LM tread), R = 0.43 m: G = 4.253e-8
  // m/N^(2/3) [computed from vehicle_wheel_rail.md §4]; linearised at the static wheel load P0:
  // k_H = 1.5·P0^(1/3)/G (≈ 1.45e9 N/m at 65 kN). 0 = take the linearisation; > 0 = this value.
  double hertz_coefficient = 4.253e-8;  // m/N^(2/3)
  double contact_stiffness = 0.0;       // N/m per wheel (contact: linearised only)
  enum class Contact { kHertz, kLinearised };
  Contact contact = Contact::kHertz;

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("wheel_mass", wheel_mass, {"kg", "Wheelset mass per axle"}, s::positive());
    v.optional("sprung_mass", sprung_mass, {"kg", "Sprung mass above each axle (bogie frame + car body share)"}, s::positive());
    v.optional("suspension_stiffness", suspension_stiffness, {"N/m", "Primary suspension stiffness per axle"}, s::positive());
    v.optional("suspension_damping", suspension_damping, {"N*s/m", "Primary suspension damping per axle"}, s::nonNegative());
    v.optional("hertz_coefficient", hertz_coefficient, {"m/N^(2/3)", "Hertz constant G of P = (delta/G)^1.5"}, s::positive());
    v.choice("contact", contact, {{"hertz", Contact::kHertz}, {"linearised", Contact::kLinearised}},
             {"-", "hertz: F = (delta/G)^1.5 with loss of contact (F = 0 when the wheel lifts); linearised: linear spring about the static load (also pulls)"});
    v.optional("contact_stiffness", contact_stiffness, {"N/m", "contact linearised: stiffness per wheel; 0 = Hertz linearised at the static wheel load"}, s::nonNegative());
    v.check(contact_stiffness == 0.0 || contact == Contact::kLinearised, "contact_stiffness", "applies to contact: linearised only (hertz takes hertz_coefficient)");
  }
};

struct SprungMassConfig {
  double speed = 350.0 / 3.6;  // m/s
  double start = 0.0;          // m, chainage of the leading axle at the start time
  double gravity = 9.81;       // m/s²
  Formation formation;         // axle layout (its axle_load is not used: the masses weigh)
  std::vector<double> axle_offsets;  // m behind the leading axle; overrides the formation
  SprungMassAxle axle;
  IntegratorSettings integrator = defaultIntegrator();

  static IntegratorSettings defaultIntegrator() {
    IntegratorSettings s;
    s.method = IntegrationMethod::kSdirk;
    s.max_step = 1e-4;
    return s;
  }

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.required("speed", speed, {"m/s", "Train speed (constant)"}, s::nonNegative());
    v.optional("start", start, {"m", "Chainage of the leading axle at the start time"});
    v.optional("gravity", gravity, {"m/s^2", "Gravitational acceleration (the masses' weight is the axle load)"}, s::positive());
    v.section("formation", formation, {"", "Axle layout of identical cars (ignored when axle_offsets is given; axle_load unused)"});
    v.optional("axle_offsets", axle_offsets, {"m", "Explicit axle positions behind the leading axle (first = 0)"}, s::nonNegative());
    v.section("axle", axle, {"", "Masses, suspension and contact of every axle"});
    v.section("integrator", integrator, {"", "SUNDIALS settings of the masses (sdirk: fixed step)"});
  }
};

// Rail motion under one wheel at an exchange: vertical displacement and its total rate.
struct WheelRailInput {
  double displacement = 0;  // m
  double rate = 0;          // m/s, ∂w/∂t + V ∂w/∂x
};

class SprungMassModel final : public SecondOrderSystem {
 public:
  explicit SprungMassModel(const SprungMassConfig& config);

  const SparseMatrix& mass() const override { return M_; }
  const SparseMatrix& damping() const override { return C_; }
  const SparseMatrix& stiffness() const override { return K_; }
  void appliedLoad(double t, VectorCRef q, VectorCRef v, Vector& f) const override;
  // contact: hertz — the contact forces as internal force g = −ΣF on the wheel DOFs, tangent
  // dg/dz_w = Σ (3/2)·F/δ (zero without contact). No allocation.
  bool hasInternalForce() const override { return hertz_; }
  SparseMatrix tangentPattern() const override;
  void internalForce(double t, VectorCRef q, VectorCRef v, Vector& g) const override;
  void internalTangent(double t, VectorCRef q, VectorCRef v, SparseMatrix& kt, SparseMatrix& ct) const override;
  // Changes when a wheel enters or leaves contact or its tangent (3/2)·F/δ has moved by more
  // than a factor 1.25 (log buckets): the fixed-step solver then refreshes the tangent, so its
  // modified Newton iteration never runs on a tangent that is far off — at a landing after a
  // loss of contact the stiffness jumps from 0 to ≈ 1e9 N/m within a step.
  bool hasTangentSignature() const override { return hertz_; }
  std::uint64_t tangentSignature(double t, VectorCRef q, VectorCRef v) const override;
  // Contact force on wheel (axle, rail), up positive, for wheel displacement z_w at time t.
  double contactForce(std::size_t axle, int rail, double t, double z_w) const;
  bool nonlinearContact() const { return hertz_; }
  // Static compression of a wheel under the static wheel load P0 (rigid rail): (G·P0^{2/3})
  // for hertz, P0/k_H linearised.
  double staticCompression() const;

  // Rail motion under wheel (axle, rail) at exchange time t_ex (held, extrapolated inside the step).
  void setRailInput(double t_ex, std::span<const WheelRailInput> per_wheel);  // 2 per axle: left, right
  double railAt(std::size_t axle, int rail, double t) const;

  std::size_t axleCount() const { return offsets_.size(); }
  double axleOffset(std::size_t i) const { return offsets_[i]; }
  double length() const { return offsets_.back(); }
  // Linear contact stiffness (linearised), or the Hertz tangent at the static load (hertz).
  double contactStiffness() const { return k_h_; }
  double staticAxleLoad() const;  // N
  Index wheelDof(std::size_t i) const { return static_cast<Index>(2 * i); }
  Index sprungDof(std::size_t i) const { return static_cast<Index>(2 * i + 1); }
  // Static equilibrium on an undeflected rigid track (z_w = −P/(2k_H), z_s below by P_s/k_s).
  void staticState(Vector& q) const;
  const SprungMassConfig& config() const { return config_; }

 private:
  SprungMassConfig config_;
  std::vector<double> offsets_;
  double k_h_ = 0;
  bool hertz_ = true;
  SparseMatrix M_, C_, K_;
  double t_ex_ = 0;
  std::vector<WheelRailInput> rail_;
};

class MovingSprungMasses final : public Component {
 public:
  MovingSprungMasses(std::string name, const SprungMassConfig& config);

  SprungMassModel& model() { return model_; }
  const SprungMassModel& model() const { return model_; }
  std::size_t axleCount() const { return model_.axleCount(); }
  double speed() const { return model_.config().speed; }
  double length() const { return model_.length(); }
  // Chainage of axle i at time t.
  double axlePosition(std::size_t i, double t) const { return model_.config().start + speed() * (t - t0_) - model_.axleOffset(i); }
  double time() const { return integrator_->time(); }
  // Contact force on wheel (axle, rail), up positive, from the current state and the rail motion
  // extrapolated to the current time.
  double contactForce(std::size_t axle, int rail) const;
  // Vertical acceleration of axle i's sprung mass (up positive) from its equation of motion at the
  // current state: the suspension's force over the mass, less gravity (0 in static equilibrium).
  double sprungAcceleration(std::size_t axle) const;
  void setRailInput(double t_ex, std::span<const WheelRailInput> per_wheel) { model_.setRailInput(t_ex, per_wheel); }
  // Vertical ground motion under an earthquake (the track starts following the ground): the
  // masses then start in static equilibrium on the moving ground, displaced and moving with it.
  void setGroundMotion(const ground_motion::GroundMotion* vertical) {
    ground_.reset();
    if (vertical) ground_ = *vertical;
  }

  void initialize(double t0) override;
  // Restarts from (q, v) at t (after initialize: t0 stays) with the consistent acceleration of
  // the current rail input: the coupled static preload moves the masses onto the deflected track.
  void resetState(double t, const Vector& q, const Vector& v);
  void beginSegment(double t) override;
  void advance(double t, double h) override;
  // Series (name/...): contact_force (per wheel, axle_<i>_left/right, N, up on the wheel),
  // contact_force_extrema (min, max over all wheels), rail_under_wheel_extrema (min, max of
  // the rail's vertical displacement under the wheels), leading_axle_position,
  // sprung_acceleration (per axle, the sprung mass's vertical acceleration).
  void declareOutputs(OutputRecorder& out) override;
  void recordOutputs(OutputRecorder& out) override;
  void saveState(StateArchive& archive) const override;
  void loadState(const StateArchive& archive) override;
  IntegratorStatistics statistics() const override { return integrator_->statistics(); }

  Eigen::Map<const Vector> displacement() const { return integrator_->displacement(); }
  Eigen::Map<const Vector> velocity() const { return integrator_->velocity(); }

 private:
  SprungMassModel model_;
  std::unique_ptr<StructuralIntegrator> integrator_;
  double t0_ = 0;
  std::optional<ground_motion::GroundMotion> ground_;
  int series_force_ = -1, series_extrema_ = -1, series_position_ = -1, series_rail_ = -1, series_acceleration_ = -1;
  std::vector<double> acc_row_;
  std::vector<double> row_;
};

}  // namespace hstsim::moving_loads
