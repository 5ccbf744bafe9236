// The train on the flexible line (coupling/track/cars_on_rails): multibody cars on the slab
// track. Checks against independent calculations: the static balance of the wheel loads with the
// train's weight, the start from the coupled static state without a transient, the rigid-track
// limit (a very stiff track reproduces the rigid-track run of the same cars), and the
// convergence of the exchange when the step is halved.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "app/runner.hpp"
#include "app/simulation.hpp"
#include "hstsim/core/signal.hpp"
#include "subsystems/vehicle/car_model.hpp"

namespace {

using namespace hstsim;

const std::string kCase = std::string(HSTSIM_SOURCE_DIR) + "/tests/train_track/cases/two_cars_embankment.yaml";

// The peaks a run is judged by, over its whole duration (after the static start).
struct Peaks {
  double wheel_dynamic = 0;     // max |Q − Q0| over all wheels, N (Q: vertical contact force)
  double wheel_max = 0;         // max Q, N
  double lateral = 0;           // max |lateral wheel force|, N
  double carbody_acc = 0;       // max |carbody vertical acceleration|, m/s²
  double rail = 0;              // max |rail vertical displacement| at the output point, m
  double slab = 0;              // max |structure displacement| (any DOF), m
  std::vector<double> wheel_series;  // Q of car 0, wheelset 0, left, every step
};

double totalWeight(const train::MultibodyTrain& t) {
  double w = 0;
  for (std::size_t c = 0; c < t.carCount(); ++c) w += t.car(c).model().totalMass() * vehicle::kGravity;
  return w;
}

int carbodyIndex(const vehicle::CarModel& m) {
  const auto& b = m.description().bodies;
  for (std::size_t i = 0; i < b.size(); ++i)
    if (b[i].name == "carbody") return static_cast<int>(i);
  return -1;
}

// Runs the case with the overrides and collects the peaks every macro step.
// Without the track (with_track false) the cars run on rigid rails, the same line otherwise.
Peaks run(std::vector<std::string> overrides, bool with_track = true) {
  app::CaseConfig cfg = app::loadCase(kCase, overrides);
  if (!with_track) cfg.track.reset();
  app::Simulation sim(cfg, 1);
  sim.initialize();
  const train::MultibodyTrain& train = *sim.multibodyTrain();
  const coupling::TrackAssembly* track = sim.track();
  EXPECT_EQ(with_track, track != nullptr);
  Peaks p;
  const auto steps = static_cast<long>(std::lround(cfg.simulation.duration / cfg.simulation.macro_step));
  for (long k = 0; k < steps; ++k) {
    sim.scheduler().step();
    for (std::size_t c = 0; c < train.carCount(); ++c) {
      const vehicle::Car& car = train.car(c);
      const vehicle::CarWorkspace& ws = car.workspace();
      for (std::size_t w = 0; w < ws.contact.size(); ++w)
        for (int s = 0; s < 2; ++s) {
          const vehicle::WheelForces& f = ws.contact[w].wheel[static_cast<std::size_t>(s)];
          const double Q0 = car.model().staticWheelLoad(static_cast<int>(w), s);
          p.wheel_dynamic = std::max(p.wheel_dynamic, std::abs(f.force[2] - Q0));
          p.wheel_max = std::max(p.wheel_max, f.force[2]);
          p.lateral = std::max(p.lateral, std::abs(f.force[1]));
        }
      const int cb = carbodyIndex(car.model());
      p.carbody_acc = std::max(p.carbody_acc, std::abs(car.a()(6 * cb + 2)));
    }
    p.wheel_series.push_back(train.car(0).workspace().contact[0].wheel[0].force[2]);
    if (track) {
      p.rail = std::max(p.rail, std::abs(track->rails->railMotion(0, 32.5).vertical));
      p.slab = std::max(p.slab, track->structure->displacement().cwiseAbs().maxCoeff());
    }
  }
  return p;
}

}  // namespace

