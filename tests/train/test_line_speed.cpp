// The line's speed profile drives the multibody train (issue 19): (a) prescribed motion runs the
// frames at v(s), the frames' acceleration on every body; (b) a train with traction and free
// longitudinal motion follows the profile through its driver (traction.line_speed). Straight,
// level, perfect rails: what is checked is the longitudinal motion.
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>

#include "hstsim/core/state_archive.hpp"
#include "multibody_fixture.hpp"
#include "subsystems/line/line_sections.hpp"
#include "subsystems/train/multibody_train.hpp"

using namespace hstsim;
using namespace hstsim::train;

namespace {

using multibody_test::fixture;
using multibody_test::kineticEnergy;
using multibody_test::trainConfig;

// 40 m/s, down to 30 m/s over 1200 .. 1250 m (steeper than any braking curve: the curve binds
// ahead of it), 30 m/s to 1800 m, back up to 40 m/s at 1850 m [chosen: low enough for the two-car
// train's 60 kN to make the climb in ~20 s, above the 14 m/s the explicit step needs].
line::SpeedProfile profile() {
  line::SpeedProfile p;
  p.chainage = {0.0, 1200.0, 1250.0, 1800.0, 1850.0};
  p.speed = {40.0, 40.0, 30.0, 30.0, 40.0};
  return p;
}

// A motor car and a trailer, four motored axles with torque-source motors, a constant 60 kN
// envelope and the library's Davis resistance per car, disc brakes (no electric brake): the
// driver follows the profile (`line_speed` defaults).
std::string drivenTrain(const std::string& line_speed = "  line_speed: {}\n") {
  return "formation: [motor, trailer]\nspeed: 39.0\nstart: 25.0\nlongitudinal_motion: free\n"
         "integrator: {method: zhai, step: 2.5e-4}\n"
         "traction:\n"
         "  car_types: [{name: motor, kind: motor, motored_axles: 4, resistance_a: 325.0, resistance_b: 5.70375, resistance_c: 0.87804},\n"
         "              {name: trailer, kind: trailer, resistance_a: 325.0, resistance_b: 5.70375, resistance_c: 0.87804}]\n"
         "  drive: {motor_model: torque_source, torque_time_constant: 0.01, rotor_inertia: 5.0, coupling_stiffness: 2.0e5,\n"
         "          coupling_damping: 100.0, gear_ratio: 2.379, gear_efficiency: 0.975,\n"
         "          anti_slip: {enabled: true, slip_speed: 0.4, cut_rate: 20.0, ramp_rate: 0.5}}\n"
         "  tractive_effort: {pieces: [{a: 6.0e4}]}\n"
         "  driver: {mode: notch_time, at: [0.0], notch: [0.0]}\n" +
         line_speed;
}
std::string prescribedTrain() {
  return "formation: [motor, trailer]\nspeed: 40.0\nstart: 1000.0\nintegrator: {method: zhai, step: 2.5e-4}\n";
}

void run(MultibodyTrain& train, double from, double to, const std::function<void(const MultibodyTrain&)>& each = {}, double h = 1e-3) {
  for (long k = std::lround(from / h); k < std::lround(to / h); ++k) {
    train.advance(static_cast<double>(k) * h, h);
    if (each) each(train);
  }
}

double leadSpeed(const MultibodyTrain& t) {
  const vehicle::Car& c = t.car(0);
  return t.frameSpeed() + c.v()(6 * c.model().description().carbody);
}
double leadChainage(const MultibodyTrain& t) {
  const vehicle::Car& c = t.car(0);
  return c.chainageAt(c.time()) + c.q()(6 * c.model().description().carbody);
}

// From 0 to `split`, a checkpoint, a new train restarted from it to `end` on `threads` threads.
StateArchive runAcrossARestart(const MultibodyTrainConfig& c, const line::SpeedProfile& p, int threads, double split, double end) {
  omp_set_num_threads(threads);
  MultibodyTrain train("multibody_train", c, fixture().contact, fixture().straight, nullptr);
  train.setSpeedProfile(&p);
  train.initialize(0.0);
  run(train, 0.0, split);
  StateArchive mid;
  train.saveState(mid);
  MultibodyTrain again("multibody_train", c, fixture().contact, fixture().straight, nullptr);
  again.setSpeedProfile(&p);
  again.initialize(0.0);
  again.loadState(mid);
  run(again, split, end);
  StateArchive out;
  again.saveState(out);
  omp_set_num_threads(1);
  return out;
}

}  // namespace

