#pragma once
// Quasi-steady aerodynamic coefficient tables of a car (issue 16; shared/reference/aerodynamics.md
// §2 and §10.1): C_Fx, C_Fy, C_Fz, C_Mx, C_My, C_Mz against the yaw angle ψ, for one car position
// (head, middle, tail) and one ground configuration (flat, ballast, embankment, viaduct,
// viaduct_barrier). A library file is a CSV with '#' metadata lines:
//
//   # hstsim aerodynamic coefficients
//   # position: head                 head | middle | tail
//   # ground: ballast                flat | ballast | embankment | viaduct | viaduct_barrier
//   # A0: 10                         m^2, reference area
//   # d0: 3                          m, reference length of the moments
//   # reference_point: track centre line, top of rail, car middle
//   # convention: lee                the only one accepted (below)
//   # source: example, not measured  free text (where the numbers come from)
//   psi_deg, CFx, CFy, CFz, CMx, CMy, CMz
//   0, 0.20, 0.00, 0.00, 0.00, 0.00, 0.00
//   ...
//
// Convention `lee` (aerodynamics.md §0, wind-relative): x along the direction of travel, y across
// the track towards the LEE side, z up; forces positive along them; C_Mx positive when it tips the
// car towards the lee side, C_My positive nose up, C_Mz positive turning the nose towards the lee
// side; moments about the reference point (track centre line, top-of-rail level, car middle).
// The load coupling (aero_loads_on_cars.hpp) converts to hstsim's y-left axes for wind from either
// side. ψ ascending, at least two rows, in [0, 180]°; interpolation linear in ψ. A ψ outside the
// table is an input error naming the file and its last row (no extrapolation, no clipping).
#include <array>
#include <string>
#include <vector>

namespace hstsim::coupling {

// The six coefficients at one yaw angle (convention `lee`).
struct AeroCoefficients {
  double cfx = 0, cfy = 0, cfz = 0, cmx = 0, cmy = 0, cmz = 0;
};

// Lee-rail rolling-moment coefficient (aerodynamics.md §2): C_Mx,lee = C_Mx + (b0/d0) C_Fz, the
// rolling moment about the lee rail (b0 the half distance of the wheel–rail contact points, lift up).
inline double leeRailMomentCoefficient(const AeroCoefficients& c, double b0, double d0) { return c.cmx + b0 / d0 * c.cfz; }

class AeroCoefficientTable {
 public:
  // Reads a library file. Throws InputError "file:line:column: what" for an unreadable file, a
  // missing or bad metadata key, a row without seven numbers, ψ not ascending or outside [0, 180],
  // fewer than two rows.
  static AeroCoefficientTable read(const std::string& path);
  // A table from values (tests): psi in degrees, ascending.
  AeroCoefficientTable(std::string file, double area, double length, std::vector<double> psi_deg, std::vector<AeroCoefficients> rows);

  const std::string& file() const { return file_; }
  const std::string& position() const { return position_; }
  const std::string& ground() const { return ground_; }
  const std::string& source() const { return source_; }
  double area() const { return area_; }      // A0, m²
  double length() const { return length_; }  // d0, m
  double psiMinDeg() const { return psi_.front(); }
  double psiMaxDeg() const { return psi_.back(); }
  bool covers(double psi_rad) const;
  // Coefficients at ψ (rad), linear in ψ. Throws InputError (rangeError) outside the table.
  AeroCoefficients at(double psi_rad) const;
  // "file:line:1: the coefficient table covers psi lo..hi deg; <what> needs psi a..b deg": the
  // mark is the table's first data row when the need lies below it, else its last row.
  std::string rangeError(double need_lo_deg, double need_hi_deg, const std::string& what) const;

 private:
  AeroCoefficientTable() = default;
  std::string file_, position_, ground_, source_;
  double area_ = 0, length_ = 0;
  std::vector<double> psi_;  // deg
  std::vector<AeroCoefficients> rows_;
  int first_line_ = 0, last_line_ = 0;
};

}  // namespace hstsim::coupling
