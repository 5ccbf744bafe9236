#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "app/report.hpp"

using std::numbers::pi;

TEST(Report, ZeroPhaseLowPassFollowsButterworthMagnitude) {
  // Forward–backward 2nd-order Butterworth: |H|² of each pass is 1/(1 + (f/fc)^4) (after the
  // bilinear prewarp, tan(πf/fs)/tan(πfc/fs)), so the zero-phase gain is 1/(1 + r^4).
  const double fs = 1000, fc = 30;
  for (double f : {5.0, 30.0, 120.0}) {
    std::vector<double> x(4000);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::sin(2 * pi * f * i / fs);
    const auto y = hstsim::app::zeroPhaseLowPass(x, fs, fc);
    double peak = 0;
    for (std::size_t i = 1000; i < 3000; ++i) peak = std::max(peak, std::abs(y[i]));  // away from the ends
    const double r = std::tan(pi * f / fs) / std::tan(pi * fc / fs);
    EXPECT_NEAR(peak, 1.0 / (1.0 + std::pow(r, 4)), 2e-3) << f << " Hz";
  }
  // Zero phase: a symmetric pulse stays centred.
  std::vector<double> p(1001, 0.0);
  p[500] = 1.0;
  const auto q = hstsim::app::zeroPhaseLowPass(p, fs, fc);
  EXPECT_EQ(std::max_element(q.begin(), q.end()) - q.begin(), 500);
}