// The prescribed tests' profile: 40 m/s to 1200 m, down to 30 m/s at 1500 m (the frames then
// decelerate at A = V dV/ds, 1.33 .. 1.0 m/s^2 [chosen: a hard service brake's rate]).
line::SpeedProfile rampProfile() {
  line::SpeedProfile p;
  p.chainage = {0.0, 1200.0, 1500.0};
  p.speed = {40.0, 40.0, 30.0};
  return p;
}

// (a) Prescribed motion on the profile's ramp (the lead car from 1000 m): at every macro step's
// end the frames' speed is the profile's at the lead car's chainage (the step's acceleration is
// solved for it, so only round-off and the fixed-point iteration's (k h/2)^4 remain: 1e-9
// relative), and the lead car's chainage follows the exact motion ds/dt = V(s)
// (SpeedProfile::chainageAfter, closed form per piece) to the trapezoidal steps' O(k^2 V h^2)
// per unit time: < 1e-6 m over the run. Every body carries -m A and every wheelset's spin
// -J A / r0 (its creep forces decelerate it), so the held lead carbody's holding force is the
// whole train's effective mass Σm + ΣJ/r0^2 times A, within the suspensions' and couplers'
// ringing after the ramp's onset (averaged over its last 200 m, 5 s, many of their periods):
// 2 %.
TEST(LineSpeed, PrescribedMotionRunsAtTheProfilesSpeedWithItsInertialLoads) {
  const line::SpeedProfile p = rampProfile();
  MultibodyTrain train("multibody_train", trainConfig(prescribedTrain()), fixture().contact, fixture().straight, nullptr);
  train.setSpeedProfile(&p);
  train.initialize(0.0);
  const double r0 = fixture().contact.rollingRadius();
  double m_eff = 0;
  for (std::size_t i = 0; i < train.carCount(); ++i)
    for (const vehicle::CarBody& b : train.car(i).model().description().bodies) m_eff += b.mass + (b.wheelset ? b.inertia[1] / (r0 * r0) : 0.0);
  double worst_speed = 0, hold_sum = 0, accel_sum = 0;
  int n = 0;
  const double T = 14.0;
  run(train, 0.0, T, [&](const MultibodyTrain& t) {
    const double s = t.car(0).chainageAt(t.car(0).time());
    worst_speed = std::max(worst_speed, std::abs(t.frameSpeed() / p.at(s) - 1.0));
    if (s > 1290.0 && s < 1490.0) hold_sum += t.car(0).workspace().holding_force, accel_sum += t.frameAcceleration(), ++n;
  });
  const double s_end = train.car(0).chainageAt(T), exact = p.chainageAfter(1000.0, T);
  std::printf("[figure] prescribed v(s): worst |V/V(s) - 1| %.2e; lead at %.0f s %.9f m, exact %.9f m; holding force %.1f N vs M_eff A %.1f N (%d steps)\n",
              worst_speed, T, s_end, exact, hold_sum / n, m_eff * accel_sum / n, n);
  EXPECT_LT(worst_speed, 1e-9);
  EXPECT_NEAR(s_end, exact, 1e-6);
  EXPECT_GT(s_end, 1500.0);  // the run crossed the whole ramp
  ASSERT_GT(n, 1000);
  EXPECT_LT(accel_sum / n, -0.9);
  EXPECT_NEAR(hold_sum / n, m_eff * accel_sum / n, 0.02 * std::abs(m_eff * accel_sum / n));
}

