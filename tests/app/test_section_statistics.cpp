// The structures' long-run statistics (issue 19, subsystems/line/section_statistics.hpp): the
// contact force per tension section against the report's evaluation of the same chainage window,
// the deck's maxima per span against the report's bridge evaluation and against the track
// structure's series under its span window, a kill -9 and restart and two threads bitwise.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hstsim/core/signal.hpp"
#include "hstsim/io/results_file.hpp"
#include "subsystems/line/delayed_fir.hpp"
#include "support/cli_run.hpp"

namespace fs = std::filesystem;

namespace {

using Result = hstsim::test::CliResult;

fs::path sectionScratch(const std::string& name) { return hstsim::test::scratchPath("hstsim_section_statistics", name); }
Result runSectionCli(const std::string& args, const std::string& env = "") {
  return hstsim::test::runCli("hstsim_section_statistics", HSTSIM_EXE, args, env, HSTSIM_APP_TEST_DIR);
}
const std::string kSections = "cases/catenary_sections_short.yaml";

Eigen::Index tableColumn(const hstsim::io::ResultsReader& r, const std::string& table, const std::string& name) {
  const std::vector<std::string> cols = r.columns(table);
  const auto it = std::find(cols.begin(), cols.end(), name);
  EXPECT_NE(it, cols.end()) << name;
  return static_cast<Eigen::Index>(it - cols.begin());
}

void expectSameStructureTable(const fs::path& a, const fs::path& b, const std::string& path) {
  const hstsim::io::ResultsReader ra(a), rb(b);
  const Eigen::MatrixXd x = ra.read(path), y = rb.read(path);
  ASSERT_EQ(x.rows(), y.rows()) << path;
  ASSERT_EQ(x.cols(), y.cols()) << path;
  EXPECT_EQ(0, std::memcmp(x.data(), y.data(), sizeof(double) * static_cast<std::size_t>(x.size()))) << "table " << path << " differs";
}

// The three tension sections' run with full series, shared (≈ 8 s).
const fs::path& sectionsRun() {
  static const fs::path dir = [] {
    const fs::path d = sectionScratch("sections");
    const Result r = runSectionCli("run " + kSections + " -q --overwrite -o '" + d.string() + "'");
    EXPECT_EQ(r.code, 0) << r.err;
    return d;
  }();
  return dir;
}

}  // namespace

