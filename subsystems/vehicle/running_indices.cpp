#include "subsystems/vehicle/running_indices.hpp"

#include <algorithm>
#include <limits>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace hstsim::vehicle {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

struct WeightingParameters {
  double f3, f4, q4;
  bool step;  // Wb's upward step
  double f5 = 0, q5 = 0, f6 = 0, q6 = 0, k = 1;
};

// EN 12299 / ISO 2631 weightings [recall]; band limits f1 = 0.4 Hz, f2 = 100 Hz, Q1 = 1/√2 for
// all. Wb as BS 6841 / ISO 2631-4 define it (the same values in a public BS 6841
// implementation); one public EN 12299 implementation has Q4 = 0.63, Q5 = Q6 = 0.8 instead,
// which differs by up to 13 % at 10–20 Hz — not settled without the standard's table.
WeightingParameters parameters(ComfortWeighting w) {
  switch (w) {
    case ComfortWeighting::kWb: return {16.0, 16.0, 0.55, true, 2.5, 0.9, 4.0, 0.95, 0.4};
    case ComfortWeighting::kWc: return {8.0, 8.0, 0.63, false};
    case ComfortWeighting::kWd: return {2.0, 2.0, 0.63, false};
  }
  throw std::invalid_argument("unknown comfort weighting");
}

constexpr double kBandLow = 0.4, kBandHigh = 100.0;

void requireSameLength(std::span<const double> a, std::span<const double> b, const char* what) {
  if (a.size() != b.size())
    throw std::invalid_argument(std::string(what) + ": the series have different lengths (" + std::to_string(a.size()) +
                                " and " + std::to_string(b.size()) + " samples)");
}

double maxAbs(std::span<const double> x) {
  double m = 0.0;
  for (double v : x) m = std::max(m, std::abs(v));
  return m;
}

}  // namespace

std::vector<signal::AnalogSection> comfortWeightingSections(ComfortWeighting w) {
  const WeightingParameters p = parameters(w);
  const double q1 = 1.0 / std::numbers::sqrt2;
  const double w1 = kTwoPi * kBandLow, w2 = kTwoPi * kBandHigh, w3 = kTwoPi * p.f3, w4 = kTwoPi * p.f4;
  std::vector<signal::AnalogSection> s;
  s.push_back({1.0, 0.0, 0.0, 1.0, w1 / q1, w1 * w1});             // high-pass s²/(s² + ω1 s/Q1 + ω1²)
  s.push_back({0.0, 0.0, w2 * w2, 1.0, w2 / q1, w2 * w2});         // low-pass ω2²/(s² + ω2 s/Q1 + ω2²)
  s.push_back({0.0, w4 * w4 / w3, w4 * w4, 1.0, w4 / p.q4, w4 * w4});  // a–v transition (ω4²/ω3)(s + ω3)/(…)
  if (p.step) {
    const double w5 = kTwoPi * p.f5, w6 = kTwoPi * p.f6;
    s.push_back({p.k / (w5 * w5), p.k / (p.q5 * w5), p.k, 1.0 / (w6 * w6), 1.0 / (p.q6 * w6), 1.0});  // upward step
  }
  return s;
}

double comfortWeightingGain(ComfortWeighting w, double f_hz) {
  std::complex<double> h = 1.0;
  for (const signal::AnalogSection& s : comfortWeightingSections(w)) h *= s.response(f_hz);
  return std::abs(h);
}

signal::IirFilter comfortWeightingFilter(ComfortWeighting w, double sample_rate) {
  if (!(sample_rate >= 100.0))
    throw std::invalid_argument("comfort weighting: the sample rate must be at least 100 Hz (got " + std::to_string(sample_rate) +
                                " Hz); the weightings reach to 100 Hz");
  const std::vector<signal::AnalogSection> s = comfortWeightingSections(w);
  return signal::IirFilter::fromAnalog(s, sample_rate, kBandLow);
}

