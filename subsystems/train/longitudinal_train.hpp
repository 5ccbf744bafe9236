#pragma once
// Longitudinal train dynamics with the cyclic-variable (car-by-car) integration of seed §3.1.
//
// Each car is a rigid body moving along the line (one DOF: the chainage of its centre), with
// the equivalent mass of its rotating parts, traction/braking force programmes, Davis running
// resistance and the grade force of the line's vertical profile; the car ends are joined by the
// coupler + draft gear and the inter-car dampers of inter_car.hpp (the windshield acts on
// relative rotations only and does nothing in this model). This is the classical
// longitudinal-train-dynamics model of in-train (coupler) force studies; the full multibody car
// of the vehicle subsystem uses the same sweep (cyclic_sweep.hpp).
//
// Model and state are separate (Drake): `LongitudinalTrainModel` is immutable and holds one
// set of data per car type plus the formation; `LongitudinalTrainState` is everything that
// changes (a copy is a checkpoint).
//
// Integration per car, selectable:
//   explicit — Zhai's two-step method (shared/reference/vehicle_wheel_rail.md §8, ψ = φ = 0.5,
//              first step ψ = φ = 0); damper strokes with the matching two-step rule.
//   implicit — Newmark's average acceleration (trapezoidal, unconditionally stable, 2nd order),
//              strokes by the trapezoidal rule; each car solves its own equation (Newton on its
//              new acceleration) with its neighbours' states given.
// and two ways to join the cars within a step:
//   cyclic     — the train splits into P contiguous partitions; the cars of a partition
//                advance one after another from its front, each with its front neighbour's
//                newest state (already advanced) and its rear neighbour's predicted state at
//                the step end (seed's recursive scheme, one Gauss–Seidel sweep); across a
//                partition boundary both sides use the prediction (Jacobi), so partitions run
//                concurrently under OpenMP and results depend on P, never on the thread count.
//                The damper stroke of a car end belongs to the rear car of the pair.
//   monolithic — the whole train as one system: with the explicit method all cars' new
//                positions first, then all accelerations; with the implicit one the sweep is
//                repeated until the step's equations of all cars hold together (block
//                Gauss–Seidel to convergence), i.e. the coupled implicit solution.
// With the explicit method a car's new position depends on its own state only, so its
// prediction is exact and the cyclic sweep equals the monolithic integration bitwise for any
// P; the sweep's splitting error (O(h), tested) exists for the implicit method.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "hstsim/core/schema.hpp"
#include "subsystems/line/alignment.hpp"
#include "subsystems/traction/traction_config.hpp"
#include "subsystems/train/inter_car.hpp"

namespace hstsim::train {

enum class CarKind { kTrailer, kMotor };

struct LongitudinalCarType {
  std::string name;
  CarKind kind = CarKind::kTrailer;
  int axles = 4;
  int motored_axles = 0;               // axles with a traction drive (traction section), kind motor only
  double mass = 5.0e4;                 // kg
  double rotating_mass_factor = 0.0;   // -, equivalent inertia of wheelsets/motors as a share of the mass
  double length = 25.0;                // m, between the coupler planes (the car's share of the train length)
  double resistance_a = 0.0;           // N, Davis running resistance R = a + b|v| + c v², opposing v
  double resistance_b = 0.0;           // N·s/m
  double resistance_c = 0.0;           // N·s²/m²

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.required("name", name, {"-", "Car type name (referred to by the formation)"});
    v.required("mass", mass, {"kg", "Car mass (carbody, bogies, wheelsets, payload)"}, s::positive());
    v.optional("rotating_mass_factor", rotating_mass_factor, {"-", "Equivalent mass of the rotating parts as a share of the mass"}, s::between(0.0, 1.0));
    v.required("length", length, {"m", "Length between the coupler planes"}, s::positive());
    v.choice("kind", kind, {{"trailer", CarKind::kTrailer}, {"motor", CarKind::kMotor}}, {"-", "trailer or motor car"});
    v.optional("axles", axles, {"-", "Axles of the car (its weight is shared equally)"}, s::atLeast(1));
    v.optional("motored_axles", motored_axles, {"-", "Axles with a traction drive (longitudinal_train.traction)"}, s::atLeast(0));
    v.check(kind == CarKind::kMotor || motored_axles == 0, "motored_axles", "a trailer car cannot carry traction motors (kind: trailer)");
    v.check(motored_axles <= axles, "motored_axles", "cannot exceed axles");
    v.optional("resistance_a", resistance_a, {"N", "Davis running resistance, constant term"}, s::nonNegative());
    v.optional("resistance_b", resistance_b, {"N*s/m", "Davis running resistance, linear term"}, s::nonNegative());
    v.optional("resistance_c", resistance_c, {"N*s^2/m^2", "Davis running resistance, aerodynamic term"}, s::nonNegative());
  }
};

