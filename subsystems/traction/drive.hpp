#pragma once
// One motored axle: motor (torque source or dq induction motor under indirect FOC), flexible
// coupling, one-stage gearbox with its efficiency, wheelset with axle torsion between its two
// wheels, the wheels' creep forces from the slip speed (adhesion.hpp) and the per-axle
// anti-slip / anti-skid controller (shared/reference/traction_power.md §4, §6, §7).
//
// Model code without state: the drive's states are a slice of the user's ODE state vector
// (kStride doubles per axle, laid out as the k… offsets below); derivative() writes their
// rates and reports the forces and powers the user needs (car force, energy balance).
#include <cstddef>
#include <vector>

#include "hstsim/core/schema.hpp"
#include "subsystems/traction/adhesion.hpp"
#include "subsystems/traction/induction_motor.hpp"

namespace hstsim::traction {

enum class MotorModel { kTorqueSource, kInductionFoc };

struct AntiSlipConfig {
  bool enabled = true;
  double slip_speed = 0.4;   // m/s, Δv set point [chosen: 1.4 km/h, inside §7's 1–3 km/h]
  double cut_rate = 20.0;    // 1/s, rate of the torque cut per unit relative excess slip (Δv − Δv_set)/Δv_set
  double ramp_rate = 0.5;    // 1/s, rate at which the torque factor returns to 1 below the set point

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("enabled", enabled, {"-", "Anti-slip / anti-skid control on every motored axle"});
    v.optional("slip_speed", slip_speed, {"m/s", "Slip-speed set point (wheel circumferential speed minus train speed)"}, s::positive());
    v.optional("cut_rate", cut_rate, {"1/s", "Torque-factor cut rate per unit relative slip excess"}, s::positive());
    v.optional("ramp_rate", ramp_rate, {"1/s", "Torque-factor ramp-back rate below the set point"}, s::positive());
  }
};

// One component of the motors' torque ripple (traction_power.md §5, the MBS form
// T_e(t) = T_avg [1 + Σ a_k sin φ_k(t)]), a harmonic the averaged motor models do not produce:
// either at a fixed frequency, φ = 2π f t + φ0 (the 100 Hz beat of the single-phase 4QC's
// DC-link ripple), or at a multiple n of the stator frequency, φ = n θ_s + φ0 (the inverter's
// 6k-th harmonics), θ_s the stator angle integrated from θ̇_s = ω_s = p ω_m + ω_slip — so the
// harmonic follows the speed, and its phase runs on without a jump when ω_s changes.
struct RippleComponent {
  double frequency = 0.0;  // Hz (0: a stator-frequency harmonic)
  int stator_order = 0;    // -, n (0: a fixed frequency)
  double amplitude = 0.0;  // -, share of the air-gap torque
  double phase = 0.0;      // rad, φ0

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("frequency", frequency, {"Hz", "Fixed frequency of the ripple component (e.g. the 4QC's 100 Hz beat); or give stator_order"}, s::nonNegative());
    v.optional("stator_order", stator_order, {"-", "Multiple of the motor's stator electrical frequency (e.g. 6, 12: the inverter's harmonics); or give frequency"}, s::atLeast(0));
    v.required("amplitude", amplitude, {"-", "Amplitude as a share of the air-gap torque"}, s::between(0.0, 1.0));
    v.optional("phase", phase, {"rad", "Phase at t = 0 (fixed frequency) or at a stator angle of 0"});
    v.check((frequency > 0.0) != (stator_order > 0), "frequency", "give either frequency (Hz) or stator_order (a multiple of the stator frequency), one of them");
  }
};
// Σ a_k sin φ_k at time t and stator angle θ_s (rad, electrical).
double torqueRipple(const std::vector<RippleComponent>& ripple, double t, double stator_angle);
// ω_s = p ω_m + ω_slip (electrical rad/s) of a motor at torque T: indirect FOC's slip at its flux
// set point, ω_slip = 2 T R_r/(3 p ψ*²) (what it sets in the steady state; the dq model uses
// its controller's own frame speed instead).
double statorSpeed(const InductionMotorParameters& m, double motor_speed, double torque);
// The stator angle kept in [0, 2π) (the ripple's harmonics are whole multiples of it).
double wrapAngle(double angle);

