// The vehicle's contact models (coupling/wheel_rail/vehicle_contact.hpp) and the approach-based
// wheelset evaluation they use.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "vehicle_fixtures.hpp"

namespace vh = hstsim::vehicle;
namespace wr = hstsim::wheel_rail;

namespace {
const wr::TableVehicleContact& contact() {
  static const auto* c = new wr::TableVehicleContact(
      vehicle_test::benchmarkContact(vehicle_test::sourcePath("cases/library/profiles/MBench_S1002_v3.prw")));
  return *c;
}
}  // namespace

TEST(VehicleContact, ApproachAndLoadFormsAgree) {
  // WheelsetContact::evaluate (prescribed load) finds the approach δ_w that carries Q; fed back
  // to evaluateApproach it must carry the same Q with the same creep forces: to the 1e-13 of the
  // load solve and the 1e-9 of the precomputed patch shapes.
  const auto& c = contact();
  const wr::WheelsetContact w(c.geometry(), wr::makeCreepModel({}), {});
  wr::WheelsetKinematics k;
  k.speed = 50.0, k.lateralVelocity = 0.01, k.yawRate = 0.002;
  for (double y : {0.0, 2e-3, 5e-3, -7e-3}) {
    const auto s = c.table().lookup(y);
    const auto byLoad = w.evaluate(s, k, {60e3, 70e3}, 0.3);
    const auto byApproach = w.evaluateApproach(s, k, {byLoad.wheel[0].approach, byLoad.wheel[1].approach}, 0.3);
    for (int side = 0; side < 2; ++side) {
      // The prescribed load is carried by the whole contact force (normal + creep), so the
      // approach form's resultant carries it too; its Σ N cosδ is the load form's.
      EXPECT_NEAR(byApproach.wheel[side].force[2], side ? 70e3 : 60e3, 1e-6 * 60e3) << y;
      double normalShare = 0.0;
      for (int i = 0; i < byLoad.wheel[side].count; ++i)
        normalShare += byLoad.wheel[side].points[i].patch.normal_force * std::cos(byLoad.wheel[side].points[i].geometry.angle);
      EXPECT_NEAR(byApproach.wheel[side].verticalLoad, normalShare, 1e-6 * 60e3) << y;
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(byApproach.wheel[side].force[j], byLoad.wheel[side].force[j], 1e-6 * 70e3) << y;
    }
  }
}

// Issue 14, time domain: the wheel force the car integrates (WheelForces::force, summed into the
// wheelset's force and moment) is the whole contact force. On a flange (δ > 1 rad) with the
// wheelset yawed towards the rail the lateral creep force along t_y = (0, cosδ, σ sinδ) has a
// vertical component of tens of percent of N cosδ; it must be in the wheel's vertical force, and
// the force must decompose into N along the normal plus a tangential part.
TEST(VehicleContact, CreepForcesVerticalComponentIsInTheWheelForce) {
  const auto& c = contact();
  double y = -1.0;
  for (int k = 0; k <= 40 && y < 0.0; ++k) {  // the first single-point flank contact of the left wheel
    const auto s = c.table().lookup(6e-3 + 1e-4 * k);
    if (s.wheel[0].count == 1 && s.wheel[0].points[0].angle > 1.0) y = 6e-3 + 1e-4 * k;
  }
  ASSERT_GT(y, 0.0) << "no flange contact up to 10 mm";
  const auto s = c.table().lookup(y);
  const double Q0 = 65e3, d0 = c.staticApproach(Q0, 0.0), z0 = c.table().lookup(0.0).pose.z;
  vh::WheelsetMotion m;
  m.static_approach = {d0, d0};
  m.y = y, m.z = s.pose.z - z0, m.roll = s.pose.roll;  // the rigid pose: each wheel at its static approach
  m.yaw = 0.01;                                        // nose towards the left rail
  m.speed = 50.0;
  m.spin = m.speed / c.rollingRadius();
  vh::WheelsetForces f;
  c.evaluate(m, f);
  const double d = s.wheel[0].points[0].angle, N = f.wheel[0].normal;
  const vh::Vec3& F = f.wheel[0].force;
  ASSERT_EQ(f.wheel[0].points, 1);
  ASSERT_GT(N, 1e3);
  const double Fn = -std::sin(d) * F[1] + std::cos(d) * F[2];  // along n = (0, −sinδ, cosδ)
  const double Ft = std::cos(d) * F[1] + std::sin(d) * F[2];   // along t_y = (0, cosδ, sinδ)
  EXPECT_NEAR(Fn, N, 1e-9 * N);                                 // round-off of the frame products
  EXPECT_LE(std::hypot(F[0], Ft), 0.55 * N * (1 + 1e-9));  // Polach dry (the default): μ ≤ μ0 = 0.55
  // Yawed towards the rail, the lateral creep force drives the flange up. Here it is ≈ 4.5 % of N
  // (the flange's 47 mm larger rolling radius gives a large longitudinal creepage, which takes
  // most of the friction) and its vertical component ≈ 12 % of N cosδ; the bounds only make sure
  // that the check below is not vacuous (far above round-off, far below the values).
  EXPECT_GT(Ft, 0.02 * N);
  EXPECT_GT(F[2] - N * std::cos(d), 0.05 * N * std::cos(d)) << "the creep force's vertical component is missing";
  EXPECT_NEAR(F[2], N * std::cos(d) + Ft * std::sin(d), 1e-9 * N);
  EXPECT_NEAR(f.force[2], f.wheel[0].force[2] + f.wheel[1].force[2], 1e-9 * N);
}

