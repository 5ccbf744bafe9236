#pragma once
// A train of multibody cars (seed §2.5-1 and §3.1): an ordered formation of vehicle::Car units
// built from car types of the vehicle library, joined at every car end by the coupler and draft
// gear, the inter-car dampers and the windshield of inter_car.hpp, with 3D attachment points.
//
// Car types and cars: one vehicle::CarModel per car type (shared by every car of that type:
// one set of model data per type, per-car state only); the one car held at the prescribed speed
// (`held_car`, the lead car by default: its holding force is the traction or braking the train
// needs) has its own model of its type with the carbody's longitudinal DOF held; every other
// carbody moves freely along its frame, driven by the car-end forces and the traction/braking
// programmes (`forces`, the net force a car's drive or brakes transmit, applied at the carbody's
// CoG along the track as in longitudinal train dynamics: the wheel-level torque path is not
// modelled). All frames move along the line at the prescribed speed.
//
// Car-end connections, between the rear end of car e (front car of the pair) and the front end
// of car e + 1, evaluated in the front carbody's frame; the rear carbody's frame is placed
// relative to it exactly from the line geometry (vehicle/track_frame.hpp), so on a curve the end
// throw and the relative yaw of the cars load the connections:
//  - coupler + draft gear: a bar between two pivots on the car centre line at the coupler height,
//    each `coupler_pivot` behind its car's coupler plane (the coupler planes are car_spacing/2
//    from the car centres). The law acts on the change of the pivot distance and along the bar,
//    so a coupler under load pushes or pulls the car ends sideways as the cars yaw or shift
//    against each other (the lateral component of a compressed coupler);
//  - end dampers (spring–damper–spring, the damper's stroke a first-order state): `damper_count`
//    (0, 1 or 2) at ±damper_lateral (one: on the centre line) at damper_height, acting along the
//    front carbody's x axis on the relative longitudinal motion of their end points;
//  - windshield: moments about yaw and pitch from the relative rotation of the two carbodies
//    (their rigid rotations plus the frames' relative rotation), stiffness + regularised Coulomb
//    friction.
//
// Integration (Zhai's explicit method; the cyclic-variable method). The cars advance in
// P contiguous partitions (a case setting), concurrently under OpenMP, each partition through a
// whole macro step on its own. Inside a partition, within a step, every car first predicts its
// new displacements and velocities — Zhai's update depends on the car's own step-start state
// only —, then every car end is evaluated from the new states of its two cars, and every car
// finishes its step by evaluating its accelerations with those car-end loads: each car sees the
// newest state of both neighbours (the seed's recursive scheme, here without a splitting
// error). Across a partition boundary (Jacobi) each side takes the other's boundary car from
// its state at the start of the macro step, extrapolated to second order (q + v τ + a τ²/2),
// and the boundary end's damper stroke likewise; so the partitions synchronise once per macro
// step, not per car step (a barrier per 0.25 ms step would cost more than the cars' work on a
// busy machine). P = 1 is the exact sweep; P > 1 adds an O(H³) boundary error (tested against
// P = 1). Results depend on P and the macro step only, never on the thread count (bitwise).
// `scheme: monolithic` integrates the whole train as one system of first-order ODEs with CVODE
// BDF (dense Newton) — the error-controlled reference the explicit train is compared with
// (tests/train, docs/validation.md).
#include <exception>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hstsim/core/cosim.hpp"
#include "hstsim/core/ode_integrator.hpp"
#include "hstsim/core/schema.hpp"
#include "subsystems/train/longitudinal_train.hpp"
#include "subsystems/train/multibody_traction.hpp"
#include "subsystems/train/pantograph_load.hpp"
#include "subsystems/vehicle/car.hpp"
#include "subsystems/vehicle/car_outputs.hpp"

