// Traction drives on the multibody train (issue 17): the torque on the wheelset's spin, its
// reaction on the bogie frame, the creep of the car's own contact (S1002 / UIC60 1:40, Polach
// dry) transmitting it, the train's free longitudinal motion, anti-slip on low adhesion, the
// bogie's axle-load transfer, the energy balance, restart and threads bitwise; braking (blended
// electric + disc brakes, wheel-slide protection, Davis resistance) against the longitudinal
// train; the dq/FOC motor; the train on the 2x25 kV network.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <functional>
#include <cmath>
#include <complex>
#include <numbers>
#include <cstdio>
#include <memory>
#include <utility>
#include <vector>

#include "multibody_fixture.hpp"
#include "coupling/wheel_rail/creep_force.hpp"
#include "coupling/wheel_rail/hertz.hpp"
#include "hstsim/io/config_tree.hpp"
#include "hstsim/io/config_visitors.hpp"
#include "subsystems/train/multibody_train.hpp"
#include "subsystems/train/longitudinal_train.hpp"
#include "subsystems/power_supply/power_supply_component.hpp"
#include "coupling/traction_power/train_on_supply.hpp"

using namespace hstsim;
using namespace hstsim::train;
namespace wr = hstsim::wheel_rail;

namespace {

using multibody_test::Fixture;
using multibody_test::fixture;
using multibody_test::kineticEnergy;
using multibody_test::trainConfig;

// One motor car, four motored axles, torque-source motors; the whole train's effort `force`
// (constant envelope) reached through the driver's rate-limited notch from t = 0.
std::string oneMotorCar(double force, const std::string& more = "") {
  char buf[2048];
  std::snprintf(buf, sizeof buf,
                "formation: [motor]\nspeed: 30.0\nstart: 100.0\nlongitudinal_motion: free\n"
                "integrator: {method: zhai, step: 2.5e-4}\n"
                "traction:\n"
                "  car_types: [{name: motor, kind: motor, motored_axles: 4}, {name: trailer, kind: trailer}]\n"
                "  drive: {motor_model: torque_source, torque_time_constant: 0.01, rotor_inertia: 5.0, coupling_stiffness: 2.0e5,\n"
                "          coupling_damping: 100.0, gear_ratio: 2.379, gear_efficiency: 0.975,\n"
                "          anti_slip: {enabled: true, slip_speed: 0.4, cut_rate: 20.0, ramp_rate: 0.5}}\n"
                "  tractive_effort: {pieces: [{a: %.17g}]}\n"
                "  driver: {mode: notch_time, at: [0.0], notch: [1.0], jerk_limit: 2.0}\n%s",
                force, more.c_str());
  return buf;
}

// Macro steps k·h from the integer k (as the run loop does, so a restarted run meets the same instants).
void run(MultibodyTrain& train, double from, double to, double h = 1e-3) {
  for (long k = std::lround(from / h); k < std::lround(to / h); ++k) train.advance(static_cast<double>(k) * h, h);
}


// The restart check's run on `threads` threads: from 0 to `split`, a checkpoint, a new train
// restarted from it to `end`; the end state. `at_end` sees the restarted train at `end`.
StateArchive runAcrossARestart(const MultibodyTrainConfig& c, int threads, double split, double end,
                               const std::function<void(const MultibodyTrain&)>& at_end = {}) {
  omp_set_num_threads(threads);
  MultibodyTrain train("multibody_train", c, fixture().contact, fixture().straight, nullptr);
  train.initialize(0.0);
  run(train, 0.0, split);
  StateArchive mid;
  train.saveState(mid);
  MultibodyTrain again("multibody_train", c, fixture().contact, fixture().straight, nullptr);
  again.initialize(0.0);
  again.loadState(mid);
  run(again, split, end);
  if (at_end) at_end(again);
  StateArchive out;
  again.saveState(out);
  return out;
}
}  // namespace

// (a) A torque below adhesion: 40 kN on one 53 t car (0.077 of its weight, under Polach dry's
// 0.55/0.4 × ...): in the steady state every wheelset's creep force is the drive chain's
// balance F = [i η (T_e − J_m i a/r0) − J_w a/r0] / r0 (gear on the motor torque less what the
// rotor and the wheelset take to spin up with the train), and the creepage it takes is the one
// the contact's own force–creep law (Polach, evaluated independently on the Hertz patch of each
// wheel's normal load) needs for that force.
TEST(MultibodyTraction, TorqueBelowAdhesionIsTransmittedByTheCreepItNeeds) {
  const double F_train = 4.0e4;
  MultibodyTrain train("multibody_train", trainConfig(oneMotorCar(F_train)), fixture().contact, fixture().straight, nullptr);
  train.initialize(0.0);
  run(train, 0.0, 1.5);
  const MultibodyDrives& d = *train.drives();
  const auto& dc = d.config().drive;
  const double r0 = fixture().contact.rollingRadius(), a = train.frameAcceleration();
  const double Jw = train.car(0).model().description().bodies[3].inertia[1];
  const double M = train.car(0).model().totalMass();
  std::printf("V %.4f m/s, frame acceleration %.6f m/s^2 (F/M_eff %.6f)\n", train.frameSpeed(), a, F_train / train.effectiveMass());
  // The train's acceleration from the wheel forces: (F − rotating parts) / M.
  EXPECT_NEAR(a, F_train / (M + 4 * Jw / (r0 * r0) + 4 * dc.rotor_inertia * dc.gear_ratio * dc.gear_ratio / (r0 * r0) * dc.gear_efficiency),
              2e-3 * a);
  const wr::CreepForceModel polach(wr::CreepModel::Polach, {}, wr::PolachParameters::dry());
  for (std::size_t k = 0; k < d.axleCount(); ++k) {
    const auto& ax = d.axle(k);
    const double Te = ax.out.motor_torque;
    const double expected = (dc.gear_ratio * dc.gear_efficiency * (Te - dc.rotor_inertia * dc.gear_ratio * a / r0) - Jw * a / r0) / r0;
    std::printf("axle %zu: T_e %.2f N m, creep force %.2f N, drive balance %.2f N, slip %.5f m/s\n", k, Te, ax.creep_force, expected, ax.slip_speed);
    // The wheelsets' spin still rings after the start at a few 1e-4 of the force (the drive
    // chain's 20-30 Hz mode, lightly damped by the coupling): 0.2 %.
    EXPECT_NEAR(ax.creep_force, expected, 2e-3 * expected);
    // The notch approaches 1 as e^(-t/0.1 s) once its rate limit lets go (~0.3 s): 1e-5 left at 1.5 s.
    EXPECT_NEAR(Te, F_train / 4 * r0 / (dc.gear_ratio * dc.gear_efficiency), 1e-5 * Te);
    // The creepage the run needs against Polach's curve on each wheel: force of the law at the
    // run's creepage and normal load, on that load's Hertz patch (centred wheelset: ξ only).
    const vehicle::WheelsetMotion& m = train.car(0).workspace().motion[k];
    const vehicle::WheelsetForces& f = train.car(0).workspace().contact[k];
    const double xi = (m.speed - m.spin * r0) / m.speed;
    double law = 0;
    for (int side = 0; side < 2; ++side) {
      const wr::ContactState cs = fixture().contact.table().lookup(0.0);
      const wr::ContactPoint& p = cs.wheel[side].points[0];
      const wr::HertzContact hz({p.curvWheelRolling, p.curvWheelLateral, p.curvRailRolling, p.curvRailLateral});
      const wr::ContactPatch patch = hz.fromForce(f.wheel[side].normal);
      law += polach.evaluate(patch, {xi, 0.0, 0.0}, 0.3, m.speed).fx;
    }
    std::printf("   creepage %.3e: Polach at the wheels' loads %.2f N\n", xi, law);
    // Spin creep, the contact angle and the rolling-radius of the actual point are left out of
    // the independent evaluation; they are < 1 % of the longitudinal force on the centred
    // wheelset (its spin creep acts laterally).
    EXPECT_NEAR(law, ax.creep_force, 1e-2 * ax.creep_force);
  }
}

namespace {
// The creep law's force along x of one wheelset (both wheels) at creepage ξ on the Hertz patches
// of its wheels' normal loads, with the friction scale: the independent evaluation of the
// contact model's force–creep curve.
double polachForce(const vehicle::WheelsetForces& f, double xi, double speed, double scale) {
  const wr::CreepForceModel polach(wr::CreepModel::Polach, {}, wr::PolachParameters::dry());
  double law = 0;
  for (int side = 0; side < 2; ++side) {
    const wr::ContactState cs = fixture().contact.table().lookup(0.0);
    const wr::ContactPoint& p = cs.wheel[side].points[0];
    const wr::HertzContact hz({p.curvWheelRolling, p.curvWheelLateral, p.curvRailRolling, p.curvRailLateral});
    law += polach.evaluate(hz.fromForce(f.wheel[side].normal), {xi, 0.0, 0.0}, 0.3, speed, scale).fx;
  }
  return law;
}
}  // namespace

