// Pantograph on the roof of a multibody car (coupling/pantograph_car, issue 15) against
// independent references:
//  - the fixed-base limit: on a car standing still (its component never advances, so its state
//    stays the static equilibrium q = 0) the pantograph–catenary run is bitwise the fixed-base
//    run of cases/en50318_2002/300kmh.yaml (the same operations on the same numbers: base motion
//    0 + 0, lateral wire y − 0);
//  - the running car on rigid track without irregularity gives the fixed-base contact-force
//    statistics within 1 %;
//  - the base reaction: the carbody receives exactly minus the pantograph's base force
//    F0 + k2 (z_b − z_frame) + c2 (ż_b − ż_frame), with z_b the carbody point at the mount computed
//    here from the carbody's state, and Newton's law on the carbody: the change of its
//    accelerations by that load is −F/m, F·P_x/I_yy, −F·P_y/I_xx.
// Short runs on a three-span section of the EN 50318:2002 catenary (the library model with
// span_count 3) keep the default suite fast; the full cases are in test_pantograph_on_car_long.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "app/runner.hpp"
#include "app/simulation.hpp"
#include "coupling/pantograph_car/pantograph_on_car.hpp"
#include "coupling/pantograph_catenary/pantograph_contact.hpp"
#include "coupling/wheel_rail/vehicle_contact.hpp"
#include "hstsim/core/error.hpp"
#include "hstsim/core/signal.hpp"

#ifdef HSTSIM_PANTOGRAPH_CAR_LONG
#include <nlohmann/json.hpp>
#endif

namespace {

using namespace hstsim;

const std::string kSrc = HSTSIM_SOURCE_DIR;
const std::string kOnCar = kSrc + "/cases/pantograph_on_car/crh380a_car_en50318_300kmh.yaml";
const std::string kFixed = kSrc + "/cases/en50318_2002/300kmh.yaml";

// Three spans (0–180 m), the central one evaluated.
[[maybe_unused]] std::vector<std::string> shortSection(double duration) {
  return {"catenary.span_count=3", "current_collection.window=[60.0, 120.0]", "simulation.duration=" + std::to_string(duration)};
}

// A car that stands still: a component whose advance leaves the car's state alone.
class StandingCar final : public Component {
 public:
  explicit StandingCar(vehicle::Vehicle& v) : Component("standing_car"), v_(v) {}
  void initialize(double t0) override { v_.initialize(t0); }
  void beginSegment(double) override {}
  void advance(double, double) override {}
  void declareOutputs(OutputRecorder&) override {}
  void recordOutputs(OutputRecorder&) override {}
  void saveState(StateArchive&) const override {}
  void loadState(const StateArchive&) override {}

 private:
  vehicle::Vehicle& v_;
};

// The pantograph-on-car case assembled by hand, as app::Simulation does, with the car either
// running (its Vehicle component advances) or standing still.
struct Rig {
  app::CaseConfig cfg;
  line::Alignment alignment;
  wheel_rail::TableVehicleContact contact;
  vehicle::Vehicle vehicle;
  StandingCar standing;
  catenary::Catenary catenary;
  std::unique_ptr<pantograph::Pantograph> pantograph;
  std::unique_ptr<coupling::PantographCatenaryContact> wire;
  std::unique_ptr<coupling::PantographsOnCars> base;
  Scheduler scheduler;

