// Wind on the deck from the command line (cases/crosswind/viaduct_deck_wind.yaml): the turbulent
// run is bitwise the same for 1 and 2 threads and after kill -9 and restart (the loads are a
// function of (t, q, v) and the seeded field: nothing of them needs checkpointing); the report
// has the deck-wind section; bad input is reported with file:line:column and exit 1.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <vector>
#include <string>

#include "hstsim/io/results_file.hpp"
#include "support/cli_run.hpp"

namespace {
namespace fs = std::filesystem;
using hstsim::test::expectIdenticalResults;

hstsim::test::CliResult runHstsim(const std::string& args, const std::string& env = "") {
  return hstsim::test::runCli("hstsim_deck_wind_cli", HSTSIM_EXE, args, env, HSTSIM_SOURCE_DIR);
}
fs::path scratch(const std::string& name) { return hstsim::test::scratchPath("hstsim_deck_wind_cli", name); }
const std::string kCase = "cases/crosswind/viaduct_deck_wind.yaml";

// The case with its includes made absolute and the deck section's coefficients written inline
// (so that a test can change one of them and find its line), then `edit` applied.
fs::path variant(const std::string& name, const std::function<void(std::string&)>& edit) {
  const std::string src = std::string(HSTSIM_SOURCE_DIR) + "/cases/";
  std::string text = hstsim::test::slurp(src + "crosswind/viaduct_deck_wind.yaml");
  const std::string inc = "include: ../library/aero/deck_box_girder_example.yaml";
  const std::size_t at = text.find(inc);
  EXPECT_NE(at, std::string::npos);
  text.replace(at, inc.size(),
               "width: 12.0\n    depth: 3.05\n    clip_angle: 0.25\n    without_train:\n      drag: [1.5]\n      lift: [-0.15, 3.5]\n      moment: [0.02, 0.9]");
  for (std::size_t p; (p = text.find("../library/")) != std::string::npos;) text.replace(p, 11, src + "library/");
  edit(text);
  const fs::path file = scratch(name + ".yaml");
  std::ofstream(file) << text;
  return file;
}

void replaceOnce(std::string& text, const std::string& from, const std::string& to) {
  const std::size_t p = text.find(from);
  ASSERT_NE(p, std::string::npos) << from;
  text.replace(p, from.size(), to);
}
}  // namespace

