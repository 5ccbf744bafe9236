// Rails as Timoshenko beams by modal superposition (subsystems/track): closed-form checks of
// shared/reference/track_bridge.md §1, §4, input errors and the checkpoint round trip.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include <Eigen/SparseCholesky>

#include "hstsim/core/error.hpp"
#include "hstsim/core/state_archive.hpp"
#include "subsystems/track/rail.hpp"
#include "subsystems/track/rail_modal.hpp"

namespace {

using hstsim::Index;
using hstsim::Matrix;
using hstsim::SparseMatrix;
using hstsim::Vector;
using namespace hstsim::track;
constexpr double kPi = std::numbers::pi;

// The sheet's frequency equation, solved here independently of the model:
// (ρ²AI)ω⁴ − [ρAEIk² + ρAκGA + ρIκGAk²]ω² + κGAEIk⁴ = 0, lower root.
double timoshenkoLowerHz(const RailSection& s, double I, double k) {
  const double rho = s.mass_per_length / s.area, A = s.area, E = s.youngs_modulus;
  const double kGA = s.shear_coefficient * s.shear_modulus * A;
  const double c4 = rho * rho * A * I;
  const double c2 = rho * A * E * I * k * k + rho * A * kGA + rho * I * kGA * k * k;
  const double c0 = kGA * E * I * std::pow(k, 4);
  const double w2 = (c2 - std::sqrt(c2 * c2 - 4 * c4 * c0)) / (2 * c4);
  return std::sqrt(w2) / (2 * kPi);
}

Matrix block(const SparseMatrix& A, Index o, Index n) { return Matrix(A).block(o, o, n, n); }

// Natural frequencies (Hz, ascending) and mass-normalised shapes of one direction of rail 0
// (the bending directions have the two fields q and p next to each other).
struct DirModes {
  Vector hz;
  Matrix shapes;
};
DirModes directionModes(const RailModal& m, RailDirection d) {
  const Index o = m.dofOffset(0, d);
  const Index n = (d == RailDirection::kTorsion ? 1 : 2) * m.modeCount(d);
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> es(block(m.stiffness(), o, n), block(m.mass(), o, n));
  return {es.eigenvalues().cwiseSqrt() / (2 * kPi), es.eigenvectors()};
}

RailConfig freeRail() {
  RailConfig c;
  c.window_length = 20.0;
  c.fasteners.vertical_stiffness = c.fasteners.lateral_stiffness = c.fasteners.roll_stiffness = 0.0;
  c.fasteners.vertical_damping = c.fasteners.lateral_damping = c.fasteners.roll_damping = 0.0;
  return c;
}

TEST(RailModal, FreeRailFrequenciesMatchTimoshenkoEquation) {
  const RailConfig c = freeRail();
  const RailModal m(c);
  ASSERT_GE(m.modeCount(RailDirection::kVertical), 20);
  ASSERT_GE(m.modeCount(RailDirection::kLateral), 20);
  const struct {
    RailDirection d;
    double I;
    const char* name;
  } cases[] = {{RailDirection::kVertical, c.section.vertical_inertia, "vertical"},
               {RailDirection::kLateral, c.section.lateral_inertia, "lateral"}};
  for (const auto& cs : cases) {
    const DirModes dm = directionModes(m, cs.d);
    double worst = 0;
    // The lowest nv eigenvalues are the bending branch (the shear branch starts at
    // sqrt(κGA/ρI)/2π ≈ 5 kHz, above the 3 kHz cut-off).
    for (int k = 1; k <= 20; ++k) {
      const double ref = timoshenkoLowerHz(c.section, cs.I, k * kPi / c.window_length);
      worst = std::max(worst, std::abs(dm.hz(k - 1) / ref - 1));
    }
    std::printf("free rail %s: f1 = %.4f Hz, f20 = %.3f Hz, worst relative error over 20 modes %.2e\n", cs.name,
                dm.hz(0), dm.hz(19), worst);
    // The brief's 0.5 %. The two-field modal form reproduces the frequency equation exactly
    // (the 2×2 block per wave number has that characteristic polynomial), so the error is
    // the eigen-solver's rounding, ~1e-12.
    EXPECT_LT(worst, 5e-3) << cs.name;
  }
  // Torsion: ω = kπ/L·sqrt(GK/ρI_p).
  const DirModes dt = directionModes(m, RailDirection::kTorsion);
  const double ft1 = kPi / c.window_length * std::sqrt(c.section.torsional_rigidity / c.section.polar_inertia_per_length) / (2 * kPi);
  EXPECT_NEAR(dt.hz(0) / ft1, 1.0, 1e-9);
}

TEST(RailModal, RailMaterialDampingIsStiffnessProportional) {
  // ζ(f) = damping_ratio · f / damping_frequency on every free-rail mode (C = βK_rail, so the
  // modes stay the undamped ones): exact up to rounding.
  RailConfig c = freeRail();
  c.section.damping_ratio = 0.01;
  c.section.damping_frequency = 1000.0;
  const RailModal m(c);
  const DirModes dm = directionModes(m, RailDirection::kVertical);
  const Index o = m.dofOffset(0, RailDirection::kVertical), n = 2 * m.modeCount(RailDirection::kVertical);
  const Matrix C = block(m.damping(), o, n);
  double worst = 0;
  for (int i : {0, 9, 19, static_cast<int>(n) - 1}) {  // the last one is a shear mode
    const Vector phi = dm.shapes.col(i);
    const double omega = 2 * kPi * dm.hz(i);
    const double zeta = phi.dot(C * phi) / (2 * omega);
    worst = std::max(worst, std::abs(zeta / (0.01 * dm.hz(i) / 1000.0) - 1));
  }
  EXPECT_LT(worst, 1e-8);
}

// Continuous foundation k = 60 MN/m / 0.65 m realised by fasteners every 0.1 m
// (β·d = 0.14), on a rail with 1000× the shear modulus: the closed form is the
// Euler–Bernoulli Winkler beam, and with CHN60's own κGA the concentrated-load shear
// deflection adds +6.2 % to the static deflection (Fourier integral
// (1/π)∫ds/(k + EIs⁴/(1 + EIs²/κGA)), computed when this test was written), which is not
// what the closed form describes.
RailConfig winklerRail(double damping_ratio) {
  RailConfig c;
  c.window_length = 30.0;
  c.support_spacing = 0.1;
  c.section.shear_modulus *= 1000.0;
  const double k = 6.0e7 / 0.65;  // N/m² foundation modulus
  c.fasteners.vertical_stiffness = k * c.support_spacing;
  c.fasteners.vertical_damping = 2 * damping_ratio * std::sqrt(k * c.section.mass_per_length) * c.support_spacing;
  // Vertical modes up to 12 kHz: 181 modes, a_max = 181π/L = 13.9β (the truncated series
  // misses ≈ 16β³/(3π a_max³) ≈ 0.06 % of the static deflection); lateral and torsion are
  // not looked at here: few modes.
  c.modes.max_frequency_vertical = 12000.0;
  c.modes.max_frequency_lateral = 50.0;
  c.modes.max_frequency_torsion = 50.0;
  return c;
}

struct Winkler {
  double k, EI, m, beta, vcr;
  explicit Winkler(const RailConfig& c)
      : k(c.fasteners.vertical_stiffness / c.support_spacing), EI(c.section.youngs_modulus * c.section.vertical_inertia),
        m(c.section.mass_per_length), beta(std::pow(k / (4 * EI), 0.25)), vcr(std::pow(4 * k * EI / (m * m), 0.25)) {}
  double w0(double P) const { return P * beta / (2 * k); }
};

TEST(RailModal, StaticDeflectionOnDenseSupportsMatchesWinkler) {
  const RailConfig c = winklerRail(0.0);
  const RailModal m(c);
  const Winkler w(c);
  const double P = 1.0e5, x = 15.0;  // between two supports, 15 m = 20/β from both ends
  const RailLoad load{0, x, 0.0, 0.0, -P, 0.0, 0.0};
  RailModal model(c);
  model.setLoads(std::span(&load, 1));
  Vector f = Vector::Zero(model.dofCount()), zero = Vector::Zero(model.dofCount());
  model.appliedLoad(0.0, zero, zero, f);
  Eigen::SimplicialLDLT<SparseMatrix> ldlt(model.stiffness());
  ASSERT_EQ(ldlt.info(), Eigen::Success);
  const Vector q = ldlt.solve(f);
  const double wx = -model.railMotion(0, x, q, zero).vertical;
  std::printf("static: beta = %.4f 1/m, w0 = P beta/(2k) = %.6e m, modal %.6e m (%+.3f %%), %d vertical modes, %zu supports\n",
              w.beta, w.w0(P), wx, 100 * (wx / w.w0(P) - 1), model.modeCount(RailDirection::kVertical),
              model.supportCount());
  // 0.5 %: modal truncation ≈ 0.06 % and discrete supports at β·d = 0.14 (the load midway
  // between two supports); the residual rotary/shear flexibility at 1000·G is < 0.01 %.
  EXPECT_NEAR(wx / w.w0(P), 1.0, 5e-3);
}

// The load ramped in smoothly (half cosine over 10 ms, i.e. about 2 periods of the
// foundation frequency sqrt(k/m) = 196 Hz) so that the start transient stays small; 10 %
// foundation damping makes what remains decay (e^{-ζω₀t}: 2.5 % left after 30 ms).
class RampedLoad final : public hstsim::SecondOrderSystem {
 public:
  RampedLoad(const RailModal& m, double ramp) : m_(m), ramp_(ramp) {}
  const SparseMatrix& mass() const override { return m_.mass(); }
  const SparseMatrix& damping() const override { return m_.damping(); }
  const SparseMatrix& stiffness() const override { return m_.stiffness(); }
  void appliedLoad(double t, hstsim::VectorCRef q, hstsim::VectorCRef v, Vector& f) const override {
    m_.appliedLoad(t, q, v, f);
    if (t < ramp_) f *= 0.5 * (1 - std::cos(kPi * std::max(t, 0.0) / ramp_));
  }