// (b) The driver follows the profile: never above it over the train's length (the speed limit
// holds until the train's rear has left it) — a margin of 1 m/s is the driver's aim, so any excess
// at all is a failure of the braking curve and the reaction time [tolerance 0.02 m/s: the lead
// carbody's own longitudinal motion against its frame]; and, once it has reached a steady target,
// within a band of it until the target moves: the proportional controller holds v = target -
// notch/gain with the notch the resistance needs, R/F = (2 × 1958 N)/60 kN = 0.065 at 40 m/s →
// 0.13 m/s below; and where a braking curve ends in a steady target the brake is released no
// faster than the notch's rate limit and the cylinders' lag allow, so the train undershoots by up
// to b (|notch| / (2 rate) + tau) = 0.5 (0.56 / (2 × 0.78) + 0.8) = 0.58 m/s: band 0.6 m/s (the
// approach from below is the controller's first-order lag, gain F/M = 0.27 1/s, without
// overshoot). On the braking curve the feed-forward keeps the train within 0.1 m/s of the
// falling target (printed in the trace, HSTSIM_LINE_SPEED_TRACE=1). The train is at the lower speed where the
// profile says (the lead's front at 1250 m) and takes the higher one only once its rear is past
// 1800 m (before that it stays at the low speed's target).
TEST(LineSpeed, DriverFollowsTheProfileNeverAboveItAndWithinTheControllersBand) {
  const line::SpeedProfile p = profile();
  MultibodyTrain train("multibody_train", trainConfig(drivenTrain()), fixture().contact, fixture().straight, nullptr);
  train.setSpeedProfile(&p);
  train.initialize(0.0);
  const double E0 = kineticEnergy(train), S0 = train.drives()->storedEnergy();
  double worst_over = -1e9, worst_band = 0, at_drop = 0, before_rear = 0, braked = 0, last_target = 0;
  bool inside = false;
  int entered = 0;
  run(train, 0.0, 80.0, [&](const MultibodyTrain& t) {
    const double v = leadSpeed(t), s = leadChainage(t), front = s + 12.5, rear = t.car(1).chainageAt(t.car(1).time()) - 12.5;
    worst_over = std::max(worst_over, v - p.lowestOver(rear, front));
    // The band holds once the train has reached a steady target, until the target moves again.
    if (std::abs(t.targetSpeed() - last_target) > 1e-9) inside = false;
    last_target = t.targetSpeed();
    if (!inside && std::abs(v - t.targetSpeed()) <= 0.6) inside = true, ++entered;
    if (inside) worst_band = std::max(worst_band, std::abs(v - t.targetSpeed()));
    if (front < 1250.0) at_drop = v;
    if (rear < 1800.0 && front > 1850.0) before_rear = std::max(before_rear, v);
    braked = std::min(braked, t.notch());
    if (std::getenv("HSTSIM_LINE_SPEED_TRACE") && std::lround(t.car(0).time() * 1000) % 1000 == 0)
      std::printf("t %.0f s %.1f v %.3f target %.3f permitted %.3f notch %.3f\n", t.car(0).time(), s, v, t.targetSpeed(), t.permittedSpeed(), t.notch());
  });
  const MultibodyDrives& d = *train.drives();
  double airgap = 0, losses = 0, creep = 0, disc = 0, res = 0;
  for (std::size_t a = 0; a < d.axleCount(); ++a) airgap += d.energy(a, MultibodyDrives::kAirgap), losses += d.energy(a, MultibodyDrives::kLosses);
  for (std::size_t i = 0; i < train.carCount(); ++i) creep += d.creepDissipation(i), res += d.resistanceWork(i);
  for (std::size_t w = 0; w < d.wheelsetCount(); ++w) disc += d.discDissipation(w);
  const double dE = kineticEnergy(train) - E0 + (d.storedEnergy() - S0);
  const double residual = (airgap - losses - disc - res - creep - dE) / (std::abs(airgap) + disc);
  std::printf("[figure] line speed: worst excess over the profile %.4f m/s; worst |v - target| settled %.4f m/s; v at the drop %.3f m/s; "
              "before the rear left %.3f m/s; deepest notch %.3f; lead at %.1f m, %.2f m/s\n",
              worst_over, worst_band, at_drop, before_rear, braked, leadChainage(train), leadSpeed(train));
  std::printf("[figure] line speed energy: air gap %.1f J, losses %.1f, discs %.1f, resistance %.1f, creep %.1f, dKE + stored %.1f; residual %.3e\n",
              airgap, losses, disc, res, creep, dE, residual);
  EXPECT_LE(worst_over, 0.02);
  EXPECT_LE(worst_band, 0.6);
  EXPECT_GE(entered, 3);  // the three steady targets: 39, 29 and 39 m/s
  EXPECT_LE(at_drop, 30.0);
  EXPECT_LE(before_rear, 30.0);
  EXPECT_LT(braked, -0.3);                 // it braked for the drop (the curve's 0.5 m/s^2 is notch -0.56)
  EXPECT_GT(leadChainage(train), 1900.0);  // and ran on past the rise
  EXPECT_GT(leadSpeed(train), 38.0);       // back up near 40 - margin
  // Energy: the air-gap work less the gear and coupling losses, the discs, the resistance and
  // the creep dissipation is the train's kinetic energy and the drives' stored energy; the
  // suspension's and car ends' elastic energy is not in it (tens of J against MJ), Zhai's rule
  // integrates the powers and the states alike: 1e-4, the bound of the traction and braking
  // balances (test_multibody_traction.cpp).
  EXPECT_GT(disc, 0.0);
  EXPECT_LT(std::abs(residual), 1e-4);
}