  Rig(const app::CaseConfig& c, bool running)
      : cfg(c), alignment(cfg.line->alignment), contact(*cfg.wheel_rail), vehicle("vehicle", *cfg.vehicle, contact, alignment, nullptr),
        standing(vehicle), catenary("catenary", *cfg.catenary), scheduler(settings(cfg)) {
    pantograph::PantographConfig pc = cfg.pantographs.at(0);
    const auto window = app::evaluationWindow(cfg);
    const double working = coupling::meanWorkingHeight(catenary, window[0], window[1], pc.static_uplift);
    pc.reference_height = coupling::workingReferenceHeight(pc, working, cfg.couplings.pantograph_contact.stiffness);
    pantograph = std::make_unique<pantograph::Pantograph>(pc);
    wire = std::make_unique<coupling::PantographCatenaryContact>("pantograph_contact", cfg.couplings.pantograph_contact, catenary,
                                                                 std::vector<pantograph::Pantograph*>{pantograph.get()});
    wire->seatPantographs(cfg.simulation.start_time);
    const Component& cars = running ? static_cast<Component&>(vehicle) : static_cast<Component&>(standing);
    base = std::make_unique<coupling::PantographsOnCars>("pantograph_base", 1, cars, std::vector<vehicle::Car*>{&vehicle.car(0)},
                                                         std::vector<pantograph::Pantograph*>{pantograph.get()});
    if (running) scheduler.add(vehicle);
    else scheduler.add(standing);
    scheduler.add(*pantograph);
    scheduler.add(catenary);
    scheduler.add(*base);
    scheduler.add(*wire);
    scheduler.initialize();
  }
  static SchedulerSettings settings(const app::CaseConfig& c) {
    SchedulerSettings s;
    s.t0 = c.simulation.start_time;
    s.macro_step = c.simulation.macro_step;
    s.segment_steps = app::stepPlan(c).segment_steps;
    return s;
  }
};

long steps(const app::CaseConfig& c) { return static_cast<long>(std::lround(c.simulation.duration / c.simulation.macro_step)); }

// Runs through the application (runFixed: the fixed-base case).
struct Series {
  std::vector<double> force, strip;
  double base = 0;  // largest |z_base| of the run (0 on a fixed base)
};
// The first pantograph's contact force and strip displacement at every macro step of a case.
Series runCase(const std::string& file, const std::vector<std::string>& overrides) {
  const app::CaseConfig cfg = app::loadCase(file, overrides);
  app::Simulation sim(cfg, 1);
  sim.initialize();
  Series s;
  const pantograph::Pantograph& p = *sim.pantographs().at(0);
  for (long k = 0; k < steps(cfg); ++k) {
    sim.scheduler().step();
    s.force.push_back(p.model().contactForces()[0]);
    s.strip.push_back(p.stripDisplacement(0));
    s.base = std::max(s.base, std::abs(p.model().baseDisplacement()));
  }
  return s;
}
Series runFixed(const std::vector<std::string>& overrides) { return runCase(kFixed, overrides); }

}  // namespace

#ifndef HSTSIM_PANTOGRAPH_CAR_LONG
TEST(PantographOnCar, OnACarStandingStillTheRunIsBitwiseTheFixedBaseRun) {
  const auto o = shortSection(0.4);
  const Series fixed = runFixed(o);
  Rig rig(app::loadCase(kOnCar, o), false);
  // The case derived the pantograph's chainage and speed from the car: those of the fixed case.
  EXPECT_EQ(rig.pantograph->model().config().x0, 0.0);
  EXPECT_EQ(rig.pantograph->model().config().speed, 83.33333333333333);
  EXPECT_EQ(rig.pantograph->model().config().base_height, 4.0);
  ASSERT_EQ(static_cast<long>(fixed.force.size()), steps(rig.cfg));
  for (std::size_t k = 0; k < fixed.force.size(); ++k) {
    rig.scheduler.step();
    ASSERT_EQ(rig.pantograph->model().contactForces()[0], fixed.force[k]) << "step " << k;
    ASSERT_EQ(rig.pantograph->stripDisplacement(0), fixed.strip[k]) << "step " << k;
  }
  // The standing carbody receives minus the base force F0 + k2 (0 − z_frame) + c2 (0 − ż_frame)
  // (base at rest) of the pantograph's state at the exchange.
  rig.base->exchange(rig.scheduler.time());
  const auto& pc = rig.pantograph->model().config();
  const Index frame = rig.pantograph->model().stageDof(1);
  const double F = pc.static_uplift + pc.stages[1].stiffness * (0.0 - rig.pantograph->displacement()(frame)) +
                   pc.stages[1].damping * (0.0 - rig.pantograph->velocity()(frame));
  const auto& l = rig.vehicle.car(0).attachedLoads()[0];
  EXPECT_EQ(rig.base->baseForce(0), F);
  EXPECT_EQ(l[2], -F);
  EXPECT_EQ(l[4], -8.75 * F);  // −P_x f_z with P_x = −8.75 m, f_z = −F
}

namespace {
const std::string kWind = kSrc + "/tests/pantograph_car/cases/two_cars_pantograph_wind.yaml";
}  // namespace

