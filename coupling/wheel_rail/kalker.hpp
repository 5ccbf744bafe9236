#pragma once
// Kalker's linear rolling-contact theory: creepage coefficients and the linear creep forces.
// Also the creepage and creep-force types shared by all creep models.
#include "coupling/wheel_rail/hertz.hpp"

namespace hstsim::wheel_rail {

// Creepages of the wheel relative to the rail in the contact frame (x rolling, y lateral, z normal).
struct Creepage {
  double xi = 0;   // longitudinal ξ, dimensionless
  double eta = 0;  // lateral η, dimensionless
  double phi = 0;  // spin φ, 1/m
};

// Tangential force and spin moment acting on the wheel, contact frame.
struct CreepForce {
  double fx = 0;  // N
  double fy = 0;  // N
  double mz = 0;  // N·m
};

struct KalkerCoefficients {
  double c11 = 0;  // longitudinal
  double c22 = 0;  // lateral
  double c23 = 0;  // lateral–spin coupling
  double c33 = 0;  // spin
};

// Kalker (1990), table E.3, interpolated as in shared/reference/vehicle_wheel_rail.md §5:
// g = min(a/b, b/a), linear in g between the rows of the a/b or the b/a half of the table,
// then the parabola through ν = 0, 0.25, 0.5 on 1/C. a/b = semi-axis ratio (rolling/lateral).
// Below g = 0.1 the coefficients are clamped at the g = 0.1 row (see kalker.cpp).
// Throws std::invalid_argument for a/b ≤ 0 or ν outside [0, 0.5].
KalkerCoefficients kalkerCoefficients(double a_over_b, double poisson);

// Linear theory, unbounded (valid for small creepage only), c = √(ab):
// Fx = −G c² C11 ξ;  Fy = −G c² C22 η − G c³ C23 φ;  Mz = G c³ C23 η − G c⁴ C33 φ.
CreepForce kalkerLinear(const ContactPatch& patch, const Creepage& creepage, const KalkerCoefficients& c,
                        double shear_modulus);

}  // namespace hstsim::wheel_rail