// Static balance at t0: the cars stand on the deflected rails with their static wheel loads.
//  - The cars' static wheel loads (linear statics of their load paths, vehicle README) add up to
//    the train's weight: 1e-9, the statics' round-off.
//  - The loads handed to the rails are the cars' contact forces (the exchange loses nothing):
//    1e-12.
//  - Those contact forces, evaluated at speed, are the static loads: each wheel's static approach
//    is solved rolling at the train's speed (CarOptions::static_speed), with the vertical
//    component of its spin creep force (≈ 11 N a wheel; solved at rest it put 87.7 N = 8.4e-5 of
//    the weight too much on the rails). Measured 3e-9; bound 1e-8, the patch-shape table's 1e-9
//    (the time-domain contact's Hertz shapes, wheelset_contact.hpp) with a margin.
//  - The foundation's reaction (subgrade under the base plates) in the static state equals the
//    fasteners' forces on the seats (the structure's static solve: 1e-6 is the bound) and
//    the wheel loads less what the rails' modal truncation (sine modes to 2 kHz, which vanish at
//    the window's simply supported ends) and those ends carry: measured 1.28e-5 (+13.3 N), bound
//    1e-4 (as in TrackCoupled.StaticPreloadStartsAStandingAxle…). With the vertical cut-off at
//    4 kHz it is −3.2e-6, at 8 kHz the same (measured by hand): the floor of the sine basis and
//    the window's ends, not the 1e-6. The structure has no self-weight (its
//    dynamics are about the self-weight equilibrium), so this is the train's share of the
//    reactions; the track's and girders' own weight is in equilibrium by construction.
TEST(TrainTrack, WheelLoadsOnTheRailsBalanceTheTrainsWeight) {
  // A longer window than the dynamic tests', with the rear wheelset 20 m from the rails'
  // simply supported window start: a pinned rail end under the slabs' deflection bowl carries
  // part of it (≈ 6e-5 of the load with the rear wheelset 8 m from it).
  const app::CaseConfig cfg = app::loadCase(kCase, {"line.irregularity.scale=0", "track.slab_count=16", "multibody_train.start=55.0"});
  app::Simulation sim(cfg, 1);
  sim.initialize();
  const train::MultibodyTrain& t = *sim.multibodyTrain();
  const double W = totalWeight(t);
  ASSERT_GT(W, 5e5);  // two cars of ≈ 50 t
  double static_sum = 0, contact_sum = 0, worst = 0;
  for (std::size_t c = 0; c < t.carCount(); ++c) {
    const vehicle::Car& car = t.car(c);
    for (std::size_t w = 0; w < car.model().wheelsets().size(); ++w)
      for (int s = 0; s < 2; ++s) {
        const double Q0 = car.model().staticWheelLoad(static_cast<int>(w), s);
        const double Q = car.workspace().contact[w].wheel[static_cast<std::size_t>(s)].force[2];
        static_sum += Q0;
        contact_sum += Q;
        worst = std::max(worst, std::abs(Q - Q0));
      }
  }
  // Every wheel keeps its static load on the deflected rails (the bodies were lowered rigidly,
  // the suspensions and contact approaches unchanged): measured 1e-3 N or less, bound 1 N. A
  // lowering that tilted the bogies the wrong way would load the primary springs by k·Δz ≈
  // 2.35 MN/m × (rail sag difference between the two wheelsets, tenths of a mm) ≈ 100 N; a static
  // approach solved at rest would leave the spin creep's ≈ 11 N.
  std::printf("static balance: largest |Q - Q0| of a wheel %.2e N\n", worst);
  EXPECT_LT(worst, 1.0);
  const double rails = sim.track()->railLoadSum();
  std::printf("static balance: weight %.3f N, static loads %.3f N, contact forces %.3f N, on the rails %.3f N\n", W, static_sum, contact_sum, rails);
  EXPECT_NEAR(static_sum, W, 1e-9 * W);
  EXPECT_NEAR(rails, contact_sum, 1e-12 * W);
  EXPECT_NEAR(rails, W, 1e-8 * W);
  const track::TrackStructure& st = *sim.track()->structure;
  // The static state's forces: zero velocities (the rails start with the rates of the travelling
  // bowl, whose pad damping forces are not part of the statics).
  const Vector vs0 = Vector::Zero(st.model().dofCount());
  const double reaction = st.model().foundationVerticalReaction(st.displacement(), vs0, 0.0);
  const track::Rail& rail = *sim.track()->rails;
  const Vector vr0 = Vector::Zero(rail.model().dofCount());
  double fasteners = 0;
  std::vector<track::FastenerForce> f(rail.model().supportCount());
  for (int side = 0; side < 2; ++side) {
    rail.model().fastenerForces(side, rail.displacement(), vr0, f);
    for (const auto& x : f) fasteners -= x.vertical;
  }
  std::printf("static balance: fasteners %.3f N, foundation reaction %.3f N\n", fasteners, reaction);
  EXPECT_NEAR(reaction, fasteners, 1e-6 * rails);
  EXPECT_NEAR(reaction, rails, 1e-4 * rails);
  // The static state is deflected: the rails sag under the wheels (≈ 1 mm on a CRTS II
  // embankment, track_bridge.md) — a preload that did nothing would leave them at zero.
  const double x = sim.track()->car_wheels->wheelsetPosition(0, 0, 0.0);
  const double w = sim.track()->rails->railMotion(0, x).vertical;
  EXPECT_LT(w, -2e-4);
  EXPECT_GT(w, -3e-3);
}

// The cars start on the deflected rails without a start transient. The wheel force on perfect
// rails is not constant (the wheels pass discrete supports every 0.65 m and slab joints every
// 6.5 m), so the start is judged against the same train arriving from 9.72 m (0.1 s) further
// back: at the same instant at the same place both runs must give the same wheel forces once
// the reference's own start has decayed (the slabs on the subgrade, the slowest track mode,
// ≈ 36 Hz at ζ ≈ 0.17: e^(−0.17·2π·36·0.1) ≈ 2 % of its start after 0.1 s). A static start is
// not the moving state: in the run-in reference the wheel at that place carries Q0 + 1.8 kN
// (2.8 %: the travelling load's dynamic part over the discrete supports), and that mismatch
// rings the wheelset-on-track (P2) mode, ≈ 60 Hz, to about twice its size. Bound: 10 % of Q0
// over the first 50 ms (measured 6.1 %); from an undeflected track the difference must exceed
// 50 % (the train drops onto the track: measured 97 %), and the static start must be at least
// ten times closer.
TEST(TrainTrack, StaticStartHasNoStartTransient) {
  const std::vector<std::string> flat = {"line.irregularity.scale=0"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> o = flat;
    o.insert(o.end(), extra.begin(), extra.end());
    return o;
  };
  const Peaks ref = run(with({"simulation.duration=0.15"}));
  const Peaks pre = run(with({"simulation.duration=0.05", "multibody_train.start=52.72222222222222"}));
  const Peaks cold = run(with({"simulation.duration=0.05", "multibody_train.start=52.72222222222222", "track.static_preload=false"}));
  ASSERT_EQ(ref.wheel_series.size(), 1500u);
  ASSERT_EQ(pre.wheel_series.size(), 500u);
  double d_pre = 0, d_cold = 0;
  for (std::size_t k = 0; k < pre.wheel_series.size(); ++k) {
    d_pre = std::max(d_pre, std::abs(pre.wheel_series[k] - ref.wheel_series[k + 1000]));
    d_cold = std::max(d_cold, std::abs(cold.wheel_series[k] - ref.wheel_series[k + 1000]));
  }
  const double Q0 = ref.wheel_series.front();
  std::printf("start transient against a run-in of 0.1 s: %.1f N with the static start, %.1f N from an undeflected track (Q0 %.0f N)\n",
              d_pre, d_cold, Q0);
  EXPECT_LT(d_pre, 0.10 * Q0);
  EXPECT_GT(d_cold, 0.5 * Q0);
  EXPECT_LT(10 * d_pre, d_cold);
}