 private:
  const RailModal& m_;
  double ramp_;
};

// Undamped steady state of the damped beam in the moving frame, w(0) by the Fourier
// integral (1/π)∫Re 1/(EIs⁴ − mv²s² − icvs + k) ds: quantifies what the 10 % damping does to
// the closed form (damping changes w(0) only at second order).
double dampedUnderLoad(const Winkler& w, double c, double v, double P) {
  const int n = 400000;
  const double smax = 100 * w.beta, ds = smax / n;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    const double s = i * ds;
    const std::complex<double> D(w.EI * std::pow(s, 4) - w.m * v * v * s * s + w.k, -c * v * s);
    sum += (i == 0 || i == n ? 0.5 : 1.0) * (1.0 / D).real();
  }
  return P * sum * ds / kPi;
}

TEST(RailModal, MovingLoadOnDenseSupportsMatchesWinkler) {
  const double zeta = 0.1;
  const RailConfig c = winklerRail(zeta);
  const Winkler w(c);
  const double P = 1.0e5;
  for (double alpha : {0.3, 0.5}) {
    RailModal model(c);
    const double v = alpha * w.vcr, x_start = 5.0;
    const RailLoad load{0, x_start, 0.0, v, -P, 0.0, 0.0};
    model.setLoads(std::span(&load, 1));
    const RampedLoad ramped(model, 0.01);
    hstsim::IntegratorSettings s;
    s.method = hstsim::IntegrationMethod::kSdirk;
    s.max_step = 2e-5;  // 9 mm of load travel at 0.5 v_cr per step, 1/β = 0.73 m
    hstsim::StructuralIntegrator integ("rail", ramped, s);
    const Vector zero = Vector::Zero(model.dofCount());
    integ.reinit(0.0, zero, zero, zero);
    // Deflection under the load over 26–34 ms (the load 12–15 m from the window's ends at
    // both speeds, ≥ 9/β): mean and spread.
    double lo = 1e9, hi = -1e9, sum = 0;
    int count = 0;
    for (int i = 1; i <= 34; ++i) {
      const double t = i * 1e-3;
      integ.advanceTo(t);
      if (t < 0.026 - 1e-12) continue;
      const double d = -model.railMotion(0, load.positionAt(t), integ.displacement(), integ.velocity()).vertical;
      lo = std::min(lo, d);
      hi = std::max(hi, d);
      sum += d;
      ++count;
    }
    const double mean = sum / count;
    const double closed = w.w0(P) / std::sqrt(1 - alpha * alpha);
    const double damped = dampedUnderLoad(w, c.fasteners.vertical_damping / c.support_spacing, v, P);
    std::printf("moving load v/vcr = %.1f (v = %.1f m/s, vcr = %.1f m/s): modal %.6e m (spread %.2e), "
                "w0/sqrt(1-a^2) = %.6e m (%+.3f %%), damped steady state %.6e m (%+.3f %%)\n",
                alpha, v, w.vcr, mean, hi - lo, closed, 100 * (mean / closed - 1), damped, 100 * (mean / damped - 1));
    // 2 % (the brief's): the undamped closed form against a run with ζ = 0.1, which by the
    // Fourier integral lowers the steady value by 0.13 % (α = 0.3) and 0.50 % (α = 0.5);
    // plus the 0.03 % static discretisation error of the test above and the decayed
    // start transient (the spread over the 8 ms window).
    EXPECT_NEAR(mean / closed, 1.0, 0.02) << "alpha " << alpha;
    EXPECT_NEAR(mean / damped, 1.0, 0.01) << "alpha " << alpha;
    EXPECT_LT(hi - lo, 0.01 * closed);
  }
}

