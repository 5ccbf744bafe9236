// Cheap checks of the catenary model: configuration errors, tension-only droppers and their
// tangent, the contact interface, loads, rest state and the checkpoint contract.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>

#include "catenary/catenary_cases.hpp"
#include "hstsim/core/error.hpp"
#include "hstsim/io/config_tree.hpp"
#include "hstsim/io/config_visitors.hpp"
#include "support/memory_recorder.hpp"
#include "subsystems/catenary/catenary.hpp"
#include "subsystems/wind/gust.hpp"

using namespace hstsim;
using namespace hstsim::catenary;
using hstsim::catenary::test::tautWire;

extern std::atomic<long> hstsim_test_allocations;  // allocation_counter.cpp

namespace {


// Two 60 m spans of the 2002 model with 10 m anchor extensions (so every support carries a
// steady arm and a messenger support), coarse elements: a small model for unit checks.
CatenaryConfig small() {
  CatenaryConfig c;
  c.span_count = 2;
  c.anchoring.extension = 10.0;
  c.element_length = 1.0;
  return c;
}

std::string errorOf(const CatenaryConfig& c) {
  try {
    CatenaryFe m(c);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

struct Case {
  CatenaryConfig catenary;
  template <class V>
  void visit(V& v) {
    v.section("catenary", catenary, {"", "Catenary"});
  }
};

std::string yamlErrorOf(const std::string& text) {
  Case c;
  try {
    io::readConfig(io::ConfigTree::parse(text, "case.yaml"), c);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(CatenaryConfigCheck, BadValuesNameTheirKey) {
  CatenaryConfig c = small();
  c.typical_span.droppers = {5.0, 65.0};
  EXPECT_NE(errorOf(c).find("catenary.typical_span.droppers: every dropper must lie strictly inside its span"), std::string::npos)
      << errorOf(c);

  c = small();
  c.contact_wire.tension = 0.0;
  EXPECT_NE(errorOf(c).find("catenary.contact_wire.tension: must be > 0"), std::string::npos) << errorOf(c);

  c = small();
  c.typical_span.presag = {0.0, 0.01};
  EXPECT_NE(errorOf(c).find("catenary.typical_span.presag: must list one value per dropper"), std::string::npos) << errorOf(c);

  c = small();
  c.element_length = 0.0;
  EXPECT_NE(errorOf(c).find("catenary.element_length: must be > 0"), std::string::npos) << errorOf(c);

  c = small();
  c.spans = {SpanConfig{}, SpanConfig{}};
  c.spans[1].droppers = {-1.0, 3.0};
  EXPECT_NE(errorOf(c).find("catenary.spans[1].droppers"), std::string::npos) << errorOf(c);

  c = small();
  c.messenger.tension = -5.0;
  c.pole_motion.amplitude = {0.0, 0.0};
  const std::string both = errorOf(c);
  EXPECT_NE(both.find("catenary.messenger.tension"), std::string::npos) << both;
  EXPECT_NE(both.find("catenary.pole_motion.amplitude"), std::string::npos) << both;
}

TEST(CatenaryConfigCheck, YamlReaderReportsTheSameRulesWithFileAndKey) {
  EXPECT_NE(yamlErrorOf("catenary: {contact_wire: {tension: -1}}\n").find("catenary.contact_wire.tension"), std::string::npos);
  const std::string e = yamlErrorOf("catenary:\n  typical_span: {length: 50, droppers: [5, 55]}\n");
  EXPECT_NE(e.find("case.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("catenary.typical_span.droppers"), std::string::npos) << e;
  EXPECT_EQ(yamlErrorOf("catenary: {span_count: 3, steady_arm: {model: spring}}\n"), "");
}

TEST(CatenaryDroppers, CompressedDropperCarriesNoForce) {
  CatenaryFe m(small());
  const Vector q0 = m.staticEquilibrium();
  ASSERT_GT(m.dropperCount(), 4u);
  // At the dead-load equilibrium every dropper is taut with its shape-found force.
  for (std::size_t i = 0; i < m.dropperCount(); ++i) {
    EXPECT_FALSE(m.dropperSlack(i, q0));
    EXPECT_NEAR(m.dropperForce(i, q0), m.dropperDesignForce(i), 1e-6 * m.dropperDesignForce(i));
  }
  // Lifting the contact wire at dropper 3 by 5 cm (≫ its static stretch F/k ≈ 1 mm) pushes
  // the dropper together: it goes slack and carries nothing, in force and in tangent.
  Vector q = q0;
  q(m.dropperContactDof(3)) += 0.05;
  EXPECT_TRUE(m.dropperSlack(3, q));
  EXPECT_EQ(m.dropperForce(3, q), 0.0);
  Vector g = Vector::Zero(m.dofCount());
  const Vector zero = Vector::Zero(m.dofCount());
  m.internalForce(0.0, q, zero, g);
  EXPECT_EQ(g(m.dropperContactDof(3)), 0.0);
  EXPECT_EQ(g(m.dropperMessengerDof(3)), 0.0);
  // Stretched by 1 mm more: F = F0 + k·1 mm.
  q = q0;
  q(m.dropperContactDof(2)) -= 1e-3;
  EXPECT_NEAR(m.dropperForce(2, q), m.dropperDesignForce(2) + m.dropperStiffness(2) * 1e-3, 1e-6);
}

TEST(CatenaryDroppers, TangentMatchesFiniteDifferenceOfInternalForce) {
  CatenaryFe m(small());
  Vector q = m.staticEquilibrium();
  q(m.dropperContactDof(3)) += 0.05;  // one dropper slack, the others taut (margins ≥ 0.5 mm)
  const Index n = m.dofCount();
  const Vector zero = Vector::Zero(n);
  SparseMatrix kt = m.tangentPattern(), ct = m.tangentPattern();
  std::fill(kt.valuePtr(), kt.valuePtr() + kt.nonZeros(), 0.0);
  std::fill(ct.valuePtr(), ct.valuePtr() + ct.nonZeros(), 0.0);
  m.internalTangent(0.0, q, zero, kt, ct);
  const Matrix K = Matrix(kt);
  // g is piecewise linear, so a central difference with h = 1e-7 m (well inside the margins)
  // is exact up to round-off: |Δg| ≈ 1e5 N/m × 1e-7 m = 1e-2 N, round-off ≈ 1e-13 N / 2e-7.
  const double h = 1e-7;
  double worst = 0;
  for (std::size_t i = 0; i < m.dropperCount(); ++i) {
    for (Index j : {m.dropperContactDof(i), m.dropperMessengerDof(i)}) {
      Vector qp = q, qm = q, gp = Vector::Zero(n), gm = Vector::Zero(n);
      qp(j) += h;
      qm(j) -= h;
      m.internalForce(0.0, qp, zero, gp);
      m.internalForce(0.0, qm, zero, gm);
      const Vector fd = (gp - gm) / (2 * h);
      worst = std::max(worst, (fd - K.col(j)).lpNorm<Eigen::Infinity>());
    }
  }
  EXPECT_LT(worst, 1e-3);  // N/m, against entries of 1e5 N/m
  EXPECT_EQ(K(m.dropperContactDof(3), m.dropperContactDof(3)), 0.0);
  EXPECT_EQ(K(m.dropperContactDof(2), m.dropperContactDof(2)), m.dropperStiffness(2));
}

TEST(CatenaryContact, PositionInterpolatesTheNodesAndLoadsAreWorkConsistent) {
  CatenaryFe m(small());
  const Vector q = m.staticEquilibrium();
  const std::size_t node = 37;
  const Eigen::Vector3d pn = m.nodePosition(kContactWire, node, q), pc = m.contactWirePosition(m.nodeChainage(node), q);
  EXPECT_NEAR((pn - pc).norm(), 0.0, 1e-12);
  const WirePoint p = m.locateContactWire(m.nodeChainage(node) + 0.3);
  EXPECT_EQ(p.element, node);
  EXPECT_NEAR(p.xi, 0.3 / (m.nodeChainage(node + 1) - m.nodeChainage(node)), 1e-12);
  // Stagger: +0.2 m at the first support, −0.2 m at the second, linear in between.
  EXPECT_NEAR(m.contactWirePosition(m.supportChainages()[1], Vector::Zero(m.dofCount())).y(), -0.2, 1e-12);
  EXPECT_NEAR(m.contactWirePosition(m.supportChainages()[0] + 15.0, Vector::Zero(m.dofCount())).y(), 0.1, 1e-12);

  // A force F at x distributed with the shape functions does the work F·u(x) on any
  // displacement field: f·q = F·(u(x) interpolated from q).
  WireLoad l;
  l.x_ref = 33.3;
  l.t_ref = 0.1;
  l.speed = 10.0;  // at t = 0.2 s the load is at 34.3 m
  l.force = {3.0, -2.0, 120.0};
  m.setContactLoads(std::span(&l, 1));
  const Vector r = Vector::Random(m.dofCount()), zero = Vector::Zero(m.dofCount());
  Vector f1 = Vector::Zero(m.dofCount());
  m.appliedLoad(0.2, zero, zero, f1);
  m.setContactLoads({});
  Vector f0 = Vector::Zero(m.dofCount());
  m.appliedLoad(0.2, zero, zero, f0);
  const Eigen::Vector3d u = m.contactWireVelocity(34.3, r);  // interpolation of the field r
  EXPECT_NEAR((f1 - f0).dot(r), l.force.dot(u), 1e-10 * l.force.norm() * r.lpNorm<Eigen::Infinity>());
}

TEST(CatenaryLoads, SteadyLateralWindOnATautWireGivesTheParabola) {
  // Uniform load q on a string: midspan deflection q L²/(8T); Hermite elements contain the
  // parabola, so the FE value is exact to round-off (EI is negligible: EI/(T L²) = 1e-11).
  CatenaryConfig c = tautWire(10.0, 1000.0, 1.0, 0.5);
  c.wind.contact_wire.steady_lateral = 2.0;
  CatenaryFe m(c);
  const Vector q = m.staticEquilibrium();
  const double y = m.contactWirePosition(5.0, q).y();
  EXPECT_NEAR(y, 2.0 * 100.0 / 8000.0, 1e-6 * 0.025);
  EXPECT_NEAR(m.contactWirePosition(5.0, q).z(), c.contact_wire_height, 1e-12);
}

// aerodynamics.md §7 / §11.11, driven by the case's wind field: d = 14 mm, U = 30 m/s from the
// left, C_D = 1.1, ρ = 1.225 → q = ½ρU²dC_D = 8.489 N/m towards −y (the lee, right-hand side);
// a taut string of 50 m at 30 kN deflects qL²/(8T) = 88.4 mm at mid-span. Exact to round-off
// in the Hermite elements (as above); the messenger (same wire, same height here) likewise.
TEST(CatenaryLoads, CrosswindFieldOnATautWireGivesTheParabola) {
  CatenaryConfig c = tautWire(50.0, 30000.0, 1.35, 0.5);
  c.wind.contact_wire.diameter = c.wind.messenger.diameter = 0.014;
  wind::MeanWindConfig m;
  m.speed = 30.0;
  m.direction = 90.0;
  const wind::SteadyWind field(m);
  CatenaryFe fe(c, &field);
  const double q = 0.5 * 1.225 * 900.0 * 0.014 * 1.1;
  EXPECT_NEAR(q, 8.49, 5e-3);  // the sheet's figure, 3 digits
  const Vector qs = fe.staticEquilibrium();
  const double y = fe.contactWirePosition(25.0, qs).y();
  EXPECT_NEAR(y, -q * 2500.0 / (8 * 30000.0), 1e-6 * 0.0884);
  EXPECT_NEAR(-q * 2500.0 / (8 * 30000.0), -0.0884, 5e-4);
  // The field's load adds to the per-wire keys (still validated and applied).
  c.wind.contact_wire.steady_lateral = 2.0;
  CatenaryFe both(c, &field);
  EXPECT_NEAR(both.contactWirePosition(25.0, both.staticEquilibrium()).y(), (2.0 - q) * 2500.0 / (8 * 30000.0), 1e-6 * 0.0884);
}

// §7 / §11.11: the aerodynamic damping per length is c = ρUdC_D laterally (0.566 N·s/m² for the
// example), ½ρUdC_D vertically, so for a uniform wind C_aero = (c/m)·M on the wire's lateral DOFs
// and the string's modes get ζ = c/(2mω): 3.3 % at 1 Hz for 1.35 kg/m (the sheet's figures).
TEST(CatenaryLoads, CrosswindFieldAddsTheQuasiSteadyAerodynamicDamping) {
  CatenaryConfig c = tautWire(50.0, 30000.0, 1.35, 0.5);
  c.wind.contact_wire.diameter = c.wind.messenger.diameter = 0.014;
  wind::MeanWindConfig m;
  m.speed = 30.0;
  const wind::SteadyWind field(m);
  const CatenaryFe fe(c, &field), bare(c);
  const double cl = 1.225 * 30.0 * 0.014 * 1.1;
  EXPECT_NEAR(cl, 0.566, 5e-4);
  EXPECT_NEAR(cl / (2 * 1.35 * 2 * std::numbers::pi * 1.0), 0.033, 5e-4);
  const SparseMatrix d = fe.damping() - bare.damping();
  double worst = 0, scale = 0;
  for (std::size_t n = 1; n + 1 < fe.nodeCount(); ++n)
    for (std::size_t k = 1; k + 1 < fe.nodeCount(); ++k)
      for (int p : {kUy, kSy})
        for (int r : {kUy, kSy}) {
          const Index i = fe.dof(kContactWire, n, p), j = fe.dof(kContactWire, k, r);
          if (i < 0 || j < 0) continue;
          worst = std::max(worst, std::abs(d.coeff(i, j) - cl / 1.35 * fe.mass().coeff(i, j)));
          scale = std::max(scale, std::abs(d.coeff(i, j)));
          const Index iz = fe.dof(kContactWire, n, p == kUy ? kUz : kSz), jz = fe.dof(kContactWire, k, r == kUy ? kUz : kSz);
          worst = std::max(worst, std::abs(d.coeff(iz, jz) - 0.5 * cl / 1.35 * fe.mass().coeff(iz, jz)));
        }
  EXPECT_GT(scale, 0.0);
  EXPECT_LE(worst, 1e-12 * scale);
  // ζ of the first lateral string mode φ = sin(πx/L) (Rayleigh quotient): c/(2mω) to round-off.
  Vector phi = Vector::Zero(fe.dofCount());
  for (std::size_t n = 0; n < fe.nodeCount(); ++n) {
    const double x = fe.nodeChainage(n) - fe.xMin(), k = std::numbers::pi / 50.0;
    if (fe.dof(kContactWire, n, kUy) >= 0) phi(fe.dof(kContactWire, n, kUy)) = std::sin(k * x);
    if (fe.dof(kContactWire, n, kSy) >= 0) phi(fe.dof(kContactWire, n, kSy)) = k * std::cos(k * x);
  }
  const double mm = phi.dot(fe.mass() * phi), kk = phi.dot(fe.stiffness() * phi), cc = phi.dot(d * phi);
  const double w = std::sqrt(kk / mm);
  EXPECT_NEAR(cc / (2 * w * mm), cl / (2 * 1.35 * w), 1e-12);
  // Switched off: no damping added.
  c.wind.aerodynamic_damping = false;
  EXPECT_EQ((CatenaryFe(c, &field).damping() - bare.damping()).norm(), 0.0);
}

// The field is sampled at the wire nodes: a gust that varies along the line gives the
// consistent load of the node values, whose lateral forces sum to the trapezoidal integral
// Σ h(q₁ + q₂)/2 of q = −½ρdC_D·U(s)² over the wire (the translational DOFs carry it; at the
// fixed ends the reactions take their shares, so compare on a wire with the ends' shares
// added back from the node values).
TEST(CatenaryLoads, GustFieldLoadIsTheConsistentLoadOfTheNodeValues) {
  CatenaryConfig c = tautWire(50.0, 30000.0, 1.35, 0.5);
  c.wind.contact_wire.diameter = 0.014;
  c.wind.messenger.diameter = 0.01;
  wind::WindConfig wc;
  wc.mean.speed = 20.0;
  wind::GustConfig g;
  g.shape = wind::GustShape::kOneMinusCosine;
  g.centre = 25.0;
  g.length = 30.0;
  g.amplitude = 10.0;
  wc.gust = g;
  const auto field = wind::makeWindField(wc);
  const CatenaryFe fe(c, field.get());
  Vector f = Vector::Zero(fe.dofCount());
  fe.addFieldDrag(0.0, false, f);
  for (int w : {kContactWire, kMessenger}) {
    const double k = 0.5 * 1.225 * (w == kContactWire ? 0.014 : 0.01) * 1.1;
    double sum = 0, integral = 0;
    for (std::size_t n = 0; n < fe.nodeCount(); ++n) {
      const Index i = fe.dof(w, n, kUy);
      if (i >= 0) sum += f(i);
      if (n + 1 < fe.nodeCount()) {
        const double u1 = 20.0 + 10.0 * wind::oneMinusCosineShape((fe.nodeChainage(n) - 25.0) / 30.0 + 0.5);
        const double u2 = 20.0 + 10.0 * wind::oneMinusCosineShape((fe.nodeChainage(n + 1) - 25.0) / 30.0 + 0.5);
        const double h = fe.nodeChainage(n + 1) - fe.nodeChainage(n);
        integral += -k * h * (u1 * u1 + u2 * u2) / 2;
        // The fixed end nodes' shares (h(7q1+3q2)/20 at the first, h(3q1+7q2)/20 at the last).
        if (n == 0) integral -= -k * h * (7 * u1 * u1 + 3 * u2 * u2) / 20;
        if (n + 2 == fe.nodeCount()) integral -= -k * h * (3 * u1 * u1 + 7 * u2 * u2) / 20;
      }
    }
    EXPECT_NEAR(sum, integral, 1e-12 * std::abs(integral)) << "wire " << w;
  }
}

TEST(CatenaryLoads, PoleBaseMotionEntersThroughTheSupportSprings) {
  CatenaryFe m(small());
  const Vector zero = Vector::Zero(m.dofCount());
  Vector f0 = Vector::Zero(m.dofCount()), f1 = Vector::Zero(m.dofCount());
  m.appliedLoad(0.0, zero, zero, f0);
  m.setPoleBaseMotion(1, {0.0, 0.01, 0.02}, {0.0, 0.0, 0.5});
  m.appliedLoad(0.0, zero, zero, f1);
  const Vector d = f1 - f0;
  const CatenaryConfig& c = m.config();
  EXPECT_NEAR(d(m.messengerSupportDof(1)), c.messenger_support.vertical_stiffness * 0.02, 1e-9);
  EXPECT_NEAR(d(m.steadyArmDof(1)), m.steadyArmStiffness(1) * 0.02, 1e-9);
  // Only pole 1's springs: 4 entries (two vertical, two lateral).
  int nonzero = 0;
  for (Index i = 0; i < d.size(); ++i) nonzero += d(i) != 0.0;
  EXPECT_EQ(nonzero, 4);
}

TEST(CatenaryComponent, AtRestNothingMoves) {
  CatenaryConfig c = small();
  Catenary cat("catenary", c);
  cat.initialize(0.0);
  for (int k = 0; k < 40; ++k) cat.advance(k * 5e-4, 5e-4);
  const double drift = (cat.displacement() - cat.staticState()).lpNorm<Eigen::Infinity>();
  EXPECT_LT(drift, 1e-9);  // m: the initial state is the dead-load equilibrium
}

TEST(CatenaryComponent, CheckpointRoundTripContinuesBitwise) {
  CatenaryConfig c = small();
  WireLoad l;
  l.x_ref = 20.0;
  l.speed = 300.0 / 3.6;
  l.force = {0.0, 0.0, 120.0};
  const double h = 5e-4;
  Catenary a("catenary", c);
  a.setContactLoads(std::span(&l, 1));
  a.initialize(0.0);
  for (int k = 0; k < 20; ++k) a.advance(k * h, h);
  a.beginSegment(20 * h);
  StateArchive archive;
  a.saveState(archive);
  for (int k = 20; k < 40; ++k) a.advance(k * h, h);

  Catenary b("catenary", c);
  b.setContactLoads(std::span(&l, 1));
  b.loadState(archive);
  for (int k = 20; k < 40; ++k) b.advance(k * h, h);
  ASSERT_EQ(a.displacement().size(), b.displacement().size());
  const auto n = static_cast<std::size_t>(a.displacement().size()) * sizeof(double);
  EXPECT_EQ(std::memcmp(a.displacement().data(), b.displacement().data(), n), 0);
  EXPECT_EQ(std::memcmp(a.velocity().data(), b.velocity().data(), n), 0);
  EXPECT_EQ(std::memcmp(a.acceleration().data(), b.acceleration().data(), n), 0);
  EXPECT_GT(a.contactWireUplift(20.0 + 40 * h * l.speed), 1e-4);  // the force did lift the wire
}

TEST(CatenaryContact, EvaluationsDuringStepsDoNotAllocate) {
  CatenaryConfig c = small();
  c.wind.contact_wire = {1.0, 0.5, 2.0, 1.0, 0.8, {}, {}, {}};
  c.pole_motion.amplitude = {0.0, 0.01, 0.005};
  c.pole_motion.frequency = 2.0;
  CatenaryFe m(c);
  const Index n = m.dofCount();
  const Vector q = m.staticEquilibrium(), v = Vector::Zero(n);
  Vector f = Vector::Zero(n), g = Vector::Zero(n);
  SparseMatrix kt = m.tangentPattern(), ct = m.tangentPattern();
  WireLoad loads[2];
  loads[0].speed = 80.0;
  loads[0].force = {1.0, 0.0, 120.0};
  loads[1].x_ref = 10.0;
  loads[1].speed = 80.0;
  loads[1].force = {1.0, 0.0, 120.0};
  m.reserveContactLoads(2);
  m.setPoleBaseMotion(2, {0.0, 0.0, 0.001}, {0.0, 0.0, 0.0});
  const long before = hstsim_test_allocations.load();
  double sink = 0;
  for (int k = 0; k < 10; ++k) {
    m.setContactLoads(std::span(loads, 2));
    m.appliedLoad(0.1 * k, q, v, f);
    m.internalForce(0.1 * k, q, v, g);
    m.internalTangent(0.1 * k, q, v, kt, ct);
    sink += m.contactWirePosition(5.0 * k, q).z() + m.contactWireVelocity(5.0 * k, v).z();
    sink += static_cast<double>(m.locateContactWire(3.0 * k).element) + m.dropperForce(1, q);
  }
  EXPECT_EQ(hstsim_test_allocations.load() - before, 0);
  EXPECT_TRUE(std::isfinite(sink));
  const Vector probe = q + v;  // the counter does see an allocation
  EXPECT_GT(hstsim_test_allocations.load() - before, 0);
  EXPECT_EQ(probe.size(), n);
}

TEST(CatenaryConfigCheck, LibraryCaseIsTheDefault2002Model) {
  // cases/library/catenary_en50318_2002.yaml writes out the defaults, except that it drops the
  // axial DOFs (no friction in the reference model): reading it gives the same model.
  Case c;
  io::readConfig(io::ConfigTree::parse("catenary:\n  include: library/catenary_en50318_2002.yaml\n",
                                       std::string(HSTSIM_SOURCE_DIR) + "/cases/catenary_test.yaml"),
                 c);
  CatenaryConfig d;
  d.axial_dofs = false;
  EXPECT_EQ(c.catenary.span_count, d.span_count);
  EXPECT_EQ(c.catenary.typical_span.droppers, d.typical_span.droppers);
  EXPECT_EQ(c.catenary.messenger.tension, d.messenger.tension);
  EXPECT_EQ(c.catenary.integrator.rtol, d.integrator.rtol);
  CatenaryFe a(c.catenary), b(d);
  EXPECT_EQ(a.dofCount(), b.dofCount());
  EXPECT_EQ(a.shapeFoundState(), b.shapeFoundState());
}

TEST(CatenaryComponent, OutputsHaveOneColumnPerSteadyArmSpanAndDropper) {
  CatenaryConfig c = small();
  Catenary cat("catenary", c);
  hstsim::test::MemoryRecorder rec;
  cat.declareOutputs(rec);
  WireLoad l;
  l.x_ref = c.start + 60.0;  // at the middle support
  l.force = {0.0, 0.0, 100.0};
  cat.setContactLoads(std::span(&l, 1));
  cat.initialize(0.0);
  for (int k = 0; k < 20; ++k) cat.advance(k * 5e-4, 5e-4);
  cat.recordOutputs(rec);
  // Three supports, all with steady arms (anchor extensions); column 1 is the middle one.
  EXPECT_EQ(rec.column("catenary/steady_arm_uplift", 2).size(), 1u);
  EXPECT_NEAR(rec.column("catenary/steady_arm_uplift", 1)[0], cat.displacement()(cat.model().steadyArmDof(1)) -
                                                                  cat.staticState()(cat.model().steadyArmDof(1)), 0.0);
  EXPECT_GT(rec.column("catenary/steady_arm_uplift", 1)[0], 0.0);  // lifted by the force
  EXPECT_EQ(rec.column("catenary/dropper_force", 17).size(), 1u);   // 18 droppers
  EXPECT_GT(rec.column("catenary/dropper_force", 0)[0], 0.0);
  EXPECT_EQ(rec.column("catenary/dropper_slack_count", 0).size(), 1u);
  EXPECT_EQ(rec.column("catenary/midspan_uplift", 1).size(), 1u);
}

TEST(CatenaryGeometry, PerSupportStaggerAndSystemHeight) {
  CatenaryConfig c = small();  // 3 supports, anchor extensions
  c.support_staggers = {0.3, -0.1, 0.2};
  c.support_system_heights = {1.2, 1.6, 1.2};
  CatenaryFe m(c);
  const Vector zero = Vector::Zero(m.dofCount());
  for (std::size_t j = 0; j < 3; ++j)
    EXPECT_NEAR(m.contactWirePosition(m.supportChainages()[j], zero).y(), c.support_staggers[j], 1e-12);
  // Pivoted arm at the middle support: H = T (|Δy_prev|/L + |Δy_next|/L), stiffness H / arm.
  const double H = c.contact_wire.tension * (0.4 / 60.0 + 0.3 / 60.0);
  EXPECT_NEAR(m.steadyArmStiffness(1), H / c.steady_arm.arm_length, 1e-9);
  // The messenger's reference height follows the supports linearly; the shape-found state is
  // still the design state of the contact wire (1 mm requirement).
  const std::size_t mid = m.midspanNode(0);
  EXPECT_NEAR(m.nodeReferencePosition(kMessenger, mid).z(), c.contact_wire_height + 1.4, 1e-9);
  const Vector q = m.staticEquilibrium();
  for (std::size_t i = 0; i < m.dropperCount(); ++i)
    EXPECT_NEAR(m.contactWirePosition(m.dropperChainage(i), q).z(), m.dropperDesignHeight(i), 1e-3);
  c.support_system_heights = {1.2, 1.6};
  EXPECT_NE(errorOf(c).find("catenary.support_system_heights: must list one value per support"), std::string::npos) << errorOf(c);
}

TEST(CatenaryLoads, WindTableIsInterpolatedInTime) {
  // A lateral gust history on the contact wire: 0 → 5 N/m over 0.1 s, held, then the end value
  // outside the table. The total lateral force on the free DOFs is q(t) × 139 m (as above:
  // half of each 1 m end element goes to the fixed ends); exact up to rounding.
  CatenaryConfig c = small();
  c.gravity = false;
  c.wind.contact_wire.table_time = {0.0, 0.1, 0.3};
  c.wind.contact_wire.table_lateral = {0.0, 5.0, 5.0};
  c.wind.contact_wire.table_vertical = {0.0, 0.0, 0.0};
  CatenaryFe m(c);
  const Index n = m.dofCount();
  const Vector zero = Vector::Zero(n);
  for (auto [t, q] : {std::pair{-0.1, 0.0}, std::pair{0.05, 2.5}, std::pair{0.2, 5.0}, std::pair{1.0, 5.0}}) {
    Vector f = Vector::Zero(n);
    m.appliedLoad(t, zero, zero, f);
    double sum = 0;
    for (std::size_t k = 0; k < m.nodeCount(); ++k)
      if (const Index i = m.dof(kContactWire, k, kUy); i >= 0) sum += f(i);
    EXPECT_NEAR(sum, q * 139.0, 1e-9 * 139.0 * std::max(q, 1.0)) << "t = " << t;
  }
  // A table with times out of order is rejected, naming the key.
  c.wind.contact_wire.table_time = {0.0, 0.3, 0.1};
  try {
    CatenaryFe bad(c);
    FAIL() << "unordered wind table accepted";
  } catch (const hstsim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("table_time"), std::string::npos) << e.what();
  }
}

TEST(CatenaryLoads, HarmonicWindAndPoleMotionFollowTheirTimeFunctions) {
  CatenaryConfig c = small();  // 140 m of wire: 10 m extension, 2 × 60 m, 10 m extension
  c.gravity = false;           // no preloads either (they balance gravity)
  c.wind.messenger = {0.0, 2.0, 0.0, 3.0, 1.5, {}, {}, {}};  // vertical: 2 + 3 sin(2π·1.5·t) N/m
  c.pole_motion.amplitude = {0.0, 0.0, 0.01};    // 10 mm vertical, 2 Hz, from t = 0.1 s
  c.pole_motion.frequency = 2.0;
  c.pole_motion.start = 0.1;
  CatenaryFe m(c);
  c.pole_motion.amplitude = {0.0, 0.0, 0.0};
  CatenaryFe still(c);
  const Index n = m.dofCount();
  const Vector zero = Vector::Zero(n);
  const double two_pi = 2 * std::numbers::pi;
  auto load = [&](const CatenaryFe& model, double t) {
    Vector f = Vector::Zero(n);
    model.appliedLoad(t, zero, zero, f);
    return f;
  };
  // Total vertical wind force on the messenger's free DOFs = q(t) × (140 m − half of each
  // 1 m end element, which goes to the fixed ends). Before the pole motion starts.
  for (double t : {0.02, 0.07}) {
    const Vector f = load(m, t);
    double sum = 0;
    for (std::size_t k = 0; k < m.nodeCount(); ++k)
      if (const Index i = m.dof(kMessenger, k, kUz); i >= 0) sum += f(i);
    const double q = 2.0 + 3.0 * std::sin(two_pi * 1.5 * t);
    EXPECT_NEAR(sum, q * 139.0, 1e-9 * 139.0 * q);
  }
  // Pole motion: u = A sin(2π f (t − start)) for t ≥ start, zero before; it enters only
  // through the vertical support springs, as k·u.
  EXPECT_EQ((load(m, 0.05) - load(still, 0.05)).norm(), 0.0);
  const double t = 0.37, u = 0.01 * std::sin(two_pi * 2.0 * (t - 0.1));
  const Vector d = load(m, t) - load(still, t);
  for (std::size_t j = 0; j < m.supportCount(); ++j) {
    EXPECT_NEAR(d(m.messengerSupportDof(j)), c.messenger_support.vertical_stiffness * u, 1e-9);
    EXPECT_NEAR(d(m.steadyArmDof(j)), m.steadyArmStiffness(j) * u, 1e-9);
  }
}