// The connection at every car end (the same for all of them).
struct CarEndConnection {
  CouplerDraftGear coupler;
  InterCarDamper damper;
  int damper_count = 2;   // longitudinal end dampers per car end (0: none)
  Windshield windshield;  // acts on relative rotations (no effect in the longitudinal model)

  template <class V>
  void visit(V& v) {
    v.section("coupler", coupler, {"", "Coupler and draft gear"});
    v.section("damper", damper, {"", "Longitudinal inter-car damper (spring-damper-spring)"});
    v.optional("damper_count", damper_count, {"-", "Inter-car dampers per car end"}, schema::atLeast(0));
    v.section("windshield", windshield, {"", "Windshield (universal joint with friction; relative rotations only)"});
  }
};

// Traction (> 0) or braking (< 0) force on one car, piecewise linear in time, held beyond the
// last point (and 0 before the first).
struct ForceProgramme {
  int car = 0;                  // index in the formation, 0 = lead car
  std::vector<double> time;     // s, ascending
  std::vector<double> force;    // N, along the direction of travel

  template <class V>
  void visit(V& v) {
    v.required("car", car, {"-", "Car index in the formation (0 = lead car)"}, schema::atLeast(0));
    v.required("time", time, {"s", "Times of the programme, ascending"});
    v.required("force", force, {"N", "Traction (+) or braking (-) force at each time"});
    bool ok = !time.empty() && time.size() == force.size();
    for (std::size_t i = 1; ok && i < time.size(); ++i) ok = time[i] > time[i - 1];
    v.check(ok, "force", "needs ascending times and one force per time");
  }
  double at(double t) const;
};

// The formation checks both train models make: every car names a type in car_types (anything
// with a `name`), every force programme a car of the formation.
template <class V, class CarType>
void checkFormation(V& v, const std::vector<std::string>& formation, const std::vector<CarType>& car_types,
                    const std::vector<ForceProgramme>& forces) {
  std::string unknown;
  for (const std::string& f : formation) {
    bool found = false;
    for (const CarType& t : car_types) found = found || t.name == f;
    if (!found && unknown.empty()) unknown = f;
  }
  v.check(unknown.empty(), "formation", "car type '" + unknown + "' is not in car_types");
  bool cars_exist = true;
  for (const ForceProgramme& f : forces) cars_exist = cars_exist && f.car < static_cast<int>(formation.size());
  v.check(cars_exist, "forces", "a force programme names a car beyond the formation (cars are 0 .. count-1 from the lead)");
}

enum class TrainScheme { kCyclic, kMonolithic };
enum class CarIntegrator { kExplicit, kImplicit, kRk4 };

struct LongitudinalTrainConfig {
  std::vector<LongitudinalCarType> car_types;
  std::vector<std::string> formation;   // car type names from the lead car on
  CarEndConnection connection;
  std::vector<ForceProgramme> forces;
  TrainScheme scheme = TrainScheme::kCyclic;
  CarIntegrator integrator = CarIntegrator::kExplicit;
  int partitions = 1;                   // P contiguous groups (cyclic)
  double time_step = 1e-4;              // s
  double initial_speed = 0.0;           // m/s, all cars
  double lead_chainage = 0.0;           // m, lead car's centre at t = 0
  line::AlignmentConfig line;           // vertical profile for the grade force
  std::optional<traction::TractionConfig> traction;  // drives on the motored axles, driver, brakes, electrical side

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.list("car_types", car_types, {"", "Car types (one set of data per type)"}, 1, true);
    v.required("formation", formation, {"-", "Car type of each car, from the lead car on"});
    v.check(!formation.empty(), "formation", "needs at least one car");
    v.section("connection", connection, {"", "Car-end connection (the same at every car end)"});
    v.list("forces", forces, {"", "Traction/braking force programmes"});
    v.choice("scheme", scheme, {{"cyclic", TrainScheme::kCyclic}, {"monolithic", TrainScheme::kMonolithic}},
             {"-", "cyclic: car by car in P partitions (seed 3.1); monolithic: all cars as one system"});
    v.choice("integrator", integrator, {{"explicit", CarIntegrator::kExplicit}, {"implicit", CarIntegrator::kImplicit}, {"rk4", CarIntegrator::kRk4}},
             {"-", "explicit: Zhai's two-step method; implicit: Newmark average acceleration, Newton per car; rk4: the whole train (and its drives) as one ODE, classical Runge-Kutta (needed by traction)"});
    v.optional("partitions", partitions, {"-", "Contiguous partitions advanced concurrently (cyclic)"}, s::atLeast(1));
    v.optional("time_step", time_step, {"s", "Integration step"}, s::Range{0.0, 1.0, true, false});
    v.optional("initial_speed", initial_speed, {"m/s", "Speed of all cars at t = 0"});
    v.optional("lead_chainage", lead_chainage, {"m", "Chainage of the lead car's centre at t = 0"});
    v.section("line", line, {"", "Line geometry (its vertical profile gives the grade force)"});
    v.optionalSection("traction", traction, {"", "Traction drives on the motored axles, adhesion, driver, brake blending and the electrical interface"});
    v.check(!traction || integrator == CarIntegrator::kRk4, "integrator", "traction needs integrator: rk4 (the drives are integrated with the cars as one ODE)");
    v.check(integrator != CarIntegrator::kRk4 || partitions == 1, "partitions", "integrator rk4 integrates the whole train as one system: partitions must be 1");
    if (traction) {
      bool cars_exist = true;
      for (const traction::PantographPlace& p : traction->electrical.pantographs) cars_exist = cars_exist && p.car < static_cast<int>(formation.size());
      v.check(cars_exist, "traction", "a pantograph names a car beyond the formation (cars are 0 .. count-1 from the lead)");
      bool motors = false;
      for (const std::string& f : formation)
        for (const LongitudinalCarType& t : car_types) motors = motors || (t.name == f && t.motored_axles > 0);
      v.check(motors, "traction", "no car of the formation has motored_axles > 0");
    }
    v.check(partitions <= static_cast<int>(formation.size()), "partitions", "cannot exceed the number of cars");
    checkFormation(v, formation, car_types, forces);
  }
};

