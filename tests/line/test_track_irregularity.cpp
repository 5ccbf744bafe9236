// Track irregularities: the spectra as transcribed (continuity at the standard's breakpoints),
// the generated line against its PSD (RMS per wavelength band, Welch estimate), seeding,
// interpolation and the rail combination.
#include <gtest/gtest.h>

#include <unsupported/Eigen/FFT>

#include <cmath>
#include <complex>
#include <cstdio>
#include <fstream>
#include <numbers>

#include "hstsim/core/error.hpp"
#include "hstsim/io/config_tree.hpp"
#include "hstsim/io/config_visitors.hpp"
#include "hstsim/io/irregularity_reader.hpp"
#include "subsystems/line/track_irregularity.hpp"

namespace ln = hstsim::line;

namespace {

// ∫ S df over [f0, f1] by the midpoint rule on 20 000 log-spaced cells (the PSDs are smooth
// power laws: the rule's error is far below 1e-4).
double bandVariance(ln::IrregularitySpectrum sp, ln::IrregularityComponent c, double f0, double f1) {
  const int n = 20000;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double a = f0 * std::pow(f1 / f0, double(i) / n), b = f0 * std::pow(f1 / f0, double(i + 1) / n);
    sum += ln::irregularityPsd(sp, c, std::sqrt(a * b)) * (b - a);
  }
  return sum;
}

// Variance of the sample's content between f0 and f1 (1/m): the sample is periodic on its
// grid, so its discrete Fourier lines give it exactly.
double sampleBandVariance(const std::vector<double>& x, double spacing, double f0, double f1) {
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> X;
  fft.fwd(X, x);
  const double n = static_cast<double>(x.size()), df = 1.0 / (n * spacing);
  double v = 0;
  for (std::size_t k = 1; k < x.size() / 2; ++k) {
    const double f = static_cast<double>(k) * df;
    if (f >= f0 && f <= f1) v += 2.0 * std::norm(X[k]) / (n * n);
  }
  return v;
}

struct IrregularityCase {
  ln::IrregularityConfig irregularity;
  template <class V>
  void visit(V& vis) { vis.section("irregularity", irregularity, {"", ""}); }
};

}  // namespace

TEST(TrackIrregularity, ChineseSpectrumIsContinuousAtItsBreakpoints) {
  // TB/T 3352's segments are fitted to meet at their breakpoints: a transcription error in A
  // or n shows up as a jump. 2 % covers the standard's 4–5 printed digits at these powers.
  const double breaks[4][3] = {{0.0187, 0.0474, 0.1533}, {0.0450, 0.1234, 0}, {0.0258, 0.1163, 0}, {0.1090, 0.2938, 0}};
  for (int c = 0; c < 4; ++c)
    for (double f : breaks[c]) {
      if (f == 0) continue;
      const double below = ln::irregularityPsd(ln::IrregularitySpectrum::kChineseHsr, ln::IrregularityComponent(c), f * (1 - 1e-9));
      const double above = ln::irregularityPsd(ln::IrregularitySpectrum::kChineseHsr, ln::IrregularityComponent(c), f * (1 + 1e-9));
      EXPECT_NEAR(above / below, 1.0, 0.02) << "component " << c << " at f = " << f;
    }
  EXPECT_EQ(ln::irregularityPsd(ln::IrregularitySpectrum::kChineseHsr, ln::kVertical, 0.001), 0.0);
  // German: high / low interference differ by the A ratio (the public file that swaps the
  // labels would fail this: high must be the larger).
  const double r = ln::irregularityPsd(ln::IrregularitySpectrum::kGermanHigh, ln::kVertical, 0.05) /
                   ln::irregularityPsd(ln::IrregularitySpectrum::kGermanLow, ln::kVertical, 0.05);
  EXPECT_NEAR(r, 1.080e-6 / 4.032e-7, 1e-12);
}

