// Whole lines (issue 19): the per-km statistics against the full series, the series range, a
// kill -9 and restart, the sections from a CSV table. Runs cases/line_short.yaml (4 multibody cars
// on the short test line, 10 s).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "hstsim/io/results_file.hpp"
#include "support/cli_run.hpp"

namespace fs = std::filesystem;

namespace {

using Result = hstsim::test::CliResult;

fs::path lineScratch(const std::string& name) { return hstsim::test::scratchPath("hstsim_line", name); }
Result runLineCli(const std::string& args, const std::string& env = "") {
  return hstsim::test::runCli("hstsim_line", HSTSIM_EXE, args, env, HSTSIM_APP_TEST_DIR);
}
const std::string kLine = "cases/line_short.yaml";
fs::path results(const fs::path& dir) { return dir / "results.h5"; }

std::size_t column(const std::vector<std::string>& cols, const std::string& name) {
  const auto it = std::find(cols.begin(), cols.end(), name);
  EXPECT_NE(it, cols.end()) << name;
  return static_cast<std::size_t>(it - cols.begin());
}

void expectSameTable(const fs::path& a, const fs::path& b, const std::string& path) {
  const hstsim::io::ResultsReader ra(a), rb(b);
  const Eigen::MatrixXd x = ra.read(path), y = rb.read(path);
  ASSERT_EQ(x.rows(), y.rows()) << path;
  ASSERT_EQ(x.cols(), y.cols()) << path;
  EXPECT_EQ(0, std::memcmp(x.data(), y.data(), sizeof(double) * static_cast<std::size_t>(x.size()))) << "table " << path << " differs";
}

// One run with full series shared by the tests below (≈ 5 s).
const fs::path& fullRun() {
  static const fs::path dir = [] {
    const fs::path d = lineScratch("full");
    const Result r = runLineCli("run " + kLine + " -q --overwrite -o '" + d.string() + "'");
    EXPECT_EQ(r.code, 0) << r.err;
    return d;
  }();
  return dir;
}

}  // namespace

// The per-km table against an independent pass over the full series of the same run: for every
// car and km, the rows at t >= t0 + running_evaluation.skip whose car-centre chainage lies in
// the km, the maxima over the car's wheels (wheelsets, floor points) taken here from the written
// series. The table is computed online from the same doubles, so they must be equal exactly:
// any difference is a row counted in the wrong km, a missed row or a wrong column.
TEST(Line, PerKmMaximaEqualTheMaximaOfTheFullSeries) {
  const hstsim::io::ResultsReader r(results(fullRun()));
  const Eigen::MatrixXd table = r.read("statistics/per_km");
  const std::vector<std::string> cols = r.columns("statistics/per_km");
  const Eigen::MatrixXd t = r.read("time");
  const double skip_until = t(0, 0) + 0.5;  // running_evaluation.skip (default)
  ASSERT_GE(table.rows(), 5);               // 4 cars on km 0, the lead car on km 1
  struct Q {
    const char* column;
    const char* series;
    int offset, stride;
    bool absolute;
  };
  const std::vector<Q> quantities = {{"yq_max", "derailment_coefficient", 0, 1, false},
                                     {"unloading_max", "wheel_unloading", 0, 1, false},
                                     {"h_max", "wheelset_lateral_force", 0, 1, true},
                                     {"lift_max", "wheel_lift", 0, 1, false},
                                     {"q_max", "wheel_vertical_force", 0, 1, true},
                                     {"carbody_lateral_acc_max", "carbody_acceleration", 1, 3, true},
                                     {"carbody_vertical_acc_max", "carbody_acceleration", 2, 3, true}};
  int checked = 0;
  for (Eigen::Index row = 0; row < table.rows(); ++row) {
    const int car = static_cast<int>(table(row, static_cast<Eigen::Index>(column(cols, "car"))));
    const double from = table(row, static_cast<Eigen::Index>(column(cols, "km_from"))), to = table(row, static_cast<Eigen::Index>(column(cols, "km_to")));
    const std::string p = "multibody_train/car_" + std::to_string(car + 1) + "/";
    const Eigen::MatrixXd s = r.read(p + "chainage");
    std::vector<Eigen::Index> rows;
    for (Eigen::Index i = 0; i < s.rows(); ++i)
      if (t(i, 0) >= skip_until && s(i, 0) >= from && s(i, 0) < to) rows.push_back(i);
    EXPECT_EQ(static_cast<double>(rows.size()), table(row, static_cast<Eigen::Index>(column(cols, "samples")))) << "car " << car << " km " << from;
    for (const Q& q : quantities) {
      const Eigen::MatrixXd v = r.read(p + q.series);
      double m = -std::numeric_limits<double>::infinity();
      for (Eigen::Index i : rows)
        for (Eigen::Index j = q.offset; j < v.cols(); j += q.stride) m = std::max(m, q.absolute ? std::abs(v(i, j)) : v(i, j));
      EXPECT_EQ(m, table(row, static_cast<Eigen::Index>(column(cols, q.column)))) << q.column << " car " << car << " km " << from;
      ++checked;
    }
    // The km's structure metres from the line's sections (short_line.yaml): km 0 is 700 m of
    // embankment and the viaduct's first 300 m; km 1 holds the rest of the viaduct (660 m), an
    // embankment (240 m) and the tunnel's first 100 m.
    const double embankment = table(row, static_cast<Eigen::Index>(column(cols, "embankment_m")));
    const double viaduct = table(row, static_cast<Eigen::Index>(column(cols, "viaduct_m")));
    const double tunnel = table(row, static_cast<Eigen::Index>(column(cols, "tunnel_m")));
    if (from == 0.0) {
      EXPECT_EQ(embankment, 700.0);
      EXPECT_EQ(viaduct, 300.0);
      EXPECT_EQ(tunnel, 0.0);
    }
    if (from == 1000.0) {
      EXPECT_EQ(embankment, 240.0);
      EXPECT_EQ(viaduct, 660.0);
      EXPECT_EQ(tunnel, 100.0);
    }
  }
  EXPECT_GE(checked, 5 * 7);
}