// The ×1000 track of the rigid-track limit (below): rails, pads, mortar, slabs, base plates and
// subgrade 1000 times stiffer.
namespace {
std::vector<std::string> thousandfoldStiffTrack() {
  return {
      "track.rail.section.youngs_modulus=2.059e14",          "track.rail.section.shear_modulus=7.9e13",
      "track.rail.fasteners.vertical_stiffness=6.0e10",      "track.rail.fasteners.lateral_stiffness=1.5e10",
      "track.slab.mortar.vertical_stiffness=9.0e11",         "track.slab.mortar.horizontal_stiffness=1.0e11",
      "track.slab.youngs_modulus=3.9e13",                    "track.embankment.base_youngs_modulus=3.0e13",
      "track.embankment.subgrade_stiffness=6.0e10",          "track.embankment.subgrade_horizontal_stiffness=2.6e9",
      // The same wave numbers as the flexible track (cut-offs × √1000): the frequencies scale,
      // torsion's too with G·K × 1000 (before 2026-12-24 G·K stayed, and the torsion cut-off
      // asked for every wave number, silently capped at 400 modes).
      "track.rail.section.torsional_rigidity=1.9587e8",
      "track.rail.modes.max_frequency_vertical=63246",       "track.rail.modes.max_frequency_lateral=31623",
      "track.rail.modes.max_frequency_torsion=31623",
      // The slabs' heave on the stiff mortar is at ≈ 6.7 kHz: the rail–seat exchange must run at
      // the rails' step (its contraction argument needs the seat's dynamics resolved, ω H_s < 1;
      // subsystems/track README), else the seats' unresolved response grows.
      "track.substructure_interval=1",                       "track.integrator.max_step=1.0e-4"};
}

// The rigid-track limit: peak wheel force, its dynamic part and the carbody acceleration
// within 2 % of the rigid-track run's peaks, and the whole history of wheel 0 of car 0 within 2 %
// of its peak at every step, not only the peak.
void expectTheRigidTrackLimit(const Peaks& flex, const Peaks& rigid) {
  EXPECT_NEAR(flex.wheel_max, rigid.wheel_max, 0.02 * rigid.wheel_max);
  EXPECT_NEAR(flex.wheel_dynamic, rigid.wheel_dynamic, 0.02 * rigid.wheel_max);
  EXPECT_NEAR(flex.carbody_acc, rigid.carbody_acc, 0.02 * rigid.carbody_acc);
  ASSERT_EQ(flex.wheel_series.size(), rigid.wheel_series.size());
  double diff = 0;
  for (std::size_t i = 0; i < flex.wheel_series.size(); ++i) diff = std::max(diff, std::abs(flex.wheel_series[i] - rigid.wheel_series[i]));
  EXPECT_LT(diff, 0.02 * rigid.wheel_max);
}
}  // namespace

// Rigid-track limit: with rails, pads, mortar, slabs, base plates and subgrade 1000 times
// stiffer the track deflects ≈ 1 µm, so the same cars on the same irregular line must give the rigid-track
// run's wheel forces and carbody accelerations. The bound: 2 % of their peaks.
TEST(TrainTrack, VeryStiffTrackReproducesTheRigidTrack) {
  const std::vector<std::string> stiff = thousandfoldStiffTrack();
  const Peaks flex = run(stiff);
  // The same case without its track section: the cars on rigid rails.
  const Peaks rigid = run({}, false);
  std::printf("rigid limit: wheel dyn %.1f / %.1f N, lateral %.1f / %.1f N, carbody %.4f / %.4f m/s^2\n", flex.wheel_dynamic,
              rigid.wheel_dynamic, flex.lateral, rigid.lateral, flex.carbody_acc, rigid.carbody_acc);
  expectTheRigidTrackLimit(flex, rigid);
}

