// Yang & Yau (1997) benchmark: a sprung mass (5750 kg on 1595 kN/m) crossing a 25 m simple beam
// at 100 km/h (cases/validation/yang_yau_sprung_mass_25m.yaml; setting and sources in its header
// and docs/validation.md). Three solutions of the same setting:
//   published  the vfife verification contract's values (20 sine modes, DOP853, rtol 1e-11) for the
//              benchmark exactly (no unsprung mass) — the benchmark's reference numbers;
//   modal      this file's own modal integration (20 sine modes, RK4 at 10 µs), once for the
//              benchmark (it must reproduce the published values: an independent check of them)
//              and once for hstsim's model (a 50 kg wheelset on the Hertz contact under a 5700 kg
//              sprung mass): the independent reference of the coupled run;
//   hstsim     the case run: FE girder (32 Hermite elements), the masses' own integrator, the
//              staggered deck–mass exchange every 0.1 ms.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "app/case_config.hpp"
#include "hstsim/core/error.hpp"
#include "app/runner.hpp"
#include "app/simulation.hpp"
#include "support/cli_run.hpp"
#include "support/memory_recorder.hpp"

using namespace hstsim;

namespace {

constexpr double kL = 25.0, kEI = 2.87e9 * 2.9, kMass = 2303.0, kSpeed = 100.0 / 3.6, kG = 9.80665, kKv = 1.595e6;
constexpr double kHertz = 4.253e-8;  // m/N^(2/3): hstsim's default G (sprung_masses.axle.hertz_coefficient)

struct Figures {
  double peak = 0;          // largest downward midspan deflection, m (positive)
  double peak_position = 0; // the mass's chainage then, m
  double at_midspan = 0;    // midspan displacement (up positive) with the mass at 12.5 m, m
  double acceleration = 0;  // largest |vertical acceleration| of the sprung mass, m/s²
  double force_min = 0, force_max = 0;  // force on the deck, N
  double smooth_min = 0, smooth_max = 0;  // the same after a 5.1 ms centred moving average (below)
  double at_exit = 0;       // midspan displacement as the mass reaches the right support, m
};

// Midspan w, deck force P and sprung-mass acceleration sampled at t_k = k·dt_out, k = 0..n.
struct Histories {
  std::vector<double> w, force, acc;
  double dt = 0;
};

Figures figures(const Histories& h) {
  Figures f;
  f.force_min = f.force_max = h.force.front();
  for (std::size_t k = 0; k < h.w.size(); ++k) {
    if (-h.w[k] > f.peak) f.peak = -h.w[k], f.peak_position = kSpeed * h.dt * static_cast<double>(k);
    f.acceleration = std::max(f.acceleration, std::abs(h.acc[k]));
    f.force_min = std::min(f.force_min, h.force[k]);
    f.force_max = std::max(f.force_max, h.force[k]);
  }
  f.at_midspan = h.w[static_cast<std::size_t>(std::lround(0.5 * kL / kSpeed / h.dt))];
  f.at_exit = h.w[std::min(h.w.size() - 1, static_cast<std::size_t>(std::lround(kL / kSpeed / h.dt)))];
  // The wheel on its Hertz contact rings at ≈ 1.07 kHz (2 × 1.07e9 N/m on 50 kg): undamped in the
  // RK4 reference (±22 N), damped by the masses' implicit step in hstsim. A centred moving average
  // over 51 samples (5.1 ms ≈ 5.4 periods) leaves ≤ 1/(π·5.4) = 6 % of it and changes the 2.65 Hz
  // body response by (π f T)²/6 = 3e-4 of its ≈ 850 N amplitude (0.25 N, alike in both).
  const std::size_t half = 25;
  f.smooth_min = 1e300, f.smooth_max = -1e300;
  for (std::size_t k = half; k + half < h.force.size(); ++k) {
    double m = 0;
    for (std::size_t j = k - half; j <= k + half; ++j) m += h.force[j];
    m /= static_cast<double>(2 * half + 1);
    f.smooth_min = std::min(f.smooth_min, m), f.smooth_max = std::max(f.smooth_max, m);
  }
  return f;
}

// 20 sine modes of the simply supported Euler–Bernoulli beam, exact for its modes:
// (mL/2)·q̈_n + EI(nπ/L)⁴(L/2)·q_n = −P·sin(nπx/L), P the downward force of the vehicle at x = vt.
// wheel_mass 0: the benchmark (the spring's foot on the beam, P = k_v(w − z_s)); otherwise a wheel
// on hstsim's Hertz law (two wheels, F = 2(δ/G)^1.5, δ = w − z_w, loss of contact F = 0) under the
// sprung mass. Classical RK4 at dt; output every `every` steps.
Histories modalReference(double sprung_mass, double wheel_mass, double dt, int every) {
  constexpr int N = 20;
  std::array<double, N> a{}, w2{};
  for (int n = 0; n < N; ++n) a[n] = (n + 1) * M_PI / kL, w2[n] = kEI * std::pow(a[n], 4) / kMass;
  const int D = 2 * N + 4;  // q, q̇, z_s, ż_s, z_w, ż_w
  using State = std::array<double, 2 * N + 4>;
  State y{};
  const double p0 = (sprung_mass + wheel_mass) * kG;
  if (wheel_mass > 0) y[2 * N + 2] = -kHertz * std::pow(0.5 * p0, 2.0 / 3.0);  // static compression
  y[2 * N] = y[2 * N + 2] - sprung_mass * kG / kKv;
  struct Out {
    double w, force, acc;
  };
  auto rhs = [&](double t, const State& s, State& d) {
    const double x = kSpeed * t;
    std::array<double, N> phi{};
    double w = 0;
    for (int n = 0; n < N; ++n) phi[n] = x <= kL ? std::sin(a[n] * x) : 0.0, w += phi[n] * s[n];
    const double zs = s[2 * N], vs = s[2 * N + 1], zw = s[2 * N + 2], vw = s[2 * N + 3];
    double force, acc;
    if (wheel_mass > 0) {
      const double spring = kKv * (zw - zs);
      force = 2.0 * std::pow(std::max(w - zw, 0.0) / kHertz, 1.5);
      acc = spring / sprung_mass - kG;
      d[2 * N + 2] = vw, d[2 * N + 3] = (force - spring) / wheel_mass - kG;
    } else {
      force = kKv * (w - zs);
      acc = force / sprung_mass - kG;
      d[2 * N + 2] = d[2 * N + 3] = 0.0;
    }
    d[2 * N] = vs, d[2 * N + 1] = acc;
    for (int n = 0; n < N; ++n) d[n] = s[N + n], d[N + n] = -w2[n] * s[n] - 2.0 / (kMass * kL) * force * phi[n];
    double mid = 0;
    for (int n = 0; n < N; ++n) mid += std::sin((n + 1) * M_PI / 2) * s[n];
    return Out{mid, force, acc};
  };
  Histories h;
  h.dt = dt * every;
  const long steps = std::lround(kL / kSpeed / dt);
  State k1, k2, k3, k4, tmp;
  for (long i = 0;; ++i) {
    const double t = dt * static_cast<double>(i);
    const Out o = rhs(t, y, k1);
    if (i % every == 0) h.w.push_back(o.w), h.force.push_back(o.force), h.acc.push_back(o.acc);
    if (i == steps) break;
    for (int j = 0; j < D; ++j) tmp[j] = y[j] + 0.5 * dt * k1[j];
    rhs(t + 0.5 * dt, tmp, k2);
    for (int j = 0; j < D; ++j) tmp[j] = y[j] + 0.5 * dt * k2[j];
    rhs(t + 0.5 * dt, tmp, k3);
    for (int j = 0; j < D; ++j) tmp[j] = y[j] + dt * k3[j];
    rhs(t + dt, tmp, k4);
    for (int j = 0; j < D; ++j) y[j] += dt / 6.0 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
  }
  return h;
}

Histories runCase(const std::vector<std::string>& overrides) {
  const app::CaseConfig cfg = app::loadCase(std::string(HSTSIM_SOURCE_DIR) + "/cases/validation/yang_yau_sprung_mass_25m.yaml", overrides);
  app::Simulation sim(cfg, 1);
  test::MemoryRecorder rec;
  sim.declareOutputs(rec);
  sim.initialize();
  sim.recordOutputs(rec);  // t = 0: the mass at the support in static equilibrium
  const app::StepPlan plan = app::stepPlan(cfg);
  for (std::int64_t k = 0; k < plan.total; ++k) {
    sim.scheduler().step();
    if (sim.scheduler().stepIndex() % plan.output_every == 0) sim.recordOutputs(rec);
  }
  Histories h;
  h.dt = cfg.output.interval;
  h.w = rec.column("bridge/midspan_displacement", 0);
  h.acc = rec.column("sprung_masses/sprung_acceleration", 0);
  const std::vector<double> left = rec.column("sprung_masses/contact_force", 0), right = rec.column("sprung_masses/contact_force", 1);
  for (std::size_t k = 0; k < left.size(); ++k) h.force.push_back(left[k] + right[k]);
  return h;
}

void print(const char* what, const Figures& f) {
  std::printf("[figure] Yang & Yau %-36s peak %.5f mm at %.3f m, at midspan %.5f mm, |a_s| %.5f m/s2, deck force %.1f ... %.1f N "
              "(5 ms mean %.1f ... %.1f N), at exit %.5f mm\n", what, 1e3 * f.peak, f.peak_position, 1e3 * f.at_midspan, f.acceleration,
              f.force_min, f.force_max, f.smooth_min, f.smooth_max, 1e3 * f.at_exit);
}

// The benchmark's reference values (vfife verification/case_38_sprung_mass_crossing.yaml; see the
// case file): peak midspan deflection with the mass at 10.31 m, midspan with the mass at midspan,
// peak acceleration of the mass, range of the force on the deck.
constexpr double kPublishedPeak = 2.40658e-3, kPublishedAtMidspan = -2.01271e-3, kPublishedAcc = 0.14794;
constexpr double kPublishedForceMin = 55570.8, kPublishedForceMax = 57238.9;

}  // namespace