// output.series_range keeps the time series only while the lead car is in the range; the
// statistics come from every row all the same (bitwise the full run's).
TEST(Line, SeriesRangeLeavesTheStatisticsUnchanged) {
  const fs::path ranged = lineScratch("ranged");
  const Result r = runLineCli("run " + kLine + " -q --overwrite -o '" + ranged.string() + "' --set 'output.series_range=[400, 600]'");
  ASSERT_EQ(r.code, 0) << r.err;
  expectSameTable(results(fullRun()), results(ranged), "statistics/per_km");
  expectSameTable(results(fullRun()), results(ranged), "statistics/per_section");
  const hstsim::io::ResultsReader rr(results(ranged));
  const Eigen::MatrixXd lead = rr.read("multibody_train/car_1/chainage");
  ASSERT_GT(lead.rows(), 0);
  // 200 m at 97.2 m/s every 2 ms: 1029 rows (the ends within one row).
  EXPECT_NEAR(static_cast<double>(lead.rows()), 200.0 / 97.2222222222222 / 2e-3, 1.5);
  EXPECT_GE(lead.minCoeff(), 400.0);
  EXPECT_LE(lead.maxCoeff(), 600.0);
}

// kill -9 between checkpoints, then `hstsim restart`: the statistics' accumulators come back from
// the checkpoint, so the tables (and every series) are bitwise those of the uninterrupted run.
TEST(Line, StatisticsRestartBitwiseAfterKill9) {
  const fs::path killed = lineScratch("killed");
  const Result k = runLineCli("run " + kLine + " -q --overwrite -o '" + killed.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=5517");
  EXPECT_EQ(k.code, 137) << k.err;
  const Result kr = runLineCli("restart '" + killed.string() + "' -q");
  ASSERT_EQ(kr.code, 0) << kr.err;
  hstsim::test::expectIdenticalResults(results(fullRun()), results(killed));
  expectSameTable(results(fullRun()), results(killed), "statistics/per_km");
  expectSameTable(results(fullRun()), results(killed), "statistics/per_section");
  expectSameTable(results(fullRun()), results(killed), "line/irregularity");
}

// The same sections from a CSV table (cases/line_short_sections.csv, short_line.yaml's sections):
// the same irregularity along the line (each section's field and the blends) and the same
// statistics, bit for bit.
TEST(Line, SectionsFromACsvTableRunLikeTheYamlSections) {
  const fs::path csv = lineScratch("csv");
  const Result r = runLineCli("run " + kLine + " -q --overwrite -o '" + csv.string() +
                             "' --set line.sections=[] --set line.sections_table=line_short_sections.csv");
  ASSERT_EQ(r.code, 0) << r.err;
  expectSameTable(results(fullRun()), results(csv), "line/irregularity");
  expectSameTable(results(fullRun()), results(csv), "statistics/per_km");
  expectSameTable(results(fullRun()), results(csv), "statistics/per_section");
}

// The irregularity the cars ran on, as written, across the tunnel's boundaries (its own field,
// seed 7, joined to the line's by the 20 m blends): no step — the largest change between
// neighbouring samples within 10 m of a boundary is no larger than the largest inside the
// fields (a raised-cosine blend of two fields changes no faster than either, to within the
// blend's slope times their difference, ~1 mm / 20 m × 0.25 m, far below one sample's change).
TEST(Line, SectionIrregularitiesJoinWithoutSteps) {
  const hstsim::io::ResultsReader r(results(fullRun()));
  const Eigen::MatrixXd ir = r.read("line/irregularity");
  double inside = 0, boundary = 0;
  for (Eigen::Index i = 1; i < ir.rows(); ++i) {
    const double s = ir(i, 0);
    const double jump = std::abs(ir(i, 1) - ir(i - 1, 1));
    const bool near = std::abs(s - 1900.0) < 10.0 || std::abs(s - 2900.0) < 10.0;
    (near ? boundary : inside) = std::max(near ? boundary : inside, jump);
  }
  EXPECT_GT(inside, 0.0);
  EXPECT_LE(boundary, inside);
}

// One line run split into 2 pieces on 2 processes (cases/line_split_study.yaml: one car,
// 100 -> 3892 m, cut at km 2, run-in 1200 m) against the unsplit run of the same case. The first
// piece starts where the unsplit run does, so its kms (0, 1) are bitwise the unsplit run's. The
// second starts at 800 m from the car's static state: what differs is that start's transient.
// split.json compares the run-in's km 1 with the first piece's: measured 1.3 % on the carbody's
// lateral acceleration (its lower sway mode, the slowest to decay), <= 6e-4 on the wheel-rail
// indices. One km further (km 2, the second piece's first) the unsplit run is matched to 8.4e-4
// (Q), and at km 3 to 6e-8: an exponential decay by ~1e4 per km. The bound 2e-3 on the second
// piece's kms is that first km's measured residual with a margin of about 2 (a run-in shorter
// than the transient's decay would show up at once as a difference of per cent).
TEST(Line, SplitRunJoinsToTheUnsplitStatisticsAwayFromTheRunIn) {
  const fs::path split = lineScratch("split"), ref = lineScratch("split_ref");
  fs::remove_all(split);
  const Result s = runLineCli("sweep cases/line_split_study.yaml -q -j 2 -o '" + split.string() + "'");
  ASSERT_EQ(s.code, 0) << s.err;
  const Result r = runLineCli("run " + kLine + " -q --overwrite -o '" + ref.string() +
                             "' --set 'multibody_train.formation=[motor]' --set multibody_train.partitions=1 --set simulation.duration=39.0 --set checkpoint.interval=5.0");
  ASSERT_EQ(r.code, 0) << r.err;
  const hstsim::io::ResultsReader rr(results(ref));
  const Eigen::MatrixXd table = rr.read("statistics/per_km");
  const std::vector<std::string> cols = rr.columns("statistics/per_km");
  const std::size_t first_quantity = column(cols, "yq_max");
  std::ifstream csv(split / "line_statistics.csv");
  std::string text;
  std::getline(csv, text);  // header: piece, then the table's columns
  int rows = 0;
  while (std::getline(csv, text)) {
    std::vector<double> v;
    std::stringstream cells(text);
    for (std::string c; std::getline(cells, c, ',');) v.push_back(std::stod(c));
    ASSERT_EQ(v.size(), cols.size() + 1);
    const int piece = static_cast<int>(v[0]);
    Eigen::Index match = -1;
    for (Eigen::Index i = 0; i < table.rows(); ++i)
      if (table(i, 0) == v[1] && table(i, 2) == v[3]) match = i;
    ASSERT_GE(match, 0) << "km " << v[1];
    EXPECT_EQ(table(match, static_cast<Eigen::Index>(column(cols, "samples"))), v[1 + column(cols, "samples")]) << "km " << v[1];
    for (std::size_t q = first_quantity; q < cols.size(); ++q) {
      const double a = table(match, static_cast<Eigen::Index>(q)), b = v[1 + q];
      if (piece == 1) EXPECT_EQ(a, b) << cols[q] << " km " << v[1];
      else EXPECT_LE(std::abs(a - b), 2e-3 * std::abs(a)) << cols[q] << " km " << v[1];
    }
    ++rows;
  }
  EXPECT_EQ(rows, 4);  // km 0, 1 from piece 1; km 2, 3 from piece 2
  // The overlap compared and reported: km 1, run by both pieces.
  const std::string j = hstsim::test::slurp(split / "split.json");
  EXPECT_NE(j.find("\"max_relative_difference\""), std::string::npos);
  EXPECT_NE(j.find("\"km_from\": 1000.0"), std::string::npos) << j.substr(0, 2000);
}

// A track on a viaduct takes its bridge from the line's section under it (spans, first abutment,
// foundation), and a window across an abutment is refused at the track's key.
TEST(Line, TrackModelTakesItsStructureFromTheLineSections) {
  const std::string c = "../../cases/train_track_bridge/crh380a_8car_viaduct_350kmh.yaml";
  const std::string girder = "girder: ../library/bridge_cn_32m_box_girder.yaml";
  std::string spans20 = "[32";
  for (int i = 1; i < 20; ++i) spans20 += ",32";
  spans20 += "]";
  const Result ok = runLineCli("validate " + c + " --set 'line.sections=[{from: 0, to: 640, structure: viaduct, " + girder + ", spans: " + spans20 +
                              "}, {from: 640, to: 2000, structure: embankment}]'");
  ASSERT_EQ(ok.code, 0) << ok.err;
  // The case's bridge had 16 spans; the line's viaduct has 20.
  EXPECT_NE(ok.out.find("bridge:\n  spans: [32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32]"), std::string::npos) << ok.out.substr(0, 600);
  const Result cross = runLineCli("validate " + c + " --set 'line.sections=[{from: 0, to: 160, structure: viaduct, " + girder +
                                 ", spans: [32,32,32,32,32]}, {from: 160, to: 2000, structure: embankment}]'");
  EXPECT_EQ(cross.code, 1);
  EXPECT_NE(cross.err.find("crh380a_8car_viaduct_350kmh.yaml:56:3: track: the model's window 2.25 .. 453.056 m crosses the boundary at 160 m between viaduct and embankment"),
            std::string::npos)
      << cross.err;
}

// The speed profile driving a free train through its driver (traction.line_speed) and a
// section with a measured irregularity (cases/line_speed_short.yaml): kill -9 while the driver
// takes the profile's rise (1.9 s, between the checkpoints at 1.5 and 2 s), `hstsim restart`, and
// a run on 2 threads give bitwise the results of the uninterrupted 1-thread run (the driver's and
// frames' state are in the checkpoint; the profile and the measured file are input). The
// irregularity the run used equals the measured file's rails inside its section (1660 .. 1900 m,
// a blend's half away from its ends) to the round-off of v ± c/2 (1e-18 m); the train never ran
// above the profile.
TEST(Line, SpeedProfileAndMeasuredSectionRestartAndThreadsBitwise) {
  const std::string c = "cases/line_speed_short.yaml";
  const fs::path full = lineScratch("speed_full"), killed = lineScratch("speed_killed"), two = lineScratch("speed_two");
  const Result f = runLineCli("run " + c + " -q --overwrite -o '" + full.string() + "'");
  ASSERT_EQ(f.code, 0) << f.err;
  const Result k = runLineCli("run " + c + " -q --overwrite -o '" + killed.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=1900");
  EXPECT_EQ(k.code, 137) << k.err;
  const Result kr = runLineCli("restart '" + killed.string() + "' -q");
  ASSERT_EQ(kr.code, 0) << kr.err;
  hstsim::test::expectIdenticalResults(results(full), results(killed));
  const Result t = runLineCli("run " + c + " -q --overwrite --threads 2 -o '" + two.string() + "'");
  ASSERT_EQ(t.code, 0) << t.err;
  hstsim::test::expectIdenticalResults(results(full), results(two));

  const hstsim::io::ResultsReader r(results(full));
  const Eigen::MatrixXd ir = r.read("line/irregularity");  // chainage, vertical, cross level, alignment, gauge
  std::ifstream file(fs::path(HSTSIM_APP_TEST_DIR) / "../../cases/lines/measured_irregularity_1650_1910.txt");
  std::map<long, std::array<double, 4>> rails;  // by chainage in cm
  for (std::string line; std::getline(file, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    double s;
    std::array<double, 4> v;
    in >> s >> v[0] >> v[1] >> v[2] >> v[3];
    for (double& x : v) x *= 1e-3;  // # unit: mm
    rails[std::lround(s * 100)] = v;
  }
  int checked = 0;
  for (Eigen::Index i = 0; i < ir.rows(); ++i) {
    const double s = ir(i, 0);
    if (s < 1670.0 || s > 1890.0) continue;
    const auto it = rails.find(std::lround(s * 100));
    ASSERT_NE(it, rails.end()) << s;
    const double zl = ir(i, 1) + 0.5 * ir(i, 2), zr = ir(i, 1) - 0.5 * ir(i, 2), yl = ir(i, 3) + 0.5 * ir(i, 4), yr = ir(i, 3) - 0.5 * ir(i, 4);
    EXPECT_NEAR(zl, it->second[0], 1e-18) << s;
    EXPECT_NEAR(zr, it->second[1], 1e-18) << s;
    EXPECT_NEAR(yl, it->second[2], 1e-18) << s;
    EXPECT_NEAR(yr, it->second[3], 1e-18) << s;
    ++checked;
  }
  EXPECT_EQ(checked, 881);  // 1670 .. 1890 m every 0.25 m
  // The frames' speed against the permitted speed the driver computed, and it moved: 29 m/s held,
  // then the rise taken.
  const Eigen::MatrixXd fm = r.read("multibody_train/frame_motion"), ls = r.read("multibody_train/line_speed");
  ASSERT_EQ(fm.rows(), ls.rows());
  for (Eigen::Index i = 0; i < fm.rows(); ++i) EXPECT_LE(fm(i, 0), ls(i, 0)) << i;
  EXPECT_EQ(ls(0, 1), 29.0);
  EXPECT_EQ(ls(ls.rows() - 1, 1), 39.0);
  EXPECT_GT(fm(fm.rows() - 1, 3), 0.2);  // the notch after the rise
}

// The same sections from a CSV table whose measured section names its file
// (cases/line_speed_sections.csv, column irregularity_file): the same irregularity, bit for bit.
TEST(Line, MeasuredSectionFromACsvTableRunsLikeTheYamlSection) {
  const fs::path yaml = lineScratch("measured_yaml"), csv = lineScratch("measured_csv");
  const std::string c = "cases/line_speed_short.yaml";
  const Result a = runLineCli("run " + c + " -q --overwrite -o '" + yaml.string() + "' --set simulation.duration=0.05");
  ASSERT_EQ(a.code, 0) << a.err;
  const Result b = runLineCli("run " + c + " -q --overwrite -o '" + csv.string() +
                              "' --set simulation.duration=0.05 --set line.sections=[] --set line.sections_table=line_speed_sections.csv");
  ASSERT_EQ(b.code, 0) << b.err;
  expectSameTable(results(yaml), results(csv), "line/irregularity");
}
