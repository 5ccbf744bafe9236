#pragma once
// Kalker's simplified theory of rolling contact, FASTSIM (Kalker 1982).
#include <vector>

#include "coupling/wheel_rail/hertz.hpp"
#include "coupling/wheel_rail/kalker.hpp"

namespace hstsim::wheel_rail {

// Traction bound μ·p_z: Kalker's original parabolic p_z ∝ 1 − x²/a² − y²/b² (it makes the
// simplified theory's full-slip force distribution consistent with its linear flexibility), or
// the Hertzian ellipsoid p_z ∝ √(1 − x²/a² − y²/b²).
enum class TractionBound { Parabolic, Elliptic };

struct FastsimOptions {
  int nx = 20;  // elements per strip (rolling direction), ≥ 2
  int ny = 20;  // strips across the patch (lateral), ≥ 1
  TractionBound bound = TractionBound::Parabolic;
};

// The grid, in coordinates normalised by a and b: ny strips of equal width 2b/ny, each
// represented by its centre line y_j; on strip j (half-length a_j = a√(1 − y_j²/b²)) nx equal
// elements of length dx_j = 2a_j/nx, tractions evaluated at the element centres (midpoint
// rule in x and y: exact for the linear traction of the no-slip limit). The discrete pressure is
// scaled so that its sum is exactly N; hence |(Fx, Fy)| ≤ μN holds to rounding for any input.
// As in Kalker's algorithm, a traction exceeding the bound is scaled back along itself, so in full
// slip it points along (ξ/L1, η/L2), not exactly along the rigid slip when C11 ≠ C22.
// Three flexibilities reproduce C11, C22 and C23 (in Fy) but not C33 nor the C23 of Mz(η): in
// the no-slip limit Mz is 0.6–1.0 times Kalker's (20 × 20 grid, a/b = 0.3 … 3).
// evaluate() allocates nothing: the grid is built by the constructor and evaluate() is const.
class Fastsim {
 public:
  explicit Fastsim(const FastsimOptions& options = {});  // throws std::invalid_argument

  // Forces for the patch (a, b, N), creepages, friction μ ≥ 0 and Kalker coefficients; flexibilities
  // L1 = 8a/(3 C11 G), L2 = 8a/(3 C22 G), L3 = π a √(a/b)/(4 C23 G), m/Pa. Zero patch → zero forces.
  CreepForce evaluate(const ContactPatch& patch, const Creepage& creepage, double friction,
                      const KalkerCoefficients& coefficients, double shear_modulus) const;
  const FastsimOptions& options() const { return options_; }

 private:
  FastsimOptions options_;
  std::vector<double> y_;      // strip centre y_j/b
  std::vector<double> half_;   // a_j/a
  std::vector<double> shape_;  // p_z/p_scale at each element centre, strip-major
  double shape_sum_ = 0;       // Σ shape·dx·dy/(ab)
};

}  // namespace hstsim::wheel_rail