struct DriveConfig {
  MotorModel motor_model = MotorModel::kTorqueSource;
  double torque_time_constant = 0.01;   // s, first-order lag of the torque source [recall: 5–20 ms]
  double rotor_inertia = 5.0;           // kg·m², J_m
  double coupling_stiffness = 2.0e5;    // N·m/rad, k_c
  double coupling_damping = 100.0;      // N·m·s/rad, c_c
  double gear_ratio = 2.379;            // -, i = motor speed / wheel speed
  double gear_efficiency = 0.975;       // -
  double gear_inertia = 5.0;            // kg·m², gear wheel + pinion (i² J_p) on the axle next to wheel 1
  double wheel_radius = 0.43;           // m
  double wheel_inertia = 38.0;          // kg·m², each wheel with its half axle
  double axle_stiffness = 8.4e6;        // N·m/rad, k_t
  double axle_damping = 200.0;          // N·m·s/rad, c_t
  InductionMotorParameters motor;
  AntiSlipConfig anti_slip;

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.choice("motor_model", motor_model, {{"torque_source", MotorModel::kTorqueSource}, {"induction_foc", MotorModel::kInductionFoc}},
             {"-", "torque_source: first-order lag on the commanded torque; induction_foc: dq induction motor under indirect FOC"});
    v.optional("torque_time_constant", torque_time_constant, {"s", "Time constant of the torque-source lag"}, s::positive());
    v.optional("rotor_inertia", rotor_inertia, {"kg*m^2", "Motor rotor inertia"}, s::positive());
    v.optional("coupling_stiffness", coupling_stiffness, {"N*m/rad", "Torsional stiffness of the flexible coupling"}, s::positive());
    v.optional("coupling_damping", coupling_damping, {"N*m*s/rad", "Torsional damping of the flexible coupling"}, s::nonNegative());
    v.optional("gear_ratio", gear_ratio, {"-", "Gear ratio (motor speed / wheelset speed)"}, s::positive());
    v.optional("gear_efficiency", gear_efficiency, {"-", "Gearbox efficiency (each direction of power flow)"}, s::Range{0.0, 1.0, true, false});
    v.optional("gear_inertia", gear_inertia, {"kg*m^2", "Gear wheel and reflected pinion inertia on the axle"}, s::nonNegative());
    v.optional("wheel_radius", wheel_radius, {"m", "Wheel rolling radius"}, s::positive());
    v.optional("wheel_inertia", wheel_inertia, {"kg*m^2", "Spin inertia of each wheel with its half of the axle"}, s::positive());
    v.optional("axle_stiffness", axle_stiffness, {"N*m/rad", "Torsional stiffness of the axle between its wheels"}, s::positive());
    v.optional("axle_damping", axle_damping, {"N*m*s/rad", "Torsional damping of the axle"}, s::nonNegative());
    v.section("motor", motor, {"", "Induction motor and FOC parameters (induction_foc)"});
    v.section("anti_slip", anti_slip, {"", "Per-axle anti-slip / anti-skid controller"});
  }
};

// State offsets within one axle's slice.
enum DriveIndex : std::size_t {
  kCouplingTwist = 0,  // θ_m − i θ_1, rad
  kMotorSpeed,         // ω_m, rad/s
  kAxleTwist,          // θ_1 − θ_2, rad
  kWheel1Speed,        // ω_1 (gear side), rad/s
  kWheel2Speed,        // ω_2
  kSlipFactor,         // anti-slip torque factor in [0, 1]
  kTorque,             // torque-source output, N·m
  kCurrentD,           // dq: i_sd, i_sq, ψ_rd, ψ_rq, PI integrators z_d, z_q
  kCurrentQ,
  kFluxD,
  kFluxQ,
  kIntegratorD,
  kIntegratorQ,
  kStatorAngle,        // θ_s, electrical rad, the torque ripple's stator-frequency phase
  kStride
};

struct DriveInputs {
  double speed;           // m/s, the car's
  double normal_load;     // N per wheel
  double mu_max;          // -, maximum adhesion at this wheelset (Curtius–Kniffler × chainage scale)
  double torque_command;  // N·m at the motor before the anti-slip factor
  double brake_force = 0.0;   // N at the rail, pneumatic disc brake of this axle (≥ 0), half on each wheel's disc
  double brake_speed = 0.05;  // m/s, the disc torque is ramped over ±this circumferential speed (no reversal at rest)
  double torque_ripple = 0.0; // -, relative ripple of the air-gap torque now (torqueRipple)
};

struct DriveOutputs {
  double motor_torque;     // T_e, N·m
  double coupling_torque;  // N·m
  double reaction_torque;  // N·m on the bogie frame at the motor mount (stator reaction, −T_e)
  double force;            // N, creep forces of both wheels along the track (on the car)
  double slip_speed[2];    // m/s, ω_j r − v
  double creep_force[2];   // N
  double airgap_power;     // W, T_e ω_m
  double gear_loss, coupling_loss, axle_loss, slip_loss;  // W, all ≥ 0
  double brake_power;      // W dissipated in the discs (≥ 0)
  double electrical_power; // W, dq: (3/2)(u_d i_d + u_q i_q) at the terminals; torque source: T_e ω_m
};

// Initial state at speed v (all rotating at rolling speed, untwisted); the dq motor magnetised.
void driveInitialState(const DriveConfig& c, double speed, double* y);
// Rates of one axle's states and what it delivers.
void driveDerivative(const DriveConfig& c, const AdhesionConfig& adhesion, const double* y, const DriveInputs& in, double* dy,
                     DriveOutputs& out);
// Rotational kinetic and elastic energy of one axle (J).
double driveStoredEnergy(const DriveConfig& c, const double* y);
// Keeps the bounded states inside their range after a step (anti-slip factor in [0, 1], stator
// angle in [0, 2π)).
void driveClamp(double* y);

// The two-disc closed form of the axle torsion, √(k_t(1/J1 + 1/J2)) (rad/s), with wheel 1
// carrying the gear (J1 = J_w + J_gear; the motor side decoupled).
double axleTorsionFrequency(const DriveConfig& c);

}  // namespace hstsim::traction
