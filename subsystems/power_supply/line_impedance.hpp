#pragma once
// Series impedances of the traction line per km: simplified Carson (earth return) for every
// conductor of every track, the bonding of conductors in parallel (contact wire + messenger;
// rails + protective wire) and the Kron reduction to one C–R–F circuit per track
// (traction_power.md §9; README.md of this folder has the equations).
#include <complex>
#include <vector>

#include <Eigen/Dense>

#include "subsystems/power_supply/power_supply_config.hpp"

namespace hstsim::power_supply {

using Complex = std::complex<double>;
using ComplexMatrix = Eigen::Matrix<Complex, Eigen::Dynamic, Eigen::Dynamic>;
using ComplexVector = Eigen::Matrix<Complex, Eigen::Dynamic, 1>;

// Depth of Carson's equivalent earth-return conductor, m: 658.87·sqrt(ρ_e/f).
double carsonDepth(double earth_resistivity, double frequency);
// Earth-return resistance, Ω/km: π²·1e-4·f (the reference sheet's 9.869e-4·f).
double carsonEarthResistance(double frequency);
// Self impedance of a conductor with earth return, Ω/km:
// Z_jj = R_j + π²e-4 f + jω·2e-4·[ln(1/GMR_j) + ln(D_e)].
Complex carsonSelf(double resistance, double gmr, double frequency, double earth_resistivity);
// Mutual impedance of two conductors a distance d apart, Ω/km: π²e-4 f + jω·2e-4·[ln(1/d) + ln(D_e)].
Complex carsonMutual(double distance, double frequency, double earth_resistivity);

// A conductor placed on the line: position in the line's cross-section, its group and track.
struct PlacedConductor {
  int track = 0;
  ConductorGroup group = ConductorGroup::kContact;
  double y = 0, z = 0, gmr = 0, resistance = 0;
};
std::vector<PlacedConductor> placeConductors(const LineConductorsConfig& line);

// The full Carson matrix Z (Ω/km) of the placed conductors.
ComplexMatrix carsonMatrix(const std::vector<PlacedConductor>& conductors, double frequency, double earth_resistivity);

// Bonding and Kron reduction: every (track, group) keeps one conductor whose current is the
// group's total; the other members are eliminated with the condition that they have the same
// voltage drop as the group's first member. `kept` receives, for the reduced conductors in order
// (track 0: C, R, F; track 1: C, R, F; ...), nothing else is needed: the reduced matrix is 3T×3T.
// `transform` (optional) receives T (n × n, real) with I_full = T·[I_reduced; I_eliminated]
// ordering the reduced conductors first.
ComplexMatrix bondAndReduce(const std::vector<PlacedConductor>& conductors, const ComplexMatrix& z, int tracks,
                            Eigen::MatrixXd* transform = nullptr, std::vector<int>* order = nullptr);

// Kron reduction Z' = Z_aa − Z_ab Z_bb⁻¹ Z_ba of the last n − keep conductors (V_b = 0).
ComplexMatrix kronReduce(const ComplexMatrix& z, int keep);

// The line's reduced series impedance per km, 3T × 3T, ordered (C, R, F) per track.
ComplexMatrix reducedLineImpedance(const LineConductorsConfig& line);

// Index of conductor group g of track t in the reduced circuit.
inline int reducedIndex(int track, ConductorGroup g) {
  return 3 * track + (g == ConductorGroup::kContact ? 0 : g == ConductorGroup::kRail ? 1 : 2);
}

}  // namespace hstsim::power_supply