struct LongitudinalTrainState {
  double time = 0.0;
  long steps = 0;
  std::vector<double> x, v, a, a_prev;          // per car: chainage (m), speed, acceleration
  std::vector<double> stroke, stroke_rate, stroke_rate_prev;  // per car end: damper stroke (m) and rate
  // Scratch, not state: the step-start snapshot the sweep reads across partitions (sized once).
  std::vector<double> snap_x, snap_v, snap_stroke;
  std::vector<double> start_x, start_v, start_a, start_stroke, start_stroke_rate;  // implicit: step-start values
  long sweeps = 0;  // implicit monolithic: Gauss–Seidel sweeps taken (statistics)
  // integrator rk4: the whole ODE state (layout: LongitudinalTrainModel::Layout) and its stage scratch.
  std::vector<double> y, k1, k2, k3, k4, ytmp;
  // Electrical interface (traction): per pantograph, the supply voltage (V RMS), the
  // hysteresis memory of the voltage the limits read, collecting (1) or not (0).
  std::vector<double> supply_voltage, supply_memory, collecting;
};

// What the train delivers at one instant (traction): per motored axle and for the whole train.
struct TractionSnapshot {
  std::vector<traction::DriveOutputs> axles;
  std::vector<double> torque_command;  // N·m per axle, before the anti-slip factor
  double tractive_effort = 0.0;   // N, sum of the creep forces of the motored axles
  double wheel_power = 0.0;       // W, sum of creep force × car speed
  double pantograph_power = 0.0;  // W, drawn from the supply (+ motoring, − regeneration), all pantographs
  double pneumatic_force = 0.0;   // N, pneumatic brake force of the whole train (lagged command, ≤ 0 while braking)
  double electric_command = 0.0;  // N, electric brake commanded (≥ 0)
  double notch = 0.0;             // applied notch
  double traction_factor = 1.0;   // voltage × DC-link limit on traction
  double regeneration_factor = 1.0;
  bool dc_link_on = true;
};

class LongitudinalTrainModel {
 public:
  // Throws InputError-style std::invalid_argument naming the key for an unknown car type or a
  // force programme on a car that does not exist.
  explicit LongitudinalTrainModel(const LongitudinalTrainConfig& config);

  std::size_t carCount() const { return type_of_.size(); }
  std::size_t endCount() const { return carCount() - 1; }
  const LongitudinalCarType& carType(std::size_t car) const { return types_[type_of_[car]]; }
  double nominalSpacing(std::size_t end) const { return spacing_[end]; }  // centre-to-centre, m
  const LongitudinalTrainConfig& config() const { return config_; }

  LongitudinalTrainState initialState() const;
  // One step of h with the configured scheme and partitions. No allocation (the snapshot
  // lives in the state's scratch), bitwise the same for any thread count.
  void step(LongitudinalTrainState& s, double h) const;
  // Restoring force of the car end between cars e and e+1 (coupler + dampers; N, < 0 tension)
  // and its deflection (m, + extension) in state s.
  double endForce(const LongitudinalTrainState& s, std::size_t end) const;
  double endDeflection(const LongitudinalTrainState& s, std::size_t end) const;
  // Davis running resistance of car i at speed v (N, opposing v).
  double resistance(std::size_t car, double v) const;

