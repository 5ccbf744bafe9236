// ConfigTree: marks, includes, --set overrides, YAML errors, and no crash on odd input.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "hstsim/core/error.hpp"
#include "hstsim/io/config_tree.hpp"
#include "hstsim/io/config_visitors.hpp"
#include "test_support.hpp"

namespace {

using hstsim::InputError;
using hstsim::io::ConfigNode;
using hstsim::io::ConfigTree;
using testcase::InDataDir;

// The node at a path of keys (numbers index sequences).
const ConfigNode& at(const ConfigNode& root, std::initializer_list<std::string> path) {
  const ConfigNode* n = &root;
  for (const std::string& p : path) {
    n = n->isSequence() ? &n->children.at(std::stoul(p)) : n->find(p);
    if (!n) throw std::out_of_range(p);
  }
  return *n;
}

std::string loadError(const std::string& file, const std::vector<std::string>& overrides = {}) {
  try {
    ConfigTree::load(file, overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string parseError(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    ConfigTree::parse(text, "case.yaml", overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ConfigTree, ParseKeepsMarksAndText) {
  const ConfigTree t = ConfigTree::parse("a:\n  b: [1, \"2\"]\n  c:\n", "in.yaml");
  const ConfigNode& b = at(t.root(), {"a", "b"});
  EXPECT_EQ(b.mark.str(), "in.yaml:2:6");
  EXPECT_EQ(b.key_mark.str(), "in.yaml:2:3");
  ASSERT_TRUE(b.isSequence());
  EXPECT_EQ(b.children[1].text, "2");
  EXPECT_TRUE(b.children[1].quoted);
  EXPECT_TRUE(at(t.root(), {"a", "c"}).isNull());
  EXPECT_EQ(at(t.root(), {"a", "c"}).mark.str(), "in.yaml:3:3");  // an empty value is marked at its key
}

TEST(ConfigTree, EmptyDocumentIsAnEmptyMapping) {
  const ConfigTree t = ConfigTree::parse("# nothing\n", "empty.yaml");
  EXPECT_TRUE(t.root().isMap());
  EXPECT_TRUE(t.root().children.empty());
  EXPECT_EQ(t.root().mark.str(), "empty.yaml:1:1");
}

TEST_F(InDataDir, IncludesMergeDeeplyAndOwnKeysWin) {
  const ConfigTree t = ConfigTree::load("case.yaml");
  const ConfigNode& root = t.root();
  EXPECT_EQ(root.find("include"), nullptr);
  EXPECT_EQ(at(root, {"bridge"}).find("include"), nullptr);
  EXPECT_EQ(at(root, {"bridge", "name"}).text, "local viaduct");
  EXPECT_EQ(at(root, {"bridge", "name"}).mark.str(), "case.yaml:5:9");
  EXPECT_EQ(at(root, {"bridge", "damping", "ratio"}).text, "0.05");
  EXPECT_EQ(at(root, {"bridge", "damping", "type"}).mark.str(), "common/bridge.yaml:4:9");
  EXPECT_EQ(at(root, {"bridge", "spans", "1", "elements"}).mark.str(), "common/spans.yaml:4:15");
  EXPECT_EQ(at(root, {"simulation", "end_time"}).text, "2.5");
  EXPECT_EQ(at(root, {"simulation", "macro_step"}).mark.str(), "common/simulation.yaml:3:15");
}

TEST_F(InDataDir, AbsolutePathsStayAbsolute) {
  const std::string dir = IO_CONFIG_DATA;
  const ConfigTree t = ConfigTree::load(dir + "/case.yaml");
  EXPECT_EQ(at(t.root(), {"bridge", "spans", "0", "length"}).mark.str(), dir + "/common/spans.yaml:2:13");
}

TEST_F(InDataDir, MergedTreeRoundTripsThroughToYaml) {
  const ConfigTree t = ConfigTree::load("case.yaml", {"bridge.name=\"007\""});
  const ConfigTree again = ConfigTree::parse(t.toYaml(), "effective.yaml");
  EXPECT_EQ(again.toYaml(), t.toYaml());
  testcase::Case a, b;
  hstsim::io::readConfig(t, a);
  hstsim::io::readConfig(again, b);
  EXPECT_EQ(a, b);
  EXPECT_EQ(b.bridge.name, "007");
}

TEST_F(InDataDir, IncludeErrors) {
  EXPECT_EQ(loadError("errors/cycle_a.yaml"),
            "errors/cycle_b.yaml:1:11: include: include cycle: errors/cycle_a.yaml -> errors/cycle_b.yaml -> "
            "errors/cycle_a.yaml");
  EXPECT_EQ(loadError("errors/include_missing.yaml"),
            "errors/include_missing.yaml:2:12: bridge.include: errors/nowhere.yaml: cannot read: No such file or "
            "directory");
  EXPECT_EQ(loadError("errors/include_not_a_name.yaml"),
            "errors/include_not_a_name.yaml:1:10: include: expected a file name or a list of file names");
}

TEST_F(InDataDir, FileAndSyntaxErrors) {
  EXPECT_EQ(loadError("errors/absent.yaml"), "errors/absent.yaml: cannot read: No such file or directory");
  EXPECT_EQ(loadError("errors"), "errors: cannot read: Is a directory");
  EXPECT_EQ(loadError("errors/syntax_flow.yaml"), "errors/syntax_flow.yaml:3:1: end of sequence flow not found");
  EXPECT_EQ(loadError("errors/syntax_indent.yaml"), "errors/syntax_indent.yaml:4:4: end of map not found");
  EXPECT_EQ(loadError("errors/duplicate_key.yaml"),
            "errors/duplicate_key.yaml:4:3: bridge.spans: duplicate key (first at line 2)");
  EXPECT_EQ(loadError("errors/top_level_list.yaml"),
            "errors/top_level_list.yaml:1:1: expected a mapping at the top of the file");
  EXPECT_EQ(loadError("errors/two_documents.yaml"), "errors/two_documents.yaml:3:1: more than one YAML document");
  EXPECT_EQ(loadError("errors/recursive_alias.yaml"),
            "errors/recursive_alias.yaml:1:11: a[1]: alias refers to a node that contains it");
  EXPECT_EQ(parseError(",a: 1\n"), "case.yaml:1:1: unexpected ','");  // yaml-cpp 0.7 would loop forever
  EXPECT_EQ(parseError("- a\n,\n"), "case.yaml:2:1: unexpected ','");
  std::string deep, deep_path = "a";
  for (int i = 0; i < 70; ++i) deep = "[" + deep + "]";
  for (int i = 0; i < 63; ++i) deep_path += "[0]";  // the mapping is level 1
  EXPECT_EQ(parseError("a: " + deep), "case.yaml:1:67: " + deep_path + ": nested deeper than 64 levels");
  EXPECT_EQ(parseError(std::string(100, '[')), "case.yaml:1:1: end of sequence flow not found");
}

TEST(Overrides, SetScalarsListsAndIndexedEntries) {
  const std::string text = "bridge:\n  spans: [{length: 30}, {length: 32}]\n  damping: {frequencies: [1, 2]}\n";
  const ConfigTree t = ConfigTree::parse(
      text, "case.yaml",
      {"simulation.scheduler=jacobi", "bridge.damping.frequencies=[5.7, 22.9]", "bridge.spans[1].length=40"});
  const ConfigNode& scheduler = at(t.root(), {"simulation", "scheduler"});
  EXPECT_EQ(scheduler.text, "jacobi");
  EXPECT_EQ(scheduler.mark.str(), "--set:1:22");
  EXPECT_EQ(scheduler.key_mark.str(), "--set:1:12");
  EXPECT_EQ(at(t.root(), {"simulation"}).mark.str(), "--set:1:1");  // created on the way
  const ConfigNode& f = at(t.root(), {"bridge", "damping", "frequencies"});
  ASSERT_EQ(f.children.size(), 2u);
  EXPECT_EQ(f.children[1].text, "22.9");
  EXPECT_EQ(f.children[1].mark.str(), "--set:2:34");
  EXPECT_EQ(f.key_mark.str(), "case.yaml:3:13");  // the key is still the file's
  EXPECT_EQ(at(t.root(), {"bridge", "spans", "1", "length"}).text, "40");
  EXPECT_EQ(at(t.root(), {"bridge", "spans", "0", "length"}).text, "30");
}

TEST(Overrides, LaterOverridesWinAndMayReplaceWholeMappings) {
  const ConfigTree t = ConfigTree::parse("a: {b: 1, c: 2}\n", "case.yaml", {"a.b=3", "a.b=4", "d={e: [1]}"});
  EXPECT_EQ(at(t.root(), {"a", "b"}).text, "4");
  EXPECT_EQ(at(t.root(), {"d", "e", "0"}).text, "1");
  const ConfigTree r = ConfigTree::parse("a: {b: 1, c: 2}\n", "case.yaml", {"a={b: 5}"});
  EXPECT_EQ(at(r.root(), {"a"}).find("c"), nullptr);
}

TEST(Overrides, Errors) {
  const std::string text = "bridge:\n  spans: [{length: 30}, {length: 32}]\n  length: 3\n";
  EXPECT_EQ(parseError(text, {"bridge.spans[20].length=3"}), "--set:1:8: bridge.spans[20]: index out of range (2 spans)");
  EXPECT_EQ(parseError(text, {"bridge.spans[2]=3"}), "--set:1:8: bridge.spans[2]: index out of range (2 spans)");
  EXPECT_EQ(parseError(text, {"bridge.piers[0].x=3"}), "--set:1:8: bridge.piers[0]: index out of range (0 piers)");
  EXPECT_EQ(parseError(text, {"bridge.length.x=3"}),
            "--set:1:15: bridge.length: not a mapping, cannot set 'x' in it");
  EXPECT_EQ(parseError(text, {"bridge.length[0]=3"}), "--set:1:8: bridge.length: not a list, cannot index it");
  EXPECT_EQ(parseError(text, {"a=1", "bridge.spans"}),
            "--set:2:1: malformed override 'bridge.spans' (expected key.path=value, e.g. bridge.spans[0].length=30)");
  EXPECT_EQ(parseError(text, {"=3"}),
            "--set:1:1: malformed override '=3' (expected key.path=value, e.g. bridge.spans[0].length=30)");
  EXPECT_EQ(parseError(text, {"bridge..x=3"}),
            "--set:1:8: malformed override 'bridge..x=3' (expected key.path=value, e.g. bridge.spans[0].length=30)");
  EXPECT_EQ(parseError(text, {"bridge.spans[x]=3"}),
            "--set:1:13: malformed override 'bridge.spans[x]=3' (expected key.path=value, e.g. "
            "bridge.spans[0].length=30)");
  EXPECT_EQ(parseError(text, {"bridge.spans[1=3"}),
            "--set:1:13: malformed override 'bridge.spans[1=3' (expected key.path=value, e.g. "
            "bridge.spans[0].length=30)");
  EXPECT_EQ(parseError(text, {"bridge.length=[1, 2"}), "--set:1:15: bridge.length: end of sequence flow not found");
  EXPECT_EQ(parseError(text, {"include=x.yaml"}), "--set:1:1: include: not allowed in --set");
  EXPECT_EQ(parseError(text, {"bridge={include: x.yaml}"}), "--set:1:9: bridge.include: not allowed in --set");
}

// Whatever the bytes, the result is a tree or an InputError, never a crash or another
// exception type (yaml-cpp's own exceptions must not escape).
TEST(ConfigTree, GarbageInputGivesInputErrorsOnly) {
  const std::string valid =
      "bridge:\n  spans: [{length: 30}, {length: 32, elements: 8}]\n  damping: {type: modal, ratio: 0.1}\n"
      "  piers:\n    height: 3\nsimulation: {end_time: 1, probes: [0, 1]}\n";
  std::vector<std::string> inputs = {"\t- a", "a: !!binary x", "? [a]\n: 1", "~: 1", "{a: 1, a: 2}", "&a [*a]",
                                     "a: *unknown", "\xff\xfe", std::string(3000, '['), "a: \"\\u12\"",
                                     "a: [1, {b: 2], 3}", "- - - - -", "a: |\n  x\n b"};
  std::mt19937 rng(12345);
  const std::string alphabet = "[]{}:,-#&*!|>'\"%@` \n\t.0aZ";
  for (int i = 0; i < 3000; ++i) {
    std::string s = valid;
    for (int k = 0; k < 3; ++k) s[rng() % s.size()] = alphabet[rng() % alphabet.size()];
    inputs.push_back(s);
  }
  int parsed = 0;
  for (const std::string& s : inputs) {
    try {
      const ConfigTree t = ConfigTree::parse(s, "fuzz.yaml", {"simulation.seed=1"});
      testcase::Case c;
      hstsim::io::readConfig(t, c);
      ++parsed;
    } catch (const InputError&) {
    }
  }
  EXPECT_GT(parsed, 0);
}

}  // namespace