TEST(VehicleBridge, YangYauSprungMassOnA25mBeamMatchesTheModalReferenceAndThePublishedValues) {
  const Figures bench = figures(modalReference(5750.0, 0.0, 1e-5, 10));
  const Figures model = figures(modalReference(5700.0, 50.0, 1e-5, 10));
  const Figures run = figures(runCase({}));
  print("published (vfife)", {kPublishedPeak, 10.31, kPublishedAtMidspan, kPublishedAcc, kPublishedForceMin, kPublishedForceMax, 0, 0, 0.16563e-3});
  print("modal, benchmark (no wheel)", bench);
  print("modal, hstsim's model (50 kg wheel)", model);
  print("hstsim", run);
  std::printf("[figure] Yang & Yau hstsim vs modal (same model): peak %+.4f %%, at midspan %+.4f %%, |a_s| %+.3f %%, force %+.2f / %+.2f N "
              "(5 ms mean %+.2f / %+.2f N), at exit %+.3f um\n",
              100 * (run.peak / model.peak - 1), 100 * (run.at_midspan / model.at_midspan - 1), 100 * (run.acceleration / model.acceleration - 1),
              run.force_min - model.force_min, run.force_max - model.force_max, run.smooth_min - model.smooth_min, run.smooth_max - model.smooth_max,
              1e6 * (run.at_exit - model.at_exit));
  std::printf("[figure] Yang & Yau the 50 kg wheel (modal, model vs benchmark): peak %+.4f %%, at midspan %+.4f %%, |a_s| %+.3f %%, "
              "force (5 ms mean) %+.2f / %+.2f N\n", 100 * (model.peak / bench.peak - 1), 100 * (model.at_midspan / bench.at_midspan - 1),
              100 * (model.acceleration / bench.acceleration - 1), model.smooth_min - bench.smooth_min, model.smooth_max - bench.smooth_max);
  std::printf("[figure] Yang & Yau hstsim vs published: peak %+.4f %%, at midspan %+.4f %%, |a_s| %+.3f %%, force %+.2f / %+.2f N\n",
              100 * (run.peak / kPublishedPeak - 1), 100 * (run.at_midspan / kPublishedAtMidspan - 1), 100 * (run.acceleration / kPublishedAcc - 1),
              run.force_min - kPublishedForceMin, run.force_max - kPublishedForceMax);

  // 1. The modal reference reproduces the published values: the same 20 modes, RK4 at 10 µs against
  //    DOP853 at rtol 1e-11 (both converged far below these bounds); what is left is the published
  //    values' last digit and vfife's speed 27.78 m/s against 100/3.6 (1.6e-5): 1e-4 relative on the
  //    deflections, 3e-4 on the acceleration (given to 5 digits), 0.5 N on the forces (to 0.1 N).
  EXPECT_NEAR(bench.peak, kPublishedPeak, 1e-4 * kPublishedPeak);
  EXPECT_NEAR(bench.peak_position, 10.31, 0.01);
  EXPECT_NEAR(bench.at_midspan, kPublishedAtMidspan, 1e-4 * std::abs(kPublishedAtMidspan));
  EXPECT_NEAR(bench.acceleration, kPublishedAcc, 3e-4 * kPublishedAcc);
  EXPECT_NEAR(bench.force_min, kPublishedForceMin, 0.5);
  EXPECT_NEAR(bench.force_max, kPublishedForceMax, 0.5);

  // 2. hstsim against the modal reference of its own model (the same wheel, spring and Hertz law):
  //    what is left is the discretisation. The reference's own truncation: 10 → 20 modes moves the
  //    peak by 1.1e-4 (docs/validation.md), the tail beyond 20 modes less; the FE girder (32 Hermite
  //    elements) and the 0.1 ms steps (ESDIRK3 on the 4.8 Hz mode, (ωh)³ ≈ 3e-8; the exchange's force
  //    held over 0.1 ms while it changes by ≈ 1.6 kN in 0.2 s: ≈ 0.4 N, 7e-6) are below 1e-5. So the
  //    deflections within 2e-4. The mass's acceleration is the spring's dynamic extension
  //    (m_s·a/k_v ≈ 0.52 mm) against deflections of 2.4 mm: 4.6 × that, 1e-3. The deck force after
  //    the 5 ms mean (the contact mode's ringing out): its ≈ 850 N dynamic part × 1e-3, the ringing's
  //    residual ≤ 6 % of 22 N and the mean's 0.25 N: 3 N.
  EXPECT_NEAR(run.peak, model.peak, 2e-4 * model.peak);
  EXPECT_NEAR(run.peak_position, model.peak_position, 0.01);
  EXPECT_NEAR(run.at_midspan, model.at_midspan, 2e-4 * std::abs(model.at_midspan));
  EXPECT_NEAR(run.acceleration, model.acceleration, 1e-3 * model.acceleration);
  EXPECT_NEAR(run.smooth_min, model.smooth_min, 3.0);
  EXPECT_NEAR(run.smooth_max, model.smooth_max, 3.0);
  //    The free vibration left as the mass exits, against the peak: 2e-4 of it as the deflections.
  EXPECT_NEAR(run.at_exit, model.at_exit, 2e-4 * model.peak);

  // 3. hstsim against the published values. What hstsim's model changes: the 50 kg wheel on the
  //    Hertz contact under a 5700 kg sprung mass instead of the benchmark's 5750 kg on the spring's
  //    foot. Its cost, from the modal reference of both models: peak −0.011 %, at midspan −0.004 %,
  //    acceleration −0.91 %, force extremes (5 ms mean) +10.0 / −19.3 N; asserted here to stay
  //    within 0.02 %, 0.02 %, 1.2 % and 25 N. The bounds on hstsim are those plus steps 1 and 2:
  //    deflections 0.02 + 0.02 + 0.01 % = 0.05 %; acceleration 1.2 + 0.1 + 0.03 % = 1.4 %; the raw
  //    force extremes 25 N + 3 N + the ringing hstsim keeps (≤ 9 N, damped within 0.1 s) = 40 N
  //    (0.07 % of the 56 388 N weight, 2.4 % of the 1668 N force range).
  EXPECT_NEAR(model.peak, bench.peak, 2e-4 * bench.peak);
  EXPECT_NEAR(model.at_midspan, bench.at_midspan, 2e-4 * std::abs(bench.at_midspan));
  EXPECT_NEAR(model.acceleration, bench.acceleration, 0.012 * bench.acceleration);
  EXPECT_NEAR(model.smooth_min, bench.smooth_min, 25.0);
  EXPECT_NEAR(model.smooth_max, bench.smooth_max, 25.0);
  EXPECT_NEAR(run.peak, kPublishedPeak, 5e-4 * kPublishedPeak);
  EXPECT_NEAR(run.peak_position, 10.31, 0.02);
  EXPECT_NEAR(run.at_midspan, kPublishedAtMidspan, 5e-4 * std::abs(kPublishedAtMidspan));
  EXPECT_NEAR(run.acceleration, kPublishedAcc, 0.014 * kPublishedAcc);
  EXPECT_NEAR(run.force_min, kPublishedForceMin, 40.0);
  EXPECT_NEAR(run.force_max, kPublishedForceMax, 40.0);
}

