// Train subsystem: the car-end force laws, and the longitudinal train integrated car by car
// (cyclic-variable method) against the closed-form lumped mass–spring chain, the quasi-static
// coupler forces of a braked train, the monolithic integration of the same train, and the
// bitwise independence of the thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "hstsim/core/error.hpp"
#include "subsystems/train/longitudinal_train.hpp"

using namespace hstsim;
using namespace hstsim::train;

namespace {

// n equal cars of 50 t joined by linear couplers (no slack, no dampers), straight and level.
LongitudinalTrainConfig chain(std::size_t n, double k, double c) {
  LongitudinalTrainConfig t;
  LongitudinalCarType car;
  car.name = "car";
  car.mass = 5.0e4;
  car.length = 25.0;
  t.car_types = {car};
  t.formation.assign(n, "car");
  t.connection.coupler.stiffness = k;
  t.connection.coupler.damping = c;
  t.connection.damper_count = 0;
  return t;
}

// Coupler force (restoring, N) at car end e of the free–free chain M ü + K u = F e₀ H(t),
// by its exact modes: ω_j = 2√(k/m) sin(jπ/2n), φ_j(i) = cos(jπ(i + ½)/n).
double chainEndForce(std::size_t n, double m, double k, double f, std::size_t e, double t) {
  double du = 0.0;  // u_e − u_{e+1}
  for (std::size_t j = 1; j < n; ++j) {
    const double w = 2.0 * std::sqrt(k / m) * std::sin(j * std::numbers::pi / (2.0 * n));
    auto phi = [&](std::size_t i) { return std::cos(j * std::numbers::pi * (i + 0.5) / n); };
    const double modal_force = phi(0) * f / (m * 0.5 * n);  // ‖φ_j‖² = n/2
    du += (phi(e) - phi(e + 1)) * modal_force * (1.0 - std::cos(w * t)) / (w * w);
  }
  return -k * du;  // the rigid mode moves all cars alike
}

}  // namespace

TEST(CarEndLaws, CouplerSlackCharacteristicAndWindshieldFriction) {
  CouplerDraftGear c;
  c.stiffness = 2e7;
  c.damping = 1e4;
  c.slack = 0.02;
  EXPECT_EQ(c.at(0.009, 1.0), 0.0);  // inside the ±10 mm play: no contact, no damping
  EXPECT_DOUBLE_EQ(c.at(0.015, 0.0), -2e7 * 0.005);
  EXPECT_DOUBLE_EQ(c.at(-0.015, 0.1), 2e7 * 0.005 - 1e3);
  c.deflection = {0.01, 0.03};
  c.force = {1e5, 5e5};
  EXPECT_DOUBLE_EQ(c.at(0.015, 0.0), -0.5e5);              // on the first segment from (0, 0)
  EXPECT_DOUBLE_EQ(c.at(-0.04 - 0.01, 0.0), 5e5 + 2e7 * 0.01);  // last slope (2e7) continued
  EXPECT_DOUBLE_EQ(c.tangentStiffness(0.03), 2e7);

  // Springs in series: k = k1 k2 / (k1 + k2).
  InterCarDamper d;
  d.end_stiffness_1 = 1e7;
  d.end_stiffness_2 = 4e7;
  EXPECT_DOUBLE_EQ(d.asMaxwell().stiffness, 8e6);

  // Windshield friction: a harmonic relative rotation θ₀ sin ωt with θ₀ω ≫ ω_ε dissipates
  // 4 M_f θ₀ per cycle (Coulomb); the spring part stores and returns. The tanh regularisation
  // removes ≈ M_f·ω_ε·(time near reversal); with ω_ε/(θ₀ω) = 1e-3 that is < 0.5 %.
  Windshield w;
  w.bending_stiffness = 5e4;
  w.friction_moment = 2e3;
  w.friction_rate = 1e-3;
  const double theta0 = 0.02, omega = 2.0 * std::numbers::pi * 0.5;
  const int steps = 200000;
  double work = 0.0;
  for (int i = 0; i < steps; ++i) {
    const double t = (i + 0.5) * (2.0 * std::numbers::pi / omega) / steps;
    const double rate = theta0 * omega * std::cos(omega * t);
    work += -w.moment(theta0 * std::sin(omega * t), rate) * rate * (2.0 * std::numbers::pi / omega) / steps;
  }
  EXPECT_NEAR(work / (4.0 * w.friction_moment * theta0), 1.0, 5e-3);
}

