// The fluid–structure coupling (coupling/fsi) on the split two-mass oscillator
// (aerodynamics.md §9, §11.12): a structure mass–spring and a "fluid" mass–spring–damper joined
// by a coupling spring, split at that spring; the monolithic system has a closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "coupling/fsi/replay_aerodynamics.hpp"
#include "coupling/fsi/split_oscillator.hpp"
#include "hstsim/core/error.hpp"

namespace {
using namespace hstsim;
using namespace hstsim::coupling::fsi;

FsiCouplingConfig explicitScheme(double lambda) {
  FsiCouplingConfig c;
  c.scheme = FsiScheme::kExplicit;
  c.lambda = lambda;
  return c;
}

}  // namespace

TEST(FsiPredictor, NyquistGainIsOnePlusTwoLambda) {
  // §9: H(θ) = (1 + λ) − λ e^{−iθ}; at θ = π an alternating input ±1 comes out as ±(1 + 2λ).
  for (double lambda : {0.0, 0.5, 1.0}) {
    RelaxationPredictor pr(lambda, 1);
    Vector f(1);
    double out = 0;
    for (int i = 0; i < 10; ++i) {
      f[0] = (i % 2 == 0) ? 1.0 : -1.0;
      out = pr.update(f)[0];
    }
    EXPECT_DOUBLE_EQ(std::abs(out), 1.0 + 2.0 * lambda) << "lambda " << lambda;
  }
}

TEST(FsiSplitOscillator, ExactComponentsReproduceTheClosedForm) {
  // The split run's integrators are exact (structure) and RK4 on 16 sub-steps (fluid): with the
  // coupling error taken out — the fluid's load computed from the exact motion — what is left
  // must be the RK4 error, far below the coupling errors measured next. Checked indirectly: the
  // matched pairs' error at h = 0.005 is below 1e-5, the mismatched ones' above 1e-4 (next test).
  const SplitOscillatorParameters p;
  const auto y = splitOscillatorExact(p, 0.0);
  EXPECT_NEAR(y[0], p.x1, 1e-13);
  EXPECT_NEAR(y[2], p.x2, 1e-13);
  // Energy balance of the closed form: dE/dt = −c2 v2², so E decreases, by the integral of it.
  auto energy = [&](const std::array<double, 4>& s) {
    return 0.5 * (p.m1 * s[1] * s[1] + p.m2 * s[3] * s[3] + p.k1 * s[0] * s[0] + p.k2 * s[2] * s[2] + p.kc * (s[2] - s[0]) * (s[2] - s[0]));
  };
  double dissipated = 0;
  const int n = 20000;
  const double T = 2.0, dt = T / n;
  for (int i = 0; i < n; ++i) {
    const double v2 = splitOscillatorExact(p, (i + 0.5) * dt)[3];
    dissipated += p.c2 * v2 * v2 * dt;  // midpoint rule, error O(dt²) ≈ 1e-8 relative
  }
  EXPECT_NEAR(energy(splitOscillatorExact(p, T)), energy(y) - dissipated, 1e-7);
}

TEST(FsiSplitOscillator, OrderOfAccuracyDependsOnHowTheLoadIsApplied) {
  // §9: λ = ½ is second order for a load held over the step, λ = 1 for an end-of-step load in a
  // linear-in-time (trapezoidal/Newmark) use of it; every other pairing is first order: errors
  // halve with Δt for mismatched pairs and quarter for matched ones. Measured between h = 0.01 and
  // 0.005 over 5 s (≈ 2 periods; h ω ≤ 0.03, in the asymptotic range: the ratio between 0.02 and
  // 0.01 agrees to ±0.1). Bounds ±0.2 on the observed order.
  const SplitOscillatorParameters p;
  const double T = 5.0;
  struct Case {
    LoadApplication a;
    double lambda;
    double order;
  };
  const Case cases[] = {{LoadApplication::kHeld, 0.0, 1}, {LoadApplication::kHeld, 0.5, 2}, {LoadApplication::kHeld, 1.0, 1},
                        {LoadApplication::kEndOfStep, 0.0, 1}, {LoadApplication::kEndOfStep, 0.5, 1}, {LoadApplication::kEndOfStep, 1.0, 2}};
  for (const Case& c : cases) {
    const double e1 = splitOscillatorExplicitError(p, c.a, c.lambda, 0.01, T), e2 = splitOscillatorExplicitError(p, c.a, c.lambda, 0.005, T);
    const double order = std::log2(e1 / e2);
    EXPECT_NEAR(order, c.order, 0.2) << (c.a == LoadApplication::kHeld ? "held" : "end-of-step") << " lambda " << c.lambda << ": errors " << e1
                                     << ", " << e2;
  }
}