// (b) A low-adhesion section (friction × 0.25 from 110 m on; the train enters at 0.33 s) under
// a demand of 0.154 of the weight, more than the wet rail can take: the anti-slip controller
// cuts the torque whenever the slip speed passes its 0.4 m/s set point and ramps it back below,
// so the slip stays near the set point — not the run-away slip of the uncontrolled drive — and
// the transmitted force is the creep law's at the controlled slip, near μ(w)·N.
TEST(MultibodyTraction, AntiSlipHoldsTheCreepNearItsSetPointOnLowAdhesion) {
  const std::string wet = "  low_adhesion: [{from: 110.0, to: 10000.0, friction_scale: 0.25}]\n";
  auto runWith = [&](bool anti_slip, double& mean_slip, double& max_slip, double& mean_force, double& mean_law, double& mean_mu_n) {
    std::string s = oneMotorCar(8.0e4, wet);
    if (!anti_slip) s.replace(s.find("enabled: true"), 13, "enabled: false");
    MultibodyTrain train("multibody_train", trainConfig(s), fixture().contact, fixture().straight, nullptr);
    train.initialize(0.0);
    run(train, 0.0, 1.0);
    mean_slip = max_slip = mean_force = mean_law = mean_mu_n = 0;
    int n = 0;
    const double r0 = fixture().contact.rollingRadius();
    const wr::PolachParameters dry = wr::PolachParameters::dry();
    for (int k = 0; k < 2000; ++k) {
      train.advance(1.0 + k * 1e-3, 1e-3);
      const MultibodyDrives& d = *train.drives();
      for (std::size_t a = 0; a < d.axleCount(); ++a) {
        const auto& ax = d.axle(a);
        const vehicle::WheelsetMotion& m = train.car(0).workspace().motion[a];
        const vehicle::WheelsetForces& f = train.car(0).workspace().contact[a];
        mean_slip += ax.slip_speed, max_slip = std::max(max_slip, ax.slip_speed), mean_force += ax.creep_force;
        mean_law += polachForce(f, (m.speed - m.spin * r0) / m.speed, m.speed, 0.25);
        mean_mu_n += 0.25 * wr::polachFriction(dry, ax.slip_speed) * (f.wheel[0].normal + f.wheel[1].normal);
        ++n;
      }
    }
    mean_slip /= n, mean_force /= n, mean_law /= n, mean_mu_n /= n;
  };
  double slip, max_slip, force, law, mu_n;
  runWith(true, slip, max_slip, force, law, mu_n);
  std::printf("anti-slip: mean slip %.3f m/s (max %.3f), mean creep force %.1f N, law %.1f N, mu(w) N %.1f N\n", slip, max_slip, force, law, mu_n);
  double slip_off, max_off, force_off, law_off, mu_off;
  runWith(false, slip_off, max_off, force_off, law_off, mu_off);
  std::printf("no anti-slip: mean slip %.3f m/s (max %.3f), mean creep force %.1f N\n", slip_off, max_off, force_off);
  EXPECT_GT(slip_off, 10 * 0.4);  // uncontrolled: the wheelsets run away (the falling friction)
  // Controlled: the cut-and-ramp law (no hold zone: the factor rises at 0.5/s below the set
  // point and is cut at 20/s per unit excess above) cycles the slip below the set point with
  // overshoots above it: a mean under the set point, every sample under twice it.
  EXPECT_GT(slip, 0.0);
  EXPECT_LT(slip, 0.4);
  EXPECT_LT(max_slip, 2.0 * 0.4);
  // The force is the contact law's at the controlled creepage (the same Polach law on each
  // wheel's patch; spin and contact angle left out: 1 %), below its friction limit μ(w)·N; the
  // share F/μN = (2/π)(k_A ε/(1 + (k_A ε)²) + atan(k_S ε)) of Polach's dry set (k_S = 0.4) at
  // this creepage is what the law itself gives (printed).
  EXPECT_NEAR(force, law, 1e-2 * law);
  EXPECT_LE(force, mu_n);
  std::printf("F / mu(w) N = %.3f\n", force / mu_n);
}

// (c) Axle-load transfer under traction from the static moment balance of one bogie (frame +
// two wheelsets; the drives' torques and reactions, the primary suspension and the axlebox
// moments are internal to it) about the rail under the frame's centre, for the model's
// geometry: the forces the carbody puts on the frame — traction rod (7.882 MN/m), the air
// springs' shear (168.9 kN/m each) and vertical load P, the yaw dampers (the rest of the
// longitudinal force) — at the midpoints of their deflected ends (the car model's rule), the
// d'Alembert forces of frame and wheelsets and the spin-up of wheelsets and motor rotors
// 2 (J_w + i J_m) a/r0, the wheelsets' net vertical load at their displaced places:
//   a_s (Q_lead − Q_trail) = Σ_interfaces (z F_x − x F_z) − Σ z m a − 2 (J_w + i J_m) a/r0 − Σ_w δ_w (Q_w − m_w g).
// Leading axle unloaded by X = −(Q_lead − Q_trail)/2 — the sheet's ±2.8 kN for 18.6 kN per
// bogie through a 0.38 m rod is the first term alone (h F_sec / wheelbase, printed).
TEST(MultibodyTraction, TractionTransfersAxleLoadAsTheBogieMomentBalanceGives) {
  const double F_train = 8.0e4;  // 0.154 of the weight: dry Polach carries it
  MultibodyTrain train("multibody_train", trainConfig(oneMotorCar(F_train)), fixture().contact, fixture().straight, nullptr);
  train.initialize(0.0);
  const vehicle::Car& car = train.car(0);
  std::array<double, 4> Q0{};
  for (std::size_t w = 0; w < 4; ++w) {
    const auto& f = car.workspace().contact[w];
    Q0[w] = f.wheel[0].force[2] + f.wheel[1].force[2];
  }
  const auto& d = car.model().description();
  const auto& b = d.bodies;
  const double r0 = fixture().contact.rollingRadius(), g = vehicle::kGravity;
  const double k_rod = 7.882e6, k_as = 168.9e3, a_s = 1.25;
  // Means over 2-4 s (the carbody's pitch and bounce, ~1 Hz and lightly damped by the air
  // springs, still ring after the notch's rise).
  std::array<double, 2> measured{}, closed{}, simple{};
  int samples = 0;
  run(train, 0.0, 2.0);
  const Vector& q = car.q();
  // Displacement of a body point p (from its CoG) along x and z: q + θ×p, pitch θ only.
  auto X = [&](int body, double pz) { return q(6 * body) + q(6 * body + 4) * pz; };
  auto Z = [&](int body, double px) { return q(6 * body + 2) - q(6 * body + 4) * px; };
  for (long k = 2000; k < 4000; ++k) {
    train.advance(static_cast<double>(k) * 1e-3, 1e-3);
    ++samples;
    for (int bogie = 0; bogie < 2; ++bogie) {
      const int frame = 1 + bogie;
      const double xb = b[static_cast<std::size_t>(frame)].x0, hb = b[static_cast<std::size_t>(frame)].height, hc = b[0].height;
      const double m_f = b[static_cast<std::size_t>(frame)].mass, m_w = b[3].mass, J = b[3].inertia[1];
      const double a = train.frameAcceleration() + car.a()(6 * frame);  // the bogie's
      // The bogie's leading and trailing wheelsets (ahead of and behind its centre).
      int wl = -1, wt = -1;
      for (int w = 0; w < 4; ++w) {
        const double x0 = b[static_cast<std::size_t>(3 + w)].x0 - xb;
        if (std::abs(std::abs(x0) - a_s) > 1e-9) continue;
        (x0 > 0 ? wl : wt) = w;
      }
      const auto& fl = car.workspace().contact[static_cast<std::size_t>(wl)];
      const auto& ft = car.workspace().contact[static_cast<std::size_t>(wt)];
      const double Ql = fl.wheel[0].force[2] + fl.wheel[1].force[2], Qt = ft.wheel[0].force[2] + ft.wheel[1].force[2];
      const double F_rail = fl.wheel[0].force[0] + fl.wheel[1].force[0] + ft.wheel[0].force[0] + ft.wheel[1].force[0];
      const double F_sec = F_rail - (m_f + 2 * m_w) * a;  // what the carbody takes from the bogie
      // Interface points: carbody end (car coordinates xb, height) and frame end (height).
      auto dx = [&](double h_car, double h_frame) { return X(0, h_car - hc) - X(frame, h_frame - hb); };
      auto zmid = [&](double h_car, double h_frame) { return 0.5 * (h_car + Z(0, xb) + h_frame + Z(frame, 0.0)); };
      // The midpoint's x from the frame's displaced centre: half the deflection plus the frame
      // end's own move θ_b (h_frame − h_b).
      auto xmid = [&](double h_car, double h_frame) { return 0.5 * dx(h_car, h_frame) + q(6 * frame + 4) * (h_frame - hb); };
      const double F_rod = k_rod * dx(0.3975, 0.38), F_as = 2 * k_as * dx(1.0, 0.8);  // on the frame (< 0)
      const double F_yaw = -F_sec - F_rod - F_as;                                      // the yaw dampers' share
      double P = 0;  // the two air springs' vertical force (on the carbody, + up)
      for (std::size_t e = 0; e < d.elements.size(); ++e)
        if (d.elements[e].lower == frame && d.elements[e].law.type == vehicle::ElementType::kAirSpring) P += car.workspace().element_force[e];
      double M = F_rod * zmid(0.3975, 0.38) + F_as * zmid(1.0, 0.8) + F_yaw * zmid(0.415, 0.415) + P * xmid(1.0, 0.8);
      M -= m_f * a * (hb + q(6 * frame + 2));
      const auto& dc = train.drives()->config().drive;
      for (int w : {wl, wt}) {
        const int body = 3 + w;
        // The wheelset's and its motor rotor's spin-up (the rotor turns i times faster, on the frame).
        M -= m_w * a * (b[3].height + q(6 * body + 2)) + J * a / r0 + dc.rotor_inertia * dc.gear_ratio * a / r0;
        const auto& f = car.workspace().contact[static_cast<std::size_t>(w)];
        M -= (q(6 * body) - q(6 * frame)) * (f.wheel[0].force[2] + f.wheel[1].force[2] - m_w * g);
      }
      measured[static_cast<std::size_t>(bogie)] += -((Ql - Q0[static_cast<std::size_t>(wl)]) - (Qt - Q0[static_cast<std::size_t>(wt)])) / 2.0;
      closed[static_cast<std::size_t>(bogie)] += -M / (2.0 * a_s);
      simple[static_cast<std::size_t>(bogie)] += 0.38 * F_sec / (2.0 * a_s);
    }
  }
  for (int bogie = 0; bogie < 2; ++bogie) {
    const double Xc = closed[static_cast<std::size_t>(bogie)] / samples, Xm = measured[static_cast<std::size_t>(bogie)] / samples;
    std::printf("bogie %d: load transfer per axle %.1f N, moment balance %.1f N (0.38 m x F_sec / wheelbase alone: %.1f N)\n", bogie + 1, Xm, Xc,
                simple[static_cast<std::size_t>(bogie)] / samples);
    // 0.5 %: what is left of the carbody's ringing in the 2 s mean, the frames' inertia in
    // pitch (its rate of change of spin is not steady: the creepage falls as the speed rises),
    // and the second-order terms of the rotations the first-order model does not have.
    EXPECT_NEAR(Xm, Xc, 5e-3 * Xc);
    EXPECT_GT(Xc, 0.0);  // the leading axle unloads
  }
}


