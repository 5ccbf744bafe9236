// Traction drives on the multibody train (issue 17): the torque on the wheelset's spin, its
// reaction on the bogie frame, the creep of the car's own contact (S1002 / UIC60 1:40, Polach
// dry) transmitting it, the train's free longitudinal motion, anti-slip on low adhesion, the
// bogie's axle-load transfer, the energy balance, restart and threads bitwise.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "multibody_fixture.hpp"
#include "coupling/wheel_rail/creep_force.hpp"
#include "coupling/wheel_rail/hertz.hpp"
#include "hstsim/io/config_tree.hpp"
#include "hstsim/io/config_visitors.hpp"
#include "subsystems/train/multibody_train.hpp"

using namespace hstsim;
using namespace hstsim::train;
namespace wr = hstsim::wheel_rail;

namespace {

using multibody_test::Fixture;
using multibody_test::fixture;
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

namespace {
// Kinetic energy of the train relative to the ground: every body's translation (the frames at
// V along x) and rotation (the wheelsets' spin V/r0 + its perturbation), straight level track.
double kineticEnergy(const MultibodyTrain& train) {
  const double V = train.frameSpeed(), r0 = fixture().contact.rollingRadius();
  double e = 0;
  for (std::size_t i = 0; i < train.carCount(); ++i) {
    const vehicle::Car& c = train.car(i);
    const auto& bodies = c.model().description().bodies;
    for (std::size_t k = 0; k < bodies.size(); ++k) {
      const auto& b = bodies[k];
      const double* v = c.v().data() + 6 * k;
      const double vx = V + v[0], wy = v[4] + (b.wheelset ? V / r0 : 0.0);
      e += 0.5 * b.mass * (vx * vx + v[1] * v[1] + v[2] * v[2]);
      e += 0.5 * (b.inertia[0] * v[3] * v[3] + b.inertia[1] * wy * wy + b.inertia[2] * v[5] * v[5]);
    }
  }
  return e;
}
}  // namespace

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
  auto archive = [&](int threads, double split) {
    omp_set_num_threads(threads);
    MultibodyTrain train("multibody_train", c, fixture().contact, fixture().straight, nullptr);
    train.initialize(0.0);
    run(train, 0.0, split);
    StateArchive mid;
    train.saveState(mid);
    MultibodyTrain again("multibody_train", c, fixture().contact, fixture().straight, nullptr);
    again.initialize(0.0);
    again.loadState(mid);
    run(again, split, 0.4);
    StateArchive end;
    again.saveState(end);
    return end;
  };
  const StateArchive one = archive(1, 0.4), two = archive(2, 0.4), restarted = archive(1, 0.2);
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
