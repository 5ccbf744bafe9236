// The synthesised turbulent field against its targets (aerodynamics.md §5, §11 checks 7 and 8).
#include <gtest/gtest.h>

#include <unsupported/Eigen/FFT>

#include <cmath>
#include <cstdio>
#include <complex>
#include <numbers>
#include <vector>

#include "hstsim/core/signal.hpp"
#include "subsystems/wind/turbulent_field.hpp"
#include "subsystems/wind/wind_field.hpp"

namespace hstsim::wind {
namespace {

MeanWindConfig crosswind() {
  MeanWindConfig m;
  m.speed = 30.0;
  m.direction = 90.0;
  return m;
}

// 11 points 4 m apart at 4 m (L_u = 22.68 m: spacing < L_u/4), 409.6 s at 0.1 s (N = 4096).
TurbulenceConfig shortLine(std::uint64_t seed) {
  TurbulenceConfig t;
  t.start = 0.0;
  t.length = 40.0;
  t.spacing = 4.0;
  t.duration = 409.6;
  t.time_step = 0.1;
  t.seed = seed;
  return t;
}

// §11.7: the Welch PSD of u (and v, w) averaged over 20 seeds and the 11 points is within ±10 %
// of the target over the resolved band (the sheet's 0.01–1 Hz and beyond), in octave bands of
// Welch bins (1024 samples, Δf = 9.8 mHz) from bin 2 (0.0195 Hz: below, the Hann window's
// leakage is not negligible) to 4 Hz (0.8 of Nyquist; the band averages of bins hold ≥ 2
// bins); the seed-to-seed standard error of each band mean is computed and
// must be below 3.3 %, so the ±10 % bound is ≥ 3 standard errors (not tuned to pass).
TEST(TurbulentFieldValidation, WelchPsdMatchesTheTargetOverTheResolvedBand) {
  const std::size_t seg = 1024, seeds = 20;
  for (TurbulenceSpectrum spectrum : {TurbulenceSpectrum::kKaimal, TurbulenceSpectrum::kVonKarman}) {
    std::vector<std::vector<double>> per_seed[3];  // [component][seed][bin]: mean over points
    std::vector<double> freq;
    std::vector<double> target[3];
    for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
      TurbulenceConfig t = shortLine(seed);
      t.spectrum = spectrum;
      t.duration = 819.2;  // N = 8192: 15 Welch segments per record
      const TurbulentField field(t, crosswind());
      for (int comp = 0; comp < 3; ++comp) {
        std::vector<double> mean_psd;
        for (std::size_t p = 0; p < field.pointCount(); ++p) {
          const double* x = field.series(comp, 0, p);
          const signal::PowerSpectrum ps = signal::welchPsd({x, field.sampleCount()}, 1.0 / field.timeStep(), seg);
          if (mean_psd.empty()) mean_psd.assign(ps.psd.size(), 0.0), freq = ps.frequency_hz;
          for (std::size_t k = 0; k < ps.psd.size(); ++k) mean_psd[k] += ps.psd[k] / static_cast<double>(field.pointCount());
        }
        per_seed[comp].push_back(mean_psd);
        if (target[comp].empty())
          for (double f : freq) target[comp].push_back(field.targetPsd(comp, 0, f));
      }
    }
    for (int comp = 0; comp < 3; ++comp) {
      // Octave bands of Welch bins [2, 4), [4, 8), … [256, 410): 0.0195 Hz to 4 Hz.
      for (std::size_t kb = 2; kb < 410; kb *= 2) {
        const double lo = freq[kb] * (1 - 1e-9), hi = freq[std::min<std::size_t>(2 * kb, 410)] * (1 - 1e-9);
        double tgt = 0;
        std::vector<double> est(seeds, 0.0);
        int bins = 0;
        for (std::size_t k = 0; k < freq.size(); ++k) {
          if (freq[k] < lo || freq[k] >= hi) continue;
          ++bins;
          tgt += target[comp][k];
          for (std::size_t s = 0; s < seeds; ++s) est[s] += per_seed[comp][s][k];
        }
        ASSERT_GE(bins, 2);
        double m = 0, v = 0;
        for (double e : est) m += e / seeds;
        for (double e : est) v += (e - m) * (e - m) / (seeds - 1);
        const double stderr_rel = std::sqrt(v / seeds) / m;
        EXPECT_LT(stderr_rel, 0.033) << "band " << lo << "-" << hi << " Hz";
        std::printf("welch %s comp %d band %.4f-%.4f Hz: ratio %.4f stderr %.4f\n", spectrum == TurbulenceSpectrum::kKaimal ? "kaimal" : "von_karman", comp, lo, hi,
                    m / tgt, stderr_rel);
        EXPECT_NEAR(m / tgt, 1.0, 0.10) << "spectrum " << static_cast<int>(spectrum) << " component " << comp << " band " << lo << "-" << hi
                                        << " Hz (" << bins << " bins)";
      }
    }
  }
}

// §11.7: the sample co-coherence of u at separations Δ = 8 and 16 m across the wind matches
// exp(−C f Δ/Ū). The series are exactly periodic over the record, so the full-record DFT gives
// each line's coefficient without leakage; Re⟨X₁X₂*⟩/√(⟨|X₁|²⟩⟨|X₂|²⟩) over 20 seeds and the
// lines of an octave band (≥ 20 lines: ≥ 400 samples). The estimator's standard deviation is
// about (1 − γ²)/√n ≤ 0.05 for n = 400; tolerance 0.07 absolute (the band's target is the
// PSD-weighted mean of the line targets, as the estimator weights them).
TEST(TurbulentFieldValidation, CoCoherenceMatchesDavenport) {
  const std::size_t seeds = 20;
  Eigen::FFT<double> fft;
  const std::size_t pairs[2][2] = {{2, 4}, {1, 5}};  // Δ = 8 m, 16 m
  for (const auto& pr : pairs) {
    const double delta = 4.0 * static_cast<double>(pr[1] - pr[0]);
    std::vector<std::complex<double>> cross;
    std::vector<double> a1, a2;
    std::size_t n = 0;
    double df = 0;
    for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
      const TurbulentField field(shortLine(100 + seed), crosswind());
      n = field.sampleCount();
      df = 1.0 / field.period();
      std::vector<double> x1(field.series(kAlongWind, 0, pr[0]), field.series(kAlongWind, 0, pr[0]) + n);
      std::vector<double> x2(field.series(kAlongWind, 0, pr[1]), field.series(kAlongWind, 0, pr[1]) + n);
      std::vector<std::complex<double>> X1, X2;
      fft.fwd(X1, x1);
      fft.fwd(X2, x2);
      if (cross.empty()) cross.assign(n / 2, {0, 0}), a1.assign(n / 2, 0), a2.assign(n / 2, 0);
      for (std::size_t k = 1; k < n / 2; ++k) {
        cross[k] += X1[k] * std::conj(X2[k]);
        a1[k] += std::norm(X1[k]);
        a2[k] += std::norm(X2[k]);
      }
    }
    for (double flo : {0.05, 0.1, 0.2, 0.4, 0.8}) {
      const double fhi = 2 * flo;
      std::complex<double> c{0, 0};
      double p1 = 0, p2 = 0, tgt = 0, sw = 0;
      int lines = 0;
      for (std::size_t k = 1; k < n / 2; ++k) {
        const double f = static_cast<double>(k) * df;
        if (f < flo || f >= fhi) continue;
        c += cross[k];
        p1 += a1[k];
        p2 += a2[k];
        // E[X₁X₂*] ∝ S(f)·coh(f) at each line: the band's target is the PSD-weighted mean.
        const double S = kaimalPsd(f, 1.0, 22.68, 30.0);
        tgt += S * std::exp(-f * 10.0 * delta / 30.0);
        sw += S;
        ++lines;
      }
      ASSERT_GE(lines, 20);
      std::printf("coherence sep %.0f m band %.2f-%.2f Hz: sample %.4f target %.4f\n", delta, flo, fhi, c.real() / std::sqrt(p1 * p2), tgt / sw);
      EXPECT_NEAR(c.real() / std::sqrt(p1 * p2), tgt / sw, 0.07) << "separation " << delta << " m, band from " << flo << " Hz";
    }
  }
}