// (d) Energy: the drives' work on the wheelsets and bogie frames ∫Σ T_axle (ω_w − θ̇_bogie) dt
// goes into the train's kinetic energy and the creep dissipation of all wheels; on the motor
// side ∫T_e ω_m = that work + gear and coupling losses + the drives' stored energy. Level,
// straight, perfect track, two cars (a motor car pulling a trailer through the car ends).
TEST(MultibodyTraction, DriveWorkGoesIntoKineticEnergyAndCreepDissipation) {
  std::string s = oneMotorCar(6.0e4);
  s.replace(s.find("formation: [motor]"), 18, "formation: [motor, trailer]");
  MultibodyTrain train("multibody_train", trainConfig(s), fixture().contact, fixture().straight, nullptr);
  train.initialize(0.0);
  const double E0 = kineticEnergy(train), S0 = train.drives()->storedEnergy();
  run(train, 0.0, 2.0);
  const MultibodyDrives& d = *train.drives();
  double airgap = 0, losses = 0, wheel = 0, creep = 0;
  for (std::size_t a = 0; a < d.axleCount(); ++a)
    airgap += d.energy(a, MultibodyDrives::kAirgap), losses += d.energy(a, MultibodyDrives::kLosses), wheel += d.energy(a, MultibodyDrives::kWheelWork);
  for (std::size_t i = 0; i < train.carCount(); ++i) creep += d.creepDissipation(i);
  const double dE = kineticEnergy(train) - E0, dS = d.storedEnergy() - S0;
  std::printf("air gap %.1f J, losses %.1f J, stored %.1f J, wheel work %.1f J; dKE %.1f J, creep %.1f J; residuals motor %.3e, train %.3e\n",
              airgap, losses, dS, wheel, dE, creep, (airgap - losses - dS - wheel) / wheel, (wheel - dE - creep) / wheel);
  // Motor side: the powers are integrated by Zhai's second-order rule, the stored energy is
  // formed from the states integrated by the same rule; they differ by its second-order error
  // on the rotor–coupling mode the notch's rise rings, ≈ (ωh)² × stored = (200 rad/s ×
  // 2.5e-4 s)² × 19 kJ ≈ 50 J = 1.4e-5 of the work: 2e-5.
  EXPECT_NEAR(airgap - losses - dS, wheel, 2e-5 * wheel);
  // Train side: what is not in the balance — the suspension's and car ends' elastic energy
  // (½F²/k ≈ 20 J per bogie for ~20 kN through the 8.2 MN/m rod and air springs, ~30 J in the
  // coupler) and their damping of the start transient, the Hertz springs' energy — is of the
  // order of 6e-5 of the work (≈ 3.3 MJ); 1e-4.
  EXPECT_NEAR(wheel, dE + creep, 1e-4 * wheel);
}

// (e) Restart bitwise from the component's checkpoint, and 1 against 2 threads with two
// partitions: the drives' states and the frames' motion are in the checkpoint, the frames'
// acceleration is formed serially in car order.
TEST(MultibodyTraction, RestartAndThreadsGiveBitwiseTheSameResults) {
  std::string s = oneMotorCar(6.0e4, "  low_adhesion: [{from: 105.0, to: 110.0, friction_scale: 0.3}]\n");
  s.replace(s.find("formation: [motor]"), 18, "formation: [motor, trailer, motor]\npartitions: 2");
  const MultibodyTrainConfig c = trainConfig(s);
  const StateArchive one = runAcrossARestart(c, 1, 0.4, 0.4), two = runAcrossARestart(c, 2, 0.4, 0.4),
                     restarted = runAcrossARestart(c, 1, 0.2, 0.4);
  omp_set_num_threads(1);
  EXPECT_TRUE(one == two);
  EXPECT_TRUE(one == restarted);
  for (const auto& [key, values] : one.allReals())
    if (!restarted.has(key) || restarted.reals(key) != values) std::printf("differs after the restart: %s\n", key.c_str());
}

// (f) Loss of contact (traction_power.md §11.3, §12.12): while the only pantograph has no
// contact its current is zero and the DC link alone feeds the drives and auxiliaries, Ė = −P;
// a loss shorter than the hold-up C(U_dc² − U_min²)/(2P) leaves the torque alone, a longer one
// cuts the torque command when the link reaches its minimum voltage, and the torque source falls
// with its time constant (T = T0 e^(−t/τ)); contact back restores it. The loss is reported as the
// share of the time without contact.
TEST(MultibodyTraction, ContactLossCutsCurrentAndTorqueAfterTheDcLinkHoldUp) {
  const std::string el =
      "  electrical:\n    pantographs: [{car: 0}]\n"
      "    contact_loss: [{pantograph: 0, from: 1.0, to: 1.02}, {pantograph: 0, from: 1.5, to: 1.7}]\n";
  MultibodyTrain train("multibody_train", trainConfig(oneMotorCar(4.0e4, el)), fixture().contact, fixture().straight, nullptr);
  train.initialize(0.0);
  const MultibodyDrives& d = *train.drives();
  const auto& e = *d.config().electrical;
  const double h = 1e-3;
  run(train, 0.0, 1.0);
  const double T0 = d.axle(0).out.motor_torque;
  EXPECT_NEAR(d.pantographCurrent(0), d.pantographPower() / e.nominal_voltage, 1e-9 * d.pantographPower() / e.nominal_voltage);
  double t_cut = -1, min_short = 1e30;
  for (long k = 1000; k < 1500; ++k) {
    train.advance(static_cast<double>(k) * h, h);
    const double t = static_cast<double>(k + 1) * h;
    if (t > 1.0 && t <= 1.02) {
      EXPECT_EQ(d.pantographCurrent(0), 0.0);
    }
    min_short = std::min(min_short, d.tractionFactor());
  }
  EXPECT_EQ(min_short, 1.0);  // 20 ms < the hold-up: no dip
  const double P0 = d.pantographPower();  // the power the link will feed (constant torque: it rises with the speed by < 1e-3 over 30 ms)
  const double hold = e.dc_capacitance * (e.dc_voltage * e.dc_voltage - e.dc_min_voltage * e.dc_min_voltage) / (2.0 * P0);
  std::printf("P %.4g W, hold-up %.2f ms\n", P0, 1e3 * hold);
  std::vector<double> torque;
  for (long k = 1500; k < 2000; ++k) {
    train.advance(static_cast<double>(k) * h, h);
    const double t = static_cast<double>(k) * h;  // the step's start, where the supply was updated
    if (t >= 1.5 && t < 1.7) {
      EXPECT_EQ(d.pantographCurrent(0), 0.0);
    }
    if (t_cut < 0 && d.tractionFactor() == 0.0) t_cut = t;
    torque.push_back(d.axle(0).out.motor_torque);
  }
  std::printf("traction cut at %.4f s (hold-up from 1.5 s: %.4f s)\n", t_cut, 1.5 + hold);
  // The link is drawn per macro step ahead (the step's energy at its start): traction stops at
  // the start of the step in which the link would pass its minimum, within one step before
  // the hold-up (the power rises with the speed by < 1e-3 over it).
  EXPECT_GT(t_cut, 1.5 + hold - h - 1e-3 * hold);
  EXPECT_LE(t_cut, 1.5 + hold + 1e-3 * hold);
  // The torque from the cut (its command zero from the step starting at t_cut) falls as
  // e^(−t/τ); the drives' rates take the new command from their next evaluation, so the fall
  // starts up to one car step (0.25 ms) late: e^(−t/τ) ≤ T/T_cut ≤ e^(−(t − 0.25 ms)/τ), after τ and 3τ
  // (Zhai's rule on the lag itself: (h/τ)² ≈ 6e-4, the 1e-3 margin).
  const std::size_t i0 = static_cast<std::size_t>(std::lround((t_cut - 1.5) / h));
  const double T_cut = torque[i0 - 1], tau = d.config().drive.torque_time_constant, late = 2.5e-4;
  for (int n : {10, 30}) {
    const double r = torque[i0 - 1 + static_cast<std::size_t>(n)] / T_cut, t = n * h;
    std::printf("after %.0f ms: T/T_cut %.5f (e^-t/tau %.5f)\n", 1e3 * t, r, std::exp(-t / tau));
    EXPECT_GE(r, std::exp(-t / tau) * (1.0 - 1e-3));
    EXPECT_LE(r, std::exp(-(t - late) / tau) * (1.0 + 1e-3));
  }
  EXPECT_NEAR(T_cut, T0, 1e-3 * T0);
  // Contact back at 1.7 s: the link recharges, the torque returns to its command.
  EXPECT_EQ(d.tractionFactor(), 1.0);
  EXPECT_NEAR(d.axle(0).out.motor_torque, T0, 1e-3 * T0);
  EXPECT_NEAR(d.contactLossTime(0), 0.02 + 0.2, 1e-9);  // 11 % of the 2 s
}

namespace {
// The library's traction section (drives, envelopes, brakes) for the multibody train with the
// longitudinal library's Davis terms per car, plus `more` (YAML lines inside traction).
std::string libraryTraction(const std::string& formation, double speed, const std::string& more, double step = 2.5e-4) {
  char buf[4096];
  std::snprintf(buf, sizeof buf,
                "formation: %s\nspeed: %.17g\nstart: 100.0\nlongitudinal_motion: free\n"
                "integrator: {method: zhai, step: %.17g}\n"
                "traction:\n"
                "  include: ../library/traction_crh380a_multibody.yaml\n%s",
                formation.c_str(), speed, step, more.c_str());
  return buf;
}

// Lead car's chainage along the line: its frame plus its carbody's x relative to it.
double leadChainage(const MultibodyTrain& t) {
  const vehicle::Car& c = t.car(0);
  return c.chainageAt(c.time()) + c.q()(6 * c.model().description().carbody);
}
double leadSpeed(const MultibodyTrain& t) {
  const vehicle::Car& c = t.car(0);
  return t.frameSpeed() + c.v()(6 * c.model().description().carbody);
}

// The longitudinal train of the same library (cases/library/traction_crh380a.yaml), with `more`.
train::LongitudinalTrainConfig longitudinal(const std::string& more) {
  train::LongitudinalTrainConfig c;
  io::readConfig(io::ConfigTree::parse("include: ../library/traction_crh380a.yaml\n" + more, vehicle_test::sourcePath("cases/train/test_longitudinal.yaml")), c);
  return c;
}
}  // namespace

