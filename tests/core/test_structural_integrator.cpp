#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <tuple>

#include "hstsim/core/error.hpp"
#include "hstsim/core/structural_integrator.hpp"

using namespace hstsim;

namespace {
SparseMatrix diag(std::initializer_list<double> v) {
  TripletAssembler a(static_cast<Index>(v.size()));
  Index i = 0;
  for (double x : v) a.add(i, i, x), ++i;
  return a.build();
}

// m x'' + c x' + k x = F0 sin(Ω t), with optional cubic spring g = k3 x³.
class Oscillator final : public SecondOrderSystem {
 public:
  Oscillator(double m, double c, double k, double f0, double omega, double k3 = 0.0)
      : M_(diag({m})), C_(diag({c})), K_(diag({k})), f0_(f0), w_(omega), k3_(k3) {}
  const SparseMatrix& mass() const override { return M_; }
  const SparseMatrix& damping() const override { return C_; }
  const SparseMatrix& stiffness() const override { return K_; }
  void appliedLoad(double t, VectorCRef, VectorCRef, Vector& f) const override { f(0) = f0_ * std::sin(w_ * t); }
  bool hasInternalForce() const override { return k3_ != 0.0; }
  SparseMatrix tangentPattern() const override { return diag({1.0}); }
  void internalForce(double, VectorCRef q, VectorCRef, Vector& g) const override { g(0) = k3_ * q(0) * q(0) * q(0); }
  void internalTangent(double, VectorCRef q, VectorCRef, SparseMatrix& kt, SparseMatrix&) const override {
    kt.valuePtr()[0] = 3 * k3_ * q(0) * q(0);
  }

 private:
  SparseMatrix M_, C_, K_;
  double f0_, w_, k3_;
};
}  // namespace

TEST(StructuralIntegrator, DampedFreeVibrationMatchesClosedForm) {
  const double m = 2.0, k = 800.0, zeta = 0.05;
  const double wn = std::sqrt(k / m), c = 2 * zeta * wn * m, wd = wn * std::sqrt(1 - zeta * zeta);
  Oscillator sys(m, c, k, 0.0, 0.0);
  IntegratorSettings s;
  s.rtol = 1e-9;
  s.atol_displacement = 1e-12;
  s.atol_velocity = 1e-10;
  s.max_step = 1e-3;
  StructuralIntegrator integ("oscillator", sys, s);
  const double x0 = 0.01;
  Vector q(1), v(1);
  q << x0;
  v << 0.0;
  integ.reinit(0.0, q, v, integ.consistentAcceleration(0.0, q, v));
  double max_err = 0;
  for (int i = 1; i <= 1000; ++i) {
    const double t = i * 1e-3;
    integ.advanceTo(t);
    const double exact = x0 * std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta * wn / wd * std::sin(wd * t));
    max_err = std::max(max_err, std::abs(integ.displacement()(0) - exact));
  }
  // rtol 1e-9 on a 1 cm amplitude over ~3 periods: global error stays well below 1e-7 of x0
  // (tolerance proportionality of BDF); 1e-6·x0 leaves margin for error accumulation.
  EXPECT_LT(max_err, 1e-6 * x0);
  EXPECT_DOUBLE_EQ(integ.time(), 1.0);
}

TEST(StructuralIntegrator, ForcedResponseMatchesSteadyStatePlusTransient) {
  const double m = 1.0, k = 400.0, c = 4.0, f0 = 10.0, W = 12.0;
  Oscillator sys(m, c, k, f0, W);
  IntegratorSettings s;
  s.rtol = 1e-9;
  s.atol_displacement = 1e-12;
  s.atol_velocity = 1e-10;
  StructuralIntegrator integ("oscillator", sys, s);
  Vector z = Vector::Zero(1);
  integ.reinit(0.0, z, z, integ.consistentAcceleration(0.0, z, z));
  integ.advanceTo(20.0);  // transient decays as exp(-c/(2m) t) = e^-40: only the steady state remains
  const double amp = f0 / std::hypot(k - m * W * W, c * W);
  const double phase = std::atan2(c * W, k - m * W * W);
  const double exact = amp * std::sin(W * 20.0 - phase);
  EXPECT_NEAR(integ.displacement()(0), exact, 1e-6 * amp);
}

