// Hertz normal contact: elliptic integrals, circular closed form, elliptic cases against an
// independent calculation (quadrature) and Timoshenko's tabulated coefficients, Zhai's spring.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <tuple>

#include "coupling/wheel_rail/hertz.hpp"

namespace wr = hstsim::wheel_rail;
using std::numbers::pi;

namespace {

// Independent K(m), E(m): midpoint rule on [0, π/2]. The integrands are smooth, even and
// π-periodic, so the rule converges geometrically; 4000 points give ~1e-15 for m ≤ 0.99.
wr::EllipticIntegrals quadratureKE(double m) {
  const int n = 4000;
  const double h = pi / 2 / n;
  double k = 0, e = 0;
  for (int i = 0; i < n; ++i) {
    const double s = 1 - m * std::pow(std::sin((i + 0.5) * h), 2);
    k += h / std::sqrt(s);
    e += h * std::sqrt(s);
  }
  return {k, e};
}

// Independent Hertz solution (Johnson, Contact Mechanics §4.2) for A ≤ B: bisection on m of
// B/A = (E/(1 − m) − K)/(K − E), then a³ = 3N(K − E)/(2π E* A m), b = a√(1 − m), δ = 3NK/(2π E* a).
struct Reference {
  double a, b, delta;
};
Reference referenceHertz(double A, double B, double n, double e_star) {
  double lo = 0, hi = 1 - 1e-12;
  for (int it = 0; it < 100; ++it) {
    const double m = 0.5 * (lo + hi);
    const auto [k, e] = quadratureKE(m);
    ((e / (1 - m) - k) / (k - e) > B / A ? hi : lo) = m;
  }
  const double m = 0.5 * (lo + hi);
  const auto [k, e] = quadratureKE(m);
  const double a = std::cbrt(3 * n * (k - e) / (2 * pi * e_star * A * m));
  return {a, a * std::sqrt(1 - m), 3 * n * k / (2 * pi * e_star * a)};
}

}  // namespace

TEST(EllipticIntegrals, KnownValues) {
  const auto z = wr::completeEllipticIntegrals(0.0);
  EXPECT_DOUBLE_EQ(z.K, pi / 2);  // AGM of (1, 1) is exact
  EXPECT_DOUBLE_EQ(z.E, pi / 2);
  const auto h = wr::completeEllipticIntegrals(0.5);
  EXPECT_NEAR(h.K, 1.854074677, 1e-9);  // reference values are given to 10 digits
  EXPECT_NEAR(h.E, 1.350643881, 1e-9);
}

TEST(EllipticIntegrals, LegendreRelationAndQuadrature) {
  // E(m)K(1−m) + E(1−m)K(m) − K(m)K(1−m) = π/2 holds exactly; 1e-13 allows a few ulps per term.
  for (double m : {1e-6, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99, 0.999999}) {
    const auto p = wr::completeEllipticIntegrals(m), q = wr::completeEllipticIntegrals(1 - m);
    EXPECT_NEAR(p.E * q.K + q.E * p.K - p.K * q.K, pi / 2, 1e-13) << "m = " << m;
  }
  for (double m : {0.2, 0.6, 0.95}) {  // the quadrature reference converges to ~1e-14 here
    const auto p = wr::completeEllipticIntegrals(m), r = quadratureKE(m);
    EXPECT_NEAR(p.K, r.K, 1e-12);
    EXPECT_NEAR(p.E, r.E, 1e-12);
  }
  EXPECT_THROW(wr::completeEllipticIntegrals(1.0), std::invalid_argument);
  EXPECT_THROW(wr::completeEllipticIntegrals(-0.1), std::invalid_argument);
}

TEST(Hertz, CircularClosedForm) {
  // Sphere of radius R on a plane: A = B = 1/(2R), effective radius R.
  const double r = 0.46, n = 70e3;
  const wr::Material mat;
  const wr::HertzContact hertz({1 / r, 1 / r, 0, 0}, mat);
  const auto p = hertz.fromForce(n);
  const double a = std::cbrt(3 * n * r / (4 * mat.contactModulus()));
  // The eccentricity solve is skipped for A = B, so only rounding separates the two: 1e-12.
  EXPECT_EQ(hertz.eccentricity(), 0.0);
  EXPECT_NEAR(p.a / a, 1, 1e-12);
  EXPECT_NEAR(p.b / a, 1, 1e-12);
  EXPECT_NEAR(p.penetration / (a * a / r), 1, 1e-12);
  EXPECT_NEAR(p.max_pressure / (3 * n / (2 * pi * a * a)), 1, 1e-12);
  // Continuity into the elliptic branch: a curvature ratio of 1 + 1e-9 gives m ≈ 4/3·1e-9, so
  // a, b and δ move by O(1e-9); 1e-8 is the bound.
  const wr::HertzContact near({1 / r, 1 / r * (1 + 1e-9), 0, 0}, mat);
  EXPECT_NEAR(near.fromForce(n).a / a, 1, 1e-8);
  EXPECT_NEAR(near.fromForce(n).b / a, 1, 1e-8);
  EXPECT_NEAR(near.fromForce(n).penetration / p.penetration, 1, 1e-8);
}

