// Wind on the viaduct's deck (coupling/aero_deck, shared/reference/aerodynamics.md §6, §11.10).
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <set>
#include <vector>

#include "coupling/aero_deck/deck_wind_loads.hpp"
#include "hstsim/core/modal.hpp"
#include "hstsim/core/structural_integrator.hpp"
#include <Eigen/SparseLU>
#include "support/viaduct_run.hpp"

namespace {
using namespace hstsim;
using coupling::DeckWindLoads;

constexpr double kPi = 3.14159265358979323846;

// A deck section for the checks [chosen, not measured]: B, D of the 32 m box girder, the
// coefficients of the sheet's Lysefjord example (fit for a regression test only).
bridge::DeckWindConfig deckSection() {
  bridge::DeckWindConfig c;
  c.deck_height = 20.0;
  c.width = 12.0;
  c.depth = 3.05;
  c.air_density = 1.25;
  c.without_train.drag = {1.0};
  c.without_train.lift = {0.1, 3.0};
  c.without_train.moment = {0.02, 1.12};
  return c;
}

wind::MeanWindConfig crosswind(double speed, double direction = 90.0) {
  wind::MeanWindConfig m;
  m.speed = speed;
  m.reference_height = 20.0;
  m.direction = direction;
  return m;
}

// The unique global DOFs of node-local kind d (1 uy, 2 uz, 3 rx) of the girder elements.
std::vector<Index> girderDofs(const bridge::ViaductModel& m, int d) {
  std::set<Index> s;
  for (std::size_t e = 0; e < m.deckElementCount(); ++e)
    for (int node : {0, 6})
      if (const Index i = m.deckElementDofs(e)[static_cast<std::size_t>(node + d)]; i >= 0) s.insert(i);
  return {s.begin(), s.end()};
}
}  // namespace

TEST(DeckWindStrip, LoadsAtZeroAngleAreTheHandFormula) {
  // α = 0 (u = U, W = 0, θ = 0): F_y = ½ρU²D C_D0, F_z = ½ρU²B C_L0, M = ½ρU²B² C_M0. The sheet's
  // number: ½·1.25·625·2.76·1.0 = 1078.125 N/m at 25 m/s for D = 2.76 m.
  bridge::DeckWindConfig c = deckSection();
  c.depth = 2.76;
  const auto l = coupling::deckStripLoad(c, c.without_train, 25.0, 0.0, 0.0);
  const double q = 0.5 * 1.25 * 625.0;
  EXPECT_NEAR(l.drag, 1078.125, 1e-9);  // one rounding of a few products
  EXPECT_NEAR(l.lift, q * 12.0 * 0.1, 1e-9);
  EXPECT_NEAR(l.moment, q * 144.0 * 0.02, 1e-9);
}

TEST(DeckWindStrip, LoadsAtAnAngleFollowTheSheet) {
  // β = atan2(W, u), α = θ + β, the cubic polynomials with their 1/k! factors, and the
  // resolution of drag and lift into the strip frame — written out independently here.
  bridge::DeckWindConfig c = deckSection();
  c.without_train.drag = {1.1, 0.3, 2.0, -6.0};
  c.without_train.lift = {0.1, 3.0, -1.0, 4.0};
  c.without_train.moment = {0.02, 1.12, 0.5, -3.0};
  const double u = 20.0, W = 1.5, th = 0.04;
  const double beta = std::atan(W / u), a = th + beta, V2 = u * u + W * W, q = 0.5 * 1.25 * 12.0 * V2;
  auto poly = [](double c0, double c1, double c2, double c3, double x) { return c0 + c1 * x + c2 * x * x / 2 + c3 * x * x * x / 6; };
  const double CD = poly(1.1, 0.3, 2.0, -6.0, a), CL = poly(0.1, 3.0, -1.0, 4.0, a), CM = poly(0.02, 1.12, 0.5, -3.0, a);
  const auto l = coupling::deckStripLoad(c, c.without_train, u, W, th);
  const double tol = 1e-12 * q;  // round-off of the same operations in another order
  EXPECT_NEAR(l.drag, q * ((3.05 / 12.0) * CD * std::cos(beta) - CL * std::sin(beta)), tol);
  EXPECT_NEAR(l.lift, q * ((3.05 / 12.0) * CD * std::sin(beta) + CL * std::cos(beta)), tol);
  EXPECT_NEAR(l.moment, q * 12.0 * CM, tol * 12.0);
  // Clipping: at θ = 0.6 rad the lift and moment see α = 0.25, the drag α = 0.45 (β = 0).
  const auto k = coupling::deckStripLoad(c, c.without_train, u, 0.0, 0.6);
  const double q0 = 0.5 * 1.25 * 12.0 * u * u;
  EXPECT_NEAR(k.lift, q0 * poly(0.1, 3.0, -1.0, 4.0, 0.25), 1e-12 * q0);
  EXPECT_NEAR(k.drag, q0 * (3.05 / 12.0) * poly(1.1, 0.3, 2.0, -6.0, 0.45), 1e-12 * q0);
  EXPECT_NEAR(k.moment, q0 * 12.0 * poly(0.02, 1.12, 0.5, -3.0, 0.25), 1e-11 * q0);
}