TEST(RailModal, PinnedPinnedResonanceOfSupportedRail) {
  // CHN60 on CRTS II fasteners every 0.65 m. Supports at j·d with L = 20 d, so that the
  // mode with wavelength 2d has its nodes on the supports (the pinned-pinned mode).
  RailConfig c;
  c.support_spacing = 0.65;
  c.support_offset = 0.65;
  c.window_length = 20 * 0.65;
  c.modes.max_frequency_vertical = 2500.0;
  const RailModal m(c);
  const DirModes dm = directionModes(m, RailDirection::kVertical);
  // Share of the fasteners in each mode's strain energy; the pinned-pinned mode has none.
  RailConfig bare = c;
  bare.fasteners.vertical_stiffness = 0.0;
  const RailModal mb(bare);
  const Index o = m.dofOffset(0, RailDirection::kVertical), n = 2 * m.modeCount(RailDirection::kVertical);
  const Matrix K = block(m.stiffness(), o, n), Kf = K - block(mb.stiffness(), o, n);
  double best_share = 1e9, f_pp = 0;
  for (Index i = 0; i < n; ++i) {
    if (dm.hz(i) < 500 || dm.hz(i) > 1500) continue;
    const Vector phi = dm.shapes.col(i);
    const double share = phi.dot(Kf * phi) / phi.dot(K * phi);
    if (share < best_share) best_share = share, f_pp = dm.hz(i);
  }
  const double span_ref = timoshenkoLowerHz(c.section, c.section.vertical_inertia, kPi / c.support_spacing);
  std::printf("pinned-pinned: %.2f Hz (fastener energy share %.1e); SS Timoshenko span of 0.65 m %.2f Hz; "
              "%d vertical modes, %zu supports\n", f_pp, best_share, span_ref, m.modeCount(RailDirection::kVertical),
              m.supportCount());
  EXPECT_GT(f_pp, 900.0);  // the sheet's 900–1100 Hz
  EXPECT_LT(f_pp, 1100.0);
  EXPECT_LT(best_share, 1e-10);
  EXPECT_NEAR(f_pp / span_ref, 1.0, 1e-9);  // its supports do not move: a simply supported span
}

