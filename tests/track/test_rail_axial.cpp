// The rails' axial (longitudinal) family and the wheels' longitudinal force (issue 14):
// closed-form checks of a bar on an elastic foundation and of the eccentric force's moment on
// the vertical Timoshenko family (subsystems/track README, "Axial").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include <Eigen/SparseCholesky>

#include "hstsim/core/error.hpp"
#include "subsystems/track/rail.hpp"
#include "subsystems/track/rail_modal.hpp"
#include "subsystems/track/rail_stepper.hpp"

namespace {

using hstsim::Index;
using hstsim::SparseMatrix;
using hstsim::Vector;
using namespace hstsim::track;

// Static modal solution under the model's loads: K plus the fasteners' blocks (on the track
// layout the fasteners couple only aliased wave numbers, the dropped Gram entries are round-off).
Vector staticState(const RailModal& m) {
  const Vector zero = Vector::Zero(m.dofCount());
  Vector f = Vector::Zero(m.dofCount());
  m.inputLoad(0.0, f);
  Eigen::SimplicialLDLT<SparseMatrix> ldlt(m.staticStiffness(1e-12));
  EXPECT_EQ(ldlt.info(), Eigen::Success);
  return ldlt.solve(f);
}

// The axial family on CRTS II supports (0.65 m, the default longitudinal fasteners) in a window
// of 400 supports (260 m), the other families cut low (they are not loaded here).
RailConfig axialRail(int axial_modes) {
  RailConfig c;
  c.window_length = 400 * 0.65;
  c.fastener_coupling = FastenerCoupling::kSums;
  c.modes.max_frequency_vertical = c.modes.max_frequency_lateral = c.modes.max_frequency_torsion = 30.0;
  // The cut-off half-way between modes n − 1 and n (k·c/(2L), k = 0 … n − 1 kept): n modes.
  const double c_bar = std::sqrt(c.section.youngs_modulus * c.section.area / c.section.mass_per_length);
  c.modes.max_frequency_axial = (axial_modes - 0.5) * c_bar / (2 * c.window_length);
  return c;
}

// (a) A static longitudinal force F at a support, in the middle of the window. References:
//  - the continuous bar on an elastic foundation, u(x) = F/(2√(EA k)) e^{−β|x|}, β = √(k/EA),
//    k = k_x/d;
//  - the exact solution of the bar on the discrete fasteners: between supports the unloaded bar
//    is linear, so the support displacements are a chain of springs EA/d with k_x at every
//    node, u_j = u_0 λ^{|j|}, λ + 1/λ = 2 + k_x d/EA, u_0 = F/(k_x + 2(EA/d)(1 − λ)).
// The modal solution converges to the discrete one as the modes grow; what a truncation at n
// modes misses at the load point is about the spring-free tail (2F/L) Σ_{k>n} sin²(a_k ξ)/(EA
// a_k²) (the fasteners only stiffen those short waves: EA a² ≥ 30 k there), the bound asserted.
// At 130 m from the window's free ends (e^{−βL/2} = 3e-6) the infinite chain is the reference.
TEST(RailAxial, StaticPointForceMatchesTheBarOnAnElasticFoundation) {
  const double F = 1.0e4;
  for (int n : {400, 1600}) {
    const RailConfig c = axialRail(n);
    const RailModal m(c);
    ASSERT_EQ(m.modeCount(RailDirection::kAxial), n);
    const std::size_t j0 = 200;
    const double x0 = m.supportChainage(j0);
    const RailLoad load{0, x0, 0.0, 0.0, 0.0, 0.0, 0.0, F, 0.0};
    RailModal model(c);
    model.setLoads(std::span(&load, 1));
    const Vector q = staticState(model);
    const Vector zero = Vector::Zero(model.dofCount());

    const RailSection& s = c.section;
    const double EA = s.youngs_modulus * s.area, kx = c.fasteners.longitudinal_stiffness, d = c.support_spacing;
    const double k = kx / d, beta = std::sqrt(k / EA);
    const double u_cont = F / (2 * std::sqrt(EA * k));
    const double kappa = kx * d / EA;
    const double lambda = 1 + 0.5 * kappa - std::sqrt(kappa + 0.25 * kappa * kappa);
    const double u_chain = F / (kx + 2 * (EA / d) * (1 - lambda));
    double tail = 0;
    const double L = c.window_length, xi = x0 - c.start;
    for (int kk = n + 1; kk <= 400000; ++kk) {
      const double a = kk * std::numbers::pi / L, sn = std::sin(a * xi);
      tail += 2 * F / L * sn * sn / (EA * a * a);
    }
    const double u = model.railMotion(0, x0, q, zero).longitudinal;
    // Ten supports away (6.5 m, β x = 0.63): the chain's u_0 λ^10 against the modal support value.
    const double u10 = model.supportDisplacement(0, RailDirection::kAxial, j0 + 10, q);
    const double u10_chain = u_chain * std::pow(lambda, 10), u10_cont = u_cont * std::exp(-beta * 10 * d);
    double sum = 0;
    std::vector<FastenerForce> ff(model.supportCount());
    model.fastenerForces(0, q, zero, ff);
    for (const FastenerForce& f : ff) sum += f.longitudinal;
    std::printf("axial, %d modes: beta = %.4f 1/m; u(0) modal %.6e, chain %.6e, continuous %.6e m; modal - chain %.3e m, tail %.3e m; "
                "10 supports away modal %.6e, chain %.6e, continuous %.6e m; sum of fastener forces %.9f N of %.0f N\n",
                n, beta, u, u_chain, u_cont, u - u_chain, tail, u10, u10_chain, u10_cont, sum, F);
    // Discrete against continuous supports: expanding λ in κ = k_x d/EA (4.0e-3 here),
    // 1 − λ = √κ − κ/2 + κ^{3/2}/8 + O(κ²), so u_chain = u_cont/(1 + κ/8 + O(κ^{3/2}))
    // (derived): the discrete supports make the bar 5.0e-4 stiffer at the load; asserted to κ^{3/2}.
    EXPECT_NEAR(u_chain / u_cont, 1.0 / (1.0 + kappa / 8), std::pow(kappa, 1.5));
    // The modal solution is stiffer (Rayleigh–Ritz) by at most the tail: 10 % margin on it for
    // the fasteners' part of the tail modes' stiffness.
    EXPECT_LE(u, u_chain * (1 + 1e-12));
    EXPECT_LE(u_chain - u, 1.1 * tail);
    // Away from the load the series converges faster (no cusp there): within 10 % of the tail.
    EXPECT_NEAR(u10, u10_chain, 0.1 * tail);
    // Free ends: the fasteners carry all of it, exactly for any truncation (the k = 0 equation
    // of the Galerkin system is Σ_s k_x u_s = F, the translation having no stiffness of its
    // own): round-off of 400 terms, 1e-10 of F.
    EXPECT_NEAR(sum, F, 1e-10 * F);
  }
}

// (b) The force at the running surface, h_c above the axis, bends the rail vertically with
// M_y = h_c·F_x: the pitch moment on the cosines of ψ. Reference: the Euler–Bernoulli beam on a
// Winkler foundation under a concentrated moment, w(x) = M_ψ (β²/k) e^{−β|x|} sin(βx), M_ψ =
// −M_y the moment conjugate to ψ ≈ ∂w/∂x, extreme at βx = ±π/4. Dense supports (0.1 m, the
// foundation of the vertical Winkler test, k = 60 MN/m / 0.65 m) and 1000·G (the closed form
// has no shear deflection).
TEST(RailAxial, EccentricForceBendsTheRailAsAMomentOnAWinklerBeam) {
  RailConfig c;
  c.window_length = 30.0;
  c.support_spacing = 0.1;
  c.section.shear_modulus *= 1000.0;
  const double k = 6.0e7 / 0.65;
  c.fasteners.vertical_stiffness = k * c.support_spacing;
  c.fastener_coupling = FastenerCoupling::kSums;
  c.modes.max_frequency_vertical = 12000.0;
  c.modes.max_frequency_lateral = c.modes.max_frequency_torsion = 50.0;
  const double EI = c.section.youngs_modulus * c.section.vertical_inertia, beta = std::pow(k / (4 * EI), 0.25);
  const double Fx = 2.0e4, h = c.section.head_height, x0 = 15.0;  // between two supports
  const RailLoad load{0, x0, 0.0, 0.0, 0.0, 0.0, 0.0, Fx, h * Fx};
  RailModal model(c);
  model.setLoads(std::span(&load, 1));
  const Vector q = staticState(model);
  const Vector zero = Vector::Zero(model.dofCount());
  const double Mpsi = -h * Fx;
  auto closed = [&](double x) { return Mpsi * beta * beta / k * std::exp(-beta * std::abs(x)) * std::sin(beta * x); };
  const double xp = std::numbers::pi / (4 * beta);
  const double ahead = model.railMotion(0, x0 + xp, q, zero).vertical, behind = model.railMotion(0, x0 - xp, q, zero).vertical;
  const double at = model.railMotion(0, x0, q, zero).vertical;
  std::printf("pitch moment %.0f N m: beta = %.4f 1/m, w(+pi/4beta) modal %.6e vs %.6e m (%+.3f %%), w(-pi/4beta) %.6e vs %.6e m, "
              "w(0) %.3e m\n",
              h * Fx, beta, ahead, closed(xp), 100 * (ahead / closed(xp) - 1), behind, closed(-xp), at);
  // A forward force at the head pushes the rail down ahead of it and lifts it behind.
  EXPECT_LT(ahead, 0.0);
  EXPECT_GT(behind, 0.0);
  // 0.5 %, the bound of the Winkler point-load test on the same supports (β·d = 0.14, the load
  // midway between two; modal truncation at 13.9β): measured +0.058 %.
  EXPECT_NEAR(ahead / closed(xp), 1.0, 5e-3);
  EXPECT_NEAR(behind / closed(-xp), 1.0, 5e-3);
  // Antisymmetric: nothing at the load point beyond the discrete-support asymmetry.
  EXPECT_LT(std::abs(at), 1e-2 * std::abs(closed(xp)));
}

// The running surface's longitudinal velocity the cars get (RailPointMotion::
// headLongitudinalVelocity, u̇ − h·ψ̇ at the fixed chainage) is the work conjugate of the
// longitudinal wheel load on the rails (F_x on the axial cosines, −h·F_x on the ψ cosines): for
// any rail state, the power of the modal load, fᵀv, equals F_x·u̇_head at the load point. Same
// sums, so to round-off: 1e-12 of the sum of the magnitudes of the terms. And the batched and
// two-rail evaluations give railMotion's ψ and ψ̇ bitwise (the wheel couplings use them).
TEST(RailAxial, HeadLongitudinalVelocityIsTheWorkConjugateOfTheLongitudinalLoad) {
  RailConfig c;
  c.window_length = 40 * 0.65;
  c.fastener_coupling = FastenerCoupling::kSums;
  c.modes.max_frequency_vertical = 2000.0;
  c.modes.max_frequency_lateral = c.modes.max_frequency_torsion = 500.0;
  RailModal model(c);
  const double h = c.section.head_height, Fx = 7.0e3;
  // A smooth random-looking state: every modal coordinate and rate non-zero.
  Vector q(model.dofCount()), v(model.dofCount());
  for (Index i = 0; i < model.dofCount(); ++i) {
    q(i) = 1e-5 * std::sin(0.7 * static_cast<double>(i) + 0.3);
    v(i) = 1e-3 * std::cos(1.3 * static_cast<double>(i) + 0.1);
  }
  for (const double x : {3.17, 12.995, 20.4}) {
    for (int r = 0; r < 2; ++r) {
      const RailLoad load{r, x, 0.0, 0.0, 0.0, 0.0, 0.0, Fx, h * Fx};
      model.setLoads(std::span(&load, 1));
      Vector f = Vector::Zero(model.dofCount());
      model.inputLoad(0.0, f);
      const double modal = f.dot(v), scale = f.cwiseAbs().dot(v.cwiseAbs());
      const RailPointMotion m = model.railMotion(r, x, q, v);
      const double point = Fx * m.headLongitudinalVelocity(h);
      EXPECT_NEAR(modal, point, 1e-12 * scale) << "x " << x << " rail " << r;
      if (x == 12.995) std::printf("rail %d at %.3f m: modal load power %.12e W, F_x u_head_dot %.12e W (u_dot %.4e, h psi_dot %.4e m/s)\n", r, x,
                                   modal, point, m.longitudinal_velocity, h * m.vertical_rotation_velocity);
      RailPointMotion both[2];
      model.railMotionBoth(x, q, v, both);
      std::vector<RailPointMotion> at(2);
      const double xs[1] = {x};
      model.railMotionAt(xs, q, v, at);
      EXPECT_EQ(both[r].vertical_rotation, m.vertical_rotation);
      EXPECT_EQ(both[r].vertical_rotation_velocity, m.vertical_rotation_velocity);
      EXPECT_EQ(at[static_cast<std::size_t>(r)].vertical_rotation, m.vertical_rotation);
      EXPECT_EQ(at[static_cast<std::size_t>(r)].vertical_rotation_velocity, m.vertical_rotation_velocity);
    }
  }
}

// The mode groups stay exact with the axial family: its fasteners couple an axial wave number
// only to its axial aliases (no explicit remainder), and a step of the groups equals the
// implicit rails with the fasteners in the matrix under a moving longitudinal load with its
// pitch moment (the free decay of every DOF: test_rail_stepper.cpp).
TEST(RailAxial, ModeGroupsStayExactWithTheAxialFamily) {
  RailConfig c;
  c.window_length = 30 * 0.65;
  c.modes.max_frequency_vertical = c.modes.max_frequency_lateral = c.modes.max_frequency_torsion = 1500.0;
  c.fastener_coupling = FastenerCoupling::kSums;
  c.stepping = RailStepping::kModeGroups;
  c.integrator.table = hstsim::DirkTable::kSdirk2;
  c.integrator.method = hstsim::IntegrationMethod::kSdirk;
  RailConfig cm = c;
  cm.fastener_coupling = FastenerCoupling::kMatrix;
  cm.stepping = RailStepping::kImplicit;
  Rail a("rail", c), b("rail", cm);
  ASSERT_NE(a.stepper(), nullptr);
  EXPECT_FALSE(a.stepper()->hasRemainder());
  const double V = 50.0, Fx = 1.5e4;
  const RailLoad load{1, 3.0, 0.0, V, -6e4, 0.0, 0.0, Fx, c.section.head_height * Fx};
  for (Rail* r : {&a, &b}) {
    r->setLoads(std::span(&load, 1));
    r->initialize(0.0);
  }
  const double h = c.integrator.max_step;
  for (int k = 0; k < 200; ++k) {  // 20 ms, the load moves 1 m
    a.advance(k * h, h);
    b.advance(k * h, h);
  }
  const double dq = (a.displacement() - b.displacement()).norm() / b.displacement().norm();
  const Index oa = a.model().dofOffset(1, RailDirection::kAxial);
  const int na = a.model().modeCount(RailDirection::kAxial);
  const double qa = b.displacement().segment(oa, na).norm();
  const double dqa = (a.displacement() - b.displacement()).segment(oa, na).norm() / qa;
  std::printf("moving longitudinal load, groups vs implicit matrix rails: relative difference %.2e (axial %.2e of |s| %.3e)\n", dq, dqa, qa);
  EXPECT_GT(qa, 0.0);
  // The same DIRK scheme with the same fasteners on a linear system (the Newton iteration of
  // the implicit rails converges in one step with the exact Jacobian): round-off of two
  // linear-algebra paths, as in the free-decay test (1e-9; measured 1.3e-15).
  EXPECT_LT(dq, 1e-9);
  EXPECT_LT(dqa, 1e-9);
}

// Free axial ends need the fasteners to hold the rail's translation: zero longitudinal fastener
// stiffness is an input error naming the key.
TEST(RailAxial, ZeroLongitudinalFastenerStiffnessIsAnInputError) {
  RailConfig c;
  c.window_length = 13.0;
  c.fasteners.longitudinal_stiffness = 0.0;
  try {
    RailModal m(c);
    FAIL() << "no error";
  } catch (const hstsim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("track.rail.fasteners.longitudinal_stiffness"), std::string::npos) << e.what();
  }
}

}  // namespace