// §11.8: a frozen field sampled at x = v t has S_t(f) = S_x(f/v)/v. The frozen field: the
// synthesised field at one instant along 512 points 4 m apart. Moving point: evaluated through
// WindField::velocity at x = x0 + v t with v Δt = Δ/3 (two interpolated samples between grid
// points). Welch PSDs with the same physical segment (128 points = 384 moving samples);
// compared bin by bin for wavenumbers kΔ ≤ 0.06, where the linear interpolation's transfer
// sinc⁴(kΔ) ≥ 0.976, averaged over 3 seeds (the two estimates come from the same field, so
// their scatter is common): ±10 %.
TEST(TurbulentFieldValidation, FrozenFieldSampledAtTrainSpeedHasTheDopplerShiftedSpectrum) {
  const double v = 83.33, spacing = 4.0;
  std::vector<double> sx, st, kx, ft;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    WindConfig w;
    w.mean = crosswind();
    TurbulenceConfig t;
    t.start = 0.0;
    t.spacing = spacing;
    t.length = 512 * spacing;  // 513 points: the moving samples stay inside
    t.duration = 1.6;
    t.time_step = 0.1;
    t.seed = seed;
    w.turbulence = t;
    const auto field = makeWindField(w);
    const double t0 = 0.73;  // an instant between the time samples
    std::vector<double> grid(512), moving(3 * 512);  // 7 Welch segments each
    // The cross-track component (y): the u fluctuation for a wind from the left (β = 90°).
    for (std::size_t p = 0; p < 512; ++p) grid[p] = field->velocity(t0, spacing * p, 4.0).y;
    for (std::size_t i = 0; i < moving.size(); ++i) moving[i] = field->velocity(t0, v * (spacing / (3 * v)) * i, 4.0).y;
    const signal::PowerSpectrum px = signal::welchPsd(grid, 1.0 / spacing, 128);          // per (1/m)
    const signal::PowerSpectrum pt = signal::welchPsd(moving, 3 * v / spacing, 384);      // per Hz
    if (sx.empty()) sx.assign(px.psd.size(), 0), st.assign(pt.psd.size(), 0), kx = px.frequency_hz, ft = pt.frequency_hz;
    for (std::size_t k = 0; k < px.psd.size(); ++k) sx[k] += px.psd[k];
    for (std::size_t k = 0; k < pt.psd.size(); ++k) st[k] += pt.psd[k];
  }
  int checked = 0;
  for (std::size_t k = 1; k < kx.size(); ++k) {
    if (kx[k] * spacing > 0.06) break;
    ASSERT_NEAR(ft[k] / v, kx[k], 1e-12 * kx[k]);  // the same bins: f = v k
    std::printf("frozen k %.5f 1/m: S_t v / S_x = %.4f\n", kx[k], st[k] * v / sx[k]);
    EXPECT_NEAR(st[k] * v / sx[k], 1.0, 0.10) << "k = " << kx[k] << " 1/m";
    ++checked;
  }
  EXPECT_GE(checked, 7);
}

