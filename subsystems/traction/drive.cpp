#include "subsystems/traction/drive.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hstsim::traction {

double torqueRipple(const std::vector<RippleComponent>& ripple, double t, double stator_angle) {
  double r = 0.0;
  for (const RippleComponent& c : ripple)
    r += c.amplitude * std::sin((c.stator_order > 0 ? c.stator_order * stator_angle : 2.0 * std::numbers::pi * c.frequency * t) + c.phase);
  return r;
}

double statorSpeed(const InductionMotorParameters& m, double motor_speed, double torque) {
  const double p = m.pole_pairs, psi = m.flux_reference;
  return p * motor_speed + 2.0 * torque * m.rotor_resistance / (3.0 * p * psi * psi);
}

double wrapAngle(double angle) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  return angle - kTwoPi * std::floor(angle / kTwoPi);
}

void driveInitialState(const DriveConfig& c, double v, double* y) {
  std::fill(y, y + kStride, 0.0);
  const double w = v / c.wheel_radius;
  y[kWheel1Speed] = y[kWheel2Speed] = w;
  y[kMotorSpeed] = c.gear_ratio * w;
  y[kSlipFactor] = 1.0;
  if (c.motor_model == MotorModel::kInductionFoc) magnetisedState(c.motor, y + kCurrentD, y + kIntegratorD);
}

void driveDerivative(const DriveConfig& c, const AdhesionConfig& a, const double* y, const DriveInputs& in, double* dy,
                     DriveOutputs& o) {
  std::fill(dy, dy + kStride, 0.0);
  const double r = c.wheel_radius, i = c.gear_ratio;
  const double wm = y[kMotorSpeed], w1 = y[kWheel1Speed], w2 = y[kWheel2Speed];
  // Anti-slip / anti-skid: the larger slip speed of the two wheels against the set point.
  o.slip_speed[0] = w1 * r - in.speed;
  o.slip_speed[1] = w2 * r - in.speed;
  const double slip = std::max(std::abs(o.slip_speed[0]), std::abs(o.slip_speed[1]));
  const double k = y[kSlipFactor];
  const AntiSlipConfig& as = c.anti_slip;
  if (as.enabled) {
    if (slip > as.slip_speed)
      dy[kSlipFactor] = k > 0.0 ? -as.cut_rate * (slip - as.slip_speed) / as.slip_speed : 0.0;
    else
      dy[kSlipFactor] = k < 1.0 ? as.ramp_rate : 0.0;
  }
  const double command = (as.enabled ? k : 1.0) * in.torque_command;

  // Motor.
  if (c.motor_model == MotorModel::kTorqueSource) {
    o.motor_torque = y[kTorque];
    dy[kTorque] = (command - y[kTorque]) / c.torque_time_constant;
    o.electrical_power = o.motor_torque * wm;
    dy[kStatorAngle] = statorSpeed(c.motor, wm, o.motor_torque);
  } else {
    const FocOutput f = fieldOrientedControl(c.motor, command, wm, y + kCurrentD, y + kIntegratorD);
    motorDerivative(c.motor, y + kCurrentD, f.u_d, f.u_q, f.omega_s, wm, dy + kCurrentD);
    dy[kIntegratorD] = f.dz_d;
    dy[kIntegratorQ] = f.dz_q;
    o.motor_torque = motorTorque(c.motor, y + kCurrentD);
    o.electrical_power = 1.5 * (f.u_d * y[kCurrentD] + f.u_q * y[kCurrentQ]);
    dy[kStatorAngle] = f.omega_s;
  }
  // Ripple on the air-gap torque (the harmonics the averaged models leave out, §5).
  o.motor_torque *= 1.0 + in.torque_ripple;
  o.reaction_torque = -o.motor_torque;

  // Coupling, gear (rigid mesh; efficiency by the direction of power flow), wheelset.
  const double rel = wm - i * w1;
  const double tc = c.coupling_stiffness * y[kCouplingTwist] + c.coupling_damping * rel;
  o.coupling_torque = tc;
  const double pinion_power = tc * i * w1;
  const double t_axle = pinion_power >= 0.0 ? i * tc * c.gear_efficiency : i * tc / c.gear_efficiency;
  const double tw = w1 - w2;
  const double tt = c.axle_stiffness * y[kAxleTwist] + c.axle_damping * tw;
  for (int j = 0; j < 2; ++j) o.creep_force[j] = in.normal_load * slipCurve(o.slip_speed[j], in.mu_max, a.k);
  dy[kCouplingTwist] = rel;
  dy[kMotorSpeed] = (o.motor_torque - tc) / c.rotor_inertia;
  dy[kAxleTwist] = tw;
  // Disc brake torques, opposing each wheel's spin.
  const double tb1 = 0.5 * in.brake_force * r * std::clamp(w1 * r / in.brake_speed, -1.0, 1.0);
  const double tb2 = 0.5 * in.brake_force * r * std::clamp(w2 * r / in.brake_speed, -1.0, 1.0);
  o.brake_power = tb1 * w1 + tb2 * w2;
  dy[kWheel1Speed] = (t_axle - tt - o.creep_force[0] * r - tb1) / (c.wheel_inertia + c.gear_inertia);
  dy[kWheel2Speed] = (tt - o.creep_force[1] * r - tb2) / c.wheel_inertia;

  o.force = o.creep_force[0] + o.creep_force[1];
  o.airgap_power = o.motor_torque * wm;
  o.gear_loss = pinion_power - t_axle * w1;
  o.coupling_loss = c.coupling_damping * rel * rel;
  o.axle_loss = c.axle_damping * tw * tw;
  o.slip_loss = o.creep_force[0] * o.slip_speed[0] + o.creep_force[1] * o.slip_speed[1];
}

double driveStoredEnergy(const DriveConfig& c, const double* y) {
  const double wm = y[kMotorSpeed], w1 = y[kWheel1Speed], w2 = y[kWheel2Speed];
  return 0.5 * (c.rotor_inertia * wm * wm + (c.wheel_inertia + c.gear_inertia) * w1 * w1 + c.wheel_inertia * w2 * w2 +
                c.coupling_stiffness * y[kCouplingTwist] * y[kCouplingTwist] + c.axle_stiffness * y[kAxleTwist] * y[kAxleTwist]);
}

void driveClamp(double* y) {
  y[kSlipFactor] = std::clamp(y[kSlipFactor], 0.0, 1.0);
  y[kStatorAngle] = wrapAngle(y[kStatorAngle]);
}

double axleTorsionFrequency(const DriveConfig& c) {
  return std::sqrt(c.axle_stiffness * (1.0 / (c.wheel_inertia + c.gear_inertia) + 1.0 / c.wheel_inertia));
}

}  // namespace hstsim::traction