TEST(DeckWindCli, TurbulentRunIsBitwiseForOneAndTwoThreadsAndAfterKill) {
  const std::string set = " --set simulation.duration=3.0";
  const fs::path one = scratch("one"), two = scratch("two"), killed = scratch("killed");
  const auto r1 = runHstsim("run " + kCase + set + " -q --threads 1 -o '" + one.string() + "'");
  ASSERT_EQ(r1.code, 0) << r1.err;
  const auto r2 = runHstsim("run " + kCase + set + " -q --threads 2 -o '" + two.string() + "'");
  ASSERT_EQ(r2.code, 0) << r2.err;
  expectIdenticalResults(one / "results.h5", two / "results.h5");
  // kill -9 at step 1250 (2.5 s), between the checkpoints at 2.0 s and 3.0 s.
  EXPECT_EQ(runHstsim("run " + kCase + set + " -q --threads 2 -o '" + killed.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=1250").code, 137);
  const auto kr = runHstsim("restart '" + killed.string() + "' -q --threads 1");
  ASSERT_EQ(kr.code, 0) << kr.err;
  expectIdenticalResults(one / "results.h5", killed / "results.h5");

  // The wind reaches the deck: from the left (β_w = 90°) it pushes the girders to −y. The mean
  // load per span at t0 on the bare deck is ½ρU²D C_D·32 m with U = 25 (20/10)^0.16 m/s
  // (power law) plus the turbulence at t0: within ±60 % of the mean (I_u = 0.15, peaks of a few σ,
  // and the lift's share of F_y through β).
  const hstsim::io::ResultsReader res(one / "results.h5");
  const Eigen::MatrixXd f = res.read("deck_wind/span_load"), uy = res.read("bridge/midspan_lateral_displacement");
  const double U = 25.0 * std::pow(2.0, 0.16), mean = 0.5 * 1.225 * U * U * 3.05 * 1.5 * 32.0;
  EXPECT_LT(f(0, 0), -0.4 * mean);
  EXPECT_GT(f(0, 0), -1.6 * mean);
  EXPECT_LT(uy.col(2).mean(), 0.0);
  // The train covers span 1 early, the bare deck again at the end (3 s: the last axle at 95 m).
  const Eigen::MatrixXd cover = res.read("deck_wind/train_coverage");
  EXPECT_EQ(cover(0, 5), 0.0);
  EXPECT_EQ(cover(500, 0), 1.0);  // t = 1 s: the train spans [−100, 96] m

  const auto rep = runHstsim("report '" + one.string() + "'");
  ASSERT_EQ(rep.code, 0) << rep.err;
  EXPECT_NE(rep.out.find("deck wind"), std::string::npos) << rep.out;
}

TEST(DeckWindCli, BadInputIsReportedWithItsPlace) {
  struct Bad {
    std::string name, from, to, message;
  };
  const std::vector<Bad> cases = {
      {"negative_width", "width: 12.0", "width: -12.0", "bridge.wind.width"},
      {"zero_clip", "clip_angle: 0.25", "clip_angle: 0.0", "bridge.wind.clip_angle"},
      {"five_coefficients", "drag: [1.5]", "drag: [1.5, 0, 0, 0, 1]", "bridge.wind.without_train.drag: must list 1 to 4 coefficients"},
      {"deck_above_levels", "deck_height: 20.0", "deck_height: 30.0", "bridge.wind.deck_height: the deck samples the turbulence at deck_height = 30"},
  };
  for (const Bad& b : cases) {
    const fs::path file = variant(b.name, [&](std::string& t) { replaceOnce(t, b.from, b.to); });
    const fs::path out = scratch(b.name + "_out");
    const auto r = runHstsim("run '" + file.string() + "' -q -o '" + out.string() + "'");
    EXPECT_EQ(r.code, 1) << b.name << ": " << r.err;
    EXPECT_NE(r.err.find(b.message), std::string::npos) << b.name << ": " << r.err;
    // file:line:column of the offending key (or of the section that lacks it).
    EXPECT_NE(r.err.find(file.filename().string() + ":"), std::string::npos) << b.name << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << "bad input writes nothing";
  }
  // Without the case's wind section (the last one of the file): the deck has no air to sample.
  {
    const fs::path file = variant("no_wind", [](std::string& t) {
      const std::size_t p = t.find("\nwind:\n");
      ASSERT_NE(p, std::string::npos);
      t.resize(p + 1);
    });
    const auto r = runHstsim("run '" + file.string() + "' -q -o '" + scratch("no_wind_out").string() + "'");
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_NE(r.err.find("bridge.wind: the deck's wind loads sample the case's wind field: the case needs a wind section"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("no_wind.yaml:"), std::string::npos) << r.err;
  }
  // Wind on the deck with a track (cases/track_viaduct_sprung_masses.yaml + bridge.wind + wind):
  // not available yet, refused at bridge.wind.
  {
    std::string t = hstsim::test::slurp(std::string(HSTSIM_SOURCE_DIR) + "/cases/track_viaduct_sprung_masses.yaml");
    replaceOnce(t, "\nbridge:\n", "\nbridge:\n  wind:\n    deck_height: 20.0\n    width: 12.0\n    depth: 3.05\n    without_train: {drag: [1.5]}\n");
    t += "\nwind:\n  mean: {speed: 20.0}\n";
    const fs::path file = scratch("track_wind.yaml");
    std::ofstream(file) << t;
    const auto r = runHstsim("run '" + file.string() + "' -q -o '" + scratch("track_wind_out").string() + "'");
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_NE(r.err.find("track_wind.yaml:25:5: bridge.wind: wind on the deck is not available with a track yet"), std::string::npos) << r.err;
  }
  // The inline variant itself is good input.
  const fs::path good = variant("good", [](std::string&) {});
  const auto v = runHstsim("validate '" + good.string() + "'");
  EXPECT_EQ(v.code, 0) << v.err;
}