// Per tension section, the table against signal::evaluateContactForce — the report's evaluation
// of its `pantographs` window — over the same rows (the head's chainage in [from, to)) of the
// written series, filtered over the whole record as the report filters. Samples and the loss of
// contact (raw samples with F <= 0) are counted from the same doubles: equal exactly. The middle
// section lies more than the filter's delay (566 rows) inside the record, where the online FIR
// is the report's filtfilt to its tap cut (1e-12 of the taps' sum) and the IIR start transient
// (decayed over the delay): Fm, sigma, max and min to 1e-9 relative; Welford's mean against the
// two-pass mean adds rounding of order n·eps = 1e-12. The first and last sections reach the
// record's ends, where the report reflects the record and the table holds the end values: there
// the bound is the share of the section's rows within the delay of an end times the force range.
TEST(SectionStatistics, ContactPerTensionSectionAgreesWithTheReportsEvaluationAndLimits) {
  const hstsim::io::ResultsReader r(sectionsRun() / "results.h5");
  const std::string tab = "statistics/contact_per_tension_section";
  const Eigen::MatrixXd T = r.read(tab);
  ASSERT_EQ(T.rows(), 3);
  const Eigen::MatrixXd f = r.read("pantograph/contact_force"), x = r.read("pantograph/position"), t = r.read("time");
  std::vector<double> total(static_cast<std::size_t>(f.rows()));
  for (Eigen::Index i = 0; i < f.rows(); ++i) total[static_cast<std::size_t>(i)] = f.row(i).sum();
  const double fs = static_cast<double>(t.rows() - 1) / (t(t.rows() - 1, 0) - t(0, 0));
  const hstsim::line::SymmetricFir fir(hstsim::signal::IirFilter::butterworthLowpass(4, 20.0, fs));
  const std::size_t delay = fir.delay();
  std::vector<double> tails(delay + 2, 0.0);  // T(d) = Σ_{k>d} |g_k|
  for (std::size_t d = delay; d-- > 0;) tails[d] = tails[d + 1] + std::abs(fir.taps()[d + 1]);
  auto tail = [&](std::size_t d) { return d <= delay ? tails[d] : 0.0; };
  const double bounds[4] = {0.0, 180.0, 300.0, 420.0};  // the middle of each 2-span overlap (the case's header)
  for (Eigen::Index k = 0; k < 3; ++k) {
    EXPECT_EQ(T(k, tableColumn(r, tab, "from")), bounds[k]);
    EXPECT_EQ(T(k, tableColumn(r, tab, "to")), bounds[k + 1]);
    std::size_t first = total.size(), last = 0;
    for (Eigen::Index i = 0; i < x.rows(); ++i)
      if (x(i, 0) >= bounds[k] && x(i, 0) < bounds[k + 1]) first = std::min(first, static_cast<std::size_t>(i)), last = static_cast<std::size_t>(i) + 1;
    ASSERT_LT(first, last);
    const auto s = hstsim::signal::evaluateContactForce(total, first, last, fs, 20.0);
    const double n = static_cast<double>(last - first);
    EXPECT_EQ(T(k, tableColumn(r, tab, "samples")), n);
    EXPECT_EQ(T(k, tableColumn(r, tab, "loss_of_contact_pct")), s.loss_of_contact_pct) << "section " << k + 1;
    const bool interior = first >= delay && last + delay <= total.size();
    // Near an end the two extensions of the record (held here, reflected there) differ by at
    // most the force range per extended sample, weighted by the taps reaching past the end: the
    // filtered sample j differs by at most range·(T(j) + T(N − 1 − j)), T(d) = Σ_{k>d} |g_k|.
    // The mean then differs by at most the rows' mean of that, σ by at most its rms (|σ_a − σ_b|
    // ≤ rms(a − b)); plus 1e-9 relative for the taps' cut and rounding.
    double e1 = 0, e2 = 0;
    for (std::size_t j = first; j < last; ++j) {
      const double e = tail(j) + tail(total.size() - 1 - j);
      e1 += e, e2 += e * e;
    }
    const double range = s.max - s.min, n_rows = n;
    const double tol_mean = range * e1 / n_rows + 1e-9 * s.max, tol_std = range * std::sqrt(e2 / n_rows) + 1e-9 * s.max;
    EXPECT_EQ(interior, k == 1);
    EXPECT_NEAR(T(k, tableColumn(r, tab, "mean")), s.mean, tol_mean) << "section " << k + 1;
    EXPECT_NEAR(T(k, tableColumn(r, tab, "std")), s.std, tol_std) << "section " << k + 1;
    EXPECT_NEAR(T(k, tableColumn(r, tab, "stat_max")), s.stat_max, tol_mean + 3 * tol_std) << "section " << k + 1;
    EXPECT_NEAR(T(k, tableColumn(r, tab, "stat_min")), s.stat_min, tol_mean + 3 * tol_std) << "section " << k + 1;
    if (interior) {
      EXPECT_NEAR(T(k, tableColumn(r, tab, "max")), s.max, 1e-9 * s.max);
      EXPECT_NEAR(T(k, tableColumn(r, tab, "min")), s.min, 1e-9 * s.max);
    }
    std::printf("section %d [%g, %g) m, %s: mean %.9g (report %.9g), std %.9g (report %.9g), max %.9g (report %.9g), min %.9g (report %.9g), bound %.3g N (mean), %.3g N (std)\n",
                static_cast<int>(k + 1), bounds[k], bounds[k + 1], interior ? "interior" : "at a record end", T(k, tableColumn(r, tab, "mean")), s.mean,
                T(k, tableColumn(r, tab, "std")), s.std, T(k, tableColumn(r, tab, "max")), s.max, T(k, tableColumn(r, tab, "min")), s.min, tol_mean, tol_std);
  }
  // One km bin holds the whole record: its samples are every row.
  const Eigen::MatrixXd km = r.read("statistics/contact_per_km");
  ASSERT_EQ(km.rows(), 1);
  EXPECT_EQ(km(0, tableColumn(r, "statistics/contact_per_km", "samples")), static_cast<double>(total.size()));

  // The report gives the tables with the EN 50367 limit at the pantograph's speed (300 km/h:
  // 0.00097·300² + 70 = 157.3 N) and names the worst tension section (the smallest Fm − 3σ).
  const Result rep = runSectionCli("report '" + (sectionsRun() / "results.h5").string() + "' --json");
  ASSERT_EQ(rep.code, 0) << rep.err;
  const auto j = nlohmann::json::parse(rep.out);
  const auto& ss = j.at("structure_statistics");
  const auto& rows = ss.at("contact_per_tension_section");
  ASSERT_EQ(rows.size(), 3u);
  double worst = 1e300;
  for (const auto& row : rows) {
    EXPECT_NEAR(row.at("en50367_mean_limit").get<double>(), 0.00097 * 300.0 * 300.0 + 70.0, 1e-9);
    EXPECT_EQ(row.at("stat_min_ok").get<bool>(), row.at("stat_min").get<double>() > 0);
    worst = std::min(worst, row.at("stat_min").get<double>());
  }
  EXPECT_EQ(ss.at("worst_tension_section").at("stat_min").get<double>(), worst);
}

