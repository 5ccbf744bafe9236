// subsystems/line/section_statistics.hpp on its own, fed rows directly: the tension-section bins,
// Welford's σ where Σx² − n·mean² cancels, and no allocation per row.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "subsystems/line/section_statistics.hpp"

extern std::atomic<long> hstsim_test_allocations;

namespace {
// The end of the output chain: ids by declaration order, rows dropped.
class Sink final : public hstsim::OutputRecorder {
 public:
  int declare(const hstsim::SeriesSpec&) override { return next_++; }
  void record(int, std::span<const double>) override {}

 private:
  int next_ = 0;
};

struct Feed {
  Sink sink;
  hstsim::line::StructureStatistics stats;
  int force = -1, position = -1, uz = -1, az = -1;
  explicit Feed(hstsim::line::StructureStatisticsSettings s) : stats(std::move(s)) {
    stats.bind(sink);
    force = stats.declare({"pantograph/contact_force", "N", "", {"strip"}});
    position = stats.declare({"pantograph/position", "m", "", {"x"}});
    uz = stats.declare({"bridge/midspan_displacement", "m", "", {"span_1", "span_2"}});
    az = stats.declare({"bridge/midspan_acceleration", "m/s^2", "", {"span_1", "span_2"}});
  }
  void row(double t, double f, double x, double a) {
    const double fr[1] = {f}, xr[1] = {x}, u[2] = {-1e-3 * a, -2e-3 * a}, ar[2] = {a, 2 * a};
    stats.record(force, fr);
    stats.record(position, xr);
    stats.record(uz, u);
    stats.record(az, ar);
    stats.endRow(t);
  }
};

hstsim::line::StructureStatisticsSettings settings() {
  hstsim::line::StructureStatisticsSettings s;
  s.sample_rate = 1000;
  s.pantographs = {"pantograph"};
  s.tension_bounds = {0.0, 100.0, 200.0};
  s.km_first = 0, s.km_last = 200;
  s.deck = "bridge/";
  s.span_bounds = {0.0, 32.0, 64.0};
  return s;
}

double cell(const hstsim::line::StructureStatistics::Table& t, std::size_t row, const std::string& column) {
  for (std::size_t c = 0; c < t.spec.columns.size(); ++c)
    if (t.spec.columns[c] == column) return t.values[row * t.spec.columns.size() + c];
  ADD_FAILURE() << column;
  return 0;
}
}  // namespace

// A force of 1e6 N + 1 N·sin(2π·1 Hz·t), the head at 1 m/s, tension sections [1, 100) and
// [100, 199) m: 99 whole periods each, both more than the filter's delay (566 rows) from the
// record's ends (0 and 200 s), where the online FIR is the zero-phase filter. σ is then the sine's
// 1/√2 (exact for whole periods of samples) times the 20 Hz zero-phase gain at 1 Hz,
// 1/(1 + (tan(π/1000)/tan(20π/1000))^8). From the sums Σx and Σx² the variance 0.5 N² would be a
// difference of terms of 1e12 N² (rounding of order √n·eps·1e12 ≈ 3e-2 N² for n = 1e5); Welford's
// update works on the deviations: bound 1e-7 relative (the FIR's sums round at 1e6·eps·√1133 ≈
// 4e-9 N per sample).
TEST(StructureStatistics, WelfordSigmaOfASmallOscillationOnALargeMean) {
  auto s = settings();
  s.tension_bounds = {1.0, 100.0, 199.0};
  Feed feed(s);
  for (long i = 0; i < 200000; ++i) {
    const double t = 1e-3 * static_cast<double>(i);
    feed.row(t, 1e6 + std::sin(2 * std::numbers::pi * t), t, 0.0);
  }
  const auto tables = feed.stats.tables();
  const auto& sec = tables[0];
  ASSERT_EQ(sec.spec.path, "statistics/contact_per_tension_section");
  ASSERT_EQ(sec.rows, 2u);
  const double r = std::tan(std::numbers::pi / 1000.0) / std::tan(20.0 * std::numbers::pi / 1000.0);
  const double sigma = 1.0 / (1.0 + std::pow(r, 8)) / std::sqrt(2.0);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(cell(sec, k, "samples"), 99000.0);
    EXPECT_NEAR(cell(sec, k, "std"), sigma, 1e-7 * sigma) << k;
    EXPECT_NEAR(cell(sec, k, "mean"), 1e6, 1e-5) << k;  // the taps' sum is 1 to 1e-12: 1e-6 N at 1e6 N, x10 for rounding
  }
}

// Bins: [0, 100) and [100, 200); a head beyond the last bound counts in none; loss of contact
// counts the raw rows with F <= 0.
TEST(StructureStatistics, TensionSectionBinsAndLossOfContact) {
  Feed feed(settings());
  for (long i = 0; i < 3000; ++i) {
    const double x = 0.1 * static_cast<double>(i);                 // 0 … 299.9 m
    const double f = (i % 100 == 0) ? -1.0 : 100.0;                // every 100th row out of contact
    feed.row(1e-3 * static_cast<double>(i), f, x, 0.0);
  }
  const auto tables = feed.stats.tables();
  const auto& sec = tables[0];
  ASSERT_EQ(sec.rows, 2u);
  EXPECT_EQ(cell(sec, 0, "samples"), 1000.0);
  EXPECT_EQ(cell(sec, 1, "samples"), 1000.0);
  EXPECT_DOUBLE_EQ(cell(sec, 0, "loss_of_contact_pct"), 1.0);
  EXPECT_EQ(cell(sec, 0, "from"), 0.0);
  EXPECT_EQ(cell(sec, 1, "to"), 200.0);
}

// After the first rows (the tables are read at the end, not per row), a row allocates nothing.
TEST(StructureStatistics, NoAllocationPerRow) {
  Feed feed(settings());
  for (long i = 0; i < 10; ++i) feed.row(1e-3 * static_cast<double>(i), 100.0, 0.1 * static_cast<double>(i), 0.5);
  const long before = hstsim_test_allocations.load();
  for (long i = 10; i < 5000; ++i) feed.row(1e-3 * static_cast<double>(i), 100.0 + std::sin(0.01 * static_cast<double>(i)), 0.04 * static_cast<double>(i), 0.5);
  EXPECT_EQ(hstsim_test_allocations.load() - before, 0);
}