TEST(RailModal, LateralTorsionCouplingThroughTheFoot) {
  // The lateral fastener force at the foot, e = 0.08 m below the rail axis: a lateral load at
  // the axis tips the rail (head further out than the foot: roll < 0 about +x for +y), and
  // the fastener's lateral force acts on v + eφ only. Matrices stay symmetric.
  RailConfig c;
  c.window_length = 13.0;
  c.fasteners.lateral_force_depth = 0.08;
  c.modes.max_frequency_vertical = c.modes.max_frequency_lateral = c.modes.max_frequency_torsion = 1500.0;
  RailModal m(c);
  const Matrix K(m.stiffness()), C(m.damping());
  EXPECT_LT((K - K.transpose()).cwiseAbs().maxCoeff(), 1e-9 * K.cwiseAbs().maxCoeff());
  EXPECT_LT((C - C.transpose()).cwiseAbs().maxCoeff(), 1e-9 * C.cwiseAbs().maxCoeff());
  const RailLoad load{0, 6.5, 0.0, 0.0, 0.0, 1e4, 0.0};
  m.setLoads(std::span(&load, 1));
  Vector f = Vector::Zero(m.dofCount()), zero = Vector::Zero(m.dofCount());
  m.appliedLoad(0.0, zero, zero, f);
  const Vector q = Eigen::SimplicialLDLT<SparseMatrix>(m.stiffness()).solve(f);
  const RailPointMotion p = m.railMotion(0, 6.5, q, zero);
  EXPECT_GT(p.lateral, 0.0);
  EXPECT_LT(p.roll, 0.0);
  // Force balance: the lateral fastener forces carry the load (statics, no base motion).
  double sum = 0, moment = 0;
  for (std::size_t s = 0; s < m.supportCount(); ++s) {
    sum += m.fastenerForce(0, s, q, zero).lateral;
    moment += m.fastenerForce(0, s, q, zero).moment;
  }
  std::printf("lateral 10 kN at the axis, e = 0.08 m: v = %.4e m, roll = %.4e rad, sum of fastener forces %.2f N, moments %.3f N m\n",
              p.lateral, p.roll, sum, moment);
  // Not exact: the truncated modal series carries a small part of the load to the pinned
  // window ends; 13 m window, 1500 Hz cut-off.
  EXPECT_NEAR(sum, 1e4, 50.0);
  EXPECT_NEAR(moment, 0.0, 5.0);
}