// (c) Restart bitwise from the component's checkpoint across a speed change (the line-speed
// driver's state is the frames', the notch and the drives'; the profile is input), and 1 against
// 2 threads with two partitions; both the prescribed and the driven train.
TEST(LineSpeed, RestartAndThreadsBitwiseAcrossASpeedChange) {
  {
    const line::SpeedProfile p = rampProfile();
    std::string s = prescribedTrain();
    s.replace(s.find("formation: [motor, trailer]"), 27, "formation: [motor, trailer, motor]\npartitions: 2");
    s.replace(s.find("start: 1000.0"), 13, "start: 1180.0");
    const MultibodyTrainConfig c = trainConfig(s);
    // The lead from 1180 m: the ramp begins at 0.5 s, where the run is split.
    const StateArchive one = runAcrossARestart(c, p, 1, 1.0, 1.0), two = runAcrossARestart(c, p, 2, 1.0, 1.0), restarted = runAcrossARestart(c, p, 1, 0.5, 1.0);
    EXPECT_TRUE(one == two);
    EXPECT_TRUE(one == restarted);
  }
  {
    const line::SpeedProfile p = profile();
    std::string s = drivenTrain();
    s.replace(s.find("formation: [motor, trailer]"), 27, "formation: [motor, trailer, motor]\npartitions: 2\nstart: 900.0");
    s.replace(s.find("start: 25.0\n"), 12, "");
    const MultibodyTrainConfig c = trainConfig(s);
    // From 900 m the train starts inside the braking curve for the drop: it brakes at once.
    const StateArchive one = runAcrossARestart(c, p, 1, 1.5, 1.5), two = runAcrossARestart(c, p, 2, 1.5, 1.5), restarted = runAcrossARestart(c, p, 1, 0.8, 1.5);
    EXPECT_TRUE(one == two);
    EXPECT_TRUE(one == restarted);
  }
}
