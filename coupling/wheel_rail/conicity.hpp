#pragma once
// Kinematic wheelset functions from a rigid-contact table (yaw 0) and the EN 15302 equivalent
// conicity.
//
// Equivalent conicity (EN 15302, harmonic linearisation): the wheelset is taken through its
// kinematic oscillation y(t) = A sin ωt, and the rolling-radius difference Δr(y) = r_left − r_right
// is replaced by the linear 2 tanγe·y that has the same first harmonic:
//   tanγe(A) = 1/(2πA) ∫₀^{2π} Δr(A sinθ) sinθ dθ
// (for Δr = 2λy this gives λ; for a profile pair, the standard's equivalent of the Klingel
// wavelength 2π √(r0 e / tanγe) of the oscillation with this amplitude). The integral is
// evaluated with the midpoint rule in θ, which is exact for trigonometric polynomials and
// O(1/N) at the flange jumps of Δr.
#include "coupling/wheel_rail/contact_geometry.hpp"

namespace hstsim::wheel_rail {

struct KinematicPoint {
  double y = 0;                // wheelset lateral displacement [m] (+ to the left)
  double deltaRadius = 0;      // Δr = r_left − r_right [m]
  double deltaAngle = 0;       // δ_left − δ_right [rad]
  double deltaTanAngle = 0;    // tanδ_left − tanδ_right
  double roll = 0;             // wheelset roll φ [rad]
  double rollCoefficient = 0;  // σ = b0 φ / y (b0 = half the rolling-circle distance); dφ/dy·b0 at y = 0
};

KinematicPoint kinematicAt(const ContactTable& table, double y);

// tanγe for amplitude A [m] (> 0), from Δr of the table, with `samples` points in θ.
double equivalentConicity(const ContactTable& table, double amplitude, int samples = 4096);

}  // namespace hstsim::wheel_rail
