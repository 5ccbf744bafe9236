#include "subsystems/traction/mounted_drive.hpp"

#include <algorithm>
#include <cmath>

namespace hstsim::traction {

void mountedDriveInitialState(const DriveConfig& c, double wheelset_speed, double* y) {
  std::fill(y, y + kMountedStride, 0.0);
  y[kMountedMotorSpeed] = c.gear_ratio * wheelset_speed;
  y[kMountedSlipFactor] = 1.0;
  if (c.motor_model == MotorModel::kInductionFoc) magnetisedState(c.motor, y + kMountedCurrentD, y + kMountedIntegratorD);
}

void mountedDriveDerivative(const DriveConfig& c, const double* y, const MountedDriveInputs& in, double* dy, MountedDriveOutputs& o) {
  const double i = c.gear_ratio, wm = y[kMountedMotorSpeed], ww = in.wheelset_speed;
  if (dy) std::fill(dy, dy + kMountedStride, 0.0);
  // Anti-slip / anti-skid on the wheelset's slip (drive.hpp's law).
  const AntiSlipConfig& as = c.anti_slip;
  const double k = y[kMountedSlipFactor], slip = std::abs(in.slip_speed);
  if (dy && as.enabled) {
    if (slip > as.slip_speed)
      dy[kMountedSlipFactor] = k > 0.0 ? -as.cut_rate * (slip - as.slip_speed) / as.slip_speed : 0.0;
    else
      dy[kMountedSlipFactor] = k < 1.0 ? as.ramp_rate : 0.0;
  }
  o.torque_reference = (as.enabled ? k : 1.0) * in.torque_command;
  if (c.motor_model == MotorModel::kTorqueSource) {
    o.motor_torque = y[kMountedTorque];
    if (dy) dy[kMountedTorque] = (o.torque_reference - y[kMountedTorque]) / c.torque_time_constant;
    o.electrical_power = o.motor_torque * wm;
    if (dy) dy[kMountedStatorAngle] = statorSpeed(c.motor, wm, o.motor_torque);
  } else {
    const FocOutput f = fieldOrientedControl(c.motor, o.torque_reference, wm, y + kMountedCurrentD, y + kMountedIntegratorD);
    if (dy) {
      motorDerivative(c.motor, y + kMountedCurrentD, f.u_d, f.u_q, f.omega_s, wm, dy + kMountedCurrentD);
      dy[kMountedIntegratorD] = f.dz_d;
      dy[kMountedIntegratorQ] = f.dz_q;
      dy[kMountedStatorAngle] = f.omega_s;
    }
    o.motor_torque = motorTorque(c.motor, y + kMountedCurrentD);
    o.electrical_power = 1.5 * (f.u_d * y[kMountedCurrentD] + f.u_q * y[kMountedCurrentQ]);
  }
  // Ripple from what the averaged motor models leave out (the inverter's and the 4QC's
  // harmonics, §5): on the air-gap torque, so the rotor, the coupling and the energy see it.
  o.motor_torque *= 1.0 + in.torque_ripple;
  // Coupling and gear (rigid mesh; the efficiency by the direction of the power flow, so the
  // loss is ≥ 0 both ways).
  const double rel = wm - i * ww;
  const double tc = c.coupling_stiffness * y[kMountedCouplingTwist] + c.coupling_damping * rel;
  const double pinion_power = tc * i * ww;
  o.coupling_torque = tc;
  o.axle_torque = pinion_power >= 0.0 ? i * tc * c.gear_efficiency : i * tc / c.gear_efficiency;
  o.airgap_power = o.motor_torque * wm;
  o.gear_loss = pinion_power - o.axle_torque * ww;
  o.coupling_loss = c.coupling_damping * rel * rel;
  o.reaction_torque = -(o.axle_torque + (o.motor_torque - tc));
  if (dy) {
    dy[kMountedCouplingTwist] = rel;
    dy[kMountedMotorSpeed] = (o.motor_torque - tc) / c.rotor_inertia;
  }
}

double mountedDriveStoredEnergy(const DriveConfig& c, const double* y) {
  const double wm = y[kMountedMotorSpeed], phi = y[kMountedCouplingTwist];
  return 0.5 * (c.rotor_inertia * wm * wm + c.coupling_stiffness * phi * phi);
}

}  // namespace hstsim::traction