TEST(TrackIrregularity, GeneratedLineHasItsSpectrumPerWavelengthBand) {
  // 4 km at 0.25 m, wavelengths 1–120 m. The harmonic lines sit on the grid's Fourier lines, so
  // the sample's variance in a band is Σ S(f_k) Δf over its lines — to rounding (1e-9, this
  // checks the normalisation); against ∫ S df the difference is the line sum's quadrature
  // error, dominated by the band edges: Δf = 1/4096 1/m is 1/47 of the narrowest band (50–120 m),
  // i.e. ≈ 2 % in variance, 1 % in RMS; bound 2 % in RMS.
  for (auto sp : {ln::IrregularitySpectrum::kChineseHsr, ln::IrregularitySpectrum::kGermanLow}) {
    ln::IrregularityConfig c;
    c.spectrum = sp;
    c.length = 4000;
    c.seed = 42;
    const auto line = ln::TrackIrregularity::generate(c);
    for (int comp = 0; comp < 4; ++comp) {
      for (auto [l0, l1] : {std::pair{1.0, 10.0}, std::pair{10.0, 50.0}, std::pair{50.0, 120.0}}) {
        const double expect = bandVariance(sp, ln::IrregularityComponent(comp), 1 / l1, 1 / l0);
        const double got = sampleBandVariance(line.samples(ln::IrregularityComponent(comp)), c.spacing, 1 / l1, 1 / l0);
        const std::size_t n = line.samples(ln::kVertical).size();
        const double df = 1.0 / (double(n) * c.spacing);
        double lines = 0;
        for (std::size_t k = 1; k < n / 2; ++k)
          if (double(k) * df >= 1 / l1 && double(k) * df <= 1 / l0)
            lines += ln::irregularityPsd(sp, ln::IrregularityComponent(comp), double(k) * df) * df;
        EXPECT_NEAR(got / lines, 1.0, 1e-9) << "spectrum " << int(sp) << " component " << comp;
        EXPECT_NEAR(std::sqrt(got / expect), 1.0, 0.02) << "spectrum " << int(sp) << " component " << comp << " band " << l0 << "-" << l1 << " m";
      }
    }
    const auto& v = line.samples(ln::kVertical);
    double rms = 0;
    for (double x : v) rms += x * x;
    std::printf("[figure] spectrum %d: vertical RMS (1-120 m) %.3f mm over %zu samples\n", int(sp),
                1e3 * std::sqrt(rms / double(v.size())), v.size());
  }
}

TEST(TrackIrregularity, WelchEstimateFollowsThePsd) {
  // An independent estimate: Welch's method (Hann window, 50 % overlap, 1024-point segments)
  // on the Chinese vertical profile, averaged over octave bands. Its statistical scatter with
  // ~60 segments and the octave averaging is a few per cent; the Hann window's leakage lifts
  // the steep high-wavenumber end, so the check stays below 0.3 1/m. Bound 15 %.
  ln::IrregularityConfig c;
  c.length = 8000;
  c.seed = 7;
  c.wavelength_min = 2.0;
  const auto line = ln::TrackIrregularity::generate(c);
  const auto& x = line.samples(ln::kVertical);
  const std::size_t seg = 1024, hop = seg / 2;
  std::vector<double> psd(seg / 2, 0.0), w(seg);
  double wsum = 0;
  for (std::size_t i = 0; i < seg; ++i) {
    w[i] = 0.5 - 0.5 * std::cos(2 * std::numbers::pi * double(i) / double(seg));
    wsum += w[i] * w[i];
  }
  Eigen::FFT<double> fft;
  int count = 0;
  for (std::size_t s0 = 0; s0 + seg <= x.size(); s0 += hop, ++count) {
    std::vector<double> y(seg);
    for (std::size_t i = 0; i < seg; ++i) y[i] = x[s0 + i] * w[i];
    std::vector<std::complex<double>> Y;
    fft.fwd(Y, y);
    for (std::size_t k = 1; k < seg / 2; ++k) psd[k] += 2.0 * std::norm(Y[k]) * c.spacing / wsum;
  }
  const double df = 1.0 / (double(seg) * c.spacing);
  for (double f0 : {0.01, 0.02, 0.04, 0.08, 0.16}) {
    double est = 0, ref = 0;
    int m = 0;
    for (std::size_t k = 1; k < seg / 2; ++k) {
      const double f = double(k) * df;
      if (f < f0 || f >= 2 * f0) continue;
      est += psd[k] / count;
      ref += ln::irregularityPsd(c.spectrum, ln::kVertical, f);
      ++m;
    }
    std::printf("[figure] Welch / PSD over [%.2f, %.2f) 1/m: %.3f (%d bins, %d segments)\n", f0, 2 * f0, est / ref, m, count);
    EXPECT_NEAR(est / ref, 1.0, 0.15) << f0;
  }
}