// (g) Emergency brake from 350 km/h (pneumatic only, 1.1 m/s² of the train's mass through the
// brake cylinders' 0.8 s lag, the Davis resistance of the longitudinal library per car) on a
// motor car + trailer of multibody cars against the longitudinal train of the same two cars
// (the same rule: shares by mass, discs on every wheelset of the multibody cars; the
// longitudinal train's gear inertia set to 0 so that both carry the same rotating masses: the
// wheelsets' 76 kg m² and the rotors' J_m i²). What differs is the wheel-rail side: the
// multibody wheelsets transmit the disc torque through Polach creep under the axle loads the
// bogies' pitch shifts, the longitudinal train's through its slip curve at static loads — the
// speed the creep costs is not lost motion of the carbody, so both decelerate alike. Down to
// 90 km/h (25 m/s), where the explicit step (0.25 ms) still resolves the spin's creep damping
// (2 f11 r0²/(V J) h ≈ 0.54 there).
TEST(MultibodyBrake, EmergencyBrakeFrom350AgainstTheLongitudinalTrain) {
  const double v0 = 350.0 / 3.6, v_end = 25.0;
  const std::string driver = "  driver: {mode: notch_time, at: [0.0], notch: [0.0], emergency_time: 0.0}\n";
  MultibodyTrain mb("multibody_train", trainConfig(libraryTraction("[motor, trailer]", v0, driver)), fixture().contact, fixture().straight, nullptr);
  mb.initialize(0.0);
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "formation: [motor, trailer]\ntime_step: 1.0e-3\ninitial_speed: %.17g\n"
                "traction:\n  drive: {gear_inertia: 0.0}\n  electrical: {pantographs: [{car: 0}]}\n  driver: {mode: notch_time, at: [0.0], notch: [0.0], emergency_time: 0.0}\n", v0);
  const train::LongitudinalTrainConfig lc = longitudinal(buf);
  train::LongitudinalTrainModel lm(lc);
  train::LongitudinalTrainState ls = lm.initialState();
  const double x_mb0 = leadChainage(mb), x_lt0 = ls.x[0];
  std::vector<double> v_mb{v0}, v_lt{v0}, x_mb{0.0}, x_lt{0.0};
  double t = 0;
  while (v_mb.back() > v_end && t < 100.0) {
    run(mb, t, t + 1.0);
    for (int k = 0; k < 1000; ++k) lm.step(ls, 1e-3);
    t += 1.0;
    v_mb.push_back(leadSpeed(mb)), x_mb.push_back(leadChainage(mb) - x_mb0);
    v_lt.push_back(ls.v[0]), x_lt.push_back(ls.x[0] - x_lt0);
  }
  ASSERT_LT(t, 100.0);
  // Distance to v_end (linear interpolation between the 1 s samples, the same for both).
  auto distanceTo = [&](const std::vector<double>& v, const std::vector<double>& x) {
    for (std::size_t k = 1; k < v.size(); ++k)
      if (v[k] <= v_end) return x[k - 1] + (x[k] - x[k - 1]) * (v[k - 1] - v_end) / (v[k - 1] - v[k]);
    return -1.0;
  };
  const double d_mb = distanceTo(v_mb, x_mb), d_lt = distanceTo(v_lt, x_lt);
  double worst = 0;
  for (std::size_t k = 2; k < v_mb.size(); ++k) {  // mean deceleration over each second after the cylinders' first second
    const double a_mb = v_mb[k - 1] - v_mb[k], a_lt = v_lt[k - 1] - v_lt[k];
    worst = std::max(worst, std::abs(a_mb - a_lt) / a_lt);
  }
  std::printf("[figure] emergency brake 350 -> 90 km/h in %.0f s: distance multibody %.2f m, longitudinal %.2f m (%.2e); worst 1-s deceleration "
              "difference %.2e; at the end: pneumatic demand %.1f N, resistance %.1f N, speeds %.4f / %.4f m/s\n",
              t, d_mb, d_lt, (d_mb - d_lt) / d_lt, worst, mb.drives()->pneumaticForce(), mb.drives()->resistanceForce(), v_mb.back(), v_lt.back());
  // The same forces on the same masses: what is left are the multibody cars' suspension and
  // car-end transients (the brake's onset sets the carbodies pitching on their air springs,
  // ~1 Hz, lightly damped; over 1 s windows they shift the mean deceleration by up to ~1e-3)
  // and the frames' one-macro-step lag (1 ms on 60 s). 0.5 % on each second's deceleration
  // and 1e-3 on the distance.
  EXPECT_NEAR(d_mb, d_lt, 1e-3 * d_lt);
  EXPECT_LT(worst, 5e-3);
  // The wheelsets did not skid (dry rail: μ ≈ 0.11 needed against Polach's 0.3+).
  for (std::size_t w = 0; w < mb.drives()->wheelsetCount(); ++w) EXPECT_EQ(mb.drives()->slideFactor(w), 1.0);
}

// (h) Braking energy: a blended service brake from 350 km/h on a motor car + trailer — the
// electric brake (a constant 50 kN envelope here, so that the discs take the rest of the
// 0.9 m/s² demand on both cars) regenerates through the drives, the discs dissipate on every
// wheelset, the Davis resistance on the carbodies: the kinetic energy the train loses (bodies'
// translation and rotation, the rotors') = regenerated at the air gap + gear and coupling losses
// + discs + resistance + creep dissipation of all wheels.
TEST(MultibodyBrake, BrakingEnergyBalance) {
  const std::string more =
      "  driver: {mode: notch_time, at: [0.0], notch: [-1.0], jerk_limit: 2.0}\n"
      "  electric_brake: {pieces: [{a: 5.0e4}]}\n";
  MultibodyTrain train("multibody_train", trainConfig(libraryTraction("[motor, trailer]", 350.0 / 3.6, more)), fixture().contact, fixture().straight, nullptr);
  train.initialize(0.0);
  const double E0 = kineticEnergy(train), S0 = train.drives()->storedEnergy();
  run(train, 0.0, 3.0);
  const MultibodyDrives& d = *train.drives();
  double airgap = 0, losses = 0, creep = 0, disc = 0, res = 0;
  for (std::size_t a = 0; a < d.axleCount(); ++a) airgap += d.energy(a, MultibodyDrives::kAirgap), losses += d.energy(a, MultibodyDrives::kLosses);
  for (std::size_t i = 0; i < train.carCount(); ++i) creep += d.creepDissipation(i), res += d.resistanceWork(i);
  for (std::size_t w = 0; w < d.wheelsetCount(); ++w) disc += d.discDissipation(w);
  const double lost = E0 - kineticEnergy(train) - (d.storedEnergy() - S0);
  const double residual = (lost - (-airgap + losses + disc + res + creep)) / lost;
  std::printf("[figure] braking energy, 3 s from 350 km/h: kinetic lost %.1f J = regenerated %.1f + gear/coupling %.1f + discs %.1f + resistance %.1f "
              "+ creep %.1f J; residual %.3e\n", lost, -airgap, losses, disc, res, creep, residual);
  // Both brakes and the resistance really act (a balance of zeros cannot fail).
  EXPECT_GT(-airgap, 0.1 * lost);
  EXPECT_GT(disc, 0.1 * lost);
  EXPECT_GT(res, 1e-3 * lost);
  EXPECT_GT(creep, 0.0);
  // Not in the balance: the suspension's and car ends' elastic energy and their damping of the
  // brake's onset (tens of J, as in (d)) against ~2e7 J; Zhai's second-order rule on the powers
  // and the states alike. 1e-4, the bound of (d).
  EXPECT_LT(std::abs(residual), 1e-4);
}

// (i) Wheel-slide protection on a low-adhesion section: the emergency brake (1.1 m/s², more
// than the contaminated rail — the contact's friction × 0.15 from 100 m on — carries) locks the
// wheelsets without protection; with it every wheelset's disc torque is cut when its slip passes
// the 0.4 m/s set point and ramped back below, so the slip stays near the set point.
TEST(MultibodyBrake, SlideProtectionHoldsTheCreepNearItsSetPointOnLowAdhesion) {
  auto runWith = [&](bool protect, double& mean_slip, double& max_slip) {
    std::string more = "  driver: {mode: notch_time, at: [0.0], notch: [0.0], emergency_time: 0.0}\n"
                       "  low_adhesion: [{from: 0.0, to: 10000.0, friction_scale: 0.15}]\n";
    if (!protect) more += "  brake: {slide_protection: {enabled: false}}\n";
    MultibodyTrain train("multibody_train", trainConfig(libraryTraction("[motor]", 30.0, more)), fixture().contact, fixture().straight, nullptr);
    train.initialize(0.0);
    run(train, 0.0, 1.5);
    mean_slip = max_slip = 0;
    int n = 0;
    for (long k = 1500; k < 3500; ++k) {
      train.advance(static_cast<double>(k) * 1e-3, 1e-3);
      const MultibodyDrives& d = *train.drives();
      for (std::size_t w = 0; w < d.wheelsetCount(); ++w) {
        const double slip = std::abs(d.wheelset(w).slip_speed);
        mean_slip += slip, max_slip = std::max(max_slip, slip), ++n;
      }
    }
    mean_slip /= n;
  };
  double slip, max_slip, slip_off, max_off;
  runWith(true, slip, max_slip);
  runWith(false, slip_off, max_off);
  std::printf("[figure] slide protection: mean |slip| %.3f m/s (max %.3f, set 0.4); without: mean %.3f m/s (max %.3f)\n", slip, max_slip, slip_off, max_off);
  EXPECT_GT(slip_off, 10 * 0.4);  // unprotected: the wheelsets slide (falling friction)
  // The cut-and-ramp law (tested for traction in (b)) cycles the slip below the set point with
  // overshoots above it: a mean under the set point, every sample under twice it.
  EXPECT_GT(slip, 0.0);
  EXPECT_LT(slip, 0.4);
  EXPECT_LT(max_slip, 2.0 * 0.4);
}

