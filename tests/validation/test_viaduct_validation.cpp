// Viaduct validations against closed forms (shared/reference/track_bridge.md §3–4).
// Each test prints its measured figures; docs/validation.md records them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "support/viaduct_run.hpp"

using namespace hstsim;
using std::numbers::pi;

namespace {

// Girder of the Chinese 32 m PC box girder (track_bridge.md §3).
constexpr double kL = 32.0, kE = 3.45e10, kI = 12.744, kMu = 2.972e4;
const double kEI = kE * kI;
const double kF1 = pi / (2 * kL * kL) * std::sqrt(kEI / kMu);  // Hz

// Frýba's moving-force series (undamped simply supported Euler–Bernoulli beam): each mode j
// solved exactly — forced while the load is on the span (0 ≤ t ≤ L/v), free afterwards — and
// summed over j ≤ 99. The free-vibration phase is the same modal solution continued from its
// state at L/v (Frýba 1972, ch. 1). Several loads superpose with their entry delays.
double frybaMidspan(double t, double v, double P, const std::vector<double>& delays) {
  double w = 0.0;
  for (int j = 1; j <= 99; j += 2) {  // even modes have a node at midspan
    const double wj = std::pow(j * pi / kL, 2) * std::sqrt(kEI / kMu);
    const double Wj = j * pi * v / kL;
    const double F = 2 * P / (kMu * kL);  // modal force per modal mass
    const double T = kL / v;
    // At Ωj = ωj (α = j) the forced solution is the resonant limit F/(2ω²)(sin ωt − ωt cos ωt).
    const bool resonant = std::abs(wj - Wj) < 1e-9 * wj;
    const double a = resonant ? 0.0 : F / (wj * wj - Wj * Wj);
    auto forced = [&](double s) {
      return resonant ? F / (2 * wj * wj) * (std::sin(wj * s) - wj * s * std::cos(wj * s))
                      : a * (std::sin(Wj * s) - Wj / wj * std::sin(wj * s));
    };
    auto forcedRate = [&](double s) {
      return resonant ? F * s * std::sin(wj * s) / 2 : a * Wj * (std::cos(Wj * s) - std::cos(wj * s));
    };
    double qj = 0.0;
    for (double d : delays) {
      const double tau = t - d;
      if (tau <= 0) continue;
      if (tau <= T) {
        qj += forced(tau);
      } else {
        const double q0 = forced(T);
        const double v0 = forcedRate(T);
        qj += q0 * std::cos(wj * (tau - T)) + v0 / wj * std::sin(wj * (tau - T));
      }
    }
    w += qj * std::sin(j * pi / 2);
  }
  return w;
}

moving_loads::MovingLoadConfig loads(double v, const std::vector<double>& offsets, double P) {
  moving_loads::MovingLoadConfig m;
  m.speed = v;
  m.start = 0.0;  // the leading load enters the span at t = 0
  m.axle_offsets = offsets;
  m.axle_loads.assign(offsets.size(), P);
  return m;
}

}  // namespace

TEST(ViaductValidation, FirstVerticalFrequencyMatchesClosedForm) {
  bridge::ViaductModel model(test::pinnedSpan(kL, 16));
  const Modes m = model.modes(6);
  // First mode whose midspan vertical component dominates (lateral, torsion and axial modes
  // of the 3D girder are interleaved).
  const Index uz = model.midspanDof(0, 2);
  double f = 0;
  for (Index i = 0; i < m.omega.size(); ++i) {
    if (std::abs(m.shapes(uz, i)) > 0.5 * m.shapes.col(i).cwiseAbs().maxCoeff()) {
      f = m.frequencyHz()(i);
      break;
    }
  }
  std::printf("[figure] f1 FE = %.5f Hz, closed form = %.5f Hz, rel. error = %.2e\n", f, kF1, f / kF1 - 1);
  // Cubic Hermite elements converge as h⁴ in frequency: with 16 elements the error is ~1e-6;
  // 0.5 % is the acceptance bound.
  EXPECT_NEAR(f, kF1, 0.005 * kF1);
}

// Both integration methods against the series: IDA (adaptive BDF) and ARKODE's fixed-step
// SDIRK2 with the step equal to the macro step.
class FrybaAmplification : public ::testing::TestWithParam<std::tuple<IntegrationMethod, double>> {};