TEST(LongitudinalTrain, TractionStepAgainstTheLumpedMassSpringChain) {
  // 8 cars, k = 1e7 N/m, a 100 kN step at the lead car: coupler forces of every integrator and
  // scheme against the exact modal solution over 2 s (the wave runs to the last coupler and
  // back). h = 1e-4 s against ω_max = 28.3 rad/s: both methods' phase errors are O((ωh)²) and the
  // implicit sweep's splitting O(h²) (next test); the worst errors measured are 1.3e-6
  // (explicit) and 2.6e-6 (implicit) of the peak, bound 1e-4.
  const std::size_t n = 8;
  const double k = 1e7, f = 1e5, h = 1e-4;
  for (CarIntegrator integrator : {CarIntegrator::kExplicit, CarIntegrator::kImplicit})
    for (int variant = 0; variant < 3; ++variant) {
      LongitudinalTrainConfig c = chain(n, k, 0.0);
      c.integrator = integrator;
      c.scheme = variant == 2 ? TrainScheme::kMonolithic : TrainScheme::kCyclic;
      c.partitions = variant == 1 ? 2 : 1;
      c.forces = {ForceProgramme{0, {0.0}, {f}}};
      const LongitudinalTrainModel model(c);
      LongitudinalTrainState s = model.initialState();
      double peak = 0.0, worst = 0.0;
      for (int step = 0; step < 20000; ++step) {
        model.step(s, h);
        if (step % 5 != 4) continue;  // compare every 0.5 ms (the exact sum costs more than the step)
        for (std::size_t e = 0; e < n - 1; ++e) {
          const double exact = chainEndForce(n, 5e4, k, f, e, s.time);
          peak = std::max(peak, std::abs(exact));
          worst = std::max(worst, std::abs(model.endForce(s, e) - exact));
        }
      }
      EXPECT_GT(peak, 1.5 * f * 7.0 / 8.0);  // the dynamic overshoot of the first coupler
      EXPECT_LT(worst, 1e-4 * peak) << (integrator == CarIntegrator::kExplicit ? "explicit" : "implicit") << " variant " << variant;
      std::printf("%s variant %d: worst %.3e of peak %.0f N\n", integrator == CarIntegrator::kExplicit ? "explicit" : "implicit", variant,
                  worst / peak, peak);
    }
}

TEST(LongitudinalTrain, Rk4WholeTrainAgainstTheLumpedMassSpringChain) {
  // integrator rk4 (the whole train as one ODE; what traction uses) on the same chain: RK4's
  // error is O((ωh)⁴), far below the 1e-4 bound of the other integrators.
  const std::size_t n = 8;
  const double k = 1e7, f = 1e5, h = 1e-3;
  LongitudinalTrainConfig c = chain(n, k, 0.0);
  c.integrator = CarIntegrator::kRk4;
  c.forces = {ForceProgramme{0, {0.0}, {f}}};
  const LongitudinalTrainModel model(c);
  LongitudinalTrainState s = model.initialState();
  double peak = 0.0, worst = 0.0;
  for (int step = 0; step < 2000; ++step) {
    model.step(s, h);
    for (std::size_t e = 0; e < n - 1; ++e) {
      const double exact = chainEndForce(n, 5e4, k, f, e, s.time);
      peak = std::max(peak, std::abs(exact));
      worst = std::max(worst, std::abs(model.endForce(s, e) - exact));
    }
  }
  std::printf("rk4 at 1 ms: worst %.3e of peak %.0f N\n", worst / peak, peak);
  EXPECT_GT(peak, 1.5 * f * 7.0 / 8.0);
  EXPECT_LT(worst, 1e-4 * peak);
}

TEST(LongitudinalTrain, ExplicitSweepEqualsTheMonolithicIntegration) {
  // Zhai's new positions depend on each car's own state only, so the neighbours' predictions
  // are exact and the order of the cars cannot matter: bitwise equal for any P.
  LongitudinalTrainConfig c = chain(9, 1e7, 3e4);
  c.connection.damper_count = 2;
  c.forces = {ForceProgramme{0, {0.0, 0.5}, {0.0, 2e5}}, ForceProgramme{5, {0.2, 0.6}, {0.0, -1e5}}};
  LongitudinalTrainConfig m = c;
  m.scheme = TrainScheme::kMonolithic;
  c.partitions = 3;
  const LongitudinalTrainModel a(c), b(m);
  LongitudinalTrainState sa = a.initialState(), sb = b.initialState();
  for (int i = 0; i < 10000; ++i) {
    a.step(sa, 1e-4);
    b.step(sb, 1e-4);
  }
  for (std::size_t i = 0; i < 9; ++i) EXPECT_EQ(sa.x[i], sb.x[i]);
  for (std::size_t e = 0; e < 8; ++e) EXPECT_EQ(a.endForce(sa, e), b.endForce(sb, e));
}

