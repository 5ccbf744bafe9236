// The train of multibody cars (CRH380A-like car types of the vehicle library, S1002 / UIC60
// contact, Polach creep): quasi-static coupler forces of a braked train, the geometry of the
// car ends in a curve, partitions and threads bitwise, and the car-by-car explicit integration
// against the whole train integrated as one system by CVODE BDF.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "multibody_fixture.hpp"
#include "coupling/wheel_rail/creep_force.hpp"
#include "subsystems/line/line_sections.hpp"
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

}  // namespace

// Lead car held at 350 km/h, each of the three cars behind it braked by 20 kN (a half-cosine
// ramp over 3 s, sampled every 0.25 s, so that the ≈ 1 Hz longitudinal mode is hardly excited)
// on straight, level, perfect track: in the steady state every free car's longitudinal
// balance gives the car-end force = the braking behind it (60, 40, 20 kN tension) — the wheels
// roll freely, so their creep carries no net longitudinal force once the spin has settled —
// and the held car's holding force supplies the train's 60 kN.
TEST(MultibodyTrain, BrakedCarsLoadTheCouplersWithTheForceBehindThem) {
  auto c = trainConfig(
      "formation: [motor, trailer, motor, trailer]\nspeed: 97.2222222222222\nstart: 300.0\npartitions: 2\n"
      "integrator: {method: zhai, step: 2.5e-4}\n"
      "forces:\n  - {car: 1, time: [0.00, 0.25, 0.50, 0.75, 1.00, 1.25, 1.50, 1.75, 2.00, 2.25, 2.50, 2.75, 3.00], force: [-0.0, -340.7, -1339.7, -2928.9, -5000.0, -7411.8, -10000.0, -12588.2, -15000.0, -17071.1, -18660.3, -19659.3, -20000.0]}\n  - {car: 2, time: [0.00, 0.25, 0.50, 0.75, 1.00, 1.25, 1.50, 1.75, 2.00, 2.25, 2.50, 2.75, 3.00], force: [-0.0, -340.7, -1339.7, -2928.9, -5000.0, -7411.8, -10000.0, -12588.2, -15000.0, -17071.1, -18660.3, -19659.3, -20000.0]}\n  - {car: 3, time: [0.00, 0.25, 0.50, 0.75, 1.00, 1.25, 1.50, 1.75, 2.00, 2.25, 2.50, 2.75, 3.00], force: [-0.0, -340.7, -1339.7, -2928.9, -5000.0, -7411.8, -10000.0, -12588.2, -15000.0, -17071.1, -18660.3, -19659.3, -20000.0]}\n");
  MultibodyTrain train("multibody_train", c, fixture().contact, fixture().straight, nullptr);
  train.initialize(0.0);
  // The train's lowest longitudinal mode (≈ 1 Hz) is lightly damped (ζ ≈ 0.03): the steady
  // state is the mean over the last 2 s, after the ramp.
  std::vector<double> mean(4, 0.0);
  int samples = 0;
  for (int k = 1; k <= 500; ++k) {
    train.advance((k - 1) * 1e-2, 1e-2);
    if (k <= 300) continue;
    for (std::size_t e = 0; e < 3; ++e) mean[e] += train.carEnd(e).longitudinal_force;
    mean[3] += train.car(0).workspace().holding_force;
    ++samples;
  }
  for (double& m : mean) m /= samples;
  for (std::size_t e = 0; e < 3; ++e) {
    const double expected = -2.0e4 * static_cast<double>(3 - e);
    std::printf("end %zu-%zu: mean %.1f N (quasi-static %.0f N)\n", e + 1, e + 2, mean[e], expected);
    // 1 % of the end force: what is left of the ramp's transient (its excitation of the 1 Hz mode
    // is of the order (1/(ω T_ramp))² ≈ 0.3 % of the load).
    EXPECT_NEAR(mean[e], expected, 0.01 * std::abs(expected));
  }
  std::printf("held car: mean holding force %.1f N (60 kN)\n", mean[3]);
  EXPECT_NEAR(mean[3], 6.0e4, 0.01 * 6.0e4);
}