TEST(VehicleContact, StaticReferenceAndRailMotion) {
  // At rest at the reference pose with the static approach each wheel carries its static load;
  // rolling centred, the wheelset has no net lateral force (mirror symmetry; each wheel's spin
  // creep force, towards its field side, cancels the other's). Raising both rails by 0.1 mm is
  // the same as lowering the wheelset by 0.1 mm.
  const auto& c = contact();
  vh::WheelsetMotion m;
  const double Q0 = 65e3, d0 = c.staticApproach(Q0, 0.0);
  m.static_approach = {d0, d0};
  vh::WheelsetForces f;
  c.evaluate(m, f);
  EXPECT_NEAR(f.wheel[0].force[2], Q0, 1e-6 * Q0);
  EXPECT_NEAR(f.wheel[1].force[2], Q0, 1e-6 * Q0);
  m.speed = 50.0;
  m.spin = m.speed / c.rollingRadius();
  c.evaluate(m, f);
  EXPECT_GT(std::abs(f.wheel[0].force[1]), 100.0);  // the spin creep force is there …
  EXPECT_NEAR(f.force[1], 0.0, 1e-6 * Q0);           // … and cancels
  vh::WheelsetMotion raised = m, lowered = m;
  raised.rail[0].vertical = raised.rail[1].vertical = 1e-4;
  lowered.z = -1e-4;
  vh::WheelsetForces fr, fl;
  c.evaluate(raised, fr);
  c.evaluate(lowered, fl);
  EXPECT_GT(fr.force[2], 2 * Q0);
  EXPECT_NEAR(fr.force[2], fl.force[2], 1e-9 * fr.force[2]);
  // A wheelset beyond the table is a derailment, not an error (issue 14): flagged, with the
  // forces at the table's edge (bitwise those of a wheelset there), the lateral position kept;
  // a non-finite state stays an error.
  vh::WheelsetMotion far = m, edge = m;
  far.y = 0.02;
  edge.y = c.lateralRange();
  vh::WheelsetForces fe;
  c.evaluate(far, f);
  c.evaluate(edge, fe);
  EXPECT_TRUE(f.beyond_range);
  EXPECT_FALSE(fe.beyond_range);
  EXPECT_EQ(f.lateral, 0.02);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(f.force[k], fe.force[k]);
  vh::WheelsetMotion bad = m;
  bad.y = std::nan("");
  EXPECT_THROW(c.evaluate(bad, f), std::runtime_error);
}

