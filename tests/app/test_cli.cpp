// End-to-end tests of the hstsim command line: bad input, restart equality (clean stop,
// SIGTERM and kill -9), thread-count independence, solver failure, report.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "hstsim/io/checkpoint_store.hpp"
#include "hstsim/io/results_file.hpp"
#include "support/cli_run.hpp"

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

using Result = hstsim::test::CliResult;
using hstsim::test::expectIdenticalResults;
using hstsim::test::slurp;

fs::path scratch(const std::string& name) { return hstsim::test::scratchPath("hstsim_cli", name); }

// Runs hstsim with `args` (shell words) in `cwd`; env assignments may precede.
Result runHstsim(const std::string& args, const std::string& env = "", const fs::path& cwd = HSTSIM_APP_TEST_DIR) {
  return hstsim::test::runCli("hstsim_cli", HSTSIM_EXE, args, env, cwd);
}

const std::string kShort = "cases/short.yaml";

}  // namespace

TEST(Cli, BrokenCaseFilesGiveTheirMessageAndExitCode1) {
  int checked = 0;
  for (const auto& e : fs::directory_iterator(fs::path(HSTSIM_APP_TEST_DIR) / "broken_cases")) {
    const std::string text = slurp(e.path());
    const std::string tag = "# expect: ";
    ASSERT_EQ(text.rfind(tag, 0), 0u) << e.path() << " must start with '" << tag << "'";
    const std::string expected = text.substr(tag.size(), text.find('\n') - tag.size());
    const Result r = runHstsim("validate broken_cases/" + e.path().filename().string());
    EXPECT_EQ(r.code, 1) << e.path() << "\n" << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << "expected: " << expected << "\ngot: " << r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

TEST(Cli, BadInputWritesNothing) {
  const fs::path dir = scratch("bad_input_run");
  const Result r = runHstsim("run broken_cases/negative_span.yaml -q -o '" + dir.string() + "'");
  EXPECT_EQ(r.code, 1);
  EXPECT_FALSE(fs::exists(dir)) << "a rejected case must leave no output behind";
  const Result s = runHstsim("run " + kShort + " -q -o '" + dir.string() + "' --set bridge.spans[7]=32");
  EXPECT_EQ(s.code, 1);
  EXPECT_NE(s.err.find("--set:1:"), std::string::npos) << s.err;
  EXPECT_FALSE(fs::exists(dir));
  const Result u = runHstsim("run no_such_case.yaml -q -o '" + dir.string() + "'");
  EXPECT_EQ(u.code, 1);
  EXPECT_NE(u.err.find("no_such_case.yaml"), std::string::npos) << u.err;
}

TEST(Cli, ValidatePrintsTheEffectiveCaseWithOverrides) {
  const Result r = runHstsim("validate " + kShort + " --set simulation.order=jacobi --set bridge.spans=[30,30]");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("order: jacobi"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("spans: [30, 30]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("elements_per_span: 8"), std::string::npos) << "defaults are part of the effective case";
}

TEST(Cli, ExistingResultsAreNotOverwritten) {
  const fs::path dir = scratch("no_overwrite");
  ASSERT_EQ(runHstsim("run " + kShort + " -q -o '" + dir.string() + "' --set simulation.duration=0.1").code, 0);
  const Result again = runHstsim("run " + kShort + " -q -o '" + dir.string() + "'");
  EXPECT_EQ(again.code, 1);
  EXPECT_NE(again.err.find("--overwrite"), std::string::npos) << again.err;
}

TEST(Cli, RestartAfterSigtermAndKill9IsBitwiseIdentical) {
  const fs::path ref = scratch("restart_ref"), term = scratch("restart_term"), killed = scratch("restart_kill");
  ASSERT_EQ(runHstsim("run " + kShort + " -q -o '" + ref.string() + "'").code, 0);

  // SIGTERM at step 250: the run goes on to the next segment boundary (step 300), writes a
  // checkpoint there and exits 130.
  const Result t = runHstsim("run " + kShort + " -q -o '" + term.string() + "'", "HSTSIM_TEST_SIGNAL_AT_STEP=250");
  EXPECT_EQ(t.code, 130) << t.err;
  EXPECT_NE(t.err.find("hstsim restart"), std::string::npos) << t.err;
  const auto cps = hstsim::io::CheckpointStore(term / "checkpoints", 100).list();
  ASSERT_FALSE(cps.empty());
  EXPECT_EQ(hstsim::io::CheckpointStore::step(cps.back()), 300);
  const Result tr = runHstsim("restart '" + term.string() + "' -q");
  ASSERT_EQ(tr.code, 0) << tr.err;
  expectIdenticalResults(ref / "results.h5", term / "results.h5");

  // kill -9 at step 517: between the checkpoint at step 400 and the next, with rows written
  // after the checkpoint that the restart must discard.
  const Result k = runHstsim("run " + kShort + " -q -o '" + killed.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=517");
  EXPECT_EQ(k.code, 128 + 9) << k.err;
  const Result kr = runHstsim("restart '" + killed.string() + "' -q");
  ASSERT_EQ(kr.code, 0) << kr.err;
  expectIdenticalResults(ref / "results.h5", killed / "results.h5");

  // kill -9 at step 50, before the first checkpoint (step 200): the restart starts the run again
  // from t0 with the folder's effective case (what a sweep's unfinished variant needs).
  const fs::path early = scratch("restart_kill_early");
  const Result e = runHstsim("run " + kShort + " -q -o '" + early.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=50");
  EXPECT_EQ(e.code, 128 + 9) << e.err;
  EXPECT_TRUE(hstsim::io::CheckpointStore(early / "checkpoints", 100).list().empty());
  const Result er = runHstsim("restart '" + early.string() + "' -q");
  ASSERT_EQ(er.code, 0) << er.err;
  EXPECT_NE(er.err.find("starting the run again from t0"), std::string::npos) << er.err;
  expectIdenticalResults(ref / "results.h5", early / "results.h5");
  // A folder that is not a run folder: exit 1 with what is missing.
  const fs::path empty = scratch("restart_not_a_run");
  fs::create_directories(empty);
  const Result n = runHstsim("restart '" + empty.string() + "' -q");
  EXPECT_EQ(n.code, 1);
  EXPECT_NE(n.err.find("not a run folder"), std::string::npos) << n.err;
}

// ParaView snapshots (output.fields) of the deck: every 50 ms from 0.1 to 0.5 s. The midspan
// points of the snapshot carry the girder's midspan displacement series (the same state through
// another path: the girder's interpolation at a node, exact there — 1e-12 m allows the Hermite
// sums' round-off); the XDMF file lists one grid per snapshot; a run killed between
// checkpoints and restarted gives the same snapshots bitwise (they are result series).
TEST(Cli, FieldSnapshotsFollowTheSeriesAndRestartBitwise) {
  const std::string fields = " --set output.fields.start=0.1 --set output.fields.end=0.5 --set output.fields.interval=0.05";
  const fs::path ref = scratch("fields_ref"), killed = scratch("fields_kill");
  ASSERT_EQ(runHstsim("run " + kShort + fields + " -q -o '" + ref.string() + "'").code, 0);
  EXPECT_EQ(runHstsim("run " + kShort + fields + " -q -o '" + killed.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=333").code, 137);
  const Result kr = runHstsim("restart '" + killed.string() + "' -q");
  ASSERT_EQ(kr.code, 0) << kr.err;
  expectIdenticalResults(ref / "results.h5", killed / "results.h5");

  const hstsim::io::ResultsReader r(ref / "results.h5");
  const Eigen::MatrixXd snap = r.read("fields/deck/displacement_0");
  const Eigen::MatrixXd points = r.read("fields/deck/points");
  const Eigen::MatrixXd mid = r.read("bridge/midspan_displacement");
  const Eigen::MatrixXd time = r.read("time");
  ASSERT_EQ(snap.rows(), 9);                  // 0.1, 0.15, …, 0.5 s
  ASSERT_EQ(points.rows(), 3 * 9);            // three spans of 8 elements: 9 points each
  ASSERT_EQ(snap.cols(), 1 + 3 * points.rows());
  for (Eigen::Index k = 0; k < snap.rows(); ++k) {
    EXPECT_NEAR(snap(k, 0), 0.1 + 0.05 * static_cast<double>(k), 1e-12);
    const auto row = static_cast<Eigen::Index>(std::llround(snap(k, 0) / 2e-3));  // output every 2 ms
    ASSERT_NEAR(time(row, 0), snap(k, 0), 1e-12);
    for (Eigen::Index s = 0; s < 3; ++s) {
      const Eigen::Index p = 9 * s + 4;  // the midspan node of span s
      EXPECT_NEAR(points(p, 0), 32.0 * static_cast<double>(s) + 16.0, 1e-9);
      EXPECT_NEAR(snap(k, 1 + 3 * p + 2), mid(row, s), 1e-12) << "t " << snap(k, 0) << " span " << s;
    }
  }
  // Loaded spans deflect: a snapshot that recorded nothing would pass the comparison above.
  EXPECT_LT(snap.col(1 + 3 * 4 + 2).minCoeff(), -1e-4);
  const std::string xdmf = slurp(ref / "fields_deck.xdmf");
  std::size_t grids = 0;
  for (std::size_t at = xdmf.find("<Time Value"); at != std::string::npos; at = xdmf.find("<Time Value", at + 1)) ++grids;
  EXPECT_EQ(grids, 9u);
  EXPECT_TRUE(fs::exists(ref / "fields.h5"));
  EXPECT_NE(xdmf.find("fields.h5:/deck/step_8/points"), std::string::npos);
}

TEST(Cli, FixedStepSdirkRestartIsBitwiseIdentical) {
  const std::string sdirk = " --set bridge.integrator.method=sdirk";
  const fs::path ref = scratch("sdirk_ref"), killed = scratch("sdirk_kill");
  ASSERT_EQ(runHstsim("run " + kShort + sdirk + " -q -o '" + ref.string() + "'").code, 0);
  EXPECT_EQ(runHstsim("run " + kShort + sdirk + " -q -o '" + killed.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=333").code, 137);
  const Result kr = runHstsim("restart '" + killed.string() + "' -q");
  ASSERT_EQ(kr.code, 0) << kr.err;
  expectIdenticalResults(ref / "results.h5", killed / "results.h5");
}

TEST(Cli, ResultsDoNotDependOnTheThreadCount) {
  const fs::path one = scratch("threads_1"), two = scratch("threads_2");
  ASSERT_EQ(runHstsim("run " + kShort + " -q --threads 1 --set simulation.order=jacobi -o '" + one.string() + "'").code, 0);
  ASSERT_EQ(runHstsim("run " + kShort + " -q --threads 2 --set simulation.order=jacobi -o '" + two.string() + "'").code, 0);
  expectIdenticalResults(one / "results.h5", two / "results.h5");
}

TEST(Cli, SolverFailureExitsWith2AndKeepsTheLastCheckpoint) {
  // An absurd axle load overflows the deck response once the first axle is on the bridge
  // (at ~0.3 s, after the checkpoint at 0.2 s): IDA fails and the run must say where and when.
  const fs::path dir = scratch("solver_failure");
  const Result r = runHstsim("run " + kShort + " -q -o '" + dir.string() +
                          "' --set train.start=-30 --set train.formation.axle_load=1e308");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("subsystem 'bridge'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("flag -"), std::string::npos) << r.err;
  const auto latest = hstsim::io::CheckpointStore(dir / "checkpoints", 100).latest();
  ASSERT_TRUE(latest.has_value());
  EXPECT_NO_THROW(hstsim::io::CheckpointStore::read(*latest));
  const hstsim::io::ResultsReader results(dir / "results.h5");  // rows up to the failure survive
  EXPECT_GT(results.read("time").rows(), 100);
}

TEST(Cli, ReportGivesKeyResultsAsJson) {
  const fs::path dir = scratch("report");
  ASSERT_EQ(runHstsim("run " + kShort + " -q -o '" + dir.string() + "'").code, 0);
  const Result r = runHstsim("report '" + (dir / "results.h5").string() + "' --json");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* key : {"\"bridge\"", "\"spans\"", "\"max_deflection_m\"", "\"max_acceleration_30hz_m_s2\"",
                          "\"real_time_factor\"", "\"completed\": true"})
    EXPECT_NE(r.out.find(key), std::string::npos) << key << "\n" << r.out;
  const Result text = runHstsim("report '" + dir.string() + "'");
  EXPECT_EQ(text.code, 0);
  EXPECT_NE(text.out.find("bridge midspans"), std::string::npos);
  EXPECT_EQ(runHstsim("report '" + (dir / "nothing.h5").string() + "'").code, 1);
}

TEST(Cli, ReportOfARunTooShortForTheStabilityRmsGivesTheOtherIndices) {
  // EN 14363's stability rms searches f0 in 1 … 12 Hz by a PSD: 0.05 s has no line there. The
  // report still gives the car's indices and says why the stability rms is missing (it used to
  // stop with an internal error, exit 2).
  const fs::path dir = scratch("report_short_record");
  ASSERT_EQ(runHstsim("run cases/vehicle_short.yaml -q -o '" + dir.string() +
                      "' --set simulation.duration=0.05 --set running_evaluation.skip=0")
                .code,
            0);
  const Result r = runHstsim("report '" + dir.string() + "' --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["cars"].size(), 1u);
  const auto& car = j["cars"][0];
  EXPECT_FALSE(car.contains("error")) << car.dump();
  ASSERT_TRUE(car.contains("stability_error")) << car.dump();
  EXPECT_NE(car["stability_error"].get<std::string>().find("record too short"), std::string::npos);
  EXPECT_GT(car["derailment_coefficient_max"].get<double>(), 0.0);  // the indices are there
  const Result text = runHstsim("report '" + dir.string() + "'");
  EXPECT_EQ(text.code, 0) << text.err;
  EXPECT_NE(text.out.find("stability rms not evaluated"), std::string::npos) << text.out;
}

TEST(Cli, PlotWritesTheRunsFiguresThroughThePythonPackage) {
  // `hstsim plot` hands the run to python/hstsim (Debian's python3 with matplotlib, installed by
  // scripts/install-deps.sh): the bridge figure of a bridge run, nothing for what it lacks.
  const fs::path dir = scratch("plot");
  ASSERT_EQ(runHstsim("run " + kShort + " -q -o '" + dir.string() + "'").code, 0);
  const Result r = runHstsim("plot '" + dir.string() + "' -o '" + (dir / "figs").string() + "'");
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  ASSERT_TRUE(fs::exists(dir / "figs" / "bridge.png")) << r.out;
  EXPECT_GT(fs::file_size(dir / "figs" / "bridge.png"), 1000u);
  EXPECT_FALSE(fs::exists(dir / "figs" / "contact_force.png"));  // no pantograph in this run
  // A figure the run has no series for: exit 1 with a message.
  const Result bad = runHstsim("plot '" + dir.string() + "' --what contact_force");
  EXPECT_EQ(bad.code, 1) << bad.err;
  EXPECT_FALSE(bad.err.empty());
}

namespace {
// summary.csv without its wall-time column (the only one that differs between equal runs).
std::string summaryWithoutWallTime(const fs::path& csv) {
  std::istringstream in(slurp(csv));
  std::string line, out;
  int wall = -1;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) f.push_back(c);
    if (wall < 0) wall = static_cast<int>(std::find(f.begin(), f.end(), "wall_time_s") - f.begin());
    if (wall < static_cast<int>(f.size())) f.erase(f.begin() + wall);
    for (const std::string& c : f) out += c + ",";
    out += "\n";
  }
  return out;
}
}  // namespace

TEST(Cli, SweepRunsEveryVariantResumesAfterAKillAndSummarises) {
  // 8 variants (2 × 2 × 2 matrix) on 2 processes. Each variant is the run `hstsim run` gives with
  // the same overrides, bitwise; the summary has one row per variant with the report's values.
  const fs::path ref = scratch("sweep_ref"), direct = scratch("sweep_direct"), killed = scratch("sweep_killed");
  const Result r = runHstsim("sweep cases/study_short.yaml -q -j 2 -o '" + ref.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string csv = slurp(ref / "summary.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 9) << csv;  // header + 8 variants
  const auto summary = nlohmann::json::parse(slurp(ref / "summary.json"));
  ASSERT_EQ(summary["variants"].size(), 8u);
  // The matrix's last key varies fastest: v0006 = speed 90, damping 0.01, bearings 6e9.
  const auto& v6 = summary["variants"][5];
  EXPECT_EQ(v6["set"]["train.speed"], "90.0");
  EXPECT_EQ(v6["set"]["bridge.damping.ratio"], "0.01");
  EXPECT_EQ(v6["set"]["bridge.bearings.vertical_stiffness"], "6.0e9");
  ASSERT_EQ(runHstsim("run cases/short.yaml -q -o '" + direct.string() +
                      "' --set simulation.duration=0.45 --set train.speed=90.0 --set bridge.damping.ratio=0.01 --set bridge.bearings.vertical_stiffness=6.0e9")
                .code,
            0);
  expectIdenticalResults(direct / "results.h5", ref / "v0006" / "results.h5");
  const Result rep = runHstsim("report '" + direct.string() + "' --json");
  ASSERT_EQ(rep.code, 0);
  EXPECT_EQ(nlohmann::json::parse(rep.out)["bridge"]["max_deflection_m"], v6["report"]["bridge"]["max_deflection_m"]);

  // Every variant killed at step 300 (after the checkpoint at 200): the sweep reports them failed
  // (exit 2); run again, it continues each from its checkpoint, and the summary and results equal
  // the uninterrupted sweep's.
  const Result k = runHstsim("sweep cases/study_short.yaml -q -j 2 -o '" + killed.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=300");
  EXPECT_EQ(k.code, 2) << k.err;
  EXPECT_NE(slurp(killed / "summary.csv").find(",137,0,"), std::string::npos);  // exit status 137, not completed
  const Result resumed = runHstsim("sweep cases/study_short.yaml -j 2 -o '" + killed.string() + "'");
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("8 to run"), std::string::npos) << resumed.err;
  EXPECT_EQ(summaryWithoutWallTime(killed / "summary.csv"), summaryWithoutWallTime(ref / "summary.csv"));
  for (const char* v : {"v0001", "v0008"}) expectIdenticalResults(ref / v / "results.h5", killed / v / "results.h5");
  // Once complete, a third call runs nothing.
  const Result again = runHstsim("sweep cases/study_short.yaml -j 2 -o '" + killed.string() + "'");
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.err.find("0 to run, 8 already complete"), std::string::npos) << again.err;
}

TEST(Cli, BadStudiesNameThePlaceAndWriteNothing) {
  const fs::path dir = scratch("sweep_bad");
  fs::create_directories(dir);
  fs::copy_file(fs::path(HSTSIM_APP_TEST_DIR) / "cases" / "short.yaml", dir / "short.yaml", fs::copy_options::overwrite_existing);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"study:\n  case: short.yaml\n  matrix:\n    train.sped: [80, 90]\n", "study.yaml:4:18: study.matrix.train.sped[0]:"},
      {"study:\n  case: short.yaml\n", "study.yaml:2:3: study: zero variants"},
      {"study:\n  case: short.yaml\n  variants: []\n", "study.variants: the list is empty"},
      {"study:\n  case: nothing.yaml\n  variants: [{train.speed: 80}]\n", "study.case: no such case file"},
      {"study:\n  case: short.yaml\n  matrix: {train.speed: [80]}\n  summry: []\n", "unknown key 'summry'"}};
  for (const auto& [text, expected] : cases) {
    std::ofstream(dir / "study.yaml") << text;
    const Result r = runHstsim("sweep study.yaml -q -o out", "", dir);
    EXPECT_EQ(r.code, 1) << text << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << text << "\n" << r.err;
    EXPECT_FALSE(fs::exists(dir / "out")) << text;
  }
}

TEST(Cli, InfoNamesEveryDependency) {
  const Result r = runHstsim("info");
  ASSERT_EQ(r.code, 0);
  for (const char* dep : {"SUNDIALS", "KLU", "HDF5", "Eigen", "yaml-cpp", "OpenMP"})
    EXPECT_NE(r.out.find(dep), std::string::npos) << dep;
}

TEST(Cli, CaseFormatDocumentationListsEveryKey) {
  // docs/case-format.md carries the table `hstsim schema` prints; refresh it with
  // scripts/update-case-format.sh when the schema changes.
  const Result r = runHstsim("schema");
  ASSERT_EQ(r.code, 0);
  const std::string doc = slurp(fs::path(HSTSIM_SOURCE_DIR) / "docs" / "case-format.md");
  const std::string b = "<!-- BEGIN GENERATED KEYS -->\n", e = "<!-- END GENERATED KEYS -->";
  const auto i = doc.find(b), j = doc.find(e);
  ASSERT_NE(i, std::string::npos);
  ASSERT_NE(j, std::string::npos);
  EXPECT_EQ(doc.substr(i + b.size(), j - i - b.size()), r.out) << "run scripts/update-case-format.sh";
}

TEST(Cli, ShippedCasesAreValid) {
  // Every case in cases/ and its folders (cases/library holds includes, not cases).
  const fs::path root = fs::path(HSTSIM_SOURCE_DIR) / "cases";
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.path().extension() != ".yaml" || e.path().string().find("/library/") != std::string::npos) continue;
    // cases/studies holds studies (hstsim sweep): each variant must be a valid case; so do
    // split studies elsewhere (a top-level `study:`). cases/lines also holds line files (no
    // top-level `case:`): includes of the cases beside them, validated through those.
    const std::string text = "\n" + slurp(e.path());
    const bool study = e.path().string().find("/studies/") != std::string::npos || text.find("\nstudy:") != std::string::npos;
    if (!study && e.path().string().find("/lines/") != std::string::npos && text.find("\ncase:") == std::string::npos) continue;
    const Result r = runHstsim((study ? "sweep --check '" : "validate '") + e.path().string() + "'");
    EXPECT_EQ(r.code, 0) << e.path() << "\n" << r.err;
  }
}

TEST(Cli, RestartFromAnEarlierCheckpointRecomputesTheSameResults) {
  // A finished run continued from its first checkpoint: the results are truncated to that
  // checkpoint's rows and recomputed, bit for bit.
  const fs::path ref = scratch("earlier_ref"), again = scratch("earlier_again");
  ASSERT_EQ(runHstsim("run " + kShort + " -q -o '" + ref.string() + "'").code, 0);
  ASSERT_EQ(runHstsim("run " + kShort + " -q -o '" + again.string() + "'").code, 0);
  const auto cps = hstsim::io::CheckpointStore(again / "checkpoints", 100).list();
  ASSERT_FALSE(cps.empty());
  const Result r = runHstsim("run -q --restart '" + cps.front().string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  expectIdenticalResults(ref / "results.h5", again / "results.h5");
  EXPECT_EQ(runHstsim("run -q").code, 1) << "run without a case or --restart is bad input";
}

TEST(Cli, WheelRailGeometryWritesTablesAndRejectsBadProfiles) {
  const fs::path out = scratch("wheelrail") / "s1002_uic60.h5";
  fs::create_directories(out.parent_path());
  const std::string data = std::string(HSTSIM_SOURCE_DIR) + "/tests/wheel_rail_geometry/data/";
  const std::string pair = "--wheel '" + data + "MBench_S1002_v3.prw' --rail '" + data + "MBench_UIC60_v3.prr'";
  const Result r = runHstsim("wheelrail geometry " + pair + " -o '" + out.string() + "' --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("\"tan_gamma_e\""), std::string::npos) << r.out;
  const hstsim::io::ResultsReader file(out);
  const Eigen::MatrixXd con = file.read("wheel_rail/equivalent_conicity");
  ASSERT_EQ(con.cols(), 2);
  // The same pair's conicity as the geometry library's own test figure (0.185 at 3 mm):
  // the command writes what the library computes.
  EXPECT_NEAR(con(2, 1), 0.185, 0.001);
  EXPECT_GT(file.read("wheel_rail/contact_table").rows(), 100);

  const fs::path bad = scratch("wheelrail_bad.h5");
  const Result b = runHstsim("wheelrail geometry --wheel '" + data + "no_such.prw' --rail '" + data +
                             "MBench_UIC60_v3.prr' -o '" + bad.string() + "'");
  EXPECT_EQ(b.code, 1);
  EXPECT_NE(b.err.find("no_such.prw"), std::string::npos) << b.err;
  EXPECT_FALSE(fs::exists(bad));
}

TEST(Cli, WheelRailContactEvaluatesOneWheelsetState) {
  const std::string data = std::string(HSTSIM_SOURCE_DIR) + "/tests/wheel_rail_geometry/data/";
  const std::string pair = "--wheel '" + data + "MBench_S1002_v3.prw' --rail '" + data + "MBench_UIC60_v3.prr'";
  const Result r = runHstsim("wheelrail contact " + pair + " --y 0 --load 10000 --model fastsim --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["wheels"].size(), 2u);
  // A centred symmetric wheelset: both wheels carry the same vertical force (the command
  // reports what the wheelset library computes; equilibrium to 1e-9 is tested there), and
  // each patch lists the quantities the issue names.
  const double fz_left = j["wheels"][0]["force_N"][2], fz_right = j["wheels"][1]["force_N"][2];
  EXPECT_NEAR(fz_left, fz_right, 1e-6 * fz_left);
  for (const char* key : {"y_rail_m", "contact_angle_rad", "rolling_radius_m", "semi_axis_a_m", "semi_axis_b_m",
                          "normal_force_N", "fx_N", "fy_N", "mz_Nm", "max_pressure_Pa"})
    EXPECT_TRUE(j["wheels"][0]["patches"][0].contains(key)) << key;
  const Result text = runHstsim("wheelrail contact " + pair + " --y 0.007 --yaw 0.0168");
  EXPECT_EQ(text.code, 0) << text.err;
  EXPECT_NE(text.out.find("p0[MPa]"), std::string::npos);
  const Result bad = runHstsim("wheelrail contact " + pair + " --model kalkr");
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("--model"), std::string::npos) << bad.err;
}

// kill -9 at step 350 (between the checkpoints at 200 and 400) and a restart give bitwise the
// uninterrupted run, with Zhai's method and with CVODE BDF; returns the Zhai reference run's
// directory (empty after a failed run).
static fs::path expectVehicleRestartsBitwise(const std::string& case_file, const std::string& tag) {
  fs::path zhai_ref;
  for (const std::string method : {"zhai", "bdf"}) {
    const std::string set = " --set vehicle.integrator.method=" + method;
    const fs::path ref = scratch(tag + "_ref_" + method), killed = scratch(tag + "_kill_" + method);
    const Result rr = runHstsim("run " + case_file + set + " -q -o '" + ref.string() + "'");
    EXPECT_EQ(rr.code, 0) << rr.err;
    if (rr.code != 0) return {};
    if (method == "zhai") zhai_ref = ref;
    EXPECT_EQ(runHstsim("run " + case_file + set + " -q -o '" + killed.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=350").code, 137);
    const Result kr = runHstsim("restart '" + killed.string() + "' -q");
    EXPECT_EQ(kr.code, 0) << kr.err;
    if (kr.code != 0) return {};
    expectIdenticalResults(ref / "results.h5", killed / "results.h5");
  }
  return zhai_ref;
}

TEST(Cli, StabilityGivesTheLinearCriticalSpeedOfTheCasesCar) {
  // The case's car on S1002 / UIC60 1:40 at 1360 mm, linearised at 3 mm (docs/validation.md,
  // "Vehicle": λe 0.1850, linear critical speed 156.4 m/s): the scan brackets it.
  const Result r = runHstsim("stability cases/vehicle_short.yaml --set wheel_rail.flange_back=1.360 --amplitude 0.003 --speeds 140 180 20 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["linearisations"].size(), 1u);
  const auto& lin = j["linearisations"][0];
  // The same λe as `hstsim wheelrail geometry` gives for the pair (the EN 15302 harmonic
  // linearisation of Δr at 3 mm): 0.18496.
  EXPECT_NEAR(lin["equivalent_conicity"].get<double>(), 0.18496, 5e-5);
  ASSERT_EQ(lin["scan"].size(), 3u);
  // Damped below the critical speed, undamped above it, and the bisection between.
  EXPECT_GT(lin["scan"][0]["damping_ratio"].get<double>(), 0.0);
  EXPECT_LT(lin["scan"][1]["damping_ratio"].get<double>(), 0.0);
  const double vc = lin["critical_speed_m_s"].get<double>();
  EXPECT_GT(vc, 140.0);
  EXPECT_LT(vc, 160.0);
  // A case without a car, an amplitude beyond the table: input errors.
  const Result none = runHstsim("stability " + kShort);
  EXPECT_EQ(none.code, 1);
  EXPECT_NE(none.err.find("needs a `vehicle` and a `wheel_rail` section"), std::string::npos) << none.err;
  const Result far = runHstsim("stability cases/vehicle_short.yaml --amplitude 0.02");
  EXPECT_EQ(far.code, 1);
  EXPECT_NE(far.err.find("--amplitude must lie in (0, 0.012] m"), std::string::npos) << far.err;
}

TEST(Cli, VehicleRestartIsBitwiseIdenticalForBothIntegrators) {
  // The vehicle checkpoints and restarts like every component: kill -9 at step 350 (between the
  // checkpoints at 200 and 400) and a restart give bitwise the results of the uninterrupted run,
  // with Zhai's explicit method (its history A_{n-1} is in the checkpoint) and with CVODE BDF
  // (re-initialised at every segment boundary in both runs).
  const fs::path zhai_ref = expectVehicleRestartsBitwise("cases/vehicle_short.yaml", "veh");
  if (zhai_ref.empty()) return;
  // The report's list `cars`, one object per car with the indices of docs/validation.md.
  const Result r = runHstsim("report '" + (zhai_ref / "results.h5").string() + "' --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["cars"].size(), 1u);
  const auto& car = j["cars"][0];
  for (const char* key : {"name", "speed_m_s", "wheels", "derailment_coefficient_max", "derailment_coefficient_2m_max", "wheel_unloading_max",
                          "wheelset_lateral_force_max_N", "wheelset_lateral_force_limit_N", "carbody_acceleration", "sperling", "comfort_nmv",
                          "bogie_lateral_acceleration_max_m_s2", "derailment_coefficient_2m_p99_85", "guiding_force_sum_2m_max_N",
                          "guiding_force_sum_2m_p99_85_N", "guiding_force_sum_2m_limit_N", "stability_guiding_force_rms_max_N",
                          "stability_guiding_force_rms_limit_N", "stability_bogie_acceleration_rms_max_m_s2",
                          "stability_bogie_acceleration_rms_limit_m_s2"})
    EXPECT_TRUE(car.contains(key)) << key;
  // A constant-speed run is no ramp-down: no ramp-down keys.
  EXPECT_FALSE(car.contains("ramp_down_critical_speed_m_s"));
  // EN 14363's limits: ΣY_2m ≤ 10 + P0/3 kN and its stability rms limit half of it; (12 − m+/5)/2
  // with the bogie mass m+ = 2280 + 2 · 1901.8 kg.
  EXPECT_NEAR(car["guiding_force_sum_2m_limit_N"].get<double>(), 10e3 + car["static_axle_load_N"].get<double>() / 3, 1e-6);
  EXPECT_NEAR(car["stability_bogie_acceleration_rms_limit_m_s2"].get<double>(), 0.5 * (12.0 - 6.0836 / 5.0), 1e-9);
  EXPECT_GE(car["derailment_coefficient_2m_max"].get<double>(), car["derailment_coefficient_2m_p99_85"].get<double>());
  EXPECT_EQ(car["wheels"].size(), 8u);
  EXPECT_NEAR(car["speed_m_s"].get<double>(), 97.2222222222222, 1e-9);
  // The static axle load is the car's weight over its four axles (straight track, mean load).
  EXPECT_NEAR(car["static_axle_load_N"].get<double>(), (40840.0 + 2 * 2280.0 + 4 * 1901.8) * 9.81 / 4, 0.01 * 130e3);
  EXPECT_GE(car["derailment_coefficient_max"].get<double>(), car["derailment_coefficient_2m_max"].get<double>());
}

TEST(Cli, SlidingSpanWindowOnAViaductRestartsBitwise) {
  // On a viaduct the span window moves with the slabs (from spans 1-5 to 2-6 at the boundary at
  // 0.1275 s). A kill -9 at step 1100 restarts from the checkpoint at 0.1 s and crosses that
  // span shift; one at step 1600 restarts from 0.15 s, where the span window must be rebuilt
  // at the checkpoint's position first. Both, and a 2-thread run, reproduce every dataset
  // bitwise.
  const std::string c = "cases/track_viaduct_sliding.yaml";
  const fs::path ref = scratch("span_ref"), before = scratch("span_kill_before"), after = scratch("span_kill_after"), two = scratch("span_2");
  ASSERT_EQ(runHstsim("run " + c + " -q --threads 1 -o '" + ref.string() + "'").code, 0);
  EXPECT_EQ(runHstsim("run " + c + " -q --threads 1 -o '" + before.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=1100").code, 137);
  EXPECT_EQ(runHstsim("run " + c + " -q --threads 1 -o '" + after.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=1600").code, 137);
  for (const fs::path& killed : {before, after}) {
    const Result kr = runHstsim("restart '" + killed.string() + "' -q");
    ASSERT_EQ(kr.code, 0) << kr.err;
    expectIdenticalResults(ref / "results.h5", killed / "results.h5");
  }
  ASSERT_EQ(runHstsim("run " + c + " -q --threads 2 -o '" + two.string() + "'").code, 0);
  expectIdenticalResults(ref / "results.h5", two / "results.h5");
  // It did move by one whole span, and the first span's midspan output is 0 once it has left.
  const hstsim::io::ResultsReader r(ref / "results.h5");
  const Eigen::MatrixXd spans = r.read("track_structure/span_window"), mid = r.read("track_structure/midspan_displacement");
  EXPECT_EQ(spans(0, 0), 0.0);
  EXPECT_EQ(spans(0, 1), 80.0);
  EXPECT_EQ(spans(spans.rows() - 1, 0), 16.0);
  EXPECT_EQ(spans(spans.rows() - 1, 1), 96.0);
  EXPECT_EQ(mid(mid.rows() - 1, 0), 0.0);
  EXPECT_NE(mid(mid.rows() - 1, 1), 0.0);
}

TEST(Cli, FlexibleCarbodyRestartsBitwiseAndReportsStresses) {
  // The car with its flexible carbody (three modal DOFs in the state): kill -9 and restart give
  // bitwise the uninterrupted run with both integrators; the report gives the floor
  // accelerations at the three floor points and the stresses at the modal file's output points.
  const fs::path zhai_ref = expectVehicleRestartsBitwise("cases/vehicle_short_flexible.yaml", "flex");
  if (zhai_ref.empty()) return;
  const Result r = runHstsim("report '" + (zhai_ref / "results.h5").string() + "' --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto car = nlohmann::json::parse(r.out)["cars"][0];
  for (const char* point : {"front_vertical", "centre_vertical", "rear_vertical"}) EXPECT_TRUE(car["carbody_acceleration"].contains(point)) << point;
  ASSERT_TRUE(car.contains("carbody_stress"));
  for (const char* point : {"sill_left_mid", "sill_right_mid", "roof_mid", "sill_left_front_bogie"}) {
    EXPECT_GT(car["carbody_stress"][point]["max_abs_Pa"].get<double>(), 0.0) << point;
    EXPECT_GE(car["carbody_stress"][point]["max_abs_Pa"].get<double>(), car["carbody_stress"][point]["rms_Pa"].get<double>()) << point;
  }
}

TEST(Cli, PantographCatenaryRestartThreadsAndReport) {
  // The pantograph–catenary case checkpoints and restarts like every run: kill -9 at step 350
  // (between the checkpoints at 200 and 400) and a restart give bitwise the results of the
  // uninterrupted run; the Jacobi order on 1 and 2 threads too.
  const std::string c = "cases/catenary_short.yaml";
  const fs::path ref = scratch("cat_ref"), killed = scratch("cat_kill"), one = scratch("cat_1"), two = scratch("cat_2");
  ASSERT_EQ(runHstsim("run " + c + " -q -o '" + ref.string() + "'").code, 0);
  EXPECT_EQ(runHstsim("run " + c + " -q -o '" + killed.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=350").code, 137);
  const Result kr = runHstsim("restart '" + killed.string() + "' -q");
  ASSERT_EQ(kr.code, 0) << kr.err;
  expectIdenticalResults(ref / "results.h5", killed / "results.h5");
  ASSERT_EQ(runHstsim("run " + c + " -q --threads 1 --set simulation.order=jacobi -o '" + one.string() + "'").code, 0);
  ASSERT_EQ(runHstsim("run " + c + " -q --threads 2 --set simulation.order=jacobi -o '" + two.string() + "'").code, 0);
  expectIdenticalResults(one / "results.h5", two / "results.h5");
  // The report's list `pantographs`, one object per pantograph with the keys.
  const Result r = runHstsim("report '" + ref.string() + "' --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["pantographs"].size(), 1u);
  const auto& p = j["pantographs"][0];
  for (const char* key : {"name", "window_m", "mean_N", "std_N", "stat_max_N", "stat_min_N", "max_N", "min_N",
                          "loss_of_contact_pct", "max_uplift_at_support_mm"})
    EXPECT_TRUE(p.contains(key)) << key;
  EXPECT_EQ(p["name"], "pantograph");
  // The middle span of three is the default window; statistics are consistent by construction.
  EXPECT_EQ(p["window_m"], nlohmann::json::array({60.0, 120.0}));
  EXPECT_NEAR(p["stat_max_N"].get<double>(), p["mean_N"].get<double>() + 3 * p["std_N"].get<double>(), 1e-9);
  EXPECT_LE(p["min_N"].get<double>(), p["mean_N"].get<double>());
  EXPECT_GE(p["max_N"].get<double>(), p["mean_N"].get<double>());
}

TEST(Cli, LongitudinalTrainRestartThreadsAndReport) {
  // The longitudinal train (car by car in 2 partitions) checkpoints and restarts bitwise, and
  // its results do not depend on the OpenMP thread count; the report lists every car end.
  const std::string c = "'" + std::string(HSTSIM_SOURCE_DIR) + "/cases/train/crh380a_8car_braking.yaml' --set simulation.duration=2.0 --set checkpoint.interval=1.0";
  const fs::path ref = scratch("ltd_ref"), killed = scratch("ltd_kill"), two = scratch("ltd_2");
  ASSERT_EQ(runHstsim("run " + c + " -q --threads 1 -o '" + ref.string() + "'").code, 0);
  EXPECT_EQ(runHstsim("run " + c + " -q --threads 1 -o '" + killed.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=1500").code, 137);
  const Result kr = runHstsim("restart '" + killed.string() + "' -q");
  ASSERT_EQ(kr.code, 0) << kr.err;
  expectIdenticalResults(ref / "results.h5", killed / "results.h5");
  ASSERT_EQ(runHstsim("run " + c + " -q --threads 2 -o '" + two.string() + "'").code, 0);
  expectIdenticalResults(ref / "results.h5", two / "results.h5");
  const Result r = runHstsim("report '" + ref.string() + "' --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["longitudinal_train"]["car_ends"].size(), 7u);
  ASSERT_EQ(j["longitudinal_train"]["cars"].size(), 8u);
  for (const char* key : {"end", "max_compression_N", "max_tension_N", "max_extension_m", "max_closing_m"})
    EXPECT_TRUE(j["longitudinal_train"]["car_ends"][0].contains(key)) << key;
}

TEST(Cli, TractionTrainRestartsBitwise) {
  // The longitudinal train with drives (RK4 over cars, drives, driver, brakes and energy
  // integrals; blended braking into the emergency brake) restarts bitwise after kill -9, and
  // its energy balance residual is written.
  const std::string c = "'" + std::string(HSTSIM_SOURCE_DIR) +
                        "/cases/traction/emergency_brake_350.yaml' --set simulation.duration=3.0 --set checkpoint.interval=1.0 "
                        "--set longitudinal_train.traction.driver.emergency_time=2.5";
  const fs::path ref = scratch("trac_ref"), killed = scratch("trac_kill");
  ASSERT_EQ(runHstsim("run " + c + " -q --threads 1 -o '" + ref.string() + "'").code, 0);
  EXPECT_EQ(runHstsim("run " + c + " -q --threads 1 -o '" + killed.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=25").code, 137);
  const Result kr = runHstsim("restart '" + killed.string() + "' -q");
  ASSERT_EQ(kr.code, 0) << kr.err;
  expectIdenticalResults(ref / "results.h5", killed / "results.h5");
}

TEST(Cli, MultibodyTrainRestartThreadsAndReport) {
  // The multibody train (4 cars, 2 partitions): kill -9 between checkpoints and a restart, and a
  // run on 2 threads, give bitwise the results of the uninterrupted 1-thread run; the report
  // lists every car with its indices and every car end.
  // (The rear car's braking starts at 0.3 s, so the run is cut to 0.35 s: a 2-thread run with
  // a barrier per macro step is slow on a loaded 2-core machine.)
  const std::string c = "cases/multibody_short.yaml --set simulation.duration=0.35 --set running_evaluation.skip=0.1";
  const fs::path ref = scratch("mbt_ref"), killed = scratch("mbt_kill"), two = scratch("mbt_2");
  ASSERT_EQ(runHstsim("run " + c + " -q --threads 1 -o '" + ref.string() + "'").code, 0);
  EXPECT_EQ(runHstsim("run " + c + " -q --threads 1 -o '" + killed.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=250").code, 137);
  const Result kr = runHstsim("restart '" + killed.string() + "' -q");
  ASSERT_EQ(kr.code, 0) << kr.err;
  expectIdenticalResults(ref / "results.h5", killed / "results.h5");
  ASSERT_EQ(runHstsim("run " + c + " -q --threads 2 -o '" + two.string() + "'").code, 0);
  expectIdenticalResults(ref / "results.h5", two / "results.h5");
  const Result r = runHstsim("report '" + (ref / "results.h5").string() + "' --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["cars"].size(), 4u);
  for (const auto& car : j["cars"])
    for (const char* key : {"name", "derailment_coefficient_max", "wheel_unloading_max", "sperling", "comfort_nmv", "bogie_lateral_acceleration_max_m_s2"})
      EXPECT_TRUE(car.contains(key)) << key;
  ASSERT_EQ(j["multibody_train"]["car_ends"].size(), 3u);
  // The rear car brakes, ramping to 20 kN over 0.3 s: the end in front of it carries it in
  // tension (dynamically: the car-end mode's overshoot is at most the quasi-static force again).
  const double tension = j["multibody_train"]["car_ends"][2]["max_tension_N"].get<double>();
  EXPECT_GT(tension, 1.0e4);
  EXPECT_LT(tension, 4.0e4);
}

TEST(Cli, FlexibleMultibodyTrainRestartsBitwise) {
  // Flexible carbodies in a train: the car-end loads' modal forces are part of each car's
  // checkpointed inputs, so kill -9 between checkpoints and a restart give bitwise the results.
  const std::string c = "cases/multibody_flexible_short.yaml";
  const fs::path ref = scratch("mbtf_ref"), killed = scratch("mbtf_kill");
  ASSERT_EQ(runHstsim("run " + c + " -q --threads 1 -o '" + ref.string() + "'").code, 0);
  EXPECT_EQ(runHstsim("run " + c + " -q --threads 1 -o '" + killed.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=150").code, 137);
  const Result kr = runHstsim("restart '" + killed.string() + "' -q");
  ASSERT_EQ(kr.code, 0) << kr.err;
  expectIdenticalResults(ref / "results.h5", killed / "results.h5");
}

TEST(Cli, TrackRunRestartsBitwiseAndReportsTrackMaxima) {
  // Multirate track (slabs every 5 macro steps): a kill -9 between checkpoints and a restart
  // reproduce every dataset bitwise; the report has the track object.
  const std::string track = "cases/track_short.yaml";
  const fs::path ref = scratch("track_ref"), killed = scratch("track_kill");
  ASSERT_EQ(runHstsim("run " + track + " -q -o '" + ref.string() + "'").code, 0);
  EXPECT_EQ(runHstsim("run " + track + " -q -o '" + killed.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=133").code, 137);
  const Result kr = runHstsim("restart '" + killed.string() + "' -q");
  ASSERT_EQ(kr.code, 0) << kr.err;
  expectIdenticalResults(ref / "results.h5", killed / "results.h5");
  const Result r = runHstsim("report '" + (ref / "results.h5").string() + "' --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("track")) << r.out;
  for (const char* part : {"rail", "slab", "mortar", "embankment", "wheels"}) EXPECT_TRUE(j["track"].contains(part)) << part;
  // The two wheels' static load is (1901.8 + 11350) kg × 9.81 / 2 = 65.0 kN; they enter the
  // window, so the extremes straddle it.
  EXPECT_LT(j["track"]["wheels"]["min_contact_force_N"].get<double>(), 65.0e3);
  EXPECT_GT(j["track"]["wheels"]["max_contact_force_N"].get<double>(), 65.0e3);
  EXPECT_GT(j["track"]["rail"]["max_deflection_at_supports_m"].get<double>(), 0.0);
}

TEST(Cli, SlidingTrackWindowRestartsBitwise) {
  // The window shifts at segment boundaries (rails projected, slabs rebuilt): a kill -9 after a
  // shift and a restart from the checkpoint before it reproduce every dataset bitwise.
  const std::string track = "cases/track_sliding.yaml";
  const fs::path ref = scratch("sliding_ref"), killed = scratch("sliding_kill");
  ASSERT_EQ(runHstsim("run " + track + " -q -o '" + ref.string() + "'").code, 0);
  EXPECT_EQ(runHstsim("run " + track + " -q -o '" + killed.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=733").code, 137);
  const Result kr = runHstsim("restart '" + killed.string() + "' -q");
  ASSERT_EQ(kr.code, 0) << kr.err;
  expectIdenticalResults(ref / "results.h5", killed / "results.h5");
  // It did slide: at t = 0 by one slab (last axle 11.5 m > 3 + 6.5 m past the start), then
  // once more at the boundary at 0.0475 s, before the checkpoint at step 500 — so the restart
  // rebuilds both rails and slabs at the checkpoint's window position.
  const Eigen::MatrixXd x0 = hstsim::io::ResultsReader(ref / "results.h5").read("rail/window_start");
  // (The rail window starts half a spacing before the first seat: 0.30 − 0.325 m from the slab.)
  EXPECT_NEAR(x0(0, 0), 6.5 - 0.025, 1e-12);
  EXPECT_NEAR(x0(x0.rows() - 1, 0), 13.0 - 0.025, 1e-12);
}

TEST(Cli, DerailmentEndsTheRunAsAResultWithRecordCheckpointAndReport) {
  // The CRH380A-like car at 350 km/h into an uncanted R 1000 m left-hand curve: V²/R = 9.45 m/s²,
  // twice the quasi-static overturning acceleration g·b0/h ≈ 9.81 · 0.75 / 1.5 ≈ 4.9 m/s² (h the
  // loaded car's CoG height), so the car tips outward and an inner — left — wheel lifts beyond
  // its flange height: a derailment. The run ends with exit 0 and says so; the record is in the
  // results file and in the checkpoint written at it.
  const fs::path dir = scratch("derailment");
  const Result r = runHstsim("run cases/vehicle_derailment.yaml -q -o '" + dir.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("derailment of vehicle/car_1"), std::string::npos) << r.err;
  const hstsim::io::ResultsReader res(dir / "results.h5");
  EXPECT_EQ(res.attribute("stopped_by"), "derailment");
  EXPECT_EQ(res.numericAttribute("completed"), 0.0);
  EXPECT_EQ(res.attribute("derailment_car"), "vehicle/car_1");
  EXPECT_EQ(res.attribute("derailment_wheel"), "left");
  EXPECT_EQ(res.attribute("derailment_kind"), "wheel_lift");
  const std::string wheelset = res.attribute("derailment_wheelset");
  const double t_d = res.numericAttribute("derailment_time_s"), s_d = res.numericAttribute("derailment_chainage_m");
  // The car centre reaches the curve's transition (200 m) at 0.51 s; the derailment follows it.
  EXPECT_GT(t_d, 0.51);
  EXPECT_LT(t_d, 2.0);
  EXPECT_NEAR(s_d, 150.0 + 97.2222222222222 * t_d, 1e-9);  // chainage at constant speed
  EXPECT_GT(res.numericAttribute("derailment_value_m"), res.numericAttribute("derailment_limit_m"));
  EXPECT_NEAR(res.numericAttribute("derailment_limit_m"), 0.028, 5e-4);  // S1002's flange height
  // The results are readable up to the derailment: the rows end at the last output instant at
  // or before the macro step in which it happened, and the recorded wheel lift of that wheel
  // approaches the flange height there.
  const Eigen::MatrixXd t = res.read("time");
  EXPECT_LE(t(t.rows() - 1, 0), t_d + 1e-3);
  EXPECT_GT(t(t.rows() - 1, 0), t_d - 3e-3);
  const auto wheels = res.columns("vehicle/car_1/wheel_lift");
  const auto col = std::find(wheels.begin(), wheels.end(), wheelset + "_left") - wheels.begin();
  ASSERT_LT(col, static_cast<long>(wheels.size()));
  const Eigen::MatrixXd lift = res.read("vehicle/car_1/wheel_lift");
  EXPECT_GT(lift(lift.rows() - 1, col), 0.02);
  // A checkpoint at the derailment, readable; a restart from it ends at once with the same record
  // and the same results.
  const auto latest = hstsim::io::CheckpointStore(dir / "checkpoints", 100).latest();
  ASSERT_TRUE(latest.has_value());
  const hstsim::StateArchive cp = hstsim::io::CheckpointStore::read(*latest);
  EXPECT_NEAR(cp.real("scheduler/time"), t_d, 1e-3);
  const fs::path again = scratch("derailment_again");
  fs::remove_all(again);
  fs::copy(dir, again, fs::copy_options::recursive);
  const Result rr = runHstsim("restart '" + again.string() + "' -q");
  EXPECT_EQ(rr.code, 0) << rr.err;
  expectIdenticalResults(dir / "results.h5", again / "results.h5");
  {
    const hstsim::io::ResultsReader res2(again / "results.h5");
    EXPECT_EQ(res2.attribute("derailment_wheelset"), wheelset);
    EXPECT_EQ(res2.numericAttribute("derailment_time_s"), t_d);
  }
  // Killed between the checkpoints at 0.5 and 1.0 s and restarted: the same derailment, bitwise.
  const fs::path killed = scratch("derailment_killed");
  EXPECT_EQ(runHstsim("run cases/vehicle_derailment.yaml -q -o '" + killed.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=800").code, 137);
  EXPECT_EQ(runHstsim("restart '" + killed.string() + "' -q").code, 0);
  expectIdenticalResults(dir / "results.h5", killed / "results.h5");
  {
    const hstsim::io::ResultsReader res3(killed / "results.h5");
    EXPECT_EQ(res3.attribute("derailment_wheelset"), wheelset);
    EXPECT_EQ(res3.numericAttribute("derailment_time_s"), t_d);
    EXPECT_EQ(res3.numericAttribute("derailment_chainage_m"), s_d);
  }
  // The report: the record, the run's end, and per car the worst of each index against its limit.
  const Result rep = runHstsim("report '" + (dir / "results.h5").string() + "' --json");
  ASSERT_EQ(rep.code, 0) << rep.err;
  const auto j = nlohmann::json::parse(rep.out);
  EXPECT_EQ(j["run"]["stopped_by"], "derailment");
  EXPECT_FALSE(j["run"]["completed"].get<bool>());
  const auto& d = j["running_safety"]["derailment"];
  ASSERT_TRUE(d.is_object());
  EXPECT_EQ(d["car"], "vehicle/car_1");
  EXPECT_EQ(d["car_index"], 1);
  EXPECT_EQ(d["wheelset"], wheelset);
  EXPECT_EQ(d["wheel"], "left");
  EXPECT_EQ(d["time_s"].get<double>(), t_d);
  const auto& rs = j["cars"][0]["running_safety"];
  EXPECT_EQ(rs["derailment"], d);
  for (const char* index : {"derailment_coefficient", "derailment_coefficient_2m", "wheel_unloading", "wheel_unloading_dynamic",
                            "wheelset_lateral_force", "guiding_force_sum_2m", "wheel_lift", "flange_climb", "lateral_displacement"}) {
    ASSERT_TRUE(rs["indices"].contains(index)) << index;
    for (const char* key : {"value", "limit", "ratio", "ok", "source", "where", "time_s", "chainage_m"})
      EXPECT_TRUE(rs["indices"][index].contains(key)) << index << "." << key;
  }
  // The limits' values: GB/T 5599 / EN 14363 (docs/report.md) with P0 the static axle load.
  const double p0 = j["cars"][0]["static_axle_load_N"].get<double>() / 1e3;
  EXPECT_EQ(rs["indices"]["derailment_coefficient"]["limit"].get<double>(), 0.8);
  EXPECT_EQ(rs["indices"]["derailment_coefficient_2m"]["limit"].get<double>(), 0.8);
  EXPECT_EQ(rs["indices"]["wheel_unloading"]["limit"].get<double>(), 0.65);
  EXPECT_EQ(rs["indices"]["wheel_unloading_dynamic"]["limit"].get<double>(), 0.8);
  EXPECT_NEAR(rs["indices"]["wheelset_lateral_force"]["limit"].get<double>(), 0.85 * (10 + p0 / 3) * 1e3, 1e-6);
  EXPECT_NEAR(rs["indices"]["guiding_force_sum_2m"]["limit"].get<double>(), (10 + p0 / 3) * 1e3, 1e-6);
  EXPECT_EQ(rs["indices"]["lateral_displacement"]["limit"].get<double>(), 0.012);  // wheel_rail.table_range
  EXPECT_EQ(rs["indices"]["wheel_lift"]["limit"].get<double>(), res.numericAttribute("derailment_limit_m"));
  EXPECT_FALSE(rs["indices"]["wheel_lift"]["ok"].get<bool>());
  // The static axle load of the car's statics: its weight over four axles on level track.
  EXPECT_NEAR(p0 * 1e3, (40840.0 + 2 * 2280.0 + 4 * 1901.8) * 9.81 / 4, 1e-6 * 130e3);
  const Result text = runHstsim("report '" + dir.string() + "'");
  EXPECT_EQ(text.code, 0);
  EXPECT_NE(text.out.find("DERAILMENT: derailment of vehicle/car_1"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("ended by derailment"), std::string::npos) << text.out;
}

TEST(Cli, MultibodyTrainDerailmentIsRecordedForAnyThreadCount) {
  // Two multibody cars into an uncanted R 800 m curve at 350 km/h (V²/R = 11.8 m/s², more than
  // twice the overturning acceleration): the lead car, first in the curve, tips outward and an
  // inner (left) wheel lifts beyond its flange height. The train's cars report through the same
  // record; 1 and 2 threads give bitwise the same results and the same record.
  std::string record[2];
  fs::path dirs[2];
  for (int threads : {1, 2}) {
    const fs::path dir = dirs[threads - 1] = scratch("mb_derailment_" + std::to_string(threads));
    const Result r = runHstsim("run cases/multibody_derailment.yaml -q --threads " + std::to_string(threads) + " -o '" + dir.string() + "'");
    ASSERT_EQ(r.code, 0) << r.err;
    const hstsim::io::ResultsReader res(dir / "results.h5");
    EXPECT_EQ(res.attribute("stopped_by"), "derailment");
    EXPECT_EQ(res.attribute("derailment_car"), "multibody_train/car_1");
    EXPECT_EQ(res.attribute("derailment_wheel"), "left");
    EXPECT_EQ(res.attribute("derailment_kind"), "wheel_lift");
    // The lead car's centre reaches the curve's transition (200 m) at t = 0: the derailment
    // comes within its first 1.5 s.
    EXPECT_LT(res.numericAttribute("derailment_time_s"), 1.5);
    record[threads - 1] = res.attribute("stop_message");
  }
  EXPECT_EQ(record[0], record[1]);
  expectIdenticalResults(dirs[0] / "results.h5", dirs[1] / "results.h5");
  const Result rep = runHstsim("report '" + (dirs[0] / "results.h5").string() + "' --json");
  ASSERT_EQ(rep.code, 0) << rep.err;
  const auto j = nlohmann::json::parse(rep.out);
  EXPECT_EQ(j["running_safety"]["derailment"]["car_index"], 1);
  EXPECT_TRUE(j["cars"][0]["running_safety"].contains("derailment"));
  EXPECT_FALSE(j["cars"][1]["running_safety"].contains("derailment"));
}

// The contact-table cache (coupling/wheel_rail/table_cache.hpp) never changes results: a run
// without the cache, a run that builds and stores the table (cold) and one that reads it (warm)
// give bitwise the same series. The warm run reads the file without rewriting it.
TEST(Cli, ContactTableCacheNeverChangesResults) {
  const fs::path cache = scratch("table_cache_dir");
  fs::remove_all(cache);
  const std::string args = "run cases/vehicle_short.yaml --set simulation.duration=0.1 -q -o ";
  const fs::path off = scratch("cache_off"), cold = scratch("cache_cold"), warm = scratch("cache_warm");
  const Result r0 = runHstsim(args + "'" + off.string() + "'", "HSTSIM_NO_CACHE=1 HSTSIM_CACHE_DIR='" + cache.string() + "'");
  ASSERT_EQ(r0.code, 0) << r0.err;
  EXPECT_FALSE(fs::exists(cache)) << "HSTSIM_NO_CACHE=1 must not write a cache";
  const Result r1 = runHstsim(args + "'" + cold.string() + "'", "HSTSIM_CACHE_DIR='" + cache.string() + "'");
  ASSERT_EQ(r1.code, 0) << r1.err;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(cache)) files.push_back(e.path());
  ASSERT_EQ(files.size(), 1u);
  const auto stored = fs::last_write_time(files[0]);
  const Result r2 = runHstsim(args + "'" + warm.string() + "'", "HSTSIM_CACHE_DIR='" + cache.string() + "'");
  ASSERT_EQ(r2.code, 0) << r2.err;
  EXPECT_EQ(fs::last_write_time(files[0]), stored) << "the warm run must read the table, not rebuild it";
  expectIdenticalResults(off / "results.h5", cold / "results.h5");
  expectIdenticalResults(off / "results.h5", warm / "results.h5");
}

// Issue 16: a coefficient table without the yaw range the run needs is bad input: the table's
// file:line:column, the range it has and the one the run needs, exit 1, and no results; the same
// from `hstsim cwc`. (A wind direction outside [0, 360) is in broken_cases/.)
TEST(Cli, AeroTableWithoutTheNeededYawRangeIsBadInput) {
  const fs::path dir = scratch("aero_yaw_range");
  const Result r = runHstsim("run cases/vehicle_wind_short.yaml -q -o '" + dir.string() + "' --set aerodynamics.tables.head=aero_table_to_10deg.csv");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("aero_table_to_10deg.csv:12:1: the aerodynamic coefficient table covers psi 0 .. 10 deg"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("needs psi 14.42"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "results.h5"));
  const Result c = runHstsim("cwc cases/vehicle_wind_short.yaml --speeds 97.2 --method rigid --no-plot -o '" + dir.string() +
                             "' --set aerodynamics.tables.head=aero_table_to_10deg.csv");
  EXPECT_EQ(c.code, 1) << c.err;
  EXPECT_NE(c.err.find("aero_table_to_10deg.csv:12:1:"), std::string::npos) << c.err;
  const Result a = runHstsim("cwc cases/vehicle_wind_short.yaml --speeds 97.2 --wind-angles 360 --method rigid --no-plot -o '" + dir.string() + "'");
  EXPECT_EQ(a.code, 1) << a.err;
  EXPECT_NE(a.err.find("[0, 360)"), std::string::npos) << a.err;
}

// Issue 16: the car with its flexible carbody under the crosswind
// (cases/crosswind/crosswind_flexible_car_350kmh.yaml, shortened to 0.6 s with the load ramped in
// over 0.3 s, so that the kill falls inside the ramp and the modes carry the line load): kill -9
// at step 350 (between the checkpoints at 0.2 s and 0.4 s) and a restart give bitwise the same
// results (the aerodynamic slot's modal loads are in the car's checkpoint).
TEST(Cli, FlexibleCarbodyUnderCrosswindRestartsBitwiseAfterKill9) {
  const std::string kase = "../../cases/crosswind/crosswind_flexible_car_350kmh.yaml";
  const std::string set = " --set simulation.duration=0.6 --set checkpoint.interval=0.2 --set aerodynamics.ramp=0.3";
  const fs::path ref = scratch("flex_wind_ref"), killed = scratch("flex_wind_kill");
  const Result rr = runHstsim("run " + kase + set + " -q -o '" + ref.string() + "'");
  ASSERT_EQ(rr.code, 0) << rr.err;
  EXPECT_EQ(runHstsim("run " + kase + set + " -q -o '" + killed.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=350").code, 137);
  const Result kr = runHstsim("restart '" + killed.string() + "' -q");
  ASSERT_EQ(kr.code, 0) << kr.err;
  expectIdenticalResults(ref / "results.h5", killed / "results.h5");
}

// Issue 16: a car under a mean crosswind with the admittance filter (its state in the
// checkpoint) restarts bitwise after kill -9 with both integrators; the report gives the car its
// EN 14067-6 crosswind criterion.
TEST(Cli, CarUnderCrosswindRestartsBitwiseAndReportsTheCrosswindCriterion) {
  const fs::path ref = expectVehicleRestartsBitwise("cases/vehicle_wind_short.yaml", "wind");
  if (ref.empty()) return;
  const Result r = runHstsim("report '" + (ref / "results.h5").string() + "' --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& cw = j["cars"][0]["crosswind"];
  ASSERT_EQ(cw["bogies"].size(), 2u);
  EXPECT_EQ(cw["limit"].get<double>(), 0.9);
  // 25 m/s from the left at 350 km/h, ramped in over 0.3 s: the windward wheels unload.
  EXPECT_GT(cw["windward_mean_unloading_max"].get<double>(), 0.2);
}

TEST(Cli, PowerSupplyEn50641LikeRegressionAndRestart) {
  // cases/power_supply/en50641_like.yaml is a REGRESSION, not an oracle (the standard's
  // reference results were not available): the values below were produced by this code when the
  // network was written (issue 17) and guard against unintended changes; 1e-6 relative leaves
  // room for round-off from other compilers only. A kill -9 between checkpoints and a restart
  // give bitwise the uninterrupted run.
  const std::string c = "'" + std::string(HSTSIM_SOURCE_DIR) + "/cases/power_supply/en50641_like.yaml'";
  const fs::path ref = scratch("ps_ref"), killed = scratch("ps_kill");
  ASSERT_EQ(runHstsim("run " + c + " -q -o '" + ref.string() + "'").code, 0);
  EXPECT_EQ(runHstsim("run " + c + " -q -o '" + killed.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=3517").code, 137);
  const Result kr = runHstsim("restart '" + killed.string() + "' -q");
  ASSERT_EQ(kr.code, 0) << kr.err;
  expectIdenticalResults(ref / "results.h5", killed / "results.h5");
  const hstsim::io::ResultsReader r(ref / "results.h5");
  const Eigen::MatrixXd t = r.read("time"), u = r.read("power_supply/pantograph_voltage"), p = r.read("power_supply/substation_active_power"),
                        at = r.read("power_supply/at_current");
  ASSERT_EQ(u.rows(), 721);
  ASSERT_EQ(u.cols(), 4);
  struct Row {
    int row;
    double u0, u2, p, at1;
  };
  for (const Row& e : {Row{100, 26645.3597416018, 25954.8106473447, 25664000.299621705, 151.6513985185},
                       Row{400, 26085.2666144492, 26208.4552932553, 18591820.703423075, 401.4015825801},
                       Row{700, 26174.5066700386, 27375.8417850778, 9307481.749476196, 2.7289255142}}) {
    EXPECT_DOUBLE_EQ(t(e.row, 0), e.row * 1.0);
    EXPECT_NEAR(u(e.row, 0), e.u0, 1e-6 * e.u0) << e.row;
    EXPECT_NEAR(u(e.row, 2), e.u2, 1e-6 * e.u2) << e.row;
    EXPECT_NEAR(p(e.row, 0), e.p, 1e-6 * e.p) << e.row;
    EXPECT_NEAR(at(e.row, 0), e.at1, 1e-6 * std::max(e.at1, 100.0)) << e.row;
  }
  // The report: every pantograph's voltage range, the substation's energy (trapezoidal rule over
  // the 1 s rows: between 720 s times the smallest and the largest power).
  const Result rep = runHstsim("report '" + ref.string() + "' --json");
  ASSERT_EQ(rep.code, 0) << rep.err;
  const auto j = nlohmann::json::parse(rep.out);
  ASSERT_EQ(j["power_supply"]["pantographs"].size(), 4u);
  EXPECT_DOUBLE_EQ(j["power_supply"]["pantographs"][0]["min_voltage_V"].get<double>(), u.col(0).minCoeff());
  const double energy = j["power_supply"]["substations"][0]["energy_J"].get<double>();
  EXPECT_GT(energy, 720.0 * p.col(0).minCoeff());
  EXPECT_LT(energy, 720.0 * p.col(0).maxCoeff());
}

// Issue 17, the electro-mechanical loop (coupling/traction_power): the 8-car EMU's drives on the
// 2x25 kV network of cases/traction/traction_start_on_network.yaml, started from rest 300 m
// before the neutral section, output every macro step (0.1 s = one network solve).
//  - The voltage the drives hold after step k is the network's solve of step k − 1 (one exchange
//    late, by design), and the network's load at step k is the power the train drew at the end
//    of step k − 1: both bitwise, where the network did not limit the load.
//  - In the neutral section a pantograph does not collect: the network sees no load there, and
//    once both pantographs are in it and the DC link's hold-up (≈ 46 ms) is spent, the tractive
//    effort falls below 5 % of its value before the section and the train decelerates.
//  - kill -9 between checkpoints and a restart give the uninterrupted run bitwise.
TEST(Cli, TractionDrivesOnThePowerSupplyLoopAndRestartBitwise) {
  const std::string set = " --set longitudinal_train.lead_chainage=29700 --set simulation.duration=60 --set output.interval=0.1";
  const fs::path ref = scratch("traction_network_ref"), killed = scratch("traction_network_kill");
  const std::string c = "../../cases/traction/traction_start_on_network.yaml";
  ASSERT_EQ(runHstsim("run " + c + set + " -q -o '" + ref.string() + "'").code, 0);
  EXPECT_EQ(runHstsim("run " + c + set + " -q -o '" + killed.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=333").code, 137);
  const Result kr = runHstsim("restart '" + killed.string() + "' -q");
  ASSERT_EQ(kr.code, 0) << kr.err;
  expectIdenticalResults(ref / "results.h5", killed / "results.h5");

  const hstsim::io::ResultsReader r(ref / "results.h5");
  const Eigen::MatrixXd u_train = r.read("longitudinal_train/traction/pantograph_voltage");
  const Eigen::MatrixXd p_train = r.read("longitudinal_train/traction/pantograph_power");
  const Eigen::MatrixXd u_net = r.read("power_supply/pantograph_voltage");
  const Eigen::MatrixXd p_net = r.read("power_supply/pantograph_power");
  const Eigen::MatrixXd x_net = r.read("power_supply/pantograph_chainage");
  const Eigen::MatrixXd limit = r.read("power_supply/limitation");
  const Eigen::MatrixXd train = r.read("longitudinal_train/traction/train");  // column 0: tractive effort
  const Eigen::MatrixXd accel = r.read("longitudinal_train/car_acceleration");
  ASSERT_EQ(u_net.cols(), 4);  // the prescribed train's two pantographs, then the EMU's two
  // Either of the EMU's pantographs in the neutral section at row k (the demand is then split
  // over the collecting one, so the exchange at k sees other flags than the state at k − 1).
  auto inNeutral = [&](Eigen::Index k) {
    for (Eigen::Index j = 2; j < 4; ++j)
      if (x_net(k, j) >= 29950.0 && x_net(k, j) <= 30050.0) return true;
    return false;
  };
  int checked = 0, inside = 0, coasting = 0;
  double effort_before = 0;
  for (Eigen::Index k = 2; k < u_train.rows(); ++k)
    for (Eigen::Index j = 0; j < 2; ++j) {
      EXPECT_EQ(u_train(k, j), u_net(k - 1, 2 + j)) << "row " << k;
      const double x = x_net(k, 2 + j);
      if (x >= 29950.0 && x <= 30050.0) {
        ++inside;
        EXPECT_EQ(p_net(k, 2 + j), 0.0) << "row " << k << ": a pantograph in the neutral section draws nothing";
      } else if (limit(k, 2 + j) == 1.0 && !inNeutral(k) && !inNeutral(k - 1)) {
        // The network reports Re(U·I*) of its Newton solution, which meets the demand to the
        // solver's tolerance (1e-9 of U_n on the voltages; 1e-8 of the demand on the power).
        EXPECT_NEAR(p_net(k, 2 + j), p_train(k - 1, j), 1e-8 * std::abs(p_train(k - 1, j)) + 1e-6) << "row " << k;
        ++checked;
      }
    }
  for (Eigen::Index k = 1; k < x_net.rows(); ++k) {
    const bool both_in = x_net(k, 2) >= 29950.0 && x_net(k, 2) <= 30050.0 && x_net(k, 3) >= 29950.0 && x_net(k, 3) <= 30050.0;
    const bool both_in_before = x_net(k - 1, 2) >= 29950.0 && x_net(k - 1, 3) >= 29950.0 && x_net(k - 1, 2) <= 30050.0 && x_net(k - 1, 3) <= 30050.0;
    if (x_net(k, 3) < 29950.0 && x_net(k, 2) < 29950.0) effort_before = train(k, 0);
    if (both_in && both_in_before) {  // at least one solve (0.1 s ≫ the 46 ms hold-up) after both entered
      ++coasting;
      EXPECT_LT(train(k, 0), 0.05 * effort_before) << "row " << k;
      EXPECT_LT(accel(k, 0), 0.0) << "row " << k;
    }
  }
  EXPECT_GT(checked, 500);
  EXPECT_GT(inside, 4);
  EXPECT_GT(coasting, 2) << "the run must carry both pantographs through the neutral section";
  EXPECT_GT(effort_before, 1e5);
}