namespace hstsim::train {

struct CarEndAttachment {
  double coupler_height = 1.0;     // m above the rail top
  double coupler_pivot = 0.6;      // m, pivot behind the coupler plane (half the pivot-to-pivot length)
  double damper_height = 3.5;      // m above the rail top
  double damper_lateral = 1.0;     // m, ± from the centre line
  double damper_end = 0.3;         // m, damper end points behind the coupler plane

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("coupler_height", coupler_height, {"m", "Height of the coupler's centre line above the rail top"}, s::positive());
    v.optional("coupler_pivot", coupler_pivot, {"m", "Distance of each coupler pivot behind its car's coupler plane (half the pivot-to-pivot length)"}, s::positive());
    v.optional("damper_height", damper_height, {"m", "Height of the inter-car dampers above the rail top"}, s::positive());
    v.optional("damper_lateral", damper_lateral, {"m", "Lateral offset of the two inter-car dampers from the centre line (+-)"}, s::positive());
    v.optional("damper_end", damper_end, {"m", "Distance of each damper end point behind its car's coupler plane"}, s::nonNegative());
  }
};

enum class MultibodyScheme { kCyclic, kMonolithic };
// prescribed: the frames run at the constant speed and one car is held (its holding force is
// the train's traction); free: no car is held, the frames follow the train's own mean motion
// (drives, force programmes), multibody_train.cpp.
enum class LongitudinalMotion { kPrescribed, kFree };

struct MultibodyTrainConfig;
// Empty, or why a flexible car type's modal file lacks a car-end point (the case check).
std::string carEndPointsError(const MultibodyTrainConfig& config);

struct MultibodyTrainConfig {
  std::vector<vehicle::CarTypeConfig> car_types;
  std::vector<std::string> formation;  // car type names from the lead car on
  double car_spacing = 25.0;           // m, car centre to car centre (the car length between coupler planes)
  CarEndConnection connection;
  CarEndAttachment attachment;
  double speed = 97.2222222222222;     // m/s
  double start = 0.0;                  // m, chainage of the lead car's centre at t = 0
  double irregularity_ramp = 20.0;     // m
  bool wheelset_spin = true;
  int held_car = 0;
  std::vector<ForceProgramme> forces;  // traction (+) / braking (−) on cars' carbodies
  MultibodyScheme scheme = MultibodyScheme::kCyclic;
  int partitions = 1;
  vehicle::CarIntegratorSettings integrator;
  LongitudinalMotion longitudinal_motion = LongitudinalMotion::kPrescribed;
  std::optional<MultibodyTractionConfig> traction;

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.list("car_types", car_types, {"", "Car types (usually includes of vehicle library files, each with its `name`)"}, 1, true);
    v.required("formation", formation, {"-", "Car type of each car, from the lead car on"});
    v.check(!formation.empty(), "formation", "needs at least one car");
    v.optional("car_spacing", car_spacing, {"m", "Distance between the centres of neighbouring cars (= the length between the coupler planes)"}, s::positive());
    v.section("connection", connection, {"", "Car-end connection laws (the same at every car end)"});
    v.section("attachment", attachment, {"", "Attachment points of the car-end connection"});
    v.required("speed", speed, {"m/s", "Constant running speed (longitudinal_motion prescribed) or the speed at t = 0 (free)"}, s::positive());
    v.optional("start", start, {"m", "Chainage of the lead car's centre at t = 0 (car i at start - i * car_spacing)"});
    v.optional("irregularity_ramp", irregularity_ramp, {"m", "The track irregularity fades in (half-cosine) over the first this many metres each car runs"}, s::nonNegative());
    v.optional("wheelset_spin", wheelset_spin, {"-", "Wheelsets roll freely (spin DOF); false: spin locked at V/r0"});
    v.optional("held_car", held_car, {"-", "Index of the car whose carbody is held at the prescribed speed (0 = lead car); the others are free along the line"}, s::atLeast(0));
    v.list("forces", forces, {"", "Traction/braking force programmes, applied to the carbody along the track (the net force the car's drive or brakes transmit)"});
    v.choice("scheme", scheme, {{"cyclic", MultibodyScheme::kCyclic}, {"monolithic", MultibodyScheme::kMonolithic}},
             {"-", "cyclic: car by car in P partitions with Zhai's method (seed 3.1); monolithic: the whole train as one CVODE BDF system (reference)"});
    v.optional("partitions", partitions, {"-", "Contiguous partitions of cars advanced concurrently (cyclic); results do not depend on it"}, s::atLeast(1));
    v.section("integrator", integrator, {"", "Time integration: method zhai (cyclic) or bdf (monolithic) and its settings"});
    v.choice("longitudinal_motion", longitudinal_motion, {{"prescribed", LongitudinalMotion::kPrescribed}, {"free", LongitudinalMotion::kFree}},
             {"-", "prescribed: the frames run at `speed` and held_car is held there; free: no car is held, the train's speed follows from its drives "
                   "and force programmes (the frames follow the train's mean motion)"});
    v.optionalSection("traction", traction, {"", "Traction drives on the motored wheelsets of the motor cars, the driver's notch programme, low-adhesion sections (needs longitudinal_motion: free)"});
    v.check(!traction || longitudinal_motion == LongitudinalMotion::kFree, "longitudinal_motion", "traction needs longitudinal_motion: free (the drives decide the speed)");
    v.check(longitudinal_motion == LongitudinalMotion::kPrescribed || scheme == MultibodyScheme::kCyclic, "scheme",
            "longitudinal_motion: free needs scheme cyclic");
    if (traction) {
      std::string unknown;
      for (const DrivenCarType& t : traction->car_types) {
        bool found = false;
        for (const auto& c : car_types) found = found || c.name == t.name;
        if (!found && unknown.empty()) unknown = t.name;
      }
      v.check(unknown.empty(), "traction.car_types", "'" + unknown + "' is not a car type of multibody_train.car_types");
      bool cars_exist = true;
      if (traction->electrical)
        for (const traction::PantographPlace& p : traction->electrical->pantographs) cars_exist = cars_exist && p.car < static_cast<int>(formation.size());
      v.check(cars_exist, "traction.electrical.pantographs", "a pantograph names a car beyond the formation (cars are 0 .. count-1 from the lead)");
    }
    v.check(partitions <= static_cast<int>(formation.size()), "partitions", "cannot exceed the number of cars");
    v.check(held_car < static_cast<int>(formation.size()), "held_car", "must be a car of the formation (0 .. count-1)");
    v.check(connection.damper_count <= 2, "connection.damper_count", "0, 1 or 2 dampers per car end");
    v.check(attachment.coupler_pivot < 0.5 * car_spacing && attachment.damper_end < 0.5 * car_spacing, "attachment",
            "the coupler pivots and damper ends must lie within the cars (less than car_spacing/2 behind the coupler plane)");
    v.check((scheme == MultibodyScheme::kCyclic) == (integrator.method == vehicle::CarIntegration::kZhai), "integrator.method",
            "scheme cyclic needs method zhai, scheme monolithic needs method bdf");
    checkFormation(v, formation, car_types, forces);
    const std::string e = carEndPointsError(*this);
    v.check(e.empty(), "car_types", e);
  }
};

