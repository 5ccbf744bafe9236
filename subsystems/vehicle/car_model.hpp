#pragma once
// Rigid multibody car in track-following frames (seed §2.1): every body has 6 DOF
// (x, y, z, roll φ, pitch θ, yaw ψ) relative to its own trajectory frame, which moves at the
// speed V along the centre line of the line (Alignment): origin on the centre line at rail-top
// level at the body's chainage s_i = s_car + x0_i, x along the tangent, y left in the canted track
// plane, z normal to it (up). The equations of motion of each body in its frame,
//   m (q̈ + a_O + ω̇×ρ + ω×(ω×ρ) + 2ω×ρ̇) = F + m g,            ρ = (x, y, h + z)
//   I (θ̈ + ω̇_f) + ω×(I ω) + ω×h_spin = M,                       ω = θ̇ + ω_f
// carry the frame's acceleration a_O = V²κ (0, cosφ, sinφ) + V² z'' (0, −sinφ, cosφ)
// (centripetal and vertical-curve terms; φ the cant angle; plus dV/dt along x when the speed
// changes, the ramp-down), its angular velocity
// ω_f = V (−φ', −κ sinφ − z'', κ cosφ) (the cant rolls the frame by −φ about x) and ω̇_f = (0, 0, V² κ' cosφ), gravity
// g = (−g·grade, g sinφ, −g cosφ) in the frame, and for the wheelsets the gyroscopic moment of
// the spin h_spin = I_yy (V/r0) about the axle. κ' is piecewise constant on clothoids and φ'' is
// zero inside every element (Alignment's linear ramps), so those derivatives are exact inside
// elements; the kinks at element ends are the alignment's own.
//
// Suspension elements connect points of two bodies. Each body's frame is placed relative to the
// carbody's frame exactly from the line geometry (offset e_i, small relative rotation Δθ_i: the
// versine and the relative yaw of the bogies on a curve, their relative roll on a cant ramp), and
// the points move with the bodies to first order: u = e_i + Δθ_i×(h_i ẑ + P) + q_i + θ_i×P. The
// deflection d = u_upper − u_lower and its rate give the element's force along the carbody
// frame's axes; the force is turned into each body's frame (−Δθ_i×F) and its moment taken about
// the body's CoG with the rotated attachment (P + θ×P)×F, which carries the geometric stiffness
// of the preloads (the air springs' and coil springs' static load). A wheelset's pitch DOF is its
// spin perturbation about the axle; the axleboxes do not rotate with it, so its attachments see
// only its roll and yaw.
//
// Static preloads: the reference configuration q = 0 is the static equilibrium on straight level
// track. The vertical static forces of every element with vertical stiffness and of every wheel
// are found by linear statics (vertical, roll and pitch of each body under gravity, the contact a
// stiff vertical spring per wheel) and applied as constant preloads; each wheel's Hertz approach
// under its static load is part of the contact reference (WheelsetMotion::static_approach).
//
// A flexible carbody (flexible_carbody.hpp) adds its modal coordinates after the bodies' DOFs:
// the carbody's attachment points move with them and the suspension forces load them.
//
// The model holds no state (one model per car type, shared by every car of that type); the
// state and a workspace live with each car.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "subsystems/line/alignment.hpp"
#include "subsystems/line/track_irregularity.hpp"
#include "subsystems/vehicle/car_type_config.hpp"
#include "subsystems/vehicle/flexible_carbody.hpp"
#include "subsystems/vehicle/track_frame.hpp"
#include "subsystems/vehicle/wheel_rail_interface.hpp"