// Two couplings on one carbody (the car's attached load as named slots): the rear car carries the
// pantograph's base reaction (slot "pantograph_base") and the aerodynamic load (slot
// "aerodynamics"). At every step the load the car's equations add is the sum of the two slots
// bitwise (slot order, one addition per component), the pantograph's slot is exactly its own
// base reaction (−F_b ẑ and its moment, as without wind), and the aerodynamic slot is the
// coupling's load about R moved to the CoG — both couplings' loads reach the carbody unchanged by
// the other.
TEST(PantographOnCar, AerodynamicLoadAndPantographBaseReactionAddOnTheCarbody) {
  const app::CaseConfig cfg = app::loadCase(kWind, {});
  app::Simulation sim(cfg, 1);
  sim.initialize();
  const vehicle::Car& car = sim.multibodyTrain()->car(1);
  ASSERT_EQ(car.attachedSlotCount(), 2u);
  int pan = -1, aero = -1;
  for (int s = 0; s < 2; ++s) (car.attachedSlotName(s) == "pantograph_base" ? pan : aero) = s;
  ASSERT_GE(pan, 0);
  ASSERT_EQ(car.attachedSlotName(aero), "aerodynamics");
  const int cb = car.model().description().carbody;
  const auto cbi = static_cast<std::size_t>(cb);
  const double Px = 8.75 - car.model().description().bodies[cbi].x0, Py = 0.1;
  double side = 0;
  for (long k = 0; k < steps(cfg); ++k) {
    sim.scheduler().step();
    const auto& sum = car.attachedLoads();
    const auto& a = car.attachedLoad(pan);
    const auto& b = car.attachedLoad(aero);
    for (std::size_t i = 0; i < sum.size(); ++i)
      for (std::size_t c = 0; c < 6; ++c) ASSERT_EQ(sum[i][c], a[i][c] + b[i][c]) << "body " << i << " component " << c << " step " << k;
    const double F = sim.pantographBase()->baseForce(0);
    EXPECT_EQ(a[cbi][2], -F);
    EXPECT_EQ(a[cbi][3], Py * -F);
    EXPECT_EQ(a[cbi][4], -Px * -F);
    EXPECT_EQ(a[cbi][0], 0.0);
    EXPECT_EQ(a[cbi][1], 0.0);
    // The aerodynamic side force (wind from the left: towards −y) is on the carbody, in its slot only.
    EXPECT_EQ(b[cbi][0] == 0.0 && b[cbi][1] == 0.0, k == 0) << "the ramp starts from zero at the first exchange";
    side = b[cbi][1];
  }
  const double Fy = sim.aerodynamicLoads()->load(1).at_reference[1];
  std::printf("[figure] rear car at the end: aerodynamic side force %.1f N (about R), in the carbody's slot %.1f N; base force %.1f N\n", Fy,
              side, sim.pantographBase()->baseForce(0));
  EXPECT_LT(Fy, -1e3);
  // The carbody's axes are rotated by its small roll and yaw (≈ 1e-3 rad): the side force there is
  // the track-axes one to 1 %.
  EXPECT_NEAR(side, Fy, 0.01 * std::abs(Fy));
}

// The pantograph's aerodynamic uplift from the apparent wind (coupling/pantograph_catenary): with a
// uniform head wind of U = 20 m/s (wind.mean.direction 0) the uplift on the strip is F_aero(v + U)
// exactly — the same polynomial at the air speed the coupling forms, v − (−U) — at the seating and
// at every exchange; a crosswind (direction 90°) leaves it F_aero(v) exactly (its along-track
// component U cos 90° ≈ 1.2e-15 m/s is below half an ulp of v); and a case whose wind has zero
// speed gives the no-wind run's contact force bitwise at every step (the same F_aero(v), the
// wires' drag adding exact zeros).
TEST(PantographOnCar, AerodynamicUpliftUsesTheApparentHeadWind) {
  const std::vector<std::string> still = {"simulation.duration=0.05", "aerodynamics.ramp=0.0"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> o = still;
    o.insert(o.end(), extra.begin(), extra.end());
    return o;
  };
  for (const auto& [direction, head] : {std::pair{0.0, 20.0}, std::pair{90.0, 0.0}}) {
    const app::CaseConfig cfg = app::loadCase(kWind, with({"wind.mean.direction=" + std::to_string(direction)}));
    app::Simulation sim(cfg, 1);
    const pantograph::PantographModel& m = sim.pantographs().at(0)->model();
    const double v = m.config().speed;
    const double expected = m.config().aero.at(v + head);
    EXPECT_EQ(m.aeroUplift(0), expected) << "seated, direction " << direction;
    sim.initialize();
    for (long k = 0; k < steps(cfg); ++k) {
      sim.scheduler().step();
      ASSERT_EQ(m.aeroUplift(0), expected) << "step " << k << ", direction " << direction;
    }
    std::printf("[figure] pantograph uplift, wind from %.0f deg: F_aero = %.4f N (still air at %.2f m/s: %.4f N)\n", direction, expected, v,
                m.config().aero.at(v));
  }
  // Zero wind speed against no wind section at all (neither with aerodynamic loads on the cars:
  // their drag at ψ = 0 is there without wind).
  auto contactForces = [&](bool wind) {
    app::CaseConfig c = app::loadCase(kWind, with({"wind.mean.speed=0.0"}));
    c.aerodynamics.reset();
    if (!wind) c.wind.reset();
    app::Simulation sim(c, 1);
    sim.initialize();
    const pantograph::Pantograph& p = *sim.pantographs().at(0);
    EXPECT_EQ(p.model().hasAirSpeed(), wind);
    std::vector<double> f;
    for (long k = 0; k < steps(c); ++k) {
      sim.scheduler().step();
      f.push_back(p.model().contactForces()[0]);
    }
    return f;
  };
  const std::vector<double> calm = contactForces(true), none = contactForces(false);
  ASSERT_EQ(calm.size(), none.size());
  for (std::size_t k = 0; k < calm.size(); ++k) ASSERT_EQ(calm[k], none[k]) << "step " << k;
  EXPECT_GT(none.back(), 50.0);  // in contact
}