// The car-end laws against the attachment geometry, by hand: two cars on straight track, the
// rear carbody set back 11 mm, 20 mm to the left and yawed 2 mrad at t = 0 (no rates, damper
// strokes 0). Coupler: the bar from the rear pivot (11.9 m ahead of the rear car's centre, moved
// by the carbody's translation and yaw ψ·11.9 m sideways) to the front pivot, 1.2 m apart at
// rest; law at the change of length, force along the bar. End dampers at y = ±1 m: Maxwell
// springs k1 k2/(k1 + k2) on the relative x of their ends, 11 mm ∓ ψ·1 m. Windshield: −k ψ (no
// rate, no friction). Action equals reaction (straight track: both frames parallel).
TEST(MultibodyTrain, CarEndForcesFollowTheAttachmentGeometry) {
  auto c = trainConfig("formation: [motor, trailer]\nspeed: 97.2222222222222\nstart: 100.0\nintegrator: {method: zhai, step: 2.5e-4}\n");
  MultibodyTrain train("multibody_train", c, fixture().contact, fixture().straight, nullptr);
  const Index n = train.car(1).model().dofCount();
  Vector q = Vector::Zero(n);
  const double dx = -0.011, dy = 0.02, psi = 0.002;
  q(0) = dx, q(1) = dy, q(5) = psi;  // the carbody is body 0
  train.car(1).setInitialState(q, Vector::Zero(n));
  train.initialize(0.0);
  const CarEndState& e = train.carEnd(0);
  const double half = 0.5 * c.car_spacing - c.attachment.coupler_pivot;  // 11.9 m
  const double bx = 2.0 * c.attachment.coupler_pivot - dx, by = -(dy + psi * half);
  const double len = std::hypot(bx, by);
  const double force = c.connection.coupler.at(len - 2.0 * c.attachment.coupler_pivot, 0.0);
  const auto& d = c.connection.damper;
  const double ks = d.end_stiffness_1 * d.end_stiffness_2 / (d.end_stiffness_1 + d.end_stiffness_2);
  const double y_d = c.attachment.damper_lateral;
  const double dampers = -ks * (-dx + psi * y_d) - ks * (-dx - psi * y_d);
  std::printf("coupler %.3f N (by hand %.3f), lateral %.3f N (%.3f), dampers %.3f N (%.3f), windshield %.4f N m (%.4f)\n", e.coupler_force,
              force, e.coupler_lateral, force * by / len, e.damper_force, dampers, e.windshield_yaw, -c.connection.windshield.bending_stiffness * psi);
  // 1e-9 relative: the same arithmetic in another order (round-off only).
  EXPECT_NEAR(e.coupler_deflection, len - 2.0 * c.attachment.coupler_pivot, 1e-12);
  EXPECT_NEAR(e.coupler_force, force, 1e-9 * std::abs(force));
  EXPECT_NEAR(e.coupler_lateral, force * by / len, 1e-9 * std::abs(force));
  EXPECT_NEAR(e.damper_force, dampers, 1e-9 * std::abs(dampers));
  EXPECT_NEAR(e.longitudinal_force, force * bx / len + dampers, 1e-9 * std::abs(force + dampers));
  EXPECT_NEAR(e.windshield_yaw, -c.connection.windshield.bending_stiffness * psi, 1e-9);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(e.front[k] + e.rear[k], 0.0, 1e-9 * std::abs(force + dampers));
}

