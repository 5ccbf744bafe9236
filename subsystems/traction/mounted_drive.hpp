#pragma once
// A drive on a wheelset that belongs to someone else's multibody model (the multibody train's
// cars, subsystems/train): motor (torque source or dq induction motor under indirect FOC),
// flexible coupling and one-stage gearbox with its efficiency, and the per-axle anti-slip
// controller — the part of drive.hpp ahead of the wheels. The wheelset's spin, its creep forces
// and its axle-load transfer belong to the car model: the drive reads the wheelset's spin and
// slip and returns the torque on the axle (and its reaction on the bogie frame, the motor and
// gearbox being mounted on it: shared/reference/traction_power.md §6).
//
// Model code without state: one axle's states are kMountedStride doubles of the user's vector.
#include <cstddef>

#include "subsystems/traction/drive.hpp"

namespace hstsim::traction {

enum MountedIndex : std::size_t {
  kMountedCouplingTwist = 0,  // θ_m − i θ_w, rad
  kMountedMotorSpeed,         // ω_m, rad/s
  kMountedSlipFactor,         // anti-slip torque factor in [0, 1]
  kMountedTorque,             // torque-source output, N·m
  kMountedCurrentD,           // dq: i_sd, i_sq, ψ_rd, ψ_rq, PI integrators z_d, z_q
  kMountedCurrentQ,
  kMountedFluxD,
  kMountedFluxQ,
  kMountedIntegratorD,
  kMountedIntegratorQ,
  kMountedStatorAngle,        // θ_s, electrical rad in [0, 2π): the phase of the stator-frequency ripple
  kMountedStride
};

struct MountedDriveInputs {
  double wheelset_speed;  // ω_w, rad/s, the wheelset's absolute spin (+ rolling forward)
  double slip_speed;      // m/s, the wheelset's circumferential speed minus its speed over the rail (the controller's measure)
  double torque_command;  // N·m at the motor before the anti-slip factor
  double torque_ripple = 0.0;  // -, relative ripple of the air-gap torque now (torqueRipple: fixed frequencies and stator harmonics, traction_power.md §5)
};

struct MountedDriveOutputs {
  double motor_torque;     // T_e, N·m
  double coupling_torque;  // T_c, N·m
  double axle_torque;      // N·m on the wheelset (+ driving it forward)
  // N·m on the bogie frame: what stator and gear housing take, −(T_axle + J_m ω̇_m) — the drive
  // unit's balance with its rotor's spin-up (the pinion's inertia is in neither).
  double reaction_torque;
  double airgap_power;     // W, T_e ω_m
  double gear_loss, coupling_loss;  // W, ≥ 0
  double electrical_power; // W, dq: (3/2)(u_d i_d + u_q i_q); torque source: T_e ω_m
  double torque_reference; // N·m, the command after the anti-slip factor
};

// At rest relative to a wheelset spinning at wheelset_speed: untwisted, torque 0, factor 1; the
// dq motor magnetised.
void mountedDriveInitialState(const DriveConfig& c, double wheelset_speed, double* y);
// The torques at state y (they depend on y and the wheelset's spin only), and, with dy, the rates.
void mountedDriveDerivative(const DriveConfig& c, const double* y, const MountedDriveInputs& in, double* dy, MountedDriveOutputs& out);
// ½ J_m ω_m² + ½ k_c φ² (J).
double mountedDriveStoredEnergy(const DriveConfig& c, const double* y);

}  // namespace hstsim::traction
