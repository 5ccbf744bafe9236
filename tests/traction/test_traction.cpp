// Traction: effort envelope (§2 table, the min() trap), Davis resistance (§3), induction motor
// (MSL test machine; dq steady state against the equivalent circuit; FOC), Clarke/Park, adhesion
// (Curtius–Kniffler, slip-curve peak), axle torsion against the two-disc closed form, voltage
// limits with hysteresis, DC-link hold-up, and the longitudinal train with drives: energy
// balance, anti-slip on a low-adhesion section, brake blending (shared/reference/traction_power.md §12).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "subsystems/traction/adhesion.hpp"
#include "subsystems/traction/drive.hpp"
#include "subsystems/traction/effort.hpp"
#include "subsystems/traction/induction_motor.hpp"
#include "subsystems/train/longitudinal_train.hpp"

using namespace hstsim;
using namespace hstsim::traction;

namespace {

// §2 CRH380AL envelope, N and m/s.
EffortEnvelope crh380al() {
  EffortEnvelope e;
  e.pieces = {{13.89, 520e3, 0.0, 0.0}, {41.70, 555.0e3, -2.52e3, 0.0}, {46.38, 728.194e3, -6673.7, 0.0}, {INFINITY, 0.0, 0.0, 19418.1e3}};
  return e;
}

// The MSL AIM_SquirrelCage test machine (§4).
InductionMotorParameters msl() {
  InductionMotorParameters m;
  const double w = 2.0 * std::numbers::pi * 50.0;
  m.pole_pairs = 2;
  m.stator_resistance = 0.03;
  m.rotor_resistance = 0.04;
  m.magnetizing_inductance = 3.0 * std::sqrt(1.0 - 0.0667) / w;
  m.stator_leakage = m.rotor_leakage = 3.0 / w - m.magnetizing_inductance;
  m.flux_reference = 0.4;
  m.current_bandwidth = 2.0 * std::numbers::pi * 200.0;
  return m;
}

template <class F>
void rk4(std::vector<double>& y, double h, F&& f) {
  const std::size_t n = y.size();
  std::vector<double> k1(n), k2(n), k3(n), k4(n), t(n);
  f(y, k1);
  for (std::size_t i = 0; i < n; ++i) t[i] = y[i] + 0.5 * h * k1[i];
  f(t, k2);
  for (std::size_t i = 0; i < n; ++i) t[i] = y[i] + 0.5 * h * k2[i];
  f(t, k3);
  for (std::size_t i = 0; i < n; ++i) t[i] = y[i] + h * k3[i];
  f(t, k4);
  for (std::size_t i = 0; i < n; ++i) y[i] += h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

}  // namespace

TEST(EffortEnvelope, ReproducesTheTableAndAvoidsTheMinTrap) {
  const EffortEnvelope e = crh380al();
  // §2 data table (kN at m/s); the sheet's pieces reproduce it within 0.02 %, the check is 0.1 %.
  const double table[][2] = {{13.89, 520.0}, {41.67, 450.1}, {46.39, 418.6}, {50.00, 388.4}, {52.78, 367.9}, {55.56, 349.5}};
  for (const auto& p : table) EXPECT_NEAR(e.at(p[0]) / 1e3, p[1], 1e-3 * p[1]) << p[0];
  // §2 values beyond the table (hyperbola), to the sheet's 4 digits.
  EXPECT_NEAR(e.at(250 / 3.6) / 1e3, 279.6, 0.05);
  EXPECT_NEAR(e.at(300 / 3.6) / 1e3, 233.0, 0.05);
  EXPECT_NEAR(e.at(350 / 3.6) / 1e3, 199.7, 0.05);
  EXPECT_NEAR(e.at(380 / 3.6) / 1e3, 184.0, 0.05);
  // The trap: min() over all pieces gives 172 kN at 300 km/h; the code must not.
  const double v = 300 / 3.6;
  double min_all = INFINITY;
  for (const EffortPiece& p : e.pieces) min_all = std::min(min_all, p.a + p.b * v + (p.c != 0 ? p.c / v : 0.0));
  EXPECT_NEAR(min_all / 1e3, 172.1, 0.1);
  EXPECT_GT(e.at(v) - min_all, 60e3);
  EXPECT_DOUBLE_EQ(e.at(0.0), 520e3);
  EffortEnvelope s = e;
  s.scale = 24.0 / 56.0;  // 8-car CRH380A from the AL curve (§2: 222.9 kN at start)
  EXPECT_NEAR(s.at(0.0) / 1e3, 222.9, 0.05);
}

TEST(Davis, Crh380alValues) {
  // R = 5200 + 25.35 V + 1.084 V² (N, V in km/h) written in SI: b = 25.35·3.6, c = 1.084·3.6².
  train::LongitudinalTrainConfig t;
  train::LongitudinalCarType car;
  car.name = "train";
  car.mass = 890e3;
  car.length = 400.0;
  car.resistance_a = 5200.0;
  car.resistance_b = 25.35 * 3.6;
  car.resistance_c = 1.084 * 3.6 * 3.6;
  t.car_types = {car};
  t.formation = {"train"};
  const train::LongitudinalTrainModel m(t);
  EXPECT_NEAR(m.resistance(0, 200 / 3.6) / 1e3, 53.6, 0.05);
  EXPECT_NEAR(m.resistance(0, 300 / 3.6) / 1e3, 110.4, 0.05);
  EXPECT_NEAR(m.resistance(0, 350 / 3.6) / 1e3, 146.9, 0.05);
  EXPECT_NEAR(m.resistance(0, 380 / 3.6) / 1e3, 171.4, 0.05);
  EXPECT_LT(m.resistance(0, -300 / 3.6), 0.0);  // opposes the motion
}

TEST(InductionMotor, EquivalentCircuitOfTheMslMachine) {
  const double slip = (1500.0 - 1440.45) / 1500.0;
  const SteadyState s = equivalentCircuit(msl(), 100.0, 50.0, slip);
  std::printf("[figure] MSL machine at 1440.45 rpm: T %.3f N m, I %.2f A, P %.1f W, eta %.4f, cos phi %.4f\n", s.torque, s.current,
              s.output_power, s.efficiency, s.power_factor);
  // The published rated point, to its printed digits.
  EXPECT_NEAR(s.torque, 161.41, 0.005);
  EXPECT_NEAR(s.current, 100.0, 0.05);
  EXPECT_NEAR(s.efficiency, 0.9274, 5e-5);
  EXPECT_NEAR(s.power_factor, 0.8751, 5e-5);
  EXPECT_NEAR(s.output_power / 1e3, 24.35, 0.005);
}

TEST(InductionMotor, DqSteadyStateEqualsTheEquivalentCircuit) {
  const InductionMotorParameters m = msl();
  const double slip = (1500.0 - 1440.45) / 1500.0, ws = 2.0 * std::numbers::pi * 50.0, wm = ws * (1.0 - slip) / m.pole_pairs;
  const double u = std::sqrt(2.0) * 100.0;  // amplitude-invariant: the peak phase voltage
  std::vector<double> x(4, 0.0);
  // Voltage-fed at fixed speed in the synchronous frame, from rest to the steady state
  // (slowest mode τ_r = 0.24 s; 6 s is 25 τ_r, e^-25 ≈ 1e-11).
  for (int k = 0; k < 600000; ++k)
    rk4(x, 1e-5, [&](const std::vector<double>& y, std::vector<double>& d) { motorDerivative(m, y.data(), u, 0.0, ws, wm, d.data()); });
  const SteadyState s = equivalentCircuit(m, 100.0, 50.0, slip);
  const double torque = motorTorque(m, x.data());
  const double current = std::hypot(x[0], x[1]) / std::sqrt(2.0);
  const double p_in = 1.5 * u * x[0];
  // 1e-6: the two are the same physics; what remains is the decayed transient and rounding.
  std::printf("[figure] dq steady state vs circuit: T %.6f / %.6f N m, I %.6f / %.6f A, eta %.6f, cos phi %.6f\n", torque, s.torque,
              current, s.current, torque * wm / p_in, p_in / (3.0 * 100.0 * current));
  EXPECT_NEAR(torque / s.torque, 1.0, 1e-6);
  EXPECT_NEAR(current / s.current, 1.0, 1e-6);
  EXPECT_NEAR(p_in / s.input_power, 1.0, 1e-6);
  EXPECT_NEAR(torque * wm / p_in, s.efficiency, 1e-6);
  EXPECT_NEAR(p_in / (3.0 * 100.0 * current), s.power_factor, 1e-6);
}

TEST(InductionMotor, FieldOrientedControlReachesTheTorqueWithTheFluxAndSlipOfTheSetPoints) {
  const InductionMotorParameters m = msl();
  const double wm = 150.0, torque_ref = 120.0;
  std::vector<double> y(6, 0.0);
  magnetisedState(m, y.data(), y.data() + 4);
  double ws = 0.0;
  for (int k = 0; k < 300000; ++k)  // 3 s = 12 τ_r after the torque step
    rk4(y, 1e-5, [&](const std::vector<double>& s, std::vector<double>& d) {
      const FocOutput f = fieldOrientedControl(m, torque_ref, wm, s.data(), s.data() + 4);
      motorDerivative(m, s.data(), f.u_d, f.u_q, f.omega_s, wm, d.data());
      d[4] = f.dz_d;
      d[5] = f.dz_q;
      ws = f.omega_s;
    });
  EXPECT_NEAR(motorTorque(m, y.data()) / torque_ref, 1.0, 1e-6);
  EXPECT_NEAR(y[2], m.magnetizing_inductance * y[0], 1e-6 * y[2]);  // ψ_r = L_m i_sd
  EXPECT_NEAR(y[3], 0.0, 1e-6 * y[2]);                              // aligned: ψ_rq = 0
  const double slip = 2.0 * torque_ref * m.rotor_resistance / (3.0 * m.pole_pairs * m.flux_reference * m.flux_reference);
  EXPECT_NEAR(ws - m.pole_pairs * wm, slip, 1e-6 * slip);
  // Torque from αβ quantities (any frame angle) equals the dq torque.
  const double th = 0.7;
  const Vec2 i = inversePark({y[0], y[1]}, th), psi = inversePark({y[2], y[3]}, th);
  const double t_ab = 1.5 * m.pole_pairs * m.magnetizing_inductance / m.Lr() * (psi.x * i.y - psi.y * i.x);
  EXPECT_NEAR(t_ab, motorTorque(m, y.data()), 1e-12 * torque_ref);
}

TEST(InductionMotor, ClarkeParkRoundTrips) {
  for (double th : {0.0, 0.3, 2.0, -4.0}) {
    const double a = 10.0 * std::cos(th), b = 10.0 * std::cos(th - 2.0 * std::numbers::pi / 3.0), c = 10.0 * std::cos(th + 2.0 * std::numbers::pi / 3.0);
    const Vec2 ab = clarke(a, b, c);
    EXPECT_NEAR(std::hypot(ab.x, ab.y), 10.0, 1e-13);  // amplitude-invariant
    const Vec2 dq = park(ab, th);
    EXPECT_NEAR(dq.x, 10.0, 1e-13);  // a balanced set at angle th is pure d in a frame at th
    EXPECT_NEAR(dq.y, 0.0, 1e-13);
    double a2, b2, c2;
    inverseClarke(inversePark(dq, th), a2, b2, c2);
    EXPECT_NEAR(a2, a, 1e-13);
    EXPECT_NEAR(b2, b, 1e-13);
    EXPECT_NEAR(c2, c, 1e-13);
  }
}

TEST(Adhesion, CurtiusKnifflerAndSlipCurvePeak) {
  EXPECT_NEAR(curtiusKniffler(0.0), 0.3315, 5e-5);
  EXPECT_NEAR(curtiusKniffler(300 / 3.6), 0.1828, 5e-5);
  for (double mu : {0.33, 0.18, 0.08})
    for (double k : {0.3, 0.7}) {
      double best = 0.0, at = 0.0;
      for (int j = 1; j <= 200000; ++j) {
        const double dv = 1e-4 * j;
        if (slipCurve(dv, mu, k) > best) best = slipCurve(dv, mu, k), at = dv;
      }
      EXPECT_NEAR(best, mu, 1e-9);      // the grid brackets the peak within 1e-4 m/s; the curve is flat there
      EXPECT_NEAR(at, k / mu, 1e-4);
      EXPECT_DOUBLE_EQ(slipCurve(-0.5, mu, k), -slipCurve(0.5, mu, k));
    }
  AdhesionConfig a;
  a.sections = {{1000.0, 2000.0, 0.4}};
  EXPECT_EQ(a.scaleAt(999.0), 1.0);
  EXPECT_EQ(a.scaleAt(1500.0), 0.4);
  EXPECT_EQ(a.scaleAt(2000.0), 1.0);
}

TEST(Drive, AxleTorsionAgainstTheTwoDiscClosedForm) {
  DriveConfig c;
  c.coupling_stiffness = 1e-6;  // the motor decoupled (perturbs the frequency by ~1e-13)
  c.coupling_damping = 0.0;
  c.axle_damping = 0.0;
  c.anti_slip.enabled = false;
  AdhesionConfig a;
  std::vector<double> y(kStride, 0.0);
  driveInitialState(c, 0.0, y.data());
  y[kAxleTwist] = 1e-3;
  const DriveInputs in{0.0, 0.0, 0.3, 0.0};  // no normal load: free wheelset
  const double w = axleTorsionFrequency(c), h = 2e-6;
  DriveOutputs o;
  double previous = y[kAxleTwist], first = -1, last = -1, t = 0.0;
  int crossings = 0;
  for (int k = 0; k < 100000; ++k) {
    rk4(y, h, [&](const std::vector<double>& s, std::vector<double>& d) { driveDerivative(c, a, s.data(), in, d.data(), o); });
    t += h;
    if (previous > 0.0 && y[kAxleTwist] <= 0.0) {
      const double tc = t - h * y[kAxleTwist] / (y[kAxleTwist] - previous);  // linear interpolation of the crossing
      if (first < 0) first = tc;
      last = tc;
      ++crossings;
    }
    previous = y[kAxleTwist];
  }
  ASSERT_GT(crossings, 10);
  const double measured = 2.0 * std::numbers::pi * (crossings - 1) / (last - first);
  std::printf("[figure] axle torsion: %.4f Hz measured, %.4f Hz closed form\n", measured / (2 * std::numbers::pi), w / (2 * std::numbers::pi));
  // Interpolated crossings over ~30 periods at 4700 steps per period: well below 1e-5.
  EXPECT_NEAR(measured / w, 1.0, 1e-5);
  EXPECT_NEAR(w / (2.0 * std::numbers::pi), 104.0, 2.0);  // §6: ≈ 106 Hz with 38 kg·m² per wheel (here + 5 kg·m² gear)
}

TEST(Electrical, VoltageLimitsWithHysteresisAndDcLinkHoldUp) {
  const LimitTable trac{{17.5e3, 19.0e3}, {0.0, 1.0}}, regen{{27.5e3, 29.0e3}, {1.0, 0.0}};
  EXPECT_EQ(trac.at(25e3), 1.0);
  EXPECT_EQ(trac.at(19e3), 1.0);
  EXPECT_DOUBLE_EQ(trac.at(18.25e3), 0.5);
  EXPECT_EQ(trac.at(17.5e3), 0.0);
  EXPECT_EQ(regen.at(27.5e3), 1.0);
  EXPECT_DOUBLE_EQ(regen.at(28.25e3), 0.5);
  EXPECT_EQ(regen.at(29.5e3), 0.0);
  // Falling voltage 25 → 18.25 kV and rising 17.6 → 18.25 kV with a 200 V play: the limits differ
  // at the same voltage by exactly band/(1.5 kV) (the play shifts the threshold by ±100 V).
  const double band = 200.0;
  double down = 25e3, up = 17.6e3;
  for (double u = 25e3; u >= 18.25e3 - 1e-9; u -= 50.0) down = playOperator(down, u, band);
  up = playOperator(17.5e3, 17.6e3, band);
  for (double u = 17.6e3; u <= 18.25e3 + 1e-9; u += 50.0) up = playOperator(up, u, band);
  EXPECT_NEAR(trac.at(down) - trac.at(up), band / 1.5e3, 1e-12);
  EXPECT_NEAR(trac.at(down), 0.5 + 100.0 / 1.5e3, 1e-12);
  // Oscillations inside the band leave the memory alone.
  const double m = playOperator(playOperator(down, 18.44e3, band), 18.26e3, band);
  EXPECT_DOUBLE_EQ(m, down);
  // §11.3: 10 mF, 3.0 → 2.7 kV, 2.4 MW: 3.56 ms.
  EXPECT_NEAR(dcLinkHoldUp(0.01, 3000.0, 2700.0, 2.4e6), 3.5625e-3, 1e-12);
}

// ------------------------------------------------------------------------------------------
// The longitudinal train with drives.

namespace {

train::LongitudinalTrainConfig emu(std::size_t motor_cars, std::size_t trailers) {
  train::LongitudinalTrainConfig t;
  train::LongitudinalCarType m, tr;
  m.name = "motor";
  m.kind = train::CarKind::kMotor;
  m.mass = 5.3e4;
  m.length = 25.0;
  m.motored_axles = 4;
  m.rotating_mass_factor = 0.0;  // the motored axles spin explicitly
  m.resistance_a = 650.0;
  m.resistance_b = 11.4;
  m.resistance_c = 1.76;
  tr = m;
  tr.name = "trailer";
  tr.kind = train::CarKind::kTrailer;
  tr.motored_axles = 0;
  tr.rotating_mass_factor = 0.031;
  t.car_types = {m, tr};
  for (std::size_t i = 0; i < trailers; ++i) t.formation.push_back("trailer");
  for (std::size_t i = 0; i < motor_cars; ++i) t.formation.insert(t.formation.begin() + static_cast<long>(t.formation.size() / 2 + (trailers ? 0 : 0)), "motor");
  t.connection.coupler.stiffness = 1e7;
  t.connection.coupler.damping = 5e4;
  t.connection.coupler.slack = 0.002;
  t.connection.damper.end_stiffness_1 = t.connection.damper.end_stiffness_2 = 1e7;
  t.connection.damper.damping = 1.5e5;
  t.connection.damper_count = 2;
  t.integrator = train::CarIntegrator::kRk4;
  t.time_step = 2e-4;
  traction::TractionConfig c;
  c.tractive_effort = crh380al();
  c.tractive_effort.scale = 4.0 * motor_cars / 56.0;
  c.electric_brake.pieces = {{19.44, 509.6e3, 0.0, 0.0}, {INFINITY, 544.34e3, -1787.0, 0.0}};
  c.electric_brake.scale = c.tractive_effort.scale;
  c.driver.at = {0.0, 1.0};
  c.driver.notch = {0.0, 1.0};
  c.electrical.pantographs = {{0, 0.0}};
  t.traction = c;
  return t;
}

struct TrainRun {
  train::LongitudinalTrainModel model;
  train::LongitudinalTrainState s;
  train::TractionSnapshot snap;
  double e0;
  explicit TrainRun(const train::LongitudinalTrainConfig& c) : model(c), s(model.initialState()), snap(model.makeSnapshot()), e0(model.mechanicalEnergy(s)) {}
  void advance(double duration) {
    const long steps = std::lround(duration / model.config().time_step);
    for (long k = 0; k < steps; ++k) model.step(s, model.config().time_step);
    model.evaluate(s, snap);
  }
  double work(train::LongitudinalTrainModel::Global g) const { return s.y[model.globalOffset() + g]; }
};

}  // namespace

TEST(TractionTrain, EnergyBalanceTorqueSource) {
  auto c = emu(1, 1);
  c.line.vertical = {};
  TrainRun r(c);
  r.advance(20.0);
  const double airgap = r.work(train::LongitudinalTrainModel::kWorkAirgap);
  ASSERT_GT(airgap, 1e6);
  ASSERT_GT(r.s.v[0], 5.0);
  std::printf("[figure] energy balance (torque source, 20 s): residual %.3e of %.4e J air-gap work\n",
              r.model.energyResidual(r.s, r.e0) / airgap, airgap);
  // Every power is an ODE state integrated by the same RK4 as the motion: the balance holds to
  // the integrator's local error (≪ 1e-6 of the work at h = 0.2 ms), not to a quadrature's.
  EXPECT_LT(std::abs(r.model.energyResidual(r.s, r.e0)) / airgap, 1e-6);
  // Each loss term is actually exercised (a balance of zeros cannot fail).
  EXPECT_GT(r.work(train::LongitudinalTrainModel::kLossGear), 1e-3 * airgap);
  EXPECT_GT(r.work(train::LongitudinalTrainModel::kLossSlip), 1e-5 * airgap);
  EXPECT_GT(r.work(train::LongitudinalTrainModel::kWorkResistance), 1e-5 * airgap);
  // Gear loss is (1 − η) of the pinion power in traction.
  EXPECT_NEAR(r.work(train::LongitudinalTrainModel::kLossGear) / airgap, 1.0 - 0.975, 2e-3);
}

TEST(TractionTrain, EnergyBalanceDqMotorAndBraking) {
  auto c = emu(1, 1);
  c.traction->drive.motor_model = MotorModel::kInductionFoc;
  c.initial_speed = 30.0;
  c.traction->driver.at = {0.0, 1.0, 3.0, 4.0};
  c.traction->driver.notch = {0.0, 1.0, 1.0, -1.0};
  TrainRun r(c);
  r.advance(6.0);
  const double airgap = std::abs(r.work(train::LongitudinalTrainModel::kWorkAirgap));
  ASSERT_GT(r.work(train::LongitudinalTrainModel::kWorkPneumatic), 1e5);  // blending reached the air brake? (service > electric at low mass share)
  std::printf("[figure] energy balance (dq/FOC, traction then blended brake, 6 s): residual %.3e\n",
              r.model.energyResidual(r.s, r.e0) / (airgap + r.work(train::LongitudinalTrainModel::kWorkPneumatic)));
  EXPECT_LT(std::abs(r.model.energyResidual(r.s, r.e0)) / (airgap + r.work(train::LongitudinalTrainModel::kWorkPneumatic)), 1e-6);
  EXPECT_LT(r.snap.axles[0].motor_torque, 0.0);  // regenerating
  EXPECT_LT(r.snap.pantograph_power, r.model.config().traction->electrical.auxiliary_power);
}

namespace {
struct SlipRun {
  double max_slip_held = 0.0, mean_force = 0.0, n_load = 0.0, max_slip = 0.0, mean_available = 0.0;
};
// One motor car at full notch from 10 m/s runs onto a wet section at 30 m (μ scaled by 0.25):
// the demand (μ ≈ 0.071) exceeds the wet peak (0.064).
SlipRun lowAdhesion(bool anti_slip) {
  auto c = emu(1, 0);
  c.initial_speed = 10.0;
  c.traction->driver.at = {0.0};
  c.traction->driver.notch = {1.0};
  c.traction->adhesion.sections = {{30.0, 1e5, 0.25}};
  c.traction->drive.anti_slip.enabled = anti_slip;
  TrainRun r(c);
  SlipRun out;
  out.n_load = 5.3e4 * 9.81 / 8.0;
  int samples = 0;
  for (int k = 0; k < 100; ++k) {  // 10 s in 0.1 s
    r.advance(0.1);
    const double slip = std::max(std::abs(r.snap.axles[0].slip_speed[0]), std::abs(r.snap.axles[0].slip_speed[1]));
    out.max_slip = std::max(out.max_slip, slip);
    if (r.s.time > 5.0) {  // held phase: 3 s after entering the section
      out.max_slip_held = std::max(out.max_slip_held, slip);
      out.mean_force += r.snap.axles[0].force;
      out.mean_available += 2.0 * out.n_load * slipCurve(0.4, 0.25 * curtiusKniffler(r.s.v[0]), 0.2);
      ++samples;
    }
  }
  out.mean_force /= samples;
  out.mean_available /= samples;
  return out;
}
}  // namespace

TEST(TractionTrain, AntiSlipHoldsTheSlipSpeedOnALowAdhesionSection) {
  const SlipRun with = lowAdhesion(true), without = lowAdhesion(false);
  const double set = 0.4;
  std::printf("[figure] anti-slip: held max slip %.3f m/s (set 0.4), force / 2N u(set) %.4f; without control max slip %.2f m/s\n",
              with.max_slip_held, with.mean_force / with.mean_available, without.max_slip);
  // Without control the wheelset runs away past the slip-curve peak (the check can fail).
  EXPECT_GT(without.max_slip, 3.0);
  // With it the slip speed stays near the set point ...
  EXPECT_LT(with.max_slip_held, set + 0.1);
  EXPECT_GT(with.max_slip_held, set - 0.1);
  // ... and the axle transmits what the adhesion law gives at the controlled creep, 2 N u(Δv_set)
  // with μ_max at the car's speed: within 2 % (the slip speed rides within ±0.1 m/s of the set
  // point, where u changes by ≈ 1 % per 0.04 m/s).
  EXPECT_NEAR(with.mean_force / with.mean_available, 1.0, 0.02);
}

TEST(TractionTrain, LossOfCollectionCutsTractionAfterTheDcLinkHoldUp) {
  auto c = emu(1, 0);
  c.initial_speed = 20.0;
  c.time_step = 1e-4;  // the hold-up is 0.1 s here (one motor car on the train's DC links)
  c.traction->driver.at = {0.0};
  c.traction->driver.notch = {1.0};
  train::LongitudinalTrainModel m(c);
  auto s = m.initialState();
  auto snap = m.makeSnapshot();
  for (int k = 0; k < 30000; ++k) m.step(s, 1e-4);  // 3 s: the jerk-limited notch is at 1
  m.evaluate(s, snap);
  const double p = snap.pantograph_power;
  const auto& el = c.traction->electrical;
  const double expected = dcLinkHoldUp(el.dc_capacitance, el.dc_voltage, el.dc_min_voltage, p);
  m.setCollecting(s, 0, false);
  const double t_loss = s.time;
  double t_cut = -1.0;
  for (int k = 0; k < 20000 && t_cut < 0; ++k) {
    m.step(s, 1e-4);
    m.evaluate(s, snap);
    if (!snap.dc_link_on) t_cut = s.time;
  }
  ASSERT_GT(t_cut, 0.0);
  std::printf("[figure] DC-link hold-up: %.5f s measured, %.5f s = C(U^2-Umin^2)/(2P) at P = %.4e W\n", t_cut - t_loss, expected, p);
  // The power drawn changes by < 0.5 % over the 0.1 s hold-up (the car gains 0.07 m/s at
  // 20 m/s); the step adds ≤ 1e-4 s.
  EXPECT_NEAR(t_cut - t_loss, expected, 5e-3 * expected + 1e-4);
  EXPECT_EQ(m.pantographPower(s, snap, 0), 0.0);
  // Torque falls after the cut; collection back recharges the link and traction resumes.
  for (int k = 0; k < 1500; ++k) m.step(s, 1e-4);  // 0.15 s = 15 torque time constants
  m.evaluate(s, snap);
  EXPECT_LT(std::abs(snap.axles[0].motor_torque), 0.01 * std::abs(snap.torque_command[0]) + 1.0);
  m.setCollecting(s, 0, true);
  for (int k = 0; k < 1000; ++k) m.step(s, 1e-4);
  m.evaluate(s, snap);
  EXPECT_GT(snap.axles[0].motor_torque, 0.5 * snap.torque_command[0]);
  // Low voltage limits the effort: 18.25 kV after a fall gives the play-shifted factor.
  m.setSupplyVoltage(s, 0, 18.25e3);
  m.evaluate(s, snap);
  EXPECT_NEAR(snap.traction_factor, (18.25e3 + 100.0 - 17.5e3) / 1.5e3, 1e-12);
}

// Torque ripple at a multiple of the stator frequency (traction_power.md §5: the inverter's
// 6k-th harmonics) on the longitudinal train's drive (rotor, coupling, gear, two wheels with the
// axle torsion between them): during a traction start from rest the ripple's frequency 6 f_s
// rises with the speed, f_s = p ω_m/2π + f_slip (ω_m = i ω_wheel, f_slip from indirect FOC's
// slip at the flux set point, ω_slip = 2 T R_r/(3 p ψ*²)), and crosses a torsional frequency f
// at the speed v(f) = r (2π f/6 − ω_slip)/(p i) − Δv (Δv the wheel's slip speed over the rail).
// The axle's twist (its torque k_t φ, each 50 ms window's oscillation after removing its mean
// and trend) peaks when 6 f_s crosses the drive chain's torsional mode — the rotor against the
// wheels through the coupling, between its two-disc limits wheels held by the creep √(k_c/J_m)
// and free √(k_c(1/J_m + i²/J_wheels)) (31.8 / 37.0 Hz) — at a speed between those two limits'
// crossing speeds, and is several times smaller well before and after. The wheel-against-wheel
// mode (two-disc 102.7 Hz) shows no peak: the slip curve's slope at small slip,
// dF/dΔv = 2 μ² N/K, damps it with ζ = r² dF/dΔv (1/J1 + 1/J2)/(2 ω_t) (printed, ≈ 0.5) — the
// creep, not the axle's own damping, decides it (a falling friction makes it the roll–slip
// oscillation instead).
TEST(TorqueRipple, StatorHarmonicCrossesTheDriveTorsionAtTheClosedFormSpeed) {
  auto c = emu(1, 1);
  c.line.vertical = {};
  c.traction->torque_ripple = {RippleComponent{0.0, 6, 0.05, 0.0}};
  TrainRun r(c);
  const auto& dc = r.model.config().traction->drive;
  const auto& m = dc.motor;
  const double dt = r.model.config().time_step, window = 0.05;
  const long per = std::lround(window / dt);
  const std::size_t o = r.model.driveOffset(0);
  std::vector<double> amp, speed, slips, torques;
  std::vector<double> tw(static_cast<std::size_t>(per));
  for (int w = 0; w < 400 && r.s.v[0] < 6.0; ++w) {
    double slip = 0, torque = 0;
    for (long k = 0; k < per; ++k) {
      r.model.step(r.s, dt);
      tw[static_cast<std::size_t>(k)] = dc.axle_stiffness * r.s.y[o + kAxleTwist];
      slip += r.s.y[o + kWheel1Speed] * dc.wheel_radius - r.s.v[0];
      r.model.evaluate(r.s, r.snap);
      torque += r.snap.axles[0].motor_torque;
    }
    // Oscillation amplitude: half the range after a least-squares line (the mean twist rises
    // with the torque and the speed).
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (long k = 0; k < per; ++k) {
      const double x = static_cast<double>(k), y = tw[static_cast<std::size_t>(k)];
      sx += x, sy += y, sxx += x * x, sxy += x * y;
    }
    const double nn = static_cast<double>(per), b = (nn * sxy - sx * sy) / (nn * sxx - sx * sx), a0 = (sy - b * sx) / nn;
    double lo = 1e30, hi = -1e30;
    for (long k = 0; k < per; ++k) {
      const double y = tw[static_cast<std::size_t>(k)] - a0 - b * static_cast<double>(k);
      lo = std::min(lo, y), hi = std::max(hi, y);
    }
    amp.push_back(0.5 * (hi - lo)), speed.push_back(r.s.v[0]), slips.push_back(slip / nn), torques.push_back(torque / nn);
  }
  auto crossing = [&](double f, std::size_t k) {
    const double ws = 2.0 * torques[k] * m.rotor_resistance / (3.0 * m.pole_pairs * m.flux_reference * m.flux_reference);
    return dc.wheel_radius * (2 * std::numbers::pi * f / 6.0 - ws) / (m.pole_pairs * dc.gear_ratio) - slips[k];
  };
  double peak = 0;
  std::size_t kp = 0;
  for (std::size_t k = 0; k < amp.size(); ++k)
    if (amp[k] > peak) peak = amp[k], kp = k;
  const double J_wheels = 2 * dc.wheel_inertia + dc.gear_inertia;
  const double f_held = std::sqrt(dc.coupling_stiffness / dc.rotor_inertia) / (2 * std::numbers::pi);
  const double f_free = std::sqrt(dc.coupling_stiffness * (1 / dc.rotor_inertia + dc.gear_ratio * dc.gear_ratio / J_wheels)) / (2 * std::numbers::pi);
  const double v_lo = crossing(f_held, kp), v_hi = crossing(f_free, kp);
  auto ampAt = [&](double v) {
    for (std::size_t k = 0; k < speed.size(); ++k)
      if (speed[k] >= v) return amp[k];
    return -1.0;
  };
  // The wheel-against-wheel mode's creep damping at the start (μ of Curtius–Kniffler at rest).
  const double mu = curtiusKniffler(0.0), N = 5.3e4 * 9.81 / 8.0, slope = 2.0 * mu * mu * N / c.traction->adhesion.k;
  const double J1 = dc.wheel_inertia + dc.gear_inertia, J2 = dc.wheel_inertia, wt = axleTorsionFrequency(dc);
  const double zeta = dc.wheel_radius * dc.wheel_radius * slope * (1 / J1 + 1 / J2) / (2 * wt);
  std::printf("[figure] 6 f_s ripple (5 %%) in a start from rest: axle-twist oscillation peaks at %.4f m/s (%.1f N m), between the crossing speeds of "
              "the drive chain's two-disc limits %.4f (held, %.2f Hz) .. %.4f m/s (free, %.2f Hz); at 0.6 / 1.5 x: %.1f / %.1f N m; wheel-against-wheel "
              "mode %.2f Hz, crossed at %.3f m/s: creep damping zeta %.2f (no peak)\n",
              speed[kp], peak, v_lo, f_held, v_hi, f_free, ampAt(0.6 * v_lo), ampAt(1.5 * v_hi), wt / (2 * std::numbers::pi),
              crossing(wt / (2 * std::numbers::pi), kp), zeta);
  // 50 ms windows: 0.02 m/s of speed resolution at the start's ≈ 0.35 m/s².
  EXPECT_GE(speed[kp], v_lo - 0.02);
  EXPECT_LE(speed[kp], v_hi + 0.02);
  // A resonance passage, not a trend: amplified over the quasi-static transmission well below
  // (measured 2.4x: the mode is damped by the coupling and the wheels' creep) and falling
  // above (5.8x): twice either.
  EXPECT_GT(peak, 2.0 * ampAt(0.6 * v_lo));
  EXPECT_GT(peak, 2.0 * ampAt(1.5 * v_hi));
}

// The ripple's stator angle is a state (θ̇_s = ω_s) wrapped to [0, 2π): a harmonic of it runs
// on without a phase jump when ω_s changes, and a fixed-frequency component reads the time.
TEST(TorqueRipple, RippleOfTheStatorAngleAndOfTime) {
  const std::vector<RippleComponent> r{{0.0, 6, 0.02, 0.3}, {100.0, 0, 0.01, 0.0}};
  EXPECT_DOUBLE_EQ(torqueRipple(r, 0.0125, 1.1), 0.02 * std::sin(6 * 1.1 + 0.3) + 0.01 * std::sin(2 * std::numbers::pi * 100.0 * 0.0125));
  EXPECT_NEAR(wrapAngle(7.0), 7.0 - 2 * std::numbers::pi, 1e-15);
  EXPECT_NEAR(torqueRipple(r, 0.0, wrapAngle(123.4)), torqueRipple(r, 0.0, 123.4), 1e-12);  // a whole multiple
  InductionMotorParameters m;
  // ω_s = p ω_m + 2 T R_r/(3 p ψ*²): at ω_m = 100 rad/s and 1000 N m.
  EXPECT_DOUBLE_EQ(statorSpeed(m, 100.0, 1000.0), m.pole_pairs * 100.0 + 2000.0 * m.rotor_resistance / (3.0 * m.pole_pairs * m.flux_reference * m.flux_reference));
}