MeanComfort meanComfortNmv(std::span<const double> ax, std::span<const double> ay, std::span<const double> az,
                           double sample_rate, double settle_s) {
  requireSameLength(ax, ay, "meanComfortNmv");
  requireSameLength(ax, az, "meanComfortNmv");
  std::size_t block = static_cast<std::size_t>(std::lround(5.0 * sample_rate));
  const std::size_t skip = static_cast<std::size_t>(std::lround(std::max(0.0, settle_s) * sample_rate));
  if (ax.size() <= skip)
    throw std::invalid_argument("meanComfortNmv: nothing of the record (" + std::to_string(ax.size() / sample_rate) +
                                " s) remains after the " + std::to_string(settle_s) + " s settling time");
  const bool short_record = ax.size() < skip + block;
  if (short_record) block = ax.size() - skip;  // one shortened block: an indication, not the standard
  const std::size_t blocks = (ax.size() - skip) / block;
  auto p95 = [&](std::span<const double> a, ComfortWeighting w) {
    std::vector<double> weighted(a.size());
    comfortWeightingFilter(w, sample_rate).filter(a, weighted);
    std::vector<double> rms(blocks);
    for (std::size_t b = 0; b < blocks; ++b) {
      double s = 0.0;
      for (std::size_t i = skip + b * block; i < skip + (b + 1) * block; ++i) s += weighted[i] * weighted[i];
      rms[b] = std::sqrt(s / static_cast<double>(block));
    }
    return signal::percentile(rms, 95.0);
  };
  MeanComfort m;
  m.blocks = short_record ? 0 : blocks;
  m.a_x_p95 = p95(ax, ComfortWeighting::kWd);
  m.a_y_p95 = p95(ay, ComfortWeighting::kWd);
  m.a_z_p95 = p95(az, ComfortWeighting::kWb);
  m.n_mv = 6.0 * std::sqrt(m.a_x_p95 * m.a_x_p95 + m.a_y_p95 * m.a_y_p95 + m.a_z_p95 * m.a_z_p95);
  return m;
}

double sperlingWeighting(SperlingDirection d, double f) {
  const double lateral = 0.737 * std::sqrt((1.911 * f * f + std::pow(0.25 * f * f, 2)) /
                                           (std::pow(1.0 - 0.277 * f * f, 2) + std::pow(1.563 * f - 0.0368 * f * f * f, 2)));
  return d == SperlingDirection::kLateral ? lateral : lateral / 1.25;
}

double sperlingSingleFrequency(SperlingDirection d, double amplitude_cm_s2, double f) {
  if (!(f > 0.0)) throw std::invalid_argument("sperlingSingleFrequency: the frequency must be positive");
  double correction;
  if (d == SperlingDirection::kVertical)
    correction = f < 5.9 ? 0.325 * f * f : (f < 20.0 ? 400.0 / (f * f) : 1.0);
  else
    correction = f < 5.4 ? 0.8 * f * f : (f < 26.0 ? 650.0 / (f * f) : 1.0);
  return 0.896 * std::pow(std::pow(amplitude_cm_s2, 3) * correction / f, 0.1);
}

double sperlingIndex(SperlingDirection d, std::span<const double> a, double sample_rate) {
  const std::size_t segment = std::min(a.size(), static_cast<std::size_t>(std::lround(5.0 * sample_rate)));
  const signal::PowerSpectrum g = signal::welchPsd(a, sample_rate, segment);
  double integral = 0.0;
  for (std::size_t k = 0; k < g.psd.size(); ++k) {
    const double f = g.frequency_hz[k];
    if (f < 0.5 || f > 40.0) continue;
    const double b = sperlingWeighting(d, f);
    integral += b * b * g.psd[k] * 1e4 * g.resolution_hz;  // (m/s²)² → (cm/s²)²
  }
  return std::pow(2.0 * integral, 0.15);
}

