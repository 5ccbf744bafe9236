// The seed's relaxation-factor study (aerodynamics.md §9, environment.md §3) on the split
// two-mass oscillator (coupling/fsi/split_oscillator.hpp): accuracy and stability range of the
// explicit serial coupling with the predictor f̃ = (1 + λ) f_n − λ f_{n−1} for λ = 0, ½, 1, for a
// structure that holds the load over the step and for one that uses it as an end-of-step value;
// and the implicit iterations' cost (Aitken vs constant relaxation). Prints the markdown tables
// of docs/validation.md ("Fluid–structure co-simulation"). Not a timing benchmark.
//   build/bin/bench_fsi_relaxation_study
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Eigenvalues>
#include <vector>

#include "coupling/fsi/split_oscillator.hpp"

using namespace hstsim;
using namespace hstsim::coupling::fsi;

namespace {
FsiCouplingConfig explicitScheme(double lambda) {
  FsiCouplingConfig c;
  c.lambda = lambda;
  return c;
}

// Highest undamped natural frequency of the monolithic system.
double omegaMax(const SplitOscillatorParameters& p) {
  const double a = (p.k1 + p.kc) / p.m1, d = (p.k2 + p.kc) / p.m2, b = p.kc * p.kc / (p.m1 * p.m2);
  return std::sqrt(0.5 * (a + d) + std::sqrt(0.25 * (a - d) * (a - d) + b));
}

// Spectral radius of the explicit scheme's one-window map. The map is linear in the state the
// scheduler's archive holds — structure x1, v1 and its previous load; fluid x2, v2; the motion
// the fluid last saw; the fluid's load and the predictor's history — so its matrix is built
// column by column: restore a unit state, step once, read the state back.
double spectralRadius(const SplitOscillatorParameters& p, LoadApplication a, double lambda, double h) {
  OscillatorStructure s("structure", p, a, Integration::kExact);
  OscillatorFluid fluid(p, Integration::kExact);
  SchedulerSettings ss;
  ss.macro_step = h;
  ss.segment_steps = 1 << 30;
  Scheduler sch(ss);
  FluidStructureCoupling cpl("fsi", explicitScheme(lambda), 0.0, h, s, s, fluid);
  sch.add(s);
  sch.add(cpl);
  sch.initialize();
  for (int i = 0; i < 3; ++i) sch.step();  // past the start-up (predictor history filled)
  StateArchive base;
  sch.save(base);
  struct Entry {
    const char* key;
    int index;
  };
  const Entry entries[] = {{"structure/state", 1},         {"structure/state", 2},          {"structure/state", 4},
                           {"couplings/fsi/fluid/state", 1}, {"couplings/fsi/fluid/state", 2}, {"couplings/fsi/motion_prev", 0},
                           {"couplings/fsi/motion_prev", 6}, {"couplings/fsi/f_now", 0},       {"couplings/fsi/predictor/previous", 0}};
  const int n = 9;
  auto put = [&](StateArchive& ar, const Eigen::VectorXd& y) {
    for (int i = 0; i < n; ++i) {
      std::vector<double> v = ar.reals(entries[i].key);
      v[static_cast<std::size_t>(entries[i].index)] = y[i];
      ar.putReals(entries[i].key, v);
    }
  };
  Eigen::MatrixXd M(n, n);
  for (int c = 0; c < n; ++c) {
    StateArchive ar = base;
    put(ar, Eigen::VectorXd::Unit(n, c));
    sch.restore(ar);
    sch.step();
    StateArchive out;
    sch.save(out);
    for (int i = 0; i < n; ++i) M(i, c) = out.reals(entries[i].key)[static_cast<std::size_t>(entries[i].index)];
  }
  return Eigen::EigenSolver<Eigen::MatrixXd>(M, false).eigenvalues().cwiseAbs().maxCoeff();
}

// Largest h·ω_max below which every h of a log grid (0.01 … 4, 600 points) has spectral radius
// ≤ 1 (the monolithic motion decays: ρ_exact < 1); "0" = unstable at the grid's first point,
// "≥ 4" = stable on the whole grid.
double criticalStep(const SplitOscillatorParameters& p, LoadApplication a, double lambda) {
  const double w = omegaMax(p);
  double last = 0;
  for (int i = 0; i < 600; ++i) {
    const double hw = 0.01 * std::pow(400.0, i / 599.0);
    if (spectralRadius(p, a, lambda, hw / w) > 1.0 + 1e-12) return last;
    last = hw;
  }
  return last;
}
}  // namespace

