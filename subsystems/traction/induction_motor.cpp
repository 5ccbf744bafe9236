#include "subsystems/traction/induction_motor.hpp"

#include <cmath>
#include <numbers>

namespace hstsim::traction {

SteadyState equivalentCircuit(const InductionMotorParameters& m, double u, double f, double s) {
  using C = std::complex<double>;
  const double w = 2.0 * std::numbers::pi * f;
  const C zs(m.stator_resistance, w * m.stator_leakage), zm(0.0, w * m.magnetizing_inductance),
      zr(m.rotor_resistance / s, w * m.rotor_leakage);
  const C is = u / (zs + zm * zr / (zm + zr));
  const C ir = is * zm / (zm + zr);
  const double p_airgap = 3.0 * std::norm(ir) * m.rotor_resistance / s;
  SteadyState r;
  r.torque = p_airgap / (w / m.pole_pairs);
  r.current = std::abs(is);
  r.input_power = 3.0 * (C(u, 0.0) * std::conj(is)).real();
  r.output_power = p_airgap * (1.0 - s);
  r.efficiency = r.output_power / r.input_power;
  r.power_factor = r.input_power / (3.0 * u * r.current);
  return r;
}

Vec2 clarke(double a, double b, double c) {
  return {(2.0 * a - b - c) / 3.0, (b - c) / std::sqrt(3.0)};
}
void inverseClarke(Vec2 v, double& a, double& b, double& c) {
  a = v.x;
  b = -0.5 * v.x + 0.5 * std::sqrt(3.0) * v.y;
  c = -0.5 * v.x - 0.5 * std::sqrt(3.0) * v.y;
}
Vec2 park(Vec2 v, double th) {
  const double c = std::cos(th), s = std::sin(th);
  return {c * v.x + s * v.y, -s * v.x + c * v.y};
}
Vec2 inversePark(Vec2 v, double th) {
  const double c = std::cos(th), s = std::sin(th);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

void motorDerivative(const InductionMotorParameters& m, const double* x, double ud, double uq, double ws, double wm, double* dx) {
  const double lm = m.magnetizing_inductance, lr = m.Lr(), sls = m.sigma() * m.Ls(), rr = m.rotor_resistance;
  const double we = m.pole_pairs * wm;  // electrical rotor speed
  const double a = lm * rr / (lr * lr), b = lm / lr;
  const double id = x[0], iq = x[1], pd = x[2], pq = x[3];
  dx[0] = (ud - m.Rsigma() * id + ws * sls * iq + a * pd + we * b * pq) / sls;
  dx[1] = (uq - m.Rsigma() * iq - ws * sls * id + a * pq - we * b * pd) / sls;
  const double tr = lr / rr;
  dx[2] = (lm * id - pd) / tr + (ws - we) * pq;
  dx[3] = (lm * iq - pq) / tr - (ws - we) * pd;
}

double motorTorque(const InductionMotorParameters& m, const double* x) {
  return 1.5 * m.pole_pairs * (m.magnetizing_inductance / m.Lr()) * (x[2] * x[1] - x[3] * x[0]);
}

FocOutput fieldOrientedControl(const InductionMotorParameters& m, double torque_ref, double wm, const double* x, const double* z) {
  const double lm = m.magnetizing_inductance, lr = m.Lr(), sls = m.sigma() * m.Ls(), rr = m.rotor_resistance;
  const double psi = m.flux_reference;
  FocOutput o;
  o.i_d_ref = psi / lm;
  o.i_q_ref = 2.0 * torque_ref * lr / (3.0 * m.pole_pairs * lm * psi);
  o.omega_s = m.pole_pairs * wm + lm * rr * o.i_q_ref / (lr * psi);
  // PI with pole–zero cancellation of the R_σ–σL_s lag: k_p = σL_s ω_c, k_i = R_σ ω_c; the
  // frame-coupling and back-EMF terms are fed forward (with the reference flux).
  const double kp = sls * m.current_bandwidth, ki = m.Rsigma() * m.current_bandwidth;
  const double ed = o.i_d_ref - x[0], eq = o.i_q_ref - x[1];
  const double we = m.pole_pairs * wm;
  o.u_d = kp * ed + z[0] - o.omega_s * sls * x[1] - lm * rr / (lr * lr) * psi;
  o.u_q = kp * eq + z[1] + o.omega_s * sls * x[0] + we * lm / lr * psi;
  o.dz_d = ki * ed;
  o.dz_q = ki * eq;
  return o;
}

void magnetisedState(const InductionMotorParameters& m, double* x, double* z) {
  const double psi = m.flux_reference, lm = m.magnetizing_inductance, lr = m.Lr();
  x[0] = psi / lm;
  x[1] = 0.0;
  x[2] = psi;
  x[3] = 0.0;
  // Steady d voltage: R_σ i_d − (L_m R_r/L_r²)ψ = R_s i_d; the PI supplies it less the feed-forward.
  z[0] = m.Rsigma() * x[0] - lm * m.rotor_resistance / (lr * lr) * psi + lm * m.rotor_resistance / (lr * lr) * psi;
  z[1] = 0.0;
}

}  // namespace hstsim::traction