TEST(VehicleContact, WheelLiftAndFlangeClimb) {
  // Lift: raising the axle by h above the height at which the wheels just touch (approach 0)
  // leaves both wheels unloaded with approach −h exactly (the approach is linear in z).
  // Climb: the contact point's radius over the centred rolling radius is the table's own r − r0
  // at the wheelset's position (0 centred, the flange contact's rise on the flanging wheel).
  // Flange height: S1002's flange tip, 28 mm over the profile origin by the profile's definition
  // (EN 13715), referred to the centred contact (0.09 mm off the origin on this pair).
  const auto& c = contact();
  EXPECT_NEAR(c.flangeHeight(), 0.028, 2e-4);  // the file's tip within 0.2 mm of the nominal 28 mm
  EXPECT_EQ(c.lateralRange(), 0.012);
  vh::WheelsetMotion m;
  const double Q0 = 65e3, d0 = c.staticApproach(Q0, 0.0);
  m.static_approach = {d0, d0};
  m.z = d0 + 2e-3;
  vh::WheelsetForces f;
  c.evaluate(m, f);
  for (int side = 0; side < 2; ++side) {
    EXPECT_EQ(f.wheel[side].normal, 0.0);
    EXPECT_NEAR(f.wheel[side].approach, -2e-3, 1e-15);  // rounding of d0 + 2 mm − d0
    EXPECT_NEAR(f.wheel[side].climb, 0.0, 1e-15);         // centred: the rolling radius itself
  }
  m.z = 0.0;
  m.y = 0.009;  // beyond flange contact on the left wheel (it starts near 6 mm on this pair)
  c.evaluate(m, f);
  const auto s = c.table().lookup(0.009);
  double climb = 0;
  for (int i = 0; i < s.wheel[0].count; ++i) climb = std::max(climb, s.wheel[0].points[i].radius - c.rollingRadius());
  EXPECT_GT(f.wheel[0].normal, 0.0);
  EXPECT_NEAR(f.wheel[0].climb, climb, 1e-12);
  EXPECT_GT(f.wheel[0].climb, 5e-3);  // on the flange, well above the tread
  EXPECT_FALSE(f.beyond_range);
  EXPECT_EQ(f.lateral, 0.009);
}

