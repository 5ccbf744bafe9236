// The sliding window of the coupled track (coupling/track TrackWindow): rails shifted by one
// slab's supports with the projection of their modal state, the slab row by one slab (the
// leaving slab dropped, the entering one at rest on its base plate). Against a fixed window
// spanning the whole run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "track_harness.hpp"

namespace {

using namespace hstsim;

TEST(TrackWindow, SlidingWindowMatchesAFixedWindowSpanningTheRun) {
  track::TrackConfig fixed_cfg;
  fixed_cfg.foundation = track::Foundation::kEmbankment;
  fixed_cfg.slab_count = 14;  // 91 m
  fixed_cfg.rail.modes.max_frequency_vertical = 1500.0;
  fixed_cfg.rail.modes.max_frequency_lateral = fixed_cfg.rail.modes.max_frequency_torsion = 100.0;
  track::TrackConfig window_cfg = fixed_cfg;
  window_cfg.slab_count = 6;  // 39 m: 2.5 m train + 12 m boundaries + one 6.5 m shift
  moving_loads::MovingLoadConfig train;
  train.speed = 100.0;
  train.start = 15.0;
  train.axle_offsets = {0.0, 2.5};
  train.axle_loads = {130e3, 130e3};
  test::TrackRun fixed(fixed_cfg, nullptr, 1e-4, &train, nullptr);
  // Window checked every 10 ms (the segment): shift by one slab once the last axle is 12 m +
  // 6.5 m past the window start.
  test::TrackRun sliding(window_cfg, nullptr, 1e-4, &train, nullptr, std::nullopt, 12.0, 100);
  double peak = 0, diff = 0, diff_ahead = 0;
  for (int k = 0; k < 4500; ++k) {  // 0.45 s: the train runs 45 m, the window ~6 slabs
    fixed.scheduler->step();
    sliding.scheduler->step();
    const double x = fixed.train->axlePosition(0);
    const double wf = fixed.rails->railMotion(0, x).vertical, ws = sliding.rails->railMotion(0, x).vertical;
    const double af = fixed.rails->railMotion(0, x + 4.0).vertical, as = sliding.rails->railMotion(0, x + 4.0).vertical;
    if (k >= 300) {  // after the suddenly applied loads' transient (the same in both)
      peak = std::max(peak, std::abs(wf));
      diff = std::max(diff, std::abs(wf - ws));
      diff_ahead = std::max(diff_ahead, std::abs(af - as));
    }
  }
  std::printf("%d shifts (window now at %.2f m); rail under the leading axle: peak %.4e m, largest difference %.3e m (%.3f %%); 4 m ahead %.3e m\n",
              sliding.window->shifts(), sliding.structure->windowStart(), peak, diff, 100 * diff / peak, diff_ahead);
  EXPECT_GE(sliding.window->shifts(), 4);
  // The rails' window is the slabs' in whole support cells: half a spacing before the first seat.
  EXPECT_NEAR(sliding.rails->model().windowStart(),
              sliding.structure->windowStart() + sliding.structure->model().config().railWindowStart() - sliding.structure->model().config().start, 1e-12);
  // The criterion for the sliding window: the same deflection history within 1 % of the peak.
  EXPECT_LT(diff, 0.01 * peak);
  EXPECT_LT(diff_ahead, 0.01 * peak);
}

}  // namespace