// The same rigid-track limit with the secant rails–structure exchange (coupling/track/README.md):
// on the ×1000 track the seats' modes are unresolved at 0.1 ms (pad-on-seat mode ω·H ≈ 4.6), where
// the midpoint predictor grows by 1.025 per step (diverged at 6.8 ms) and the secant contracts
// (0.78 per step, scripts/rail_seat_exchange_stability.py). It must run through and meet the
// issue's rigid-limit bounds (2 % of the peaks, as above).
TEST(TrainTrack, VeryStiffTrackWithTheSecantExchangeReproducesTheRigidTrack) {
  std::vector<std::string> stiff = thousandfoldStiffTrack();
  stiff.push_back("track.rail_seat_exchange=secant");
  const Peaks flex = run(stiff);
  const Peaks rigid = run({}, false);
  std::printf("[figure] rigid limit, secant exchange: wheel dyn %.1f / %.1f N, lateral %.1f / %.1f N, carbody %.4f / %.4f m/s^2, slab %.3e m\n",
              flex.wheel_dynamic, rigid.wheel_dynamic, flex.lateral, rigid.lateral, flex.carbody_acc, rigid.carbody_acc, flex.slab);
  expectTheRigidTrackLimit(flex, rigid);
  // The track deflects ≈ 1 µm under the wheels at ×1000: a bounded exchange keeps the structure there.
  EXPECT_LT(flex.slab, 1e-4);
}

// Exchange convergence: the exchange interval and every step halved (macro step = the cars'
// Zhai step = the rails' step 50 µs, slabs 0.25 ms) change the peak wheel forces and the rail
// and slab responses by less than 1 % (the bound).
TEST(TrainTrack, HalvingTheExchangeIntervalChangesThePeaksByLessThanOnePercent) {
  const Peaks h = run({});
  const Peaks h2 = run({"simulation.macro_step=5.0e-5", "multibody_train.integrator.step=5.0e-5", "track.rail.integrator.max_step=5.0e-5",
                        "track.integrator.max_step=2.5e-4"});
  std::printf("convergence: wheel max %.1f / %.1f N, dyn %.1f / %.1f N, rail %.4e / %.4e m, slab %.4e / %.4e m\n", h.wheel_max,
              h2.wheel_max, h.wheel_dynamic, h2.wheel_dynamic, h.rail, h2.rail, h.slab, h2.slab);
  EXPECT_NEAR(h.wheel_max, h2.wheel_max, 0.01 * h2.wheel_max);
  EXPECT_NEAR(h.lateral, h2.lateral, 0.01 * h2.lateral);
  EXPECT_NEAR(h.rail, h2.rail, 0.01 * h2.rail);
  EXPECT_NEAR(h.slab, h2.slab, 0.01 * h2.slab);
}

namespace {

// For the before/after figure: a coupling, added after RailMotionUnderWheels, that takes the
// rails' longitudinal velocity out of the cars' rail input again before they advance (the cars
// as they were before it was handed to them).
class DropLongitudinalRailVelocity final : public Coupling {
 public:
  explicit DropLongitudinalRailVelocity(train::MultibodyTrain& t) : Coupling("drop_longitudinal", 1), train_(t) {}
  void exchange(double) override {
    for (std::size_t c = 0; c < train_.carCount(); ++c)
      for (auto& r : train_.car(c).railInput()) r.longitudinal_velocity = 0.0;
  }
  std::vector<const Component*> targets() const override { return {&train_}; }
  std::vector<const Component*> sources() const override { return {&train_}; }  // rewrites the cars' own inputs

 private:
  train::MultibodyTrain& train_;
};

struct LongitudinalRun {
  double W_car = 0, W_rail = 0;   // J: Σ F_x u̇_head H with the car's input / the rail's trapezoid
  double F_max = 0, F_rms = 0;    // N, the wheels' longitudinal contact force on the rails
  double u_max = 0;               // m/s, largest |u̇_head| at a wheel
  double input_vs_rail = 0;       // m/s, the car's input against the rail's own value
};

LongitudinalRun longitudinalRun(bool feed) {
  const app::CaseConfig cfg = app::loadCase(kCase, {});
  app::Simulation sim(cfg, 1);
  train::MultibodyTrain& train = const_cast<train::MultibodyTrain&>(*sim.multibodyTrain());
  DropLongitudinalRailVelocity drop(train);
  if (!feed) sim.scheduler().add(drop);
  sim.initialize();
  const coupling::TrackAssembly& track = *sim.track();
  const double H = cfg.simulation.macro_step, h = track.rails->model().config().section.head_height;
  const std::vector<track::RailLoad>& loads = track.wheel_forces->loads();
  const std::size_t n = loads.size();
  std::vector<double> start(n), end(n);
  auto headVelocity = [&](std::vector<double>& out, double t) {
    for (std::size_t k = 0; k < n; ++k)
      out[k] = track.rails->railMotion(loads[k].rail, loads[k].positionAt(t)).headLongitudinalVelocity(h);
  };
  LongitudinalRun r;
  long samples = 0;
  headVelocity(start, sim.scheduler().time());
  const auto steps = static_cast<long>(std::lround(cfg.simulation.duration / H));
  for (long s = 0; s < steps; ++s) {
    sim.scheduler().step();
    headVelocity(end, sim.scheduler().time());
    std::size_t k = 0;
    for (std::size_t c = 0; c < train.carCount(); ++c) {
      vehicle::Car& car = train.car(c);
      const auto input = car.railInput();
      for (std::size_t i = 0; i < input.size(); ++i, ++k) {
        const double F = loads[k].longitudinal;  // on the rail, = −(force on the wheel)
        EXPECT_EQ(F, -car.workspace().contact[i / 2].wheel[i % 2].force[0]);
        const double u_in = input[i].longitudinal_velocity;
        if (feed) r.input_vs_rail = std::max(r.input_vs_rail, std::abs(u_in - start[k]));
        r.W_car += F * u_in * H;
        r.W_rail += F * 0.5 * (start[k] + end[k]) * H;
        r.F_max = std::max(r.F_max, std::abs(F));
        r.F_rms += F * F;
        r.u_max = std::max(r.u_max, std::abs(start[k]));
        ++samples;
      }
    }
    std::swap(start, end);
  }
  r.F_rms = std::sqrt(r.F_rms / static_cast<double>(samples));
  return r;
}

}  // namespace