TEST(LongitudinalTrain, ImplicitSweepConvergesToTheCoupledSolution) {
  // The implicit car-by-car sweep (one pass, rear neighbours predicted) against the same
  // implicit method solved for all cars together: the difference in the coupler forces,
  // relative to their peak, shrinks with the step: measured 2.8e-4, 6.9e-5, 1.7e-5 at 4, 2, 1 ms
  // (second order: the rear neighbour's constant-acceleration prediction is O(h³) per step).
  // Bound: each halving gains at least 3× (second order with margin).
  auto difference = [](double h) {
    LongitudinalTrainConfig c = chain(8, 1e7, 2e4);
    c.connection.damper_count = 2;
    c.integrator = CarIntegrator::kImplicit;
    c.forces = {ForceProgramme{0, {0.0, 0.5}, {0.0, 2e5}}};
    LongitudinalTrainConfig m = c;
    m.scheme = TrainScheme::kMonolithic;
    const LongitudinalTrainModel a(c), b(m);
    LongitudinalTrainState sa = a.initialState(), sb = b.initialState();
    double peak = 0.0, diff = 0.0;
    const int steps = static_cast<int>(std::lround(1.5 / h));
    for (int i = 0; i < steps; ++i) {
      a.step(sa, h);
      b.step(sb, h);
      for (std::size_t e = 0; e < 7; ++e) {
        peak = std::max(peak, std::abs(b.endForce(sb, e)));
        diff = std::max(diff, std::abs(a.endForce(sa, e) - b.endForce(sb, e)));
      }
    }
    return diff / peak;
  };
  const double d1 = difference(4e-3), d2 = difference(2e-3), d3 = difference(1e-3);
  std::printf("implicit sweep vs coupled: %.3e %.3e %.3e (h = 4, 2, 1 ms)\n", d1, d2, d3);
  EXPECT_GT(d1 / d2, 3.0);
  EXPECT_GT(d2 / d3, 3.0);
  EXPECT_LT(d3, 1e-2);
}

TEST(LongitudinalTrain, BrakedTrainCarriesTheQuasiStaticCouplerForces) {
  // Motor and trailer cars of different mass; only the lead car brakes with 200 kN (ramped
  // over 2 s, then held). Once the oscillation has died out (dampers at every car end), the
  // train decelerates as one body and the car end behind car e pushes with
  // F·M_behind(e)/M_total. The residual oscillation after 25 s is below 0.1 % (damped
  // lowest mode), bound 0.5 %.
  LongitudinalTrainConfig c = chain(8, 1e7, 1e5);
  LongitudinalCarType motor = c.car_types[0], trailer = c.car_types[0];
  motor.name = "motor";
  motor.mass = 5.2e4;
  motor.rotating_mass_factor = 0.08;
  trailer.name = "trailer";
  trailer.mass = 4.6e4;
  trailer.rotating_mass_factor = 0.04;
  c.car_types = {motor, trailer};
  c.formation = {"motor", "trailer", "motor", "trailer", "trailer", "motor", "trailer", "motor"};
  c.connection.damper_count = 2;
  c.initial_speed = 97.0;  // 350 km/h
  const double f = 2e5;
  c.forces = {ForceProgramme{0, {0.0, 2.0}, {0.0, -f}}};
  const LongitudinalTrainModel model(c);
  LongitudinalTrainState s = model.initialState();
  for (int i = 0; i < 250000; ++i) model.step(s, 1e-4);
  double total = 0.0;
  for (std::size_t i = 0; i < 8; ++i) total += model.carType(i).mass * (1.0 + model.carType(i).rotating_mass_factor);
  double behind = total;
  for (std::size_t e = 0; e < 7; ++e) {
    behind -= model.carType(e).mass * (1.0 + model.carType(e).rotating_mass_factor);
    const double expected = f * behind / total;  // compression: restoring force > 0
    EXPECT_NEAR(model.endForce(s, e) / expected, 1.0, 5e-3) << "car end " << e;
  }
  EXPECT_NEAR(s.v[0], 97.0 - f / total * (s.time - 1.0), 0.01);  // mean deceleration (ramp: half of 2 s lost)
}