std::vector<double> derailmentQuotient(std::span<const double> y, std::span<const double> q, int side) {
  requireSameLength(y, q, "derailmentQuotient");
  std::vector<double> out(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) out[i] = derailmentQuotientAt(y[i], q[i], side);
  return out;
}

std::vector<double> slidingMean(std::span<const double> x, std::size_t window) {
  if (window == 0) throw std::invalid_argument("slidingMean: the window must hold at least one sample");
  if (window > x.size()) return {};
  std::vector<double> out(x.size() - window + 1);
  double sum = 0.0, c = 0.0;  // Kahan: the running sum adds and removes every sample once
  auto add = [&](double v) {
    const double y = v - c;
    const double t = sum + y;
    c = (t - sum) - y;
    sum = t;
  };
  for (std::size_t i = 0; i < x.size(); ++i) {
    add(x[i]);
    if (i >= window) add(-x[i - window]);
    if (i + 1 >= window) out[i + 1 - window] = sum / static_cast<double>(window);
  }
  return out;
}

SlidingRmsStability slidingRmsStability(std::span<const double> x, double sample_rate, std::size_t window, double f0, double f_min,
                                        double f_max) {
  if (x.size() < 16) throw std::invalid_argument("slidingRmsStability: needs at least 16 samples");
  if (!(sample_rate > 0.0) || window == 0) throw std::invalid_argument("slidingRmsStability: needs a sample rate > 0 and a window");
  SlidingRmsStability r;
  if (f0 > 0.0) {
    r.frequency = f0;
  } else {
    const std::size_t segment = std::min(x.size(), static_cast<std::size_t>(std::lround(4.0 * sample_rate)));
    const signal::PowerSpectrum p = signal::welchPsd(x, sample_rate, segment);
    double best = -1.0;
    for (std::size_t k = 0; k < p.frequency_hz.size(); ++k)
      if (p.frequency_hz[k] >= f_min && p.frequency_hz[k] <= f_max && p.psd[k] > best) best = p.psd[k], r.frequency = p.frequency_hz[k];
    if (best < 0.0) throw std::invalid_argument("slidingRmsStability: no PSD line in [f_min, f_max] (record too short)");
  }
  const double lo = std::max(r.frequency - 2.0, 0.1 * r.frequency), hi = r.frequency + 2.0;
  if (!(hi < 0.5 * sample_rate)) throw std::invalid_argument("slidingRmsStability: f0 + 2 Hz must lie below the Nyquist frequency");
  const std::vector<double> band = signal::bandpassZeroPhase(x, sample_rate, lo, hi, 2);
  std::vector<double> square(band.size());
  for (std::size_t i = 0; i < band.size(); ++i) square[i] = band[i] * band[i];
  const std::vector<double> mean = slidingMean(square, std::min(window, square.size()));
  r.rms.resize(mean.size());
  for (std::size_t i = 0; i < mean.size(); ++i) r.rms[i] = std::sqrt(std::max(0.0, mean[i])), r.rms_max = std::max(r.rms_max, r.rms[i]);
  return r;
}

BogieStability bogieFrameStability(std::span<const double> a_lateral, double sample_rate, double limit,
                                   std::size_t cycles_required, double lowpass_hz) {
  if (a_lateral.empty()) throw std::invalid_argument("bogieFrameStability: empty acceleration series");
  if (!(limit > 0.0)) throw std::invalid_argument("bogieFrameStability: the limit must be positive");
  const std::vector<double> a = signal::lowpassZeroPhase(a_lateral, sample_rate, lowpass_hz);
  BogieStability s;
  s.peak = maxAbs(a);
  // Half-waves between sign changes; a cycle is two consecutive half-waves.
  std::size_t run = 0, best = 0;
  double half_peak = 0.0;
  auto closeHalfWave = [&]() {
    run = half_peak >= limit ? run + 1 : 0;
    best = std::max(best, run);
    half_peak = 0.0;
  };
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (i > 0 && (a[i] > 0.0) != (a[i - 1] > 0.0)) closeHalfWave();
    half_peak = std::max(half_peak, std::abs(a[i]));
  }
  closeHalfWave();
  s.max_consecutive_cycles = best / 2;
  s.unstable = s.max_consecutive_cycles >= cycles_required;
  return s;
}