TEST(Hertz, EllipticAgainstIndependentCalculation) {
  const wr::Material mat;
  const double n = 70e3;
  // Wheel R 0.46 m on a conical tread against rail heads R 300 mm (crown) and R 13 mm (gauge corner).
  for (double rail_r : {0.3, 0.08, 0.013}) {
    const wr::HertzContact h({1 / 0.46, 0, 0, 1 / rail_r}, mat);
    const auto p = h.fromForce(n);
    const auto ref = referenceHertz(h.curvatureSumA(), h.curvatureSumB(), n, mat.contactModulus());
    // The reference's bisection and quadrature are good to ~1e-12; 1e-9 leaves margin.
    EXPECT_NEAR(p.a / ref.a, 1, 1e-9) << rail_r;
    EXPECT_NEAR(p.b / ref.b, 1, 1e-9) << rail_r;
    EXPECT_NEAR(p.penetration / ref.delta, 1, 1e-9) << rail_r;
    EXPECT_NEAR(p.max_pressure, 3 * n / (2 * pi * ref.a * ref.b), 1e-9 * p.max_pressure);
    EXPECT_GT(p.a, p.b);  // the smaller curvature sum (rolling) carries the larger semi-axis
    std::printf("Hertz R_w 0.46 m / R_r %.3f m, N 70 kN: a %.3f mm, b %.3f mm, delta %.4f mm, p0 %.0f MPa\n", rail_r,
                p.a * 1e3, p.b * 1e3, p.penetration * 1e3, p.max_pressure * 1e-6);
  }
}

TEST(Hertz, TimoshenkoCoefficients) {
  // Timoshenko & Goodier, Theory of Elasticity §140: a = m·∛(3N/(4E*(A + B))), b = n·∛(…),
  // cos θ = (B − A)/(A + B). θ = 60°: m = 1.486, n = 0.717; θ = 30°: m = 2.731, n = 0.493.
  // The table has 4 figures, so ±0.0005 rounding: 0.15 % covers the worst (n = 0.493).
  const wr::Material mat;
  const double n = 1e4;
  for (auto [theta_deg, tm, tn] : {std::tuple{60.0, 1.486, 0.717}, std::tuple{30.0, 2.731, 0.493}}) {
    const double c = std::cos(theta_deg * pi / 180), A = 1.0, B = A * (1 + c) / (1 - c);
    const wr::HertzContact h({2 * A, 2 * B, 0, 0}, mat);
    const auto p = h.fromForce(n);
    const double scale = std::cbrt(3 * n / (4 * mat.contactModulus() * (A + B)));
    EXPECT_NEAR(p.a / scale / tm, 1, 1.5e-3) << theta_deg;
    EXPECT_NEAR(p.b / scale / tn, 1, 1.5e-3) << theta_deg;
  }
}

TEST(Hertz, SwappedCurvaturesSwapAxes) {
  // A > B (wheel throat, concave lateral profile): the lateral semi-axis becomes the larger.
  const wr::HertzContact ab({1 / 0.46, -1 / 0.5, 0, 1 / 0.3});
  const wr::HertzContact ba({-1 / 0.5, 1 / 0.46, 1 / 0.3, 0});
  EXPECT_GT(ab.curvatureSumA(), ab.curvatureSumB());
  const auto p = ab.fromForce(50e3), q = ba.fromForce(50e3);
  EXPECT_GT(p.b, p.a);
  EXPECT_NEAR(p.a / q.b, 1, 1e-13);  // same computation with roles exchanged: rounding only
  EXPECT_NEAR(p.b / q.a, 1, 1e-13);
  EXPECT_NEAR(p.penetration / q.penetration, 1, 1e-13);
}