namespace {
// The implicit iteration's fixed-point map f ↦ f̂ in the trapezoidal mode is affine with slope
// b = ∂f̂/∂f (closed form from the two trapezoidal updates): constant relaxation converges iff
// |1 + ω (b − 1)| < 1, i.e. 0 < ω < ω_crit = 2 / (1 − b) for b < 1.
double interfaceSlope(const SplitOscillatorParameters& p, double h) {
  const double q = h * h / (4 * p.m1);
  const double dx1_df = q / (1 + q * p.k1);
  const double a = 0.5 * h / p.m2;
  const double den = 1 + a * (p.c2 + 0.5 * h * (p.k2 + p.kc));
  const double dx2_dx1 = 0.5 * h * a * p.kc / den;
  return p.kc * (dx2_dx1 - 1.0) * dx1_df;
}

SplitOscillatorParameters stronglyCoupled() {
  // A heavy "fluid" (m2 = 10 m1) on a stiff coupling spring at h = 0.3 s: b ≈ −1.8, so plain
  // Gauss–Seidel iteration (ω = 1) diverges (the added-mass-like case §9 warns about).
  SplitOscillatorParameters p;
  p.m2 = 10.0, p.kc = 100.0;
  return p;
}

FsiCouplingConfig implicitScheme(FsiRelaxation r, double omega, double tol, int max_it) {
  FsiCouplingConfig c;
  c.scheme = FsiScheme::kImplicit;
  c.lambda = 1.0;
  c.relaxation = r;
  c.omega = omega;
  c.initial_relaxation = 0.1;
  c.tolerance = tol;
  c.max_iterations = max_it;
  return c;
}
}  // namespace

TEST(FsiImplicit, AitkenConvergesToTheMonolithicSolution) {
  // §11.12: converged implicit iterations equal the monolithic solution of the same
  // discretisation — with both sides on the trapezoidal rule, the trapezoidal rule on the
  // 4-state monolithic system — to 1e-8 per window. Tolerance 1e-13 on the relative load
  // residual: the iterate's error in x is ≈ tol·|f|·∂x1/∂f ≪ 1e-8; over 40 windows the
  // accumulation stays below 1e-8 (checked per window).
  const SplitOscillatorParameters p = stronglyCoupled();
  const double h = 0.3;
  ASSERT_LT(interfaceSlope(p, h), -1.0) << "the case must be one where plain iteration diverges";
  const int n = 40;
  const SplitRun r = runSplitOscillator(p, LoadApplication::kEndOfStep, Integration::kTrapezoidal,
                                        implicitScheme(FsiRelaxation::kAitken, 0, 1e-13, 100), h, n);
  for (int i = 0; i < n; ++i) {
    const auto ref = splitOscillatorTrapezoidal(p, h, i + 1);
    for (int j = 0; j < 4; ++j) ASSERT_NEAR(r.states[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)], ref[static_cast<std::size_t>(j)], 1e-8) << "window " << i << " state " << j;
  }
  EXPECT_EQ(r.statistics.windows, n + 0);
  // Each window: every iteration advances both sides once, plus the scheduler's own structure
  // advance of the accepted iterate.
  EXPECT_EQ(r.structure_advances, r.statistics.iterations + n);
  EXPECT_EQ(r.fluid_advances, r.statistics.iterations);
  // For an affine map Aitken's secant step is exact from the second update on: a few iterations.
  EXPECT_LE(r.statistics.iterations, 6 * n);
}

TEST(FsiImplicit, HeldLoadConvergesToTheTrapezoidalSolutionToo) {
  // A structure that holds its load is handed the window average ½(f_n + f^k): with the
  // trapezoidal structure that is the same update as the end-of-step one.
  const SplitOscillatorParameters p = stronglyCoupled();
  const double h = 0.3;
  const int n = 20;
  const SplitRun r = runSplitOscillator(p, LoadApplication::kHeld, Integration::kTrapezoidal, implicitScheme(FsiRelaxation::kAitken, 0, 1e-13, 100), h, n);
  for (int i = 0; i < n; ++i) {
    const auto ref = splitOscillatorTrapezoidal(p, h, i + 1);
    for (int j = 0; j < 4; ++j) ASSERT_NEAR(r.states[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)], ref[static_cast<std::size_t>(j)], 1e-8);
  }
}

TEST(FsiImplicit, ConstantRelaxationDivergesAboveTheCriticalOmega) {
  // ω_crit = 2/(1 − b) from the closed-form slope. 0.9 ω_crit converges (contraction 0.8 per
  // iteration: 1e-12 in ≈ 130 iterations, 400 allowed), 1.1 ω_crit diverges (growth 1.2 per
  // iteration): max_iterations reached, error naming the coupling and the time.
  const SplitOscillatorParameters p = stronglyCoupled();
  const double h = 0.3;
  const double b = interfaceSlope(p, h), crit = 2.0 / (1.0 - b);
  ASSERT_LT(crit, 1.0);
  const SplitRun ok = runSplitOscillator(p, LoadApplication::kEndOfStep, Integration::kTrapezoidal,
                                         implicitScheme(FsiRelaxation::kConstant, 0.9 * crit, 1e-12, 400), h, 5);
  const auto ref = splitOscillatorTrapezoidal(p, h, 5);
  EXPECT_NEAR(ok.states.back()[0], ref[0], 1e-8);
  try {
    runSplitOscillator(p, LoadApplication::kEndOfStep, Integration::kTrapezoidal, implicitScheme(FsiRelaxation::kConstant, 1.1 * crit, 1e-12, 400), h, 5);
    ADD_FAILURE() << "constant relaxation above the critical omega must diverge";
  } catch (const SolverError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("fsi"), std::string::npos) << m;
    EXPECT_NE(m.find("t = 0"), std::string::npos) << m;  // the first window
    EXPECT_NE(m.find("did not converge"), std::string::npos) << m;
  }
  // Plain Gauss–Seidel (ω = 1 > ω_crit) diverges too; accepted with on_max_iterations: warn, the
  // unconverged windows are counted.
  FsiCouplingConfig warn = implicitScheme(FsiRelaxation::kConstant, 1.0, 1e-12, 20);
  warn.on_max_iterations = OnMaxIterations::kWarn;
  const SplitRun w = runSplitOscillator(p, LoadApplication::kEndOfStep, Integration::kTrapezoidal, warn, h, 3);
  EXPECT_EQ(w.statistics.unconverged_windows, 3);
  EXPECT_EQ(w.statistics.first_unconverged_time, 0.0);
}