// (j) The dq induction motor under indirect FOC against the torque source on the multibody
// train: the traction start of (a) (40 kN on one motor car) with either motor model gives the
// same wheel-rail force. With exact machine parameters indirect FOC sets the rotor flux and the
// torque exactly in the steady state; it is open loop in torque, though: during the notch's
// jerk-limited rise the q current lags its reference by the current loops' 1/ω_c = 0.8 ms while
// the slip frequency is set from the reference, so the rotor flux leaves its axis and its set
// point, and that error decays only with the rotor's time constant τ_r = L_r/R_r = 0.82 s
// (measured: 3.4e-4 of the torque and of the flux at 1.5 s). At 3 s, e^(−1.5/0.82) = 0.16 of it
// is left (≈ 6e-5): 2e-4 on torque, flux and force; the lag of the notch's approach
// (τ − 1/ω_c) × 1e-4/s ≈ 1e-6 is below that.
TEST(MultibodyTraction, DqMotorGivesTheTorqueSourcesTractiveEffort) {
  auto force = [&](const std::string& model, double& accel, double& torque, double& id, double& psi) {
    std::string s = oneMotorCar(4.0e4);
    s.replace(s.find("motor_model: torque_source"), 26, "motor_model: " + model);
    MultibodyTrain train("multibody_train", trainConfig(s), fixture().contact, fixture().straight, nullptr);
    train.initialize(0.0);
    run(train, 0.0, 3.0);
    const MultibodyDrives& d = *train.drives();
    double f = 0;
    for (std::size_t a = 0; a < d.axleCount(); ++a) f += d.axle(a).creep_force;
    accel = train.frameAcceleration(), torque = d.axle(0).out.motor_torque;
    id = d.state(0)[traction::kMountedCurrentD], psi = d.state(0)[traction::kMountedFluxD];
    return f;
  };
  double a_ts, t_ts, a_dq, t_dq, id, psi, dummy;
  const double f_ts = force("torque_source", a_ts, t_ts, dummy, dummy);
  const double f_dq = force("induction_foc", a_dq, t_dq, id, psi);
  const traction::InductionMotorParameters m = trainConfig(oneMotorCar(4.0e4)).traction->drive.motor;  // a copy: the config is a temporary
  std::printf("[figure] dq/FOC vs torque source: creep force %.3f / %.3f N (%.2e), T_e %.4f / %.4f N m, acceleration %.6f / %.6f m/s^2; psi_r %.6f Wb = L_m i_d %.6f\n",
              f_dq, f_ts, (f_dq - f_ts) / f_ts, t_dq, t_ts, a_dq, a_ts, psi, m.magnetizing_inductance * id);
  EXPECT_NEAR(f_dq, f_ts, 2e-4 * f_ts);
  EXPECT_NEAR(t_dq, t_ts, 2e-4 * t_ts);
  EXPECT_NEAR(a_dq, a_ts, 2e-4 * a_ts);
  // The flux loop: ψ_r at its set point and ψ_r = L_m i_sd (the d current loop holds i_sd* =
  // ψ*/L_m), to the same decaying misalignment.
  EXPECT_NEAR(psi, m.flux_reference, 2e-4 * m.flux_reference);
  EXPECT_NEAR(m.magnetizing_inductance * id, psi, 2e-4 * psi);
}

namespace {
struct SupplyCase {
  power_supply::PowerSupplyConfig power_supply;
  template <class V>
  void visit(V& v) {
    v.section("power_supply", power_supply, {"", "power supply"}, true);
  }
};
}  // namespace

// (k) The multibody train on the 2x25 kV network: one motor car under 80 kN at 15 km from an
// ideal substation (one track of the library's conductors, rails earthed at the source only, the
// feeder open: the current goes out in the contact line and back in the rails), constant-power
// load. Each exchange the train's pantograph power P = Σ T_e ω_m η_gear / η + P_aux loads the
// network at the pantograph's chainage, the network's voltage comes back; a traction limit
// from 27.5 kV down to 26.5 kV (steeper than the default 19 -> 17.5 kV, so that this drop reaches
// it) cuts the tractive effort. Checked: the voltage against the closed form
// U = U0 − Z_loop L P / conj(U) (solved here by fixed point), the network's power against the
// drives' own, and the torque against the limit at the voltage the train holds.
TEST(MultibodyTraction, OnTheNetworkVoltageDropAndTheTractionLimit) {
  SupplyCase sc;
  io::readConfig(io::ConfigTree::parse("power_supply:\n  include: library/power_2x25kv_at.yaml\n  start: 0\n  end: 20000\n"
                                       "  line:\n    tracks: [{offset: 0}]\n    rail_earth_conductance: 0\n"
                                       "  substations: [{name: s, chainage: 0, ideal: true, secondary_voltage: 27500}]\n"
                                       "  load: {model: constant_power, limitation: false}\n",
                                       vehicle_test::sourcePath("cases/test.yaml")),
                 sc);
  std::string s = oneMotorCar(8.0e4,
                              "  electrical:\n    pantographs: [{car: 0}]\n    hysteresis: 0.0\n"
                              "    traction_limit: {voltage: [26500.0, 27500.0], factor: [0.0, 1.0]}\n");
  s.replace(s.find("start: 100.0"), 12, "start: 15000.0");
  MultibodyTrain train("multibody_train", trainConfig(s), fixture().contact, fixture().straight, nullptr);
  power_supply::TractionPowerSupply ps("power_supply", sc.power_supply);
  coupling::TrainOnPowerSupply link("train_supply", 1, train, ps, sc.power_supply, 0);
  train.initialize(0.0);
  ps.initialize(0.0);
  const double h = 1e-3;
  double p_train = 0, e_train = 0, e_net = 0, u_held = 0;
  for (long k = 0; k < 1500; ++k) {
    const double t = static_cast<double>(k) * h;
    link.exchange(t);
    p_train = train.pantographPower(0);
    u_held = ps.pantographVoltage(0);
    train.advance(t, h);
    ps.advance(t, h);
    e_train += p_train * h, e_net += ps.network().pantographs()[0].load.power * h;
  }
  const MultibodyDrives& d = *train.drives();
  const auto& el = *d.config().electrical;
  // The network solved for the power the train drew at the last exchange, at its chainage.
  const double P = ps.network().pantographs()[0].load.power, L = ps.network().pantographs()[0].chainage / 1000.0;
  EXPECT_EQ(P, p_train);
  double wheel = 0;
  for (std::size_t a = 0; a < d.axleCount(); ++a) wheel += d.axle(a).out.airgap_power * d.config().drive.gear_efficiency;
  EXPECT_NEAR(d.pantographPower(), wheel / el.efficiency + el.auxiliary_power, 1e-12 * P);
  const power_supply::ComplexMatrix& z = ps.network().lineImpedance();
  const power_supply::Complex zl = (z(0, 0) + z(1, 1) - 2.0 * z(0, 1)) * L;
  power_supply::Complex u = 27.5e3;
  for (int it = 0; it < 100; ++it) u = 27.5e3 - zl * P / std::conj(u);
  const double U = ps.pantographVoltage(0);
  // The train holds the voltage of the network's solve before its last step (one exchange
  // late); the limit read it (no hysteresis) at the step's start.
  EXPECT_EQ(d.supplyVoltage(0), u_held);
  const double f = el.traction_limit.at(u_held);
  std::printf("[figure] multibody train on the network at %.2f km: P %.4g W, U %.2f V (closed form %.2f V), traction factor %.4f, "
              "T_e %.2f N m of %.2f commanded at full notch; energy at the pantograph %.6g J, on the network %.6g J\n",
              L, P, U, std::abs(u), f, d.axle(0).out.motor_torque, d.torqueCommand(1.0, train.frameSpeed()), e_train, e_net);
  // Newton's tolerance on the network's voltages (2.5e-5 V, the network test's) and the fixed
  // point's convergence (contraction |Z L P|/U² ≈ 1e-3 per iteration).
  EXPECT_NEAR(U, std::abs(u), 1e-3);
  EXPECT_LT(U, 27.5e3 - 200.0);  // a real drop (the check can fail)
  EXPECT_GT(f, 0.05);
  EXPECT_LT(f, 0.95);  // the limit acts
  // The torque follows the limited command (torque-source lag 10 ms; the voltage one exchange
  // old and the speed's rise over 1 ms move it by < 1e-4).
  EXPECT_EQ(d.tractionFactor(), f);
  EXPECT_NEAR(d.axle(0).out.motor_torque, f * d.torqueCommand(1.0, train.frameSpeed()), 2e-3 * d.axle(0).out.motor_torque);
  // The energy the network delivered to the pantograph is the energy the train drew (the same
  // power at every exchange).
  EXPECT_NEAR(e_net, e_train, 1e-12 * e_train);
}

// (k') Loss of contact on the network (the electro-mechanical loop, from the contact
// state that exists: a prescribed contact_loss interval — the pantograph–catenary contact force
// of a pantograph on a freely moving car is not available, README): the 80 kN car of (k) on the
// network, its pantograph without contact from 0.6 to 1.0 s. While it has none: no current, and
// the network sees no load — its pantograph node's power is 0 and the voltage there is the
// ideal source's 27.5 kV (no current, no drop: Newton's 2.5e-5 V); the DC link carries the
// drives for its hold-up C(U_dc² − U_min²)/(2P), then the torque falls with the torque source's
// τ (e^(−4) after 40 ms, plus the one car step the rates lag: (f)); contact back at 1.0 s
// reloads the network with the power the drives draw again.
TEST(MultibodyTraction, LossOfContactOnTheNetworkLeavesItWithoutLoadAndCutsTheTorque) {
  SupplyCase sc;
  io::readConfig(io::ConfigTree::parse("power_supply:\n  include: library/power_2x25kv_at.yaml\n  start: 0\n  end: 20000\n"
                                       "  line:\n    tracks: [{offset: 0}]\n    rail_earth_conductance: 0\n"
                                       "  substations: [{name: s, chainage: 0, ideal: true, secondary_voltage: 27500}]\n"
                                       "  load: {model: constant_power, limitation: false}\n",
                                       vehicle_test::sourcePath("cases/test.yaml")),
                 sc);
  std::string s = oneMotorCar(8.0e4, "  electrical:\n    pantographs: [{car: 0}]\n    contact_loss: [{pantograph: 0, from: 1.0, to: 1.4}]\n");
  s.replace(s.find("start: 100.0"), 12, "start: 15000.0");
  MultibodyTrain train("multibody_train", trainConfig(s), fixture().contact, fixture().straight, nullptr);
  power_supply::TractionPowerSupply ps("power_supply", sc.power_supply);
  coupling::TrainOnPowerSupply link("train_supply", 1, train, ps, sc.power_supply, 0);
  train.initialize(0.0);
  ps.initialize(0.0);
  const double h = 1e-3;
  const MultibodyDrives& d = *train.drives();
  double T0 = 0, P0 = 0, drop0 = 0, max_load = 0, max_drop = 0, max_current = 0, t_cut = -1, T_cut = 0, T_after = 0;
  for (long k = 0; k < 1600; ++k) {
    const double t = static_cast<double>(k) * h;
    link.exchange(t);
    const double T_start = d.axle(0).out.motor_torque;  // at t, before the step
    if (k == 999) T0 = d.axle(0).out.motor_torque, P0 = train.pantographPower(0), drop0 = 27.5e3 - ps.pantographVoltage(0);
    train.advance(t, h);
    ps.advance(t, h);
    // The network's solve of this step saw the train at the step's start (the exchange at t).
    if (t >= 1.0 + h && t < 1.4) {
      max_load = std::max(max_load, std::abs(ps.network().pantographs()[0].load.power));
      max_drop = std::max(max_drop, 27.5e3 - ps.pantographVoltage(0));
      max_current = std::max(max_current, d.pantographCurrent(0));
    }
    // The torque at the cut (the start of the step whose supply update cut the command) and 40 ms
    // after it (the end of the step starting 39 ms later).
    if (t_cut < 0 && d.tractionFactor() == 0.0) t_cut = t, T_cut = T_start;
    if (t_cut > 0 && std::abs(t + h - (t_cut + 0.04)) < 0.5 * h) T_after = d.axle(0).out.motor_torque;
  }
  const auto& e = *d.config().electrical;
  const double hold = e.dc_capacitance * (e.dc_voltage * e.dc_voltage - e.dc_min_voltage * e.dc_min_voltage) / (2.0 * P0);
  std::printf("[figure] loss of contact on the network 1.0-1.4 s: network load %.3g W, largest drop %.3g V, current %.3g A during the loss; traction cut "
              "at %.4f s (hold-up from 1.0 s: %.4f s); T/T_cut 40 ms later %.4f (e^-4 %.4f); after: P %.4g W (before %.4g W), drop %.1f V (before %.1f V)\n",
              max_load, max_drop, max_current, t_cut, 1.0 + hold, T_after / T_cut, std::exp(-4.0), ps.network().pantographs()[0].load.power, P0,
              27.5e3 - ps.pantographVoltage(0), drop0);
  EXPECT_EQ(max_load, 0.0);
  EXPECT_EQ(max_current, 0.0);
  EXPECT_LT(std::abs(max_drop), 1e-3);
  EXPECT_NEAR(T_cut, T0, 2e-3 * T0);  // the link carried the drives until then
  // (f)'s bounds: the cut within one macro step before the hold-up, the fall e^(−t/τ) with the
  // rates one car step (0.25 ms) late.
  EXPECT_GT(t_cut, 1.0 + hold - h - 1e-3 * hold);
  EXPECT_LE(t_cut, 1.0 + hold + 1e-3 * hold);
  EXPECT_GE(T_after / T_cut, std::exp(-4.0) * (1.0 - 1e-3));
  EXPECT_LE(T_after / T_cut, std::exp(-(0.04 - 2.5e-4) / 0.01) * (1.0 + 1e-3));
  // Contact back: the network carries the train's load again (the torque is back within τ; the
  // power and the drop 0.2 s later are those before the loss, up by the speed gained, < 3 %).
  EXPECT_NEAR(ps.network().pantographs()[0].load.power, P0, 0.03 * P0);
  EXPECT_NEAR(27.5e3 - ps.pantographVoltage(0), drop0, 0.03 * drop0);
}

