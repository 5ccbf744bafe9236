// ground_motion::GroundMotion: Boore baseline correction on El Centro 1940, consistent
// integration, PGA scaling, wave passage.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "hstsim/core/error.hpp"
#include "hstsim/io/accelerogram_reader.hpp"
#include "hstsim/io/config_tree.hpp"
#include "hstsim/io/config_visitors.hpp"
#include "subsystems/ground_motion/ground_motion.hpp"

namespace {

using namespace hstsim::ground_motion;


AccelerationRecord elCentro() {
  const auto a = hstsim::io::readAccelerogram(std::string(HSTSIM_TEST_DATA_DIR) + "/elcentro_1940_S90W_USACA47.035.txt", "caltech_vol2");
  return {a.dt, a.acceleration};
}

double maxAbs(const std::vector<double>& x, std::size_t from = 0) {
  double m = 0;
  for (std::size_t i = from; i < x.size(); ++i) m = std::max(m, std::abs(x[i]));
  return m;
}

TEST(GroundMotion, ElCentroBaselineCorrection) {
  const AccelerationRecord rec = elCentro();
  BaselineCorrection off;
  off.enabled = false;
  const GroundMotion raw(rec, off);
  const GroundMotion g(rec, BaselineCorrection{});
  const std::size_t five = static_cast<std::size_t>(std::lround(5.0 / rec.dt));
  auto report = [&](const char* name, const GroundMotion& m) {
    const auto& d = m.displacements();
    // The last 5 s of the listed record (it starts m.lead() samples in) and of the motion.
    const std::size_t end_listed = m.lead() + rec.acceleration.size();
    const auto [lo, hi] = std::minmax_element(d.begin() + static_cast<std::ptrdiff_t>(end_listed - five - 1),
                                              d.begin() + static_cast<std::ptrdiff_t>(end_listed));
    std::printf("%s: %.1f s lead, PGA %.4f m/s^2, PGV %.4f m/s, v_end %.2e m/s (%.3f %% of PGV), PGD %.4f m, "
                "last 5 s listed: d in [%.4f, %.4f] m, last 5 s of the motion: max |d| %.4f m\n",
                name, m.dt() * static_cast<double>(m.lead()), m.pga(), maxAbs(m.velocities()), m.velocities().back(),
                100 * std::abs(m.velocities().back()) / maxAbs(m.velocities()), maxAbs(d), *lo, *hi,
                maxAbs(d, d.size() - five - 1));
  };
  report("raw (integrated as listed)", raw);
  report("corrected (default: whole-record mean, quadratic on v, 0.1 Hz order 4 acausal, pads kept)", g);
  BaselineCorrection b05;
  b05.highpass_hz = 0.05;
  report("corrected with 0.05 Hz", GroundMotion(rec, b05));
  BaselineCorrection strip;
  strip.keep_pads = false;
  report("pads stripped, end at rest", GroundMotion(rec, strip));
  strip.end_at_rest = false;
  report("pads stripped, no end-at-rest step", GroundMotion(rec, strip));

  // Final velocity: |v_end| < 1 % of the peak velocity.
  EXPECT_LT(std::abs(g.velocities().back()), 0.01 * maxAbs(g.velocities()));
  // No drift: over the last 5 s of the motion (the end of the kept pad, where the filter's
  // response has died out) |d| stays below 5 % of the peak displacement; a drifting record
  // grows there instead (raw: 6.3 m).
  const auto& d = g.displacements();
  EXPECT_LT(maxAbs(d, d.size() - five - 1), 0.05 * maxAbs(d));
  // The correction removes long periods only: PGA within 3 % of the listed record's.
  EXPECT_NEAR(g.pga() / raw.pga(), 1.0, 0.03);
  // Sanity check against Caltech's own processing (header: PGV 36.93 cm/s, PGD 19.34 cm,
  // band-pass 0.05–0.07 Hz ramp, with an initial velocity): 5 % for the different filter.
  EXPECT_NEAR(maxAbs(g.velocities()) / 0.3692861, 1.0, 0.05);
  EXPECT_NEAR(maxAbs(d) / 0.1934397, 1.0, 0.05);
}

TEST(GroundMotion, ScalingToTargetPga) {
  const AccelerationRecord rec = elCentro();
  GroundMotionConfig c;
  c.file = "elcentro";
  c.target_pga = 0.1 * 9.80665;
  const GroundMotionSet set = makeGroundMotions(c, rec);
  ASSERT_NE(set.lateral(), nullptr);
  EXPECT_EQ(set.vertical(), nullptr);
  std::printf("scaled to 0.1 g: PGA %.15f m/s^2 (factor %.6f)\n", set.lateral()->pga(), set.lateral()->scale());
  EXPECT_NEAR(set.lateral()->pga(), 0.980665, 1e-15);  // one rounding of x·(target/x)
  // Velocity and displacement carry the same factor.
  const GroundMotion unscaled(rec, BaselineCorrection{});
  EXPECT_NEAR(set.lateral()->displacement(20.0) / unscaled.displacement(20.0), set.lateral()->scale(), 1e-12);
}

TEST(GroundMotion, ConstantAccelerationIntegratesExactly) {
  AccelerationRecord rec{0.01, std::vector<double>(1001, 1.7)};
  BaselineCorrection off;
  off.enabled = false;
  const GroundMotion g(rec, off, 2.0);
  double worst_v = 0, worst_d = 0;
  for (std::size_t i = 0; i < rec.acceleration.size(); ++i) {
    const double t = 0.01 * static_cast<double>(i);
    worst_v = std::max(worst_v, std::abs(g.velocities()[i] - 1.7 * t));
    worst_d = std::max(worst_d, std::abs(g.displacements()[i] - 0.5 * 1.7 * t * t));
  }
  std::printf("constant acceleration, 1000 steps: max |v - at| = %.2e m/s, max |d - at^2/2| = %.2e m\n", worst_v, worst_d);
  // Rounding of 1000 accumulated additions: v = 17 m/s, d = 85 m at the end.
  EXPECT_LT(worst_v, 1e-12);
  EXPECT_LT(worst_d, 1e-11);
  // Between samples and around the ends (start_time = 2 s): zero before, a·τ, a·τ²/2 inside.
  const GroundState s = g.state(2.0 + 3.4567);
  EXPECT_NEAR(s.acceleration, 1.7, 1e-14);
  EXPECT_NEAR(s.velocity, 1.7 * 3.4567, 1e-12);
  EXPECT_NEAR(s.displacement, 0.5 * 1.7 * 3.4567 * 3.4567, 1e-11);
  const GroundState before = g.state(1.999);
  EXPECT_EQ(before.acceleration, 0.0);
  EXPECT_EQ(before.velocity, 0.0);
  EXPECT_EQ(before.displacement, 0.0);
  const GroundState after = g.state(13.0);  // end at 12 s: a = 0, v held, d continues with v
  EXPECT_EQ(after.acceleration, 0.0);
  EXPECT_NEAR(after.velocity, 17.0, 1e-12);
  EXPECT_NEAR(after.displacement, 85.0 + 17.0, 1e-10);
}

TEST(GroundMotion, WavePassageShiftsTheRecord) {
  const AccelerationRecord rec = elCentro();
  const double c_app = 500.0, x = 100.0;  // 0.2 s = 10 samples of delay
  const GroundMotion g(rec, BaselineCorrection{}, 0.0, c_app, 0.0);
  EXPECT_DOUBLE_EQ(g.delay(x), 0.2);
  double worst = 0;
  for (std::size_t i = 0; i + 10 < g.accelerations().size(); i += 7) {
    const double t = g.startTime() + rec.dt * static_cast<double>(i);
    const GroundState s = g.at(t + 0.2, x);
    worst = std::max({worst, std::abs(s.acceleration - g.accelerations()[i]), std::abs(s.velocity - g.velocities()[i]),
                      std::abs(s.displacement - g.displacements()[i])});
  }
  std::printf("wave passage 0.2 s: max deviation from the shifted samples %.2e\n", worst);
  // Exact up to the rounding of t + 0.2 − 0.2 (≈ 1e-14 s at t ≈ 50 s) times the jerk
  // (≲ 1e3 m/s³) and the derivatives.
  EXPECT_LT(worst, 1e-11);
  EXPECT_EQ(g.at(g.startTime() + 0.1, x).acceleration, 0.0);  // the wave has not arrived yet
  EXPECT_NE(g.at(g.startTime() + 0.3, x).acceleration, 0.0);
  // Uniform excitation (c_app = 0): no delay anywhere.
  const GroundMotion u(rec, BaselineCorrection{});
  EXPECT_EQ(u.at(3.21, 1e4).displacement, u.displacement(3.21));
}

TEST(GroundMotion, BothDirectionsAndBadInput) {
  const std::string f = std::string(HSTSIM_TEST_DATA_DIR) + "/imperial_valley_1979_elcentro_fn_fp.txt";
  const auto fn = hstsim::io::readAccelerogram(f, "two_column", "FN");
  const auto fp = hstsim::io::readAccelerogram(f, "two_column", "FP");
  GroundMotionConfig c;
  c.file = f;
  c.format = "two_column";
  c.component = "FN";
  c.second_component = "FP";
  c.direction = Direction::kBoth;
  c.target_pga = 2.0;
  const AccelerationRecord rfn{fn.dt, fn.acceleration}, rfp{fp.dt, fp.acceleration};
  const GroundMotionSet set = makeGroundMotions(c, rfn, &rfp);
  ASSERT_NE(set.lateral(), nullptr);
  ASSERT_NE(set.vertical(), nullptr);
  EXPECT_NEAR(set.lateral()->pga(), 2.0, 1e-14);
  EXPECT_DOUBLE_EQ(set.vertical()->scale(), set.lateral()->scale());  // the ratio of the components is kept
  std::printf("Imperial Valley 1979 FN/FP scaled to 2 m/s^2: factor %.4f, FP PGA %.4f m/s^2\n", set.lateral()->scale(),
              set.vertical()->pga());

  auto expectKey = [](auto fun, const std::string& key) {
    try {
      fun();
      ADD_FAILURE() << "no InputError for " << key;
    } catch (const hstsim::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  expectKey([&] { GroundMotion(AccelerationRecord{0.0, {1, 2, 3}}, BaselineCorrection{}); }, "ground_motion.dt");
  expectKey([&] { GroundMotion(AccelerationRecord{0.01, {1}}, BaselineCorrection{}); }, "ground_motion.file");
  BaselineCorrection high;
  high.highpass_hz = 60.0;  // above fs/2 = 50 Hz
  expectKey([&] { GroundMotion(AccelerationRecord{0.01, {1, 2, 3}}, high); }, "ground_motion.baseline.highpass_hz");
  expectKey([&] { makeGroundMotions(c, rfn, nullptr); }, "ground_motion.second_component");
}

TEST(GroundMotionConfig, ReadsThroughTheSchema) {
  using hstsim::io::ConfigTree;
  GroundMotionConfig c;
  hstsim::io::readConfig(ConfigTree::parse("file: kobe.txt\nformat: two_column\ncomponent: FN\nsecond_component: FP\n"
                                           "direction: both\ntarget_pga: 3.0\napparent_velocity: 800\n"
                                           "baseline: {highpass_hz: 0.05, polynomial_order: 1}\n",
                                           "eq.yaml"),
                         c);
  EXPECT_EQ(c.direction, Direction::kBoth);
  EXPECT_DOUBLE_EQ(c.baseline.highpass_hz, 0.05);
  EXPECT_EQ(c.baseline.polynomial_order, 1);
  EXPECT_NE(hstsim::io::writeConfig(c).find("second_component: FP"), std::string::npos);
  EXPECT_NE(hstsim::io::documentSchema(GroundMotionConfig{}, "ground_motion").find("highpass_hz"), std::string::npos);
  GroundMotionConfig bad;
  try {
    hstsim::io::readConfig(ConfigTree::parse("file: x\ndirection: both\n", "eq.yaml"), bad);
    ADD_FAILURE() << "no InputError";
  } catch (const hstsim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("second_component"), std::string::npos) << e.what();
  }
  EXPECT_THROW(hstsim::io::readConfig(ConfigTree::parse("file: x\nformat: smc\n", "eq.yaml"), bad), hstsim::InputError);
}

}  // namespace