TEST(LongitudinalTrain, UniformGradeLeavesTheCouplersUnloaded) {
  // On a constant 1 % down-grade every car accelerates by g·sinθ alike: no car-end force.
  LongitudinalTrainConfig c = chain(6, 1e7, 5e4);
  c.line.vertical = {{-2000.0, 20.0, 0.0}, {8000.0, -80.0, 0.0}};
  const LongitudinalTrainModel model(c);
  LongitudinalTrainState s = model.initialState();
  for (int i = 0; i < 20000; ++i) model.step(s, 1e-4);
  for (std::size_t e = 0; e < 5; ++e) EXPECT_LT(std::abs(model.endForce(s, e)), 1e-3);
  EXPECT_NEAR(s.v[0], 9.81 * 0.01 / std::sqrt(1.0001) * s.time, 1e-9);
}

TEST(LongitudinalTrain, ResultsDependOnThePartitionsNotOnTheThreads) {
  LongitudinalTrainConfig c = chain(16, 1e7, 5e4);
  c.connection.damper_count = 2;
  c.partitions = 4;
  c.forces = {ForceProgramme{0, {0.0, 0.3}, {0.0, 3e5}}, ForceProgramme{8, {0.0, 0.3}, {0.0, 2e5}}};
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    const LongitudinalTrainModel model(c);
    LongitudinalTrainState s = model.initialState();
    for (int i = 0; i < 5000; ++i) model.step(s, 1e-4);
    return s;
  };
  const LongitudinalTrainState one = run(1), two = run(2), four = run(4);
  for (std::size_t i = 0; i < 16; ++i) {
    EXPECT_EQ(one.x[i], two.x[i]);
    EXPECT_EQ(one.x[i], four.x[i]);
    EXPECT_EQ(one.v[i], two.v[i]);
  }
  for (std::size_t e = 0; e < 15; ++e) EXPECT_EQ(one.stroke[e], four.stroke[e]);
}

TEST(LongitudinalTrain, BadInputNamesTheKey) {
  LongitudinalTrainConfig c = chain(4, 1e7, 0.0);
  c.formation[2] = "locomotive";
  try {
    LongitudinalTrainModel m(c);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("train.formation[2]"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("locomotive"), std::string::npos);
  }
  c = chain(4, 1e7, 0.0);
  c.forces = {ForceProgramme{4, {0.0}, {1.0}}};
  EXPECT_THROW(LongitudinalTrainModel m(c), InputError);
}

TEST(LongitudinalTrain, ModelOwnsItsConfiguration) {
  // Built from a temporary configuration (as a case reader hands it over): a single car under a
  // constant 10 kN accelerates at F/m.
  auto make = [] {
    LongitudinalTrainConfig c = chain(1, 1e7, 0.0);
    c.forces = {ForceProgramme{0, {0.0}, {1e4}}};
    return c;
  };
  const LongitudinalTrainModel model(make());
  LongitudinalTrainState s = model.initialState();
  for (int i = 0; i < 100; ++i) model.step(s, 1e-3);
  EXPECT_NEAR(s.a[0], 1e4 / 5e4, 1e-12);
  EXPECT_NEAR(s.v[0], 0.2 * 0.1, 1e-12);
}

TEST(LongitudinalTrain, CoastingAgainstAerodynamicResistance) {
  // One car coasting against R = c v² only: m_eff dv/dt = −c v² gives v(t) = v0 / (1 + c v0 t / m_eff).
  // Zhai's method at h = 1 ms over 20 s (v/v̇ ≈ 100 s ≫ h): second-order error, bound 1e-6 relative.
  LongitudinalTrainConfig c = chain(1, 1e7, 0.0);
  c.car_types[0].resistance_c = 8.0;
  c.car_types[0].rotating_mass_factor = 0.05;
  c.initial_speed = 97.0;
  const LongitudinalTrainModel model(c);
  LongitudinalTrainState s = model.initialState();
  for (int i = 0; i < 20000; ++i) model.step(s, 1e-3);
  const double m = 5e4 * 1.05;
  EXPECT_NEAR(s.v[0] / (97.0 / (1.0 + 8.0 * 97.0 * s.time / m)), 1.0, 1e-6);
  // The constant and linear terms: R = a + b v decays as v(t) = (v0 + a/b) e^{−bt/m} − a/b.
  c.car_types[0].resistance_c = 0.0;
  c.car_types[0].resistance_a = 2e3;
  c.car_types[0].resistance_b = 100.0;
  const LongitudinalTrainModel linear(c);
  s = linear.initialState();
  for (int i = 0; i < 20000; ++i) linear.step(s, 1e-3);
  EXPECT_NEAR(s.v[0] / ((97.0 + 20.0) * std::exp(-100.0 * s.time / m) - 20.0), 1.0, 1e-6);
}