// Sprung masses on the bare deck: combinations that are not available name the key and the case
// file's position (file:line:column of the sprung_masses section).
TEST(VehicleBridge, SprungMassesOnTheBareDeckRefuseWhatTheyDoNotModel) {
  const std::string path = std::string(HSTSIM_SOURCE_DIR) + "/cases/validation/yang_yau_sprung_mass_25m.yaml";
  auto message = [&](const std::vector<std::string>& overrides) {
    try {
      (void)app::loadCase(path, overrides);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string both = message({"train.speed=10", "train.axle_offsets=[0]", "train.axle_loads=[1000]"});
  EXPECT_NE(both.find("yang_yau_sprung_mass_25m.yaml:"), std::string::npos) << both;
  EXPECT_NE(both.find("sprung_masses: on a bare deck give either train (axle loads) or sprung_masses, not both"), std::string::npos) << both;
  const std::string step = message({"sprung_masses.integrator.max_step=3e-5"});
  EXPECT_NE(step.find("sprung_masses: with sprung_masses.integrator.method sdirk, simulation.macro_step must be a multiple of its max_step"),
            std::string::npos) << step;
}

// The masses on the bare deck restart bitwise after kill -9 between checkpoints (the exchange has no
// state of its own: it is redone from both sides' states at the first step) and give the same
// results on 2 threads.
TEST(VehicleBridge, SprungMassesOnTheBareDeckRestartBitwiseOnAnyThreadCount) {
  auto run = [](const std::string& args, const std::string& env = "") {
    return test::runCli("hstsim_yang_yau", HSTSIM_EXE, args, env, HSTSIM_SOURCE_DIR);
  };
  const std::filesystem::path ref = test::scratchPath("hstsim_yang_yau", "ref"), killed = test::scratchPath("hstsim_yang_yau", "killed"),
                              two = test::scratchPath("hstsim_yang_yau", "two");
  // Checkpoints every 0.2 s (steps 2000, 4000, …): the kill at step 4700 redoes 4000 … 4700.
  const std::string c = "run cases/validation/yang_yau_sprung_mass_25m.yaml --set checkpoint.interval=0.2 -q";
  ASSERT_EQ(run(c + " --threads 1 -o '" + ref.string() + "'").code, 0);
  EXPECT_EQ(run(c + " --threads 1 -o '" + killed.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=4700").code, 137);
  const auto r = run("restart '" + killed.string() + "' -q");
  ASSERT_EQ(r.code, 0) << r.err;
  test::expectIdenticalResults(ref / "results.h5", killed / "results.h5");
  ASSERT_EQ(run(c + " --threads 2 -o '" + two.string() + "'").code, 0);
  test::expectIdenticalResults(ref / "results.h5", two / "results.h5");
}