// The evaluation reproduces the synthesised samples at the grid points and times exactly, and
// is periodic in time; the same seed gives the same field bitwise, another seed another field.
TEST(TurbulentFieldValidation, EvaluationIsTheSamplesAndTheSeedReproducesTheField) {
  const TurbulentField a(shortLine(5), crosswind()), b(shortLine(5), crosswind()), c(shortLine(6), crosswind());
  double out[3];
  for (std::size_t p : {0UL, 3UL, 10UL})
    for (std::size_t n : {0UL, 17UL, 4095UL}) {
      a.at(a.timeStep() * n, 4.0 * p, 4.0, out);
      EXPECT_NEAR(out[0], a.series(kAlongWind, 0, p)[n], 1e-12);
      EXPECT_NEAR(out[2], a.series(kVertical, 0, p)[n], 1e-12);
      double again[3];
      a.at(a.timeStep() * n + a.period(), 4.0 * p, 4.0, again);
      EXPECT_NEAR(again[1], out[1], 1e-12);
    }
  bool same = true, differ = false;
  for (std::size_t n = 0; n < a.sampleCount(); ++n) {
    same = same && a.series(kAcrossWind, 0, 7)[n] == b.series(kAcrossWind, 0, 7)[n];
    differ = differ || a.series(kAcrossWind, 0, 7)[n] != c.series(kAcrossWind, 0, 7)[n];
  }
  EXPECT_TRUE(same);
  EXPECT_TRUE(differ);
  // The variance of a one-point record is exactly Σ S_k Δf over the lines (deterministic amplitudes at point 0).
  const double* x = a.series(kAlongWind, 0, 0);
  double var = 0, s = 0;
  for (std::size_t n = 0; n < a.sampleCount(); ++n) var += x[n] * x[n] / static_cast<double>(a.sampleCount());
  for (std::size_t k = 1; k < a.sampleCount() / 2; ++k) s += a.targetPsd(kAlongWind, 0, k / a.period()) / a.period();
  EXPECT_NEAR(var, s, 1e-10 * s);
}

}  // namespace
}  // namespace hstsim::wind
