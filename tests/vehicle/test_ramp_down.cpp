// Nonlinear critical speed by the ramp-down method against the linear critical speeds
// (linear_stability.hpp) for the CRH380A-like car on S1002 / UIC60 1:40 at 1360 mm
// back-to-back: a high-conicity pair (λe 0.63 at 0.5 mm, 0.38 at 1 mm, 0.185 at 3 mm, flange
// contact at 6.3 mm) on which the car hunts. Started at 200 m/s with every wheelset displaced by
// 6 mm it runs first in a flange-contact limit cycle (≈ 6 mm, 5.4 Hz), which ends near 167 m/s,
// then in a small cycle (≤ 2 mm, ≈ 8 Hz) that ends near 98 m/s.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "subsystems/vehicle/car.hpp"
#include "subsystems/vehicle/linear_stability.hpp"
#include "subsystems/vehicle/running_indices.hpp"
#include "vehicle_fixtures.hpp"

namespace vh = hstsim::vehicle;
namespace wr = hstsim::wheel_rail;

namespace {

// A ramp-down of the library's CRH380A-like car on perfect straight track: from v0 at 2 m/s²
// (slow against the hunting's growth and decay, a few seconds), every wheelset displaced by
// `kick` at the start, for `samples` output steps of 2 ms. The speed and every wheelset's
// lateral displacement at each sample.
struct RampDownRecord {
  std::vector<double> speed;
  std::vector<std::vector<double>> y;
};
RampDownRecord rampDown(const vh::CarModel& model, double v0, double kick, int samples) {
  const hstsim::line::Alignment straight(hstsim::line::AlignmentConfig{});
  vh::Car car("car", model, straight, nullptr, 0.0, v0, vh::CarIntegratorSettings{}, 2.0);
  hstsim::Vector q0 = hstsim::Vector::Zero(model.dofCount());
  for (int w : model.wheelsets()) q0(6 * w + 1) = kick;
  car.setInitialState(q0, hstsim::Vector::Zero(model.dofCount()));
  car.initialize(0.0);
  RampDownRecord r;
  r.y.resize(model.wheelsets().size());
  for (int k = 1; k <= samples; ++k) {
    const double t = k * 2e-3;
    car.advanceTo(t);
    r.speed.push_back(car.speedAt(t));
    for (std::size_t w = 0; w < r.y.size(); ++w) r.y[w].push_back(car.q()(6 * model.wheelsets()[w] + 1));
  }
  return r;
}

}  // namespace

TEST(RampDown, NonlinearCriticalSpeedsAgreeWithTheLinearOnesOfTheirAmplitudes) {
  const auto cfg = vehicle_test::crh380aContact(1.360);
  const wr::TableVehicleContact contact(cfg);
  const auto type = vehicle_test::readCarType("cases/library/vehicle_crh380a.yaml");
  const vh::CarModel model(vh::describeCar(type), contact);
  // From 200 m/s with a 6 mm kick, 65 s: down to 70 m/s.
  const auto [speed, y] = rampDown(model, 200.0, 6e-3, 32500);
  // Two criteria (1 s windows, 5 s settling, the case defaults): an amplitude of 0.1 mm finds
  // the end of any limit cycle (the small one shrinks to 0.5-0.8 mm and then vanishes within a
  // second, to < 0.01 mm: the threshold only has to lie between); 3 mm lies between the two
  // cycles (≈ 6 mm and ≤ 2.2 mm, measured) and finds the end of the flange-contact cycle.
  const double v_small = vh::rampDownCriticalSpeed(speed, y, 500, 1e-4, 2500);
  const double v_large = vh::rampDownCriticalSpeed(speed, y, 500, 3e-3, 2500);
  ASSERT_TRUE(vh::rampDownHuntsAtStart(y, 500, 3e-3, 2500)) << "no flange-contact hunting at 200 m/s";
  // Linear critical speeds with the equivalent conicity of each amplitude.
  auto linear = [&](double A) {
    const wr::LinearVehicleContact lin(contact, A);
    const vh::CarModel m(vh::describeCar(type), lin);
    return vh::linearCriticalSpeed(m, 20.0, 300.0, 10.0, 0.5);
  };
  const double v_05 = linear(0.5e-3), v_1 = linear(1e-3);
  double v_max = 0.0;
  for (double A : {2e-3, 3e-3, 4e-3, 5e-3}) v_max = std::max(v_max, linear(A));
  std::printf("ramp-down: flange-contact cycle ends at %.1f m/s, the last cycle at %.1f m/s; linear: %.1f m/s (λe at 0.5 mm), %.1f m/s (1 mm), "
              "max over 2-5 mm %.1f m/s\n", v_large, v_small, v_05, v_1, v_max);
  ASSERT_GT(v_small, 0.0);
  // The small cycle: it disappears at an amplitude of 0.5-1 mm, so where it does must lie
  // between the linear critical speeds of those amplitudes' equivalent conicities.
  EXPECT_GE(v_small, v_05);
  EXPECT_LE(v_small, v_1);
  // The large cycle (describing-function argument): above the largest linear critical speed
  // over the amplitudes a disturbance grows through every amplitude up to flange contact; below
  // it some amplitude is damped and the oscillation cannot grow past it. So the flange-contact
  // cycle ends near max_A V_c(A). 3 %: the 1 mm amplitude grid (the true maximum can lie
  // between its points), the reported speed's lag of up to one window (2 m/s, 1.2 %), and the
  // harmonic linearisation itself.
  EXPECT_NEAR(v_large, v_max, 0.03 * v_max);
}

