// The CRH380A-like car (library file, S1002 / UIC60 1:40 at 1353 mm back-to-back, Polach dry) at
// 350 km/h from straight track through a 300 m clothoid with cant ramp into R 7000 m / 175 mm
// (31 mm cant excess): the wheelsets drift inwards into the two-point contact region of the
// flange root (|y| ≈ 3.1–4.1 mm relative to the rails, the contact-point jump at 3.672 mm). On
// perfect rails the wheel loads stay near their static values there; before the table kept the
// second point through that region and the normal contact was made continuous at the points'
// birth, death and swap (coupling/wheel_rail), every wheel chattered between 0 and ~300 kN.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "subsystems/vehicle/car.hpp"
#include "vehicle_fixtures.hpp"

namespace vh = hstsim::vehicle;
namespace wr = hstsim::wheel_rail;

TEST(TwoPointCurving, WheelLoadsStayQuasiStaticInTheTwoPointRegion) {
  const wr::TableVehicleContact contact(vehicle_test::crh380aContact());
  const vh::CarModel model(vh::describeCar(vehicle_test::readCarType("cases/library/vehicle_crh380a.yaml")), contact);
  hstsim::line::AlignmentConfig a;
  a.rail_distance = 1.5;
  hstsim::line::AlignmentElement straight, transition, curve;
  straight.length = 500.0;
  transition.type = hstsim::line::AlignmentElementType::kTransition;
  transition.length = 300.0;
  curve.type = hstsim::line::AlignmentElementType::kCurve;
  curve.length = 2000.0, curve.radius = 7000.0, curve.cant = 0.175;
  a.elements = {straight, transition, curve};
  const hstsim::line::Alignment line(a);
  vh::CarIntegratorSettings integ;
  integ.step = 2.5e-4;  // Zhai, as in the case file (0.25 ms)
  const double V = 350.0 / 3.6;
  vh::Car car("car", model, line, nullptr, 400.0, V, integ);
  car.initialize(0.0);
  const int wheelsets = static_cast<int>(car.workspace().contact.size());
  ASSERT_EQ(wheelsets, 4);
  std::array<double, 8> Q0{}, lo{}, hi{};
  lo.fill(1e30), hi.fill(-1e30);
  double y_inner = 0.0;  // the largest inward excursion of a wheelset relative to its rails, m
  for (int k = 1; k <= 8000; ++k) {
    const double t = k * 1e-3;
    car.advanceTo(t);
    for (int w = 0; w < wheelsets; ++w)
      for (int side = 0; side < 2; ++side) {
        const double Q = car.workspace().contact[w].wheel[side].force[2];
        if (k == 100) Q0[2 * w + side] = Q;  // static equilibrium on the straight
        if (t >= 0.5) lo[2 * w + side] = std::min(lo[2 * w + side], Q), hi[2 * w + side] = std::max(hi[2 * w + side], Q);
      }
    if (t >= 5.0)
      for (int w = 0; w < wheelsets; ++w) y_inner = std::max(y_inner, std::abs(car.q()(6 * (w + 3) + 1)));
  }
  std::printf("wheelsets reach |y| = %.2f mm in the curve\n", 1e3 * y_inner);
  // The run must reach the two-point region, or it tests nothing.
  EXPECT_GT(y_inner, 3.1e-3);
  // Band: static load ± 20 kN. Quasi-static load transfer at 31 mm cant excess, m a h / 2b0 per
  // wheel with a = g·0.031/1.5 and the car's CoG ≈ 1.5 m over 2b0 = 1.5 m: ≈ 3 kN; the
  // curve entry's transient is allowed the dynamic share of the straight-track run with
  // irregularities (51–79 kN about 65 kN: ±14 kN), here on perfect rails; 20 kN covers both
  // (measured on this run: 59.3–71.8 kN).
  for (int j = 0; j < 8; ++j) {
    std::printf("wheel %d: static %.1f kN, raw Q %.1f .. %.1f kN\n", j, Q0[j] / 1e3, lo[j] / 1e3, hi[j] / 1e3);
    EXPECT_GT(lo[j], Q0[j] - 20e3) << "wheel " << j;
    EXPECT_LT(hi[j], Q0[j] + 20e3) << "wheel " << j;
  }
}