void expectInputError(const RailConfig& c, const std::string& key) {
  try {
    RailModal m(c);
    ADD_FAILURE() << "no InputError for " << key;
  } catch (const hstsim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
  }
}

// Both rails in one sweep (what the cars' coupling uses) give bitwise what railMotion gives per
// rail: the same sums in the same order, on a random state with different mode counts per
// direction; zero outside the window.
TEST(RailModal, BothRailsAtOnceEqualEachRailBitwise) {
  RailConfig c;
  c.window_length = 32.5;
  c.modes.max_frequency_vertical = 2000.0;
  c.modes.max_frequency_lateral = 1000.0;
  c.modes.max_frequency_torsion = 700.0;
  const RailModal m(c);
  const Vector q = Vector::Random(m.dofCount()), v = Vector::Random(m.dofCount());
  for (double x : {0.3, 7.77, 16.25, 31.9, -1.0, 40.0}) {
    RailPointMotion both[2];
    m.railMotionBoth(x, q, v, both);
    for (int r = 0; r < 2; ++r) {
      const RailPointMotion one = m.railMotion(r, x, q, v);
      for (auto f : {&RailPointMotion::vertical, &RailPointMotion::lateral, &RailPointMotion::roll, &RailPointMotion::vertical_velocity,
                     &RailPointMotion::lateral_velocity, &RailPointMotion::roll_velocity, &RailPointMotion::vertical_slope,
                     &RailPointMotion::lateral_slope, &RailPointMotion::roll_slope, &RailPointMotion::longitudinal,
                     &RailPointMotion::longitudinal_velocity, &RailPointMotion::longitudinal_slope})
        EXPECT_EQ(both[r].*f, one.*f) << "x " << x << " rail " << r;
    }
  }
}

TEST(RailModal, ManyPointsAtOnceEqualEachPointBitwise) {
  // railMotionAt runs every point's recurrence side by side (vectorised across the points): the
  // same operations per point as railMotion, so the same bits; points outside give zero.
  RailConfig c;
  c.window_length = 32.5;
  c.modes.max_frequency_vertical = 2000.0;
  c.modes.max_frequency_lateral = 1000.0;
  c.modes.max_frequency_torsion = 700.0;
  const RailModal m(c);
  const Vector q = Vector::Random(m.dofCount()), v = Vector::Random(m.dofCount());
  const std::vector<double> xs = {0.3, 7.77, -1.0, 16.25, 31.9, 40.0, 12.0};
  std::vector<RailPointMotion> all(2 * xs.size()), vertical(2 * xs.size());
  m.railMotionAt(xs, q, v, all);
  m.railMotionAt(xs, q, v, vertical, true);
  for (std::size_t i = 0; i < xs.size(); ++i)
    for (int r = 0; r < 2; ++r) {
      const RailPointMotion one = m.railMotion(r, xs[i], q, v);
      const RailPointMotion& a = all[2 * i + static_cast<std::size_t>(r)];
      const RailPointMotion& z = vertical[2 * i + static_cast<std::size_t>(r)];
      for (auto f : {&RailPointMotion::vertical, &RailPointMotion::lateral, &RailPointMotion::roll, &RailPointMotion::vertical_velocity,
                     &RailPointMotion::lateral_velocity, &RailPointMotion::roll_velocity, &RailPointMotion::vertical_slope,
                     &RailPointMotion::lateral_slope, &RailPointMotion::roll_slope, &RailPointMotion::longitudinal,
                     &RailPointMotion::longitudinal_velocity, &RailPointMotion::longitudinal_slope})
        EXPECT_EQ(a.*f, one.*f) << "x " << xs[i] << " rail " << r;
      for (auto f : {&RailPointMotion::vertical, &RailPointMotion::vertical_velocity, &RailPointMotion::vertical_slope})
        EXPECT_EQ(z.*f, one.*f) << "x " << xs[i] << " rail " << r;
      EXPECT_EQ(z.lateral, 0.0);
      EXPECT_EQ(z.roll, 0.0);
    }
}

