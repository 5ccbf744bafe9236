#include "coupling/wheel_rail/kalker.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hstsim::wheel_rail {
namespace {

// Kalker, J.J. (1990) Three-dimensional elastic bodies in rolling contact, table E.3, as copied in
// shared/reference/vehicle_wheel_rail.md §5 (C33 there marked "recall"). Rows: a/b = 0.1 … 1.0,
// then b/a = 0.9 … 0.1, so one row position (0 … 18) runs monotonically from long-lateral to
// long-rolling ellipses. Columns per coefficient: ν = 0, 0.25, 0.5. The b/a = 0.8 C23 row is the
// original (1.58 1.75 1.94); a public C++ port carries a typo there.
constexpr int rows = 19;
constexpr double table[rows][4][3] = {
    // C11               C22                 C23                   C33
    {{2.51, 3.31, 4.85}, {2.51, 2.52, 2.53}, {0.334, 0.473, 0.731}, {6.42, 8.28, 11.7}},    // a/b = 0.1
    {{2.59, 3.37, 4.81}, {2.59, 2.63, 2.66}, {0.483, 0.603, 0.809}, {3.46, 4.27, 5.66}},    // 0.2
    {{2.68, 3.44, 4.80}, {2.68, 2.75, 2.81}, {0.607, 0.715, 0.889}, {2.49, 2.96, 3.72}},    // 0.3
    {{2.78, 3.53, 4.82}, {2.78, 2.88, 2.98}, {0.720, 0.823, 0.977}, {2.02, 2.32, 2.77}},    // 0.4
    {{2.88, 3.62, 4.83}, {2.88, 3.01, 3.14}, {0.827, 0.929, 1.07}, {1.74, 1.93, 2.22}},     // 0.5
    {{2.98, 3.72, 4.91}, {2.98, 3.14, 3.31}, {0.930, 1.03, 1.18}, {1.56, 1.68, 1.86}},      // 0.6
    {{3.09, 3.81, 4.97}, {3.09, 3.28, 3.48}, {1.03, 1.14, 1.29}, {1.43, 1.50, 1.60}},       // 0.7
    {{3.19, 3.91, 5.05}, {3.19, 3.41, 3.65}, {1.13, 1.25, 1.40}, {1.34, 1.37, 1.42}},       // 0.8
    {{3.29, 4.01, 5.12}, {3.29, 3.54, 3.82}, {1.23, 1.36, 1.51}, {1.27, 1.27, 1.27}},       // 0.9
    {{3.40, 4.12, 5.20}, {3.40, 3.67, 3.98}, {1.33, 1.47, 1.63}, {1.21, 1.19, 1.16}},       // a/b = 1.0
    {{3.51, 4.22, 5.30}, {3.51, 3.81, 4.16}, {1.44, 1.59, 1.77}, {1.16, 1.11, 1.06}},       // b/a = 0.9
    {{3.65, 4.36, 5.42}, {3.65, 3.99, 4.39}, {1.58, 1.75, 1.94}, {1.10, 1.04, 0.954}},      // 0.8
    {{3.82, 4.54, 5.58}, {3.82, 4.21, 4.67}, {1.76, 1.95, 2.18}, {1.05, 0.965, 0.852}},     // 0.7
    {{4.06, 4.78, 5.80}, {4.06, 4.50, 5.04}, {2.01, 2.23, 2.50}, {1.01, 0.892, 0.751}},     // 0.6
    {{4.37, 5.10, 6.11}, {4.37, 4.90, 5.56}, {2.35, 2.62, 2.96}, {0.958, 0.819, 0.650}},    // 0.5
    {{4.84, 5.57, 6.57}, {4.84, 5.48, 6.31}, {2.88, 3.24, 3.70}, {0.912, 0.747, 0.549}},    // 0.4
    {{5.57, 6.34, 7.34}, {5.57, 6.40, 7.51}, {3.79, 4.32, 5.01}, {0.868, 0.674, 0.446}},    // 0.3
    {{6.96, 7.78, 8.82}, {6.96, 8.14, 9.79}, {5.72, 6.63, 7.89}, {0.828, 0.601, 0.341}},    // 0.2
    {{10.7, 11.7, 12.9}, {10.7, 12.8, 16.0}, {12.2, 14.6, 18.0}, {0.795, 0.526, 0.228}},    // b/a = 0.1
};

}  // namespace

KalkerCoefficients kalkerCoefficients(double a_over_b, double poisson) {
  if (!(a_over_b > 0.0) || !std::isfinite(a_over_b))
    throw std::invalid_argument("kalkerCoefficients: a/b must be positive, got " + std::to_string(a_over_b));
  if (!(poisson >= 0.0 && poisson <= 0.5))
    throw std::invalid_argument("kalkerCoefficients: Poisson ratio must be in [0, 0.5], got " +
                                std::to_string(poisson));
  // Kalker's asymptotic expressions for g → 0 are not used: their exact form could not be
  // established from the sources at hand, so below g = 0.1 (ellipses more elongated than 10:1,
  // rare in wheel–rail contact) the g = 0.1 row is used. The clamp is continuous at g = 0.1.
  const double g = std::max(std::min(a_over_b, 1.0 / a_over_b), 0.1);
  const double pos = a_over_b <= 1.0 ? 10.0 * g - 1.0 : 19.0 - 10.0 * g;
  const int i = std::min(static_cast<int>(pos), rows - 2);
  const double t = pos - i;
  // Lagrange weights of the parabola in ν on 1/C through ν = 0, 1/4, 1/2.
  const double nu = poisson;
  const double w[3] = {8.0 * (nu - 0.25) * (nu - 0.5), -16.0 * nu * (nu - 0.5), 8.0 * nu * (nu - 0.25)};
  double c[4];
  for (int k = 0; k < 4; ++k) {
    double inv = 0.0;
    for (int j = 0; j < 3; ++j) inv += w[j] / ((1.0 - t) * table[i][k][j] + t * table[i + 1][k][j]);
    c[k] = 1.0 / inv;
  }
  return {c[0], c[1], c[2], c[3]};
}

CreepForce kalkerLinear(const ContactPatch& patch, const Creepage& s, const KalkerCoefficients& k,
                        double shear_modulus) {
  const double c2 = patch.a * patch.b, c = std::sqrt(c2), g = shear_modulus;
  return {-g * c2 * k.c11 * s.xi, -g * c2 * k.c22 * s.eta - g * c2 * c * k.c23 * s.phi,
          g * c2 * c * k.c23 * s.eta - g * c2 * c2 * k.c33 * s.phi};
}

}  // namespace hstsim::wheel_rail