// The same car at its own 1353 mm back-to-back: the pair's conicity is low (λe 0.015-0.018 at
// 1-3 mm, rising to 0.05-0.08 at 4-7 mm: an increasing conicity function, for which large
// limit cycles below the linear critical speed are possible), so the ramp starts high and with
// a large kick — 250 m/s, every wheelset displaced 8 mm (flange contact at 9.75 mm) — to find
// such a cycle if it exists. The linear analysis has no critical speed below 300 m/s.
TEST(RampDown, AtTheCarsOwnBackToBackNoHuntingBelow250MetresPerSecond) {
  const auto cfg = vehicle_test::crh380aContact(1.353);
  const wr::TableVehicleContact contact(cfg);
  const auto type = vehicle_test::readCarType("cases/library/vehicle_crh380a.yaml");
  const vh::CarModel model(vh::describeCar(type), contact);
  // From 250 m/s with an 8 mm kick, 25 s: down to 200 m/s.
  const double kick = 8e-3, threshold = 1e-4;
  const auto [speed, y] = rampDown(model, 250.0, kick, 12500);
  const wr::LinearVehicleContact lin(contact, 3e-3);
  const vh::CarModel linear_model(vh::describeCar(type), lin);
  const double v_lin = vh::linearCriticalSpeed(linear_model, 20.0, 300.0, 10.0, 0.5);
  // The settling time of the kick, from the linear analysis (not a tuned number): the slowest
  // lateral mode at the top speed (the carbody's lateral sway, ζ ≈ 0.16 at 0.55 Hz) decays at
  // σ = ζ·2πf, so a stable car's 8 mm kick is below the 0.1 mm threshold after ln(kick/threshold)/σ
  // (≈ 8 s; a hunting cycle is sustained past it). The wheelsets' own modes decay faster.
  const vh::StabilityResult top = vh::linearStability(linear_model, 250.0);
  const double sigma = top.least_damped.damping_ratio * 2 * M_PI * top.least_damped.frequency;
  ASSERT_GT(sigma, 0.0);
  const int settle = static_cast<int>(std::ceil(std::log(kick / threshold) / sigma / 2e-3));
  ASSERT_LT(settle, 7500);  // leaves at least 10 s of the ramp to judge
  const double v_nl = vh::rampDownCriticalSpeed(speed, y, 500, threshold, settle);
  double late = 0.0;  // the largest wheelset displacement after the settling time
  for (const auto& w : y)
    for (std::size_t k = static_cast<std::size_t>(settle); k < w.size(); ++k) late = std::max(late, std::abs(w[k]));
  std::printf("1353 mm: slowest lateral mode at 250 m/s %.3f Hz, zeta %.4f: settling %.2f s; largest wheelset displacement after it %.2e m; "
              "ramp-down critical speed %s; linear (λe at 3 mm) %s\n",
              top.least_damped.frequency, top.least_damped.damping_ratio, settle * 2e-3, late,
              v_nl > 0 ? std::to_string(v_nl).c_str() : "none above 200 m/s", v_lin > 0 ? std::to_string(v_lin).c_str() : "none below 300 m/s");
  // The kick dies out: after the settling no wheelset oscillates by 0.1 mm, so the method finds
  // no hunting and the car does not hunt at the start; and independently of the criterion's
  // windows: after it no wheelset is displaced by as much as the threshold.
  EXPECT_FALSE(vh::rampDownHuntsAtStart(y, 500, threshold, settle));
  EXPECT_LT(v_nl, 0.0);
  EXPECT_LT(late, threshold);
  // Consistent with the linear analysis: no linear critical speed in its scan up to 300 m/s.
  EXPECT_LT(v_lin, 0.0);
}