TEST(RailModal, WheelLoadsBatchedEqualTheLoadByLoadModalSums) {
  // The modal forces of moving loads, f_k = Σ_loads F·sin(a_k ξ), made for all loads at once in
  // blocks of modes: each f_k gets the loads in their order, as the load-by-load sum over the
  // mode shapes (modeValues) does, so the same bits.
  RailConfig c;
  c.window_length = 32.5;
  c.modes.max_frequency_vertical = 2000.0;
  c.modes.max_frequency_lateral = 1000.0;
  c.modes.max_frequency_torsion = 700.0;
  RailModal m(c);
  const double t = 0.01;
  const std::vector<RailLoad> loads = {{0, 3.0, 0.0, 97.0, -65e3, 2e3, 150.0, 4e3, 380.0}, {1, 3.0, 0.0, 97.0, -64e3, -1e3, -80.0},
                                       {0, 5.5, 0.0, 97.0, -66e3, 0.0, 0.0, -2e3, -190.0},  {1, 50.0, 0.0, 97.0, -65e3, 1e3, 10.0},
                                       {0, 20.0, 0.0, 0.0, 0.0, 3e3, 0.0, 1e3, 0.0}};
  m.setLoads(loads);
  Vector f = Vector::Zero(m.dofCount());
  m.inputLoad(t, f);
  Vector ref = Vector::Zero(m.dofCount());
  for (const RailLoad& l : loads)
    for (int d = 0; d < kRailDirections; ++d) {
      const double amp = d == 0 ? l.vertical : d == 1 ? l.lateral : d == 2 ? l.moment : l.longitudinal;
      const RailDirection dir = static_cast<RailDirection>(d);
      std::vector<double> phi(static_cast<std::size_t>(m.modeCount(dir)));
      m.modeValues(dir, l.positionAt(t), phi);
      if (amp == 0.0) continue;
      for (std::size_t k = 0; k < phi.size(); ++k) ref(m.dofOffset(l.rail, dir) + static_cast<Index>(k)) += amp * phi[k];
    }
  // The pitch moments on the vertical ψ cosines, −M_y cos(a_k ξ) (the same recurrence in the
  // model; here std::cos: its k·ε rounding, 1e-12 of the amplitude).
  Vector pitch = Vector::Zero(m.dofCount());
  for (const RailLoad& l : loads) {
    const double xi = l.positionAt(t) - c.start;
    if (l.pitch_moment == 0.0 || !(xi > 0 && xi < c.window_length)) continue;
    for (int k = 0; k < m.modeCount(RailDirection::kVertical); ++k)
      pitch(m.dofOffset(l.rail, RailDirection::kVertical, true) + k) -= l.pitch_moment * std::cos((k + 1) * kPi * xi / c.window_length);
  }
  for (int r = 0; r < 2; ++r) {
    const Index op = m.dofOffset(r, RailDirection::kVertical, true);
    for (int k = 0; k < m.modeCount(RailDirection::kVertical); ++k) {
      EXPECT_NEAR(f(op + k), pitch(op + k), 1e-12 * 380.0) << "psi dof " << op + k;
      f(op + k) = ref(op + k) = 0.0;
    }
  }
  for (Index i = 0; i < f.size(); ++i) EXPECT_EQ(f(i), ref(i)) << "dof " << i;
  EXPECT_GT(f.cwiseAbs().maxCoeff(), 1e3);  // the loads are in the window
}