TEST(StructuralIntegrator, CubicSpringConservesEnergy) {
  // Undamped Duffing oscillator: E = ½mv² + ½kx² + ¼k3x⁴ is a conservation law, which
  // exercises the nonlinear force and its analytic tangent.
  const double m = 1.0, k = 100.0, k3 = 1e6;
  Oscillator sys(m, 0.0, k, 0.0, 0.0, k3);
  IntegratorSettings s;
  s.rtol = 1e-10;
  s.atol_displacement = 1e-13;
  s.atol_velocity = 1e-11;
  s.max_step = 1e-3;
  StructuralIntegrator integ("duffing", sys, s);
  Vector q(1), v(1);
  q << 0.02;
  v << 0.0;
  integ.reinit(0.0, q, v, integ.consistentAcceleration(0.0, q, v));
  auto energy = [&] {
    const double x = integ.displacement()(0), u = integ.velocity()(0);
    return 0.5 * m * u * u + 0.5 * k * x * x + 0.25 * k3 * x * x * x * x;
  };
  const double e0 = energy();
  integ.advanceTo(2.0);
  // BDF is dissipative; with rtol 1e-10 the drift over ~10 periods stays below 1e-5 of E.
  EXPECT_NEAR(energy(), e0, 1e-5 * e0);
  EXPECT_GT(integ.statistics().jacobian_evaluations, 0);
}

TEST(StructuralIntegrator, ReinitAtTheSameInstantsIsBitwiseReproducible) {
  Oscillator sys(1.0, 0.3, 50.0, 2.0, 3.0);
  IntegratorSettings s;
  auto run = [&](bool interrupt) {
    auto integ = std::make_unique<StructuralIntegrator>("osc", sys, s);
    Vector z = Vector::Zero(1);
    integ->reinit(0.0, z, z, integ->consistentAcceleration(0.0, z, z));
    for (int seg = 0; seg < 4; ++seg) {
      for (int i = 1; i <= 50; ++i) integ->advanceTo(seg * 0.5 + i * 0.01);
      Vector q = integ->displacement(), v = integ->velocity(), a = integ->acceleration();
      if (interrupt && seg == 1) {  // a "restart": a brand-new integrator from the saved state
        integ = std::make_unique<StructuralIntegrator>("osc", sys, s);
      }
      integ->reinit((seg + 1) * 0.5, q, v, a);
    }
    return integ->displacement()(0);
  };
  EXPECT_EQ(run(false), run(true));
}

TEST(StructuralIntegrator, FailureNamesSubsystemTimeAndFlag) {
  // A load that becomes NaN makes IDA fail; the error must say where and when.
  class Bad final : public SecondOrderSystem {
   public:
    const SparseMatrix& mass() const override { return m_; }
    const SparseMatrix& damping() const override { return c_; }
    const SparseMatrix& stiffness() const override { return m_; }
    void appliedLoad(double t, VectorCRef, VectorCRef, Vector& f) const override {
      f(0) = t > 0.05 ? std::numeric_limits<double>::quiet_NaN() : 0.0;
    }
    SparseMatrix m_ = diag({1.0}), c_ = diag({0.0});
  } bad;
  StructuralIntegrator integ("bridge", bad, IntegratorSettings{});
  Vector z = Vector::Zero(1);
  integ.reinit(0.0, z, z, z);
  try {
    integ.advanceTo(1.0);
    FAIL() << "expected a SolverError";
  } catch (const SolverError& e) {
    EXPECT_EQ(e.subsystem(), "bridge");
    EXPECT_LT(e.flag(), 0);
    EXPECT_GT(e.time(), 0.04);
    EXPECT_NE(std::string(e.what()).find("subsystem 'bridge'"), std::string::npos) << e.what();
    EXPECT_EQ(static_cast<int>(e.exitCode()), 2);
  }
}