// Lateral positions of the end dampers (damper_count of them).
std::vector<double> endDamperPositions(const MultibodyTrainConfig& config);

// A flexible carbody's modal points at its car-end attachments (−1: none; rigid carbody).
struct CarEndPoints {
  int coupler = -1;
  std::array<int, 2> dampers{-1, -1};
};
// The points of car type `type`'s flexible carbody (described as d) at one car end (front: the
// end ahead of the car), by position within the modal file's tolerance. Throws InputError
// (message without a key) naming the attachment without a point.
CarEndPoints findCarEndPoints(const vehicle::CarDescription& d, const MultibodyTrainConfig& config, std::size_t type, bool front);

// Results of one car end at the current state (front car e, rear car e + 1).
struct CarEndState {
  double coupler_force = 0;        // N, restoring force of the coupler along its bar (< 0 tension)
  double coupler_deflection = 0;   // m, change of the pivot distance (+ extension)
  double coupler_lateral = 0;      // N, lateral component on the front car (front carbody frame)
  double damper_force = 0;         // N, sum of the end dampers along x (< 0 tension)
  double longitudinal_force = 0;   // N, coupler (its x component) + dampers on the front car along x
  double windshield_yaw = 0;       // N·m, moment on the rear carbody about z
  double windshield_pitch = 0;     // N·m, about y
  double relative_yaw = 0;         // rad, rear − front carbody
  vehicle::BodyLoad front{}, rear{};  // loads on the two carbodies, each in its own frame
  // Their generalised forces on the carbodies' modes (flexible carbodies; empty for rigid ones,
  // sized once): Σ Φ_k(P)·F over the attachment points.
  std::vector<double> modal_front, modal_rear;
};

