// Pantograph on a car from the command line: a two-car train with the pantograph on the rear car
// (two partitions, Jacobi order) restarts bitwise after kill -9 between checkpoints and gives
// bitwise the same results on 1 and 2 threads; the run writes the base motion and force.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "support/cli_run.hpp"

namespace {
namespace fs = std::filesystem;
using hstsim::test::expectIdenticalResults;

hstsim::test::CliResult runHstsim(const std::string& args, const std::string& env = "") {
  return hstsim::test::runCli("hstsim_pantograph_car_cli", HSTSIM_EXE, args, env, HSTSIM_PANTOGRAPH_CAR_DIR);
}
fs::path scratch(const std::string& name) { return hstsim::test::scratchPath("hstsim_pantograph_car_cli", name); }
const std::string kCase = "cases/two_cars_pantograph.yaml";
}  // namespace

TEST(PantographOnCarCli, RestartsBitwiseAndIsIndependentOfTheThreadCount) {
  const fs::path ref = scratch("ref"), killed = scratch("killed"), two = scratch("two");
  const auto r = runHstsim("run " + kCase + " -q --threads 1 -o '" + ref.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  // kill -9 at step 150, between the checkpoints at 100 and 200: the restart redoes 100 … 150.
  EXPECT_EQ(runHstsim("run " + kCase + " -q --threads 1 -o '" + killed.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=150").code, 137);
  const auto kr = runHstsim("restart '" + killed.string() + "' -q");
  ASSERT_EQ(kr.code, 0) << kr.err;
  expectIdenticalResults(ref / "results.h5", killed / "results.h5");
  const auto t2 = runHstsim("run " + kCase + " -q --threads 2 -o '" + two.string() + "'");
  ASSERT_EQ(t2.code, 0) << t2.err;
  expectIdenticalResults(ref / "results.h5", two / "results.h5");
  // The base follows the carbody: it moved (irregular track); the strips stand over the mount's
  // y = 0.1 m plus the carbody's small lateral motion; the base pushes up (the pantograph presses).
  const hstsim::io::ResultsReader res(ref / "results.h5");
  const Eigen::MatrixXd base = res.read("pantograph/base_motion"), force = res.read("pantograph/base_force");
  EXPECT_GT(base.col(0).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_NEAR(base(0, 1), 0.1, 0.01);
  EXPECT_GT(force.col(0).minCoeff(), 0.0);
}

// The whole system (issue 15): the pantograph on the 4th car of the 8-car EMU on the flexible slab
// track on the viaduct, under the catenary (cases/whole_system), 60 ms. The track's static preload
// lowers the cars onto the deflected rails; the pantograph's base then takes the carbody's static
// position and the pantograph is seated again, so that at t0 the base is exactly at the mount point
// of the sunk carbody and the strip presses with its static force. Over the run the base follows
// the carbody (the exchange holds the carbody's motion at the start of each 0.1 ms macro step), and
// the run restarts bitwise after kill -9 and is the same on 2 threads.
TEST(PantographOnCarCli, OnTheFlexibleViaductTheBaseSitsOnTheSunkCarbodyAndTheRunRestartsBitwise) {
  const std::string whole = "../../cases/whole_system/crh380a_8car_viaduct_catenary_350kmh.yaml";
  const std::string set = " --set simulation.duration=0.06 --set checkpoint.interval=0.02";
  const fs::path ref = scratch("whole_ref"), killed = scratch("whole_killed"), two = scratch("whole_two");
  const auto r = runHstsim("run " + whole + set + " -q --threads 1 -o '" + ref.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const hstsim::io::ResultsReader res(ref / "results.h5");
  const Eigen::MatrixXd base = res.read("pantograph/base_motion"), body = res.read("multibody_train/car_4/body_displacement");
  const Eigen::MatrixXd force = res.read("pantograph/contact_force");
  // Mount x = −8.75 m from the carbody's CoG, y = 0: z_mount = z + φ·0 − θ·(−8.75).
  auto mount = [&](Eigen::Index k) { return body(k, 2) + 8.75 * body(k, 4); };
  // t0: the same state, bitwise up to the one product; and sunk (a rigid track gives exactly 0;
  // here the rails deflect ≈ 1.3 mm and the girders ≈ 0.8 mm under the train).
  EXPECT_NEAR(base(0, 0), mount(0), 1e-15);
  EXPECT_LT(base(0, 0), -1e-4);
  // Seated: the pantograph in static equilibrium against the wire (the seating iterates to
  // 1e-12 m): the strip's force is the base's force on the lowest stage plus the aerodynamic
  // uplift at 97.22 m/s (cases/library/pantograph_dsa380.yaml: F = 0.012312 v² + 0.00612 v − 0.2),
  // and the base's force is the static uplift 70 N plus the lowest stage's 0.1 N/m spring over
  // its static stroke (< 0.1 m: < 0.01 N).
  const Eigen::MatrixXd base_force = res.read("pantograph/base_force");
  const double v = 97.2222222222222, f_aero = 0.012312 * v * v + 0.00612 * v - 0.2;
  EXPECT_NEAR(force(0, 0), base_force(0, 0) + f_aero, 1e-9 * force(0, 0));
  EXPECT_NEAR(base_force(0, 0), 70.0, 0.01);
  // Every row: the base lags the carbody by at most one macro step: |Δ| ≤ max|ż_mount|·h, the
  // rate from the 1 ms output rows (×2 for the rate's variation within a row).
  double rate = 0, worst = 0;
  for (Eigen::Index k = 1; k < base.rows(); ++k) rate = std::max(rate, std::abs(mount(k) - mount(k - 1)) / 1e-3);
  for (Eigen::Index k = 0; k < base.rows(); ++k) worst = std::max(worst, std::abs(base(k, 0) - mount(k)));
  EXPECT_GT(rate, 0.0);
  EXPECT_LE(worst, 2.0 * rate * 1e-4);
  // kill -9 at step 300, between the checkpoints at 200 and 400.
  EXPECT_EQ(runHstsim("run " + whole + set + " -q --threads 1 -o '" + killed.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=300").code, 137);
  const auto kr = runHstsim("restart '" + killed.string() + "' -q");
  ASSERT_EQ(kr.code, 0) << kr.err;
  expectIdenticalResults(ref / "results.h5", killed / "results.h5");
  const auto t2 = runHstsim("run " + whole + set + " -q --threads 2 -o '" + two.string() + "'");
  ASSERT_EQ(t2.code, 0) << t2.err;
  expectIdenticalResults(ref / "results.h5", two / "results.h5");
}

// The pantograph's base reaction and the aerodynamic load on the same carbody (two slots of the
// car's attached load, both in the checkpoint) and the pantograph's uplift from the apparent wind
// (its air speed in the checkpoint): kill -9 at step 150, restart from the checkpoint at step 100,
// results bitwise the uninterrupted run's; and bitwise the same on two threads (Jacobi order).
TEST(PantographOnCarCli, WithAerodynamicLoadsOnTheSameCarbodyRestartsBitwise) {
  const std::string c = "cases/two_cars_pantograph_wind.yaml";
  const fs::path ref = scratch("wind_ref"), killed = scratch("wind_killed"), two = scratch("wind_two");
  const auto r = runHstsim("run " + c + " -q --threads 1 -o '" + ref.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(runHstsim("run " + c + " -q --threads 1 -o '" + killed.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=150").code, 137);
  const auto kr = runHstsim("restart '" + killed.string() + "' -q");
  ASSERT_EQ(kr.code, 0) << kr.err;
  expectIdenticalResults(ref / "results.h5", killed / "results.h5");
  const auto t2 = runHstsim("run " + c + " -q --threads 2 -o '" + two.string() + "'");
  ASSERT_EQ(t2.code, 0) << t2.err;
  expectIdenticalResults(ref / "results.h5", two / "results.h5");
  // Both loads were there: the base pushed up and the cars felt the side force.
  const hstsim::io::ResultsReader res(ref / "results.h5");
  EXPECT_GT(res.read("pantograph/base_force").col(0).minCoeff(), 0.0);
  EXPECT_LT(res.read("aerodynamics/multibody_train/car_1/aerodynamic_force").col(1).minCoeff(), -1e3);  // from 0 at the ramp start
}