TEST(StructuralIntegrator, FixedStepKeepsItsFactorisationAtLargeTimes) {
  // A linear oscillator integrated with the fixed-step DIRK from t0 = 1e4 s in macro steps of one
  // step each: every step is shortened to its stop time by the round-off of t (≈ ulp(1e4)/h =
  // 2e-9 relative), which must not count as a new step size — one factorisation for the run
  // (before: one per macro step). The response still follows the closed form: ESDIRK3 at
  // ωh = 0.02 over 2 periods stays within 1e-5 of x0.
  const double m = 2.0, k = 800.0, zeta = 0.05;
  const double wn = std::sqrt(k / m), c = 2 * zeta * wn * m, wd = wn * std::sqrt(1 - zeta * zeta);
  Oscillator sys(m, c, k, 0.0, 0.0);
  IntegratorSettings s;
  s.method = IntegrationMethod::kSdirk;
  s.max_step = 1e-3;
  StructuralIntegrator integ("oscillator", sys, s);
  const double t0 = 1e4, x0 = 0.01;
  Vector q(1), v(1);
  q << x0;
  v << 0.0;
  integ.reinit(t0, q, v, integ.consistentAcceleration(t0, q, v));
  double max_err = 0;
  for (int i = 1; i <= 600; ++i) {
    const double t = t0 + i * 1e-3, tau = t - t0;
    integ.advanceTo(t);
    const double exact = x0 * std::exp(-zeta * wn * tau) * (std::cos(wd * tau) + zeta * wn / wd * std::sin(wd * tau));
    max_err = std::max(max_err, std::abs(integ.displacement()(0) - exact));
  }
  EXPECT_LE(integ.statistics().linear_solver_setups, 1);
  EXPECT_LT(max_err, 1e-5 * x0);
}

namespace {
// M q'' + C q' + K q = F sin(Ω t) with full (coupled) 2×2 matrices.
class TwoDof final : public SecondOrderSystem {
 public:
  TwoDof(const Eigen::Matrix2d& m, const Eigen::Matrix2d& c, const Eigen::Matrix2d& k, Eigen::Vector2d f, double omega)
      : M_(m.sparseView()), C_(c.sparseView()), K_(k.sparseView()), F_(f), w_(omega) {
    M_.makeCompressed(), C_.makeCompressed(), K_.makeCompressed();
  }
  const SparseMatrix& mass() const override { return M_; }
  const SparseMatrix& damping() const override { return C_; }
  const SparseMatrix& stiffness() const override { return K_; }
  void appliedLoad(double t, VectorCRef, VectorCRef, Vector& f) const override { f = F_ * std::sin(w_ * t); }
  bool loadIndependentOfState() const override { return independent; }
  bool independent = false;

 private:
  SparseMatrix M_, C_, K_;
  Eigen::Vector2d F_;
  double w_;
};

IntegratorSettings trapezoidal(double h) {
  IntegratorSettings s;
  s.method = IntegrationMethod::kSdirk;
  s.table = DirkTable::kTrapezoidal;
  s.max_step = h;
  return s;
}
}  // namespace