  // --- integrator rk4 and traction ---
  // ODE layout: x (n), v (n), strokes (m), then the train-level states, then kStride per
  // motored axle.
  enum Global : std::size_t {
    kNotch = 0,      // applied driver notch
    kPneumatic,      // N, pneumatic brake force of the whole train (lagged)
    kDcEnergy,       // J, DC-link energy
    kWorkAirgap,     // J, ∫ Σ T_e ω_m dt
    kWorkWheel,      // J, ∫ Σ F_creep v dt (motored axles)
    kWorkResistance, // J, ∫ Σ R |v| dt
    kWorkGrade,      // J, ∫ Σ m g sinθ v dt
    kLossGear,       // J
    kLossCoupling,   // J
    kLossAxle,       // J
    kLossSlip,       // J, ∫ Σ F_creep Δv dt
    kWorkPneumatic,  // J, dissipated by the pneumatic brakes (discs on the drives' wheels and on the cars)
    kWorkEnds,       // J, absorbed by the car ends, ∫ −Σ F_e (v_front − v_rear) dt
    kEnergyPantograph,  // J, ∫ P_panto dt while collecting
    kWorkElectric,   // J, ∫ Σ motor terminal power dt (dq; = airgap for the torque source)
    kGlobalCount
  };
  bool hasTraction() const { return config_.traction.has_value(); }
  std::size_t axleCount() const { return axle_car_.size(); }
  std::size_t axleCar(std::size_t a) const { return axle_car_[a]; }
  std::size_t globalOffset() const { return 2 * carCount() + endCount(); }
  std::size_t driveOffset(std::size_t a) const { return globalOffset() + kGlobalCount + a * traction::kStride; }
  // Everything the train delivers at state s (fills snap; allocates nothing once snap is sized).
  void evaluate(LongitudinalTrainState& s, TractionSnapshot& snap) const;  // uses s's stage scratch
  TractionSnapshot makeSnapshot() const;
  // Kinetic energy of the cars (with the rotating-mass factor) and the drives' stored energy, J.
  double mechanicalEnergy(const LongitudinalTrainState& s) const;
  // Energy balance residual, J: airgap work − (mechanical energy − e0 + resistance + grade +
  // losses + pneumatic + car-end work). Zero to the integrator's error.
  double energyResidual(const LongitudinalTrainState& s, double e0) const;
  std::size_t pantographCount() const;
  double pantographChainage(const LongitudinalTrainState& s, std::size_t k) const;
  // W drawn at pantograph k (+ motoring, − regeneration): the train's P_panto split equally over
  // the collecting pantographs; snap from evaluate() at the same state.
  double pantographPower(const LongitudinalTrainState& s, const TractionSnapshot& snap, std::size_t k) const;
  void setSupplyVoltage(LongitudinalTrainState& s, std::size_t k, double volts) const;
  void setCollecting(LongitudinalTrainState& s, std::size_t k, bool on) const;

 private:
  double externalForce(std::size_t car, double t, double x, double v) const;
  double pairForce(std::size_t end, double x_front, double v_front, double x_rear, double v_rear, double stroke) const;
  double strokeRate(std::size_t end, double x_front, double x_rear, double stroke) const;
  double acceleration(std::size_t car, double t, double x, double v, double front_force, double rear_force) const;
  void stepExplicit(LongitudinalTrainState& s, double h) const;
  void stepImplicit(LongitudinalTrainState& s, double h) const;
  void stepRk4(LongitudinalTrainState& s, double h) const;
  // Right-hand side of the rk4 ODE at time t; fills snap when given.
  void derivative(const LongitudinalTrainState& s, double t, const double* y, double* dy, TractionSnapshot* snap) const;
  // Implicit step of car i (Newmark) from its step-start values in `start` with the given
  // neighbour states; writes the car's new x, v, a and its front end's stroke; returns |Δa|.
  struct CarStart {
    double x, v, a, stroke, stroke_rate;
  };
  double solveCar(LongitudinalTrainState& s, std::size_t i, double t1, double h, const CarStart& start, double xf, double vf,
                  double xr, double vr, double rear_stroke) const;

  LongitudinalTrainConfig config_;
  std::vector<LongitudinalCarType> types_;
  std::vector<std::size_t> type_of_;
  std::vector<double> spacing_;
  std::vector<std::vector<std::size_t>> programmes_;  // per car: indices into config_.forces (copy-safe)
  vehicle::SeriesSpringDamper damper_;
  line::Alignment alignment_;
  std::vector<std::size_t> axle_car_;  // car of every motored axle
  double total_mass_ = 0.0;            // kg, Σ m
  double notch_rate_ = 1.0;            // 1/s, jerk limit as a notch rate
};

}  // namespace hstsim::train