TEST(PantographOnCar, BaseReactionIsMinusTheBaseForceAndMovesTheCarbodyByNewtonsLaw) {
  Rig rig(app::loadCase(kOnCar, shortSection(0.3)), true);
  const auto& pc = rig.pantograph->model().config();
  const vehicle::Car& car = rig.vehicle.car(0);
  const auto& d = car.model().description();
  const int cb = d.carbody;
  const vehicle::CarBody& body = d.bodies[static_cast<std::size_t>(cb)];
  ASSERT_EQ(body.name, "carbody");
  // The mount from the carbody's CoG: car coordinates minus the CoG (x0 = 0, h = 1.52 m).
  const double Px = pc.mount.x - body.x0, Py = pc.mount.y, Pz = pc.mount.height - body.height;
  EXPECT_EQ(Px, -8.75);
  EXPECT_NEAR(Pz, 4.0 - 1.52, 1e-15);
  const double k2 = pc.stages[1].stiffness, c2 = pc.stages[1].damping, F0 = pc.static_uplift;
  double moved = 0;
  for (long k = 0; k < steps(rig.cfg); ++k) {
    rig.scheduler.step();
    if ((k + 1) % 50 != 0) continue;
    // The exchange the scheduler runs at the next step's start (it only reads states).
    rig.base->exchange(rig.scheduler.time());
    const Vector& q = car.q();
    const Vector& v = car.v();
    const std::size_t i = 6 * static_cast<std::size_t>(cb);
    const double zb = q[i + 2] + q[i + 3] * Py - q[i + 4] * Px, zbdot = v[i + 2] + v[i + 3] * Py - v[i + 4] * Px;
    moved = std::max(moved, std::abs(zb));
    EXPECT_EQ(rig.pantograph->model().baseDisplacement(), zb);
    const Index frame = rig.pantograph->model().stageDof(1);
    const double F = F0 + k2 * (zb - rig.pantograph->displacement()(frame)) + c2 * (zbdot - rig.pantograph->velocity()(frame));
    // Same formula, other operand order: round-off of the ~120 N sum.
    EXPECT_NEAR(rig.base->baseForce(0), F, 1e-12 * 120.0);
    const auto& l = car.attachedLoads()[static_cast<std::size_t>(cb)];
    EXPECT_EQ(l[0], 0.0);
    EXPECT_EQ(l[1], 0.0);
    EXPECT_EQ(l[2], -rig.base->baseForce(0));
    EXPECT_EQ(l[3], Py * l[2]);
    EXPECT_EQ(l[4], -Px * l[2]);
    EXPECT_EQ(l[5], 0.0);
    // Newton on the carbody: evaluate the car at its state with the load and with the load
    // cancelled by an opposite external load; the difference of the carbody's accelerations is
    // the load over its mass and inertias (the other terms are the same state's).
    const int n = car.model().dofCount();
    Vector a1(n), a0(n), zd(car.model().internalCount());
    std::vector<vehicle::BodyLoad> none(static_cast<std::size_t>(car.model().bodyCount()), vehicle::BodyLoad{}), minus = none;
    for (std::size_t c = 0; c < 6; ++c) minus[static_cast<std::size_t>(cb)][c] = -l[c];
    car.evaluate(rig.scheduler.time(), q.data(), v.data(), car.internal().data(), none.data(), nullptr, a1.data(), zd.data());
    car.evaluate(rig.scheduler.time(), q.data(), v.data(), car.internal().data(), minus.data(), nullptr, a0.data(), zd.data());
    const double Fz = l[2];
    // Tolerance: the accelerations are O(1e-2 m/s²); their difference carries their round-off.
    EXPECT_NEAR(a1[i + 2] - a0[i + 2], Fz / body.mass, 1e-12);
    EXPECT_NEAR(a1[i + 4] - a0[i + 4], -Px * Fz / body.inertia[1], 1e-12);
    EXPECT_NEAR(a1[i + 3] - a0[i + 3], Py * Fz / body.inertia[0], 1e-12);
  }
  // The carbody did move (the base is not fixed): the reaction's start and the car's own motion.
  EXPECT_GT(moved, 0.0);
  std::printf("[figure] pantograph on car: largest base displacement over %.1f s: %.3g m\n", rig.cfg.simulation.duration, moved);
}