int main() {
  const char* names[] = {"held", "end-of-step"};
  const LoadApplication apps[] = {LoadApplication::kHeld, LoadApplication::kEndOfStep};
  const double lambdas[] = {0.0, 0.5, 1.0};

  // 1. Accuracy: default split oscillator (m1 = 1, k1 = 1, m2 = 0.5, k2 = 0.5, c2 = 0.1, kc = 2), 5 s.
  const SplitOscillatorParameters p;
  std::printf("#### Accuracy (max |x1 - x1_exact| over 5 s; order = log2 of successive ratios)\n\n");
  std::printf("| structure uses the load | lambda | h = 0.02 | h = 0.01 | h = 0.005 | order 0.02/0.01 | order 0.01/0.005 |\n|---|---|---|---|---|---|---|\n");
  for (int ai = 0; ai < 2; ++ai)
    for (double l : lambdas) {
      const double e1 = splitOscillatorExplicitError(p, apps[ai], l, 0.02, 5), e2 = splitOscillatorExplicitError(p, apps[ai], l, 0.01, 5), e3 = splitOscillatorExplicitError(p, apps[ai], l, 0.005, 5);
      std::printf("| %s | %.1f | %.3e | %.3e | %.3e | %.2f | %.2f |\n", names[ai], l, e1, e2, e3, std::log2(e1 / e2), std::log2(e2 / e3));
    }

  // 2. Stability: undamped (c2 = 0), mass ratio m2/m1 varied, kc = 2 k1; critical h·ω_max.
  std::printf("\n#### Stability range of the explicit scheme (largest stable h * omega_max by the spectral radius of the one-window map; k1 = k2 = 1, kc = 2, fluid damping 5 %% of critical)\n\n");
  std::printf("| m2/m1 | omega_max (rad/s) |");
  for (int ai = 0; ai < 2; ++ai)
    for (double l : lambdas) std::printf(" %s, lambda %.1f |", names[ai], l);
  std::printf("\n|---|---|---|---|---|---|---|---|\n");
  for (double mu : {0.01, 0.1, 1.0, 10.0}) {
    SplitOscillatorParameters q;
    q.m2 = mu;
    q.k2 = 1.0;
    q.c2 = 2 * 0.05 * std::sqrt((q.k2 + q.kc) * q.m2);
    std::printf("| %g | %.4g |", mu, omegaMax(q));
    for (int ai = 0; ai < 2; ++ai)
      for (double l : lambdas) std::printf(" %.3g |", criticalStep(q, apps[ai], l));
    std::printf("\n");
  }

  // 3. Implicit iterations on the strongly coupled case (m2 = 10 m1, kc = 100, h = 0.3 s,
  //    trapezoidal on both sides, tolerance 1e-10): iterations per window.
  SplitOscillatorParameters s;
  s.m2 = 10.0, s.kc = 100.0;
  const double h = 0.3;
  std::printf("\n#### Implicit iterations (m2 = 10 m1, kc = 100 N/m, h = 0.3 s, trapezoidal both sides, tolerance 1e-10, 40 windows)\n\n");
  std::printf("| relaxation | mean iterations per window | max abs(x1 - x1 of the monolithic trapezoidal rule) |\n|---|---|---|\n");
  struct R {
    const char* name;
    FsiRelaxation r;
    double omega;
  };
  const double q4 = h * h / 4, dx1 = q4 / (1 + q4), a = 0.5 * h / s.m2, den = 1 + a * (s.c2 + 0.5 * h * (s.k2 + s.kc));
  const double b = s.kc * (0.5 * h * a * s.kc / den - 1) * dx1, crit = 2 / (1 - b);
  for (const R& r : {R{"aitken (initial 0.1)", FsiRelaxation::kAitken, 0}, R{"constant 0.5 omega_crit", FsiRelaxation::kConstant, 0.5 * crit},
                     R{"constant 0.9 omega_crit", FsiRelaxation::kConstant, 0.9 * crit}}) {
    FsiCouplingConfig c;
    c.scheme = FsiScheme::kImplicit;
    c.lambda = 1.0;
    c.relaxation = r.r;
    c.omega = r.omega;
    c.tolerance = 1e-10;
    c.max_iterations = 2000;
    const SplitRun run = runSplitOscillator(s, LoadApplication::kEndOfStep, Integration::kTrapezoidal, c, h, 40);
    double e = 0;
    for (int i = 0; i < 40; ++i) e = std::max(e, std::abs(run.states[static_cast<std::size_t>(i)][0] - splitOscillatorTrapezoidal(s, h, i + 1)[0]));
    std::printf("| %s | %.1f | %.1e |\n", r.name, static_cast<double>(run.statistics.iterations) / 40.0, e);
  }
  std::printf("\n(interface slope b = %.4f, critical constant omega = 2/(1 - b) = %.4f: plain iteration omega = 1 diverges)\n", b, crit);
  return 0;
}