TEST(Hertz, ForcePenetrationInverseAndPowerLaw) {
  const wr::HertzContact h({1 / 0.46, 0, 0, 1 / 0.3});
  const auto p = h.fromForce(80e3);
  const auto q = h.fromPenetration(p.penetration);
  EXPECT_NEAR(q.normal_force / 80e3, 1, 1e-12);  // pow/cbrt round trip
  EXPECT_NEAR(q.a / p.a, 1, 1e-12);
  EXPECT_NEAR(h.fromPenetration(2 * p.penetration).normal_force / 80e3, std::pow(2.0, 1.5), 1e-12);
  EXPECT_NEAR(h.stiffness() * std::pow(p.penetration, 1.5) / 80e3, 1, 1e-12);
}

TEST(Hertz, LiftedWheelAndBadInput) {
  const wr::HertzContact h({1 / 0.46, 0, 0, 1 / 0.3});
  for (const auto& p : {h.fromForce(0), h.fromPenetration(0), h.fromPenetration(-1e-5)}) {
    EXPECT_EQ(p.a, 0);
    EXPECT_EQ(p.b, 0);
    EXPECT_EQ(p.normal_force, 0);
    EXPECT_EQ(p.max_pressure, 0);  // not 0/0
  }
  EXPECT_THROW(h.fromForce(-1), std::invalid_argument);
  EXPECT_THROW(h.fromForce(std::nan("")), std::invalid_argument);
  EXPECT_THROW(wr::HertzContact({1 / 0.46, 0, 0, 0}), std::invalid_argument);  // B = 0
  EXPECT_THROW(wr::HertzContact({1 / 0.46, -1 / 0.2, 0, 1 / 0.3}), std::invalid_argument);  // B < 0
  EXPECT_THROW(wr::HertzContact({0, 1, 0, 1}), std::invalid_argument);  // A = 0
  EXPECT_THROW(wr::HertzContact({1, 1, 0, 1}, {-1.0, 0.28}), std::invalid_argument);
}

TEST(Hertz, ZhaiSpring) {
  // P = (δ/G)^1.5, G = 3.86e-8 R^−0.115 (worn) or 4.57e-8 R^−0.149 (conical), R = 0.43 m.
  const double r = 0.43, delta = 8e-5;
  const double gw = 3.86e-8 * std::pow(r, -0.115), gc = 4.57e-8 * std::pow(r, -0.149);
  EXPECT_DOUBLE_EQ(wr::zhaiHertzCoefficient(r, wr::ZhaiTread::Worn), gw);
  EXPECT_DOUBLE_EQ(wr::zhaiHertzCoefficient(r, wr::ZhaiTread::Conical), gc);
  EXPECT_NEAR(wr::zhaiHertzForce(delta, r, wr::ZhaiTread::Worn), std::pow(delta / gw, 1.5), 1e-9);
  EXPECT_NEAR(wr::zhaiHertzForce(delta, r, wr::ZhaiTread::Conical), std::pow(delta / gc, 1.5), 1e-9);
  EXPECT_EQ(wr::zhaiHertzForce(-1e-6, r, wr::ZhaiTread::Worn), 0.0);
  EXPECT_THROW(wr::zhaiHertzCoefficient(0, wr::ZhaiTread::Worn), std::invalid_argument);
}

TEST(Hertz, EccentricitySatisfiesTheHertzConditionForEveryRatio) {
  // The eccentricity iteration starts from Greenwood's estimate; whatever the ratio (circle,
  // near-circle, very flat), the Hertz condition B/A = ((a/b)²E − K)/(K − E) holds at the
  // result to 1e-10 — an independent check of the root (Johnson, Contact Mechanics §4.2).
  using namespace hstsim::wheel_rail;
  for (double q : {1.0 + 1e-9, 1.001, 1.5, 3.0, 10.0, 100.0, 1e4}) {
    const Curvatures c{1.0, q, 1.0, q};  // A = 1, B = q
    const HertzContact h(c);
    const ContactPatch p = h.fromForce(1e4);
    const double ratio = p.b / p.a;  // minor/major (B > A: b is the minor axis)
    const double m = 1.0 - ratio * ratio;
    const EllipticIntegrals k = completeEllipticIntegrals(m);
    const double lhs = m > 1e-12 ? (k.E / (ratio * ratio) - k.K) / (k.K - k.E) : 1.0;
    EXPECT_NEAR(lhs, q, 1e-8 * q) << "q = " << q;
  }
}