namespace {
// Amplitude of the axle torque of axle 0 at frequency f over [from, from + window] (whole
// periods, sampled at the macro steps), after a run-in to `from`.
double rippleResponse(const std::string& yaml, double f, double from, double window) {
  MultibodyTrain train("multibody_train", trainConfig(yaml), fixture().contact, fixture().straight, nullptr);
  train.initialize(0.0);
  run(train, 0.0, from);
  const double h = 1e-3;
  std::complex<double> sum = 0;
  const long n = std::lround(window / h);
  for (long k = 0; k < n; ++k) {
    const double t = from + static_cast<double>(k) * h;
    train.advance(t, h);
    sum += train.drives()->axle(0).out.axle_torque * std::exp(std::complex<double>(0.0, -2.0 * std::numbers::pi * f * (t + h)));
  }
  return 2.0 * std::abs(sum) / static_cast<double>(n);
}
}  // namespace

// (l) Torque ripple (traction_power.md §5): the averaged motor models (torque source, dq/FOC with
// an averaged inverter) produce none, so the ripple is the §5 MBS form on the air-gap torque,
// T_e [1 + a sin 2πft]: 2 % on the 40 kN start of (a) at 30 m/s, swept over 30–40 Hz and at
// 100 Hz (the 4QC's DC-link beat). The multibody wheelset is one rigid body (no wheel-against-
// wheel axle torsion, the longitudinal drive's 106 Hz mode): the torsional mode the ripple
// excites is the drive chain's, the rotor J_m against the wheelset through the coupling k_c, c_c
// and the gear. Two-disc closed form, the wheelset's J_w referred to the motor, J' = J_w/(i²η):
// the axle torque per unit motor-torque ripple
//   H = iη (K/(J_m s²)) / [1 + K/(J_m s²) + K/(J' s²)], K = k_c + c_c s,
// natural frequency √(k_c(1/J_m + 1/J'))/2π; with the wheelset held (J' → ∞) √(k_c/J_m)/2π.
// The wheelset is neither free nor held: its creep ties it to the rail and, through its
// translation on the primary suspension, to the bogie, so its effective inertia lies between
// J' and ∞ — the measured mode must lie between the two frequencies, and at 100 Hz, above it,
// where the rotor's inertia decides (|H| of the two limits 4 % apart), the amplitude between the
// two limits' amplitudes.
TEST(MultibodyTraction, TorqueRippleExcitesTheDriveChainsTorsionalModeBetweenTheTwoDiscLimits) {
  const traction::DriveConfig dc = trainConfig(oneMotorCar(4.0e4)).traction->drive;  // a copy: the config is a temporary
  const double r0 = fixture().contact.rollingRadius(), Jw = 76.0, a = 0.02;
  const double i = dc.gear_ratio, eta = dc.gear_efficiency, Jm = dc.rotor_inertia, kc = dc.coupling_stiffness, cc = dc.coupling_damping;
  const double Te = 4.0e4 / 4 * r0 / (i * eta), Jp = Jw / (i * i * eta);
  auto yaml = [&](double f) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "  torque_ripple: [{frequency: %.17g, amplitude: %.17g}]\n", f, a);
    return oneMotorCar(4.0e4, buf);
  };
  auto closed = [&](double f, bool held) {
    const std::complex<double> s(0.0, 2.0 * std::numbers::pi * f), K = kc + cc * s;
    const std::complex<double> wheel = held ? 0.0 : K / (Jp * s * s);
    return std::abs(i * eta * (K / (Jm * s * s)) / (1.0 + K / (Jm * s * s) + wheel)) * a * Te;
  };
  const double f_free = std::sqrt(kc * (1 / Jm + 1 / Jp)) / (2 * std::numbers::pi), f_held = std::sqrt(kc / Jm) / (2 * std::numbers::pi);
  double f_peak = 0, peak = 0;
  for (double f = 30.0; f <= 40.0; f += 1.0) {
    const double amp = rippleResponse(yaml(f), f, 1.0, 1.0);
    std::printf("  %.0f Hz: axle-torque ripple %.1f N m\n", f, amp);
    if (amp > peak) peak = amp, f_peak = f;
  }
  const double a100 = rippleResponse(yaml(100.0), 100.0, 1.0, 0.5);
  std::printf("[figure] torque ripple 2 %% of T_e = %.1f N m (axle %.1f N m): axle-torque response peak %.1f N m at %.0f Hz (1 Hz grid); two-disc "
              "limits: free %.2f Hz, wheelset held %.2f Hz; at 100 Hz %.2f N m (limits: held %.2f, free %.2f N m)\n",
              Te, a * Te * i * eta, peak, f_peak, f_free, f_held, a100, closed(100.0, true), closed(100.0, false));
  // The peak on the 1 Hz grid (±0.5 Hz) between the limits; at 100 Hz between the limits'
  // amplitudes, 1 % margin for the ripple's harmonics through the creep law's curvature.
  EXPECT_GE(f_peak, f_held - 0.5);
  EXPECT_LE(f_peak, f_free + 0.5);
  EXPECT_GT(peak, 3.0 * a * Te * i * eta);  // a resonance: amplified, lightly damped by c_c and the creep
  EXPECT_GE(a100, 0.99 * closed(100.0, true));
  EXPECT_LE(a100, 1.01 * closed(100.0, false));
}

// (e') The same with the brakes: the library's blended service brake from 0.1 s and the
// emergency brake from 0.25 s on three cars (P = 2), a low-adhesion patch where the slide
// protection acts, the Davis resistance: the brake cylinders' state, the slide-protection
// factors and their Zhai history, the resistance and the energy integrals are in the checkpoint.
TEST(MultibodyBrake, RestartAndThreadsGiveBitwiseTheSameResultsWhileBraking) {
  const MultibodyTrainConfig c = trainConfig(
      libraryTraction("[motor, trailer, motor]\npartitions: 2", 40.0,
                      "  driver: {mode: notch_time, at: [0.0, 0.1], notch: [0.0, -1.0], jerk_limit: 5.0, emergency_time: 0.25}\n"
                      "  low_adhesion: [{from: 101.0, to: 115.0, friction_scale: 0.05}]\n"));
  auto minSlideFactor = [](double& k) {
    return [&k](const MultibodyTrain& t) {
      k = 1;
      for (std::size_t w = 0; w < t.drives()->wheelsetCount(); ++w) k = std::min(k, t.drives()->slideFactor(w));
    };
  };
  double k1, k2, k3;
  const StateArchive one = runAcrossARestart(c, 1, 0.6, 0.6, minSlideFactor(k1)), two = runAcrossARestart(c, 2, 0.6, 0.6, minSlideFactor(k2)),
                     restarted = runAcrossARestart(c, 1, 0.3, 0.6, minSlideFactor(k3));
  omp_set_num_threads(1);
  EXPECT_LT(k1, 1.0);  // the slide protection acted (the check exercises its state)
  EXPECT_TRUE(one == two);
  EXPECT_TRUE(one == restarted);
  for (const auto& [key, values] : one.allReals())
    if (!restarted.has(key) || restarted.reals(key) != values) std::printf("differs after the restart: %s\n", key.c_str());
}