TEST(PantographOnCar, RunningCarOnRigidTrackGivesTheFixedBaseStatisticsWithinOnePercent) {
  // 1.44 s: the pantograph from the first support across span 2 (60–120 m, evaluated).
  const auto o = shortSection(1.44);
  const Series fixed = runFixed(o);
  const app::CaseConfig cfg = app::loadCase(kOnCar, o);
  app::Simulation sim(cfg, 1);
  sim.initialize();
  ASSERT_NE(sim.pantographBase(), nullptr);
  std::vector<double> force;
  const pantograph::Pantograph& p = *sim.pantographs().at(0);
  for (long k = 0; k < steps(cfg); ++k) {
    sim.scheduler().step();
    force.push_back(p.model().contactForces()[0]);
  }
  // Samples at the ends of steps k: t = (k + 1) H, the pantograph at 83.33 t m.
  const double H = cfg.simulation.macro_step, v = 83.33333333333333;
  const auto first = static_cast<std::size_t>(std::ceil(60.0 / v / H)) - 1, last = force.size();
  const auto a = signal::evaluateContactForce(fixed.force, first, last, 1.0 / H), b = signal::evaluateContactForce(force, first, last, 1.0 / H);
  std::printf("[figure] span 2 of 3, 300 km/h: fixed base Fm %.3f sigma %.3f max %.2f min %.2f; on the car Fm %.3f sigma %.3f max %.2f min %.2f N\n",
              a.mean, a.std, a.max, a.min, b.mean, b.std, b.max, b.min);
  // The tolerance: 1 % (no irregularity: the carbody moves only by the start of the
  // ~120 N base reaction, sub-millimetre at ~1 Hz, which the frame's 50 N/m spring passes on as
  // millinewtons).
  EXPECT_NEAR(b.mean, a.mean, 0.01 * a.mean);
  EXPECT_NEAR(b.std, a.std, 0.01 * a.std);
  EXPECT_NEAR(b.max, a.max, 0.01 * a.max);
  EXPECT_NEAR(b.min, a.min, 0.01 * a.min);
}

TEST(PantographOnCar, WireOnTheStripIsStaggerMinusTheCarbodyLateralMotionAndDewirementNamesTheCar) {
  Rig rig(app::loadCase(kOnCar, shortSection(0.1)), false);
  vehicle::Car& car = rig.vehicle.car(0);
  const auto& pc = rig.pantograph->model().config();
  const double h_cg = car.model().description().bodies[0].height;
  // The strips roll with the carbody: their arm is the strip top's reference height over the CoG.
  const double arm = pc.base_height + pc.reference_height - h_cg;
  auto displaced = [&](double y, double roll, double yaw) {
    Vector q = Vector::Zero(car.model().dofCount()), v = Vector::Zero(car.model().dofCount());
    q[1] = y, q[3] = roll, q[5] = yaw;  // carbody = body 0
    car.setInitialState(q, v);
    rig.base->exchange(0.0);
    rig.wire->exchange(0.0);
  };
  // 5 cm to the left, 2 mrad of roll, 1 mrad of yaw: the strips' centre at
  // y − φ·arm + ψ·P_x (P_x = −8.75 m), the wire on the strip at stagger − that.
  displaced(0.05, 2e-3, 1e-3);
  const double strips = 0.05 - 2e-3 * arm + 1e-3 * -8.75;
  EXPECT_NEAR(rig.pantograph->model().baseLateral(), strips, 1e-16);
  const double wire = rig.catenary.model().contactWirePosition(pc.x0, rig.catenary.displacement()).y();
  EXPECT_NEAR(wire, 0.2, 1e-6);  // the first support's stagger
  EXPECT_NEAR(rig.pantograph->model().contactLateral()[0], wire - strips, 1e-16);
  // 0.5 m to the right: the wire (+0.2 m) is 0.7 m left of the strips' centre, beyond the 0.6 m
  // half-width: a dewirement, reported with the car, the time and the chainage.
  try {
    displaced(-0.5, 0.0, 0.0);
    FAIL() << "no dewirement reported";
  } catch (const SolverError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("dewirement"), std::string::npos) << m;
    EXPECT_NE(m.find("on car 0"), std::string::npos) << m;
    EXPECT_NE(m.find("at chainage 0 m"), std::string::npos) << m;
    EXPECT_NE(m.find("pantograph"), std::string::npos) << m;
  }
}