// Flexible carbodies: the car-end attachments move with the modes and load them. Two cars of
// the library's type with its modal file (which holds the car-end points); the front car's
// first vertical bending mode deflected by η = 10 mm at rest (the pivot moves 2.5 mm along x,
// beyond the coupler's 1 mm half slack), nothing else. By hand from the
// modal file's shapes Φ at the car-end points: the front car's rear coupler pivot moves by Φη,
// so the bar is (2c + Φx η, 0, Φz η), the law acts on its change of length, along it; the end
// dampers' Maxwell springs see Φx η of their front ends. The generalised forces are Φ·F at
// every attachment, on each car in its own axes (action = reaction on straight track).
TEST(MultibodyTrain, FlexibleCarbodyEndsMoveWithTheModesAndLoadThem) {
  auto c = trainConfig(
      "car_types:\n"
      "  - {include: ../library/vehicle_crh380a.yaml, name: flex, flexible_carbody: {include: ../library/carbody_crh380a_modes.yaml}}\n"
      "formation: [flex, flex]\nspeed: 97.2222222222222\nstart: 100.0\nintegrator: {method: zhai, step: 2.5e-4}\n");
  MultibodyTrain train("multibody_train", c, fixture().contact, fixture().straight, nullptr);
  const auto& d = train.car(0).model().description();
  ASSERT_TRUE(d.flexible.has_value());
  const int nm = train.car(0).model().modeCount();
  ASSERT_EQ(nm, 3);
  const Index n = train.car(0).model().dofCount();
  Vector q = Vector::Zero(n);
  const double eta = 1e-2;
  q(6 * 7 + 0) = eta;  // vertical_bending_1: the modes follow the 7 bodies' DOFs
  train.car(0).setInitialState(q, Vector::Zero(n));
  train.initialize(0.0);
  // The shapes at the car-end points, by name from the modal file as read.
  const auto& modes = *c.car_types[0].flexible_carbody;
  auto shape = [&](const std::string& point, int mode) {
    for (const auto& sh : modes.modes[static_cast<std::size_t>(mode)].shape)
      if (sh.point == point) return std::array<double, 3>{sh.displacement[0], sh.displacement[1], sh.displacement[2]};
    ADD_FAILURE() << "no point " << point;
    return std::array<double, 3>{};
  };
  const double two_c = 2.0 * c.attachment.coupler_pivot;
  const auto P = shape("coupler_rear", 0);
  const double bx = two_c + P[0] * eta, bz = P[2] * eta, len = std::hypot(bx, bz);
  const double force = c.connection.coupler.at(len - two_c, 0.0);
  const std::array<double, 3> f{force * bx / len, 0.0, force * bz / len};
  const auto& dm = c.connection.damper;
  const double ks = dm.end_stiffness_1 * dm.end_stiffness_2 / (dm.end_stiffness_1 + dm.end_stiffness_2);
  std::array<double, 2> F{};
  const char* rear_dampers[] = {"end_damper_rear_left", "end_damper_rear_right"};
  const char* front_dampers[] = {"end_damper_front_left", "end_damper_front_right"};
  for (int k = 0; k < 2; ++k) F[static_cast<std::size_t>(k)] = -ks * shape(rear_dampers[k], 0)[0] * eta;
  const CarEndState& e = train.carEnd(0);
  EXPECT_NEAR(e.coupler_deflection, len - two_c, 1e-15);
  EXPECT_NEAR(e.coupler_force, force, 1e-9 * std::abs(force));
  EXPECT_GT(std::abs(force), 1e3);  // beyond the slack: the coupler takes part
  std::printf("coupler deflection %.4f mm, force %.3f N (by hand %.3f); dampers %.3f N (%.3f)\n", 1e3 * e.coupler_deflection, e.coupler_force, force,
              e.damper_force, F[0] + F[1]);
  EXPECT_NEAR(e.damper_force, F[0] + F[1], 1e-9 * std::abs(F[0] + F[1]));
  ASSERT_EQ(e.modal_front.size(), 3u);
  ASSERT_EQ(e.modal_rear.size(), 3u);
  double scale_q = 0.0;
  for (int k = 0; k < nm; ++k) {
    auto dot = [](const std::array<double, 3>& a, const std::array<double, 3>& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
    double Qf = dot(shape("coupler_rear", k), f), Qr = -dot(shape("coupler_front", k), f);
    for (int j = 0; j < 2; ++j) {
      Qf += shape(rear_dampers[j], k)[0] * F[static_cast<std::size_t>(j)];
      Qr -= shape(front_dampers[j], k)[0] * F[static_cast<std::size_t>(j)];
    }
    scale_q = std::max({scale_q, std::abs(Qf), std::abs(Qr)});
    std::printf("mode %d: generalised force front car %.4f N (by hand %.4f), rear car %.4f N (%.4f)\n", k, e.modal_front[static_cast<std::size_t>(k)],
                Qf, e.modal_rear[static_cast<std::size_t>(k)], Qr);
    // 1e-9 of the largest: the same arithmetic in another order.
    EXPECT_NEAR(e.modal_front[static_cast<std::size_t>(k)], Qf, 1e-9 * std::abs(force));
    EXPECT_NEAR(e.modal_rear[static_cast<std::size_t>(k)], Qr, 1e-9 * std::abs(force));
    // And they are what the cars get.
    EXPECT_EQ(train.car(0).externalModalLoad()[static_cast<std::size_t>(k)], e.modal_front[static_cast<std::size_t>(k)]);
    EXPECT_EQ(train.car(1).externalModalLoad()[static_cast<std::size_t>(k)], e.modal_rear[static_cast<std::size_t>(k)]);
  }
  // Not trivially zero: the bending mode tilts the end walls (Φx ≠ 0 at the pivots).
  EXPECT_GT(scale_q, 100.0);
}

// A 2000 m curve (no cant, 100 km/h, no irregularity): adjacent carbodies, each following its
// own track frame, are turned against each other by the chord angle L/R, which the windshield
// sees; the coupler bar stays straight to second order (end throws of both cars cancel), so its
// force stays within the slack.
TEST(MultibodyTrain, CarEndsFollowTheCurveGeometry) {
  auto c = trainConfig("formation: [motor, trailer, motor]\nspeed: 27.7777777777778\nstart: 700.0\nintegrator: {method: zhai, step: 2.5e-4}\n");
  line::AlignmentConfig a;
  a.elements = {{line::AlignmentElementType::kStraight, 500.0}, {line::AlignmentElementType::kTransition, 100.0},
                {line::AlignmentElementType::kCurve, 1000.0, 2000.0}};
  const line::Alignment curve(a);
  MultibodyTrain train("multibody_train", c, fixture().contact, curve, nullptr);
  train.initialize(0.0);
  for (int k = 1; k <= 200; ++k) train.advance((k - 1) * 1e-2, 1e-2);
  // All three cars (centres 700 − 25 i + 27.8 t ≥ 650 + 50 m into the curve at t = 2 s) are on the circle.
  const double expected = 25.0 / 2000.0;
  for (std::size_t e = 0; e < 2; ++e) {
    std::printf("end %zu-%zu: relative yaw %.6f rad (L/R %.6f), coupler force %.1f N, deflection %.3f mm\n", e + 1, e + 2,
                train.carEnd(e).relative_yaw, expected, train.carEnd(e).coupler_force, 1e3 * train.carEnd(e).coupler_deflection);
    // 1 %: the carbodies' own yaw in their frames (suspension deflection under the curving
    // forces) is ~1e-5 rad against 1.25e-2.
    EXPECT_NEAR(std::abs(train.carEnd(e).relative_yaw), expected, 0.01 * expected);
    EXPECT_LT(std::abs(train.carEnd(e).coupler_deflection), 0.5 * c.connection.coupler.slack);
  }
}

// The results do not depend on the thread count (P = 3 on 1 and 2 threads: bitwise), and the
// partition boundaries' Jacobi exchange (once per 1 ms macro step, second-order extrapolation)
// stays close to the exact sweep (P = 1).
TEST(MultibodyTrain, ThreadsGiveBitwiseTheSameResultsAndPartitionsStayCloseToTheSweep) {
  line::IrregularityConfig ic;
  ic.seed = 11;
  ic.length = 400.0;
  const auto irregularity = line::TrackIrregularity::generate(ic);
  auto run = [&](int partitions, int threads) {
    auto c = trainConfig("formation: [motor, trailer, motor, trailer, motor]\nspeed: 97.2222222222222\nstart: 150.0\npartitions: " +
                         std::to_string(partitions) + "\nintegrator: {method: zhai, step: 2.5e-4}\n");
    omp_set_num_threads(threads);
    MultibodyTrain train("multibody_train", c, fixture().contact, fixture().straight, &irregularity);
    train.initialize(0.0);
    std::vector<double> x, force;
    for (int k = 1; k <= 300; ++k) {
      train.advance((k - 1) * 1e-3, 1e-3);
      for (std::size_t i = 0; i < train.carCount(); ++i) x.insert(x.end(), train.car(i).a().begin(), train.car(i).a().begin() + 3);
      for (std::size_t e = 0; e < train.endCount(); ++e) force.push_back(train.carEnd(e).longitudinal_force);
    }
    return std::pair{x, force};
  };
  const auto a = run(1, 1), b = run(3, 1), d = run(3, 2);
  omp_set_num_threads(1);
  EXPECT_EQ(b.first, d.first);
  EXPECT_EQ(b.second, d.second);
  auto error = [](const std::vector<double>& x, const std::vector<double>& y) {
    double diff = 0, peak = 0;
    for (std::size_t i = 0; i < x.size(); ++i) diff = std::max(diff, std::abs(x[i] - y[i])), peak = std::max(peak, std::abs(y[i]));
    return diff / peak;
  };
  const double ea = error(b.first, a.first), ef = error(b.second, a.second);
  std::printf("P = 3 vs P = 1: carbody acceleration %.3e, car-end force %.3e of their peaks\n", ea, ef);
  // The extrapolated neighbour is off by O(j H³/6) in position (j the jerk) over a 1 ms
  // macro step; the car ends (≤ 3 Hz, 0.7 kN here) feel it far below 1 %.
  EXPECT_LT(ef, 1e-2);
  EXPECT_LT(ea, 1e-2);
}

// The car-by-car explicit integration against the whole train integrated as one system (CVODE
// BDF, error-controlled): three cars at 350 km/h on TB/T 3352 irregularities, the two rear cars
// braking (a 0.2 s ramp to 20 kN), 0.4 s. Differences of the car-end forces and the carbody
// accelerations relative to their peaks, at Zhai steps of 0.25 and 0.125 ms.
TEST(MultibodyTrain, CarByCarAgreesWithTheWholeTrainAsOneSystem) {
  line::IrregularityConfig ic;
  ic.seed = 5;
  ic.length = 400.0;
  const auto irregularity = line::TrackIrregularity::generate(ic);
  const std::string common =
      "formation: [motor, trailer, motor]\nspeed: 97.2222222222222\nstart: 150.0\nirregularity_ramp: 5.0\n"
      "forces:\n  - {car: 1, time: [0.0, 0.2], force: [0.0, -2.0e4]}\n  - {car: 2, time: [0.0, 0.2], force: [0.0, -2.0e4]}\n";
  struct Record {
    std::vector<double> force, acc;
  };
  auto run = [&](const std::string& scheme) {
    MultibodyTrain train("multibody_train", trainConfig(common + scheme), fixture().contact, fixture().straight, &irregularity);
    train.initialize(0.0);
    Record r;
    for (int k = 1; k <= 400; ++k) {
      if (k % 100 == 1) train.beginSegment((k - 1) * 1e-3);
      train.advance((k - 1) * 1e-3, 1e-3);
      for (std::size_t e = 0; e < train.endCount(); ++e) r.force.push_back(train.carEnd(e).longitudinal_force);
      for (std::size_t i = 0; i < train.carCount(); ++i)
        for (int d : {0, 1, 2}) r.acc.push_back(train.car(i).a()(d));
    }
    return r;
  };
  const Record ref = run("scheme: monolithic\nintegrator: {method: bdf, rtol: 1.0e-7, atol_displacement: 1.0e-10, atol_velocity: 1.0e-8, max_step: 2.5e-4}\n");
  auto error = [](const std::vector<double>& x, const std::vector<double>& y) {
    double d = 0, peak = 0;
    for (std::size_t i = 0; i < x.size(); ++i) d = std::max(d, std::abs(x[i] - y[i])), peak = std::max(peak, std::abs(y[i]));
    return d / peak;
  };
  // The carbody's acceleration per direction (x, y, z of every car), each against its own peak.
  auto direction = [&](const Record& z, int d) {
    std::vector<double> x, y;
    for (std::size_t i = static_cast<std::size_t>(d); i < z.acc.size(); i += 3) x.push_back(z.acc[i]), y.push_back(ref.acc[i]);
    return error(x, y);
  };
  std::vector<double> ef;
  std::vector<std::array<double, 3>> ea;
  for (const char* step : {"2.5e-4", "1.25e-4"}) {
    const Record z = run(std::string("scheme: cyclic\npartitions: 2\nintegrator: {method: zhai, step: ") + step + "}\n");
    ef.push_back(error(z.force, ref.force));
    ea.push_back({direction(z, 0), direction(z, 1), direction(z, 2)});
    std::printf("zhai %s s vs whole-train BDF: car-end force %.3e; carbody acceleration x %.3e, y %.3e, z %.3e of their peaks\n", step,
                ef.back(), ea.back()[0], ea.back()[1], ea.back()[2]);
  }
  // The explicit prediction makes the car-by-car sweep exact within a step, so what is left is
  // Zhai's own error: on the carbody's lateral and vertical acceleration it follows the wheels'
  // ≈ 200 Hz Hertz bounce (ωΔt ≈ 0.3 at 0.25 ms), a few 1e-4 of the peak (the single car shows
  // the same, test_integrators), and it is second order: halving the step must remove at least
  // half of it (measured 74–75 %, second order gives 75 %). The longitudinal acceleration follows
  // the car ends (≤ 3 Hz, the braking ramp): like the car-end force (~2e-5) it sits at the floor
  // of the BDF reference (rtol 1e-7) and of round-off (measured 1.7e-4 → 1.6e-4; a one-bit change
  // in the Hertz force moves the car-end error by half), so only their bounds are asserted.
  // (Until the cars started in vertical balance at speed, CarOptions::static_speed, an 87 N
  // start-up bounce dominated every direction's error.) Bounds 1e-3 and 2e-3.
  EXPECT_LT(ef[0], 1e-3);
  EXPECT_LT(ef[1], 1e-3);
  for (int d = 0; d < 3; ++d) EXPECT_LT(ea[0][static_cast<std::size_t>(d)], 2e-3) << "direction " << d;
  EXPECT_LT(ea[1][1], 0.5 * ea[0][1]);
  EXPECT_LT(ea[1][2], 0.5 * ea[0][2]);
}

namespace {
// One motor car under 80 kN of traction with its anti-slip off (a wheelset that slides keeps
// sliding: the falling friction), free motion, from 100 m at 30 m/s; `more` adds YAML lines.
std::string slidingMotorCar(const std::string& more = "") {
  return "formation: [motor]\nspeed: 30.0\nstart: 100.0\nlongitudinal_motion: free\n"
         "integrator: {method: zhai, step: 2.5e-4}\n"
         "traction:\n"
         "  car_types: [{name: motor, kind: motor, motored_axles: 4}, {name: trailer, kind: trailer}]\n"
         "  drive: {motor_model: torque_source, torque_time_constant: 0.01, rotor_inertia: 5.0, coupling_stiffness: 2.0e5,\n"
         "          coupling_damping: 100.0, gear_ratio: 2.379, gear_efficiency: 0.975,\n"
         "          anti_slip: {enabled: false, slip_speed: 0.4, cut_rate: 20.0, ramp_rate: 0.5}}\n"
         "  tractive_effort: {pieces: [{a: 8.0e4}]}\n"
         "  driver: {mode: notch_time, at: [0.0], notch: [1.0], jerk_limit: 2.0}\n" +
         more;
}

std::vector<line::LineSection> frictionSections(double from, double to, double scale) {
  std::vector<line::LineSection> s(3);
  s[0].from = -1000.0, s[0].to = from;
  s[1].from = from, s[1].to = to, s[1].friction_scale = scale;
  s[2].from = to, s[2].to = 1e5;
  return s;
}

void runTo(MultibodyTrain& train, double from, double to) {
  for (long k = std::lround(from / 1e-3); k < std::lround(to / 1e-3); ++k) train.advance(static_cast<double>(k) * 1e-3, 1e-3);
}

bool sameState(const MultibodyTrain& a, const MultibodyTrain& b) {
  const vehicle::Car &x = a.car(0), &y = b.car(0);
  return x.q().size() == y.q().size() && std::memcmp(x.q().data(), y.q().data(), sizeof(double) * static_cast<std::size_t>(x.q().size())) == 0 &&
         std::memcmp(x.v().data(), y.v().data(), sizeof(double) * static_cast<std::size_t>(x.v().size())) == 0;
}
}  // namespace

// The line's adhesion zones reach the creep forces (issue 19): each wheelset's contact takes the
// friction of the zone under its own chainage. (a) The same zone given by the line (sections,
// line::FrictionZones) and by the drives' low_adhesion gives bitwise the same run (the product
// 1 × s and s × 1 is exact: the two read the same wheelset chainage at the same instants).
// (b) A sliding wheelset on the zone (friction × 0.25) transmits its saturated creep force,
// scale · μ(w) · N, μ(w) Polach dry's falling friction at the slip speed w and N the normal loads
// of its two wheels, evaluated here independently: within 3 % below it (Polach's share
// (2/π)(k_A ε/(1 + (k_A ε)²) + atan(k_S ε)) → 1 at large creep; the lateral and spin creep of
// the running wheelset take a little of the friction; measured and printed). (c) Outside every
// zone (a zone the car never reaches) the run is bitwise that without zones; with prescribed
// speed the contact's factor is the zone's at each wheelset's chainage.
TEST(MultibodyTrain, LineFrictionZonesReachEveryWheelsetsCreepForce) {
  const line::FrictionZones zones(frictionSections(110.0, 10000.0, 0.25));
  ASSERT_EQ(zones.size(), 1u);
  MultibodyTrain by_line("multibody_train", trainConfig(slidingMotorCar()), fixture().contact, fixture().straight, nullptr);
  by_line.car(0).setFrictionZones(&zones);
  MultibodyTrain by_drive("multibody_train", trainConfig(slidingMotorCar("  low_adhesion: [{from: 110.0, to: 10000.0, friction_scale: 0.25}]\n")),
                          fixture().contact, fixture().straight, nullptr);
  by_line.initialize(0.0), by_drive.initialize(0.0);
  runTo(by_line, 0.0, 1.0), runTo(by_drive, 0.0, 1.0);
  EXPECT_TRUE(sameState(by_line, by_drive)) << "(a) line zone and drive low_adhesion differ";
  const wr::PolachParameters dry = wr::PolachParameters::dry();
  double worst = 0, least = 1e9, slip_min = 1e9;
  for (int k = 0; k < 1000; ++k) {
    by_line.advance(1.0 + k * 1e-3, 1e-3);
    const MultibodyDrives& d = *by_line.drives();
    const vehicle::Car& car = by_line.car(0);
    for (std::size_t a = 0; a < d.axleCount(); ++a) {
      const auto& ax = d.axle(a);
      const vehicle::WheelsetForces& f = car.workspace().contact[static_cast<std::size_t>(ax.wheelset)];
      const double limit = 0.25 * wr::polachFriction(dry, ax.slip_speed) * (f.wheel[0].normal + f.wheel[1].normal);
      EXPECT_EQ(car.contactFrictionScale()[static_cast<std::size_t>(ax.wheelset)], 0.25);
      const double share = ax.creep_force / limit;
      worst = std::max(worst, share), least = std::min(least, share), slip_min = std::min(slip_min, ax.slip_speed);
    }
  }
  std::printf("(b) sliding on the zone (slip >= %.2f m/s): creep force / (0.25 mu(w) N) in [%.4f, %.4f]\n", slip_min, least, worst);
  EXPECT_GT(slip_min, 1.0);  // sliding, far past the adhesion peak
  EXPECT_LE(worst, 1.0 + 1e-9);
  EXPECT_GE(least, 0.97);
  // (c) A zone the car never reaches: bitwise the run without zones, free motion and prescribed speed.
  const line::FrictionZones far(frictionSections(5000.0, 6000.0, 0.25));
  for (const std::string& cfg : {slidingMotorCar(), std::string("formation: [motor]\nspeed: 30.0\nstart: 100.0\nintegrator: {method: zhai, step: 2.5e-4}\n")}) {
    MultibodyTrain with("multibody_train", trainConfig(cfg), fixture().contact, fixture().straight, nullptr);
    MultibodyTrain without("multibody_train", trainConfig(cfg), fixture().contact, fixture().straight, nullptr);
    with.car(0).setFrictionZones(&far);
    with.initialize(0.0), without.initialize(0.0);
    runTo(with, 0.0, 0.5), runTo(without, 0.0, 0.5);
    EXPECT_TRUE(sameState(with, without)) << "(c) a zone out of reach changed the run";
  }
  // Prescribed speed over a zone boundary: each wheelset reads its own chainage.
  const line::FrictionZones near(frictionSections(105.0, 10000.0, 0.5));
  MultibodyTrain pres("multibody_train", trainConfig("formation: [motor]\nspeed: 30.0\nstart: 100.0\nintegrator: {method: zhai, step: 2.5e-4}\n"),
                      fixture().contact, fixture().straight, nullptr);
  pres.car(0).setFrictionZones(&near);
  pres.initialize(0.0);
  runTo(pres, 0.0, 0.2);
  const vehicle::Car& c = pres.car(0);
  const double s = c.chainageAt(c.time());
  for (std::size_t w = 0; w < c.model().wheelsets().size(); ++w) {
    const double x = s + c.model().description().bodies[static_cast<std::size_t>(c.model().wheelsets()[w])].x0;
    EXPECT_EQ(c.contactFrictionScale()[w], x >= 105.0 ? 0.5 : 1.0) << "wheelset " << w << " at " << x << " m";
  }
}