// The wheels' longitudinal power (coupling/track/cars_on_rails): every wheel's longitudinal
// contact force does the work F_x·u̇_head on the rail, u̇_head = u̇ − h·ψ̇ the running surface's
// material velocity, and the car now takes the same velocity into its creepage, so the power the
// car's contact hands the rail is the power the rail receives. Car side: Σ F_x·u̇_head with the
// u̇_head each car was given for the step (its rail input) and the force of its new state; rail
// side: the work of the moving longitudinal loads (F_x with h·F_x, whose modal power is F_x·u̇_head
// exactly: RailAxial.HeadLongitudinalVelocityIsTheWorkConjugate…) over the rails' step, by the
// trapezoidal rule on the rails' own states at both ends of each step. The car is handed the
// rail's head velocity at the step's start, so the two differ by the exchange's half-step lag,
// ½H Σ F_x (u̇_head,n+1 − u̇_head,n), first order in H. Without the feed (the cars as before) the
// car side has no such term at all: the rail's work is not taken from any car.
// Run: the two-car case's 0.15 s with the irregularities (the longitudinal creep forces of the
// free-rolling wheelsets: curving on the irregular line, spin creep, and the rails' own
// longitudinal motion now in the creepage). The multibody cars brake through their carbodies
// (subsystems/train), not through the wheels, so no braking torque reaches the contact here.
TEST(TrainTrack, WheelsAndRailsExchangeTheSameLongitudinalPower) {
  const LongitudinalRun with = longitudinalRun(true), without = longitudinalRun(false);
  const double V = 97.2222222222222;
  for (const auto* r : {&with, &without})
    std::printf("longitudinal power over 0.15 s %s the rails' velocity in the creepage: car side %.6e J, rail side %.6e J (difference %.3e J); "
                "|F_x| largest %.1f N, rms %.1f N; largest |u_head_dot| %.3e m/s (creepage %.2e)\n",
                r == &with ? "with" : "without", r->W_car, r->W_rail, r->W_rail - r->W_car, r->F_max, r->F_rms, r->u_max, r->u_max / V);
  std::printf("the car's input against the rail's own head velocity: %.1e m/s\n", with.input_vs_rail);
  // The car was handed the rail's own head velocity at the step's start (no ground motion here):
  // the same sums but for the wheelset chainage's rounding (x_ref + V(t − t_ref) against the
  // car's chainage + offset).
  EXPECT_LT(with.input_vs_rail, 1e-12 * std::max(with.u_max, 1e-6));
  // The rail's longitudinal motion reaches the wheels (the run is not trivially zero).
  EXPECT_GT(with.u_max, 1e-4);
  EXPECT_GT(std::abs(with.W_rail), 0.0);
  // The lag is small against the work exchanged: measured 0.30 % (−2.0e-3 of −0.691 J) at
  // H = 0.1 ms; bound 1 %. (The lag is first order in H; the bound is the exchange-convergence
  // test's 1 % for the other exchanged quantities, not derived from this run.)
  EXPECT_LT(std::abs(with.W_rail - with.W_car), 0.01 * std::abs(with.W_rail));
  // Without the feed the car side is zero: the rails' work came from nowhere.
  EXPECT_EQ(without.W_car, 0.0);
  EXPECT_GT(std::abs(without.W_rail), 0.0);
}