namespace {
// The CRH380A-like pair (S1002 / UIC60 1:40, 1353 mm back-to-back, r0 0.43 m): tread contact
// on the left wheel from the centre to y = 3.081 mm, two points (tread + flange root) from there
// to 3.953 mm with the contact-point jump (tread first → root first) at 3.672 mm, root alone
// beyond. The car on a curve with cant excess sits in that region.
const wr::TableVehicleContact& crh380a() {
  static const auto* c = new wr::TableVehicleContact(vehicle_test::crh380aContact());
  return *c;
}

// Vertical force on each wheel of the wheelset at lateral position y, lowered by the static
// approach d0 from the rigid pose of the table: through TableVehicleContact::evaluate, and
// independently from the exact online geometry at that pose (ContactGeometry::evaluate, every
// local minimum within the table's second-point window) with exact Hertz at each point's
// normal penetration.
struct PressedWheelset {
  std::array<double, 2> table{}, online{};
};
PressedWheelset pressedAt(double y, double d0) {
  const auto& c = crh380a();
  const auto s = c.table().lookup(y);
  vh::WheelsetMotion m;
  m.static_approach = {d0, d0};
  m.y = y, m.z = s.pose.z - c.table().lookup(0.0).pose.z, m.roll = s.pose.roll;
  vh::WheelsetForces f;
  c.evaluate(m, f);
  PressedWheelset r;
  for (int side = 0; side < 2; ++side) r.table[side] = f.wheel[side].force[2];
  wr::ContactOptions window = c.geometry().options();
  window.twoPointTolerance = wr::ContactTable::kSecondPointWindow;
  const wr::ContactGeometry online = c.geometry().withOptions(window);
  wr::WheelsetPose p = online.solve(y).pose;
  p.z -= d0;
  const wr::ContactState e = online.evaluate(p);
  // The normal contact's rule (wheelset_contact.hpp), written out again: Hertz H_i at the depth
  // below each point; with two points, above the rim of the second's basin the increment is
  // shared by the basins' depths below the rim.
  for (int side = 0; side < 2; ++side) {
    const wr::WheelContact& w = e.wheel[side];
    auto H = [&](int i, double depth) {
      const wr::ContactPoint& q = w.points[i];
      if (depth <= 0.0) return 0.0;
      const wr::HertzContact h({q.curvWheelRolling, q.curvWheelLateral, q.curvRailRolling, q.curvRailLateral}, wr::Material{});
      return h.fromPenetration(depth * std::cos(q.angle)).normal_force * std::cos(q.angle);
    };
    if (w.count == 1) r.online[side] = H(0, w.points[0].penetration);
    if (w.count != 2) continue;
    // Depths at the pressed pose: penetration_i below point i; the rim lies rim above the surface
    // (penetration of the rim, −gap there).
    const double rim = w.points[1].rim;
    if (rim <= 0.0) {  // separate patches
      r.online[side] = H(0, w.points[0].penetration) + H(1, w.points[1].penetration);
      continue;
    }
    const double b0 = w.points[0].penetration - rim, b1 = w.points[1].penetration - rim;  // basin depths below the rim
    const double w0 = b0 + b1 > 0.0 ? b0 / (b0 + b1) : 0.5;
    r.online[side] = H(0, b0) + H(1, b1) + w0 * (H(0, w.points[0].penetration) - H(0, b0)) +
                     (1.0 - w0) * (H(1, w.points[1].penetration) - H(1, b1));
  }
  return r;
}
}  // namespace

TEST(VehicleContact, VerticalForceContinuousThroughTheTwoPointRegion) {
  // The pressed wheel's load is continuous where the second point is born (3.081 mm: a local
  // minimum of the gap appears at 0.023 mm, inside the 0.1 mm approach), where the points swap
  // roles at the contact-point jump (3.672 mm, both gaps 0) and where the second point dies
  // (3.953 mm, at 0.010 mm). Before: +37 kN at the birth (two independent Hertz patches), 145.8
  // → 49.3 kN at the jump (the table lost the tread point right after it), −113 kN at the death.
  // Bound 0.5 % of the load over ±1e-8 m: the load's slope here is at most 120 kN/mm (2 N over
  // 2e-8 m); what remains is the lookup next to exact nodes and the 1e-9 of the Hertz shapes.
  const auto& c = crh380a();
  std::vector<double> events;
  for (const double j : c.table().jumps())
    if (j > 3e-3 && j < 4e-3) events.push_back(j);
  const auto& nodes = c.table().nodes();
  for (std::size_t i = 0; i + 1 < nodes.size(); ++i)
    if (nodes[i] > 3e-3 && nodes[i] < 4e-3 && c.table().lookup(nodes[i]).wheel[0].count != c.table().lookup(nodes[i + 1]).wheel[0].count)
      events.push_back(0.5 * (nodes[i] + nodes[i + 1]));
  ASSERT_EQ(events.size(), 3u) << "expected the birth, the jump and the death of the second point";
  const double d0 = c.staticApproach(65e3, 0.0);
  for (const double y : events) {
    const PressedWheelset before = pressedAt(y - 1e-8, d0), after = pressedAt(y + 1e-8, d0);
    std::printf("left wheel at y = %.6f mm: Q %.2f kN before, %.2f kN after\n", 1e3 * y, before.table[0] / 1e3, after.table[0] / 1e3);
    for (int side = 0; side < 2; ++side) EXPECT_NEAR(after.table[side], before.table[side], 5e-3 * before.table[side]) << y << " " << side;
  }
}

