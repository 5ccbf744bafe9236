#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "hstsim/core/frame_element.hpp"
#include "hstsim/core/modal.hpp"

using namespace hstsim;

namespace {
// Fixed–fixed spring–mass chain of n equal masses: ω_j = 2√(k/m) sin(jπ/(2(n+1))) exactly.
void chain(Index n, double k, double m, SparseMatrix& K, SparseMatrix& M) {
  TripletAssembler a(n), b(n);
  for (Index i = 0; i < n; ++i) {
    a.add(i, i, 2 * k);
    if (i + 1 < n) a.add(i, i + 1, -k), a.add(i + 1, i, -k);
    b.add(i, i, m);
  }
  K = a.build();
  M = b.build();
}
}  // namespace

class ModalChain : public ::testing::TestWithParam<Index> {};

TEST_P(ModalChain, FrequenciesMatchClosedFormAndShapesAreMassNormalised) {
  const Index n = GetParam();  // 50 -> dense path, 1000 -> sparse shift-invert path
  const double k = 1e6, m = 10.0;
  SparseMatrix K, M;
  chain(n, k, m, K, M);
  const Modes modes = lowestModes(K, M, 6);
  for (int j = 1; j <= 6; ++j) {
    const double exact = 2 * std::sqrt(k / m) * std::sin(j * std::numbers::pi / (2.0 * (n + 1)));
    EXPECT_NEAR(modes.omega(j - 1), exact, 1e-8 * exact) << "mode " << j;
  }
  const Matrix g = modes.shapes.transpose() * (M * modes.shapes);
  EXPECT_LT((g - Matrix::Identity(6, 6)).norm(), 1e-9);
}
INSTANTIATE_TEST_SUITE_P(DenseAndSparse, ModalChain, ::testing::Values(Index{50}, Index{1000}));

TEST(Damping, RayleighMeetsTheRatioAtBothFrequencies) {
  const auto [a, b] = rayleighCoefficients(2.0, 0.02, 20.0, 0.05);
  for (auto [f, z] : {std::pair{2.0, 0.02}, std::pair{20.0, 0.05}}) {
    const double w = 2 * std::numbers::pi * f;
    EXPECT_NEAR(a / (2 * w) + b * w / 2, z, 1e-14);
  }
  EXPECT_THROW(rayleighCoefficients(5.0, 0.02, 5.0, 0.02), std::invalid_argument);
}

TEST(Damping, ModalDampingGivesTheRatioPerMode) {
  SparseMatrix K, M;
  chain(30, 1e6, 10.0, K, M);
  const Modes modes = lowestModes(K, M, 4);
  Vector zeta(4);
  zeta << 0.01, 0.02, 0.03, 0.04;
  const SparseMatrix C = modalDamping(M, modes, zeta);
  // φᵢᵀ C φⱼ = 2 ζᵢ ωᵢ δᵢⱼ for mass-normalised shapes.
  const Matrix d = modes.shapes.transpose() * (C * modes.shapes);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      EXPECT_NEAR(d(i, j), i == j ? 2 * zeta(i) * modes.omega(i) : 0.0, 1e-9 * modes.omega(3));
}
