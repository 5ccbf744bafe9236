// The traction power supply (subsystems/power_supply) against closed forms and conservation
// laws: traction_power.md §12.9–12.11.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <random>

#include "hstsim/core/error.hpp"
#include "hstsim/core/state_archive.hpp"
#include "hstsim/io/config_tree.hpp"
#include "hstsim/io/config_visitors.hpp"
#include "subsystems/power_supply/line_impedance.hpp"
#include "subsystems/power_supply/load_model.hpp"
#include "subsystems/power_supply/phasor_network.hpp"
#include "subsystems/power_supply/power_supply_component.hpp"
#include "subsystems/power_supply/traction_network.hpp"

extern std::atomic<long> hstsim_test_allocations;

namespace hstsim::power_supply {
namespace {

struct Case {
  PowerSupplyConfig power_supply;
  template <class V>
  void visit(V& v) {
    v.section("power_supply", power_supply, {"", "power supply"}, true);
  }
};

// A power_supply section read from YAML text (includes relative to cases/).
PowerSupplyConfig read(const std::string& body) {
  Case c;
  io::readConfig(io::ConfigTree::parse("power_supply:\n" + body, std::string(HSTSIM_SOURCE_DIR) + "/cases/test.yaml"), c);
  return c.power_supply;
}

// One collecting pantograph on track 0 drawing `power` (W) at `chainage` (m).
PantographInput collecting(const std::string& name, double chainage, double power) {
  PantographInput p;
  p.name = name;
  p.chainage = chainage;
  p.load = {power, true};
  return p;
}

LineConductorsConfig libraryLine() {
  return read("  include: library/power_2x25kv_at.yaml\n  start: 0\n  end: 1000\n  substations: [{name: s, chainage: 0}]\n").line;
}

// ---------------------------------------------------------------------------------------------
// §12.9 Carson

TEST(Carson, EarthReturnAndDepthAndContactWireAlone) {
  // The reference sheet's numbers are given to 3-4 significant digits: the tolerances are half
  // a unit of their last digit.
  EXPECT_NEAR(carsonEarthResistance(50.0), 0.0493, 0.00005);
  EXPECT_NEAR(std::log(carsonDepth(100.0, 50.0)), 6.837, 0.0005);
  // Contact wire alone with earth return: Ø 15.49 mm, 0.1451 Ω/km → 0.194 + j0.751 Ω/km.
  const Complex z = carsonSelf(0.1451, 0.7788 * 0.5 * 0.01549, 50.0, 100.0);
  EXPECT_NEAR(z.real(), 0.194, 0.0005);
  EXPECT_NEAR(z.imag(), 0.751, 0.0005);
  // Mutual: no conductor resistance, ln(1/d) in place of ln(1/GMR).
  const Complex m = carsonMutual(1.0, 50.0, 100.0);
  EXPECT_DOUBLE_EQ(m.real(), carsonEarthResistance(50.0));
  EXPECT_NEAR(m.imag(), 2 * M_PI * 50 * 2e-4 * std::log(carsonDepth(100.0, 50.0)), 1e-15);
}

TEST(Carson, KronReductionPreservesComplexPowerAndBondsTheGroups) {
  // Two tracks of the library line: 12 conductors bonded and reduced to 6. For arbitrary group
  // currents I_a the eliminated members carry I_b = −Z_bb⁻¹ Z_ba I_a (they have the voltage drop
  // of their group's first member); then IᴴZI of the full set equals I_aᴴ Z′ I_a, and every
  // bonded member's voltage drop equals its group's. Round-off of a 12 × 12 solve: 1e-12 relative.
  const LineConductorsConfig line = libraryLine();
  const auto placed = placeConductors(line);
  const ComplexMatrix z = carsonMatrix(placed, line.frequency, line.earth_resistivity);
  Eigen::MatrixXd t;
  std::vector<int> order;
  const ComplexMatrix zr = bondAndReduce(placed, z, 2, &t, &order);
  ASSERT_EQ(zr.rows(), 6);
  const ComplexMatrix zt = t.cast<Complex>().transpose() * z * t.cast<Complex>();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1000.0, 1000.0);
  for (int trial = 0; trial < 5; ++trial) {
    ComplexVector ia(6);
    for (int i = 0; i < 6; ++i) ia(i) = Complex(u(rng), u(rng));
    const ComplexVector ib = -zt.bottomRightCorner(6, 6).partialPivLu().solve(zt.bottomLeftCorner(6, 6) * ia);
    ComplexVector inew(12);
    inew << ia, ib;
    const ComplexVector ifull = t.cast<Complex>() * inew;
    const Complex s_full = (ifull.adjoint() * z * ifull)(0, 0);
    const Complex s_red = (ia.adjoint() * zr * ia)(0, 0);
    EXPECT_NEAR(std::abs(s_full - s_red) / std::abs(s_red), 0.0, 1e-12);
    const ComplexVector v = z * ifull;
    for (std::size_t j = 6; j < order.size(); ++j) {
      const auto& m = placed[static_cast<std::size_t>(order[j])];
      const int first = order[static_cast<std::size_t>(reducedIndex(m.track, m.group))];
      EXPECT_NEAR(std::abs(v(order[j]) - v(first)) / v.norm(), 0.0, 1e-12) << "bonded conductor " << order[j];
    }
    // Group totals: the reduced currents are the sums of their members' currents.
    for (int g = 0; g < 6; ++g) {
      Complex sum{};
      for (std::size_t i = 0; i < placed.size(); ++i)
        if (reducedIndex(placed[i].track, placed[i].group) == g) sum += ifull(static_cast<Eigen::Index>(i));
      EXPECT_NEAR(std::abs(sum - ia(g)), 0.0, 1e-9 * std::abs(ia(g)));
    }
  }
  // Reciprocity survives the congruence and the reduction: Z′ is complex symmetric.
  EXPECT_LT((zr - zr.transpose()).norm(), 1e-12 * zr.norm());
}

TEST(Carson, ReducedLibraryLineAgainstAnIndependentCalculation) {
  // One track of the library line reduced to C–R–F by an independent numpy script
  // (scripts/power_supply_reduced_impedance.py, its own Carson matrix, bonding transform and
  // Kron reduction), printed to 4 decimals: bound half a unit of the last digit.
  LineConductorsConfig line = libraryLine();
  line.tracks.resize(1);
  const ComplexMatrix z = reducedLineImpedance(line);
  const double tol = 0.5e-4;
  auto near = [&](Complex a, Complex b) { return std::abs(a.real() - b.real()) <= tol && std::abs(a.imag() - b.imag()) <= tol; };
  EXPECT_TRUE(near(z(0, 0), {0.2129, 0.6295})) << z(0, 0);
  EXPECT_TRUE(near(z(1, 1), {0.0743, 0.4506})) << z(1, 1);
  EXPECT_TRUE(near(z(2, 2), {0.1084, 0.7163})) << z(2, 2);
  EXPECT_TRUE(near(z(0, 1), {0.0488, 0.3315})) << z(0, 1);
  EXPECT_TRUE(near(z(0, 2), {0.0489, 0.3238})) << z(0, 2);
  EXPECT_TRUE(near(z(1, 2), {0.0429, 0.3098})) << z(1, 2);
}

// ---------------------------------------------------------------------------------------------
// §12.10 One train from an ideal source through a resistive line

struct Fixed : PhasorNetwork::LoadFunction {
  LoadModelEvaluator eval;
  PantographLoad load;
  explicit Fixed(const LoadConfig& c) : eval(c, 25e3) {}
  Complex current(int, Complex u) const override { return eval.current(load, u); }
};

void resistiveLine(PhasorNetwork& n, double u0, double r) {
  n.begin(2);
  n.fix(0, Complex(u0, 0));
  n.admittance(0, 1, 1.0 / r);
  n.port(1, kEarth);
  n.end(true);
}

TEST(ResistiveLine, ConstantCurrentAndConstantPowerClosedForms) {
  const double u0 = 27.5e3, r = 4.0;
  PhasorNetwork n;
  resistiveLine(n, u0, r);
  LoadConfig c;
  c.limitation = false;
  c.model = LoadModel::kConstantCurrent;
  Fixed cc(c);
  cc.load = {20e6, true};
  auto res = n.solve(cc, 1e-9, 20);
  ASSERT_TRUE(res.converged);
  // Constant current I = P/U_n = 800 A: U = U0 − IR (a linear solve: round-off).
  EXPECT_NEAR(n.portVoltage(0).real(), u0 - 800.0 * r, 1e-9 * u0);
  EXPECT_NEAR(n.portVoltage(0).imag(), 0.0, 1e-9 * u0);
  // The ideal source delivers the train's current.
  EXPECT_NEAR(std::abs(n.sourceCurrent(0) - 800.0), 0.0, 1e-9 * 800);

  c.model = LoadModel::kConstantPower;
  Fixed cp(c);
  cp.load = {20e6, true};
  res = n.solve(cp, 1e-9 * 25e3, 50);
  ASSERT_TRUE(res.converged);
  // U = [U0 + sqrt(U0² − 4PR)]/2 = 24 193 V (27.5 kV, 4 Ω, 20 MW). Newton to 2.5e-5 V.
  const double closed = 0.5 * (u0 + std::sqrt(u0 * u0 - 4 * 20e6 * r));
  EXPECT_NEAR(closed, 24193.0, 0.5);
  EXPECT_NEAR(std::abs(n.portVoltage(0)), closed, 1e-4);
  EXPECT_LE(res.iterations, 6);
}

TEST(ResistiveLine, AboveTheNoseNoSolutionWithoutLimitationAndTheLimitCurveWithIt) {
  const double u0 = 27.5e3, r = 4.0;
  EXPECT_NEAR(u0 * u0 / (4 * r), 47.27e6, 0.01e6);  // P_max = U0²/(4R) = 47.3 MW
  PhasorNetwork n;
  resistiveLine(n, u0, r);
  LoadConfig c;
  c.limitation = false;
  Fixed cp(c);
  cp.load = {48e6, true};
  EXPECT_FALSE(n.solve(cp, 1e-9 * 25e3, 50).converged);
  // Below the nose it converges (the low-voltage root is not taken: the high one is).
  cp.load.power = 47e6;
  ASSERT_TRUE(n.solve(cp, 1e-9 * 25e3, 50).converged);
  EXPECT_NEAR(std::abs(n.portVoltage(0)), 0.5 * (u0 + std::sqrt(u0 * u0 - 4 * 47e6 * r)), 1e-3);

  // With the limitation (full current to 19 kV, none at 17.5 kV) the train takes
  // I = f(U)·P/19 kV, f = (U − 17.5 kV)/1.5 kV on the ramp: U = U0 − R·I is linear in U there:
  // U = (U0 + R·P·17.5k/(1.5k·19k)) / (1 + R·P/(1.5k·19k)).
  c.limitation = true;
  Fixed lim(c);
  lim.load = {48e6, true};
  ASSERT_TRUE(n.solve(lim, 1e-9 * 25e3, 50).converged);
  const double k = r * 48e6 / (1.5e3 * 19e3);
  const double expected = (u0 + k * 17.5e3) / (1 + k);
  EXPECT_GT(expected, 17.5e3);
  EXPECT_LT(expected, 19e3);
  EXPECT_NEAR(std::abs(n.portVoltage(0)), expected, 1e-3);
}

TEST(ResistiveLine, RegenerationIsLimitedAbove27500V) {
  // A regenerating train (−20 MW) 4 Ω from a 27.5 kV source: unlimited it would lift its
  // pantograph to [U0 + sqrt(U0² + 4|P|R)]/2 = 30.15 kV, above U_max2 = 29 kV. On the default
  // regeneration ramp I = f(U)|P|/U, f = (29 kV − U)/1.5 kV, U = U0 + R·I is the quadratic
  // U² − (U0 − k)U − k·29 kV = 0, k = R|P|/1.5 kV.
  const double u0 = 27.5e3, r = 4.0, p = 20e6;
  PhasorNetwork n;
  resistiveLine(n, u0, r);
  LoadConfig c;
  c.limitation = false;
  Fixed free(c);
  free.load = {-p, true};
  ASSERT_TRUE(n.solve(free, 1e-9 * 25e3, 50).converged);
  EXPECT_NEAR(std::abs(n.portVoltage(0)), 0.5 * (u0 + std::sqrt(u0 * u0 + 4 * p * r)), 1e-3);
  c.limitation = true;
  Fixed lim(c);
  lim.load = {-p, true};
  ASSERT_TRUE(n.solve(lim, 1e-9 * 25e3, 50).converged);
  const double k = r * p / 1.5e3, b = u0 - k;
  const double expected = 0.5 * (b + std::sqrt(b * b + 4 * k * 29e3));
  EXPECT_GT(expected, 27.5e3);
  EXPECT_LT(expected, 29e3);
  EXPECT_NEAR(std::abs(n.portVoltage(0)), expected, 1e-3);
}

// ---------------------------------------------------------------------------------------------
// §12.11 the limit curves with hysteresis

TEST(LimitCurves, DefaultsAndHysteresisPlayOperator) {
  const LoadConfig c;
  const LimitCurve tr(c.traction_limit), rg(c.regeneration_limit);
  EXPECT_TRUE(tr.rising());
  EXPECT_FALSE(rg.rising());
  EXPECT_DOUBLE_EQ(tr.fullVoltage(), 19e3);
  EXPECT_DOUBLE_EQ(rg.fullVoltage(), 27.5e3);
  EXPECT_DOUBLE_EQ(tr(25e3), 1.0);
  EXPECT_DOUBLE_EQ(tr(19e3), 1.0);
  EXPECT_DOUBLE_EQ(tr(17.5e3), 0.0);
  EXPECT_DOUBLE_EQ(tr(17e3), 0.0);
  EXPECT_NEAR(tr(18.25e3), 0.5, 1e-15);
  EXPECT_DOUBLE_EQ(rg(27.5e3), 1.0);
  EXPECT_NEAR(rg(28.25e3), 0.5, 1e-15);
  EXPECT_DOUBLE_EQ(rg(29.5e3), 0.0);
  // Hysteresis 500 V, traction: falling voltage follows the curve; rising voltage holds the
  // fraction until the curve shifted by +500 V reaches it, then follows the shifted curve.
  const double h = 500;
  double f = 1.0;
  f = tr.hysteretic(f, 20e3, h);
  EXPECT_DOUBLE_EQ(f, 1.0);
  f = tr.hysteretic(f, 18e3, h);  // on the curve: (18 − 17.5)/1.5 = 1/3
  EXPECT_NEAR(f, 1.0 / 3, 1e-15);
  f = tr.hysteretic(f, 18.3e3, h);  // shifted curve at 17.8 kV: 0.2 < 1/3 → held
  EXPECT_NEAR(f, 1.0 / 3, 1e-15);
  f = tr.hysteretic(f, 18.2e3, h);  // down again inside the band: held
  EXPECT_NEAR(f, 1.0 / 3, 1e-15);
  f = tr.hysteretic(f, 19.2e3, h);  // shifted curve at 18.7 kV: 0.8
  EXPECT_NEAR(f, 0.8, 1e-14);
  f = tr.hysteretic(f, 19.0e3, h);  // falling: the curve (1.0) is above 0.8 → held at 0.8
  EXPECT_NEAR(f, 0.8, 1e-14);
  f = tr.hysteretic(f, 19.6e3, h);  // recovered
  EXPECT_DOUBLE_EQ(f, 1.0);
  // Regeneration: rising voltage limits, falling voltage recovers along the curve shifted by −h.
  double g = 1.0;
  g = rg.hysteretic(g, 28.7e3, h);  // (29 − 28.7)/1.5 = 0.2
  EXPECT_NEAR(g, 0.2, 1e-14);
  g = rg.hysteretic(g, 28.4e3, h);  // shifted at 28.9 kV: 0.0667 < 0.2 → held
  EXPECT_NEAR(g, 0.2, 1e-14);
  g = rg.hysteretic(g, 27.8e3, h);  // shifted at 28.3 kV: 0.4667
  EXPECT_NEAR(g, (29e3 - 28.3e3) / 1.5e3, 1e-14);
  // Without hysteresis the fraction is the curve itself, both ways.
  EXPECT_NEAR(tr.hysteretic(1.0 / 3, 18.6e3, 0.0), tr(18.6e3), 1e-15);
}

TEST(LimitCurves, HysteresisInTheNetworkStateIsCommittedPerSolve) {
  // A train on the resistive line whose source voltage steps down and up: with a hysteresis the
  // admitted fraction on the way back up is below the one on the way down at the same source
  // voltage; without it they are equal.
  LoadConfig c;
  c.hysteresis = 400;
  LoadModelEvaluator eval(c, 25e3);
  PantographLoad load{20e6, true};
  struct L : PhasorNetwork::LoadFunction {
    const LoadModelEvaluator* e;
    const PantographLoad* l;
    Complex current(int, Complex u) const override { return e->current(*l, u); }
  } f;
  f.e = &eval;
  f.l = &load;
  auto at = [&](double u0) {
    PhasorNetwork n;
    resistiveLine(n, u0, 1.0);
    EXPECT_TRUE(n.solve(f, 1e-6, 100).converged);
    eval.commit(load, n.portVoltage(0));
    return load.traction_fraction;
  };
  const double down = (at(25e3), at(19.9e3));
  at(18.6e3);
  const double up = at(19.9e3);
  EXPECT_LT(up, down - 0.05);
}

// ---------------------------------------------------------------------------------------------
// The multiconductor line: closed-form loop impedance, AT cells, superposition, power balance

// One track of the library's conductors, an ideal source at 0: C at +U, F at −U, R earthed.
std::string oneTrackIdeal(double end_m) {
  std::string s = "  include: library/power_2x25kv_at.yaml\n  start: 0\n  end: " + std::to_string(end_m) + "\n";
  s += "  line:\n    tracks: [{offset: 0}]\n    rail_earth_conductance: 0\n";
  s += "  substations: [{name: s, chainage: 0, ideal: true, secondary_voltage: 27500}]\n";
  return s;
}

TEST(MulticonductorLine, OneTrainFromAnIdealSourceMatchesTheKronReducedLoopImpedance) {
  // The train draws I between C and R at x = 15 km; the rails are earthed only at the source, F
  // is open at the far end: the current goes out in C and back in R (no earth current, F none),
  // so U = U0 − (Z_CC + Z_RR − 2 Z_CR)·L·I with the reduced per-km matrix (round-off of the
  // network's solve, 1e-9 relative to the drop).
  PowerSupplyConfig cfg = read(oneTrackIdeal(20000) + "  load: {model: constant_current, limitation: false}\n");
  TractionNetwork net(cfg);
  const PantographInput p = collecting("t/1", 15000, 20e6);
  net.setPantographs({p});
  net.solve(0.0, true);
  const ComplexMatrix& z = net.lineImpedance();
  const Complex zloop = z(0, 0) + z(1, 1) - 2.0 * z(0, 1);
  const Complex i = 20e6 / 25e3;
  const Complex drop = zloop * 15.0 * i;
  EXPECT_NEAR(std::abs(net.pantographVoltage(0) - (27.5e3 - drop)), 0.0, 1e-9 * std::abs(drop));
  EXPECT_NEAR(std::abs(net.conductorCurrent(0, 2, 7000.0)), 0.0, 1e-9 * 800);   // no feeder current
  EXPECT_NEAR(std::abs(net.conductorCurrent(0, 1, 7000.0) + i), 0.0, 1e-9 * 800);  // all back in R
  // Constant power: U = U0 − Z_loop·L·conj(S/U) at the converged voltage (Newton tolerance
  // 2.5e-5 V).
  cfg.load.model = LoadModel::kConstantPower;
  TractionNetwork cp(cfg);
  cp.setPantographs({p});
  cp.solve(0.0, true);
  const Complex u = cp.pantographVoltage(0);
  EXPECT_NEAR(std::abs(u - (27.5e3 - zloop * 15.0 * std::conj(Complex(20e6, 0) / u))), 0.0, 1e-4);
  EXPECT_LT(std::abs(u), 27.5e3 - 500);  // a real drop (the check can fail)
}

TEST(MulticonductorLine, IdealAutotransformersConfineTheRailCurrentToTheTrainsCell) {
  // A cross-section symmetric in C and F about the track centre (C and F alike, mirrored; the
  // rails symmetric), ideal ATs (z_g → 1e-7 Ω) at 10, 20 and 30 km, an ideal source at 0, a train
  // at 15 km: outside the cell 10–20 km the current flows in C and F only, equal and opposite,
  // with no rail or earth current (traction_power.md §12.10). The residual scales with z_g
  // against the cell's ~1 Ω: bound 1e-5 of the train's current.
  std::string s = "  start: 0\n  end: 30000\n";
  s += "  line:\n    rail_earth_conductance: 0\n    conductors:\n";
  s += "      - {name: C, group: contact, y: -1.0, z: 6.0, diameter: 0.016, resistance: 0.15}\n";
  s += "      - {name: F, group: feeder, y: 1.0, z: 6.0, diameter: 0.016, resistance: 0.15}\n";
  s += "      - {name: R1, group: rail, y: -0.7175, z: 0.0, diameter: 0.146, resistance: 0.024}\n";
  s += "      - {name: R2, group: rail, y: 0.7175, z: 0.0, diameter: 0.146, resistance: 0.024}\n";
  s += "  substations: [{name: s, chainage: 0, ideal: true}]\n  autotransformers:\n";
  for (int x : {10000, 20000, 30000})
    s += "    - {chainage: " + std::to_string(x) + ", leakage_resistance: 1.0e-7, leakage_reactance: 1.0e-7, magnetising_resistance: 1.0e9, magnetising_reactance: 1.0e9}\n";
  s += "  load: {model: constant_current, limitation: false}\n";
  TractionNetwork net(read(s));
  const PantographInput p = collecting("t/1", 15000, 20e6);
  net.setPantographs({p});
  net.solve(0.0, true);
  const double i = 800;
  for (double x : {5000.0, 25000.0}) {
    EXPECT_LT(std::abs(net.conductorCurrent(0, 1, x)), 1e-5 * i) << "rail current at " << x;
    EXPECT_LT(std::abs(net.conductorCurrent(0, 0, x) + net.conductorCurrent(0, 2, x)), 1e-5 * i) << "C and F balanced at " << x;
  }
  EXPECT_GT(std::abs(net.conductorCurrent(0, 0, 5000.0)), 0.3 * i);  // the feeding current is there
  EXPECT_GT(std::abs(net.conductorCurrent(0, 1, 14000.0)), 0.1 * i);  // rail current inside the cell
  EXPECT_GT(std::abs(net.conductorCurrent(0, 1, 17000.0)), 0.1 * i);
  // The ATs either side of the train take the rail current back (their neutral currents sum to I).
  EXPECT_NEAR(std::abs(net.autotransformerCurrent(0) + net.autotransformerCurrent(1)), i, 1e-4 * i);
  EXPECT_LT(std::abs(net.autotransformerCurrent(2)), 1e-5 * i);
}

std::string libraryNetwork(const std::string& substations = "[{name: s, chainage: 0}]") {
  std::string s = "  include: library/power_2x25kv_at.yaml\n  start: 0\n  end: 30000\n";
  s += "  substations: " + substations + "\n";
  s += "  autotransformers: [{chainage: 10000}, {chainage: 20000}, {chainage: 30000}]\n";
  return s;
}

TEST(MulticonductorLine, TwoConstantCurrentTrainsSuperpose) {
  // Constant-current loads make the network linear: the voltage drops of two trains together
  // are the sums of each alone, at every pantograph (round-off of the solves: 1e-9 of the drop).
  const PowerSupplyConfig cfg = read(libraryNetwork() + "  load: {model: constant_current, limitation: false, power_factor: 0.95}\n");
  PantographInput a, b;
  a.name = "a/1";
  a.chainage = 13000;
  a.load = {18e6, true};
  b.name = "b/1";
  b.track = 1;
  b.chainage = 17500;
  b.load = {12e6, true};
  auto voltages = [&](bool with_a, bool with_b) {
    TractionNetwork n(cfg);
    PantographInput pa = a, pb = b;
    pa.load.collecting = with_a;
    pb.load.collecting = with_b;
    n.setPantographs({pa, pb});
    n.solve(0.0, true);
    return std::array<Complex, 2>{n.pantographVoltage(0), n.pantographVoltage(1)};
  };
  const auto oc = voltages(false, false), va = voltages(true, false), vb = voltages(false, true), vab = voltages(true, true);
  for (int k = 0; k < 2; ++k) {
    const Complex sum = (va[k] - oc[k]) + (vb[k] - oc[k]);
    EXPECT_NEAR(std::abs((vab[k] - oc[k]) - sum), 0.0, 1e-9 * std::abs(sum)) << k;
    EXPECT_GT(std::abs(sum), 100.0);
  }
}

TEST(MulticonductorLine, SubstationPowerEqualsTrainsPlusLosses) {
  // Constant power with the limitation, two tracks, rail leakage, earthing: the substation's
  // terminal power equals the trains' power plus the losses in the line sections, the ATs and the
  // earthing, each computed from the element's own law (round-off: 1e-9 of the substation power).
  const PowerSupplyConfig cfg = read(libraryNetwork());
  TractionNetwork n(cfg);
  PantographInput a, b, c;
  a.name = "a/1";
  a.chainage = 13000;
  a.load = {18e6, true};
  b.name = "b/1";
  b.track = 1;
  b.chainage = 26000;
  b.load = {12e6, true};
  c.name = "c/1";
  c.chainage = 4000;
  c.load = {-6e6, true};  // regenerating
  n.setPantographs({a, b, c});
  n.solve(0.0, true);
  double trains = 0;
  std::array<double, 3> p{};
  for (std::size_t k = 0; k < 3; ++k) trains += p[k] = (n.pantographVoltage(k) * std::conj(n.pantographCurrent(k))).real();
  // The motoring trains get their power (Newton tolerance 2.5e-5 V of ~25 kV: 1e-8 relative).
  EXPECT_NEAR(p[0], 18e6, 1e-8 * 18e6);
  EXPECT_NEAR(p[1], 12e6, 1e-8 * 12e6);
  // The regenerating one near the substation stays below 27.5 kV: it returns its whole 6 MW.
  EXPECT_LT(std::abs(n.pantographVoltage(2)), 27.5e3);
  EXPECT_NEAR(p[2], -6e6, 1e-8 * 6e6);
  const NetworkLosses l = n.losses();
  const double ss = n.substationPower(0).real();
  EXPECT_NEAR(ss, trains + l.sections + l.autotransformers + l.earthing, 1e-9 * ss);
  EXPECT_GT(l.sections, 1e4);
  EXPECT_GT(l.autotransformers, 0.0);
  // The 2-port substation model: terminal power + its internal losses = E·conj(i) of its sources.
  const Complex e(27.5e3, 0);
  const Complex source = e * std::conj(n.substationContactCurrent(0)) + e * std::conj(n.substationFeederCurrent(0));
  EXPECT_NEAR(source.real(), ss + l.substations, 1e-9 * ss);
}

TEST(MulticonductorLine, RefactorisationKeepsTheSymbolicAnalysisAndDoesNotAllocate) {
  // Trains moving inside their sections keep the pattern: refactorisation with the same pivots,
  // no new analysis, no heap allocation in the solve; a train passing an AT changes the pattern.
  const PowerSupplyConfig cfg = read(libraryNetwork());
  TractionNetwork n(cfg);
  PantographInput a, b;
  a.name = "a/1";
  a.chainage = 13000;
  a.load = {18e6, true};
  b.name = "b/1";
  b.track = 1;
  b.chainage = 26000;
  b.load = {12e6, true};
  n.setPantographs({a, b});
  n.solve(0.0, true);
  n.pantographs()[0].chainage += 10;
  n.solve(0.1, false);
  const long analyses = n.network().analyses();
  const long before = hstsim_test_allocations.load();
  for (int k = 0; k < 20; ++k) {
    n.pantographs()[0].chainage += 8.3;
    n.pantographs()[1].chainage -= 8.3;
    n.solve(0.2 + 0.1 * k, false);
  }
  EXPECT_EQ(hstsim_test_allocations.load() - before, 0);
  EXPECT_EQ(n.network().analyses(), analyses);
  n.pantographs()[1].chainage = 19000;  // passes the AT at 20 km
  n.solve(3.0, false);
  EXPECT_EQ(n.network().analyses(), analyses + 1);
}

TEST(MulticonductorLine, IsolatedTrainsAreErrors) {
  const PowerSupplyConfig cfg = read(libraryNetwork("[{name: s, chainage: 0}, {name: s2, chainage: 30000}]") + "  neutral_sections: [{start: 14000, end: 14400}]\n");
  TractionNetwork n(cfg);
  const PantographInput a = collecting("a/1", 14200, 18e6);
  n.setPantographs({a});
  try {
    n.solve(12.5, true);
    FAIL() << "no error for a train in a neutral section";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("neutral section"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("a/1"), std::string::npos) << e.what();
  }
  n.pantographs()[0].chainage = 31000;
  EXPECT_THROW(n.solve(12.6, true), SolverError);
  n.pantographs()[0].load.collecting = false;  // not collecting: no error, no load
  n.solve(12.7, true);
  EXPECT_EQ(std::abs(n.pantographCurrent(0)), 0.0);
}

TEST(MulticonductorLine, ConstantPowerCollapseIsReportedWithTimeAndTrain) {
  // 120 MW at 28 km of one substation: far beyond the network's nose; without the limitation
  // the load flow reports the train and the time; with it the train is limited and it converges.
  PowerSupplyConfig cfg = read(libraryNetwork() + "  load: {limitation: false}\n");
  TractionNetwork n(cfg);
  const PantographInput a = collecting("heavy/1", 28000, 120e6);
  n.setPantographs({a});
  try {
    n.solve(42.0, true);
    FAIL() << "no error";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("heavy/1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("42"), std::string::npos) << e.what();
  }
  cfg.load.limitation = true;
  TractionNetwork m(cfg);
  m.setPantographs({a});
  m.solve(42.0, true);
  EXPECT_LT(std::abs(m.pantographVoltage(0)), 19e3);
  EXPECT_GT(std::abs(m.pantographVoltage(0)), 17.5e3);
  EXPECT_LT(m.limitationFraction(0), 1.0);
}

// ---------------------------------------------------------------------------------------------
// The component

TEST(Component, PrescribedTrainsAndRestartFromItsStateAreBitwiseTheSame) {
  PowerSupplyConfig cfg = read(libraryNetwork() + "  load: {hysteresis: 300}\n" +
                               "  trains:\n    - {name: a, start: 1000, speed: 80, power_time: [0, 50], power: [20.0e6, 30.0e6], pantographs: 2}\n"
                               "    - {name: b, track: 1, time: [0, 100], chainage: [29000, 21000], power_chainage: [0, 30000], power: [-5.0e6, 15.0e6]}\n");
  for (int every : {1, 5}) {  // a solve at every macro step, and every 5 (voltages held between)
    TractionPowerSupply ref("power_supply", cfg, every);
    EXPECT_EQ(ref.pantographCount(), 3u);
    ref.initialize(0.0);
    StateArchive at50;
    std::vector<double> v_ref;
    for (int k = 0; k < 100; ++k) {
      if (k % 10 == 0) ref.beginSegment(0.5 * k);
      if (k == 50) ref.saveState(at50);
      ref.advance(0.5 * k, 0.5);
      if (k >= 50)
        for (std::size_t p = 0; p < 3; ++p) v_ref.push_back(ref.pantographVoltage(p));
    }
    // Lead pantograph at 1000 + 80 t, the second 200 m behind; train b by its table (t = 50 s is
    // a solve instant for both intervals).
    EXPECT_DOUBLE_EQ(ref.network().pantographs()[0].chainage, 1000 + 80 * 50.0);
    EXPECT_DOUBLE_EQ(ref.network().pantographs()[1].chainage, 800 + 80 * 50.0);
    EXPECT_DOUBLE_EQ(ref.network().pantographs()[2].chainage, 29000 - 8000 * 0.5);
    EXPECT_DOUBLE_EQ(ref.network().pantographs()[0].load.power, 15e6);  // 30 MW shared by two
    TractionPowerSupply again("power_supply", cfg, every);
    again.initialize(0.0);
    again.loadState(at50);
    std::vector<double> v;
    for (int k = 50; k < 100; ++k) {
      if (k % 10 == 0) again.beginSegment(0.5 * k);
      again.advance(0.5 * k, 0.5);
      for (std::size_t p = 0; p < 3; ++p) v.push_back(again.pantographVoltage(p));
    }
    ASSERT_EQ(v.size(), v_ref.size());
    for (std::size_t i = 0; i < v.size(); ++i) EXPECT_EQ(v[i], v_ref[i]) << every << " " << i;
    if (every == 5) {
      EXPECT_EQ(v_ref[3], v_ref[0]);  // held between solves
    }
  }
}

TEST(Component, ExternalPantographsTakeTheirLoadFromSetLoad) {
  PowerSupplyConfig cfg = read(libraryNetwork());
  TractionPowerSupply ps("power_supply", cfg);
  const std::size_t k = ps.addPantograph("emu/1", 0);
  ps.initialize(0.0);
  EXPECT_NEAR(ps.pantographVoltage(k), 27.5e3, 300.0);  // no load: near the no-load voltage
  ps.setLoad(k, 15000, 20e6, true);
  ps.advance(0.0, 0.1);
  const double loaded = ps.pantographVoltage(k);
  EXPECT_LT(loaded, 27.5e3 - 500);
  ps.setLoad(k, 15000, 20e6, false);  // contact lost: no current
  ps.advance(0.1, 0.1);
  EXPECT_GT(ps.pantographVoltage(k), loaded + 500);
  EXPECT_EQ(std::abs(ps.network().pantographCurrent(k)), 0.0);
}

}  // namespace
}  // namespace hstsim::power_supply