class MultibodyTrain final : public Component, public StopSource, public FieldSource, public PantographLoad {
 public:
  MultibodyTrain(std::string name, const MultibodyTrainConfig& config, const vehicle::WheelRailContactModel& contact,
                 const line::Alignment& alignment, const line::TrackIrregularity* irregularity);
  ~MultibodyTrain() override;

  std::size_t carCount() const { return cars_.size(); }
  vehicle::Car& car(std::size_t i) { return *cars_[i]; }
  const vehicle::Car& car(std::size_t i) const { return *cars_[i]; }
  const CarEndState& carEnd(std::size_t e) const { return ends_[e]; }
  std::size_t endCount() const { return ends_.size(); }

  void initialize(double t0) override;
  void beginSegment(double t) override;
  void advance(double t, double h) override;
  // Per car the vehicle's series (vehicle/car_outputs.hpp) under name()/car_<i>/; per car end
  // (columns "1-2", "2-3", …): end_force (coupler + dampers along x, N, < 0 tension),
  // coupler_deflection (m), coupler_lateral_force (N), windshield_yaw_moment (N·m),
  // relative_yaw (rad).
  void declareOutputs(OutputRecorder& out) override;
  void recordOutputs(OutputRecorder& out) override;
  void saveState(StateArchive& archive) const override;
  void loadState(const StateArchive& archive) override;
  IntegratorStatistics statistics() const override;
  // A derailment of any car ends the run (the earliest; vehicle/car_outputs.hpp).
  // Snapshots (ParaView): the carbodies and wheelsets (vehicle/car_outputs.hpp).
  std::vector<FieldMesh> fieldMeshes() const override { return vehicle::carFieldMeshes(cars_, t0_); }
  void fieldDisplacement(std::size_t mesh, std::span<double> out) const override { vehicle::carFieldDisplacement(cars_, t0_, mesh, out); }
  std::optional<StopRequest> stopRequest() const override { return vehicle::derailmentStopRequest(cars_); }

  // The line's speed profile (null: none; call before initialize; it must outlive the train).
  // longitudinal_motion prescribed: the frames run at the profile's speed at the lead car's
  // centre, v(s), instead of the constant `speed` — the frames' acceleration enters every body's
  // equations (d'Alembert) and the wheelsets' spin (car_model.hpp), and the held car's holding
  // force is the traction or braking the train needs. free with traction.line_speed: the driver
  // follows it (MultibodyDrives::lineSpeedNotch). A profile of one speed everywhere should not be
  // given (the frames would run the same motion by another rounding).
  void setSpeedProfile(const line::SpeedProfile* profile) { profile_ = profile; }
  bool followsSpeedProfile() const { return profile_ != nullptr; }
  double permittedSpeed() const { return permitted_; }  // m/s, the line-speed driver's last evaluation
  double targetSpeed() const { return target_; }
  // longitudinal_motion free: the frames' speed and acceleration now (m/s, m/s²); the drives.
  double frameSpeed() const { return cars_.front()->speedAt(t_); }
  double frameAcceleration() const { return frame_acceleration_; }
  double notch() const { return notch_; }
  const MultibodyDrives* drives() const { return drives_.get(); }
  MultibodyDrives* drives() { return drives_.get(); }
  // The drives' electrical side for the power-supply coupling (traction.electrical.pantographs;
  // none without drives or an electrical section).
  const Component& loadComponent() const override { return *this; }
  std::size_t pantographCount() const override;
  double pantographChainage(std::size_t k) const override;
  double pantographPower(std::size_t k) const override { return drives_->pantographPower(k); }
  void setSupplyVoltage(std::size_t k, double volts) override { drives_->setSupplyVoltage(k, volts); }
  void setCollecting(std::size_t k, bool on) override { drives_->setCollecting(k, on); }
  // Σ m v_x + Σ J/r0 ω_spin over the bodies' motion relative to the frames (kg·m/s): what the
  // frames' acceleration keeps at zero.
  double relativeMomentum() const;
  double effectiveMass() const { return effective_mass_; }  // Σ m + Σ J_w/r0² (kg)

