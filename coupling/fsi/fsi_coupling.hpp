#pragma once
// Partitioned fluid–structure coupling (issue 16, aerodynamics.md §9; the design is in
// docs/architecture.md "Fluid–structure co-simulation", the adapter contract in docs/fsi.md).
//
// The coupling owns the fluid side (an AerodynamicSolver, not a scheduler Component) and
// exchanges with one structure Component every `interval` macro steps (one coupling window W):
//
//  - explicit (serial, staggered, one fluid advance per window): at the start of window n the
//    coupling reads the structure's motion at t_n, advances the fluid over the previous window
//    t_{n−1} → t_n with the motion at both ends, takes the fluid's load f_n and hands the
//    structure the relaxation-factor prediction f̃ = (1 + λ) f_n − λ f_{n−1} (RelaxationPredictor);
//  - implicit (serial, iterated within the window): at the start of window n the structure
//    Component and the fluid are saved (saveState into an in-memory StateArchive). Iteration k
//    restores both, hands the structure the load h(f^k) — the window average ½(f_n + f^k) for a
//    structure that holds its load (LoadApplication::kHeld), f^k itself for an end-of-step one —,
//    advances the structure over the window (its own advance(), at the scheduler's instants
//    t0 + j·H), advances the fluid with the structure's motion at both ends and gets the fluid's
//    end-of-window load f̂^k; residual r^k = f̂^k − f^k, converged when ‖r^k‖₂ ≤ tol·‖f̂^k‖₂.
//    Otherwise f^{k+1} = f^k + ω_k r^k with ω constant or Aitken's
//    ω_k = −ω_{k−1} (r^{k−1})ᵀ(r^k − r^{k−1}) / ‖r^k − r^{k−1}‖² (Küttler & Wall 2008;
//    ω_0 = initial_relaxation in every window). f^0 = (1 + λ) f_n − λ f_{n−1}. On convergence the
//    structure is restored to the window start and handed h(f^k) of the accepted iterate, and the
//    scheduler's own advance repeats that iterate bit for bit; the fluid keeps its end state.
//    The Scheduler is unchanged: the sub-loop lives here.
//
// Requirements (the caller's, not checked here): the coupling must be the last coupling writing the structure's inputs
// (Simulation adds it last), so that every iterate sees the same other inputs as the scheduler's
// pass; the structure component's saveState/loadState + beginSegment must reproduce an advance
// bit for bit (the checkpoint contract). Adaptive integrators are restarted at every window
// start in implicit mode (beginSegment after every restore), in a fresh and a restarted run alike.
#include <cstdint>
#include <string>

#include "coupling/fsi/aerodynamic_solver.hpp"
#include "hstsim/core/cosim.hpp"
#include "hstsim/core/schema.hpp"

