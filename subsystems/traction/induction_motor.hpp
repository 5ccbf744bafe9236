#pragma once
// Induction motor (squirrel cage) in the dq frame and its indirect rotor-flux-oriented control
// (shared/reference/traction_power.md §4). Amplitude-invariant Clarke transform throughout
// (hence the 3/2 in torque and power). Model code, no state: the states live in the caller's
// vector (see drive.hpp).
#include <complex>

#include "hstsim/core/schema.hpp"

namespace hstsim::traction {

struct InductionMotorParameters {
  int pole_pairs = 2;                 // p
  double stator_resistance = 0.03;    // Ω, R_s
  double rotor_resistance = 0.025;    // Ω, R_r (referred to the stator)
  double magnetizing_inductance = 0.02;   // H, L_m
  double stator_leakage = 6.0e-4;     // H, L_σs
  double rotor_leakage = 6.0e-4;      // H, L_σr
  double flux_reference = 2.0;        // Wb, ψ_r* (amplitude-invariant, peak), held constant (no field weakening)
  double current_bandwidth = 1256.6;  // rad/s, closed-loop bandwidth of the PI current loops

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("pole_pairs", pole_pairs, {"-", "Pole pairs"}, s::atLeast(1));
    v.optional("stator_resistance", stator_resistance, {"ohm", "Stator resistance per phase"}, s::positive());
    v.optional("rotor_resistance", rotor_resistance, {"ohm", "Rotor resistance per phase, referred to the stator"}, s::positive());
    v.optional("magnetizing_inductance", magnetizing_inductance, {"H", "Magnetizing inductance L_m"}, s::positive());
    v.optional("stator_leakage", stator_leakage, {"H", "Stator leakage inductance"}, s::positive());
    v.optional("rotor_leakage", rotor_leakage, {"H", "Rotor leakage inductance"}, s::positive());
    v.optional("flux_reference", flux_reference, {"Wb", "Rotor flux set point (peak, amplitude-invariant dq)"}, s::positive());
    v.optional("current_bandwidth", current_bandwidth, {"rad/s", "Closed-loop bandwidth of the d and q current loops"}, s::positive());
  }
  double Ls() const { return magnetizing_inductance + stator_leakage; }
  double Lr() const { return magnetizing_inductance + rotor_leakage; }
  double sigma() const { return 1.0 - magnetizing_inductance * magnetizing_inductance / (Ls() * Lr()); }
  double Rsigma() const {  // R_s + R_r L_m²/L_r²
    const double k = magnetizing_inductance / Lr();
    return stator_resistance + rotor_resistance * k * k;
  }
};

// Per-phase T equivalent circuit at stator frequency f, phase voltage U (RMS) and slip s.
struct SteadyState {
  double torque;        // N·m
  double current;       // A RMS
  double input_power;   // W (3 phases)
  double output_power;  // W mechanical
  double efficiency;    // -, copper losses only
  double power_factor;  // -
};
SteadyState equivalentCircuit(const InductionMotorParameters& m, double phase_voltage, double frequency, double slip);

// Clarke (amplitude-invariant) and Park transforms.
struct Vec2 {
  double x, y;
};
Vec2 clarke(double a, double b, double c);
void inverseClarke(Vec2 ab, double& a, double& b, double& c);
Vec2 park(Vec2 ab, double angle);         // αβ → dq, d along `angle`
Vec2 inversePark(Vec2 dq, double angle);  // dq → αβ

// dq-frame motor equations in a frame turning at omega_s (electrical rad/s); rotor at
// mechanical speed omega_m. State [i_sd, i_sq, ψ_rd, ψ_rq]; writes its derivative.
void motorDerivative(const InductionMotorParameters& m, const double* x, double u_d, double u_q, double omega_s, double omega_m,
                     double* dx);
double motorTorque(const InductionMotorParameters& m, const double* x);  // (3/2)p(L_m/L_r)(ψ_rd i_sq − ψ_rq i_sd)

// Indirect field-oriented control: set-points, slip and the PI current loops with decoupling.
// State of the controller: the two PI integrators [z_d, z_q].
struct FocOutput {
  double u_d, u_q;    // V, stator voltage in the controller frame
  double omega_s;     // rad/s, electrical frame speed p·ω_m + ω_slip*
  double i_d_ref, i_q_ref;
  double dz_d, dz_q;  // integrator rates
};
FocOutput fieldOrientedControl(const InductionMotorParameters& m, double torque_ref, double omega_m, const double* motor,
                               const double* integrators);
// Magnetised no-load state (ψ_rd = ψ*, i_sd = ψ*/L_m, integrators at their steady values).
void magnetisedState(const InductionMotorParameters& m, double* motor, double* integrators);

}  // namespace hstsim::traction