TEST(PantographOnCar, OnAFlexibleCarbodyTheBaseFollowsTheModalPointAndLoadsTheModes) {
  // The flexible CRH380A carbody (cases/vehicle_crh380a_flexible_350kmh.yaml) with the pantograph
  // on its modal point roof_mid (x 0, y 0, 3.7 m): the base moves by the rigid motion there plus
  // Σ Φ_k,z(roof_mid) η_k, and the reaction's generalised forces are −F_b Φ_k,z(roof_mid). The
  // state is set by hand (carbody bounce, pitch, roll and every mode displaced), the shapes are
  // read from the car model's placed modal data by the point's name.
  const app::CaseConfig vc = app::loadCase(kSrc + "/cases/vehicle_crh380a_flexible_350kmh.yaml", {"line.irregularity.scale=0"});
  const line::Alignment alignment(vc.line->alignment);
  const wheel_rail::TableVehicleContact contact(*vc.wheel_rail);
  vehicle::Vehicle veh("vehicle", *vc.vehicle, contact, alignment, nullptr);
  vehicle::Car& car = veh.car(0);
  const auto& d = car.model().description();
  ASSERT_TRUE(d.flexible.has_value());
  const vehicle::FlexibleCarbody& fx = *d.flexible;
  const int nb = car.model().bodyCount(), nm = car.model().modeCount();
  ASSERT_GE(nm, 3);
  Vector q = Vector::Zero(car.model().dofCount()), v = Vector::Zero(car.model().dofCount());
  const std::size_t i = 6 * static_cast<std::size_t>(d.carbody);
  q[i + 1] = 2e-3, q[i + 2] = -1e-3, q[i + 3] = 1e-3, q[i + 4] = 2e-4, q[i + 5] = 1e-4;  // y, z, roll, pitch, yaw
  v[i + 2] = 0.01, v[i + 4] = 1e-3;
  for (int k = 0; k < nm; ++k) q[6 * nb + k] = 1e-4 * (k + 1), v[6 * nb + k] = 1e-3 * (k + 1);
  car.setInitialState(q, v);
  veh.initialize(0.0);

  pantograph::PantographConfig pc = app::loadCase(kOnCar, {}).pantographs.at(0);
  pc.mount = {0.0, 0.0, 3.7};
  pc.base_height = 3.7;
  pantograph::Pantograph pan(pc);
  pan.initialize(0.0);
  coupling::PantographsOnCars base("pantograph_base", 1, veh, {&car}, {&pan});
  int j = -1;
  for (std::size_t p = 0; p < fx.point_names.size(); ++p)
    if (fx.point_names[p] == "roof_mid") j = static_cast<int>(p);
  ASSERT_GE(j, 0);
  EXPECT_EQ(base.flexiblePoint(0), j);
  base.exchange(0.0);
  // P = (0, 0, 3.7 − 1.52): the rigid part z + φ·0 − θ·0 = z; the strips' lateral position
  // y − φ·(strip height − CoG) plus the point's elastic y and torsion (zero: roof_mid is on the
  // axis, its lateral shape zero in these modes).
  double ez = 0, ezdot = 0;
  for (int k = 0; k < nm; ++k) {
    const auto& phi = fx.displacement[static_cast<std::size_t>(j * nm + k)];
    ez += phi[2] * q[6 * nb + k];
    ezdot += phi[2] * v[6 * nb + k];
  }
  EXPECT_NE(ez, 0.0);
  EXPECT_NEAR(pan.model().baseDisplacement(), q[i + 2] + ez, 1e-15);
  EXPECT_NEAR(pan.model().baseVelocity(), v[i + 2] + ezdot, 1e-15);
  const double strip_arm = 3.7 + pc.reference_height - d.bodies[static_cast<std::size_t>(d.carbody)].height;
  double ey = 0, roll = 0;
  for (int k = 0; k < nm; ++k) {
    ey += fx.displacement[static_cast<std::size_t>(j * nm + k)][1] * q[6 * nb + k];
    if (fx.has_rotation[static_cast<std::size_t>(j)]) roll += fx.rotation[static_cast<std::size_t>(j * nm + k)][0] * q[6 * nb + k];
  }
  EXPECT_NEAR(pan.model().baseLateral(), q[i + 1] - q[i + 3] * strip_arm + ey - roll * (strip_arm - (3.7 - 1.52)), 1e-15);
  const double F = base.baseForce(0);
  EXPECT_GT(F, 0.0);
  const auto& modal = car.externalModalLoad();  // untouched: the attached modal loads are separate
  for (double m : modal) EXPECT_EQ(m, 0.0);
  std::vector<double> expected(static_cast<std::size_t>(nm));
  for (int k = 0; k < nm; ++k) expected[static_cast<std::size_t>(k)] = fx.displacement[static_cast<std::size_t>(j * nm + k)][2] * -F;
  const std::vector<double>& att = car.attachedModalLoads();
  for (int k = 0; k < nm; ++k) EXPECT_EQ(att[static_cast<std::size_t>(k)], expected[static_cast<std::size_t>(k)]) << "mode " << k;
}