namespace {
// The target-speed driver's case: one motor car (four torque-source drives) under a constant
// envelope F, Davis resistance R = a + b v + c v² on its carbody [chosen: 2 kN, 30 N s/m,
// 3 N s²/m² — 5.6 kN at 30 m/s], from 30 m/s to a target of 30.3 m/s. The controller: notch
// target k (v* − V) (k = speed_gain), the applied notch approaching it with the driver's 0.1 s
// lag under the jerk's rate limit (here 20 m/s³ over 0.9 m/s²: 22/s, never reached — the
// largest rate asked is k Δv / 0.1 s = 6/s), so the loop stays linear.
constexpr double kTargetForce = 4.0e4, kTargetGain = 2.0, kTargetV0 = 30.0, kTargetSpeed = 30.3;
constexpr double kDavisA = 2000.0, kDavisB = 30.0, kDavisC = 3.0;
std::string targetSpeedCar() {
  char buf[2048];
  std::snprintf(buf, sizeof buf,
                "formation: [motor]\nspeed: %.17g\nstart: 100.0\nlongitudinal_motion: free\n"
                "integrator: {method: zhai, step: 2.5e-4}\n"
                "traction:\n"
                "  car_types: [{name: motor, kind: motor, motored_axles: 4, resistance_a: %.17g, resistance_b: %.17g, resistance_c: %.17g},\n"
                "              {name: trailer, kind: trailer}]\n"
                "  drive: {motor_model: torque_source, torque_time_constant: 0.01, rotor_inertia: 5.0, coupling_stiffness: 2.0e5,\n"
                "          coupling_damping: 100.0, gear_ratio: 2.379, gear_efficiency: 0.975,\n"
                "          anti_slip: {enabled: true, slip_speed: 0.4, cut_rate: 20.0, ramp_rate: 0.5}}\n"
                "  tractive_effort: {pieces: [{a: %.17g}]}\n"
                "  driver: {mode: target_speed, at: [0.0], target_speed: [%.17g], speed_gain: %.17g, jerk_limit: 20.0}\n",
                kTargetV0, kDavisA, kDavisB, kDavisC, kTargetForce, kTargetSpeed, kTargetGain);
  return buf;
}
}  // namespace

// (m) The target-speed driver on the multibody train. Its design, linearised about the steady
// state (the envelope F constant here): M_eff V' = n F − R(V), τ_n n' = k (v* − V) − n, with
// M_eff the car's mass and its rotating parts (test (a)), τ_n = 0.1 s. Steady state: the notch
// n_s = R(v_s)/F and k (v* − v_s) F = R(v_s) — a proportional controller holds the speed
// R(v_s)/(kF) below its target (solved here as the quadratic it is), and the tractive force is
// the Davis resistance at v_s. About it, the characteristic polynomial
//   τ_n M_eff s² + (M_eff + τ_n R') s + (kF + R') = 0,  R' = b + 2c v_s,
// has two real roots (ζ > 1): no overshoot, and the error e(t) = A e^{s1 t} + B e^{s2 t} from
// e(0) = V0 − v_s, M_eff e'(0) = F δn(0) − R' e(0) with δn(0) = −n_s (the notch starts at 0)
// gives the settling time to 2 % of the initial error. Checked: no overshoot beyond the car's ringing, the settling time
// against the closed form's, the speed, notch and creep force at 6 s against v_s, R/F, R(v_s).
TEST(MultibodyDriver, TargetSpeedIsReachedAndHeldAsTheControllerDesignGives) {
  MultibodyTrain train("multibody_train", trainConfig(targetSpeedCar()), fixture().contact, fixture().straight, nullptr);
  train.initialize(0.0);
  const auto& dc = train.drives()->config().drive;
  const double r0 = fixture().contact.rollingRadius(), Jw = train.car(0).model().description().bodies[3].inertia[1];
  const double M = train.car(0).model().totalMass() + 4 * Jw / (r0 * r0) + 4 * dc.rotor_inertia * dc.gear_ratio * dc.gear_ratio * dc.gear_efficiency / (r0 * r0);
  const double k = kTargetGain, F = kTargetForce, tau = 0.1;
  auto R = [](double v) { return kDavisA + kDavisB * v + kDavisC * v * v; };
  // k (v* − v) F = a + b v + c v²: c v² + (b + kF) v + a − kF v* = 0, the positive root.
  const double qb = kDavisB + k * F, qc = kDavisA - k * F * kTargetSpeed;
  const double vs = (-qb + std::sqrt(qb * qb - 4 * kDavisC * qc)) / (2 * kDavisC);
  const double Rp = kDavisB + 2 * kDavisC * vs, ns = R(vs) / F;
  const double pa = tau * M, pb = M + tau * Rp, pc = k * F + Rp, disc = pb * pb - 4 * pa * pc;
  ASSERT_GT(disc, 0.0);  // overdamped by design
  const double s1 = (-pb + std::sqrt(disc)) / (2 * pa), s2 = (-pb - std::sqrt(disc)) / (2 * pa);
  // Initial conditions of the linear model: e = V − v_s, δn = n − n_s = −n_s (the notch starts at 0).
  const double e0 = kTargetV0 - vs, de0 = (F * (0.0 - ns) - Rp * e0) / M;  // M e' = F δn − R' e
  const double A = (de0 - s2 * e0) / (s1 - s2), B = e0 - A;
  auto closed = [&](double t) { return A * std::exp(s1 * t) + B * std::exp(s2 * t); };
  double t_settle_closed = 0;
  for (double t = 0; t < 10.0; t += 1e-4)
    if (std::abs(closed(t)) > 0.02 * std::abs(e0)) t_settle_closed = t;
  const double h = 1e-3;
  double overshoot = 0, t_settle = 0, worst = 0;
  for (long n = 0; n < 6000; ++n) {
    train.advance(static_cast<double>(n) * h, h);
    const double t = static_cast<double>(n + 1) * h, e = train.frameSpeed() - vs;
    overshoot = std::max(overshoot, e);
    if (std::abs(e) > 0.02 * std::abs(e0)) t_settle = t;
    worst = std::max(worst, std::abs(e - closed(t)));
  }
  double force = 0;
  for (std::size_t a = 0; a < train.drives()->axleCount(); ++a) force += train.drives()->axle(a).creep_force;
  std::printf("[figure] target-speed driver: v* %.4f m/s, steady v_s %.6f (closed form) / %.6f m/s (run at 6 s), notch %.6f / %.6f; "
              "poles %.4f, %.4f 1/s; settling (2 %% of %.4f m/s) %.3f s / %.3f s (closed form); overshoot above v_s %.2e m/s; largest "
              "difference to the closed form %.2e m/s; creep force %.2f N, Davis R(v_s) %.2f N\n",
              kTargetSpeed, vs, train.frameSpeed(), ns, train.notch(), s1, s2, e0, t_settle, t_settle_closed, overshoot, worst, force, R(vs));
  // Margins: the torque source's 10 ms lag and the notch's explicit update per 1 ms macro step
  // (h/τ_n = 1 %) move the closed form's poles by ~1 %: the settling time within 2 % + 20 ms.
  EXPECT_NEAR(t_settle, t_settle_closed, 0.02 * t_settle_closed + 0.02);
  // No overshoot: the error approaches 0 from below; what can show above v_s is the car's
  // ringing on the frames' speed, far below the 2 % band (1e-3 of e0 allowed).
  EXPECT_LT(overshoot, 1e-3 * std::abs(e0));
  EXPECT_LT(worst, 0.02 * std::abs(e0));  // the whole trace follows the linear design within its band
  // At 6 s the error left is e^{s1 6 s} ≈ 1e-5 of e0: the steady state, to the car's ringing.
  EXPECT_NEAR(train.frameSpeed(), vs, 1e-3 * std::abs(e0));
  EXPECT_NEAR(train.notch(), ns, 1e-3 * ns);
  // The tractive force at the rail is the Davis resistance at v_s (the creep forces carry it
  // to the carbody; 0.5 %: the wheelsets' and rotors' inertia at the remaining acceleration
  // and the suspension's ringing are far below).
  EXPECT_NEAR(force, R(vs), 5e-3 * R(vs));
}

// (m') Restart and threads bitwise while the target-speed controller acts (the applied notch,
// its only state, is in the checkpoint; the frames' speed it reads is too).
TEST(MultibodyDriver, TargetSpeedRestartGivesBitwiseTheSameResults) {
  std::string s = targetSpeedCar();
  s.replace(s.find("formation: [motor]"), 18, "formation: [motor, trailer]\npartitions: 2");
  const MultibodyTrainConfig c = trainConfig(s);
  const StateArchive one = runAcrossARestart(c, 1, 0.5, 0.5), two = runAcrossARestart(c, 2, 0.5, 0.5), restarted = runAcrossARestart(c, 1, 0.25, 0.5);
  omp_set_num_threads(1);
  EXPECT_TRUE(one == two);
  EXPECT_TRUE(one == restarted);
  EXPECT_GT(one.reals("multibody_train/free_motion")[1], 0.05);  // the controller's notch is up and moving at the split
  for (const auto& [key, values] : one.allReals())
    if (!restarted.has(key) || restarted.reals(key) != values) std::printf("differs after the restart: %s\n", key.c_str());
}