TEST(TrackIrregularity, SeedsInterpolationRailsAndBadInput) {
  ln::IrregularityConfig c;
  c.length = 500;
  const auto a = ln::TrackIrregularity::generate(c), b = ln::TrackIrregularity::generate(c);
  EXPECT_EQ(a.samples(ln::kGauge), b.samples(ln::kGauge));  // the same seed: bitwise the same
  c.seed = 2;
  const auto d = ln::TrackIrregularity::generate(c);
  EXPECT_NE(a.samples(ln::kGauge), d.samples(ln::kGauge));
  // Interpolation reproduces the samples; the slope matches a central difference of the
  // interpolant to O(h²) (h = 1 mm: 1e-6 relative of a slope of order 1e-3).
  const auto& v = a.samples(ln::kVertical);
  for (std::size_t i : {std::size_t{3}, std::size_t{100}, std::size_t{1000}})
    EXPECT_DOUBLE_EQ(a.component(ln::kVertical, a.start() + double(i) * a.spacing()), v[i]);
  const double s = 123.4567, h = 1e-3;
  const auto r = a.at(s);
  const double fd = (a.at(s + h).z_left - a.at(s - h).z_left) / (2 * h);
  EXPECT_NEAR(r.dz_left, fd, 1e-6 * std::max(1e-3, std::abs(fd)) + 1e-9);
  // Rails: z = v ± c/2, y = a ± g/2 (left +).
  EXPECT_NEAR(r.z_left - r.z_right, a.component(ln::kCrossLevel, s), 1e-15);
  EXPECT_NEAR(0.5 * (r.y_left + r.y_right), a.component(ln::kAlignment, s), 1e-15);
  EXPECT_NEAR(r.y_left - r.y_right, a.component(ln::kGauge, s), 1e-15);
  EXPECT_EQ(a.at(-10.0).z_left, 0.0);  // outside the sampled line: none
  // Bad input: the reader names the key.
  IrregularityCase k;
  try {
    hstsim::io::readConfig(hstsim::io::ConfigTree::parse("irregularity:\n  wavelength_min: 0.5\n", "t.yaml"), k);
    FAIL() << "wavelength_min below 4 × spacing accepted";
  } catch (const hstsim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("irregularity.wavelength_min"), std::string::npos) << e.what();
  }
}

TEST(TrackIrregularity, MeasuredFileRoundTripsAndBadFilesNameTheLine) {
  // A measured file (mm) read back: samples reproduce the rails' values, the components are
  // their combinations, and bad files give file:line.
  const std::string path = testing::TempDir() + "irr.txt";
  {
    std::ofstream f(path);
    f << "# s z_left z_right y_left y_right\n# unit: mm\n";
    for (int i = 0; i < 8; ++i) f << 100.0 + 0.5 * i << " " << 0.1 * i << " " << -0.1 * i << " " << 0.2 << " " << 0.0 << "\n";
  }
  const auto m = hstsim::io::readIrregularityFile(path);
  EXPECT_DOUBLE_EQ(m.start, 100.0);
  EXPECT_DOUBLE_EQ(m.spacing, 0.5);
  const auto t = ln::TrackIrregularity::fromRails(m.start, m.spacing, m.z_left, m.z_right, m.y_left, m.y_right, m.source);
  const auto r = t.at(101.5);  // row 3
  EXPECT_NEAR(r.z_left, 0.3e-3, 1e-15);
  EXPECT_NEAR(r.z_right, -0.3e-3, 1e-15);
  EXPECT_NEAR(r.y_left, 0.2e-3, 1e-15);
  EXPECT_NEAR(t.component(ln::kCrossLevel, 101.5), 0.6e-3, 1e-15);
  auto error = [](const std::string& text) {
    const std::string p = testing::TempDir() + "bad_irr.txt";
    std::ofstream(p) << text;
    try {
      hstsim::io::readIrregularityFile(p);
    } catch (const hstsim::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("0 0 0 0 0\n1 0 0 0\n").find(":2:8: expected five numbers"), std::string::npos);
  EXPECT_NE(error("0 0 0 0 0\n1 0 0 0 0\n3 0 0 0 0\n4 0 0 0 0\n").find(":3:1: chainages must have a constant spacing"), std::string::npos);
  EXPECT_NE(error("0 0 0 0 0\n1 0 0 0 0\n 0.5 0 0 0 0\n").find(":3:2: chainage must increase"), std::string::npos);
  EXPECT_NE(error("0 0 0 0 0\n1 0 x 0 0\n").find(":2:5: expected a number, got 'x'"), std::string::npos);
  EXPECT_NE(error("# unit: furlong\n").find(":1:9: unknown unit"), std::string::npos);
}
