// The line's sections (issue 19): a measured irregularity per section joined to its neighbours,
// and the speed profile's braking curve and motion, against independent calculations.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "hstsim/core/error.hpp"
#include "subsystems/line/line_sections.hpp"

namespace ln = hstsim::line;

namespace {

constexpr double kPi = std::numbers::pi;

// A smooth "measured" signal per component: two waves of 3 m and 11 m [chosen: inside the
// generated band, the 3 m one short enough for the interpolation error to show], amplitude 1 mm.
double signal(int comp, double s) {
  return 1e-3 * (std::sin(2 * kPi * s / 3.0 + comp) + 0.5 * std::cos(2 * kPi * s / 11.0 - comp));
}

// The signal sampled from `start` at `spacing`, n samples, as measured samples.
ln::MeasuredField measured(const std::string& name, double start, double spacing, int n) {
  std::array<std::vector<double>, 4> c;
  for (int comp = 0; comp < 4; ++comp)
    for (int j = 0; j < n; ++j) c[static_cast<std::size_t>(comp)].push_back(signal(comp, start + spacing * j));
  return {name, ln::TrackIrregularity(start, spacing, std::move(c), name)};
}

ln::LineSection section(double from, double to, const std::string& file = "") {
  ln::LineSection s;
  s.from = from, s.to = to;
  if (!file.empty()) {
    ln::SectionIrregularity ir;
    ir.file = file;
    s.irregularity = ir;
  }
  return s;
}

}  // namespace

// On the line's grid (the same spacing, its points on the file's), the composed samples inside
// the measured section are the file's, bit for bit, so the cars' input (the same Catmull-Rom on
// the same samples) is the file's own interpolation.
TEST(LineSections, MeasuredSectionOnTheLinesGridIsTheFilesSamples) {
  const std::vector<ln::LineSection> sections = {section(0, 100), section(100, 300, "m.txt"), section(300, 400)};
  ln::IrregularityConfig sampling;  // spacing 0.25 m
  const std::vector<ln::MeasuredField> files = {measured("m.txt", 90.0, 0.25, 881)};  // 90 .. 310 m
  const auto t = ln::composeIrregularity(sections, std::nullopt, 20.0, files);
  ASSERT_TRUE(t.has_value());
  int checked = 0;
  for (double s = 110.0; s <= 290.0; s += 0.25, ++checked)
    for (int comp = 0; comp < 4; ++comp) {
      const auto c = static_cast<ln::IrregularityComponent>(comp);
      EXPECT_EQ(t->component(c, s), files[0].samples.component(c, s)) << s;
    }
  // Between the samples: the cubic on four samples, all the files' a sample away from the blends.
  for (double s = 110.5; s <= 289.5; s += 0.0371) EXPECT_EQ(t->at(s).z_left, files[0].samples.at(s).z_left) << s;
  EXPECT_GT(checked, 700);
  EXPECT_NE(t->source().find("measured m.txt"), std::string::npos) << t->source();
}

// A file at another spacing (0.1 m) is interpolated onto the line's 0.25 m grid and the cars
// interpolate that grid again: the error against the signal itself is bounded by Catmull-Rom's,
// |e| <= (4/81) h^3 M3 + h^4 M4 / 384 (the cubic Hermite error with the central-difference
// slopes' h^2 M3 / 6 error carried by the Hermite slope basis, max 4/27 h), for the line's h and
// for the file's h_f carried through the line's weights (their absolute sum <= 1.25): bound
// e(h) + 1.25 e(h_f), with M3, M4 the signal's third and fourth derivative bounds.
TEST(LineSections, MeasuredSectionAtAnotherSpacingWithinTheInterpolationBound) {
  const std::vector<ln::LineSection> sections = {section(0, 100), section(100, 300, "m.txt"), section(300, 400)};
  const std::vector<ln::MeasuredField> files = {measured("m.txt", 95.0, 0.1, 2101)};  // 95 .. 305 m
  const auto t = ln::composeIrregularity(sections, std::nullopt, 20.0, files);
  ASSERT_TRUE(t.has_value());
  const double k1 = 2 * kPi / 3.0, k2 = 2 * kPi / 11.0;
  const double M3 = 1e-3 * (std::pow(k1, 3) + 0.5 * std::pow(k2, 3)), M4 = 1e-3 * (std::pow(k1, 4) + 0.5 * std::pow(k2, 4));
  auto e = [&](double h) { return 4.0 / 81.0 * h * h * h * M3 + std::pow(h, 4) * M4 / 384.0; };
  const double bound = e(0.25) + 1.25 * e(0.1);
  double worst = 0;
  for (double s = 110.0; s <= 290.0; s += 0.0137)
    for (int comp = 0; comp < 4; ++comp) worst = std::max(worst, std::abs(t->component(static_cast<ln::IrregularityComponent>(comp), s) - signal(comp, s)));
  std::printf("[figure] measured 0.1 m file on the 0.25 m grid: worst error %.3e m, bound %.3e m (amplitude 1.5e-3 m)\n", worst, bound);
  EXPECT_LE(worst, bound);
  EXPECT_GT(worst, 0.05 * bound);  // the bound is not vacuous
}