// (n) Torque ripple at multiples of the stator frequency (traction_power.md §5: the inverter's
// 6 f_s and 12 f_s): one motor car held at a steady speed — its Davis resistance a constant
// 40 kN [chosen] against the constant 40 kN envelope, so once the notch is up the speed stays —
// at 20 m/s, ripple 2 % at 6 f_s and 1 % at 12 f_s on every motor's air-gap torque. The
// spectrum of motor 1's air-gap torque over 2 s (Hann window, sampled at 0.5 ms) has its peaks
// at 6 f_s and 12 f_s of the closed form f_s = p ω_m/2π + f_slip from the run's mean speed:
// ω_m = i (V + Δv)/r0 (Δv the wheelset's slip speed), f_slip = ω_slip/2π with indirect FOC's
// ω_slip = 2 T R_r/(3 p ψ*²) at the mean torque T. The slip frequency moves the peaks by
// 6 f_slip ≈ 3.5 Hz: checked to matter. Restart bitwise with the stator angle in the checkpoint.
TEST(MultibodyTraction, TorqueRippleOfTheStatorHarmonicsPeaksAtSixAndTwelveTimesTheStatorFrequency) {
  std::string s = oneMotorCar(4.0e4, "  torque_ripple: [{stator_order: 6, amplitude: 0.02}, {stator_order: 12, amplitude: 0.01}]\n");
  s.replace(s.find("{name: motor, kind: motor, motored_axles: 4}"), 44, "{name: motor, kind: motor, motored_axles: 4, resistance_a: 4.0e4}");
  s.replace(s.find("speed: 30.0"), 11, "speed: 20.0");
  const MultibodyTrainConfig c = trainConfig(s);
  MultibodyTrain train("multibody_train", c, fixture().contact, fixture().straight, nullptr);
  train.initialize(0.0);
  const double h = 5e-4, T = 2.0;
  run(train, 0.0, 1.0, h);
  const long n = std::lround(T / h);
  std::vector<double> te(static_cast<std::size_t>(n)), tt(static_cast<std::size_t>(n));
  double v = 0, slip = 0, torque = 0, v0 = train.frameSpeed();
  for (long k = 0; k < n; ++k) {
    const double t = 1.0 + static_cast<double>(k) * h;
    train.advance(t, h);
    const auto& ax = train.drives()->axle(0);
    te[static_cast<std::size_t>(k)] = ax.out.motor_torque, tt[static_cast<std::size_t>(k)] = t + h;
    v += train.frameSpeed(), slip += ax.slip_speed, torque += train.drives()->state(0)[traction::kMountedTorque];
  }
  v /= n, slip /= n, torque /= n;
  const auto& dc = c.traction->drive;
  const auto& m = dc.motor;
  const double r0 = fixture().contact.rollingRadius();
  const double wm = dc.gear_ratio * (v + slip) / r0, w_slip = 2.0 * torque * m.rotor_resistance / (3.0 * m.pole_pairs * m.flux_reference * m.flux_reference);
  const double fs = (m.pole_pairs * wm + w_slip) / (2 * std::numbers::pi), fs_noslip = m.pole_pairs * wm / (2 * std::numbers::pi);
  // Hann-windowed DFT of the torque's fluctuation, scanned in 0.01 Hz around each harmonic.
  auto amplitude = [&](double f) {
    std::complex<double> sum = 0;
    double wsum = 0;
    for (long k = 0; k < n; ++k) {
      const double w = 0.5 - 0.5 * std::cos(2 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n - 1));
      sum += w * (te[static_cast<std::size_t>(k)] - torque) * std::exp(std::complex<double>(0.0, -2 * std::numbers::pi * f * tt[static_cast<std::size_t>(k)]));
      wsum += w;
    }
    return 2.0 * std::abs(sum) / wsum;
  };
  for (int order : {6, 12}) {
    double f_peak = 0, a_peak = 0;
    for (double f = order * fs - 10.0; f <= order * fs + 10.0; f += 0.01) {
      const double a = amplitude(f);
      if (a > a_peak) a_peak = a, f_peak = f;
    }
    const double share = order == 6 ? 0.02 : 0.01;
    std::printf("[figure] stator harmonic %d: spectrum peak %.2f Hz, %.2f N m; closed form %d f_s = %.2f Hz (%d p f_m without the slip %.2f Hz), "
                "a T = %.2f N m; V %.4f m/s (drift %.1e over the window), wheel slip %.4f m/s, T %.1f N m\n",
                order, f_peak, a_peak, order, order * fs, order, order * fs_noslip, share * torque, v, train.frameSpeed() - v0, slip, torque);
    // The peak within 0.05 Hz: the steady speed moves 6 f_s by < 0.01 Hz over the window (drift
    // printed), the Hann window's peak of a steady tone is unbiased to a 0.01 Hz scan.
    EXPECT_NEAR(f_peak, order * fs, 0.05);
    EXPECT_GT(std::abs(order * (fs - fs_noslip)), 20 * 0.05);  // the slip term matters at this check's resolution
    // The amplitude: the ripple's share of the air-gap torque (the Hann window's scalloping at a
    // 0.01 Hz scan is < 1e-4; the other harmonic's leakage 0.1 %): 1 %.
    EXPECT_NEAR(a_peak, share * torque, 0.01 * share * torque);
  }
  // The stator angle in the checkpoint: restart bitwise.
  const StateArchive one = runAcrossARestart(c, 1, 0.3, 0.3), restarted = runAcrossARestart(c, 1, 0.15, 0.3);
  EXPECT_TRUE(one == restarted);
}

namespace {
// The contact of the fixture with the creep regularisation near standstill (creep_speed_floor).
const wr::TableVehicleContact& contactWithFloor(double floor) {
  static std::vector<std::pair<double, std::unique_ptr<wr::TableVehicleContact>>> made;
  for (const auto& [f, c] : made)
    if (f == floor) return *c;
  wr::VehicleContactConfig cc = vehicle_test::crh380aContact();
  cc.creep_speed_floor = floor;
  made.emplace_back(floor, std::make_unique<wr::TableVehicleContact>(cc));
  return *made.back().second;
}
}  // namespace

// (o) The stop. Why the multibody train could not brake below ≈ 10-14 m/s: the creepages are
// per unit speed, so the spin's creep damping 2 f11 r0²/(V J) (≈ 5.4e4/V 1/s for this car,
// README) grows without bound as V → 0, and Zhai's explicit rule on a first-order damping is
// Adams–Bashforth 2, stable for λh < 1 only: with h = 0.25 ms the wheelsets' spin starts to
// oscillate (a limit cycle bounded by the creep law's saturation) below ~11 m/s, and at rest
// the contact met a wheelset rolling backwards (measured, by hand: slip 0.011 -> 0.09 m/s,
// failure at V = 0.006 m/s). The fix real codes use: Kalker's creepages referred to a speed
// floor, ξ = Δv / max(|V|, v_f) (wheel_rail.creep_speed_floor): below v_f the creep force is a
// law in the slip velocity itself, f11 Δv / v_f (Polach's saturation on the same slip
// velocity), bounded at rest, and λ ≤ 2 f11 r0²/(v_f J); v_f = 27 m/s gives λh ≤ 0.5 at
// h = 0.25 ms [chosen: half the bound]. The frames stop at rest (multibody_train.cpp) and the
// bodies' motion about rest is relative to them. The emergency brake from 90 km/h on a motor
// car + trailer to standstill against the longitudinal train (the set-up of (g)); then 3 s at
// rest with the brake applied: no creep drift.
TEST(MultibodyBrake, EmergencyBrakeToStandstillAgainstTheLongitudinalTrain) {
  const double v0 = 25.0, floor = 27.0;
  const std::string driver = "  driver: {mode: notch_time, at: [0.0], notch: [0.0], emergency_time: 0.0}\n";
  MultibodyTrain mb("multibody_train", trainConfig(libraryTraction("[motor, trailer]", v0, driver)), contactWithFloor(floor), fixture().straight, nullptr);
  mb.initialize(0.0);
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "formation: [motor, trailer]\ntime_step: 1.0e-3\ninitial_speed: %.17g\n"
                "traction:\n  drive: {gear_inertia: 0.0}\n  electrical: {pantographs: [{car: 0}]}\n  driver: {mode: notch_time, at: [0.0], notch: [0.0], emergency_time: 0.0}\n", v0);
  const train::LongitudinalTrainConfig lc = longitudinal(buf);
  train::LongitudinalTrainModel lm(lc);
  train::LongitudinalTrainState ls = lm.initialState();
  const double x_mb0 = leadChainage(mb), x_lt0 = ls.x[0];
  double t = 0, t_stop = -1, x_stop = 0, v_stop = 0, max_slip = 0;
  while (t < 30.0) {
    run(mb, t, t + 0.5);
    for (int k = 0; k < 500; ++k) lm.step(ls, 1e-3);
    t += 0.5;
    for (std::size_t w = 0; w < mb.drives()->wheelsetCount(); ++w) max_slip = std::max(max_slip, std::abs(mb.drives()->wheelset(w).slip_speed));
    if (t_stop < 0 && mb.frameSpeed() == 0.0) t_stop = t, x_stop = leadChainage(mb), v_stop = leadSpeed(mb);
    if (t_stop > 0 && t >= t_stop + 6.0) break;
  }
  ASSERT_GT(t_stop, 0.0);
  const double d_mb = leadChainage(mb) - x_mb0, d_lt = ls.x[0] - x_lt0;
  std::printf("[figure] emergency brake 90 km/h -> standstill (creep speed floor %.0f m/s): frames at rest at %.1f s; stopping distance multibody %.3f m, "
              "longitudinal %.3f m (%.2e); lead carbody speed at the frames' stop %.2e m/s, 6 s later %.2e m/s, its move since %.2e m; largest wheelset "
              "slip %.4f m/s; longitudinal speed %.2e m/s\n",
              floor, t_stop, d_mb, d_lt, (d_mb - d_lt) / d_lt, v_stop, leadSpeed(mb), leadChainage(mb) - x_stop, max_slip, ls.v[0]);
  // The same forces on the same masses as (g), down to rest: 1e-3 of the distance, (g)'s bound
  // (the carbodies' settling on their suspension after the stop is millimetres).
  EXPECT_NEAR(d_mb, d_lt, 1e-3 * d_lt);
  // At rest the frames stay stopped and the train does not creep: what moves is the release of
  // the suspension's and car ends' deflection under the braking inertia (traction rods: 1.1 m/s²
  // × the carbody's ~40 t over 7.9 MN/m ≈ 5.6 mm), backwards, through the held wheelsets' only
  // yielding — the disc torque's ramp through zero spin over stop_speed, a damper of
  // F_brake/stop_speed at the rail — an exponential relaxation (τ ≈ that damping over the
  // suspension's stiffness, ~1-2 s), not a drift: the speed falls by more than ten times over
  // the 6 s at rest (a creep drift under a held brake would keep its speed), and the whole
  // move stays below 1 cm.
  EXPECT_EQ(mb.frameSpeed(), 0.0);
  EXPECT_LT(std::abs(leadSpeed(mb)), 0.1 * std::abs(v_stop));
  EXPECT_LT(std::abs(leadChainage(mb) - x_stop), 1e-2);
  // The creep regularisation costs slip, not force: the slip speed stays centimetres per second
  // (f11 Δv / v_f = the disc's share), the wheelsets do not slide.
  EXPECT_LT(max_slip, 0.1);
  for (std::size_t w = 0; w < mb.drives()->wheelsetCount(); ++w) EXPECT_EQ(mb.drives()->slideFactor(w), 1.0);
}

// (o') The creep speed floor leaves runs above it bitwise unchanged (ξ = Δv / max(V, v_f) = Δv / V).
TEST(MultibodyBrake, CreepSpeedFloorBelowTheSpeedChangesNothing) {
  const std::string driver = "  driver: {mode: notch_time, at: [0.0], notch: [0.0], emergency_time: 0.0}\n";
  const MultibodyTrainConfig c = trainConfig(libraryTraction("[motor]", 40.0, driver));
  MultibodyTrain a("multibody_train", c, fixture().contact, fixture().straight, nullptr), b("multibody_train", c, contactWithFloor(27.0), fixture().straight, nullptr);
  a.initialize(0.0), b.initialize(0.0);
  run(a, 0.0, 0.5), run(b, 0.0, 0.5);
  StateArchive sa, sb;
  a.saveState(sa), b.saveState(sb);
  EXPECT_TRUE(sa == sb);
}