namespace {
double windowAmplitude(const std::vector<double>& w, std::size_t end, std::size_t window) {
  const auto [lo, hi] = std::minmax_element(w.begin() + static_cast<long>(end - window), w.begin() + static_cast<long>(end));
  return 0.5 * (*hi - *lo);
}
}  // namespace

double rampDownCriticalSpeed(std::span<const double> speed, const std::vector<std::vector<double>>& y, std::size_t window,
                             double amplitude, std::size_t settle) {
  double last = -1.0;
  if (window == 0) return last;
  for (const auto& w : y) {
    if (w.size() != speed.size()) throw std::invalid_argument("rampDownCriticalSpeed: a wheelset's record differs in length from the speed's");
    // Window extremes by rescanning (post-processing; windows of ~1000 samples).
    for (std::size_t end = settle + window; end <= w.size(); end += window / 4 > 0 ? window / 4 : 1)
      if (windowAmplitude(w, end, window) >= amplitude) last = last < 0 ? speed[end - 1] : std::min(last, speed[end - 1]);
  }
  return last;
}

bool rampDownHuntsAtStart(const std::vector<std::vector<double>>& y, std::size_t window, double amplitude, std::size_t settle) {
  const std::size_t end = settle + window;
  if (window == 0) return false;
  for (const auto& w : y)
    if (end <= w.size() && windowAmplitude(w, end, window) >= amplitude) return true;
  return false;
}

double rampDownLimitExceededSpeed(std::span<const double> speed, const std::vector<std::vector<double>>& rms, const std::vector<double>& limits,
                                  std::size_t window, std::size_t settle) {
  if (rms.size() != limits.size()) throw std::invalid_argument("rampDownLimitExceededSpeed: one limit per signal");
  double last = -1.0;
  for (std::size_t k = 0; k < rms.size(); ++k)
    for (std::size_t i = settle; i < rms[k].size(); ++i)
      if (rms[k][i] > limits[k] && i + window - 1 < speed.size()) last = last < 0 ? speed[i + window - 1] : std::min(last, speed[i + window - 1]);
  return last;
}

std::vector<std::vector<double>> runningGearUnloading(const std::vector<std::vector<double>>& u, std::size_t per_gear) {
  if (per_gear == 0 || u.size() % (2 * per_gear) != 0)
    throw std::invalid_argument("runningGearUnloading: the wheels must form running gears of " + std::to_string(per_gear) + " wheelsets (2 wheels each)");
  const std::size_t gears = u.size() / (2 * per_gear);
  const std::size_t n = u.empty() ? 0 : u[0].size();
  std::vector<std::vector<double>> out(gears, std::vector<double>(n, 0.0));
  for (std::size_t g = 0; g < gears; ++g)
    for (std::size_t i = 0; i < n; ++i) {
      double left = 0, right = 0;
      for (std::size_t w = g * per_gear; w < (g + 1) * per_gear; ++w) left += u[2 * w][i], right += u[2 * w + 1][i];
      out[g][i] = std::max(left, right) / static_cast<double>(per_gear);
    }
  return out;
}

CrosswindUnloading crosswindUnloading(const std::vector<std::vector<double>>& u, std::size_t per_gear) {
  const auto gears = runningGearUnloading(u, per_gear);
  CrosswindUnloading c;
  c.max = -std::numeric_limits<double>::infinity();
  for (std::size_t g = 0; g < gears.size(); ++g) {
    double m = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < gears[g].size(); ++i) {
      if (gears[g][i] > m) m = gears[g][i];
      if (gears[g][i] > c.max) c.max = gears[g][i], c.gear = g, c.sample = i;
    }
    c.gear_max.push_back(m);
  }
  return c;
}

}  // namespace hstsim::vehicle