namespace hstsim::coupling::fsi {

enum class FsiScheme { kExplicit, kImplicit };
enum class FsiRelaxation { kConstant, kAitken };
enum class OnMaxIterations { kError, kWarn };

struct FsiCouplingConfig {
  FsiScheme scheme = FsiScheme::kExplicit;
  double lambda = 0.5;  // -, predictor f̃ = (1 + λ) f_n − λ f_{n−1}
  int interval = 1;     // macro steps per coupling window
  FsiRelaxation relaxation = FsiRelaxation::kAitken;
  double omega = 0.5;               // -, constant relaxation
  double initial_relaxation = 0.1;  // -, Aitken's first ω in each window
  double tolerance = 1e-6;          // -, relative: ‖f̂ − f‖₂ ≤ tolerance · ‖f̂‖₂
  int max_iterations = 50;
  OnMaxIterations on_max_iterations = OnMaxIterations::kError;

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.choice("scheme", scheme, {{"explicit", FsiScheme::kExplicit}, {"implicit", FsiScheme::kImplicit}},
             {"-", "explicit: one fluid advance per window, the structure gets the relaxation-factor prediction; implicit: coupling iterations within the window until the load residual is below tolerance"});
    v.optional("lambda", lambda, {"-", "Relaxation-factor predictor f = (1 + lambda) f_n - lambda f_(n-1) (explicit: the handed load; implicit: the first iterate). 0.5 is second order for a structure that holds its load over the step (the vehicle's cars), 1 for an end-of-step load"},
               s::between(0.0, 1.0));
    v.optional("interval", interval, {"-", "Macro steps per coupling window"}, s::between(1, 100000));
    v.choice("relaxation", relaxation, {{"constant", FsiRelaxation::kConstant}, {"aitken", FsiRelaxation::kAitken}},
             {"-", "implicit: constant under-relaxation (omega) or Aitken's dynamic relaxation (Kuettler & Wall 2008)"});
    v.optional("omega", omega, {"-", "implicit, constant: relaxation factor"}, s::Range{0.0, 2.0, true, false});
    v.optional("initial_relaxation", initial_relaxation, {"-", "implicit, aitken: the first relaxation factor of every window"}, s::Range{0.0, 1.0, true, false});
    v.optional("tolerance", tolerance, {"-", "implicit: converged when |f_fluid - f| <= tolerance * |f_fluid| (2-norms over all vertices' six loads)"},
               s::Range{0.0, 1.0, true, true});
    v.optional("max_iterations", max_iterations, {"-", "implicit: iterations per window before on_max_iterations applies"}, s::between(1, 10000));
    v.choice("on_max_iterations", on_max_iterations, {{"error", OnMaxIterations::kError}, {"warn", OnMaxIterations::kWarn}},
             {"-", "implicit: a window that has not converged in max_iterations ends the run with a solver error naming the coupling and the time (error) or is accepted and counted (warn: one warning at the end of the run)"});
  }
};

// Per run: what the iterations did (outputs and the end-of-run warning).
struct FsiStatistics {
  std::int64_t windows = 0;
  std::int64_t iterations = 0;          // implicit: sum over windows
  std::int64_t unconverged_windows = 0;  // implicit, on_max_iterations: warn
  double first_unconverged_time = 0;     // s, window start
  int last_iterations = 0;
  double last_residual = 0;              // relative, of the accepted iterate
};

class FluidStructureCoupling final : public Coupling {
 public:
  // structure_component: the Component whose advance the structure's motion comes from (the
  // vehicle); structure: its interface; fluid: the fluid side (owned by the caller, driven here).
  // t0, macro_step: the scheduler's, so that the iterates advance at the scheduler's instants.
  FluidStructureCoupling(std::string name, const FsiCouplingConfig& config, double t0, double macro_step, Component& structure_component,
                         FsiStructure& structure, AerodynamicSolver& fluid);

  void exchange(double t) override;
  std::vector<const Component*> targets() const override { return {&structure_component_}; }
  std::vector<const Component*> sources() const override { return {&structure_component_}; }
  void saveState(StateArchive& archive) const override;
  void loadState(const StateArchive& archive) override;

  const FsiCouplingConfig& config() const { return config_; }
  const FsiStatistics& statistics() const { return stats_; }
  // The fluid's newest load (kLoadSize per vertex, at the newest exchange instant) and the
  // load handed to the structure for the current window.
  const Vector& fluidLoads() const { return f_now_; }
  const Vector& handedLoads() const { return handed_; }

 private:
  void exchangeExplicit(double t);
  void iterateWindow(double t);
  void handOver(const Vector& f_iterate);
  std::int64_t stepOf(double t) const;

  FsiCouplingConfig config_;
  double t0_, h_;
  Component& structure_component_;
  FsiStructure& structure_;
  AerodynamicSolver& fluid_;
  RelaxationPredictor predictor_;
  Index n_;  // interface loads (6 per vertex)
  bool started_ = false;
  double t_last_ = 0;  // explicit: the fluid's time; implicit: the start of the newest window
  // Work vectors, sized once (no allocation per window except the implicit snapshots' archive
  // keys, see docs/architecture.md).
  Vector motion_prev_, motion_, f_now_, f_prev_, handed_, f_iter_, f_hat_, r_, r_prev_, dr_;
  StateArchive structure_snapshot_, fluid_snapshot_;
  FsiStatistics stats_;
};

}  // namespace hstsim::coupling::fsi