// The modal cut-off is a frequency, so the model's resolution must not depend on the window's
// length: a static wheel load over a support of a 59.8 m and of a 260 m window (92 and 400
// CRTS II cells, the track's layout), both cut at 2 kHz vertically (151 and 650 modes), give the
// same deflection under the load. Reference: what a truncated solution misses is its tail, the
// load's modes beyond the last kept wave number a_n = nπ/L on the bare rail, Σ_{k>n} P sin²(a_k ξ)/K_k
// with K_k = (L/2)·EI a⁴/(1 + EI a²/κGA) (Timoshenko's static stiffness; the fasteners barely
// stiffen those short waves). Both windows cut the same band (a > a_max of the 2 kHz cut-off);
// their grids place the band's edge within one wave-number step π/L of each other, and the
// (shear-dominated, ∝ 1/a_max) tail moves by that step's share (π/L)/a_max = 0.66 % of itself:
// bound 1.5 × that share of the larger tail, 1.9e-7 m here. The far ends (30 m and more from the
// load, e^{−βx} < 1e-17) do not enter. Until 2026-12-24 max_modes (400) cut the 260 m window at
// 1.04 kHz without a word: its deflection was then 2.0 % (1.6e-5 m) short, 80 times the bound.
TEST(RailModal, ResolutionAtACutOffDoesNotDependOnTheWindowLength) {
  const double P = 1.0e5;
  double w[2] = {0, 0}, tail[2] = {0, 0}, a_last[2] = {0, 0}, step[2] = {0, 0};
  const int cells[2] = {92, 400};
  for (int i = 0; i < 2; ++i) {
    RailConfig c;
    c.window_length = cells[i] * c.support_spacing;
    c.support_offset = 0.5 * c.support_spacing;
    c.fastener_coupling = FastenerCoupling::kSums;
    c.modes.max_frequency_vertical = 2000.0;
    c.modes.max_frequency_lateral = c.modes.max_frequency_torsion = c.modes.max_frequency_axial = 30.0;
    const RailModal shape(c);
    const int n = shape.modeCount(RailDirection::kVertical);
    ASSERT_EQ(n, railModesForCutOff(c.section, c.window_length, 0, 2000.0, 100000)) << "the cut-off's modes, all of them";
    const std::size_t j0 = shape.supportCount() / 2;
    const double x0 = shape.supportChainage(j0), xi = x0 - c.start, L = c.window_length;
    const RailLoad load{0, x0, 0.0, 0.0, -P, 0.0, 0.0};
    RailModal model(c);
    model.setLoads(std::span(&load, 1));
    Vector f = Vector::Zero(model.dofCount());
    model.inputLoad(0.0, f);
    Eigen::SimplicialLDLT<SparseMatrix> ldlt(model.staticStiffness(1e-12));
    ASSERT_EQ(ldlt.info(), Eigen::Success);
    const Vector q = ldlt.solve(f), zero = Vector::Zero(model.dofCount());
    w[i] = -model.railMotion(0, x0, q, zero).vertical;
    const RailSection& s = c.section;
    const double EI = s.youngs_modulus * s.vertical_inertia, kGA = s.shear_coefficient * s.shear_modulus * s.area;
    for (int k = n + 1; k <= 200 * n; ++k) {
      const double a = k * kPi / L, sn = std::sin(a * xi);
      tail[i] += P * sn * sn / (0.5 * L * EI * std::pow(a, 4) / (1 + EI * a * a / kGA));
    }
    a_last[i] = n * kPi / L;
    step[i] = kPi / L;
    std::printf("window %.1f m: %d vertical modes, deflection under %.0f kN %.6e m, tail %.3e m\n", L, n, P / 1e3, w[i], tail[i]);
  }
  const double bound = 1.5 * std::max(tail[0], tail[1]) * std::max(step[0], step[1]) / std::min(a_last[0], a_last[1]);
  std::printf("difference %.3e m, bound %.3e m\n", std::abs(w[0] - w[1]), bound);
  EXPECT_NEAR(w[0], w[1], bound);
}

