// The fluid–structure coupling from the command line (cases/crosswind/fsi_replay_car.yaml, a
// car driven by a replayed synthetic crosswind history): restart after kill -9 gives bitwise the
// uninterrupted run (explicit replay, and implicit Aitken iterations with the reduced-order
// model, whose state is in the checkpoint); replaying the loads a reduced-order run's fluid
// produced reproduces that run bitwise; a history that does not cover the run is bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <hdf5.h>

#include "hstsim/io/results_file.hpp"
#include "support/cli_run.hpp"

namespace {
namespace fs = std::filesystem;
using hstsim::test::expectIdenticalResults;

hstsim::test::CliResult runHstsim(const std::string& args, const std::string& env = "") {
  return hstsim::test::runCli("hstsim_fsi_cli", HSTSIM_EXE, args, env, HSTSIM_SOURCE_DIR);
}
fs::path scratch(const std::string& name) { return hstsim::test::scratchPath("hstsim_fsi_cli", name); }
const std::string kCase = "cases/crosswind/fsi_replay_car.yaml";
}  // namespace

TEST(FsiCli, ReplayedCrosswindRestartsBitwise) {
  const fs::path ref = scratch("ref"), killed = scratch("killed");
  const auto r = runHstsim("run " + kCase + " -q --threads 1 -o '" + ref.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  // kill -9 at step 1250, between the checkpoints at 1000 and 1500 (inside the gust).
  EXPECT_EQ(runHstsim("run " + kCase + " -q --threads 1 -o '" + killed.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=1250").code, 137);
  const auto kr = runHstsim("restart '" + killed.string() + "' -q");
  ASSERT_EQ(kr.code, 0) << kr.err;
  expectIdenticalResults(ref / "results.h5", killed / "results.h5");
  // The replayed loads reach the car: the fluid side's lateral force peaks at the gust's
  // plateau (the file's maximum, 49.6 kN, resampled), and the carbody moves towards +y (lee).
  const hstsim::io::ResultsReader res(ref / "results.h5");
  const Eigen::MatrixXd f = res.read("fsi/fluid_loads");
  EXPECT_NEAR(f.col(1).maxCoeff(), 49.6e3, 0.5e3);
  EXPECT_EQ(f(0, 1), 0.0);  // before the gust
}

TEST(FsiCli, ImplicitReducedOrderRestartsBitwiseAndConverges) {
  const std::string set = " --set fsi.fluid=reduced_order --set fsi.coupling.scheme=implicit --set simulation.duration=1.0";
  const fs::path ref = scratch("imp_ref"), killed = scratch("imp_killed");
  const auto r = runHstsim("run " + kCase + set + " -q --threads 1 -o '" + ref.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(runHstsim("run " + kCase + set + " -q --threads 1 -o '" + killed.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=750").code, 137);
  const auto kr = runHstsim("restart '" + killed.string() + "' -q");
  ASSERT_EQ(kr.code, 0) << kr.err;
  expectIdenticalResults(ref / "results.h5", killed / "results.h5");
  const hstsim::io::ResultsReader res(ref / "results.h5");
  const Eigen::MatrixXd it = res.read("fsi/iterations");
  // Every window converged to the case's tolerance 1e-8 (on_max_iterations: error would have
  // ended the run otherwise) in at least one iteration.
  EXPECT_GE(it.col(0).minCoeff(), 1.0);
  EXPECT_LE(it.col(1).maxCoeff(), 1e-8);
}

TEST(FsiCli, ReplayOfAReducedOrderRunsLoadsReproducesItBitwise) {
  // The reduced-order model's loads depend on the car's motion (aerodynamic damping); exported
  // at the exchange instants (%.17g: the doubles round-trip exactly) and replayed, the car gets
  // the same loads through the same predictor: every dataset is bitwise the same.
  const std::string common = " -q --threads 1 --set simulation.duration=1.0 --set output.interval=1.0e-3";
  const fs::path rom = scratch("rom"), rep = scratch("rep");
  const auto r = runHstsim("run " + kCase + common + " --set fsi.fluid=reduced_order -o '" + rom.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const hstsim::io::ResultsReader res(rom / "results.h5");
  const Eigen::MatrixXd t = res.read("time"), f = res.read("fsi/fluid_loads");
  // Row 0 is written at t0 (f_0), row i ≥ 1 after step i − 1 at t_i, when the fluid's newest
  // load is the one exchanged at that step's start, f_{i−1}: the sample f_k at t_k is in row
  // k + 1, its time in row k. The last row's time (the run's end) closes the span.
  const fs::path csv = scratch("rom_loads.csv");
  {
    std::FILE* out = std::fopen(csv.c_str(), "w");
    ASSERT_NE(out, nullptr);
    std::fprintf(out, "# loads of a reduced-order run, exported by test_fsi_cli\nt,Fx,Fy,Fz,Mx,My,Mz\n");
    for (Eigen::Index i = 0; i < f.rows(); ++i) {
      const Eigen::Index row = std::min<Eigen::Index>(i + 1, f.rows() - 1);
      std::fprintf(out, "%.17g", t(i, 0));
      for (int j = 0; j < 6; ++j) std::fprintf(out, ",%.17g", f(row, j));
      std::fprintf(out, "\n");
    }
    std::fclose(out);
  }
  const auto p = runHstsim("run " + kCase + common + " --set fsi.fluid=replay --set fsi.file='" + csv.string() + "' -o '" + rep.string() + "'");
  ASSERT_EQ(p.code, 0) << p.err;
  expectIdenticalResults(rom / "results.h5", rep / "results.h5");
}

TEST(FsiCli, AForceHistoryThatDoesNotCoverTheRunIsBadInput) {
  // The synthetic file covers 0 … 2.5 s: a 3 s run ends after its last sample (line 1256).
  const auto r = runHstsim("validate " + kCase + " --set simulation.duration=3.0");
  EXPECT_EQ(r.code, 0) << "validate checks the schema only; the run's model check reads the file";
  const fs::path dir = scratch("short_file");
  const auto run = runHstsim("run " + kCase + " -q --set simulation.duration=3.0 -o '" + dir.string() + "'");
  EXPECT_EQ(run.code, 1) << run.err;
  EXPECT_NE(run.err.find("fsi_crosswind_forces.csv:1256:1: fsi.file: the force history ends at t = 2.5"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(dir)) << "bad input writes nothing";
  // A history that starts after the run's start: reported at its first sample (line 2).
  const fs::path late_csv = scratch("late.csv");
  {
    std::FILE* out = std::fopen(late_csv.c_str(), "w");
    ASSERT_NE(out, nullptr);
    std::fprintf(out, "t,Fx,Fy,Fz,Mx,My,Mz\n0.1,0,0,0,0,0,0\n3.0,0,0,0,0,0,0\n");
    std::fclose(out);
  }
  const auto late = runHstsim("run " + kCase + " -q --set fsi.file='" + late_csv.string() + "' -o '" + dir.string() + "'");
  EXPECT_EQ(late.code, 1);
  EXPECT_NE(late.err.find("late.csv:2:1: fsi.file: the force history starts at t = 0.1"), std::string::npos) << late.err;
  // A malformed number: its line and column.
  {
    std::FILE* out = std::fopen(late_csv.c_str(), "w");
    ASSERT_NE(out, nullptr);
    std::fprintf(out, "t,Fx,Fy,Fz,Mx,My,Mz\n0,0,0,0,0,0,0\n3.0,0,1e3x,0,0,0,0\n");
    std::fclose(out);
  }
  const auto bad = runHstsim("run " + kCase + " -q --set fsi.file='" + late_csv.string() + "' -o '" + dir.string() + "'");
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("late.csv:3:7: expected a number in column 3, got '1e3x'"), std::string::npos) << bad.err;
}

namespace {
// Writes datasets of doubles (rank 1 for cols == 0, else rows x cols) into a new HDF5 file.
void writeH5(const fs::path& file, const std::vector<std::pair<std::string, std::pair<std::vector<double>, hsize_t>>>& sets) {
  const hid_t f = H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  for (const auto& [name, data] : sets) {
    const auto& [v, cols] = data;
    const hsize_t dims[2] = {cols ? v.size() / cols : v.size(), cols};
    const hid_t s = H5Screate_simple(cols ? 2 : 1, dims, nullptr);
    const hid_t d = H5Dcreate2(f, name.c_str(), H5T_NATIVE_DOUBLE, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    H5Dclose(d);
    H5Sclose(s);
  }
  H5Fclose(f);
}
}  // namespace

TEST(FsiCli, AnHdf5HistoryGivesTheCsvRunBitwise) {
  // The synthetic CSV's numbers (printed with %.17g: exact doubles) written as /time and /car_0:
  // the same loads, so every dataset of the run is the same.
  std::ifstream in(std::string(HSTSIM_SOURCE_DIR) + "/cases/crosswind/fsi_crosswind_forces.csv");
  std::vector<double> t, loads;
  std::string line;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      header = true;
      continue;
    }
    std::stringstream ss(line);
    std::string cell;
    for (int c = 0; std::getline(ss, cell, ','); ++c) (c == 0 ? t : loads).push_back(std::stod(cell));
  }
  ASSERT_EQ(loads.size(), 6 * t.size());
  const fs::path h5 = scratch("forces.h5");
  writeH5(h5, {{"/time", {t, 0}}, {"/car_0", {loads, 6}}});
  const std::string common = " -q --threads 1 --set simulation.duration=0.8";
  const fs::path a = scratch("csv_run"), b = scratch("h5_run");
  ASSERT_EQ(runHstsim("run " + kCase + common + " -o '" + a.string() + "'").code, 0);
  const auto r = runHstsim("run " + kCase + common + " --set fsi.file='" + h5.string() + "' -o '" + b.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  expectIdenticalResults(a / "results.h5", b / "results.h5");
  // Without /car_0: the file and the dataset.
  const fs::path bad = scratch("no_car.h5");
  writeH5(bad, {{"/time", {t, 0}}});
  const auto e = runHstsim("run " + kCase + common + " --set fsi.file='" + bad.string() + "' -o '" + scratch("bad_h5").string() + "'");
  EXPECT_EQ(e.code, 1);
  EXPECT_NE(e.err.find("no_car.h5: dataset /car_0: missing"), std::string::npos) << e.err;
  // Too short: file + dataset /time.
  const fs::path shortfile = scratch("short.h5");
  writeH5(shortfile, {{"/time", {{0.0, 0.5}, 0}}, {"/car_0", {std::vector<double>(12, 0.0), 6}}});
  const auto s = runHstsim("run " + kCase + common + " --set fsi.file='" + shortfile.string() + "' -o '" + scratch("short_h5").string() + "'");
  EXPECT_EQ(s.code, 1);
  EXPECT_NE(s.err.find("short.h5: dataset /time (last sample): fsi.file: the force history ends at t = 0.5"), std::string::npos) << s.err;
}
