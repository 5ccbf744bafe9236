// Pantograph on a car from the command line: a two-car train with the pantograph on the rear car
// (two partitions, Jacobi order) restarts bitwise after kill -9 between checkpoints and gives
// bitwise the same results on 1 and 2 threads; the run writes the base motion and force.
#include <gtest/gtest.h>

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