 private:
  class WholeTrainSystem;
  // Car end e from the two cars' states at time t (each car's frame from its chainage), with
  // the damper strokes z (damper_count values); writes the state and the stroke rates zdot.
  void evaluateEnd(std::size_t e, double t, const double* qf, const double* vf, const double* qr, const double* vr, const double* z,
                   CarEndState& out, double* zdot) const;
  // The loads of the car's front and rear car ends (null: none) and its traction/braking at t
  // into its external load.
  void applyEndLoads(std::size_t car, double t, const CarEndState* front_end, const CarEndState* rear_end);
  // One Zhai step of the cars of partition g to t_new, tau after the macro step's start (first:
  // the run's very first step).
  void partitionStep(int g, double t_new, double tau, bool first);
  void snapshotBoundaries();
  void pushMonolithicState();  // monolithic: the ODE state → cars (and their evaluations)

  // free motion: the frames' acceleration for the macro step from t (the train's mean
  // acceleration, multibody_train.cpp), each car's frame piece from there; the driver's notch.
  void updateFrameMotion(double t, double h);
  // prescribed with a speed profile: the frames' constant acceleration over the macro step from
  // t such that their speed at its end is the profile's at the lead car's new chainage.
  void prescribeFrameMotion(double t, double h);
  // The line-speed driver's notch target at t (its permitted and target speeds into permitted_, target_).
  double lineSpeedTarget(double t, double speed);
  double relativeForce() const;  // Σ m a_x + Σ J/r0 a_spin relative to the frames (N)

  MultibodyTrainConfig config_;
  const line::Alignment& alignment_;
  bool free_ = false;
  const line::SpeedProfile* profile_ = nullptr;
  double permitted_ = 0, target_ = 0;
  int line_speed_series_ = -1;
  double frame_acceleration_ = 0, notch_ = 0, torque_command_ = 0, effective_mass_ = 0;
  std::unique_ptr<MultibodyDrives> drives_;
  int frame_series_ = -1;
  struct TractionSeries {
    int motor_torque = -1, axle_torque = -1, reference = -1, slip_factor = -1, slip_speed = -1, creep_force = -1, motor_speed = -1, energy = -1;
    int supply = -1, current = -1, contact_loss = -1, reaction = -1, brake = -1, disc_torque = -1, slide_factor = -1, wheelset_slip = -1, voltage = -1;
  } traction_series_;
  std::vector<std::unique_ptr<vehicle::CarModel>> models_;  // one per car type (+ the held car's)
  std::vector<std::unique_ptr<vehicle::Car>> cars_;
  double t0_ = 0;  // the run's start (initialize), the snapshots' reference
  vehicle::SeriesSpringDamper damper_;
  std::vector<double> damper_y_;  // lateral positions of the end dampers
  std::vector<CarEndState> ends_;
  // Per car: [0] its front end's points (the rear car of end i − 1), [1] its rear end's (the
  // front car of end i).
  std::vector<std::array<CarEndPoints, 2>> end_points_;
  // Car-end damper strokes, damper_count per end, Zhai's first-order rule like the cars' own.
  std::vector<double> stroke_, stroke_rate_, stroke_rate_prev_;
  bool has_previous_ = false;
  double t_ = 0;
  long steps_ = 0;
  std::unique_ptr<WholeTrainSystem> whole_;
  std::unique_ptr<OdeIntegrator> ode_;
  struct EndSeries {
    int force = -1, deflection = -1, lateral = -1, yaw_moment = -1, relative_yaw = -1;
  } end_series_;
  std::vector<vehicle::CarSeries> car_series_;
  std::vector<double> row_;
  std::vector<std::exception_ptr> errors_;  // per partition, cyclic step
  // Partition boundary b, between partitions b and b + 1: the states of its two cars and the
  // boundary end's damper strokes at the start of the macro step, from which each side
  // extrapolates the other within the step (Jacobi), and each side's scratch.
  struct Boundary {
    std::size_t front_car = 0, rear_car = 0;
    Vector qf, vf, af, qr, vr, ar;
    std::vector<double> z, zdot;
    Vector ghost_qf, ghost_vf, ghost_qr, ghost_vr;  // the other side's car, extrapolated
    std::vector<double> ghost_z, zdot_scratch;
    CarEndState front_view;  // the boundary end as the front partition sees it
  };
  std::vector<Boundary> boundaries_;
};

}  // namespace hstsim::train