TEST(StructuralIntegrator, TrapezoidalStepIsNewmarkAverageAcceleration) {
  // Newmark β = ¼, γ = ½ written out independently (dense 2×2, effective stiffness
  // K + 2/h C + 4/h² M, the textbook recursion) against the ARKODE user table, coupled matrices,
  // harmonic load, 2000 steps at h = 1 ms — with the stage derivative evaluated and deduced.
  Eigen::Matrix2d M, C, K;
  M << 2.0, 0.3, 0.3, 1.0;
  K << 5000.0, -2000.0, -2000.0, 3000.0;
  C = 0.01 * M + 2e-4 * K;
  const Eigen::Vector2d F(10.0, -4.0);
  const double W = 17.0, h = 1e-3;
  for (const bool deduced : {false, true}) {
    TwoDof sys(M, C, K, F, W);
    sys.independent = deduced;
    StructuralIntegrator integ("2dof", sys, trapezoidal(h));
    Eigen::Vector2d q(0.01, -0.02), v(0.3, 0.0);
    Vector qv = q, vv = v;
    Vector a0 = integ.consistentAcceleration(0.0, qv, vv);
    integ.reinit(0.0, qv, vv, a0);
    Eigen::Vector2d a = M.lu().solve(F * 0.0 - C * v - K * q);
    const Eigen::Matrix2d Keff = K + 2.0 / h * C + 4.0 / (h * h) * M;
    const auto lu = Keff.partialPivLu();
    double max_rel = 0, scale = 0, max_a = 0, a_scale = 0;
    for (int i = 1; i <= 2000; ++i) {
      const double t = i * h;
      const Eigen::Vector2d rhs = F * std::sin(W * t) + M * (4.0 / (h * h) * q + 4.0 / h * v + a) + C * (2.0 / h * q + v);
      const Eigen::Vector2d q1 = lu.solve(rhs);
      const Eigen::Vector2d v1 = 2.0 / h * (q1 - q) - v;
      a = 4.0 / (h * h) * (q1 - q) - 4.0 / h * v - a;
      q = q1, v = v1;
      integ.advanceTo(t);
      scale = std::max(scale, q.cwiseAbs().maxCoeff());
      max_rel = std::max(max_rel, (integ.displacement() - q).cwiseAbs().maxCoeff());
      // The acceleration the integrator reports (deduced stages: from the step, Newmark's own
      // a₁ = 2(v₁ − v₀)/h − a₀; evaluated: from the equation of motion) is Newmark's a.
      a_scale = std::max(a_scale, a.cwiseAbs().maxCoeff());
      max_a = std::max(max_a, (integ.acceleration() - a).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(max_a, 1e-9 * a_scale) << (deduced ? "deduced" : "evaluated");
    // The same scheme by two roundings: the difference is round-off accumulated over 2000 steps
    // of a neutrally stable map (|R| = 1), ≲ 2000·1e-16·κ(Keff) relative; 1e-11 leaves margin
    // and is 7 orders below the method's own error at this step (order test below).
    EXPECT_LT(max_rel, 1e-11 * scale) << (deduced ? "deduced" : "evaluated");
    const IntegratorStatistics st = integ.statistics();
    EXPECT_EQ(st.steps, 2000);
    EXPECT_EQ(st.nonlinear_iterations, 2000);  // one implicit stage, one Newton step: one solve per step
    EXPECT_EQ(st.linear_solver_setups, 1);
  }
}

TEST(StructuralIntegrator, TrapezoidalConservesTheEnergyOfTheUndampedOscillator) {
  // The trapezoidal rule conserves every quadratic invariant of a linear system: E = ½vᵀMv +
  // ½qᵀKq of the undamped 2-DOF system, at ωh = 0.45 and 9.4 (a stiff mode, far beyond the
  // resolved range), to round-off over 5000 steps. ESDIRK3 (L-stable) loses most of the stiff
  // mode's energy over the same run: the test can tell the difference.
  Eigen::Matrix2d M, K;
  M << 1.0, 0.0, 0.0, 1.0;
  K << 2e5, 0.0, 0.0, 1.0e8;  // ω = 447 and 10 000 rad/s
  const Eigen::Matrix2d C = Eigen::Matrix2d::Zero();
  auto run = [&](DirkTable table) {
    TwoDof sys(M, C, K, Eigen::Vector2d::Zero(), 0.0);
    IntegratorSettings s = trapezoidal(1e-3);
    s.table = table;
    StructuralIntegrator integ("2dof", sys, s);
    Vector q(2), v(2);
    q << 0.01, 1e-4;
    v << 0.0, 0.0;
    integ.reinit(0.0, q, v, integ.consistentAcceleration(0.0, q, v));
    auto energy = [&] {
      const Eigen::Vector2d x = integ.displacement(), u = integ.velocity();
      return 0.5 * u.dot(M * u) + 0.5 * x.dot(K * x);
    };
    const double e0 = energy();
    double worst = 0;
    for (int i = 1; i <= 5000; ++i) {
      integ.advanceTo(i * 1e-3);
      worst = std::max(worst, std::abs(energy() - e0) / e0);
    }
    return worst;
  };
  // Round-off of 5000 steps: each step's relative energy error ~ 1e-16·κ; 1e-11 is ample and
  // far below the O(ωh)² phase error that any non-conservative order-2 method would show.
  EXPECT_LT(run(DirkTable::kTrapezoidal), 1e-11);
  EXPECT_GT(run(DirkTable::kEsdirk3), 1e-2);
}

TEST(StructuralIntegrator, TrapezoidalIsSecondOrder) {
  // Damped SDOF free vibration against the closed form at t = 1 s, h = 4, 2, 1 ms: the error must
  // fall by 2² per halving (observed order within 0.1 of 2 — the asymptotic range: ωh ≤ 0.08).
  const double m = 2.0, k = 800.0, zeta = 0.05;
  const double wn = std::sqrt(k / m), c = 2 * zeta * wn * m, wd = wn * std::sqrt(1 - zeta * zeta);
  const double x0 = 0.01, T = 1.0;
  const double exact = x0 * std::exp(-zeta * wn * T) * (std::cos(wd * T) + zeta * wn / wd * std::sin(wd * T));
  auto error = [&](double h) {
    Oscillator sys(m, c, k, 0.0, 0.0);
    StructuralIntegrator integ("oscillator", sys, trapezoidal(h));
    Vector q(1), v(1);
    q << x0;
    v << 0.0;
    integ.reinit(0.0, q, v, integ.consistentAcceleration(0.0, q, v));
    const int n = static_cast<int>(std::lround(T / h));
    for (int i = 1; i <= n; ++i) integ.advanceTo(i * h);
    return std::abs(integ.displacement()(0) - exact);
  };
  const double e4 = error(4e-3), e2 = error(2e-3), e1 = error(1e-3);
  EXPECT_NEAR(std::log2(e4 / e2), 2.0, 0.1);
  EXPECT_NEAR(std::log2(e2 / e1), 2.0, 0.1);
}

TEST(StructuralIntegrator, ButcherTableOfTheTrapezoidalRule) {
  const ButcherTable bt = butcherTable(DirkTable::kTrapezoidal);
  ASSERT_EQ(bt.stages, 2);
  EXPECT_EQ(bt.a, (std::vector<double>{0.0, 0.0, 0.5, 0.5}));
  EXPECT_EQ(bt.b, (std::vector<double>{0.5, 0.5}));
  EXPECT_EQ(bt.c, (std::vector<double>{0.0, 1.0}));
}

namespace {
// A chain of n masses with consistent (tridiagonal) mass, springs to the ground and between
// neighbours, Rayleigh damping, a harmonic force on the last mass: symmetric positive definite
// M, C, K with the coupling pattern of a FE model.
class Chain final : public SecondOrderSystem {
 public:
  explicit Chain(Index n) {
    TripletAssembler m(n), k(n);
    for (Index i = 0; i < n; ++i) {
      m.add(i, i, 4.0 + 0.01 * static_cast<double>(i % 7));
      k.add(i, i, 1e4 * (1.0 + 0.1 * static_cast<double>(i % 5)));
      if (i + 1 < n) {
        m.add(i, i + 1, 1.0), m.add(i + 1, i, 1.0);
        for (auto [a, b, s] : {std::tuple{i, i, 1.0}, std::tuple{i + 1, i + 1, 1.0}, std::tuple{i, i + 1, -1.0}, std::tuple{i + 1, i, -1.0}})
          k.add(a, b, 5e5 * s);
      }
    }
    M_ = m.build(), K_ = k.build();
    C_ = 0.5 * M_ + 1e-4 * K_;
    C_.makeCompressed();
  }
  const SparseMatrix& mass() const override { return M_; }
  const SparseMatrix& damping() const override { return C_; }
  const SparseMatrix& stiffness() const override { return K_; }
  void appliedLoad(double t, VectorCRef, VectorCRef, Vector& f) const override { f(f.size() - 1) = 1e3 * std::sin(40.0 * t); }

 private:
  SparseMatrix M_, C_, K_;
};
}  // namespace

TEST(StructuralIntegrator, CholmodSolvesEqualKluSolvesToRoundOff) {
  // The same run (ESDIRK3 and the trapezoidal rule, 300-DOF chain, 200 steps) with the effective
  // stiffness and the mass matrix factorised by KLU (LU) and by CHOLMOD (simplicial LDLᵀ,
  // supernodal LLᵀ): the solves differ by round-off only (κ(S) ~ 1e3 here, so ~1e-13 relative
  // per solve; 1e-10 of the response bounds the accumulation over 200 damped steps), and both
  // give the same number of factorisations.
  const Chain sys(300);
  for (const DirkTable table : {DirkTable::kEsdirk3, DirkTable::kTrapezoidal}) {
    auto run = [&](LinearSolver solver) {
      IntegratorSettings s = trapezoidal(1e-3);
      s.table = table;
      s.linear_solver = solver;
      StructuralIntegrator integ("chain", sys, s);
      Vector z = Vector::Zero(300);
      integ.reinit(0.0, z, z, integ.consistentAcceleration(0.0, z, z));
      integ.advanceTo(0.2);
      return std::pair{Vector(integ.displacement()), integ.statistics().linear_solver_setups};
    };
    const auto [klu, nk] = run(LinearSolver::kKlu);
    ASSERT_GT(klu.cwiseAbs().maxCoeff(), 1e-4);  // the force has moved the chain
    for (const LinearSolver solver : {LinearSolver::kCholmodSimplicial, LinearSolver::kCholmodSupernodal}) {
      const auto [chol, nc] = run(solver);
      EXPECT_LT((chol - klu).cwiseAbs().maxCoeff(), 1e-10 * klu.cwiseAbs().maxCoeff());
      EXPECT_EQ(nc, nk);
    }
  }
}

TEST(StructuralIntegrator, CholmodRefusesAnUnsymmetricModel) {
  class Unsymmetric final : public SecondOrderSystem {
   public:
    const SparseMatrix& mass() const override { return m_; }
    const SparseMatrix& damping() const override { return c_; }
    const SparseMatrix& stiffness() const override { return k_; }
    void appliedLoad(double, VectorCRef, VectorCRef, Vector&) const override {}
    SparseMatrix m_ = diag({1.0, 1.0}), c_ = diag({0.0, 0.0}), k_ = [] {
      TripletAssembler a(2);
      a.add(0, 0, 2.0), a.add(1, 1, 2.0), a.add(0, 1, 1.0);  // a gyroscopic-like, unsymmetric term
      return a.build();
    }();
  } sys;
  IntegratorSettings s = trapezoidal(1e-3);
  s.linear_solver = LinearSolver::kCholmodSimplicial;
  try {
    StructuralIntegrator integ("rotor", sys, s);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rotor"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("stiffness"), std::string::npos) << e.what();
  }
  s.linear_solver = LinearSolver::kKlu;  // KLU takes it
  EXPECT_NO_THROW(StructuralIntegrator("rotor", sys, s));
  // Both mirror entries present: a difference of 1e-6 of the largest entry is refused, one of
  // 2e-15 (round-off of an assembly, inside the check's 1e-13 relative tolerance) is taken.
  s.linear_solver = LinearSolver::kCholmodSimplicial;
  for (const double mirror : {1.0 + 2e-6, 1.0 + 4e-15}) {
    TripletAssembler a(2);
    a.add(0, 0, 2.0), a.add(1, 1, 2.0), a.add(0, 1, 1.0), a.add(1, 0, mirror);
    sys.k_ = a.build();
    if (mirror > 1.0 + 1e-9)
      EXPECT_THROW(StructuralIntegrator("rotor", sys, s), std::invalid_argument);
    else
      EXPECT_NO_THROW(StructuralIntegrator("rotor", sys, s));
  }
}

TEST(StructuralIntegrator, StageShortcutsOfStifflyAccurateTablesEqualArkodesSolves) {
  // For a model whose load reads t only, the fixed-step solver deduces the stage derivatives and,
  // for stiffly accurate tables with an explicit first stage (trapezoidal, TR-BDF2, ESDIRK3),
  // takes the step's update from the last stage instead of ARKODE's mass solve and the
  // acceleration from the stage equations instead of M⁻¹f. Against the same run with every
  // derivative evaluated and ARKODE's own update (the model declaring its load state-dependent):
  // equal to round-off (1e-10 of the response over 500 steps), and the reported acceleration
  // equals M⁻¹(f − Cv − Kq) at the reported state.
  Eigen::Matrix2d M, C, K;
  M << 2.0, 0.3, 0.3, 1.0;
  K << 5000.0, -2000.0, -2000.0, 3000.0;
  C = 0.01 * M + 2e-4 * K;
  const Eigen::Vector2d F(10.0, -4.0);
  for (const DirkTable table : {DirkTable::kTrapezoidal, DirkTable::kTrBdf2, DirkTable::kEsdirk3, DirkTable::kSdirk2}) {
    // Which tables take the shortcut: b equal to A's last row and an explicit first stage.
    const ButcherTable bt = butcherTable(table);
    bool sa = bt.a[0] == 0.0;
    for (int j = 0; j < bt.stages; ++j) sa = sa && bt.b[j] == bt.a[(bt.stages - 1) * bt.stages + j];
    EXPECT_EQ(sa, table != DirkTable::kSdirk2) << static_cast<int>(table);
    auto run = [&](bool deduced) {
      TwoDof sys(M, C, K, F, 17.0);
      sys.independent = deduced;
      IntegratorSettings s = trapezoidal(2e-3);
      s.table = table;
      StructuralIntegrator integ("2dof", sys, s);
      Vector q(2), v(2);
      q << 0.01, -0.02;
      v << 0.3, 0.0;
      integ.reinit(0.0, q, v, integ.consistentAcceleration(0.0, q, v));
      double a_err = 0, a_scale = 0;
      for (int i = 1; i <= 500; ++i) {
        integ.advanceTo(i * 2e-3);
        if (i % 50 == 0) integ.restart(i * 2e-3);  // segment boundaries, as the components do
        const Vector qi = integ.displacement(), vi = integ.velocity();
        const Vector exact = integ.consistentAcceleration(i * 2e-3, qi, vi);
        a_scale = std::max(a_scale, exact.cwiseAbs().maxCoeff());
        a_err = std::max(a_err, (integ.acceleration() - exact).cwiseAbs().maxCoeff());
      }
      EXPECT_LT(a_err, 1e-10 * a_scale) << static_cast<int>(table) << " deduced " << deduced;
      return std::pair{Vector(integ.displacement()), Vector(integ.velocity())};
    };
    const auto [q1, v1] = run(true);
    const auto [q0, v0] = run(false);
    EXPECT_LT((q1 - q0).cwiseAbs().maxCoeff(), 1e-10 * q0.cwiseAbs().maxCoeff()) << static_cast<int>(table);
    EXPECT_LT((v1 - v0).cwiseAbs().maxCoeff(), 1e-10 * v0.cwiseAbs().maxCoeff()) << static_cast<int>(table);
  }
}
