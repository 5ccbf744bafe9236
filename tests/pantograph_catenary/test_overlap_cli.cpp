// The overlap case from the command line (cases/catenary_overlap/overlap_300kmh.yaml, shortened
// to the transfer: the pantograph from 300 m for 0.45 s, through the wires' crossing region):
// restart after kill -9 between checkpoints and a second thread give bitwise the same results;
// a pantograph outside the sections' supports is refused with file:line:column and exit 1.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "support/cli_run.hpp"

namespace {
namespace fs = std::filesystem;

hstsim::test::CliResult runHstsim(const std::string& args, const std::string& env = "") {
  return hstsim::test::runCli("hstsim_overlap_cli", HSTSIM_EXE, args, env, HSTSIM_SOURCE_DIR);
}
fs::path scratch(const std::string& name) { return hstsim::test::scratchPath("hstsim_overlap_cli", name); }
const std::string kCase =
    "cases/catenary_overlap/overlap_300kmh.yaml -q --set pantographs[0].x0=300 --set simulation.duration=0.45"
    " --set checkpoint.interval=0.2 --set current_collection.window=[300,330]";
}  // namespace

TEST(OverlapCli, RestartsBitwiseAndIsIndependentOfTheThreadCount) {
  const fs::path ref = scratch("ref"), killed = scratch("killed"), two = scratch("two");
  const auto r = runHstsim("run " + kCase + " --threads 1 -o '" + ref.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  // kill -9 at step 300, between the checkpoints at 0.2 and 0.4 s: the restart redoes 0.2 … 0.3 s.
  EXPECT_EQ(runHstsim("run " + kCase + " --threads 1 -o '" + killed.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=300").code, 137);
  const auto kr = runHstsim("restart '" + killed.string() + "' -q");
  ASSERT_EQ(kr.code, 0) << kr.err;
  hstsim::test::expectIdenticalResults(ref / "results.h5", killed / "results.h5");
  const auto t2 = runHstsim("run " + kCase + " --threads 2 -o '" + two.string() + "'");
  ASSERT_EQ(t2.code, 0) << t2.err;
  hstsim::test::expectIdenticalResults(ref / "results.h5", two / "results.h5");
}

TEST(OverlapCli, PantographOutsideTheSectionsIsAnInputError) {
  const auto r = runHstsim("validate cases/catenary_overlap/overlap_300kmh.yaml --set pantographs[0].x0=-10");
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(std::regex_search(r.err, std::regex("overlap_300kmh\\.yaml:[0-9]+:[0-9]+: pantographs: every pantograph must stay under the catenary"))) << r.err;
  const auto s = runHstsim("validate cases/catenary_overlap/overlap_300kmh.yaml --set catenary.sections[1].span_count=2");
  EXPECT_EQ(s.code, 1);
  EXPECT_NE(s.err.find("shorter than its overlaps"), std::string::npos) << s.err;
}