// An embankment → viaduct transition (track.foundation: transition): the slabs before the
// abutment rest on base plates on the subgrade, the others on the girders.
//  - In the static state the subgrade and the bearings together carry the wheel loads (1e-4, as
//    the balance above).
//  - Away from the abutment each side is its own foundation: the rear bogie, on the embankment
//    10 m before the abutment, sits on the rails exactly as on an all-embankment track (its
//    base plates and slabs are the same and the rail's bowl decays as e^(−βx), β ≈ 1.37 /m on
//    these pads: e^(−1.37·12) ≈ 7e-8 from the deck's nearest wheelset), so the rail under it
//    deflects the same within 0.1 % (round-off and the truncated modes' reach).
//  - Across the abutment the deflection changes: under the lead wheelset, 32.5 m into the deck
//    over the first pier, the rail sags less than on the soft subgrade (the mortar on the
//    girder, 900 MN/m³, against 60 MN/m³ of subgrade) — the support stiffness jumps there.
TEST(TrainTrack, EmbankmentToViaductTransitionCarriesTheTrainOnBothFoundations) {
  const std::string file = std::string(HSTSIM_SOURCE_DIR) + "/tests/train_track/cases/two_cars_transition.yaml";
  // A longer window, the rear wheelset 20 m from its simply supported start (see the balance
  // test above).
  const std::vector<std::string> o = {"line.irregularity.scale=0", "track.slab_count=16", "bridge.spans=[32,32,32]", "multibody_train.start=55.0"};
  const app::CaseConfig cfg = app::loadCase(file, o);
  app::Simulation sim(cfg, 1);
  sim.initialize();
  const track::TrackStructure& st = *sim.track()->structure;
  ASSERT_NE(st.model().viaduct(), nullptr);
  const Vector vs0 = Vector::Zero(st.model().dofCount());
  const double reaction = st.model().foundationVerticalReaction(st.displacement(), vs0, 0.0);
  const double rails = sim.track()->railLoadSum();
  std::printf("transition: reaction (subgrade + bearings) %.1f N, wheel loads %.1f N\n", reaction, rails);
  EXPECT_NEAR(reaction, rails, 1e-4 * rails);
  const coupling::CarWheels& wheels = *sim.track()->car_wheels;
  const double x_front = wheels.wheelsetPosition(0, 0, 0.0), x_rear = wheels.wheelsetPosition(1, wheels.wheelsetCount(1) - 1, 0.0);
  ASSERT_GT(x_front, cfg.bridge->start + 30.0);
  ASSERT_LT(x_rear, cfg.bridge->start - 10.0);
  const double w_front = sim.track()->rails->railMotion(0, x_front).vertical, w_rear = sim.track()->rails->railMotion(0, x_rear).vertical;
  // The same cars on the same slabs, all on the embankment.
  app::CaseConfig emb = cfg;
  emb.bridge.reset();
  emb.track->foundation = track::Foundation::kEmbankment;
  app::Simulation se(emb, 1);
  se.initialize();
  const double w_emb = se.track()->rails->railMotion(0, x_rear).vertical;
  std::printf("transition: rail under the lead wheelset (deck) %.5e m, rear (embankment) %.5e m, all-embankment track %.5e m\n", w_front, w_rear, w_emb);
  EXPECT_NEAR(w_rear, w_emb, 1e-3 * std::abs(w_emb));
  EXPECT_GT(w_front, w_rear + 1e-4);
}

// Flexible carbodies on the flexible track: the cars' modal coordinates are part of their state
// and respond, and the wheel forces stay those of the rigid carbodies within 2 % of their peak
// (the carbody modes, 9–16 Hz, sit far below the wheel–track dynamics, 40 Hz – 1 kHz, that make
// the dynamic wheel load; the car's own rigid-vs-flexible check on rigid track found its floor
// accelerations, not its wheel forces, changed: vehicle README).
TEST(TrainTrack, FlexibleCarbodiesRideOnTheFlexibleTrack) {
  const std::string file = std::string(HSTSIM_SOURCE_DIR) + "/tests/train_track/cases/two_flexible_cars_embankment.yaml";
  app::CaseConfig cfg = app::loadCase(file, {"simulation.duration=0.1"});
  app::Simulation sim(cfg, 1);
  sim.initialize();
  const train::MultibodyTrain& t = *sim.multibodyTrain();
  ASSERT_GT(t.car(0).model().modeCount(), 0);
  double eta = 0, flex_peak = 0;
  for (int k = 0; k < 1000; ++k) {
    sim.scheduler().step();
    for (std::size_t c = 0; c < t.carCount(); ++c) {
      const vehicle::Car& car = t.car(c);
      const int n = 6 * car.model().bodyCount();
      for (int m = 0; m < car.model().modeCount(); ++m) eta = std::max(eta, std::abs(car.q()(n + m)));
      for (const auto& w : car.workspace().contact)
        for (const auto& f : w.wheel) flex_peak = std::max(flex_peak, f.force[2]);
    }
  }
  const Peaks rigid = run({"simulation.duration=0.1"});
  std::printf("flexible carbodies: max |eta| %.3e, wheel peak %.1f N (rigid carbodies %.1f N)\n", eta, flex_peak, rigid.wheel_max);
  EXPECT_GT(eta, 0.0);
  EXPECT_NEAR(flex_peak, rigid.wheel_max, 0.02 * rigid.wheel_max);
}