TEST(DeckWindStrip, NodalLoadsSumToTheStripLoadAndMirrorWithTheWind) {
  // Elastic bearings: every girder DOF is free, so the consistent nodal loads of the uniform
  // mean wind sum to the strip load × deck length (force balance, to round-off). Wind from the
  // left (β_w = 90°) pushes the deck to −y; from the right (270°) to +y, same lift, the moment
  // (nose-up of the windward edge) mirrored in the track axes.
  bridge::ViaductConfig vc;
  vc.spans = {32.0, 32.0};
  const bridge::ViaductModel model(vc);
  const bridge::DeckWindConfig c = deckSection();
  const double U = 30.0, q = 0.5 * 1.25 * U * U, L = 64.0;
  for (double dir : {90.0, 270.0}) {
    const wind::SteadyWind air(crosswind(U, dir));
    const DeckWindLoads loads(model, c, air, {});
    const double s = dir == 90.0 ? 1.0 : -1.0;
    EXPECT_EQ(loads.windSide(), s);
    Vector f = Vector::Zero(model.dofCount());
    const Vector z = Vector::Zero(model.dofCount());
    loads.addLoad(0.0, z, z, f);
    auto sum = [&](int d) {
      double r = 0;
      for (Index i : girderDofs(model, d)) r += f(i);
      return r;
    };
    const double tol = 1e-12 * q * 144.0 * L;
    EXPECT_NEAR(sum(1), -s * q * 3.05 * 1.0 * L, tol);
    EXPECT_NEAR(sum(2), q * 12.0 * 0.1 * L, tol);
    EXPECT_NEAR(sum(3), s * q * 144.0 * 0.02 * L, tol);
  }
}

TEST(DeckWindStrip, TrainCoverageSwitchesTheCoefficientSet) {
  // The train covers [front − length − overhang, front + overhang]; elements whose midpoint
  // lies there take with_train (here C_D = 2, against 1).
  bridge::ViaductConfig vc;
  vc.spans = {32.0, 32.0};
  const bridge::ViaductModel model(vc);
  bridge::DeckWindConfig c = deckSection();
  c.with_train = c.without_train;
  c.with_train->drag = {2.0};
  moving_loads::MovingLoadConfig mc;
  mc.speed = 10.0;
  mc.start = 0.0;
  mc.formation.cars = 1;  // 25 m car, bogies 17.5 m, wheelbase 2.5 m: axles over 20 m, overhang 2.5 m
  const coupling::TrainOnDeck train = coupling::trainOnDeck(mc, 0.0);
  EXPECT_DOUBLE_EQ(train.length, 20.0);
  EXPECT_DOUBLE_EQ(train.overhang, 2.5);
  const wind::SteadyWind air(crosswind(30.0));
  const DeckWindLoads loads(model, c, air, train);
  const Vector z = Vector::Zero(model.dofCount());
  const double t = 3.0;  // front at 30 m: covers [7.5, 32.5]
  const double q = 0.5 * 1.25 * 900.0 * 3.05;
  for (std::size_t e = 0; e < loads.elementCount(); ++e) {
    const double x = loads.elementMidpoint(e);
    const bool covered = x >= 7.5 && x <= 32.5;
    EXPECT_EQ(loads.trainCovers(e, t), covered) << x;
    EXPECT_NEAR(loads.elementLoad(e, t, z, z)[0], -q * (covered ? 2.0 : 1.0), 1e-9) << x;
  }
}

