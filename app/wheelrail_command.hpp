#pragma once
// `hstsim wheelrail …`: wheel–rail tools that work on a profile pair without a case file.
#include <string>

namespace hstsim::app {

struct WheelRailPairOptions {
  std::string wheel, rail;    // profile files (SIMPACK .prw/.prr or two columns in mm)
  double cant = 0.0;          // rail inclination to apply (0 when the file is already canted), -
  double gauge = 1.435;       // m, measured 14 mm below the rail top
  double flange_back = 1.360; // m
  double radius = 0.46;       // m, nominal rolling radius
};

struct WheelRailGeometryOptions {
  WheelRailPairOptions pair;
  double y_max = 0.012;        // m, table range ±y_max
  double step = 5e-4;          // m, table node spacing (refined where the contact runs fast)
  std::string output;          // HDF5 file (required)
  std::string csv;             // optional CSV of the kinematic curves
  bool json = false;           // summary as JSON on stdout
};

// Writes the contact-geometry table, the Δr, contact-angle and roll-coefficient curves and the
// equivalent conicity (EN 15302) for amplitudes 1–10 mm. Returns the exit code.
int wheelRailGeometry(const WheelRailGeometryOptions& options);

}  // namespace hstsim::app