// Earthquake: ground → piers → girders → slabs → rails → wheels. The cars start in the static
// state under the ground's displacement at t0 (the quasi-static state the structure starts in):
// every wheelset stands on the absolute rail. With wave passage (apparent velocity 150 m/s) the
// ground at the lead and the rear wheelsets (45 m apart, 0.3 s of travel) differs by 6 mm, and
// each wheelset stands at the ground's displacement at its own chainage, up to the deck's
// spanning between its supports (the bound below) — a single ground point for the train would
// miss the rear one by the whole 6 mm. Then 30 ms of the run keep every wheelset on its rails
// without a derailment.
TEST(TrainTrack, EarthquakeWithWavePassageReachesTheWheelsThroughTheTrack) {
  const std::string file = std::string(HSTSIM_SOURCE_DIR) + "/tests/train_track/cases/two_cars_viaduct_sliding.yaml";
  const std::string quake = std::string("earthquake={file: ") + HSTSIM_SOURCE_DIR +
                            "/cases/data/elcentro_1940_S90W_USACA47.035.txt, format: caltech_vol2, component: S90W, direction: lateral, "
                            "target_pga: 1.96133, start_time: -11.0, apparent_velocity: 150.0, formulation: absolute, baseline: {highpass_hz: 0.1}}";
  const app::CaseConfig cfg = app::loadCase(file, {quake, "simulation.duration=0.03"});
  app::Simulation sim(cfg, 1);
  sim.initialize();
  const train::MultibodyTrain& t = *sim.multibodyTrain();
  const track::RailModal& rails = sim.track()->rails->model();
  const coupling::CarWheels& wheels = *sim.track()->car_wheels;
  auto wheelset = [&](std::size_t car, std::size_t w) {  // chainage and lateral displacement
    const vehicle::Car& c = t.car(car);
    return std::pair<double, double>{wheels.wheelsetPosition(car, w, 0.0), c.q()(6 * c.model().wheelsets()[w] + 1)};
  };
  const auto [x_lead, y_lead] = wheelset(0, 0);
  const auto [x_rear, y_rear] = wheelset(1, wheels.wheelsetCount(1) - 1);
  const double g_lead = rails.groundState(track::RailDirection::kLateral, x_lead, 0.0).displacement;
  const double g_rear = rails.groundState(track::RailDirection::kLateral, x_rear, 0.0).displacement;
  std::printf("earthquake at t0: ground %.3f / %.3f mm, wheelsets %.3f / %.3f mm (lead / rear)\n", 1e3 * g_lead, 1e3 * g_rear, 1e3 * y_lead,
              1e3 * y_rear);
  EXPECT_GT(std::abs(g_lead - g_rear), 1e-3);  // the wave passage matters here
  // The deck does not follow the ground at every chainage: a simply supported girder follows the
  // line through its supports' motions, which differs from the travelling ground displacement
  // u_g(x − c t) by up to (L²/8)·|u_g''| = (L²/8)·|a_g|/c² (a span L = 32 m; u'' = ü/c² for a
  // travelling wave); plus the rails' and the piers' own deflection (≤ 0.2 mm here).
  auto bound = [&](double x) {
    const double a = rails.groundState(track::RailDirection::kLateral, x, 0.0).acceleration;
    return 32.0 * 32.0 / 8.0 * std::abs(a) / (150.0 * 150.0) + 2e-4;
  };
  std::printf("earthquake at t0: bounds %.3f / %.3f mm\n", 1e3 * bound(x_lead), 1e3 * bound(x_rear));
  EXPECT_NEAR(y_lead, g_lead, bound(x_lead));
  EXPECT_NEAR(y_rear, g_rear, bound(x_rear));
  // A wheelset beyond the table's ±12 mm relative to its rails, or a wheel lifted past its flange,
  // is the car's derailment record.
  for (int k = 0; k < 300; ++k) {
    sim.scheduler().step();
    for (std::size_t c = 0; c < t.carCount(); ++c) ASSERT_FALSE(t.car(c).derailment().occurred) << "car " << c << " at step " << k;
  }
}

namespace {

const std::string kCrosswindCase = std::string(HSTSIM_SOURCE_DIR) + "/tests/train_track/cases/two_cars_viaduct_crosswind.yaml";

// One crosswind run's record, every macro step.
struct CrosswindRun {
  std::vector<std::vector<double>> unloading;  // per bogie of the train, the mean windward ΔQ/Q0 every step
  double rail_lateral = 0;         // at the end: Σ lateral loads handed to the rails, N (+y)
  double wheel_lateral = 0;        // at the end: Σ lateral contact forces on the wheels, N (+y)
  double aero_lateral = 0;         // at the end: Σ aerodynamic side forces on the cars, N (+y, track axes)
  double inertia_lateral = 0;      // at the end: Σ m ÿ over every body of the train, N
};

// Wind from the left: the windward wheels are the left ones (side 0). Bogie b of a car carries
// wheelsets 2b and 2b + 1.
CrosswindRun runCrosswind(const std::vector<std::string>& overrides, bool with_track) {
  app::CaseConfig cfg = app::loadCase(kCrosswindCase, overrides);
  if (!with_track) cfg.track.reset(), cfg.bridge.reset();
  app::Simulation sim(cfg, 1);
  sim.initialize();
  const train::MultibodyTrain& train = *sim.multibodyTrain();
  EXPECT_EQ(with_track, sim.track() != nullptr);
  EXPECT_NE(sim.aerodynamicLoads(), nullptr);
  CrosswindRun r;
  const auto steps = static_cast<long>(std::lround(cfg.simulation.duration / cfg.simulation.macro_step));
  for (long k = 0; k < steps; ++k) {
    sim.scheduler().step();
    std::size_t bogie = 0;
    for (std::size_t c = 0; c < train.carCount(); ++c) {
      const vehicle::Car& car = train.car(c);
      const auto& contact = car.workspace().contact;
      for (std::size_t b = 0; 2 * b + 1 < contact.size(); ++b) {
        double mean = 0;
        for (std::size_t w = 2 * b; w < 2 * b + 2; ++w) {
          const double Q0 = car.model().staticWheelLoad(static_cast<int>(w), 0);
          mean += 0.5 * (Q0 - contact[w].wheel[0].force[2]) / Q0;
        }
        if (r.unloading.size() <= bogie) r.unloading.emplace_back();
        r.unloading[bogie++].push_back(mean);
      }
    }
  }
  for (std::size_t c = 0; c < train.carCount(); ++c) {
    const vehicle::Car& car = train.car(c);
    for (const auto& w : car.workspace().contact)
      for (const auto& f : w.wheel) r.wheel_lateral += f.force[1];
    const auto& bodies = car.model().description().bodies;
    for (std::size_t i = 0; i < bodies.size(); ++i) r.inertia_lateral += bodies[i].mass * car.a()(static_cast<Index>(6 * i + 1));
    r.aero_lateral += sim.aerodynamicLoads()->load(c).at_reference[1];
  }
  if (with_track)
    for (const track::RailLoad& l : sim.track()->wheel_forces->loads()) r.rail_lateral += l.lateral;
  return r;
}

}  // namespace