// The blend at the boundary: a measured section next to perfect rails (no line irregularity) is
// w(s) times the file, w = (1 - cos(pi (d + L/2) / L)) / 2 across the 20 m blend (d from the
// boundary), 1/2 at it; two measured sections are (1 - w) a + w b. Beyond a file's end, inside
// the blend, its end value is held (no step); outside the blends each field is alone.
TEST(LineSections, MeasuredSectionsJoinTheirNeighboursByTheRaisedCosine) {
  const double L = 20.0;
  const std::vector<ln::LineSection> sections = {section(0, 100), section(100, 200, "a.txt"), section(200, 300, "b.txt")};
  const ln::MeasuredField a = measured("a.txt", 90.0, 0.25, 481);   // 90 .. 210 m
  std::array<std::vector<double>, 4> cb;
  for (int comp = 0; comp < 4; ++comp)
    for (int j = 0; j < 401; ++j) cb[static_cast<std::size_t>(comp)].push_back(2e-3 * std::cos(0.3 * (200.0 + 0.25 * j) + comp));  // 200 .. 300 m
  const ln::MeasuredField b{"b.txt", ln::TrackIrregularity(200.0, 0.25, std::move(cb), "b.txt")};
  const auto t = ln::composeIrregularity(sections, std::nullopt, L, {a, b});
  ASSERT_TRUE(t.has_value());
  auto w = [&](double d) { return 0.5 * (1.0 - std::cos(kPi * (d + 0.5 * L) / L)); };
  for (int comp = 0; comp < 4; ++comp) {
    const auto c = static_cast<ln::IrregularityComponent>(comp);
    for (double s = 88.0; s <= 112.0; s += 0.25) {
      // a starts at 90 m: before it, inside the blend, its first sample is held.
      const double as = a.samples.component(c, std::max(s, 90.0));
      const double expected = std::abs(s - 100.0) < 0.5 * L ? w(s - 100.0) * as : (s < 100.0 ? 0.0 : as);
      EXPECT_NEAR(t->component(c, s), expected, 1e-18) << s;
    }
    EXPECT_NEAR(t->component(c, 100.0), 0.5 * a.samples.component(c, 100.0), 1e-18);
    for (double s = 188.0; s <= 212.0; s += 0.25) {
      // b starts at 200 m: before it, inside the blend, its first sample is held.
      const double bs = b.samples.component(c, std::max(s, 200.0)), as = a.samples.component(c, std::min(s, 210.0));
      const double expected = std::abs(s - 200.0) < 0.5 * L ? (1.0 - w(s - 200.0)) * as + w(s - 200.0) * bs : (s < 200.0 ? as : bs);
      EXPECT_NEAR(t->component(c, s), expected, 1e-18) << s;
    }
  }
  // A file missing from the measured set is an error, not perfect rails.
  EXPECT_THROW(ln::composeIrregularity(sections, std::nullopt, L, {a}), hstsim::InputError);
}

// The braking curve against a brute-force minimum over s' sampled every 1 mm and at the
// profile's points (independent: the definition min sqrt(V(s')^2 + 2 b (s' - s)) itself). Where
// the minimum is at a point it is sampled exactly; inside a piece the curve is stationary there,
// so the 1 mm sampling misses it by O(b^2/V^3 × (0.5 mm)^2 / ...) < 1e-8 m/s: 1e-6.
TEST(SpeedProfile, BrakingCurveIsTheMinimumOverTheProfileAhead) {
  ln::SpeedProfile p;
  p.chainage = {0, 500, 520, 900, 1400, 1500, 2000};
  p.speed = {80, 80, 50, 50, 20, 60, 60};  // a steep drop, a gentle ramp (the stationary point inside), a rise
  for (double b : {0.3, 0.5, 1.0})
    for (double s : {-100.0, 0.0, 250.0, 505.0, 700.0, 1000.0, 1390.0, 1450.0, 2500.0}) {
      double brute = 1e30;
      auto try_at = [&](double x) { brute = std::min(brute, std::sqrt(p.at(x) * p.at(x) + 2 * b * (x - s))); };
      for (long k = 0; s + 1e-3 * static_cast<double>(k) <= std::max(s, 2100.0); ++k) try_at(s + 1e-3 * static_cast<double>(k));
      for (double x : p.chainage)
        if (x >= s) try_at(x);
      EXPECT_NEAR(p.brakingCurve(s, b), brute, 1e-6) << "b " << b << " s " << s;
      EXPECT_LE(p.brakingCurve(s, b), brute + 1e-12);
    }
  EXPECT_EQ(p.lowestOver(400, 600), 50.0);
  EXPECT_EQ(p.lowestOver(1450, 1460), p.at(1450));
  EXPECT_TRUE(!p.uniform());
}

// The profile's motion ds/dt = V(s) in closed form against classical RK4 at 1 ms (its error
// ~ (k h)^4 per step, k <= 0.075 1/s here: 1e-9 m over the run).
TEST(SpeedProfile, ChainageAfterSolvesTheProfilesMotion) {
  ln::SpeedProfile p;
  p.chainage = {100, 500, 520, 900, 1400};
  p.speed = {80, 80, 50, 50, 20};
  for (double T : {0.5, 5.0, 12.0, 40.0}) {
    double s = 0.0;
    const double h = 1e-3;
    for (long k = 0; k < std::lround(T / h); ++k) {
      const double k1 = p.at(s), k2 = p.at(s + 0.5 * h * k1), k3 = p.at(s + 0.5 * h * k2), k4 = p.at(s + h * k3);
      s += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    EXPECT_NEAR(p.chainageAfter(0.0, T), s, 1e-6) << T;
  }
}