TEST(VehicleContact, VerticalForceContinuousThroughTheTwoPointRegionUnderRoll) {
  // A running wheelset is rolled away from the table's rigid roll (the rails' cross-level, the
  // car's roll: ~1 mrad) and pressed beyond the static approach (dynamic loads). The second
  // point's gap then moves with its own lever (7.4 mm from the first point's on the wheel), and
  // where it is born (3.081 mm) or dies (3.953 mm) its basin below the rim must still be empty,
  // or the rim rule loads a vanishing point and the wheel's force steps. Before the rim's lever
  // followed the closing basin (issue 19: on the 100 km line's curves the outer wheels run in this
  // band, at 3.3-3.5 mm, and stepped from 80 to 33 kN in one 0.25 ms step) the death stepped by
  // 39 / 79 kN at 0.5 / 1 mrad (static approach) and 125 / 250 kN at twice it. Scan of the band
  // at the table's rigid height and roll + Δroll (the rails' cross-level following, so each wheel
  // stays pressed), both wheels, 75 nm apart: the largest change between neighbours must stay
  // under 1 kN (1.5 % of the static load; the continuous slope's largest change there is
  // 0.27 kN, at 3.898 mm with twice the static approach and 1 mrad).
  const auto& c = crh380a();
  const double d0 = c.staticApproach(65e3, 0.0), z00 = c.table().lookup(0.0).pose.z, b0 = c.table().nominalHalfSpan();
  for (const double press : {1.0, 2.0})
    for (const double droll : {-1e-3, -0.5e-3, 0.0, 0.5e-3, 1e-3})
      for (int side = 0; side < 2; ++side) {
        double worst = 0, at = 0, prev = -1;
        for (int k = 0; k <= 16000; ++k) {
          const double y = (side == 0 ? 1.0 : -1.0) * (2.9e-3 + k * 1.2e-3 / 16000);
          const auto s = c.table().lookup(y);
          vh::WheelsetMotion m;
          m.static_approach = {d0, d0};
          m.y = y, m.z = s.pose.z - z00 - (press - 1.0) * d0, m.roll = s.pose.roll + droll;
          m.rail[0].vertical = b0 * droll, m.rail[1].vertical = -b0 * droll;
          vh::WheelsetForces f;
          c.evaluate(m, f);
          const double q = f.wheel[side].force[2];
          if (prev >= 0 && std::abs(q - prev) > worst) worst = std::abs(q - prev), at = y;
          prev = q;
        }
        std::printf("%s wheel, roll %+.1f mrad from the table's, approach x %.0f: largest change %.3f kN (at y = %.5f mm)\n", side ? "right" : "left",
                    1e3 * droll, press, worst / 1e3, 1e3 * at);
        EXPECT_LT(worst, 1e3) << side << " " << droll << " " << press;
      }
}

TEST(VehicleContact, TwoPointLoadSharingMatchesTheOnlineElasticContact) {
  // Through the two-point region (3.10 – 3.94 mm, both sides of the jump, and mirrored for the
  // right wheel) the table's wheel loads equal the exact geometry's at the same pressed pose.
  // Tolerance 1.5 % of the load: the table interpolates each point's gap to 1 µm, its radius to
  // 0.5 µm, its angle to 5e-4 rad; a point at normal penetration δn = 0.1 mm (the static
  // approach) then carries N within 1.5 × 1 µm / δn = 1.5 %.
  const auto& c = crh380a();
  const double d0 = c.staticApproach(65e3, 0.0);
  double worst = 0.0;
  for (double y = 3.10e-3; y <= 3.94e-3; y += 5e-6)
    for (const double sign : {1.0, -1.0}) {
      const PressedWheelset r = pressedAt(sign * y, d0);
      for (int side = 0; side < 2; ++side) {
        EXPECT_NEAR(r.table[side], r.online[side], 0.015 * r.online[side]) << sign * y << " side " << side;
        worst = std::max(worst, std::abs(r.table[side] / r.online[side] - 1.0));
      }
    }
  std::printf("two-point region: table vs online wheel load, worst %.3f %%\n", 100.0 * worst);
}