// Aerodynamic loads on the cars on the flexible line (coupling/aero_car through the track
// assembly): the two cars on a very stiff track on a very stiff viaduct (rails, pads, mortar, slabs
// and girders 1000 times stiffer, rigid piers and bearings) under a constant crosswind, ramped in
// over 0.4 s, against the same cars on rigid track under the same wind (the same deck height, so
// the same air), perfect rails:
//  - the EN 14067-6 quantity, each bogie's mean windward ΔQ/Q0 after the criterion's 2 Hz
//    low-pass, agrees at every step within 0.02: the rigid-limit bound (2 % of the wheel
//    force, VeryStiffTrackReproducesTheRigidTrack) in units of Q0. Measured 0.0095 over the run
//    and 0.0056 at its end (values ≈ 0.40); the unfiltered series differ by up to 0.032 (the stiff
//    track's support passing and window shifts);
//  - the wind load reaches the rails: the lateral loads handed to the rails are the wheels'
//    contact forces (the exchange loses nothing: 1e-9 of the side force) and balance the
//    aerodynamic side force less the train's lateral inertia Σ m ÿ (Newton for the whole train,
//    the car ends internal; 0.2 s after the ramp the carbodies still sway). The car model's
//    equations are linearised about the track frame: the load turned into the rolled carbody's
//    axes tilts the lift (≈ 25 kN on the two cars) by the roll (≈ 0.02 rad), ≈ 0.5 kN against a
//    side force of 72 kN: bound 2 % of the side force.
TEST(TrainTrack, CrosswindOnAVeryStiffViaductGivesTheRigidTrackUnloadingAndReachesTheRails) {
  const std::vector<std::string> stiff = {
      "line.irregularity.scale=0",
      "track.rail.section.youngs_modulus=2.059e14",          "track.rail.section.shear_modulus=7.9e13",
      "track.rail.fasteners.vertical_stiffness=6.0e10",      "track.rail.fasteners.lateral_stiffness=1.5e10",
      "track.slab.mortar.vertical_stiffness=9.0e11",         "track.slab.mortar.horizontal_stiffness=1.0e11",
      "track.slab.youngs_modulus=3.9e13",
      "bridge.girder.youngs_modulus=3.45e13",                "bridge.girder.shear_modulus=1.4375e13",
      "bridge.piers.model=rigid",                            "bridge.bearings.rigid=true",
      "track.rail.section.torsional_rigidity=1.9587e8",  // G·K × 1000 as E and G: the torsion cut-off's wave numbers too
      "track.rail.modes.max_frequency_vertical=63246",       "track.rail.modes.max_frequency_lateral=31623",
      "track.rail.modes.max_frequency_torsion=31623",
      "track.substructure_interval=1",                       "track.integrator.max_step=1.0e-4"};
  const CrosswindRun flex = runCrosswind(stiff, true);
  const CrosswindRun rigid = runCrosswind({"line.irregularity.scale=0"}, false);
  ASSERT_EQ(flex.unloading.size(), 4u);
  ASSERT_EQ(rigid.unloading.size(), 4u);
  const double fs = 1.0 / 1.0e-4;  // the macro step
  double diff = 0, raw = 0, end_flex = 0, end_rigid = 0;
  for (std::size_t b = 0; b < 4; ++b) {
    ASSERT_EQ(flex.unloading[b].size(), rigid.unloading[b].size());
    const std::vector<double> f = signal::lowpassZeroPhase(flex.unloading[b], fs, 2.0), g = signal::lowpassZeroPhase(rigid.unloading[b], fs, 2.0);
    for (std::size_t i = 0; i < f.size(); ++i) {
      diff = std::max(diff, std::abs(f[i] - g[i]));
      raw = std::max(raw, std::abs(flex.unloading[b][i] - rigid.unloading[b][i]));
    }
    end_flex = std::max(end_flex, f.back());
    end_rigid = std::max(end_rigid, g.back());
  }
  std::printf("[figure] crosswind, very stiff viaduct vs rigid track: bogie mean windward dQ/Q0 (2 Hz) at the end %.4f / %.4f, "
              "largest difference %.2e (unfiltered %.2e)\n", end_flex, end_rigid, diff, raw);
  std::printf("[figure] lateral balance: rails %.1f N, wheels %.1f N, aerodynamic side force %.1f N, inertia %.1f N\n", flex.rail_lateral,
              flex.wheel_lateral, flex.aero_lateral, flex.inertia_lateral);
  EXPECT_GT(end_rigid, 0.2);  // the wind unloads the windward wheels
  EXPECT_LT(diff, 0.02);
  const double F = std::abs(flex.aero_lateral);
  EXPECT_NEAR(flex.rail_lateral, -flex.wheel_lateral, 1e-9 * F);
  EXPECT_NEAR(flex.rail_lateral, flex.aero_lateral - flex.inertia_lateral, 0.02 * F);
}
