#include "coupling/fsi/split_oscillator.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

#include <Eigen/Eigenvalues>

namespace hstsim::coupling::fsi {

OscillatorStructure::OscillatorStructure(std::string name, const SplitOscillatorParameters& p, LoadApplication application,
                                         Integration integration)
    : Component(std::move(name)), p_(p), application_(application), integration_(integration) {}

void OscillatorStructure::initialize(double t0) {
  t_ = t0;
  x_ = p_.x1;
  v_ = p_.v1;
  // The load at t0 is the coupling spring's, kc (x2 − x1): the start value of the first step of
  // an end-of-step structure (the fluid's initial load, the same expression and bits).
  previous_ = p_.kc * (p_.x2 - p_.x1);
  has_previous_ = true;
  advances_ = 0;
}

void OscillatorStructure::advance(double t, double h) {
  ++advances_;
  // The load over the step: constant (kHeld), or linear from the previous step's end value to
  // the handed one (kEndOfStep; the first step has no previous value and holds it).
  const double f0 = (application_ == LoadApplication::kEndOfStep && has_previous_) ? previous_ : input_;
  const double f1 = input_;
  const double m = p_.m1, k = p_.k1;
  if (integration_ == Integration::kExact) {
    // m x'' + k x = f0 + (f1 − f0) s / h: x = (f0 + b s)/k + (x0 − f0/k) cos ωs + (v0 − b/k)/ω sin ωs.
    const double w = std::sqrt(k / m), b = (f1 - f0) / h;
    const double c = std::cos(w * h), s = std::sin(w * h);
    const double a0 = x_ - f0 / k, b0 = v_ - b / k;
    const double x = (f0 + b * h) / k + a0 * c + b0 / w * s;
    const double v = b / k - a0 * w * s + b0 * c;
    x_ = x, v_ = v;
  } else {
    // Newmark average acceleration: x1 = x0 + h/2 (v0 + v1), v1 = v0 + h/2 (a0 + a1), m a = f − k x.
    const double q = h * h / (4 * m);
    const double x = (x_ + h * v_ + q * (f0 + f1 - k * x_)) / (1 + q * k);
    v_ = 2 * (x - x_) / h - v_;
    x_ = x;
  }
  previous_ = f1;
  has_previous_ = true;
  t_ = t + h;
}

void OscillatorStructure::readMotion(Vector& motion) const {
  motion.setZero();
  motion[0] = x_;
  motion[6] = v_;
}

void OscillatorStructure::saveState(StateArchive& a) const {
  const double s[] = {t_, x_, v_, input_, previous_};
  a.putReals(name() + "/state", s);
  a.putInt(name() + "/has_previous", has_previous_ ? 1 : 0);
}

void OscillatorStructure::loadState(const StateArchive& a) {
  const auto& s = a.reals(name() + "/state", 5);
  t_ = s[0], x_ = s[1], v_ = s[2], input_ = s[3], previous_ = s[4];
  has_previous_ = a.integer(name() + "/has_previous") != 0;
}

OscillatorFluid::OscillatorFluid(const SplitOscillatorParameters& p, Integration integration, int substeps)
    : p_(p), integration_(integration), substeps_(substeps) {}

void OscillatorFluid::initialize(double t0, const Vector& motion, Vector& loads) {
  t_ = t0;
  x_ = p_.x2;
  v_ = p_.v2;
  loads.setZero();
  loads[0] = p_.kc * (x_ - motion[0]);
}

void OscillatorFluid::advance(double t, double dt, const Vector& ms, const Vector& me, Vector& loads) {
  ++advances_;
  const double m = p_.m2, c = p_.c2, k = p_.k2 + p_.kc;
  if (integration_ == Integration::kTrapezoidal) {
    // m a + c v + k x = kc x1, x1 at the window's ends (linear in between).
    const double g0 = p_.kc * ms[0], g1 = p_.kc * me[0];
    const double a0 = (g0 - c * v_ - k * x_) / m;
    // x1 = x0 + h/2 (v0 + v1), v1 = v0 + h/2 (a0 + a1), m a1 = g1 − c v1 − k x1: solve for v1.
    const double h = dt;
    // a1 = (g1 − c v1 − k (x0 + h/2 (v0 + v1)))/m;  v1 = v0 + h/2 (a0 + a1)
    const double num = v_ + 0.5 * h * a0 + 0.5 * h / m * (g1 - k * (x_ + 0.5 * h * v_));
    const double den = 1 + 0.5 * h / m * (c + 0.5 * h * k);
    const double v1 = num / den;
    x_ = x_ + 0.5 * h * (v_ + v1);
    v_ = v1;
  } else {
    // RK4 with the structure's x1 Hermite-interpolated over the window.
    const double x10 = ms[0], v10 = ms[6], x11 = me[0], v11 = me[6];
    auto x1 = [&](double s) {  // s ∈ [0, 1]
      const double s2 = s * s, s3 = s2 * s;
      return (2 * s3 - 3 * s2 + 1) * x10 + (s3 - 2 * s2 + s) * dt * v10 + (-2 * s3 + 3 * s2) * x11 + (s3 - s2) * dt * v11;
    };
    auto acc = [&](double s, double x, double v) { return (p_.kc * x1(s) - c * v - k * x) / m; };
    const double h = dt / substeps_;
    for (int i = 0; i < substeps_; ++i) {
      const double s0 = static_cast<double>(i) / substeps_, sh = (i + 0.5) / substeps_, s1 = static_cast<double>(i + 1) / substeps_;
      const double k1x = v_, k1v = acc(s0, x_, v_);
      const double k2x = v_ + 0.5 * h * k1v, k2v = acc(sh, x_ + 0.5 * h * k1x, v_ + 0.5 * h * k1v);
      const double k3x = v_ + 0.5 * h * k2v, k3v = acc(sh, x_ + 0.5 * h * k2x, v_ + 0.5 * h * k2v);
      const double k4x = v_ + h * k3v, k4v = acc(s1, x_ + h * k3x, v_ + h * k3v);
      x_ += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
      v_ += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    }
  }
  t_ = t + dt;
  loads.setZero();
  loads[0] = p_.kc * (x_ - me[0]);
}

void OscillatorFluid::saveState(StateArchive& a, const std::string& prefix) const {
  const double s[] = {t_, x_, v_};
  a.putReals(prefix + "/state", s);
}

void OscillatorFluid::loadState(const StateArchive& a, const std::string& prefix) {
  const auto& s = a.reals(prefix + "/state", 3);
  t_ = s[0], x_ = s[1], v_ = s[2];
}

SplitRun runSplitOscillator(const SplitOscillatorParameters& p, LoadApplication application, Integration integration,
                            const FsiCouplingConfig& coupling, double h, int steps, AerodynamicSolver* fluid_override) {
  OscillatorStructure s("structure", p, application, integration);
  OscillatorFluid own(p, integration);
  AerodynamicSolver& fluid = fluid_override ? *fluid_override : own;
  FsiCouplingConfig c = coupling;
  c.interval = 1;
  SchedulerSettings ss;
  ss.t0 = 0.0;
  ss.macro_step = h;
  ss.segment_steps = 1 << 30;
  Scheduler sch(ss);
  FluidStructureCoupling cpl("fsi", c, ss.t0, h, s, s, fluid);
  sch.add(s);
  sch.add(cpl);
  sch.initialize();
  SplitRun r;
  r.states.reserve(static_cast<std::size_t>(steps));
  r.fluid_loads.reserve(static_cast<std::size_t>(steps));
  for (int i = 0; i < steps; ++i) {
    sch.step();
    r.fluid_loads.push_back(cpl.fluidLoads()[0]);
    r.states.push_back({s.x(), s.v(), own.x(), own.v()});
  }
  r.statistics = cpl.statistics();
  r.structure_advances = s.advances();
  r.fluid_advances = own.advances();
  return r;
}

namespace {
Eigen::Matrix4d systemMatrix(const SplitOscillatorParameters& p) {
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  A(0, 1) = 1;
  A(1, 0) = -(p.k1 + p.kc) / p.m1;
  A(1, 2) = p.kc / p.m1;
  A(2, 3) = 1;
  A(3, 0) = p.kc / p.m2;
  A(3, 2) = -(p.k2 + p.kc) / p.m2;
  A(3, 3) = -p.c2 / p.m2;
  return A;
}
}  // namespace

std::array<double, 4> splitOscillatorExact(const SplitOscillatorParameters& p, double t) {
  const Eigen::Matrix4d A = systemMatrix(p);
  Eigen::EigenSolver<Eigen::Matrix4d> es(A);
  const Eigen::Matrix4cd V = es.eigenvectors();
  const Eigen::Vector4cd lam = es.eigenvalues();
  const Eigen::Vector4cd y0(p.x1, p.v1, p.x2, p.v2);
  const Eigen::Vector4cd c = V.partialPivLu().solve(y0);
  Eigen::Vector4cd e;
  for (int i = 0; i < 4; ++i) e[i] = std::exp(lam[i] * t) * c[i];
  const Eigen::Vector4cd y = V * e;
  return {y[0].real(), y[1].real(), y[2].real(), y[3].real()};
}

std::array<double, 4> splitOscillatorTrapezoidal(const SplitOscillatorParameters& p, double h, int n) {
  const Eigen::Matrix4d A = systemMatrix(p), I = Eigen::Matrix4d::Identity();
  const Eigen::Matrix4d L = I - 0.5 * h * A, R = I + 0.5 * h * A;
  const Eigen::PartialPivLU<Eigen::Matrix4d> lu(L);
  Eigen::Vector4d y(p.x1, p.v1, p.x2, p.v2);
  for (int i = 0; i < n; ++i) y = lu.solve(R * y);
  return {y[0], y[1], y[2], y[3]};
}

double splitOscillatorExplicitError(const SplitOscillatorParameters& p, LoadApplication application, double lambda, double h, double T) {
  FsiCouplingConfig c;
  c.scheme = FsiScheme::kExplicit;
  c.lambda = lambda;
  const int n = static_cast<int>(std::lround(T / h));
  const SplitRun r = runSplitOscillator(p, application, Integration::kExact, c, h, n);
  double e = 0;
  for (int i = 0; i < n; ++i) e = std::max(e, std::abs(r.states[static_cast<std::size_t>(i)][0] - splitOscillatorExact(p, (i + 1) * h)[0]));
  return e;
}

}  // namespace hstsim::coupling::fsi
