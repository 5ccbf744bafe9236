// The masts section through the command line: the shipped catenary-on-viaduct cases validate,
// and bad input (a mast off the deck that must stand on it, a catenary whose supports miss the
// bridge, a non-positive mast height or EI, masts without a catenary) is reported with
// file:line:column and the key path, exit 1.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/cli_run.hpp"

namespace {

using Result = hstsim::test::CliResult;

Result runHstsim(const std::string& args) { return hstsim::test::runCli("hstsim_masts", HSTSIM_EXE, args, "", HSTSIM_SOURCE_DIR); }

void expectBadInput(const std::string& set, const std::string& fragment, const std::string& location) {
  const Result r = runHstsim("validate cases/catenary_on_viaduct/300kmh.yaml " + set);
  EXPECT_EQ(r.code, 1) << set << "\n" << r.out << r.err;
  EXPECT_NE(r.err.find(fragment), std::string::npos) << set << "\n" << r.err;
  EXPECT_NE(r.err.find(location), std::string::npos) << set << "\n" << r.err;
}

}  // namespace

TEST(MastsCli, ShippedCasesValidate) {
  for (const char* c : {"cases/catenary_on_viaduct/300kmh.yaml", "cases/catenary_on_viaduct/el_centro.yaml",
                        "cases/catenary_on_viaduct/track_el_centro.yaml"}) {
    const Result v = runHstsim(std::string("validate ") + c);
    EXPECT_EQ(v.code, 0) << c << "\n" << v.err;
    EXPECT_NE(v.out.find("masts"), std::string::npos) << v.out;
  }
}

TEST(MastsCli, BadInputHasFileLineColumnAndExitOne) {
  // Cross-field rules are reported at the masts section (its first key, line 65, column 3).
  const std::string masts_key = "300kmh.yaml:65:3: masts:";
  expectBadInput("--set masts.foundation=deck", "support 0 at x = -60 m is outside the deck [0, 320] m", masts_key);
  expectBadInput("--set catenary.start=1000", "do not match the bridge", masts_key);
  // Values from the command line are located in the --set argument.
  expectBadInput("--set masts.height=0", "masts.height: must be > 0", "--set:1:14");
  expectBadInput("--set masts.bending_stiffness_lateral=-1", "masts.bending_stiffness_lateral: must be > 0", "--set:1:");
  expectBadInput("--set masts.mass_per_length=0", "masts.mass_per_length: must be > 0", "--set:1:");
  // A value in a case file: the case with `height: 0` under masts (line 66, the value at column 11).
  std::ifstream in(std::string(HSTSIM_SOURCE_DIR) + "/cases/catenary_on_viaduct/300kmh.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string key = "  foundation: deck_and_ground";
  const std::size_t at = yaml.find(key);
  ASSERT_NE(at, std::string::npos);
  yaml.replace(at, key.size(), key + "\n  height: 0");
  const std::filesystem::path dir = std::filesystem::path(HSTSIM_SOURCE_DIR) / "cases/catenary_on_viaduct";
  const std::filesystem::path file = dir / "bad_height_test.yaml";  // next to the case: its includes resolve
  {
    std::ofstream out(file);
    out << yaml;
  }
  const Result r = runHstsim("validate '" + file.string() + "'");
  std::filesystem::remove(file);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("bad_height_test.yaml:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("masts.height: must be > 0"), std::string::npos) << r.err;
  // Masts without a catenary.
  const Result q = runHstsim("validate cases/quickstart.yaml --set masts.height=8 --set masts.bending_stiffness_lateral=3e7 "
                             "--set masts.bending_stiffness_longitudinal=1e7 --set masts.mass_per_length=93");
  EXPECT_EQ(q.code, 1) << q.err;
  EXPECT_NE(q.err.find("needs catenary"), std::string::npos) << q.err;
}

// On a track's viaduct the same deck rules hold (the deck: the configured viaduct under the track).
TEST(MastsCli, TrackOnViaductDeckRules) {
  const Result r = runHstsim("validate cases/catenary_on_viaduct/track_el_centro.yaml --set masts.foundation=deck");
  EXPECT_EQ(r.code, 1) << r.err;
  // Reported at the masts section's first key (line 99, column 3).
  EXPECT_NE(r.err.find("track_el_centro.yaml:99:3: masts:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("support 0 at x = -60 m is outside the deck [0, 128] m"), std::string::npos) << r.err;
}