TEST(DeckWindStatic, DeflectionMatchesTheSimplySupportedClosedForms) {
  // Constant coefficients (no slope in α): the load is independent of the deflection, uniform
  // over the span. On a pinned span (ends: uy, uz, rx fixed) the consistent nodal loads give
  // the Euler–Bernoulli beam's nodal displacements exactly, and linear torsion elements with
  // consistent torques the twist exactly: midspan uy = −5 q_D L⁴/(384 E I_lat),
  // uz = 5 q_L L⁴/(384 E I_v), r_x = m L²/(8 G J). Tolerance 1e-9 relative: the sparse LU's
  // round-off on K (condition ≈ 1e8), no discretisation error.
  const double L = 32.0, U = 35.0;
  const bridge::ViaductConfig vc = test::pinnedSpan(L, 16);
  bridge::ViaductModel model(vc);
  bridge::DeckWindConfig c = deckSection();
  c.without_train.drag = {1.3};
  c.without_train.lift = {0.2};
  c.without_train.moment = {0.05};
  const wind::SteadyWind air(crosswind(U));
  const DeckWindLoads loads(model, c, air, {});
  model.setStateLoad(&loads);
  Vector q = Vector::Zero(model.dofCount());
  model.staticEquilibrium(0.0, q);
  const double p = 0.5 * 1.25 * U * U, qD = p * 3.05 * 1.3, qL = p * 12.0 * 0.2, m = p * 144.0 * 0.05;
  const auto& g = vc.girder;
  const double uy = -5 * qD * std::pow(L, 4) / (384 * g.youngs_modulus * g.lateral_inertia);
  const double uz = 5 * qL * std::pow(L, 4) / (384 * g.youngs_modulus * g.vertical_inertia);
  const double rx = m * L * L / (8 * g.shear_modulus * g.torsion_constant);
  EXPECT_NEAR(q(model.midspanDof(0, 1)), uy, 1e-9 * std::abs(uy));
  EXPECT_NEAR(q(model.midspanDof(0, 2)), uz, 1e-9 * std::abs(uz));
  EXPECT_NEAR(q(model.midspanDof(0, 3)), rx, 1e-9 * std::abs(rx));
  std::printf("midspan uy %.9e (closed form %.9e, %.1e rel), uz %.9e (%.9e, %.1e), rx %.9e (%.9e, %.1e)\n", q(model.midspanDof(0, 1)), uy,
              q(model.midspanDof(0, 1)) / uy - 1, q(model.midspanDof(0, 2)), uz, q(model.midspanDof(0, 2)) / uz - 1, q(model.midspanDof(0, 3)), rx,
              q(model.midspanDof(0, 3)) / rx - 1);
}

