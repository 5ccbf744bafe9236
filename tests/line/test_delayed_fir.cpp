// The online equivalent of the report's zero-phase low-passes (subsystems/line/delayed_fir.hpp):
// its gain against the Butterworth closed form, its output against filtfilt away from the ends,
// its ends, and a checkpoint mid-stream.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "hstsim/core/signal.hpp"
#include "subsystems/line/delayed_fir.hpp"

using hstsim::line::DelayedFir;
using hstsim::line::SymmetricFir;
namespace sig = hstsim::signal;
using std::numbers::pi;

namespace {
std::vector<double> run(const SymmetricFir& fir, const std::vector<double>& x) {
  DelayedFir d(fir, 1);
  std::vector<double> y;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double tag[1] = {static_cast<double>(i)};
    if (d.push(x[i], tag)) {
      EXPECT_EQ(d.tags()[0], static_cast<double>(y.size()));  // the samples come out in order, K late
      y.push_back(d.y());
    }
  }
  while (d.drain()) y.push_back(d.y());
  return y;
}
}  // namespace

// The taps are the filtfilt's impulse response: the gain of a steady sine is |H|² of the fourth
// order Butterworth, 1/(1 + r^8) with r = tan(πf/fs)/tan(πfc/fs) (the bilinear transform's
// prewarped form, signal.hpp). The tolerance: the taps cut where their |g| tail is 1e-12 of the
// whole, far below the 1e-9 asked.
TEST(DelayedFir, GainIsTheSquaredButterworthMagnitude) {
  const double fs = 1000, fc = 20;
  const SymmetricFir fir(sig::IirFilter::butterworthLowpass(4, fc, fs));
  EXPECT_GT(fir.delay(), 400u);  // the slowest pole (damping sin(π/8)) decays over ~0.5 s at 1e-12
  EXPECT_LT(fir.delay(), 800u);
  for (double f : {2.0, 10.0, 20.0, 30.0}) {
    std::vector<double> x(6000);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::sin(2 * pi * f * static_cast<double>(i) / fs);
    const std::vector<double> y = run(fir, x);
    ASSERT_EQ(y.size(), x.size());
    const double r = std::tan(pi * f / fs) / std::tan(pi * fc / fs), gain = 1.0 / (1.0 + std::pow(r, 8));
    // Zero phase: the output is the input scaled, sample by sample, away from the ends.
    for (std::size_t i = 2000; i < 4000; ++i) ASSERT_NEAR(y[i], gain * x[i], 1e-9) << f << " Hz, sample " << i;
  }
}

// Against the report's own filter (sig::lowpassZeroPhase: forward-backward with odd-reflection
// padding) on a random record: equal to 1e-9 of the signal's range more than the delay K from
// either end (what is left there is the IIR's start transient, decayed over K samples, and the
// taps' cut); within K of the ends the two extensions of the record differ (held value here,
// reflection there).
TEST(DelayedFir, EqualsTheReportsZeroPhaseFilterAwayFromTheEnds) {
  const double fs = 1000;
  std::mt19937_64 rng(19);
  std::normal_distribution<double> n(120.0, 40.0);
  std::vector<double> x(5000);
  for (double& v : x) v = n(rng);
  for (const auto& [order, fc] : {std::pair{4, 20.0}, std::pair{2, 30.0}}) {
    const SymmetricFir fir(sig::IirFilter::butterworthLowpass(order, fc, fs));
    const std::vector<double> y = run(fir, x), ref = sig::lowpassZeroPhase(x, fs, fc, order);
    const std::size_t K = fir.delay();
    for (std::size_t i = K; i + K < x.size(); ++i) ASSERT_NEAR(y[i], ref[i], 1e-9 * 240.0) << order << " " << fc << " Hz, sample " << i;
  }
}

// A constant passes unchanged (DC gain 1, the ends held), including a record shorter than K.
TEST(DelayedFir, ConstantPassesIncludingRecordsShorterThanTheDelay) {
  const SymmetricFir fir(sig::IirFilter::butterworthLowpass(4, 20.0, 1000.0));
  for (std::size_t n : {std::size_t{1}, std::size_t{7}, std::size_t{3000}}) {
    const std::vector<double> y = run(fir, std::vector<double>(n, 150.0));
    ASSERT_EQ(y.size(), n);
    for (double v : y) EXPECT_NEAR(v, 150.0, 150.0 * 1e-11);
  }
}

// Saved mid-stream and loaded into a fresh channel, the filter goes on bit for bit.
TEST(DelayedFir, CheckpointContinuesBitwise) {
  const SymmetricFir fir(sig::IirFilter::butterworthLowpass(2, 30.0, 2000.0));
  std::vector<double> x(3000);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::sin(0.01 * static_cast<double>(i)) + 0.1 * std::cos(0.7 * static_cast<double>(i));
  const std::vector<double> whole = run(fir, x);
  DelayedFir a(fir, 1);
  std::vector<double> y;
  const double tag[1] = {0};
  for (std::size_t i = 0; i < 1234; ++i)
    if (a.push(x[i], tag)) y.push_back(a.y());
  hstsim::StateArchive archive;
  a.save(archive, "f");
  DelayedFir b(fir, 1);
  b.load(archive, "f");
  for (std::size_t i = 1234; i < x.size(); ++i)
    if (b.push(x[i], tag)) y.push_back(b.y());
  while (b.drain()) y.push_back(b.y());
  ASSERT_EQ(y.size(), whole.size());
  for (std::size_t i = 0; i < y.size(); ++i) ASSERT_EQ(y[i], whole[i]) << i;
}
