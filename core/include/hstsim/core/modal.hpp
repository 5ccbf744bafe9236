#pragma once
// Natural frequencies and mode shapes of an assembled model (K φ = ω² M φ), and the damping
// matrices built from them.
#include <utility>

#include "hstsim/core/linalg.hpp"

namespace hstsim {

struct Modes {
  Vector omega;   // rad/s, ascending
  Matrix shapes;  // n x count, mass-normalised: φᵢᵀ M φⱼ = δᵢⱼ
  Vector frequencyHz() const;
};

// The `count` lowest modes. Sparse shift-invert Lanczos (Spectra) about sigma (rad²/s²;
// slightly below zero so that rigid-body modes do not make K - σM singular); small models
// (n <= 400) use a dense generalised solver instead, which is exact and faster there.
Modes lowestModes(const SparseMatrix& K, const SparseMatrix& M, int count, double sigma = -1.0);

// Rayleigh coefficients (α, β) of C = αM + βK giving damping ratios ζ1 at f1 and ζ2 at f2
// (ζ(ω) = α/(2ω) + βω/2).
std::pair<double, double> rayleighCoefficients(double f1_hz, double zeta1, double f2_hz, double zeta2);
SparseMatrix rayleighDamping(const SparseMatrix& M, const SparseMatrix& K, double alpha, double beta);

// Modal damping C = Σᵢ 2ζᵢωᵢ (Mφᵢ)(Mφᵢ)ᵀ over the given modes; higher modes get no damping.
// The result couples every DOF a mode touches, so it is dense over those DOFs: use it for
// models of up to a few thousand DOFs (docs/case-format.md says so).
SparseMatrix modalDamping(const SparseMatrix& M, const Modes& modes, const Vector& zeta);

}  // namespace hstsim