// kill -9 between checkpoints (1 s apart) and `hstsim restart`: the accumulators and the filter's
// ring come back from the checkpoint, so the tables are bitwise the uninterrupted run's; so are
// they on two threads (the catenary's sections then advance side by side).
TEST(SectionStatistics, TablesBitwiseAfterKill9AndRestartAndOnTwoThreads) {
  const fs::path killed = sectionScratch("killed");
  const Result k = runSectionCli("run " + kSections + " -q --overwrite -o '" + killed.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=2500");
  EXPECT_EQ(k.code, 137) << k.err;
  const Result kr = runSectionCli("restart '" + killed.string() + "' -q");
  ASSERT_EQ(kr.code, 0) << kr.err;
  const fs::path two = sectionScratch("two_threads");
  const Result t2 = runSectionCli("run " + kSections + " -q --overwrite --threads 2 -o '" + two.string() + "'");
  ASSERT_EQ(t2.code, 0) << t2.err;
  for (const fs::path& other : {killed, two})
    for (const char* tab : {"statistics/contact_per_tension_section", "statistics/contact_per_km"})
      expectSameStructureTable(sectionsRun() / "results.h5", other / "results.h5", tab);
}

// The moving-load deck (cases/quickstart.yaml, ten spans): per span the table against the
// report's `bridge.spans`. Deflection and raw acceleration are maxima of the same doubles: equal
// exactly, and so are the bearings' largest forces per span. The 30 Hz acceleration is the report's filter run online: the deck starts at rest and
// ends in free vibration, so the record's ends carry little; bound 1e-9 relative (the taps' cut).
TEST(SectionStatistics, DeckPerSpanAgreesWithTheReportsBridgeEvaluation) {
  const fs::path d = sectionScratch("quickstart");
  const Result run = runSectionCli("run ../../cases/quickstart.yaml -q --overwrite -o '" + d.string() + "'");
  ASSERT_EQ(run.code, 0) << run.err;
  const Result rep = runSectionCli("report '" + (d / "results.h5").string() + "' --json");
  ASSERT_EQ(rep.code, 0) << rep.err;
  const auto j = nlohmann::json::parse(rep.out);
  const auto& spans = j.at("bridge").at("spans");
  const auto& table = j.at("structure_statistics").at("per_span");
  const Eigen::MatrixXd bearings = hstsim::io::ResultsReader(d / "results.h5").read("bridge/bearing_force");
  ASSERT_EQ(bearings.cols(), 20);
  ASSERT_EQ(spans.size(), 10u);
  ASSERT_EQ(table.size(), 10u);
  for (std::size_t s = 0; s < 10; ++s) {
    const auto &a = spans[s], &b = table[s];
    EXPECT_EQ(b.at("from").get<double>(), 32.0 * static_cast<double>(s));
    EXPECT_EQ(a.at("max_deflection_m").get<double>(), std::max(0.0, b.at("deflection_max").get<double>())) << s;
    EXPECT_EQ(a.at("max_uplift_m").get<double>(), std::max(0.0, b.at("uplift_max").get<double>())) << s;
    EXPECT_EQ(a.at("max_acceleration_m_s2").get<double>(), b.at("acc_max").get<double>()) << s;
    const double af = a.at("max_acceleration_30hz_m_s2").get<double>();
    EXPECT_NEAR(b.at("acc_filtered_max").get<double>(), af, 1e-9 * af) << s;
    EXPECT_TRUE(b.at("acc_ok").get<bool>());
    // Simply supported spans: bearings 2s and 2s + 1 (columns in chainage order) are the span's.
    EXPECT_EQ(b.at("bearing_force_max").get<double>(), bearings.middleCols(static_cast<Eigen::Index>(2 * s), 2).cwiseAbs().maxCoeff()) << s;
  }
  EXPECT_EQ(j.at("structure_statistics").at("worst_span").at("limit").get<double>(), 5.0);
}

// The track structure's girders under a sliding span window (cases/track_viaduct_sliding.yaml:
// spans 1-5, then 2-6): a span's statistics gather over the rows while it lies inside the
// recorded span_window, from its midspan displacement; the acceleration is the central second
// difference of those rows (computed here the same way: equal to round-off, 1e-12 relative).
// Restarted after a kill -9 and on two threads, the table is bitwise the same.
TEST(SectionStatistics, SpanStatisticsGatherWhileTheSpanIsModelledRestartAndThreads) {
  const fs::path d = sectionScratch("track_sliding");
  const Result run = runSectionCli("run cases/track_viaduct_sliding.yaml -q --overwrite -o '" + d.string() + "'");
  ASSERT_EQ(run.code, 0) << run.err;
  const hstsim::io::ResultsReader r(d / "results.h5");
  const std::string tab = "statistics/per_span";
  const Eigen::MatrixXd T = r.read(tab), u = r.read("track_structure/midspan_displacement"), w = r.read("track_structure/span_window");
  const Eigen::MatrixXd t = r.read("time");
  const double dt = 1.0 / 2000.0;  // output.interval 0.5 ms
  ASSERT_GE(T.rows(), 6);          // spans 1-6 were modelled at some time
  for (Eigen::Index row = 0; row < T.rows(); ++row) {
    const auto s = static_cast<Eigen::Index>(T(row, tableColumn(r, tab, "span"))) - 1;
    const double from = T(row, tableColumn(r, tab, "from")), to = T(row, tableColumn(r, tab, "to"));
    double samples = 0, down = -1e300, acc = 0;
    int run_rows = 0;
    for (Eigen::Index i = 0; i < u.rows(); ++i) {
      if (!(from >= w(i, 0) - 1e-6 && to <= w(i, 1) + 1e-6)) {
        run_rows = 0;
        continue;
      }
      samples += 1, down = std::max(down, -u(i, s));
      if (++run_rows >= 3) acc = std::max(acc, std::abs((u(i, s) - 2.0 * u(i - 1, s) + u(i - 2, s)) / (dt * dt)));
    }
    EXPECT_EQ(T(row, tableColumn(r, tab, "samples")), samples) << "span " << s + 1;
    EXPECT_EQ(T(row, tableColumn(r, tab, "deflection_max")), down) << "span " << s + 1;
    EXPECT_NEAR(T(row, tableColumn(r, tab, "acc_max")), acc, 1e-12 * acc) << "span " << s + 1;
    // The low-passed acceleration is a weighted mean of the raw one (taps summing to 1, nearly
    // all positive): not above it by more than the negative lobes allow.
    EXPECT_LE(T(row, tableColumn(r, tab, "acc_filtered_max")), 1.1 * acc) << "span " << s + 1;
  }
  // The first span left the window and the sixth entered it: both have fewer rows than span 3.
  EXPECT_LT(T(0, tableColumn(r, tab, "samples")), T(2, tableColumn(r, tab, "samples")));
  EXPECT_LT(T(5, tableColumn(r, tab, "samples")), T(2, tableColumn(r, tab, "samples")));
  EXPECT_EQ(T(2, tableColumn(r, tab, "samples")), static_cast<double>(t.rows()));

  // kill -9 at step 1500 (after the window's move at 0.13 s; checkpoints every 25 ms: the filter
  // rings of the spans modelled then, the left span's drained) and restart; two threads: the
  // table bitwise the same.
  const fs::path killed = sectionScratch("track_sliding_killed"), two = sectionScratch("track_sliding_two_threads");
  const Result k = runSectionCli("run cases/track_viaduct_sliding.yaml -q --overwrite -o '" + killed.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=1500");
  EXPECT_EQ(k.code, 137) << k.err;
  const Result kr = runSectionCli("restart '" + killed.string() + "' -q");
  ASSERT_EQ(kr.code, 0) << kr.err;
  const Result t2 = runSectionCli("run cases/track_viaduct_sliding.yaml -q --overwrite --threads 2 -o '" + two.string() + "'");
  ASSERT_EQ(t2.code, 0) << t2.err;
  expectSameStructureTable(d / "results.h5", killed / "results.h5", tab);
  expectSameStructureTable(d / "results.h5", two / "results.h5", tab);
}
