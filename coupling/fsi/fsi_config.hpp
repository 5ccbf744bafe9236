#pragma once
// The case's `fsi:` section (issue 16): the fluid side, its file, the coupling scheme.
#include <string>
#include <vector>

#include "coupling/fsi/fsi_coupling.hpp"
#include "hstsim/core/schema.hpp"

namespace hstsim::coupling::fsi {

enum class FluidKind { kReplay, kReducedOrder };

struct ReducedOrderConfig {
  double time_constant = 0.0;                   // s
  std::vector<double> damping{0, 0, 0, 0, 0, 0};    // N·s/m ×3, N·m·s/rad ×3
  std::vector<double> stiffness{0, 0, 0, 0, 0, 0};  // N/m ×3, N·m/rad ×3

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("time_constant", time_constant, {"s", "Time constant of the first-order admittance filter on the quasi-steady load (0: quasi-steady)"}, s::nonNegative());
    v.optional("damping", damping, {"N*s/m", "Aerodynamic damping per load component [Fx, Fy, Fz, Mx, My, Mz] against the reference point's velocity and the rotation rates (N*s/m for forces, N*m*s/rad for moments), e.g. c_y = rho U_rel A0 C_Fy (quasi-steady theory)"});
    v.optional("stiffness", stiffness, {"N/m", "Aerodynamic stiffness per load component against the reference point's displacement and the rotations (N/m for forces, N*m/rad for moments)"});
    v.check(damping.size() == 6, "damping", "needs 6 values [Fx, Fy, Fz, Mx, My, Mz]");
    v.check(stiffness.size() == 6, "stiffness", "needs 6 values [Fx, Fy, Fz, Mx, My, Mz]");
  }
};

struct FsiConfig {
  FluidKind fluid = FluidKind::kReplay;
  std::string file;
  std::vector<double> reference_point{0.0, 0.0, 0.0};  // m, car coordinates
  FsiCouplingConfig coupling;
  ReducedOrderConfig reduced_order;

  template <class V>
  void visit(V& v) {
    v.choice("fluid", fluid, {{"replay", FluidKind::kReplay}, {"reduced_order", FluidKind::kReducedOrder}},
             {"-", "The fluid side: replay of a force history from `file` (one-way), or the reduced-order model (admittance filter + aerodynamic damping) driven by the quasi-steady loads of `file`"},
             true);
    v.required("file", file, {"-", "Force history (CSV: t, then Fx Fy Fz Mx My Mz per car; HDF5: /time, /car_<i>), car track frame (x forward, y left, z up) about the reference point; relative to the case file; must cover the run's time span"});
    v.optional("reference_point", reference_point, {"m", "Aerodynamic reference point [x, y, z] in car coordinates (x forward from the car centre, y left, z above the rail top); default the car middle on the track centre line at rail-top level"});
    v.section("coupling", coupling, {"", "Coupling scheme: explicit (relaxation-factor predictor) or implicit iterations"});
    v.section("reduced_order", reduced_order, {"", "fluid reduced_order: the model's parameters"});
    v.check(reference_point.size() == 3, "reference_point", "needs 3 values [x, y, z]");
  }
};

}  // namespace hstsim::coupling::fsi
