// Aerodynamic loads on the cars (coupling/aero_car) and the characteristic wind curve
// (app/cwc_command): shared/reference/aerodynamics.md §11.2–§11.5.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "app/cwc_command.hpp"
#include "app/runner.hpp"
#include "app/simulation.hpp"
#include "coupling/aero_car/aero_coefficients.hpp"
#include "coupling/aero_car/aero_loads_on_cars.hpp"
#include "hstsim/core/error.hpp"
#include "subsystems/vehicle/flexible_carbody.hpp"
#include "subsystems/vehicle/running_indices.hpp"
#include "subsystems/vehicle/vehicle.hpp"
#include "support/cli_run.hpp"

namespace fs = std::filesystem;
using namespace hstsim;

extern std::atomic<long> hstsim_test_allocations;  // tests/catenary/allocation_counter.cpp

namespace {

const fs::path kCase = fs::path(HSTSIM_SOURCE_DIR) / "cases" / "crosswind" / "cwc_crh380a.yaml";
constexpr double kPi = std::numbers::pi;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("hstsim_aero_car_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}

// A table file in the library format, coefficients from f(psi_deg), psi 0..90 in `step` degrees.
template <class F>
fs::path writeTable(const std::string& name, double step, F f, const std::string& position = "head", double psi_max = 90.0) {
  const fs::path p = scratch(name);
  std::ofstream o(p);
  o << "# position: " << position << "\n# ground: ballast\n# A0: 10\n# d0: 3\n# reference_point: track centre line, top of rail, car middle\n"
    << "# convention: lee\n# source: test\npsi_deg, CFx, CFy, CFz, CMx, CMy, CMz\n";
  o.precision(17);
  for (double d = 0; d <= psi_max + 1e-9; d += step) {
    const coupling::AeroCoefficients c = f(d);
    o << d << ", " << c.cfx << ", " << c.cfy << ", " << c.cfz << ", " << c.cmx << ", " << c.cmy << ", " << c.cmz << "\n";
  }
  return p;
}

// CRH380A-like car of the case: 40 840 + 2·2280 + 4·1901.8 kg (aerodynamics.md §3).
constexpr double kMass = 40840.0 + 2 * 2280.0 + 4 * 1901.8;
constexpr double kRho = 1.225, kA0 = 10.0, kD0 = 3.0, kB0 = 0.75, kG = 9.81;
// U_rel²·C_Mx,lee at ΔQ/Q0 = 0.9 for the rigid car (the sheet's 19 102 m²/s², unrounded).
const double kCritical = 0.9 * kMass * kG * kB0 / (0.5 * kRho * kA0 * kD0);

app::CaseConfig caseWithTable(const fs::path& table, std::vector<std::string> more = {}) {
  more.push_back("aerodynamics.tables.head=" + table.string());
  return app::loadCase(kCase, more);
}

}  // namespace

TEST(AeroCoefficientTable, ReadsTheLibraryFormatAndInterpolatesLinearly) {
  const auto t = coupling::AeroCoefficientTable::read((fs::path(HSTSIM_SOURCE_DIR) / "cases/library/aero/head_ballast.csv").string());
  EXPECT_EQ(t.position(), "head");
  EXPECT_EQ(t.ground(), "ballast");
  EXPECT_DOUBLE_EQ(t.area(), 10.0);
  EXPECT_DOUBLE_EQ(t.length(), 3.0);
  EXPECT_NE(t.source().find("example, not measured"), std::string::npos);
  // Linear between rows 30 and 31: the midpoint is the rows' mean (to the file's 6 decimals).
  const auto a = t.at(30 * kPi / 180), b = t.at(31 * kPi / 180), m = t.at(30.5 * kPi / 180);
  EXPECT_NEAR(m.cmx, 0.5 * (a.cmx + b.cmx), 1e-15);
  EXPECT_NEAR(m.cfz, 0.5 * (a.cfz + b.cfz), 1e-15);
  // The example's head table: C_Mx,lee = 2.5 sin ψ / sin 30° (6 decimals in the file).
  EXPECT_NEAR(coupling::leeRailMomentCoefficient(a, kB0, kD0), 2.5, 2e-6);
}

TEST(AeroCoefficientTable, BadFilesAndYawOutsideTheTableAreInputErrorsWithFileLineColumn) {
  const fs::path p = scratch("bad.csv");
  {
    std::ofstream o(p);
    o << "# position: head\n# ground: ballast\n# A0: 10\n# d0: 3\n# reference_point: R\n# convention: lee\n# source: test\n"
      << "psi_deg, CFx, CFy, CFz, CMx, CMy, CMz\n0, 0, 0, 0, 0, 0, 0\n10, 0, 1, x, 0, 0, 0\n";
  }
  try {
    coupling::AeroCoefficientTable::read(p.string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(p.string() + ":10:"), std::string::npos) << e.what();
  }
  const fs::path q = writeTable("short.csv", 1.0, [](double) { return coupling::AeroCoefficients{}; }, "head", 10.0);
  const auto t = coupling::AeroCoefficientTable::read(q.string());
  try {
    t.at(20 * kPi / 180);
    FAIL();
  } catch (const InputError& e) {
    // The last data row (line 8 + 11 rows = 19) is where the table ends.
    EXPECT_NE(std::string(e.what()).find(q.string() + ":19:1:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("needs psi 20"), std::string::npos) << e.what();
  }
}

// §11.2: the lee-rail identity from a synthetic load with known F_z and M_x: the dimensional
// M_x,lee = M_x + b0 F_z of the loads equals ½ρU²A0d0 C_Mx,lee, for wind from either side.
TEST(AerodynamicLoads, LeeRailIdentityAndMirror) {
  const coupling::AeroCoefficientTable t("synthetic", kA0, kD0, {0.0, 90.0}, {{0.1, 0.2, 0.3, 0.4, 0.5, 0.6}, {1.1, 2.7, 1.9, 3.3, -0.4, 0.8}});
  for (double beta : {60.0, 90.0, 120.0}) {
    wind::MeanWindConfig m;
    m.speed = 30, m.direction = beta;
    const wind::ApparentWind left = wind::apparentWind(83.33, wind::SteadyWind(m).mean(0, 4), 0.0);
    m.direction = 360 - beta;
    const wind::ApparentWind right = wind::apparentWind(83.33, wind::SteadyWind(m).mean(0, 4), 0.0);
    const auto L = coupling::quasiSteadyLoad(t, left, kRho, kB0), R = coupling::quasiSteadyLoad(t, right, kRho, kB0);
    ASSERT_TRUE(L.from_left);
    ASSERT_FALSE(R.from_left);
    const double qd = 0.5 * kRho * L.speed * L.speed * kA0 * kD0;
    // Roll towards the lee side: +M_x for wind from the left (lee −y), −M_x from the right.
    const double mlee_left = L.at_reference[3] + kB0 * L.at_reference[2];
    const double mlee_right = -R.at_reference[3] + kB0 * R.at_reference[2];
    // Round-off of a few products: 1e-12 relative.
    EXPECT_NEAR(mlee_left, qd * L.lee_rail_coefficient, 1e-12 * qd * std::abs(L.lee_rail_coefficient));
    EXPECT_NEAR(L.lee_rail_coefficient, L.c.cmx + 0.25 * L.c.cfz, 1e-15);
    EXPECT_NEAR(mlee_right, mlee_left, 1e-12 * std::abs(mlee_left));
    // Mirror: ψ, U_rel, F_x, F_z, M_y equal; F_y, M_x, M_z opposite; the side force towards the lee.
    EXPECT_NEAR(R.yaw, L.yaw, 1e-14);
    for (int k : {0, 2, 4}) EXPECT_NEAR(R.at_reference[k], L.at_reference[k], 1e-9 * std::abs(L.at_reference[k]));
    for (int k : {1, 3, 5}) EXPECT_NEAR(R.at_reference[k], -L.at_reference[k], 1e-9 * std::abs(L.at_reference[k]));
    EXPECT_LT(L.at_reference[1], 0.0);
  }
}

// §11.3: (F, M_R) at R and (F, M_R + (r_R − r_G) × F) at G give identical accelerations: the car
// model's accelerations under the transferred load equal those under the same load given as
// point forces (F at R split into two halves at R ± 1 m along x, the couple M_R as pairs of
// forces), each moved to G by its own r × f.
TEST(AerodynamicLoads, TransferredLoadGivesTheSameCarbodyAccelerationsAsThePointForces) {
  const app::CaseConfig cfg = app::loadCase(kCase, {});
  app::Simulation sim(cfg, 1);
  sim.initialize();
  const vehicle::Car& car = sim.vehicle()->car(0);
  const auto& d = car.model().description();
  const auto& b = d.bodies[static_cast<std::size_t>(d.carbody)];
  const std::array<double, 6> at_r{1.3e4, -6.9e4, 3.2e4, 2.1e5, -1.4e4, -1.8e4};
  const vehicle::Vec3 rg{b.x0, 0.0, b.height};  // G from the car centre at the rail top (q = 0)
  const vehicle::Vec3 rr{0.0, 0.0, 0.0};
  const std::array<double, 6> g = coupling::transferLoad(at_r, {rr[0] - rg[0], rr[1] - rg[1], rr[2] - rg[2]});
  // The same as point forces.
  std::array<double, 6> pts{};
  auto add = [&](const vehicle::Vec3& p, const vehicle::Vec3& f) {
    const vehicle::Vec3 r{p[0] - rg[0], p[1] - rg[1], p[2] - rg[2]};
    for (int k = 0; k < 3; ++k) pts[static_cast<std::size_t>(k)] += f[static_cast<std::size_t>(k)];
    pts[3] += r[1] * f[2] - r[2] * f[1];
    pts[4] += r[2] * f[0] - r[0] * f[2];
    pts[5] += r[0] * f[1] - r[1] * f[0];
  };
  add({1.0, 0, 0}, {0.5 * at_r[0], 0.5 * at_r[1], 0.5 * at_r[2]});
  add({-1.0, 0, 0}, {0.5 * at_r[0], 0.5 * at_r[1], 0.5 * at_r[2]});
  // Couples: M_x by ±F_z at y = ∓0.5 (M_x = y F_z − z F_y): forces (0,0,−M_x) at y=+0.5... as pairs.
  add({0, 0.5, 0}, {0, 0, at_r[3]});
  add({0, -0.5, 0}, {0, 0, -at_r[3]});
  add({0.5, 0, 0}, {0, 0, -at_r[4]});
  add({-0.5, 0, 0}, {0, 0, at_r[4]});
  add({0.5, 0, 0}, {0, at_r[5], 0});
  add({-0.5, 0, 0}, {0, -at_r[5], 0});
  for (int k = 0; k < 6; ++k) ASSERT_NEAR(pts[static_cast<std::size_t>(k)], g[static_cast<std::size_t>(k)], 1e-9 * 2.1e5) << k;
  const std::size_t nb = static_cast<std::size_t>(car.model().bodyCount());
  std::vector<vehicle::BodyLoad> la(nb), lb(nb);
  for (auto& l : la) l.fill(0.0);
  for (auto& l : lb) l.fill(0.0);
  la[static_cast<std::size_t>(d.carbody)] = g;
  lb[static_cast<std::size_t>(d.carbody)] = pts;
  const auto n = static_cast<std::size_t>(car.model().dofCount());
  std::vector<double> aa(n), ab(n), za(static_cast<std::size_t>(car.model().internalCount()) + 1), zb(za.size());
  car.evaluate(0.0, car.q().data(), car.v().data(), car.internal().data(), la.data(), nullptr, aa.data(), za.data());
  car.evaluate(0.0, car.q().data(), car.v().data(), car.internal().data(), lb.data(), nullptr, ab.data(), zb.data());
  const std::size_t c = 6 * static_cast<std::size_t>(d.carbody);
  double worst = 0;
  for (std::size_t k = c; k < c + 6; ++k) worst = std::max(worst, std::abs(aa[k] - ab[k]) / (std::abs(aa[k]) + 1e-3));
  std::printf("[figure] transferred load vs point forces: carbody accelerations differ by %.1e relative at most\n", worst);
  for (std::size_t k = c; k < c + 6; ++k) {
    EXPECT_NEAR(aa[k], ab[k], 1e-12 * (std::abs(aa[k]) + 1e-3)) << k;
    // The carbody's longitudinal DOF is held at the car's speed (vehicle README): a_x = 0.
    if (k > c) {
      EXPECT_GT(std::abs(aa[k]), 1e-4) << "the load must move the carbody in every other direction (" << k << ")";
    }
  }
}

// §11.4 (rigid): a rigid car on 2n vertical wheel springs at (x_i, ±b0) and lateral supports at
// rail level, under gravity and the transferred aerodynamic load at G, solved as linear statics
// (vertical, roll, pitch; independent of the lee-rail formula): the mean ΔQ/Q0 of its windward
// wheels equals M_x,lee/(m g b0) (CwcEvaluator::rigid) to 1e-9 — the statics are linear and exact,
// only round-off remains (~1e-15 relative). Wind from the left and from the right.
TEST(AerodynamicLoads, RigidCarStaticsGiveTheLeeRailClosedForm) {
  const fs::path table = writeTable("rigid.csv", 1.0, [](double d) {
    const double s = std::sin(d * kPi / 180);
    return coupling::AeroCoefficients{0.2 + 0.1 * s, 4.5 * s, 1.5 * std::pow(s / 0.5, 1.5), 5 * s - 0.375 * std::pow(s / 0.5, 1.5), 0.3 * s, 0.4 * s};
  });
  const app::CaseConfig cfg = caseWithTable(table);
  const app::CwcEvaluator rigid(cfg, {app::CwcMethod::kRigid});
  const auto t = coupling::AeroCoefficientTable::read(table.string());
  const double h = 1.52, xg = 0.0;  // carbody CoG height; the rigid car's CoG is where the loads go
  const double xs[4] = {8.75 + 1.25, 8.75 - 1.25, -8.75 + 1.25, -8.75 - 1.25};
  for (double beta : {90.0, 270.0, 60.0}) {
    wind::MeanWindConfig m;
    m.speed = 25, m.direction = beta;
    const wind::ApparentWind a = wind::apparentWind(97.22, wind::SteadyWind(m).mean(0, 4), 0.0);
    const auto l = coupling::quasiSteadyLoad(t, a, kRho, kB0);
    const auto g = coupling::transferLoad(l.at_reference, {-xg, 0.0, -h});
    // Statics: Q_i = k (−w − y_i φ + x_i θ); Σ Q_i = m g − F_z; Σ y_i Q_i = −M_x; Σ x_i Q_i = M_y
    // (moments about the rail-level origin of all applied loads: M_G + r_G × F).
    const double Mx = g[3] + (0.0 * g[2] - h * g[1]), My = g[4] + (h * g[0] - xg * (g[2] - kMass * kG));
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs(kMass * kG - g[2], -Mx, My);
    const double k = 1e9;
    std::vector<std::array<double, 2>> wheels;
    for (double x : xs)
      for (double y : {kB0, -kB0}) wheels.push_back({x, y});
    for (const auto& [x, y] : wheels) {
      const Eigen::Vector3d c(-k, -k * y, k * x);  // Q_i = c · (w, φ, θ)
      A.row(0) += c;
      A.row(1) += y * c;
      A.row(2) += x * c;
    }
    const Eigen::Vector3d s = A.colPivHouseholderQr().solve(rhs);
    const double q0 = kMass * kG / 8;
    double mean = 0;
    for (const auto& [x, y] : wheels) {
      const double Q = -k * s(0) - k * y * s(1) + k * x * s(2);
      const bool windward = l.from_left ? y > 0 : y < 0;
      if (windward) mean += (q0 - Q) / q0 / 4;
    }
    const double oracle = rigid.rigid(97.22, beta, 25.0);
    EXPECT_NEAR(mean, oracle, 1e-9 * oracle) << "beta " << beta;
    std::printf("[figure] rigid-car statics, beta_w %.0f deg: windward mean dQ/Q0 %.12f, M_x,lee/(m g b0) %.12f (%.1e relative)\n", beta, mean, oracle,
                (mean - oracle) / oracle);
    EXPECT_GT(oracle, 0.3);
  }
}

// §11.4 (suspended): the CRH380A-like car with its suspension, quasi-static under a constant mean
// crosswind (25 m/s from the left at 350 km/h, the load ramped in over 5 s, settled): every
// bogie's mean windward ΔQ/Q0 is at least the rigid car's M_x,lee/(m g b0) — the carbody rolls
// and shifts leewards. A table with side force, lift and rolling moment only (no pitch or yaw
// moment, which would move load between the bogies).
TEST(AerodynamicLoads, SuspendedCarUnloadsAtLeastAsMuchAsTheRigidCar) {
  const fs::path table = writeTable("suspended.csv", 1.0, [](double d) {
    const double s = std::sin(d * kPi / 180);
    return coupling::AeroCoefficients{0.0, 4.5 * s, 1.5 * std::pow(s / 0.5, 1.5), 5 * s - 0.375 * std::pow(s / 0.5, 1.5), 0.0, 0.0};
  });
  const app::CaseConfig cfg = caseWithTable(table);
  app::CwcSettings s;
  s.method = app::CwcMethod::kQuasiStatic;
  const app::CwcEvaluator e(cfg, s);
  const double rigid = e.rigid(97.2222222222222, 90.0, 25.0);
  const double suspended = e(97.2222222222222, 90.0, 25.0);
  EXPECT_GE(suspended, rigid);
  // Settled: the two halves of the 1 s window agree within 1 % (measured 0.2 %).
  EXPECT_LT(e.lastSettledChange(), 0.01);
  // And not absurdly above it (the sheet: suspension lowers U_c by ~10–20 %; ΔQ ∝ U_rel²).
  EXPECT_LT(suspended, 1.3 * rigid);
  std::printf("[figure] quasi-static 25 m/s from the left, 350 km/h: rigid %.5f, suspended %.5f (+%.1f %%), settled change %.2e\n", rigid, suspended, 100 * (suspended / rigid - 1), e.lastSettledChange());
}

TEST(Cwc, BisectionFindsTheRootToTheToleranceAndChecksTheBracket) {
  const auto f = [](double u) { return u * u / 1000.0; };
  const app::CwcBisection b = app::characteristicWindSpeed(f, 0.9, 1.0, 100.0, 0.1);
  EXPECT_LE(b.hi - b.lo, 0.1);
  EXPECT_NEAR(b.wind_speed, std::sqrt(900.0), 0.05);
  // A bracket too low is widened; a criterion never reached gives no value and says why.
  EXPECT_NEAR(app::characteristicWindSpeed(f, 0.9, 1.0, 5.0, 0.1).wind_speed, 30.0, 0.05);
  const app::CwcBisection none = app::characteristicWindSpeed([](double) { return 0.1; }, 0.9, 1.0, 2.0, 0.1);
  EXPECT_TRUE(std::isnan(none.wind_speed));
  EXPECT_FALSE(none.note.empty());
}

// §11.5: the rigid-car CWC against the closed forms. Constant C: U_rel,c² = a/C, U_c = √(U_rel,c² − v²)
// at β_w = 90°. Sine law C = C30 sin ψ / sin 30°: U_c² = [−v² + √(v⁴ + 4 a'²)]/2, a' = a/(2 C30),
// and the sheet's table (C30 = 2.5): 50.765, 45.896, 41.114, 36.756 m/s at 200–350 km/h. The
// bisection stops at a bracket ≤ 0.1 m/s around the root, its midpoint within 0.05 m/s; the table's
// ψ step (0.25°) puts the linear interpolation of sin ψ within 3e-6 relative (≈ 1e-4 m/s).
TEST(Cwc, RigidCarCurveReproducesTheClosedFormsAndDecreasesWithSpeed) {
  const fs::path constant = writeTable("constant.csv", 0.25, [](double) { return coupling::AeroCoefficients{0, 0, 0, 2.0, 0, 0}; });
  const fs::path sine = writeTable("sine.csv", 0.25, [](double d) { return coupling::AeroCoefficients{0, 0, 0, 2.5 * std::sin(d * kPi / 180) / 0.5, 0, 0}; });
  const app::CwcEvaluator ec(caseWithTable(constant), {app::CwcMethod::kRigid});
  const app::CwcEvaluator es(caseWithTable(sine), {app::CwcMethod::kRigid});
  const double sheet[4] = {50.765, 45.896, 41.114, 36.756};
  double previous = 1e9;
  for (int i = 0; i < 4; ++i) {
    const double v = (200.0 + 50.0 * i) / 3.6;
    const double urel2 = kCritical / 2.0;
    if (urel2 > v * v) {
      const app::CwcBisection b = ec.point(v, 90.0);
      EXPECT_NEAR(b.wind_speed, std::sqrt(urel2 - v * v), 0.05) << v;
      std::printf("[figure] constant-C CWC %.0f km/h: U_c %.4f m/s (closed form %.4f)\n", v * 3.6, b.wind_speed, std::sqrt(urel2 - v * v));
    }
    const double ap = kCritical / (2 * 2.5);
    const double exact = std::sqrt((-v * v + std::sqrt(std::pow(v, 4) + 4 * ap * ap)) / 2);
    const app::CwcBisection b = es.point(v, 90.0);
    EXPECT_NEAR(b.wind_speed, exact, 0.05) << v;
    EXPECT_NEAR(b.wind_speed, sheet[i], 0.05 + 0.001) << v;
    std::printf("[figure] sine-law CWC %.0f km/h: U_c %.4f m/s (closed form %.4f, sheet %.3f), %d evaluations\n", v * 3.6, b.wind_speed, exact, sheet[i],
                b.evaluations);
    EXPECT_LT(b.wind_speed, previous);
    previous = b.wind_speed;
  }
}

TEST(Cwc, CrosswindCriterionIsTheWindwardMeanPerBogie) {
  // Two bogies of two wheelsets; left wheels unloaded (wind from the left).
  std::vector<std::vector<double>> u = {{0.5, 0.6}, {-0.5, -0.6}, {0.7, 0.8}, {-0.7, -0.8}, {0.1, 0.2}, {-0.1, -0.2}, {0.3, 0.9}, {-0.3, -0.9}};
  const auto c = vehicle::crosswindUnloading(u);
  ASSERT_EQ(c.gear_max.size(), 2u);
  EXPECT_DOUBLE_EQ(c.gear_max[0], 0.7);
  EXPECT_DOUBLE_EQ(c.gear_max[1], 0.55);
  EXPECT_EQ(c.gear, 0u);
  EXPECT_EQ(c.sample, 1u);
  // Mirrored (wind from the right): the same values.
  for (std::size_t w = 0; w < u.size(); w += 2) std::swap(u[w], u[w + 1]);
  EXPECT_DOUBLE_EQ(vehicle::crosswindUnloading(u).max, 0.7);
}

namespace {
// A crosswind of U from the left that starts at t1 (a step), uniform along the line.
class StepWind final : public wind::WindField {
 public:
  StepWind(double u, double t1) : u_(u), t1_(t1) {}
  wind::AirVelocity velocity(double t, double, double) const override { return {0.0, t >= t1_ ? -u_ : 0.0, 0.0}; }
  wind::AirVelocity mean(double, double) const override { return {0.0, 0.0, 0.0}; }
  std::vector<std::pair<std::string, std::string>> describe() const override { return {}; }

 private:
  double u_, t1_;
};
}  // namespace

// The admittance option: the relative air velocity low-passed with τ = L/U_rel, discretised
// exactly. After a step crosswind U at t1 the filtered cross component is
// −U (1 − exp(−(t − t_s) U_rel/L)) at every exchange (U_rel = √(V² + U²), constant after the step;
// each exchange's sample is held over the interval before it, so the step counts from the exchange
// before the first one that sees it, t_s),
// so ψ = atan2(|w_y|, V) and the side force follow it; the unfiltered coupling sees the step at
// once. Exact discretisation: only round-off (1e-12) separates them.
TEST(AerodynamicLoads, AdmittanceFilterFollowsTheFirstOrderStepResponse) {
  const app::CaseConfig cfg = app::loadCase(kCase, {});
  app::Simulation sim(cfg, 1);
  sim.initialize();
  // The coupling writes the car's attached load: the test owns the simulation, nothing advances.
  vehicle::Car& car = const_cast<vehicle::Car&>(sim.vehicle()->car(0));
  const auto table = coupling::AeroCoefficientTable::read((fs::path(HSTSIM_SOURCE_DIR) / "cases/library/aero/head_ballast.csv").string());
  coupling::AerodynamicsConfig ac = *cfg.aerodynamics;
  ac.ramp = 0.0;
  ac.aerodynamic_damping = false;
  ac.admittance = true;
  const double L = 25.0, U = 20.0, V = car.speedAt(0.0), t1 = 0.0105, dt = 1e-3;
  const StepWind wind(U, t1);
  coupling::AerodynamicLoadsOnCars filtered("aero", ac, wind, *sim.vehicle(), {&car}, {&table}, {L}, 0.0);
  double worst = 0;
  for (int k = 0; k <= 200; ++k) {
    const double t = k * dt;
    filtered.exchange(t);
    // The first exchange after t1 is k = 11: t_s = 10 dt.
    const double wy = k >= 11 ? -U * (1.0 - std::exp(-(k - 10) * dt * std::hypot(V, U) / L)) : 0.0;
    const double psi = std::atan2(std::abs(wy), V);
    worst = std::max(worst, std::abs(filtered.load(0).yaw - psi));
    ASSERT_NEAR(filtered.load(0).yaw, psi, 1e-12) << t;
  }
  // τ = L/U_rel ≈ 0.25 s: after 0.19 s the filtered yaw is about half the step's.
  const double full = std::atan2(U, V);
  EXPECT_GT(filtered.load(0).yaw, 0.4 * full);
  EXPECT_LT(filtered.load(0).yaw, 0.7 * full);
  std::printf("[figure] admittance step response: filtered yaw within %.1e rad of the exponential; %.3f of the step after %.3f s (tau %.3f s)\n", worst,
              filtered.load(0).yaw / full, 0.2 - t1, L / std::hypot(V, U));
}

// ---- The line load on a flexible carbody's modes (coupling/aero_car README, "Flexible carbody").

namespace {

const fs::path kFlexCase = fs::path(HSTSIM_SOURCE_DIR) / "cases" / "crosswind" / "crosswind_flexible_car_350kmh.yaml";

// The case's car, writable: the vehicle component of the simulation's scheduler.
vehicle::Vehicle& vehicleOf(app::Simulation& sim) {
  for (Component* c : sim.scheduler().components())
    if (auto* v = dynamic_cast<vehicle::Vehicle*>(c)) return *v;
  throw std::logic_error("the case has no vehicle");
}

int slotOf(const vehicle::Car& car, const std::string& owner) {
  for (std::size_t s = 0; s < car.attachedSlotCount(); ++s)
    if (car.attachedSlotName(static_cast<int>(s)) == owner) return static_cast<int>(s);
  return -1;
}

vehicle::Vec3 cross(const vehicle::Vec3& a, const vehicle::Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

}  // namespace

// Closed form: a synthetic modal file whose shapes on the line through R (top of rail, centre
// line) are linear in x, Φ_y = α_y + β_y x, Φ_z = α_z + β_z x, Ψ_x = α_r + β_r x, given at points
// off the line (displacements u_P = u_line + Ψ × (r_P − r_line), the beam kinematics the coupling
// inverts), plus a point without rotations and one farther from the line at the same x, both
// with shapes that are not the beam's (they must not be used). The interpolation is exact for a
// linear shape, also in the extrapolated overhangs, so the weights equal the closed form
// (1/L)∫_a^b (α + βx) dx = α + β (a + b)/2 to round-off (1e-13: ~10 terms of O(1)).
TEST(AerodynamicLoads, ModalLineWeightsOfLinearShapesEqualTheClosedForm) {
  const double h = 1.5;                            // CoG above the rail top
  const double a = -12.5 - 0.2, b = 12.5 - 0.2;    // the car's length, CoG 0.2 m ahead of the middle
  struct P {
    std::string name;
    vehicle::Vec3 r;  // car coordinates (z above the rail top)
    bool beam;        // shape from the beam kinematics (else nonsense)
    bool rotation;
  };
  const std::vector<P> pts = {{"end_rear", {-12.0, 0.4, 2.0}, true, true},  {"a", {-6.0, -1.0, 0.5}, true, true},
                              {"near", {0.0, 0.0, 0.2}, true, true},        {"far", {0.0005, 1.5, 3.0}, false, true},
                              {"norot", {3.0, 0.0, 0.0}, false, false},     {"c", {5.0, 0.7, 1.1}, true, true},
                              {"end_front", {12.0, -0.3, 2.5}, true, true}};
  const double coef[2][6] = {{0.1, 0.02, -0.6, 0.05, 0.01, -0.03}, {-0.2, 0.07, 0.3, -0.01, 0.9, 0.08}};  // α_y β_y α_z β_z α_r β_r
  vehicle::FlexibleCarbodyConfig fc;
  fc.name = "synthetic";
  for (const P& p : pts) fc.points.push_back({p.name, {p.r[0], p.r[1], p.r[2]}, false});
  for (int k = 0; k < 2; ++k) {
    vehicle::CarbodyModeConfig m;
    m.name = "mode_" + std::to_string(k);
    for (const P& p : pts) {
      const double* c = coef[k];
      const double x = p.r[0];
      const vehicle::Vec3 rot{c[4] + c[5] * x, 0.3, -0.2};  // ry, rz arbitrary: they do not move the line's y and z
      const vehicle::Vec3 line{0.0, c[0] + c[1] * x, c[2] + c[3] * x};
      const vehicle::Vec3 d = cross(rot, {0.0, p.r[1], p.r[2]});  // r_P − r_line = (0, y, z − 0)
      vehicle::ModeShapeConfig s;
      s.point = p.name;
      s.displacement = p.beam ? std::vector<double>{line[0] + d[0], line[1] + d[1], line[2] + d[2]} : std::vector<double>{5.0, -7.0, 9.0};
      if (p.rotation) s.rotation = p.beam ? std::vector<double>{rot[0], rot[1], rot[2]} : std::vector<double>{3.0, 1.0, 2.0};
      m.shape.push_back(s);
    }
    fc.modes.push_back(m);
  }
  ASSERT_EQ(fc.consistencyError(), "");
  const vehicle::FlexibleCarbody flex = vehicle::placeFlexibleCarbody(fc, h);
  const coupling::ModalLineWeights w = coupling::modalLineWeights(flex, a, b, -h, "test");
  const std::vector<int> stations{0, 1, 2, 5, 6};  // "far" (same x as "near", farther from the line) and "norot" left out
  EXPECT_EQ(w.stations, stations);
  ASSERT_EQ(w.weights.size(), 6u);
  for (int k = 0; k < 2; ++k)
    for (int c = 0; c < 3; ++c) {
      const double exact = coef[k][2 * c] + coef[k][2 * c + 1] * 0.5 * (a + b);
      EXPECT_NEAR(w.weights[static_cast<std::size_t>(3 * k + c)], exact, 1e-13) << "mode " << k << " component " << c;
    }
  // Fewer than two points with rotations along the length: refused, naming the car.
  try {
    coupling::modalLineWeights(flex, 11.0, 20.0, -h, "vehicle/car_1");
    ADD_FAILURE() << "one point along [11, 20] m must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("car vehicle/car_1: its flexible carbody's modal file has 1 point(s) with rotations"), std::string::npos) << e.what();
  }
}

// The case's flexible CRH380A carbody under the crosswind (ramp off, t0): (i) the stations are the
// modal file's points nearest the line through R at each x (listed); (ii) the weights equal an
// independent quadrature — this test's own transfer to the line (u + Ψ × d), its own natural
// cubic spline (the full linear system solved densely by Eigen, not the coupling's tridiagonal
// sweep; linear beyond the end points) and composite Simpson on 100 000 panels: exact on panels
// inside a spline piece, and on the 8 panels straddling a knot the error is ~|ΔS'''| h⁴ ≈ 1e-14:
// tolerance 1e-10 (round-off of 1e5 terms); (iii) the coupling's modal slot holds
// F_y W_y + F_z W_z + M_x W_x with the loads about R (q = 0 at t0: carbody axes = track axes) to
// the same tolerance per unit load; (iv) the file's modes are a uniform free-free beam's, for which
// the exact ∫Φ dx is 0 (mean-axis orthogonality with a uniform mass): the interpolated shape's
// mean stays below 2 % of its mean |Φ| (the spline's error between the file's stations; a linear
// interpolation gives 21 %).
TEST(AerodynamicLoads, FlexibleCarbodyModalForcesEqualAnIndependentQuadratureOfTheLineLoad) {
  const app::CaseConfig cfg = app::loadCase(kFlexCase, {"aerodynamics.ramp=0", "simulation.duration=0.01"});
  app::Simulation sim(cfg, 1);
  sim.initialize();
  vehicle::Vehicle& veh = vehicleOf(sim);
  vehicle::Car& car = veh.car(0);
  const double t0 = cfg.simulation.start_time, L = cfg.vehicle->car.carbody_length;
  std::vector<std::unique_ptr<coupling::AeroCoefficientTable>> tables;
  auto aero = coupling::makeAerodynamicLoadsOnCars(*cfg.aerodynamics, *sim.windField(), veh, {&car}, {L}, t0, tables);
  aero->exchange(t0);
  const auto& d = car.model().description();
  const vehicle::FlexibleCarbody& flex = *d.flexible;
  const auto& body = d.bodies[static_cast<std::size_t>(d.carbody)];
  const coupling::ModalLineWeights& w = aero->modalWeights(0);
  std::vector<std::string> names;
  for (int j : w.stations) names.push_back(flex.point_names[static_cast<std::size_t>(j)]);
  const std::vector<std::string> expected{"end_damper_rear_left", "coupler_rear",         "lateral_damper_rear", "anti_roll_bar_rear",    "floor_centre",
                                          "anti_roll_bar_front",  "lateral_damper_front", "coupler_front",       "end_damper_front_left"};
  EXPECT_EQ(names, expected);
  const int nm = flex.modeCount();
  const double zl = -body.height, a = -0.5 * L - body.x0, b = 0.5 * L - body.x0;
  const std::size_t ns = w.stations.size();
  const int n = 100000;
  std::vector<double> simpson(3 * static_cast<std::size_t>(nm)), mean_abs(simpson.size());
  for (int k = 0; k < nm; ++k) {
    std::vector<double> xs(ns);
    std::vector<vehicle::Vec3> line(ns);
    for (std::size_t s = 0; s < ns; ++s) {
      const auto j = static_cast<std::size_t>(w.stations[s]);
      const vehicle::Vec3& p = flex.position[j];
      const vehicle::Vec3& u = flex.displacement[j * static_cast<std::size_t>(nm) + static_cast<std::size_t>(k)];
      const vehicle::Vec3& r = flex.rotation[j * static_cast<std::size_t>(nm) + static_cast<std::size_t>(k)];
      const vehicle::Vec3 t = cross(r, {0.0, -p[1], zl - p[2]});
      xs[s] = p[0];
      line[s] = {u[1] + t[1], u[2] + t[2], r[0]};
    }
    for (int c = 0; c < 3; ++c) {
      // Natural spline: M_0 = M_{n−1} = 0 and the interior continuity rows, solved as one system.
      const auto N = static_cast<Eigen::Index>(ns);
      Eigen::MatrixXd A = Eigen::MatrixXd::Zero(N, N);
      Eigen::VectorXd rhs = Eigen::VectorXd::Zero(N);
      A(0, 0) = A(N - 1, N - 1) = 1.0;
      for (Eigen::Index i = 1; i + 1 < N; ++i) {
        const double h0 = xs[static_cast<std::size_t>(i)] - xs[static_cast<std::size_t>(i - 1)], h1 = xs[static_cast<std::size_t>(i + 1)] - xs[static_cast<std::size_t>(i)];
        A(i, i - 1) = h0, A(i, i) = 2 * (h0 + h1), A(i, i + 1) = h1;
        rhs(i) = 6 * ((line[static_cast<std::size_t>(i + 1)][c] - line[static_cast<std::size_t>(i)][c]) / h1 -
                      (line[static_cast<std::size_t>(i)][c] - line[static_cast<std::size_t>(i - 1)][c]) / h0);
      }
      const Eigen::VectorXd M = A.fullPivLu().solve(rhs);
      auto piece = [&](std::size_t s, double x) {
        const double h = xs[s + 1] - xs[s], t = (x - xs[s]) / h, u = 1 - t;
        return u * line[s][c] + t * line[s + 1][c] + h * h / 6 * ((u * u * u - u) * M(static_cast<Eigen::Index>(s)) + (t * t * t - t) * M(static_cast<Eigen::Index>(s + 1)));
      };
      auto shape = [&](double x) {
        const double e = 1e-6;  // the end slopes by a central difference of the end pieces' cubics (exact to ~e²·S''' ≈ 1e-13)
        if (x < xs[0]) return line[0][c] + (x - xs[0]) * (piece(0, xs[0] + e) - piece(0, xs[0] - e)) / (2 * e);
        if (x > xs[ns - 1]) return line[ns - 1][c] + (x - xs[ns - 1]) * (piece(ns - 2, xs[ns - 1] + e) - piece(ns - 2, xs[ns - 1] - e)) / (2 * e);
        std::size_t s = 0;
        while (s + 2 < ns && x > xs[s + 1]) ++s;
        return piece(s, x);
      };
      const double hh = (b - a) / n;
      double sum = shape(a) + shape(b), sum_abs = std::abs(shape(a)) + std::abs(shape(b));
      for (int i = 1; i < n; ++i) {
        const double v = shape(a + i * hh);
        sum += (i % 2 ? 4.0 : 2.0) * v;
        sum_abs += (i % 2 ? 4.0 : 2.0) * std::abs(v);
      }
      simpson[static_cast<std::size_t>(3 * k + c)] = sum * hh / 3.0 / (b - a);
      mean_abs[static_cast<std::size_t>(3 * k + c)] = sum_abs * hh / 3.0 / (b - a);
    }
  }
  for (std::size_t i = 0; i < simpson.size(); ++i) {
    EXPECT_NEAR(w.weights[i], simpson[i], 1e-10) << i;
    EXPECT_LE(std::abs(simpson[i]), 0.02 * mean_abs[i] + 1e-12) << i;  // + round-off for the components a mode does not have
  }
  // The exchange allocates nothing (per-step path): ten more exchanges, counted.
  const long before = hstsim_test_allocations.load();
  for (int i = 1; i <= 10; ++i) aero->exchange(t0 + 1e-3 * i);
  EXPECT_EQ(hstsim_test_allocations.load() - before, 0) << "heap allocations in AerodynamicLoadsOnCars::exchange";
  aero->exchange(t0);
  const auto& R = aero->load(0).at_reference;
  const int slot = slotOf(car, "aerodynamics");
  ASSERT_GE(slot, 0);
  const auto& modal = static_cast<const vehicle::Car&>(car).attachedModalLoad(slot);
  ASSERT_EQ(modal.size(), static_cast<std::size_t>(nm));
  const double scale = std::abs(R[1]) + std::abs(R[2]) + std::abs(R[3]);
  EXPECT_GT(std::abs(R[1]), 1e4) << "20 m/s from the left at 350 km/h: a side force of tens of kN";
  for (int k = 0; k < nm; ++k) {
    const auto s = static_cast<std::size_t>(3 * k);
    const double q = R[1] * simpson[s] + R[2] * simpson[s + 1] + R[3] * simpson[s + 2];
    EXPECT_NEAR(modal[static_cast<std::size_t>(k)], q, 1e-10 * scale) << flex.mode_names[static_cast<std::size_t>(k)];
    std::printf("[figure] %s: weights (W_y, W_z, W_roll) = (%.4e, %.4e, %.4e) 1/m, mean |shape| (%.4f, %.4f, %.4f); Q = %.3f N (F_y %.0f N, F_z %.0f N, M_x %.0f N m), quadrature %.3f N\n",
                flex.mode_names[static_cast<std::size_t>(k)].c_str(), w.weights[s], w.weights[s + 1], w.weights[s + 2], mean_abs[s], mean_abs[s + 1], mean_abs[s + 2],
                modal[static_cast<std::size_t>(k)], R[1], R[2], R[3], q);
  }
}

// The rigid part is unchanged by the flexible carbody (mean-axis frame): at t0 under the same
// crosswind, the accelerations of every rigid DOF of the flexible car equal the rigid car's (the
// same case without the modal file) to 1e-12 relative (the same sums in the same order but for
// the modal terms, which are zero at η = 0: round-off only); and the load moves each modal
// coordinate by η̈_k = Q_k / m_k (the loaded minus the unloaded evaluation, η = η̇ = 0).
TEST(AerodynamicLoads, FlexibleCarbodyKeepsTheRigidCarsAccelerationsAndLoadsTheModes) {
  std::string text = hstsim::test::slurp(kFlexCase.string());
  const std::string flex_lines = "    flexible_carbody:\n      include: ../library/carbody_crh380a_modes.yaml\n";
  const std::size_t at = text.find(flex_lines);
  ASSERT_NE(at, std::string::npos);
  text.erase(at, flex_lines.size());
  const std::string lib = (fs::path(HSTSIM_SOURCE_DIR) / "cases" / "library").string() + "/";
  for (std::size_t p; (p = text.find("../library/")) != std::string::npos;) text.replace(p, 11, lib);
  const fs::path rigid_file = scratch("crosswind_rigid_car.yaml");
  std::ofstream(rigid_file) << text;
  const std::vector<std::string> set{"aerodynamics.ramp=0", "simulation.duration=0.01"};
  struct Run {
    app::CaseConfig cfg;
    std::unique_ptr<app::Simulation> sim;
    std::unique_ptr<coupling::AerodynamicLoadsOnCars> aero;
    std::vector<std::unique_ptr<coupling::AeroCoefficientTable>> tables;
    std::vector<double> a;
  };
  auto run = [&](const fs::path& file) {
    auto r = std::make_unique<Run>();
    r->cfg = app::loadCase(file, set);
    r->sim = std::make_unique<app::Simulation>(r->cfg, 1);
    r->sim->initialize();
    vehicle::Vehicle& veh = vehicleOf(*r->sim);
    vehicle::Car& car = veh.car(0);
    const double t0 = r->cfg.simulation.start_time;
    r->aero = coupling::makeAerodynamicLoadsOnCars(*r->cfg.aerodynamics, *r->sim->windField(), veh, {&car}, {r->cfg.vehicle->car.carbody_length}, t0, r->tables);
    r->aero->exchange(t0);
    r->a.assign(static_cast<std::size_t>(car.model().dofCount()), 0.0);
    std::vector<double> z(static_cast<std::size_t>(car.model().internalCount()) + 1);
    car.evaluate(t0, car.q().data(), car.v().data(), car.internal().data(), nullptr, nullptr, r->a.data(), z.data());
    return r;
  };
  const auto rigid = run(rigid_file);
  const auto flexible = run(kFlexCase);
  const vehicle::Car& rc = vehicleOf(*rigid->sim).car(0);
  vehicle::Car& fcar = vehicleOf(*flexible->sim).car(0);
  const int nb = rc.model().bodyCount();
  ASSERT_EQ(fcar.model().bodyCount(), nb);
  const int nm = fcar.model().modeCount();
  ASSERT_EQ(nm, 3);
  ASSERT_EQ(flexible->a.size(), rigid->a.size() + static_cast<std::size_t>(nm));
  double worst = 0;
  for (std::size_t k = 0; k < 6 * static_cast<std::size_t>(nb); ++k) {
    const double ref = rigid->a[k];
    worst = std::max(worst, std::abs(flexible->a[k] - ref) / (std::abs(ref) + 1e-3));
    EXPECT_NEAR(flexible->a[k], ref, 1e-12 * (std::abs(ref) + 1e-3)) << "rigid DOF " << k;
  }
  // The load does reach the carbody's rigid DOFs (lateral, roll): the comparison is not of zeros.
  const std::size_t cb = 6 * static_cast<std::size_t>(rc.model().description().carbody);
  EXPECT_GT(std::abs(rigid->a[cb + 1]), 1e-3);
  std::printf("[figure] flexible vs rigid carbody under the crosswind at t0: rigid-DOF accelerations differ by %.1e relative at most\n", worst);
  // Unloaded: the aerodynamic slot emptied, the same evaluation.
  const int slot = slotOf(fcar, "aerodynamics");
  ASSERT_GE(slot, 0);
  const std::vector<double> q(fcar.attachedModalLoad(slot).begin(), fcar.attachedModalLoad(slot).end());
  for (auto& l : fcar.attachedLoad(slot)) l.fill(0.0);
  for (double& m : fcar.attachedModalLoad(slot)) m = 0.0;
  std::vector<double> a0(flexible->a.size()), z(static_cast<std::size_t>(fcar.model().internalCount()) + 1);
  const double t0 = flexible->cfg.simulation.start_time;
  fcar.evaluate(t0, fcar.q().data(), fcar.v().data(), fcar.internal().data(), nullptr, nullptr, a0.data(), z.data());
  const auto& mm = fcar.model().description().flexible->modal_mass;
  for (int k = 0; k < nm; ++k) {
    const std::size_t i = 6 * static_cast<std::size_t>(nb) + static_cast<std::size_t>(k);
    const double expected = q[static_cast<std::size_t>(k)] / mm[static_cast<std::size_t>(k)];
    // Round-off of the unloaded modal balance (static suspension forces ~1e5 N · Φ ~ 1 over m_k ~ 1e4 kg: ~10 m/s², 1e-15 relative).
    EXPECT_NEAR(flexible->a[i] - a0[i], expected, 1e-12) << k;
    std::printf("[figure] mode %d: d(eta_dd) = %.6e, Q_k/m_k = %.6e\n", k, flexible->a[i] - a0[i], expected);
  }
}
