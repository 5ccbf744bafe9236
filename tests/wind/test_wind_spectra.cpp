// Spectra, coherence and admittance of turbulent wind (aerodynamics.md §5, §11 checks 6 and 9).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "subsystems/wind/turbulent_field.hpp"
#include "subsystems/wind/wind_spectra.hpp"

namespace hstsim::wind {
namespace {

constexpr double kPi = std::numbers::pi;

// ∫ S df over f ∈ [f0, f1] by composite Simpson in x = ln f (S f dx), 20000 intervals: the
// integrand f S(f) is smooth in ln f, so the rule's error (∝ h⁴) is below 1e-12 here.
template <class F>
double integrateLog(F s, double f0, double f1) {
  const int n = 20000;
  const double a = std::log(f0), h = (std::log(f1) - a) / n;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    const double f = std::exp(a + h * i);
    sum += (i == 0 || i == n ? 1.0 : (i % 2 ? 4.0 : 2.0)) * f * s(f);
  }
  return sum * h / 3.0;
}

// §11.6: Kaimal IEC integrates to σ² exactly. Numerically over f L/U ∈ [1e-10, 1e6] plus the
// two analytic ends: below, S ≈ S(0) = 4σ²L/U (error ≤ 4e-10 σ²); above, the exact tail
// σ²(1 + 6 f1 L/U)^(−2/3). Tolerance 1e-9 σ²: the Simpson error and the lower end.
TEST(TurbulenceSpectra, KaimalIntegratesToTheVariance) {
  const double sigma = 4.5, L = 22.68, U = 30.0;
  for (WindComponent c : {kAlongWind, kAcrossWind, kVertical}) {
    const double Lc = componentLengthScale(TurbulenceSpectrum::kKaimal, c, L);
    auto S = [&](double f) { return turbulencePsd(TurbulenceSpectrum::kKaimal, c, f, sigma, Lc, U); };
    const double f0 = 1e-10 * U / Lc, f1 = 1e6 * U / Lc;
    const double total = S(0.0) * f0 + integrateLog(S, f0, f1) + sigma * sigma * std::pow(1.0 + 6.0 * f1 * Lc / U, -2.0 / 3.0);
    EXPECT_NEAR(total / (sigma * sigma), 1.0, 1e-9) << "component " << c;
  }
}

// §11.6: the von Kármán forms integrate to 0.99986 σ² (u) — the constants 70.8, 755.2, 283.2 are
// rounded. Over [0, ∞) both u and v/w give the closed forms
//   u:   (4/√a)·√π Γ(1/3)/(2Γ(5/6)),  a = 70.8
//   v/w: (4/√a)·[√π Γ(4/3)/(2Γ(11/6)) + (b/a)·√π Γ(1/3)/(4Γ(11/6))],  a = 283.2, b = 755.2
// = 0.99985965 both. The sheet's 0.99980 for v is not the untruncated integral (it would be a
// truncation at f_L ≈ 1.2e5 for v alone, where u gives 0.99979 — not one common truncation); we
// assert the closed form and the sheet's u value (0.99986, rounded to 5 digits: ±5e-6).
// Numerically: Simpson over f_L ∈ [1e-10, 1e7] + the lower end S(0)·f0 + the asymptotic tail
// (u: 4·a^(−5/6)·(3/2)f_L^(−2/3); v: 4b·a^(−11/6)·(3/2)f_L^(−2/3); next term ∝ f_L^(−8/3),
// negligible). Tolerance 1e-8.
TEST(TurbulenceSpectra, VonKarmanIntegratesToTheReferenceSheetsFraction) {
  const double sigma = 2.0, L = 50.0, U = 25.0;
  const double gu = 4.0 / std::sqrt(70.8) * std::sqrt(kPi) * std::tgamma(1.0 / 3.0) / (2.0 * std::tgamma(5.0 / 6.0));
  const double a = 283.2, b = 755.2;
  const double gv = 4.0 / std::sqrt(a) *
                    (std::sqrt(kPi) * std::tgamma(4.0 / 3.0) / (2.0 * std::tgamma(11.0 / 6.0)) +
                     b / a * std::sqrt(kPi) * std::tgamma(1.0 / 3.0) / (4.0 * std::tgamma(11.0 / 6.0)));
  EXPECT_NEAR(gu, 0.99986, 5e-6);
  EXPECT_NEAR(gv, gu, 1e-6);
  const double x0 = 1e-10, x1 = 1e7, f0 = x0 * U / L, f1 = x1 * U / L;
  auto Su = [&](double f) { return vonKarmanPsdU(f, sigma, L, U); };
  auto Sv = [&](double f) { return vonKarmanPsdVW(f, sigma, L, U); };
  const double iu = Su(0) * f0 + integrateLog(Su, f0, f1) + sigma * sigma * 4.0 * std::pow(70.8, -5.0 / 6.0) * 1.5 * std::pow(x1, -2.0 / 3.0);
  const double iv = Sv(0) * f0 + integrateLog(Sv, f0, f1) + sigma * sigma * 4.0 * b * std::pow(a, -11.0 / 6.0) * 1.5 * std::pow(x1, -2.0 / 3.0);
  EXPECT_NEAR(iu / (sigma * sigma), gu, 1e-8);
  EXPECT_NEAR(iv / (sigma * sigma), gv, 1e-8);
}

TEST(TurbulenceSpectra, IecLengthScalesAndCoherence) {
  // §5: z = 4 m → L_u = 8.1·0.7·4 = 22.68 m; z = 20 m → 113.4 m.
  TurbulenceConfig c;
  c.heights = {4.0, 20.0};
  EXPECT_NEAR(c.lengthScale(0), 22.68, 1e-12);
  EXPECT_NEAR(c.lengthScale(1), 113.4, 1e-12);
  EXPECT_NEAR(componentLengthScale(TurbulenceSpectrum::kKaimal, kAcrossWind, 22.68), 2.7 * 0.7 * 4.0, 1e-12);
  EXPECT_NEAR(componentLengthScale(TurbulenceSpectrum::kKaimal, kVertical, 22.68), 0.66 * 0.7 * 4.0, 1e-12);
  EXPECT_EQ(davenportCoherence(0.0, 80.0, 30.0), 1.0);
  EXPECT_NEAR(davenportCoherence(0.3, 10.0 * 8.0, 30.0), std::exp(-0.3 * 80.0 / 30.0), 1e-15);
}

// §11.9: χ²(0) = 1 for both admittances, and both fall monotonically.
TEST(Admittance, IsOneAtZeroFrequencyAndFalls) {
  EXPECT_EQ(liepmannAdmittance2(0.0, 12.0, 30.0), 1.0);
  EXPECT_EQ(firstOrderAdmittance2(0.0, 0.5), 1.0);
  double l = 1, r = 1;
  for (double f = 0.01; f < 10; f *= 1.5) {
    EXPECT_LT(liepmannAdmittance2(f, 12.0, 30.0), l);
    EXPECT_LT(firstOrderAdmittance2(f, 0.5), r);
    l = liepmannAdmittance2(f, 12.0, 30.0);
    r = firstOrderAdmittance2(f, 0.5);
  }
  // The −3 dB point of the first-order lag at f = 1/(2πτ).
  EXPECT_NEAR(firstOrderAdmittance2(1.0 / (2 * kPi * 0.5), 0.5), 0.5, 1e-15);
}

// §11.9: filtered/unfiltered variance = ∫Sχ²df/∫Sdf, by FFT round trip. A one-point synthesised
// record is x = Σ_k √(2S_kΔf) cos(2πf_k t + θ_k) on the FFT grid with deterministic amplitudes,
// so its variance is Σ S_k Δf and the filtered one Σ S_k χ²_k Δf exactly (to round-off: 1e-10
// relative). Against the integrals over the resolved band [Δf, f_N − Δf] by quadrature the
// difference is the Riemann sum's O(Δf) error: 1 % (measured 0.2–0.5 % here).
TEST(Admittance, VarianceRatioMatchesTheSpectralIntegral) {
  MeanWindConfig mean;
  mean.speed = 30.0;
  TurbulenceConfig t;
  t.start = 0.0;
  t.length = 8.0;
  t.spacing = 4.0;
  t.duration = 409.6;
  t.time_step = 0.1;
  t.seed = 7;
  const TurbulentField field(t, mean);
  const std::size_t n = field.sampleCount();
  const double dt = field.timeStep(), df = 1.0 / field.period();
  const std::vector<double> x(field.series(kAlongWind, 0, 0), field.series(kAlongWind, 0, 0) + n);
  auto variance = [](const std::vector<double>& v) {
    double m = 0, s = 0;
    for (double a : v) m += a;
    m /= static_cast<double>(v.size());
    for (double a : v) s += (a - m) * (a - m);
    return s / static_cast<double>(v.size());
  };
  for (const AdmittanceConfig chi : {AdmittanceConfig{Admittance::kLiepmann, 12.0, 30.0, 0.0}, AdmittanceConfig{Admittance::kFirstOrder, 0, 0, 0.4}}) {
    const std::vector<double> y = applyAdmittance(x, dt, chi);
    double s = 0, sc = 0;
    for (std::size_t k = 1; k < n / 2; ++k) {
      const double f = static_cast<double>(k) * df, S = field.targetPsd(kAlongWind, 0, f);
      s += S * df;
      sc += S * chi(f) * df;
    }
    const double ratio = variance(y) / variance(x);
    EXPECT_NEAR(variance(x), s, 1e-10 * s);
    EXPECT_NEAR(ratio, sc / s, 1e-10);
    // Against the integrals (Simpson in ln f over the same band).
    const double f0 = df, f1 = (static_cast<double>(n / 2) - 1) * df;
    auto S = [&](double f) { return field.targetPsd(kAlongWind, 0, f); };
    auto SC = [&](double f) { return field.targetPsd(kAlongWind, 0, f) * chi(f); };
    EXPECT_NEAR(ratio, integrateLog(SC, f0, f1) / integrateLog(S, f0, f1), 0.01 * ratio);
    EXPECT_LT(ratio, 1.0);
  }
}

}  // namespace
}  // namespace hstsim::wind