namespace hstsim::vehicle {

constexpr double kGravity = 9.81;  // m/s², standard value used throughout the project's load cases

struct CarBody {
  std::string name;
  bool wheelset = false;
  double mass = 0;
  Vec3 inertia{};   // Ixx, Iyy, Izz
  double x0 = 0;    // m, CoG ahead of the car centre
  double height = 0;  // m, CoG above the rail top
};

struct PlacedElement {
  std::string name;            // e.g. "primary.coil_spring@ws1_left"
  int lower = -1, upper = -1;  // body indices
  Vec3 p_lower{}, p_upper{};   // attachment points relative to each body's CoG, body axes, m
  SuspensionElementConfig law;  // type, axis and force law
  int state = -1;              // internal state index (series damper stroke, air-spring reservoir), −1: none
  double preload = 0;          // N, static vertical force on the upper body (set by CarModel)
  int flex_lower = -1, flex_upper = -1;  // point of the flexible carbody at that end, −1: rigid attachment
};

// The bodies and placed elements of one car type (or of any rigid multibody with at least one
// wheelset, e.g. a lone wheelset for validation).
struct CarDescription {
  std::string name;
  std::vector<CarBody> bodies;
  std::vector<PlacedElement> elements;
  double floor_height = 1.3;          // m, floor points over the bogie centres
  double carbody_length = 0, carbody_width = 0, carbody_height = 0;  // m, the drawn box (0 = not given)
  std::vector<double> floor_points;   // m, x of the floor points relative to the car centre
  int carbody = 0;                    // index of the body whose frame is the car's reference frame
  // Flexible carbody (flexible_carbody.hpp): its modal coordinates follow the bodies' 6 DOF each
  // in q, v, a; the elements' flex_lower/flex_upper name their points on it.
  std::optional<FlexibleCarbody> flexible;
};

// The standard car: carbody, two bogie frames and four wheelsets, suspension mirrored from the
// library description (car_type_config.hpp). Throws InputError with the key path for bad input.
CarDescription describeCar(const CarTypeConfig& config, const std::string& key = "car");

// Places the modal data on the carbody of d and finds the point of every carbody attachment
// and floor point (within the file's tolerance). Throws InputError at key.flexible_carbody
// when one is missing, or when an anti-roll bar attaches at a point without rotations.
void attachFlexibleCarbody(CarDescription& d, const FlexibleCarbodyConfig& modes, const std::string& key);

// The car runs at the prescribed constant speed: the longitudinal DOF of the reference body (the
// carbody) is held — the traction, or the neighbouring cars through the couplers, supply the
// force, which CarWorkspace::holding_force reports; the other bodies follow it elastically
// through the suspension. Without that, any net longitudinal creep (curving, grades) would let
// the car drift along its frame.
struct CarOptions {
  // The wheelsets' pitch DOF is their spin perturbation about V/r0, driven by the longitudinal
  // creep moments (free-rolling wheels). false: locked at Ω = V/r0, so a net longitudinal creep
  // (e.g. the mean rolling radius of a wheelset shifted on a curve) acts as traction or braking.
  bool wheelset_spin = true;
  // true: the carbody's longitudinal DOF is held at the prescribed speed (one car on its own).
  // false: it is free, driven by the forces on the carbody — in a train, the car-end
  // connections to its neighbours (subsystems/train), where one car is held.
  bool hold_carbody_longitudinal = true;
  // m/s: the speed at which the static state is found (the run's speed at t0). The rolling
  // wheels' spin creep forces lean on the rails (≈ 11 N per wheel of the CRH380A-like car at the
  // contact angle of the centred S1002/UIC60 wheelset), so at speed each wheel's normal contact
  // carries its static load less that share, and the car starts in vertical balance.
  double static_speed = 0;
  // true: the axlebox bearings pass no moment about the axle, so the suspension forces' moments
  // about y do not act on a wheelset's spin: the axleboxes (not modelled as bodies) take them and
  // hand them to the bogie frame they hang on. false keeps the earlier model, in which they act
  // on the spin: e.g. the axlebox-arm node, 16 mm above the
  // axle, carrying a motored wheelset's 9 kN of traction would brake its spin by 150 N·m (3 % of
  // the drive's torque). Set by the multibody train with free longitudinal motion (the drives);
  // the prescribed-speed runs keep false, so their results stay bitwise as validated (the
  // longitudinal arm forces of a free-rolling wheelset are small there).
  bool bearings_free_spin = false;
};

// Load on one body from outside the car (the car-end connections of a train): force (3) and
// moment about the CoG (3), in the body's own frame axes.
using BodyLoad = std::array<double, 6>;

// Per-car evaluation results and scratch (no allocation after construction).
struct CarWorkspace {
  // Each body's track frame (track_frame.hpp) and its placement relative to the carbody's.
  struct Frame : TrackFrame {
    Vec3 e{}, de{};         // frame origin offset (minus the nominal x0) in the carbody frame, and its rate
    Vec3 dtheta{}, ddtheta{};  // small rotation relative to the carbody frame and its rate
  };
  std::vector<Frame> frames;
  std::vector<std::array<double, 6>> suspension_load;  // per body: force (3) and moment (3) from the suspension and the external loads, own axes
  std::vector<WheelsetForces> contact;                 // per wheelset
  std::vector<WheelsetMotion> motion;                  // per wheelset (as handed to the contact)
  std::vector<double> element_force;                   // per element: force along its axis (1-D), vertical (spring_damper, air_spring) or moment (anti_roll_bar)
  std::vector<double> modal_force;                     // per carbody mode: generalised suspension force Σ Φ_k·F (static part removed)
  double holding_force = 0;                            // N: longitudinal force holding the carbody at the prescribed speed (0 when free)
};

class CarModel {
 public:
  CarModel(CarDescription description, const WheelRailContactModel& contact, CarOptions options = {});