TEST(DeckWindStatic, DynamicRunSettlesOnTheStaticSolution) {
  // With the sheet's slopes (C_L′ = 3, C_M′ = 1.12) the load depends on the twist: the static
  // solution is the fixed point K q = f_s(q) of the same FE model (model.staticEquilibrium).
  // A torsionally soft test girder [chosen: J = 0.1 m⁴, so that the twist (≈ 1.4e-4 rad) changes
  // the moment measurably: C_M′θ/C_M0 ≈ 0.8 %; the box girder's J = 25 m⁴ gives 3e-5]. The deck
  // released from rest in the mean wind, heavily damped (Rayleigh ζ = 0.6 at 0.9 and 60 Hz: the
  // 0.96 Hz torsion mode ζ ≈ 0.6, no mode below ζω = 3.6 1/s), with the relative velocity in
  // the loads, must settle on it: after 6 s the transient is below e^{−3.6·6} ≈ 4e-10 of the
  // start, so the difference is the integrator's tolerance (rtol 1e-8): bound 1e-6.
  const double U = 30.0;
  bridge::ViaductConfig vc = test::pinnedSpan(32.0, 16);
  vc.girder.torsion_constant = 0.1;
  vc.damping.model = bridge::DampingModel::kRayleigh;
  vc.damping.ratio = 0.6;
  vc.damping.frequencies = {0.9, 60.0};
  bridge::ViaductModel model(vc);
  const bridge::DeckWindConfig c = deckSection();
  const wind::SteadyWind air(crosswind(U));
  const DeckWindLoads loads(model, c, air, {});
  model.setStateLoad(&loads);
  EXPECT_FALSE(model.loadIndependentOfState());
  Vector qs = Vector::Zero(model.dofCount());
  model.staticEquilibrium(0.0, qs);
  // The twist changes the load: the fixed point differs from the first (α = 0) solve.
  Vector q0 = Vector::Zero(model.dofCount()), f = Vector::Zero(model.dofCount());
  loads.addStaticLoad(0.0, q0, f);
  const Eigen::SparseLU<SparseMatrix> lu(model.stiffness());
  const Vector first = lu.solve(f);
  const Index rx = model.midspanDof(0, 3);
  EXPECT_GT(std::abs(qs(rx) - first(rx)), 1e-3 * std::abs(first(rx))) << qs(rx) << " " << first(rx) << " uy " << qs(model.midspanDof(0, 1));
  StructuralIntegrator integ("bridge", model, vc.integrator);
  const Vector z = Vector::Zero(model.dofCount());
  integ.reinit(0.0, z, z, integ.consistentAcceleration(0.0, z, z));
  integ.advanceTo(6.0);
  const Vector q = integ.displacement();
  for (int d : {1, 2, 3}) {
    const Index i = model.midspanDof(0, d);
    EXPECT_NEAR(q(i), qs(i), 1e-6 * std::abs(qs(i))) << "dof kind " << d;
    std::printf("dof kind %d: static %.9e, dynamic after 6 s %.9e (%.1e rel); first solve at alpha = 0 %.9e\n", d, qs(i), q(i), q(i) / qs(i) - 1, first(i));
  }
}

namespace {
// Decay rate of a mode from a free vibration: the least-squares slope of ln A(t),
// A = √(η² + (η̇/ω)²), η = φᵀM(q − q_s), over the record; ζ = −slope/ω.
double measuredDamping(const bridge::ViaductConfig& vc, const bridge::DeckWindConfig& c, const wind::WindField& air, double amplitude, double duration,
                       double* omega_out) {
  bridge::ViaductModel model(vc);
  const DeckWindLoads loads(model, c, air, {});
  model.setStateLoad(&loads);
  const Modes modes = model.modes(6);
  int k = -1;
  for (int i = 0; i < modes.omega.size() && k < 0; ++i)
    if (model.dominantMotion(modes.shapes.col(i)) == "lateral") k = i;
  EXPECT_GE(k, 0);
  const Vector phi = modes.shapes.col(k);
  const double w = modes.omega(k);
  *omega_out = w;
  Vector qs = Vector::Zero(model.dofCount());
  model.staticEquilibrium(0.0, qs);
  const Vector q0 = qs + amplitude / std::abs(phi(model.midspanDof(0, 1))) * phi, v0 = Vector::Zero(model.dofCount());
  StructuralIntegrator integ("bridge", model, vc.integrator);
  integ.reinit(0.0, q0, v0, integ.consistentAcceleration(0.0, q0, v0));
  const Vector Mphi = model.mass() * phi;
  double st = 0, sy = 0, stt = 0, sty = 0;
  int n = 0;
  for (double t = 0.0; t <= duration + 1e-12; t += 1e-3) {
    if (t > 0) integ.advanceTo(t);
    const double eta = Mphi.dot(Vector(integ.displacement()) - qs), etad = Mphi.dot(Vector(integ.velocity()));
    const double y = 0.5 * std::log(eta * eta + etad * etad / (w * w));
    st += t, sy += y, stt += t * t, sty += t * y, ++n;
  }
  const double slope = (n * sty - st * sy) / (n * stt - st * st);
  return -slope / w;
}
}  // namespace

