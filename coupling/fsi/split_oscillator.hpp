#pragma once
// The split two-mass oscillator of the co-simulation validation (aerodynamics.md §9 and §11.12,
// environment.md §3): a structure mass m1 on a spring k1 to ground, and a "fluid" mass m2 on a
// spring k2 and a damper c2 to ground, joined by a coupling spring kc. Split at the coupling
// spring: the structure (OscillatorStructure, a Component) sends its displacement and velocity
// x1, v1 (vertex motion component 0 and 6), the fluid (OscillatorFluid, an AerodynamicSolver)
// returns the coupling force on m1, f = kc (x2 − x1) (load component 0). The monolithic system
//   m1 x1'' + k1 x1 − kc (x2 − x1) = 0,   m2 x2'' + c2 x2' + k2 x2 + kc (x2 − x1) = 0
// has a closed-form solution (eigen-decomposition), so every error the split run shows is the
// coupling's: with Integration::kExact the structure integrates its step exactly for the load it
// is handed (constant, or linear from the previous window's value), and the fluid integrates the
// window with classical RK4 on `substeps` sub-steps with x1 Hermite-interpolated between the
// window's ends (local error O((W/substeps)^5)). With Integration::kTrapezoidal both sides use the
// trapezoidal rule (Newmark β = ¼, γ = ½) once per window — the structure with a load linear
// over the window (kEndOfStep), the fluid with x1 at the window's ends — so that converged
// implicit iterations equal the trapezoidal rule applied to the monolithic system.
// Used by tests/fsi and bench/fsi_relaxation_study.cpp; not a case component.
#include <string>

#include <array>
#include <vector>

#include "coupling/fsi/aerodynamic_solver.hpp"
#include "coupling/fsi/fsi_coupling.hpp"
#include "hstsim/core/cosim.hpp"

namespace hstsim::coupling::fsi {

enum class Integration { kExact, kTrapezoidal };

struct SplitOscillatorParameters {
  double m1 = 1.0, k1 = 1.0;              // kg, N/m
  double m2 = 0.5, k2 = 0.5, c2 = 0.1;    // kg, N/m, N·s/m
  double kc = 2.0;                        // N/m, the coupling spring
  double x1 = 1.0, v1 = 0.0, x2 = 0.0, v2 = 0.0;  // initial state
};

class OscillatorStructure final : public Component, public FsiStructure {
 public:
  OscillatorStructure(std::string name, const SplitOscillatorParameters& p, LoadApplication application, Integration integration);

  // Component
  void initialize(double t0) override;
  void beginSegment(double) override {}
  void advance(double t, double h) override;
  void declareOutputs(OutputRecorder&) override {}
  void recordOutputs(OutputRecorder&) override {}
  void saveState(StateArchive& archive) const override;
  void loadState(const StateArchive& archive) override;

  // FsiStructure
  Index vertexCount() const override { return 1; }
  LoadApplication loadApplication() const override { return application_; }
  void readMotion(Vector& motion) const override;
  void writeLoads(const Vector& loads) override { input_ = loads[0]; }

  double x() const { return x_; }
  double v() const { return v_; }
  double time() const { return t_; }
  double input() const { return input_; }
  int advances() const { return advances_; }  // calls of advance() (iterations re-run it)

 private:
  SplitOscillatorParameters p_;
  LoadApplication application_;
  Integration integration_;
  double t_ = 0, x_ = 0, v_ = 0;
  double input_ = 0;                 // the load handed for the coming step
  double previous_ = 0;              // kEndOfStep: the load at the step's start (last step's end value)
  bool has_previous_ = false;
  int advances_ = 0;
};

class OscillatorFluid final : public AerodynamicSolver {
 public:
  OscillatorFluid(const SplitOscillatorParameters& p, Integration integration, int substeps = 16);
  Index vertexCount() const override { return 1; }
  void initialize(double t0, const Vector& motion, Vector& loads) override;
  void advance(double t, double dt, const Vector& motion_start, const Vector& motion_end, Vector& loads) override;
  void saveState(StateArchive& archive, const std::string& prefix) const override;
  void loadState(const StateArchive& archive, const std::string& prefix) override;

  double x() const { return x_; }
  double v() const { return v_; }
  int advances() const { return advances_; }

 private:
  SplitOscillatorParameters p_;
  Integration integration_;
  int substeps_;
  double t_ = 0, x_ = 0, v_ = 0;
  int advances_ = 0;
};

// A split run: the structure and the coupling on a Scheduler (Gauss–Seidel, macro step h =
// the coupling window), `steps` windows. states[i] = (x1, v1, x2, v2) at t = (i + 1) h (explicit: the
// fluid lags one window, x2, v2 are at t = i h; implicit: both at (i + 1) h).
struct SplitRun {
  std::vector<std::array<double, 4>> states;
  std::vector<double> fluid_loads;  // the fluid's load at the start of each step (f_i at t_i)
  FsiStatistics statistics;
  int structure_advances = 0, fluid_advances = 0;
};
SplitRun runSplitOscillator(const SplitOscillatorParameters& p, LoadApplication application, Integration integration,
                            const FsiCouplingConfig& coupling, double h, int steps, AerodynamicSolver* fluid_override = nullptr);

// The monolithic system's exact state (x1, v1, x2, v2) at time t from the initial state of p.
std::array<double, 4> splitOscillatorExact(const SplitOscillatorParameters& p, double t);
// The trapezoidal rule (Newmark average acceleration) on the monolithic system: n steps of h.
std::array<double, 4> splitOscillatorTrapezoidal(const SplitOscillatorParameters& p, double h, int n);
// Largest |x1 − x1_exact| of the explicit split run with predictor λ over [0, T] (steps of h):
// the accuracy measure of the order study (tests and bench/fsi_relaxation_study).
double splitOscillatorExplicitError(const SplitOscillatorParameters& p, LoadApplication application, double lambda, double h, double T);

}  // namespace hstsim::coupling::fsi