#endif
#ifdef HSTSIM_PANTOGRAPH_CAR_LONG
// The full cases (10 spans, 7.19 s, spans 5–6 evaluated): ctest -L long.

namespace {
// EN 50317 statistics over the pantograph's window [240, 360] m of a per-step force record.
signal::ContactForceStatistics windowStatistics(const std::vector<double>& force, const app::CaseConfig& cfg) {
  const double H = cfg.simulation.macro_step, v = cfg.pantographs[0].speed, x0 = cfg.pantographs[0].x0;
  const auto first = static_cast<std::size_t>(std::ceil((240.0 - x0) / v / H)) - 1;
  const auto last = static_cast<std::size_t>(std::floor((360.0 - x0) / v / H));
  return signal::evaluateContactForce(force, first, last, 1.0 / H, cfg.current_collection.lowpass);
}
}  // namespace

TEST(PantographOnCarLong, FullCaseOnACarStandingStillGivesTheFixedBaseStatisticsExactly) {
  const Series fixed = runFixed({});
  Rig rig(app::loadCase(kOnCar, {}), false);
  std::vector<double> force;
  for (long k = 0; k < steps(rig.cfg); ++k) {
    rig.scheduler.step();
    force.push_back(rig.pantograph->model().contactForces()[0]);
  }
  const auto a = windowStatistics(fixed.force, rig.cfg), b = windowStatistics(force, rig.cfg);
  std::printf("[figure] EN 50318:2002 300 km/h, fixed base: Fm %.4f sigma %.4f max %.4f min %.4f; standing car: Fm %.4f sigma %.4f max %.4f min %.4f N\n",
              a.mean, a.std, a.max, a.min, b.mean, b.std, b.max, b.min);
  // Bitwise: the same operations on the same numbers (zero base motion, lateral y − 0).
  EXPECT_EQ(force, fixed.force);
  EXPECT_EQ(a.mean, b.mean);
  EXPECT_EQ(a.std, b.std);
  EXPECT_EQ(a.max, b.max);
  EXPECT_EQ(a.min, b.min);
  EXPECT_EQ(a.std_0_5Hz, b.std_0_5Hz);
  EXPECT_EQ(a.std_5_20Hz, b.std_5_20Hz);
}

