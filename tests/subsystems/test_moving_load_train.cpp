#include <gtest/gtest.h>

#include "subsystems/moving_loads/moving_load_train.hpp"

using namespace hstsim;
using namespace hstsim::moving_loads;

TEST(MovingLoadTrain, FormationGivesTheAxleLayout) {
  MovingLoadConfig c;
  c.speed = 50.0;
  c.start = 10.0;
  c.formation.cars = 2;
  MovingLoadTrain t("train", c);
  ASSERT_EQ(t.axleCount(), 8u);
  t.initialize(0.0);
  // Car 1: bogie centres at (25 ∓ 17.5)/2 = 3.75, 21.25 m behind its front; axles ±1.25 m.
  // Offsets from the leading axle: 0, 2.5, 17.5, 20, then +25 for car 2.
  const double expected[8] = {0, 2.5, 17.5, 20, 25, 27.5, 42.5, 45};
  for (std::size_t i = 0; i < 8; ++i) EXPECT_DOUBLE_EQ(t.axlePosition(i), 10.0 - expected[i]);
  t.advance(0.0, 0.2);
  EXPECT_DOUBLE_EQ(t.axlePosition(0), 20.0);
  EXPECT_DOUBLE_EQ(t.length(), 45.0);
  StateArchive a;
  t.saveState(a);
  MovingLoadTrain u("train", c);
  u.loadState(a);
  EXPECT_EQ(u.axlePosition(3), t.axlePosition(3));
}