TEST_P(FrybaAmplification, MidspanAmplificationMatchesSeries) {
  const auto [method, alpha] = GetParam();
  const double v = 2 * kF1 * kL * alpha;
  const double P = 1e5, w0 = P * kL * kL * kL / (48 * kEI);
  const double T = kL / v, duration = T + 1.5 / kF1;  // passage plus 1.5 free periods
  const double H = std::min(T, 1.0 / kF1) / 400;
  bridge::ViaductConfig c = test::pinnedSpan(kL, 16);
  c.integrator.method = method;
  c.integrator.max_step = H;
  const test::MidspanHistory h = test::runMovingLoads(c, loads(v, {0.0}, P), duration, H);
  double fe = 0, ref = 0;
  for (std::size_t k = 0; k < h.t.size(); ++k) {
    fe = std::max(fe, -h.w[k]);
    ref = std::max(ref, frybaMidspan(h.t[k], v, P, {0.0}));  // series: downward positive
  }
  std::printf("[figure] %s alpha = %.1f: DAF FE = %.5f, Fryba series = %.5f, rel. diff = %.2e\n",
              method == IntegrationMethod::kBdf ? "bdf" : "sdirk", alpha, fe / w0, ref / w0, fe / ref - 1);
  // Sources of difference: FE discretisation (16 elements, ~1e-5 on the dominant mode), time
  // integration (IDA with rtol 1e-8; SDIRK2 with ω₁h ≤ 2π/400, phase error O((ω₁h)²) ≈ 1e-4),
  // and sampling the maximum every H (≤ 3e-5 relative on a sine peak). 1 % is the issue's
  // acceptance bound.
  EXPECT_NEAR(fe, ref, 0.01 * ref);
}
INSTANTIATE_TEST_SUITE_P(SpeedParameters, FrybaAmplification,
                         ::testing::Combine(::testing::Values(IntegrationMethod::kBdf, IntegrationMethod::kSdirk),
                                            ::testing::Values(0.1, 0.3, 0.5, 1.0, 1.5)));

TEST(ViaductValidation, CreepingLoadGivesStaticDeflection) {
  // α = 0.01 with 5 % damping: the dynamic increment is O(α²) = 1e-4 and the entry transient
  // has decayed by e^-8 when the load reaches midspan, so the peak equals PL³/48EI to 0.1 %.
  bridge::ViaductConfig c = test::pinnedSpan(kL, 16);
  c.damping.model = bridge::DampingModel::kRayleigh;
  c.damping.ratio = 0.05;
  c.damping.frequencies = {kF1, 4 * kF1};
  c.integrator.max_step = 0.01;
  const double alpha = 0.01, v = 2 * kF1 * kL * alpha, P = 1e5;
  const test::MidspanHistory h = test::runMovingLoads(c, loads(v, {0.0}, P), kL / v, 0.005);
  double peak = 0;
  for (double w : h.w) peak = std::max(peak, -w);
  const double exact = P * kL * kL * kL / (48 * kEI);
  std::printf("[figure] creeping load: peak = %.6e m, PL^3/48EI = %.6e m, rel. diff = %.2e\n", peak, exact, peak / exact - 1);
  EXPECT_NEAR(peak, exact, 1e-3 * exact);
}

TEST(ViaductValidation, EquallySpacedLoadsBuildUpResonanceAtF1TimesSpacing) {
  // Loads spaced d = 24 m at v = f1·d enter one period apart: each leaves free vibration in
  // phase with the last, so the residual amplitude after N loads grows N-fold (undamped).
  const double d = 24.0, P = 1e5;
  auto residual = [&](double v, int n) {
    std::vector<double> offs;
    for (int i = 0; i < n; ++i) offs.push_back(i * d);
    const double t_last = (kL + (n - 1) * d) / v;
    const double H = 1.0 / kF1 / 200;
    const test::MidspanHistory h = test::runMovingLoads(test::pinnedSpan(kL, 16), loads(v, offs, P), t_last + 2.0 / kF1, H);
    std::vector<double> delays;
    for (double o : offs) delays.push_back(o / v);
    double fe = 0, ref = 0, max_dev = 0;
    for (std::size_t k = 0; k < h.t.size(); ++k) {
      const double r = -frybaMidspan(h.t[k], v, P, delays);  // series: downward positive
      if (h.t[k] > t_last) {
        fe = std::max(fe, std::abs(h.w[k]));
        ref = std::max(ref, std::abs(r));
      }
      max_dev = std::max(max_dev, std::abs(h.w[k] - r));
    }
    return std::array<double, 3>{fe, ref, max_dev};
  };
  const double v_res = kF1 * d;
  const auto one = residual(v_res, 1), ten = residual(v_res, 10), off = residual(0.8 * v_res, 10);
  std::printf("[figure] resonance v = f1*d = %.2f m/s: residual amplitude 1 load = %.4e m, 10 loads = %.4e m "
              "(ratio %.3f), series 10 loads = %.4e m; off resonance (0.8 v) 10 loads = %.4e m\n",
              v_res, one[0], ten[0], ten[0] / one[0], ten[1], off[0]);
  // Whole history against the superposed series: within 1 % of the peak (same error budget
  // as the single-load test).
  EXPECT_LT(ten[2], 0.01 * ten[1]);
  // Build-up: mode 1 dominates the free vibration (higher odd modes < 1 %), so the ratio is
  // 10 within a few per cent.
  EXPECT_NEAR(ten[0] / one[0], 10.0, 0.3);
  EXPECT_GT(ten[0], 3.0 * off[0]);
}