  const CarDescription& description() const { return d_; }
  int bodyCount() const { return static_cast<int>(d_.bodies.size()); }
  // 6 per body, then the flexible carbody's modal coordinates.
  int dofCount() const { return 6 * bodyCount() + modeCount(); }
  int modeCount() const { return d_.flexible ? d_.flexible->modeCount() : 0; }
  int internalCount() const { return internal_; }
  const std::vector<int>& wheelsets() const { return wheelsets_; }  // body indices
  double staticWheelLoad(int wheelset, int side) const { return static_load_[2 * wheelset + side]; }
  double totalMass() const;
  const WheelRailContactModel& contact() const { return contact_; }
  const CarOptions& options() const { return options_; }
  CarWorkspace makeWorkspace() const;

  // Accelerations a (dofCount) and internal-state rates zdot at time t for the car whose centre
  // is at chainage `chainage` moving at `speed` with the rate of speed `acceleration` (dV/dt:
  // the frames' tangential acceleration; 0 at constant speed), from q, v (dofCount) and z.
  // rail_input: 2 per wheelset (left, right), added to the irregularity (flexible track; zeros on
  // rigid track). irregularity may be null; it is scaled by irregularity_scale (its fade-in,
  // with the slope d(scale)/ds along the line). external: null or one load per body, added to
  // the suspension's; external_modal: null or one generalised force per carbody mode (Σ Φ_k(P)·F
  // of loads from outside the car at carbody points P), added to the modal forces;
  // friction_scale: null or one factor on the contact's friction per wheelset. Throws
  // std::runtime_error from the contact.
  void evaluate(const line::Alignment& alignment, const line::TrackIrregularity* irregularity, double chainage, double speed,
                double acceleration, const RailMotion* rail_input, const double* q, const double* v, const double* z, double* a, double* zdot,
                CarWorkspace& ws, double irregularity_scale = 1.0, double irregularity_scale_slope = 0.0,
                const BodyLoad* external = nullptr, const double* external_modal = nullptr, const double* friction_scale = nullptr) const;

 private:
  void computeStatics();
  CarDescription d_;
  const WheelRailContactModel& contact_;
  CarOptions options_;
  int internal_ = 0;
  std::vector<int> wheelsets_;
  std::vector<double> static_load_, static_approach_;
  std::vector<double> static_modal_force_;  // Q_k,static: the preloads projected on the modes
};

}  // namespace hstsim::vehicle
