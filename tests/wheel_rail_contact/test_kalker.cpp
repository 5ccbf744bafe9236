// Kalker coefficients: table reproduction, ν-parabola, smooth interpolation in g, clamp below 0.1.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "coupling/wheel_rail/kalker.hpp"

namespace wr = hstsim::wheel_rail;

namespace {

double get(const wr::KalkerCoefficients& c, int k) { return k == 0 ? c.c11 : k == 1 ? c.c22 : k == 2 ? c.c23 : c.c33; }

// Rows typed again from shared/reference/vehicle_wheel_rail.md §5 (not taken from kalker.cpp):
// a/b = 0.1, 0.5, 1.0, b/a = 0.8 (the row with a typo in a public port), b/a = 0.1.
struct Row {
  double a_over_b;
  double c[4][3];  // C11, C22, C23, C33 at ν = 0, 0.25, 0.5
};
const Row rows[] = {
    {0.1, {{2.51, 3.31, 4.85}, {2.51, 2.52, 2.53}, {0.334, 0.473, 0.731}, {6.42, 8.28, 11.7}}},
    {0.5, {{2.88, 3.62, 4.83}, {2.88, 3.01, 3.14}, {0.827, 0.929, 1.07}, {1.74, 1.93, 2.22}}},
    {1.0, {{3.40, 4.12, 5.20}, {3.40, 3.67, 3.98}, {1.33, 1.47, 1.63}, {1.21, 1.19, 1.16}}},
    {1 / 0.8, {{3.65, 4.36, 5.42}, {3.65, 3.99, 4.39}, {1.58, 1.75, 1.94}, {1.10, 1.04, 0.954}}},
    {1 / 0.1, {{10.7, 11.7, 12.9}, {10.7, 12.8, 16.0}, {12.2, 14.6, 18.0}, {0.795, 0.526, 0.228}}},
};

}  // namespace

TEST(Kalker, ReproducesTableRows) {
  // The row position 10g − 1 (or 19 − 10g) is computed in floating point and may sit an ulp
  // off the integer; the interpolation weight is then ~1e-15: 1e-12 relative is rounding only.
  for (const Row& r : rows)
    for (int j = 0; j < 3; ++j) {
      const auto c = wr::kalkerCoefficients(r.a_over_b, 0.25 * j);
      for (int k = 0; k < 4; ++k) EXPECT_NEAR(get(c, k) / r.c[k][j], 1, 1e-12) << r.a_over_b << " ν " << 0.25 * j << " C" << k;
    }
}

TEST(Kalker, ParabolaInPoissonOnInverse) {
  // At a table row and ν = 0.28 the coefficient is the Lagrange parabola of 1/C through the
  // three columns (sheet formula, evaluated here by hand): rounding only, 1e-13.
  const double nu = 0.28;
  for (const Row& r : rows) {
    const auto c = wr::kalkerCoefficients(r.a_over_b, nu);
    for (int k = 0; k < 4; ++k) {
      const double inv = 8 * (nu - 0.25) * (nu - 0.5) / r.c[k][0] - 16 * nu * (nu - 0.5) / r.c[k][1] +
                         8 * nu * (nu - 0.25) / r.c[k][2];
      EXPECT_NEAR(get(c, k) * inv, 1, 1e-13) << r.a_over_b << " C" << k;
    }
  }
}

TEST(Kalker, LinearInGBetweenRowsAndMonotone) {
  // Halfway between rows a/b = 0.5 and 0.6 at ν = 0: the mean of the two rows (C11: 2.93).
  EXPECT_NEAR(wr::kalkerCoefficients(0.55, 0).c11, 0.5 * (2.88 + 2.98), 1e-12);
  // Halfway between b/a = 0.3 and 0.2 (g linear on the b/a side, not a/b): C22 at ν = 0.5.
  EXPECT_NEAR(wr::kalkerCoefficients(1 / 0.25, 0.5).c22, 0.5 * (7.51 + 9.79), 1e-12);
  // Between any two rows C11 and C22 are monotone in g and stay within the row values, for the
  // table's ν and the steel value 0.28 (the ν-parabola mixes columns with weights of both signs).
  for (double nu : {0.0, 0.25, 0.28, 0.5})
    for (int side = 0; side < 2; ++side)
      for (int row = 1; row < 10; ++row) {
        const auto ratio = [&](double g) { return side == 0 ? g : 1 / g; };
        const double g0 = 0.1 * row, g1 = 0.1 * (row + 1);
        for (int k = 0; k < 2; ++k) {
          const double v0 = get(wr::kalkerCoefficients(ratio(g0), nu), k);
          const double v1 = get(wr::kalkerCoefficients(ratio(g1), nu), k);
          double prev = v0;
          for (int i = 1; i <= 20; ++i) {
            const double v = get(wr::kalkerCoefficients(ratio(g0 + (g1 - g0) * i / 20.0), nu), k);
            EXPECT_GE((v - prev) * (v1 - v0), -1e-12) << "ν " << nu << " side " << side << " row " << row;
            EXPECT_GE(v, std::min(v0, v1) - 1e-12);
            EXPECT_LE(v, std::max(v0, v1) + 1e-12);
            prev = v;
          }
        }
      }
}

TEST(Kalker, ContinuousAtCircleAndClampedBelowTenth) {
  const auto lo = wr::kalkerCoefficients(1 - 1e-9, 0.28), hi = wr::kalkerCoefficients(1 + 1e-9, 0.28);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(get(lo, k), get(hi, k), 1e-7);  // slopes are O(1) per unit g
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(get(wr::kalkerCoefficients(0.05, 0.28), k), get(wr::kalkerCoefficients(0.1, 0.28), k));
    EXPECT_EQ(get(wr::kalkerCoefficients(20.0, 0.28), k), get(wr::kalkerCoefficients(10.0, 0.28), k));
  }
  EXPECT_THROW(wr::kalkerCoefficients(0, 0.28), std::invalid_argument);
  EXPECT_THROW(wr::kalkerCoefficients(1, 0.6), std::invalid_argument);
  EXPECT_THROW(wr::kalkerCoefficients(1, -0.1), std::invalid_argument);
}
