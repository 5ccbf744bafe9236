// readConfig / writeConfig / documentSchema against the test schema in test_support.hpp.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hstsim/core/error.hpp"
#include "hstsim/io/config_tree.hpp"
#include "hstsim/io/config_visitors.hpp"
#include "test_support.hpp"

namespace {

using hstsim::InputError;
using hstsim::io::ConfigTree;
using hstsim::io::documentSchema;
using hstsim::io::readConfig;
using hstsim::io::writeConfig;
using testcase::Case;
using testcase::Damping;
using testcase::InDataDir;

Case readText(const std::string& text, const std::vector<std::string>& overrides = {}) {
  Case c;
  readConfig(ConfigTree::parse(text, "case.yaml", overrides), c);
  return c;
}

// The message of the InputError that loading and reading `file` throws.
std::string errorOf(const std::string& file, const std::vector<std::string>& overrides = {}) {
  try {
    Case c;
    readConfig(ConfigTree::load(file, overrides), c);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

Case richCase() {
  Case c;
  c.bridge.name = "123";  // must come back as a string, not be re-read as a number
  c.bridge.spans = {{30.0, 4}, {0.1, 8}, {1.0 / 3.0, 1}};
  c.bridge.damping = {Damping::kModal, {5.7, 22.9, 1e-300, 4.9e-324, 1.7976931348623157e308}, 0.05};
  c.bridge.piers = testcase::Piers{12.5, 2.5e9};
  c.bridge.ballast = false;
  c.simulation = {2.5, 2.0 / 3.0 * 1e-3, 0.01, -7, {0, 2}};
  return c;
}

TEST(WriteConfig, RoundTripIsExact) {
  const Case c = richCase();
  const std::string yaml = writeConfig(c);
  const Case back = readText(yaml);
  EXPECT_EQ(back, c) << yaml;
  EXPECT_EQ(writeConfig(back), yaml);
}

TEST(WriteConfig, WritesEveryKeyInVisitOrderWithDefaults) {
  Case c;
  c.bridge.spans = {{30.0, 4}};
  c.bridge.name = "";
  EXPECT_EQ(writeConfig(c),
            "bridge:\n"
            "  name: \"\"\n"
            "  spans:\n"
            "    - length: 30\n"
            "      elements: 4\n"
            "  damping:\n"
            "    type: rayleigh\n"
            "    frequencies: [2, 20]\n"
            "    ratio: 0.02\n"
            "  ballast: true\n"
            "simulation:\n"
            "  end_time: 1\n"
            "  macro_step: 0.001\n"
            "  output_interval: 0.01\n"
            "  seed: 42\n"
            "  probes: [0]\n");
}

TEST(ReadConfig, OptionalSectionAndDefaults) {
  const Case c = readText("bridge:\n  spans: [{length: 30}]\n  piers:\n");
  ASSERT_TRUE(c.bridge.piers.has_value());  // an empty value enables the section with its defaults
  EXPECT_EQ(*c.bridge.piers, testcase::Piers{});
  EXPECT_EQ(c.bridge.spans[0].elements, 4);
  EXPECT_EQ(c.simulation, testcase::Simulation{});
  EXPECT_FALSE(readText("bridge:\n  spans: [{length: 30}]\n").bridge.piers.has_value());
}

TEST(ReadConfig, AcceptedScalarSpellings) {
  const Case c = readText(
      "bridge:\n  spans: [{length: +1.5e1, elements: +3}]\n  ballast: False\n  name: yes\n"
      "simulation: {end_time: .5, seed: -9223372036854775808}\n");
  EXPECT_EQ(c.bridge.spans[0].length, 15.0);
  EXPECT_EQ(c.bridge.spans[0].elements, 3);
  EXPECT_FALSE(c.bridge.ballast);
  EXPECT_EQ(c.bridge.name, "yes");
  EXPECT_EQ(c.simulation.end_time, 0.5);
  EXPECT_EQ(c.simulation.seed, INT64_MIN);
}

TEST(ReadConfig, LeavesOutputUntouchedOnError) {
  Case c = richCase();
  EXPECT_THROW(readConfig(ConfigTree::parse("bridge: {spans: [{length: -1}]}\n", "x.yaml"), c), InputError);
  EXPECT_EQ(c, richCase());
}

TEST(ReadConfig, ReportsAllErrorsOfOneRead) {
  try {
    readText("bridge:\n  spans: [{length: -1}, {length: x}]\nsimulation: {end_time: 0}\n");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "case.yaml:2:20: bridge.spans[0].length: must be > 0, got -1\n"
                 "case.yaml:2:34: bridge.spans[1].length: expected a number, got 'x'\n"
                 "case.yaml:3:24: simulation.end_time: must be > 0, got 0");
  }
}

TEST_F(InDataDir, ReadsMergedCase) {
  Case c;
  readConfig(ConfigTree::load("case.yaml"), c);
  EXPECT_EQ(c.bridge.name, "local viaduct");
  ASSERT_EQ(c.bridge.spans.size(), 3u);
  EXPECT_EQ(c.bridge.spans[1], (testcase::Span{32.0, 8}));
  EXPECT_EQ(c.bridge.damping.frequencies, (std::vector<double>{5.7, 22.9}));
  EXPECT_EQ(c.bridge.damping.ratio, 0.05);
  EXPECT_EQ(c.simulation.end_time, 2.5);
  EXPECT_EQ(c.simulation.macro_step, 0.0005);
}

TEST_F(InDataDir, OverridesReachTheReader) {
  Case c;
  readConfig(ConfigTree::load("case.yaml", {"simulation.end_time=3", "bridge.damping.frequencies=[1.5, 9]",
                                            "bridge.spans[1].length=40", "bridge.piers.height=12",
                                            "bridge.damping.type=modal"}),
             c);
  EXPECT_EQ(c.simulation.end_time, 3.0);
  EXPECT_EQ(c.bridge.damping.frequencies, (std::vector<double>{1.5, 9.0}));
  EXPECT_EQ(c.bridge.spans[1], (testcase::Span{40.0, 8}));
  ASSERT_TRUE(c.bridge.piers.has_value());
  EXPECT_EQ(c.bridge.piers->height, 12.0);
  EXPECT_EQ(c.bridge.damping.type, Damping::kModal);
}

TEST_F(InDataDir, OverrideErrorsPointAtTheCommandLine) {
  EXPECT_EQ(errorOf("case.yaml", {"simulation.end_time=2", "simulation.seeed=3"}),
            "--set:2:12: simulation.seeed: unknown key 'seeed' (did you mean 'seed'?)");
  EXPECT_EQ(errorOf("case.yaml", {"simulation.end_time=abc"}),
            "--set:1:21: simulation.end_time: expected a number, got 'abc'");
  EXPECT_EQ(errorOf("case.yaml", {"bridge.damping.frequencies=[5, -1]"}),
            "--set:1:32: bridge.damping.frequencies[1]: must be > 0, got -1");
}

struct ErrorCase {
  const char* file;
  const char* message;
};

class ReadErrors : public InDataDir, public ::testing::WithParamInterface<ErrorCase> {};

TEST_P(ReadErrors, ExactMessage) {
  EXPECT_EQ(errorOf(GetParam().file), GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(
    Files, ReadErrors,
    ::testing::Values(
        ErrorCase{"errors/unknown_key_typo.yaml",
                  "errors/unknown_key_typo.yaml:5:7: bridge.spans[0].lenght: unknown key 'lenght' (did you mean "
                  "'length'?)\n"
                  "errors/unknown_key_typo.yaml:5:7: bridge.spans[0].length: missing required key (Span length, m)"},
        ErrorCase{"errors/unknown_key_far.yaml",
                  "errors/unknown_key_far.yaml:3:1: solver: unknown key 'solver' (allowed keys: bridge, simulation)"},
        ErrorCase{"errors/missing_key.yaml",
                  "errors/missing_key.yaml:5:3: simulation.end_time: missing required key (End time, s)"},
        ErrorCase{"errors/missing_section.yaml",
                  "errors/missing_section.yaml:1:1: bridge: missing required key (The bridge)"},
        ErrorCase{"errors/not_a_number.yaml",
                  "errors/not_a_number.yaml:3:15: bridge.spans[0].length: expected a number, got 'abc'"},
        ErrorCase{"errors/not_an_integer.yaml",
                  "errors/not_an_integer.yaml:3:30: bridge.spans[0].elements: expected an integer, got '3.5'"},
        ErrorCase{"errors/not_a_bool.yaml",
                  "errors/not_a_bool.yaml:3:12: bridge.ballast: expected true or false, got 'yes'"},
        ErrorCase{"errors/not_a_string.yaml", "errors/not_a_string.yaml:3:9: bridge.name: expected a string, got a list"},
        ErrorCase{"errors/not_a_mapping.yaml", "errors/not_a_mapping.yaml:3:12: bridge.damping: expected a mapping"},
        ErrorCase{"errors/not_a_list.yaml", "errors/not_a_list.yaml:3:5: bridge.spans: expected a list"},
        ErrorCase{"errors/out_of_range.yaml",
                  "errors/out_of_range.yaml:4:15: bridge.spans[1].length: must be > 0, got -32"},
        ErrorCase{"errors/out_of_fraction.yaml",
                  "errors/out_of_fraction.yaml:4:12: bridge.damping.ratio: must be in [0, 1], got 1.5"},
        ErrorCase{"errors/infinite.yaml",
                  "errors/infinite.yaml:4:13: simulation.end_time: expected a finite number, got '.inf'"},
        ErrorCase{"errors/nan.yaml", "errors/nan.yaml:4:13: simulation.end_time: expected a finite number, got '.nan'"},
        ErrorCase{"errors/integer_overflow.yaml",
                  "errors/integer_overflow.yaml:5:9: simulation.seed: integer out of range [-9223372036854775808, "
                  "9223372036854775807], got '99999999999999999999'"},
        ErrorCase{"errors/list_element_range.yaml",
                  "errors/list_element_range.yaml:5:15: simulation.probes[1]: must be >= 0, got -2"},
        ErrorCase{"errors/bad_choice.yaml",
                  "errors/bad_choice.yaml:4:11: bridge.damping.type: expected one of rayleigh, modal; got 'raleigh'"},
        ErrorCase{"errors/list_too_short.yaml",
                  "errors/list_too_short.yaml:2:10: bridge.spans: expected at least 1 entry, got 0"},
        ErrorCase{"errors/check_at_key.yaml",
                  "errors/check_at_key.yaml:4:18: bridge.damping.frequencies: Rayleigh damping needs exactly 2 "
                  "frequencies"},
        ErrorCase{"errors/check_key_absent.yaml",
                  "errors/check_key_absent.yaml:4:3: simulation.output_interval: must be >= macro_step"},
        ErrorCase{"errors/include_error_in_part.yaml",
                  "errors/parts/bad_spans.yaml:2:13: bridge.spans[0].length: must be > 0, got -32"}));

TEST(DocumentSchema, OneRowPerKey) {
  const std::string md = documentSchema(Case{}, "");
  EXPECT_EQ(md.substr(0, md.find('\n')), "| Key | Type | Unit | Default | Allowed | Required | Description |");
  for (const char* row : {
           "| `bridge` | section |  |  |  | yes | The bridge |",
           "| `bridge.spans[]` | list of sections |  | `[]` | at least 1 entry | yes | Spans from the abutment on |",
           "| `bridge.spans[].length` | number | m |  | > 0 | yes | Span length |",
           "| `bridge.spans[].elements` | integer | - | `4` | >= 1 | no | Frame elements per span |",
           "| `bridge.damping.type` | choice | - | `rayleigh` | rayleigh, modal | no | Damping model |",
           "| `bridge.damping.ratio` | number | - | `0.02` | [0, 1] | no | Damping ratio |",
           "| `bridge.damping.frequencies` | list of numbers | Hz | `[2, 20]` | > 0 | no | Rayleigh frequencies |",
           "| `bridge.piers` | optional section |  | `absent` |  | no | Piers; absent = rigid ground |",
           "| `bridge.piers.stiffness` | number | N/m | `1.0e+09` | > 0 | no | Bearing stiffness |",
           "| `bridge.name` | string |  | `viaduct` |  | no | Name in the results file |",
           "| `simulation.seed` | integer | - | `42` |  | no | Random seed |",
       }) {
    EXPECT_NE(md.find(std::string(row) + "\n"), std::string::npos) << row << "\n---\n" << md;
  }
  EXPECT_NE(documentSchema(Case{}, "case").find("| `case.bridge.ballast` | boolean |"), std::string::npos);
}

}  // namespace