TEST(RailModal, ACutOffNeedingMoreModesThanMaxModesIsAnInputError) {
  RailConfig c;  // 60 m window: 3 kHz vertically needs ≈ 207 modes; the other families cut low
  c.modes.max_frequency_lateral = c.modes.max_frequency_torsion = c.modes.max_frequency_axial = 300.0;
  c.modes.max_modes = 100;
  try {
    const RailModal m(c);
    FAIL() << "expected an input error";
  } catch (const hstsim::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("track.rail.modes.max_frequency_vertical"), std::string::npos) << what;
    EXPECT_NE(what.find("max_modes = 100"), std::string::npos) << what;
  }
  const int needed = railModesForCutOff(c.section, c.window_length, 0, c.modes.max_frequency_vertical, 4000);
  c.modes.max_modes = needed;  // exactly what it needs: accepted
  const RailModal m(c);
  EXPECT_EQ(m.modeCount(RailDirection::kVertical), needed);
}

TEST(RailModal, BadInputNamesTheKey) {
  RailConfig c;
  c.support_spacing = 0.0;
  expectInputError(c, "track.rail.support_spacing");
  c = RailConfig{};
  c.support_spacing = -0.65;
  expectInputError(c, "track.rail.support_spacing");
  c = RailConfig{};
  c.window_length = 1.2;  // < 2 × 0.65
  expectInputError(c, "track.rail.window_length");
  c = RailConfig{};
  c.modes.max_frequency_vertical = 0.01;  // first vertical mode of a 60 m window ≈ 0.21 Hz
  expectInputError(c, "track.rail.modes.max_frequency_vertical");
  c = RailConfig{};
  c.modes.max_frequency_torsion = 0.5;
  expectInputError(c, "track.rail.modes.max_frequency_torsion");
  c = RailConfig{};
  c.output_points = {100.0};
  expectInputError(c, "track.rail.output_points");
}

RailConfig smallRail() {
  RailConfig c;
  c.window_length = 13.0;
  c.modes.max_frequency_vertical = c.modes.max_frequency_lateral = c.modes.max_frequency_torsion = 1500.0;
  c.modes.max_modes = 60;
  c.integrator.max_step = 2e-4;
  return c;
}

// Both integrators of the rails: the SUNDIALS one and the mode groups (a window of whole
// support cells, 13 m = 20 × 0.65 m, as the track lays it out).
class RailCheckpoint : public ::testing::TestWithParam<RailStepping> {};
INSTANTIATE_TEST_SUITE_P(BothSteppings, RailCheckpoint, ::testing::Values(RailStepping::kImplicit, RailStepping::kModeGroups));

TEST_P(RailCheckpoint, RoundTripIsBitwise) {
  RailConfig c = smallRail();
  if (GetParam() == RailStepping::kModeGroups) {
    c.window_length = 13.0;
    c.fastener_coupling = FastenerCoupling::kSums;
    c.stepping = RailStepping::kModeGroups;
  }
  const std::vector<RailLoad> loads{{0, 2.0, 0.0, 80.0, -7e4, 5e3, 100.0}, {1, 2.0, 0.0, 80.0, -7e4, -5e3, -100.0}};
  std::vector<hstsim::track::SupportBaseMotion> base;
  auto run = [&](Rail& r, int from, int to) {
    for (int k = from; k < to; ++k) {
      const double t = k * 1e-3;
      if (k % 10 == 0) r.beginSegment(t);
      base.assign(r.model().supportCount(), {});
      for (std::size_t j = 0; j < base.size(); ++j) base[j].vertical = 1e-5 * std::sin(60.0 * t + 0.1 * j);
      r.setSupportBaseMotion(0, base);
      r.advance(t, 1e-3);
    }
  };
  Rail a("track", c);
  a.setLoads(loads);
  a.initialize(0.0);
  run(a, 0, 20);
  hstsim::StateArchive saved;
  a.saveState(saved);
  run(a, 20, 40);

  Rail b("track", c);
  b.setLoads(loads);
  b.loadState(saved);
  run(b, 20, 40);
  hstsim::StateArchive sa, sb;
  a.saveState(sa);
  b.saveState(sb);
  EXPECT_TRUE(sa == sb);
  const double w = a.railMotion(0, 2.0 + 80.0 * 0.04).vertical;
  std::printf("rail under the load at 40 ms: %.6e m, %ld steps\n", w, a.statistics().steps);
  EXPECT_LT(w, 0.0);
}

}  // namespace