TEST(DeckWindDamping, LateralModeGetsTheQuasiSteadyAerodynamicDamping) {
  // Linearised quasi-steady drag: F_y = ½ρD C_D (U − ẏ)² ≈ ½ρU²DC_D − ρUDC_D ẏ, a damping
  // c = ρUDC_D per length, uniform like the mass m per length, so every lateral mode gets
  // ζ_a = c/(2mω) (aerodynamics.md §1, §7's wire formula with d → D). A light, laterally soft
  // test girder [chosen for a measurable ζ: m = 2000 kg/m, I_lat = 1 m⁴, f ≈ 6.4 Hz, U = 50 m/s,
  // C_D = 2 → ζ_a ≈ 2.3e-3], undamped otherwise, integrated with the trapezoidal rule (no
  // numerical damping: the run without the relative velocity must show ζ ≈ 0). Tolerance 3 %:
  // the load is evaluated at each element's midpoint (a midpoint rule for ∫cφ², O(h²) ≈ 0.3 %
  // on 16 elements), the quadratic term (ẏ/U ≤ 1e-3) and the fit's ripple at 2ω.
  bridge::ViaductConfig vc = test::pinnedSpan(32.0, 16);
  vc.girder.mass_per_length = 2000.0;
  vc.girder.lateral_inertia = 1.0;
  vc.integrator.method = IntegrationMethod::kSdirk;
  vc.integrator.table = DirkTable::kTrapezoidal;
  vc.integrator.max_step = 1e-3;
  bridge::DeckWindConfig c = deckSection();
  c.without_train.drag = {2.0};
  c.without_train.lift = {};
  c.without_train.moment = {};
  const double U = 50.0;
  const wind::SteadyWind air(crosswind(U));
  double w = 0;
  c.aerodynamic_damping = false;
  const double zeta_off = measuredDamping(vc, c, air, 1e-3, 4.0, &w);
  c.aerodynamic_damping = true;
  const double zeta_on = measuredDamping(vc, c, air, 1e-3, 4.0, &w);
  const double expected = 1.25 * U * 3.05 * 2.0 / (2 * 2000.0 * w);
  EXPECT_NEAR(zeta_off, 0.0, 1e-3 * expected);  // the trapezoidal rule conserves the energy
  EXPECT_NEAR(zeta_on, expected, 0.03 * expected) << "omega " << w;
  RecordProperty("zeta_measured", std::to_string(zeta_on));
  RecordProperty("zeta_closed_form", std::to_string(expected));
  std::printf("lateral mode %.3f Hz: zeta measured %.6e, closed form %.6e (%.3f %%), without relative velocity %.2e\n", w / (2 * kPi), zeta_on,
              expected, 100 * (zeta_on / expected - 1), zeta_off);
}

extern std::atomic<long> hstsim_test_allocations;

TEST(DeckWindStrip, EvaluationDoesNotAllocate) {
  // The loads are evaluated at every residual call of the deck's integrator: no heap use there
  // (the turbulent field's lookup included). Counted over the program's allocator.
  wind::WindConfig wc;
  wc.mean = crosswind(25.0);
  wc.turbulence.emplace();
  wc.turbulence->heights = {20.0};
  wc.turbulence->start = -10.0;
  wc.turbulence->length = 84.0;
  wc.turbulence->duration = 20.0;
  wc.turbulence->seed = 7;
  const auto air = wind::makeWindField(wc);
  bridge::ViaductConfig vc;
  vc.spans = {32.0, 32.0};
  bridge::ViaductModel model(vc);
  bridge::DeckWindConfig c = deckSection();
  c.with_train = c.without_train;
  moving_loads::MovingLoadConfig mc;
  const DeckWindLoads loads(model, c, *air, coupling::trainOnDeck(mc, 0.0));
  model.setStateLoad(&loads);
  const Vector q = Vector::Constant(model.dofCount(), 1e-4), v = Vector::Constant(model.dofCount(), 1e-3);
  Vector f = Vector::Zero(model.dofCount());
  const long before = hstsim_test_allocations.load();
  for (int i = 0; i < 100; ++i) {
    f.setZero();
    model.appliedLoad(0.01 * i, q, v, f);
  }
  EXPECT_EQ(hstsim_test_allocations.load() - before, 0);
  EXPECT_NE(f.norm(), 0.0);
}