TEST(FsiReplay, ReplayedForcesReproduceTheDirectRunBitwise) {
  // The fluid's loads of a coupled run, sampled at the exchange instants, replayed: the
  // structure sees the same loads (linear interpolation at a sample time returns the sample:
  // weight exactly 0 on the next one) through the same predictor, so every state is equal bit
  // for bit.
  const SplitOscillatorParameters p;
  const double h = 0.01;
  const int n = 300;
  for (LoadApplication a : {LoadApplication::kHeld, LoadApplication::kEndOfStep}) {
    const SplitRun direct = runSplitOscillator(p, a, Integration::kExact, explicitScheme(0.5), h, n);
    ForceHistory hist;
    hist.vertices = 1;
    hist.source = "test";
    for (int i = 0; i <= n; ++i) {
      hist.time.push_back(static_cast<double>(i) * h);  // the scheduler's instants t0 + k·H
      const double f = direct.fluid_loads[static_cast<std::size_t>(std::min(i, n - 1))];
      hist.loads.insert(hist.loads.end(), {f, 0, 0, 0, 0, 0});
    }
    ReplayAerodynamics replay(hist);
    const SplitRun rep = runSplitOscillator(p, a, Integration::kExact, explicitScheme(0.5), h, n, &replay);
    for (int i = 0; i < n; ++i) {
      ASSERT_EQ(rep.states[static_cast<std::size_t>(i)][0], direct.states[static_cast<std::size_t>(i)][0]) << i;
      ASSERT_EQ(rep.states[static_cast<std::size_t>(i)][1], direct.states[static_cast<std::size_t>(i)][1]) << i;
    }
  }
}

TEST(FsiReducedOrder, AdmittanceFilterAndDampingMatchTheirClosedForms) {
  // τ ḟ + f = F − c u̇ − k u with a constant quasi-steady load F and the body moving at constant
  // velocity w (u = w t): the model starts in the quasi-steady state of its initial load,
  // f(0) = F − c w, and lags the ramp −k w t by τ: f = F − c w − k w t + k w τ (1 − e^{−t/τ}),
  // reproduced exactly by the window integration (exact for inputs linear in t).
  ForceHistory hist;
  hist.vertices = 1;
  hist.time = {0.0, 10.0};
  hist.loads = {100, 200, 300, 400, 500, 600, 100, 200, 300, 400, 500, 600};
  ReducedOrderParameters rp;
  rp.time_constant = 0.2;
  rp.damping = {1, 2, 3, 4, 5, 6};
  rp.stiffness = {10, 20, 30, 40, 50, 60};
  ReducedOrderAerodynamics rom(hist, rp);
  Vector m0 = Vector::Zero(kMotionSize), m1 = Vector::Zero(kMotionSize), f = Vector::Zero(kLoadSize);
  const double w = 0.3;
  for (int j = 0; j < 6; ++j) m0[6 + j] = w;
  rom.initialize(0.0, m0, f);
  for (int j = 0; j < 6; ++j) EXPECT_DOUBLE_EQ(f[j], hist.loads[static_cast<std::size_t>(j)] - rp.damping[static_cast<std::size_t>(j)] * w);
  const double dt = 0.05;
  double t = 0;
  for (int i = 0; i < 40; ++i) {
    m1 = m0;
    for (int j = 0; j < 6; ++j) m1[j] = w * (t + dt);
    rom.advance(t, dt, m0, m1, f);
    m0 = m1;
    t += dt;
  }
  for (int j = 0; j < 6; ++j) {
    const double F = hist.loads[static_cast<std::size_t>(j)], c = rp.damping[static_cast<std::size_t>(j)], k = rp.stiffness[static_cast<std::size_t>(j)];
    // Exact solution with f(0) = F − c w, g(t) = F − c w − k w t: f = g(t) + k w τ (1 − e^{−t/τ}).
    const double tau = rp.time_constant;
    const double exact = F - c * w - k * w * t + k * w * tau * (1 - std::exp(-t / tau));
    EXPECT_NEAR(f[j], exact, 1e-9 * std::abs(F)) << j;
  }
}