TEST(PantographOnCarLong, FullCaseRunningCarGivesTheFixedBaseStatisticsWithinOnePercent) {
  const Series fixed = runFixed({});
  const app::CaseConfig cfg = app::loadCase(kOnCar, {});
  const Series on_car = runCase(kOnCar, {});
  const double base = on_car.base;
  const auto a = windowStatistics(fixed.force, cfg), b = windowStatistics(on_car.force, cfg);
  std::printf("[figure] EN 50318:2002 300 km/h, fixed base: Fm %.3f sigma %.3f Fm+3s %.3f Fm-3s %.3f max %.3f min %.3f N\n", a.mean, a.std,
              a.stat_max, a.stat_min, a.max, a.min);
  std::printf("[figure] on the running car (rigid track, no irregularity): Fm %.3f sigma %.3f Fm+3s %.3f Fm-3s %.3f max %.3f min %.3f N; largest |z_base| %.3g m\n",
              b.mean, b.std, b.stat_max, b.stat_min, b.max, b.min, base);
  // The tolerance, 1 % of each statistic.
  EXPECT_NEAR(b.mean, a.mean, 0.01 * a.mean);
  EXPECT_NEAR(b.std, a.std, 0.01 * a.std);
  EXPECT_NEAR(b.stat_max, a.stat_max, 0.01 * a.stat_max);
  EXPECT_NEAR(b.stat_min, a.stat_min, 0.01 * std::abs(a.stat_min));
  EXPECT_NEAR(b.max, a.max, 0.01 * a.max);
  EXPECT_NEAR(b.min, a.min, 0.01 * a.min);
}

namespace {
nlohmann::json runAndReport(const std::string& case_path, const std::string& name) {
  const std::string dir = testing::TempDir() + "hstsim_pantograph_car_long_" + name;
  const std::string exe = HSTSIM_EXE;
  const std::string run = "'" + exe + "' run '" + kSrc + "/cases/" + case_path + "' -q --overwrite -o '" + dir + "'";
  EXPECT_EQ(std::system(run.c_str()), 0) << run;
  const std::string json = dir + ".json";
  const std::string report = "'" + exe + "' report '" + dir + "' --json > '" + json + "'";
  EXPECT_EQ(std::system(report.c_str()), 0) << report;
  std::ifstream f(json);
  return nlohmann::json::parse(f);
}
}  // namespace

TEST(PantographOnCarLong, TwoPantographsOnCarsOfA16CarTrainGiveTheFixedBaseStatistics) {
  // The 2018-like two-pantograph case (200 m apart, 320 km/h) with the pantographs on cars 4 and
  // 12 of a 16-car EMU on rigid track without irregularities, against the fixed bases: every
  // statistic of both pantographs within 1 % of Fm (σ within 1 % of itself); loss of contact equal.
  const auto a = runAndReport("en50318_2018/320kmh_two_pantographs.yaml", "fixed2");
  const auto b = runAndReport("pantograph_on_car/crh380a_16car_two_pantographs_en50318_2018_320kmh.yaml", "cars2");
  ASSERT_EQ(a["pantographs"].size(), 2u);
  ASSERT_EQ(b["pantographs"].size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& pa = a["pantographs"][i];
    const auto& pb = b["pantographs"][i];
    ASSERT_EQ(pa["name"], pb["name"]);
    const double fm = pa["mean_N"].get<double>();
    for (const char* k : {"mean_N", "stat_max_N", "stat_min_N", "max_N", "min_N"}) {
      std::printf("[figure] two pantographs, %s %-12s fixed %9.3f on cars %9.3f N\n", pa["name"].get<std::string>().c_str(), k, pa[k].get<double>(),
                  pb[k].get<double>());
      EXPECT_NEAR(pb[k].get<double>(), pa[k].get<double>(), 0.01 * fm) << k;
    }
    EXPECT_NEAR(pb["std_N"].get<double>(), pa["std_N"].get<double>(), 0.01 * pa["std_N"].get<double>());
    EXPECT_EQ(pb["loss_of_contact_pct"].get<double>(), pa["loss_of_contact_pct"].get<double>());
  }
}

TEST(PantographOnCarLong, TrackIrregularitiesChangeSigmaReported) {
  // TB/T 3352 irregularities (the vehicle case's seed and band): the change of σ is reported,
  // not bounded (the issue asks for the figure).
  const Series fixed = runFixed({});
  const std::vector<std::string> irregular = {
      "line.irregularity={spectrum: chinese_hsr, seed: 2026, wavelength_min: 1.0, wavelength_max: 120.0, spacing: 0.25, start: -20.0, length: 700.0}"};
  const app::CaseConfig cfg = app::loadCase(kOnCar, irregular);
  const Series on_car = runCase(kOnCar, irregular);
  const double base = on_car.base;
  const auto a = windowStatistics(fixed.force, cfg), b = windowStatistics(on_car.force, cfg);
  std::printf("[figure] with TB/T 3352 irregularities: Fm %.3f sigma %.3f (fixed base %.3f, change %+.2f %%) max %.3f min %.3f N; largest |z_base| %.3g m\n",
              b.mean, b.std, a.std, 100.0 * (b.std / a.std - 1.0), b.max, b.min, base);
  EXPECT_GT(base, 0.0);
}
#endif
