// The wind field's conventions and the apparent wind (aerodynamics.md §1, §11 check 1).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "subsystems/wind/wind_field.hpp"

namespace hstsim::wind {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

MeanWindConfig crosswind(double speed, double direction) {
  MeanWindConfig m;
  m.speed = speed;
  m.direction = direction;
  return m;
}

// aerodynamics.md §1: v = 83.33 m/s, U = 30 m/s, β_w = 90° → U_rel = 88.566 m/s, ψ = 19.800°
// (computed there to 3 decimals, so the tolerance is half a unit of the last digit).
TEST(ApparentWind, CrosswindMatchesTheReferenceSheet) {
  const SteadyWind w(crosswind(30.0, 90.0));
  const ApparentWind a = apparentWind(83.33, w.velocity(0, 0, 4.0));
  EXPECT_NEAR(a.speed, 88.566, 5e-4);
  EXPECT_NEAR(a.yaw / kDeg, 19.800, 5e-4);
  EXPECT_TRUE(a.from_left);
  // The closed form ψ = atan2(U sin β, v + U cos β) for any direction, to round-off.
  for (double beta : {10.0, 45.0, 90.0, 135.0, 170.0}) {
    const ApparentWind b = apparentWind(83.33, SteadyWind(crosswind(30.0, beta)).velocity(0, 0, 4.0));
    EXPECT_NEAR(b.yaw, std::atan2(30.0 * std::sin(beta * kDeg), 83.33 + 30.0 * std::cos(beta * kDeg)), 1e-14);
    EXPECT_NEAR(b.speed, std::hypot(83.33 + 30.0 * std::cos(beta * kDeg), 30.0 * std::sin(beta * kDeg)), 1e-12);
  }
}

TEST(ApparentWind, HeadWindHasNoYawAndAddsToTheSpeed) {
  const ApparentWind a = apparentWind(83.33, SteadyWind(crosswind(30.0, 0.0)).velocity(0, 0, 4.0));
  EXPECT_NEAR(a.yaw, 0.0, 1e-15);
  EXPECT_NEAR(a.speed, 113.33, 1e-12);
}

// A wind from the right is the mirror image of one from the left: same ψ and U_rel, other side.
TEST(ApparentWind, WindFromTheRightMirrorsWindFromTheLeft) {
  const ApparentWind l = apparentWind(70.0, SteadyWind(crosswind(25.0, 60.0)).velocity(0, 0, 4.0));
  const ApparentWind r = apparentWind(70.0, SteadyWind(crosswind(25.0, 300.0)).velocity(0, 0, 4.0));
  EXPECT_NEAR(l.yaw, r.yaw, 1e-14);
  EXPECT_NEAR(l.speed, r.speed, 1e-12);
  EXPECT_TRUE(l.from_left);
  EXPECT_FALSE(r.from_left);
}

// Body motion (aerodynamics.md §1): a lateral velocity of 0.1 m/s towards the lee side reduces ψ.
// The sheet's "0.065°" is ẏ/U_rel; the first-order change is v·ẏ/U_rel² = 0.0609° (dψ/dU_y of
// ψ = atan2(U_y, v)), and the exact change agrees with it to O(ẏ²) (relative 1e-3 here).
TEST(ApparentWind, LeewardBodyVelocityReducesTheYaw) {
  const AirVelocity air = SteadyWind(crosswind(30.0, 90.0)).velocity(0, 0, 4.0);
  const ApparentWind still = apparentWind(83.33, air);
  const ApparentWind moving = apparentWind(83.33, air, -0.1);  // −y: towards the lee (right) side
  EXPECT_NEAR(still.yaw - moving.yaw, std::atan2(30.0, 83.33) - std::atan2(29.9, 83.33), 1e-14);
  EXPECT_NEAR(still.yaw - moving.yaw, 83.33 * 0.1 / (still.speed * still.speed), 1e-3 * 83.33 * 0.1 / (still.speed * still.speed));
}

TEST(MeanWindProfile, ProfilesEqualTheReferenceSpeedAtTheReferenceHeight) {
  MeanWindConfig m = crosswind(20.0, 90.0);
  for (HeightProfile p : {HeightProfile::kUniform, HeightProfile::kPowerLaw, HeightProfile::kLogLaw}) {
    m.profile = p;
    EXPECT_NEAR(meanSpeedAt(m, m.reference_height), 20.0, 1e-12);
  }
  m.profile = HeightProfile::kPowerLaw;
  EXPECT_NEAR(meanSpeedAt(m, 24.0), 20.0 * std::pow(6.0, 0.16), 1e-12);
  m.profile = HeightProfile::kLogLaw;
  EXPECT_NEAR(meanSpeedAt(m, 24.0), 20.0 * std::log(24.0 / 0.05) / std::log(4.0 / 0.05), 1e-12);
}

}  // namespace
}  // namespace hstsim::wind
