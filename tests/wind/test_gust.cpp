// Gusts as data (aerodynamics.md §4, §11 check 13).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "hstsim/core/error.hpp"
#include "hstsim/core/schema_validation.hpp"
#include "subsystems/wind/gust.hpp"
#include "subsystems/wind/wind_field.hpp"

namespace hstsim::wind {
namespace {


WindConfig crosswindWith(GustShape shape) {
  WindConfig w;
  w.mean.speed = 20.0;
  w.mean.direction = 90.0;
  GustConfig g;
  g.shape = shape;
  g.centre = 500.0;
  g.amplitude = shape == GustShape::kChineseHat ? 0.0 : 8.0;
  g.length = 200.0;
  w.gust = g;
  return w;
}

// Speed of the horizontal air velocity (the mean wind is from the left: air moves along −y).
double horizontalSpeed(const WindField& f, double t, double s, double z) {
  const AirVelocity a = f.velocity(t, s, z);
  return std::hypot(a.x, a.y);
}

// The peak sits at the centre: there the increment is the amplitude, everywhere else below it.
TEST(Gust, EveryShapePeaksAtItsCentre) {
  for (GustShape shape : {GustShape::kChineseHat, GustShape::kOneMinusCosine, GustShape::kIecEog}) {
    const WindConfig w = crosswindWith(shape);
    const auto field = makeWindField(w);
    const Gust g(*w.gust, w.mean);
    const double peak = horizontalSpeed(*field, 0.0, 500.0, 4.0);
    EXPECT_NEAR(peak, 20.0 + g.peakIncrement(), 1e-12);
    for (double s = 300.0; s <= 700.0; s += 0.37)
      if (std::abs(s - 500.0) > 1e-9) {
        EXPECT_LT(horizontalSpeed(*field, 0.0, s, 4.0), peak) << static_cast<int>(shape) << " at " << s;
      }
  }
  // Chinese hat default: A·I_u·ū = 3.0·0.15·20 = 9 m/s (chosen constants).
  EXPECT_NEAR(Gust(*crosswindWith(GustShape::kChineseHat).gust, crosswindWith(GustShape::kChineseHat).mean).peakIncrement(), 9.0, 1e-12);
}

// §4: at τ = 0 the Chinese hat reduces to Δu = (û − ū)·exp(−|s|/ℓ_g), ℓ_g = ū/(2π f_c C_s); with
// time dependence the decay in τ is C_t 2π f_c.
TEST(Gust, ChineseHatReducesToTheExponentialAtThePeakTime) {
  WindConfig w = crosswindWith(GustShape::kChineseHat);
  w.gust->chinese_hat.characteristic_frequency = 0.05;
  w.gust->chinese_hat.space_decay = 1.3;
  const Gust g(*w.gust, w.mean);
  const double lg = 20.0 / (2 * std::numbers::pi * 0.05 * 1.3);
  for (double s : {-300.0, -40.0, 0.0, 12.5, 170.0}) EXPECT_NEAR(g.at(0.0, 500.0 + s).speed, 9.0 * std::exp(-std::abs(s) / lg), 1e-12);
  w.gust->stationary = false;
  w.gust->peak_time = 2.0;
  const Gust gt(*w.gust, w.mean);
  const double at = 1.0 * 2 * std::numbers::pi * 0.05;
  EXPECT_NEAR(gt.at(5.0, 500.0).speed, 9.0 * std::exp(-3.0 * at), 1e-12);
  EXPECT_NEAR(gt.at(5.0, 560.0).speed, 9.0 * std::exp(-std::hypot(3.0 * at, 60.0 / lg)), 1e-12);
  // Its extent (1 % of the peak): 2 ln(100) ℓ_g.
  EXPECT_NEAR(gustExtent(w), 2 * std::log(100.0) * lg, 1e-9);
}

// §11.13: a tabulated gust equal to an analytic one gives identical field values at the table's
// points (bitwise: the interpolation weight there is exactly 0) and, between them, the linear
// interpolation's error bound h²/8·max|u''| (u'' = Δû/ℓ_g² for the exponential).
TEST(Gust, TableEqualToTheChineseHatGivesTheSameField) {
  const WindConfig analytic = crosswindWith(GustShape::kChineseHat);
  const Gust hat(*analytic.gust, analytic.mean);
  WindConfig tabulated = analytic;
  tabulated.gust->shape = GustShape::kTable;
  const double h = 0.5;
  for (int i = 0; i <= 1600; ++i) {
    const double s = -400.0 + h * i;  // exact in binary, and so are 500 + s and (500 + s) − 500
    tabulated.gust->table_position.push_back(s);
    tabulated.gust->table_speed.push_back(hat.at(0.0, 500.0 + s).speed);
  }
  const auto fa = makeWindField(analytic), ft = makeWindField(tabulated);
  const double lg = 20.0 / (2 * std::numbers::pi * 0.1);
  for (std::size_t i = 0; i < tabulated.gust->table_position.size(); i += 7) {
    const double s = 500.0 + tabulated.gust->table_position[i];
    for (double z : {2.0, 4.0, 9.0}) {
      const AirVelocity a = fa->velocity(1.5, s, z), b = ft->velocity(1.5, s, z);
      EXPECT_EQ(a.x, b.x);
      EXPECT_EQ(a.y, b.y);
      EXPECT_EQ(a.z, b.z);
    }
  }
  for (double s = 101.3; s < 899.0; s += 3.7)
    EXPECT_NEAR(horizontalSpeed(*fa, 0, s, 4.0), horizontalSpeed(*ft, 0, s, 4.0), h * h / 8 * 9.0 / (lg * lg) * (1 + 1e-9) + 1e-12);
}

// §11.13: car k, at x_k(t) = x_0 − ΔL_k + v t, meets the gust centre at t = (x_g − x_0 + ΔL_k)/v:
// the moving point sees its maximum there (sampled every 0.1 ms: ±0.05 ms).
TEST(Gust, AMovingPointMeetsThePeakWhenItPassesTheCentre) {
  const auto field = makeWindField(crosswindWith(GustShape::kOneMinusCosine));
  const double x0 = 100.0, v = 83.33;
  for (double dl : {0.0, 25.0, 50.0}) {
    double best = -1, t_best = 0;
    for (int i = 0; i < 100000; ++i) {
      const double t = 1e-4 * i, u = horizontalSpeed(*field, t, x0 - dl + v * t, 4.0);
      if (u > best) best = u, t_best = t;
    }
    EXPECT_NEAR(t_best, (500.0 - x0 + dl) / v, 0.5e-4);
  }
}

TEST(Gust, IecEogShapeAndTimeForm) {
  // −0.37 sin(3πξ)(1 − cos 2πξ) peaks at ξ = ½ with 0.74 and dips to −0.268 (normalised: −0.3622).
  EXPECT_NEAR(iecEogShape(0.5), 1.0, 1e-15);
  double lo = 1;
  for (double xi = 0; xi <= 1; xi += 1e-5) lo = std::min(lo, iecEogShape(xi));
  EXPECT_NEAR(lo * 0.74, -0.26806, 1e-5);
  EXPECT_EQ(iecEogShape(-0.1), 0.0);
  EXPECT_EQ(iecEogShape(1.1), 0.0);
  // As time: uniform along the line, peak at peak_time; T = 10.5 s.
  WindConfig w = crosswindWith(GustShape::kIecEog);
  w.gust->stationary = false;
  w.gust->peak_time = 20.0;
  const Gust g(*w.gust, w.mean);
  EXPECT_NEAR(g.at(20.0, 0.0).speed, 8.0, 1e-12);
  EXPECT_NEAR(g.at(20.0, 1234.0).speed, 8.0, 1e-12);
  EXPECT_EQ(g.at(20.0 - 5.26, 0.0).speed, 0.0);
  // As space via s = ū τ: length 0 → ū T = 210 m.
  WindConfig ws = crosswindWith(GustShape::kIecEog);
  ws.gust->length = 0;
  EXPECT_NEAR(Gust(*ws.gust, ws.mean).length(), 210.0, 1e-12);
  EXPECT_NEAR(Gust(*ws.gust, ws.mean).at(0, 500.0 + 210.0 * 0.1).speed, 8.0 * iecEogShape(0.6), 1e-12);
}

// A table with a direction turn: at the centre the wind comes from β_w + Δβ with ū + Δu.
TEST(Gust, TableDirectionTurnsTheWind) {
  WindConfig w = crosswindWith(GustShape::kTable);
  w.gust->table_position = {-50.0, 0.0, 50.0};
  w.gust->table_speed = {0.0, 6.0, 0.0};
  w.gust->table_direction = {0.0, -30.0, 0.0};
  const auto f = makeWindField(w);
  const AirVelocity a = f->velocity(0, 500.0, 4.0);
  EXPECT_NEAR(a.x, -26.0 * std::cos(60.0 * std::numbers::pi / 180), 1e-12);
  EXPECT_NEAR(a.y, -26.0 * std::sin(60.0 * std::numbers::pi / 180), 1e-12);
  const AirVelocity b = f->velocity(0, 525.0, 4.0);  // half way: Δu = 3, Δβ = −15°
  EXPECT_NEAR(std::atan2(-b.y, -b.x) * 180 / std::numbers::pi, 75.0, 1e-12);
  EXPECT_NEAR(std::hypot(b.x, b.y), 23.0, 1e-12);
  const AirVelocity c = f->velocity(0, 600.0, 4.0);  // outside: the mean wind
  EXPECT_NEAR(c.x, 0.0, 1e-12);
  EXPECT_NEAR(c.y, -20.0, 1e-12);
}

// The gust scales with height like the mean wind (power law).
TEST(Gust, ScalesWithHeightLikeTheMeanWind) {
  WindConfig w = crosswindWith(GustShape::kOneMinusCosine);
  w.mean.profile = HeightProfile::kPowerLaw;
  const auto f = makeWindField(w);
  const double r = std::pow(12.0 / 4.0, 0.16);
  EXPECT_NEAR(horizontalSpeed(*f, 0, 500.0, 12.0), 28.0 * r, 1e-12);
}

TEST(Gust, BadTablesAreInputErrorsWithTheKeyPath) {
  WindConfig w = crosswindWith(GustShape::kTable);
  w.gust->table_position = {0.0, 10.0, 5.0};
  w.gust->table_speed = {0.0, 1.0, 0.0};
  try {
    makeWindField(w);
    FAIL() << "unordered table accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("wind.gust.table_position"), std::string::npos) << e.what();
  }
  w.gust->table_position = {0.0, 5.0, 10.0};
  w.gust->table_speed = {0.0, 1.0};
  EXPECT_THROW(makeWindField(w), InputError);
  WindConfig d = crosswindWith(GustShape::kChineseHat);
  d.mean.direction = 360.0;
  try {
    makeWindField(d);
    FAIL() << "direction 360 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("wind.mean.direction"), std::string::npos) << e.what();
  }
}

TEST(Gust, DescribeMarksTheChosenConstants) {
  const auto f = makeWindField(crosswindWith(GustShape::kChineseHat));
  bool marked = false, model = false;
  for (const auto& [k, v] : f->describe()) {
    marked = marked || (k == "wind_gust_chinese_hat" && v.find("chosen - not EN 14067-6 Annex values") != std::string::npos);
    model = model || (k == "wind_model" && v == "steady + gust");
  }
  EXPECT_TRUE(marked);
  EXPECT_TRUE(model);
}

}  // namespace
}  // namespace hstsim::wind
