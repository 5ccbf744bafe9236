// Running safety of a car (issue 14): the per-wheel indices of car_outputs (static wheel load,
// Y/Q, wheel unloading ΔQ/Q, wheelset lateral force H, wheel lift, flange climb) against
// equilibrium closed forms, and a derailment — a wheelset pushed over its flange — recorded as a
// result (which wheelset, wheel, when, where) instead of an error.
//
// The CRH380A-like car (library file) with S1002 / UIC60 1:40 at 1353 mm back-to-back on straight
// level track, Polach dry creep, Zhai at 0.1 ms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "subsystems/vehicle/car.hpp"
#include "subsystems/vehicle/car_outputs.hpp"
#include "subsystems/vehicle/running_indices.hpp"
#include "vehicle_fixtures.hpp"

namespace vh = hstsim::vehicle;
namespace wr = hstsim::wheel_rail;

namespace {

struct Setup {
  wr::TableVehicleContact contact{vehicle_test::crh380aContact()};
  vh::CarModel model{vh::describeCar(vehicle_test::readCarType("cases/library/vehicle_crh380a.yaml")), contact};
  hstsim::line::Alignment line{[] {
    hstsim::line::AlignmentConfig a;
    hstsim::line::AlignmentElement straight;
    straight.length = 10000.0;
    a.elements = {straight};
    return a;
  }()};
};
const Setup& setup() {
  static const auto* s = new Setup;
  return *s;
}

// Keeps the last row of every series (what the results file would hold at that instant).
class LastRow final : public hstsim::OutputRecorder {
 public:
  int declare(const hstsim::SeriesSpec& spec) override {
    names_.push_back(spec.path);
    rows_.emplace_back(spec.columns.size(), 0.0);
    return static_cast<int>(rows_.size()) - 1;
  }
  void record(int series, std::span<const double> row) override { rows_[static_cast<std::size_t>(series)].assign(row.begin(), row.end()); }
  const std::vector<double>& operator[](const std::string& name) const {
    for (std::size_t i = 0; i < names_.size(); ++i)
      if (names_[i] == name) return rows_[i];
    throw std::out_of_range(name);
  }

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<double>> rows_;
};

constexpr double kSpeed = 50.0;  // m/s
constexpr double kG = 9.81;

// Runs the car with a constant external load on some bodies, faded in over the first second
// (half-cosine, no shock), for `seconds`, and returns the outputs averaged over the last 0.5 s.
struct Steady {
  std::map<std::string, std::vector<double>> mean;  // series → column means
  std::vector<double> q;                            // mean displacements
};
Steady runWithLoad(const std::vector<int>& bodies, int component, double load, double seconds = 6.0,
                   const std::function<void(const vh::Car&)>& each_step = {}) {
  const auto& s = setup();
  vh::CarIntegratorSettings integ;
  integ.step = 1e-4;
  vh::Car car("car", s.model, s.line, nullptr, 200.0, kSpeed, integ);
  car.initialize(0.0);
  LastRow out;
  const vh::CarSeries series = vh::declareCarSeries(out, car);
  std::vector<double> row(vh::carSeriesRowSize(s.model));
  Steady st;
  st.q.assign(static_cast<std::size_t>(s.model.dofCount()), 0.0);
  const long steps = std::lround(seconds / 1e-3);
  int n = 0;
  for (long k = 1; k <= steps; ++k) {
    const double t = static_cast<double>(k) * 1e-3;
    const double fade = t < 1.0 ? 0.5 - 0.5 * std::cos(M_PI * t) : 1.0;
    for (int body : bodies) car.externalLoad()[static_cast<std::size_t>(body)][static_cast<std::size_t>(component)] = fade * load;
    car.advanceTo(t);
    if (each_step) each_step(car);
    if (t > seconds - 0.5) {
      vh::recordCarSeries(out, car, series, row);
      for (const char* name : {"car/wheel_vertical_force", "car/wheel_lateral_force", "car/wheelset_lateral_force", "car/static_wheel_load",
                               "car/wheel_unloading", "car/derailment_coefficient", "car/wheel_lift", "car/flange_climb"}) {
        auto& m = st.mean[name];
        m.resize(out[name].size(), 0.0);
        for (std::size_t c = 0; c < m.size(); ++c) m[c] += out[name][c];
      }
      for (std::size_t j = 0; j < st.q.size(); ++j) st.q[j] += car.q()(static_cast<hstsim::Index>(j));
      ++n;
    }
  }
  for (auto& [name, m] : st.mean)
    for (double& v : m) v /= n;
  for (double& v : st.q) v /= n;
  EXPECT_FALSE(car.derailment().occurred);
  return st;
}

}  // namespace

TEST(RunningSafety, WheelUnloadingUnderAStaticRollMoment) {
  // A roll moment M on each wheelset (positive about x: raises the left wheel) goes into its
  // wheel loads, ΔQ = M / 2b0 (the closed form: moments about the axle at rail level, the loads
  // at the contact points ±b0), unloading the left wheel and loading the right one, so the
  // `wheel_unloading` series gives ΔQ/Q = ±M / (2 b0 Q_static) with Q_static the
  // `static_wheel_load` (the car's statics).
  const auto& s = setup();
  const double M = 20e3;  // N·m: ΔQ ≈ 13 kN, ΔQ/Q ≈ 0.2
  const Steady st = runWithLoad(s.model.wheelsets(), 3, M);
  const auto& Q = st.mean.at("car/wheel_vertical_force");
  const auto& Qs = st.mean.at("car/static_wheel_load");
  const auto& u = st.mean.at("car/wheel_unloading");
  const double b0 = s.contact.halfSpan(), dq = M / (2 * b0);
  for (std::size_t w = 0; w < 4; ++w) {
    EXPECT_NEAR(Qs[2 * w], s.model.staticWheelLoad(static_cast<int>(w), 0), 1e-9);
    EXPECT_NEAR(Qs[2 * w], Qs[2 * w + 1], 1e-6 * Qs[2 * w]);  // symmetric car
    // ΔQ/Q is ΔQ against the static load (means of a ratio with a constant denominator: exact).
    EXPECT_NEAR(u[2 * w], (Qs[2 * w] - Q[2 * w]) / Qs[2 * w], 1e-12);
    EXPECT_NEAR(u[2 * w + 1], (Qs[2 * w + 1] - Q[2 * w + 1]) / Qs[2 * w + 1], 1e-12);
    std::printf("wheelset %zu: dQ/Q left %.5f right %.5f, closed form +-%.5f\n", w + 1, u[2 * w], u[2 * w + 1], dq / Qs[2 * w]);
    // 0.2 % (measured 0.01 %): the primary springs take a share of the moment as the wheelset rolls on its Hertz
    // contacts (k_primary b_p² / k_Hertz b0² ~ 1e-3), the contact points move across the rail
    // heads with the wheelset's small lateral shift (~1e-3 of b0 per 0.1 mm), and the spin creep
    // forces, now unequal left and right, shift the wheelset a little.
    EXPECT_NEAR(u[2 * w], dq / Qs[2 * w], 2e-3 * dq / Qs[2 * w]) << w;
    EXPECT_NEAR(u[2 * w + 1], -dq / Qs[2 * w], 2e-3 * dq / Qs[2 * w]) << w;
  }
}

TEST(RunningSafety, WheelsetLateralForcesBalanceALateralLoad) {
  // A lateral force F on the carbody is carried by the wheels: in the steady state on straight
  // level track Σ_w H_w = −F (lateral equilibrium of the whole car; gravity is normal to the
  // track), H_w the `wheelset_lateral_force` series, itself Y_l + Y_r of `wheel_lateral_force`.
  const auto& s = setup();
  const double F = 20e3;  // N, to the left
  // At every step, d'Alembert: Σ_w H_w + F = Σ_i m_i ÿ_i (the internal suspension forces cancel
  // pairwise, gravity has no lateral component): exact to rounding (1e-9 of F).
  const auto& bodies = s.model.description().bodies;
  double worst = 0;
  const Steady st = runWithLoad({s.model.description().carbody}, 1, F, 12.0, [&](const vh::Car& car) {
    double H = 0, ma = 0;
    for (const auto& w : car.workspace().contact) H += w.wheel[0].force[1] + w.wheel[1].force[1];
    for (std::size_t i = 0; i < bodies.size(); ++i) ma += bodies[i].mass * car.a()(static_cast<hstsim::Index>(6 * i + 1));
    const double fade = car.time() < 1.0 ? 0.5 - 0.5 * std::cos(M_PI * car.time()) : 1.0;
    worst = std::max(worst, std::abs(H + fade * F - ma));
  });
  EXPECT_LT(worst, 1e-9 * F);
  const auto& H = st.mean.at("car/wheelset_lateral_force");
  const auto& Y = st.mean.at("car/wheel_lateral_force");
  const auto& Q = st.mean.at("car/wheel_vertical_force");
  const auto& yq = st.mean.at("car/derailment_coefficient");
  double sum = 0;
  for (std::size_t w = 0; w < 4; ++w) {
    EXPECT_NEAR(H[w], Y[2 * w] + Y[2 * w + 1], 1e-9 * F);
    sum += H[w];
    // Y/Q towards the flange: the left wheel's flange is pressed by a rail force towards −y.
    // (Mean of the ratio vs ratio of the means over the still swinging car: 1e-3.)
    EXPECT_NEAR(yq[2 * w], -Y[2 * w] / Q[2 * w], 1e-3 * std::abs(yq[2 * w]) + 1e-9);
    EXPECT_NEAR(yq[2 * w + 1], Y[2 * w + 1] / Q[2 * w + 1], 1e-3 * std::abs(yq[2 * w + 1]) + 1e-9);
  }
  std::printf("lateral load %.0f N: sum H %.3f N\n", F, sum);
  for (std::size_t w = 0; w < 4; ++w) {
    const int i = s.model.wheelsets()[w];
    std::printf("  wheelset %zu y %.4f mm yaw %.4f mrad\n", w + 1, 1e3 * st.q[static_cast<std::size_t>(6 * i + 1)], 1e3 * st.q[static_cast<std::size_t>(6 * i + 5)]);
  }
  std::printf("  carbody y %.4f mm roll %.4f mrad\n", 1e3 * st.q[1], 1e3 * st.q[3]);
  // Averaged over the last 0.5 s: the carbody's lightly damped sway (~1 Hz) still swings by
  // ±100 N in ΣH at 12 s (measured), so 1 %.
  EXPECT_NEAR(sum, -F, 0.01 * F);
  for (std::size_t w = 0; w < 8; ++w) EXPECT_EQ(st.mean.at("car/wheel_lift")[w], 0.0);  // every wheel in contact
}

TEST(RunningSafety, RollMomentBalanceOfTheCarIncludesTheWeightOfItsShiftedBodies) {
  // A lateral force F at the carbody's centre of gravity shifts and rolls the carbody on its
  // suspension. The roll equilibrium of the whole car about the track centre line at rail level
  // (x axis; d'Alembert): Σ_w [M_w,x + y_w F_w,z − z_w F_w,y] (the rails' forces on the wheelsets,
  // at and about each axle centre) − Σ_b m_b g y_b (every body's weight at its displaced centre
  // of gravity: the P-Δ moment) − z_cb F = Σ_b [I_x,b α_x,b + m_b (y_b a_z,b − z_b a_y,b)].
  // The suspension's forces are internal and cancel only when each element's pair of end forces
  // acts along one line; if they act at the undisplaced attachment points the pair carries the
  // couple d × F and the shifted weight never reaches the wheels (the defect crosswind found).
  const auto& s = setup();
  const double F = 40e3;  // N to the left: the carbody shifts ~3 cm, its P-Δ moment ~12 kN·m
  const auto& bodies = s.model.description().bodies;
  double worst = 0, pdelta = 0, applied = 0;
  runWithLoad({s.model.description().carbody}, 1, F, 4.0, [&](const vh::Car& car) {
    const double fade = car.time() < 1.0 ? 0.5 - 0.5 * std::cos(M_PI * car.time()) : 1.0;
    const auto q = [&](std::size_t i, int k) { return car.q()(static_cast<hstsim::Index>(6 * i + static_cast<std::size_t>(k))); };
    const auto a = [&](std::size_t i, int k) { return car.a()(static_cast<hstsim::Index>(6 * i + static_cast<std::size_t>(k))); };
    double external = 0, inertial = 0, weights = 0;
    std::size_t w = 0;
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      const double y = q(i, 1), z = bodies[i].height + q(i, 2);
      if (bodies[i].wheelset) {
        const auto& c = car.workspace().contact[w++];
        external += c.moment[0] + y * c.force[2] - z * c.force[1];
      }
      weights -= bodies[i].mass * kG * y;
      inertial += bodies[i].inertia[0] * a(i, 3) + bodies[i].mass * (y * a(i, 2) - z * a(i, 1));
      if (static_cast<int>(i) == s.model.description().carbody) external -= z * fade * F;
    }
    worst = std::max(worst, std::abs(external + weights - inertial));
    pdelta = weights, applied = F * (bodies[static_cast<std::size_t>(s.model.description().carbody)].height);
  });
  std::printf("lateral load %.0f N: applied roll moment %.1f N*m, weights' moment (P-delta) %.1f N*m, worst balance residual %.3f N*m\n", F, applied, pdelta,
              worst);
  // The P-Δ moment is a sizeable share of the applied one (so the check can fail).
  EXPECT_GT(std::abs(pdelta), 0.1 * applied);
  // The balance holds to the small-rotation approximations of the model (each body's moment
  // equation in its own axes, rolled by ≲ 30 mrad: products of rotations with the moments, ≈ 3 %
  // of a body's moment at most), far below the P-Δ moment the defect loses: 2 % of it.
  EXPECT_LT(worst, 0.02 * std::abs(pdelta));
}

TEST(RunningSafety, AWheelsetPushedOverItsFlangeIsADerailmentNotAnError) {
  // A lateral force on the leading wheelset, growing at 200 kN/s, pushes its left flange against
  // the left rail until the wheel climbs: the wheelset passes the contact table's range (12 mm)
  // and the car records a derailment (flange climb, wheelset 1 = index 0, left wheel) at the first
  // step at which the wheelset is beyond it, with the chainage of that instant, instead of
  // throwing. The integration completes (forces at the table's edge) and the record stays.
  const auto& s = setup();
  vh::CarIntegratorSettings integ;
  integ.step = 1e-4;
  vh::Car car("car", s.model, s.line, nullptr, 200.0, kSpeed, integ);
  car.initialize(0.0);
  const int ws1 = s.model.wheelsets()[0];
  double t_beyond = -1, yq_max = 0, climb_max = 0, climb_at_edge = 0;
  long k = 0;
  for (; k < 20000 && !car.derailment().occurred; ++k) {
    const double t = static_cast<double>(k + 1) * 1e-4;
    car.externalLoad()[static_cast<std::size_t>(ws1)][1] = 200e3 * t;
    car.advanceTo(t);
    const auto& c = car.workspace().contact[0];
    if (t_beyond < 0 && std::abs(car.q()(6 * ws1 + 1)) > s.contact.lateralRange()) t_beyond = t;
    if (!car.derailment().occurred) {
      yq_max = std::max(yq_max, vh::derailmentQuotientAt(c.wheel[0].force[1], c.wheel[0].force[2], 0));
      climb_max = std::max(climb_max, c.wheel[0].climb);
    } else {
      climb_at_edge = c.wheel[0].climb;
    }
  }
  ASSERT_TRUE(car.derailment().occurred) << "no derailment within 2 s";
  const vh::Derailment& d = car.derailment();
  std::printf("derailment at t = %.4f s, s = %.3f m, y = %.3f mm; max Y/Q before it %.3f; flange climb %.2f mm (table edge %.2f mm, flange %.2f mm)\n",
              d.time, d.chainage, 1e3 * d.value, yq_max, 1e3 * climb_max, 1e3 * climb_at_edge, 1e3 * s.contact.flangeHeight());
  // Which criterion trips first as the left flange climbs is not robust: the wheelset passing
  // the table's edge (flange climb, left wheel) and the other, right, wheel lifting by more than
  // the flange height as the wheelset rolls over the climbing flange come within tens of
  // milliseconds of each other, and the contact table's refinement changes of ≤ 2.5e-8 m (merge
  // of the contact-table work) moved the order. Either is the derailment of wheelset 1; each
  // record must be consistent with its own criterion.
  EXPECT_EQ(d.wheelset, 0);
  EXPECT_EQ(d.chainage, car.chainageAt(d.time));
  if (d.kind == vh::Derailment::Kind::kFlangeClimb) {
    EXPECT_EQ(d.side, 0);
    EXPECT_EQ(d.time, t_beyond);  // the same state decides both (bitwise)
    EXPECT_GT(d.value, s.contact.lateralRange());
    EXPECT_EQ(d.limit, s.contact.lateralRange());
  } else {
    ASSERT_EQ(d.kind, vh::Derailment::Kind::kWheelLift);
    EXPECT_EQ(d.side, 1);  // the wheel opposite the climbing flange
    EXPECT_GT(d.value, s.contact.flangeHeight());
    EXPECT_EQ(d.limit, s.contact.flangeHeight());
    EXPECT_GT(climb_max, 0.5 * s.contact.flangeHeight());  // the left flange had climbed
  }
  // The table's steepest flange contact on the left wheel: Nadal's climbing limit
  // (tan δ − μ)/(1 + μ tan δ) falls beyond it, so a flange contact past it cannot hold, and the
  // table's edge (the derailment criterion) lies past it. Climbing needed Y/Q above Nadal's value
  // at δ_max for any friction up to μ = 0.55 (Polach dry's μ0, its largest).
  double delta_max = 0, y_at_max = 0;
  for (int i = 0; i <= 240; ++i) {
    const double y = 0.05e-3 * i;
    const auto c = s.contact.table().lookup(y);
    for (int p = 0; p < c.wheel[0].count; ++p)
      if (c.wheel[0].points[p].angle > delta_max) delta_max = c.wheel[0].points[p].angle, y_at_max = y;
  }
  const double mu = 0.55, nadal = (std::tan(delta_max) - mu) / (1 + mu * std::tan(delta_max));
  std::printf("steepest flange contact %.2f deg at y = %.2f mm (table edge %.1f mm); Nadal at mu 0.55: %.3f\n", delta_max * 180 / M_PI, 1e3 * y_at_max,
              1e3 * s.contact.lateralRange(), nadal);
  EXPECT_LT(y_at_max, s.contact.lateralRange());
  EXPECT_GT(yq_max, nadal);
  // The contact climbed up the flange, but not over its tip.
  EXPECT_GT(climb_max, 5e-3);
  EXPECT_LT(climb_max, s.contact.flangeHeight());
  // The record stays through further steps and the checkpoint.
  const vh::Derailment kept = d;
  car.advanceTo(car.time() + 1e-3);
  EXPECT_EQ(car.derailment().time, kept.time);
  hstsim::StateArchive a;
  car.saveState(a, "car/");
  vh::Car restored("car", s.model, s.line, nullptr, 200.0, kSpeed, integ);
  restored.initialize(0.0);
  EXPECT_FALSE(restored.derailment().occurred);
  restored.loadState(a, "car/");
  EXPECT_TRUE(restored.derailment().occurred);
  EXPECT_EQ(restored.derailment().time, kept.time);
  EXPECT_EQ(restored.derailment().wheelset, kept.wheelset);
  EXPECT_EQ(restored.derailment().side, kept.side);
  EXPECT_EQ(restored.derailment().chainage, kept.chainage);
  // As a run's stop request: the car's name, wheelset and wheel.
  std::vector<std::unique_ptr<vh::Car>> cars;
  cars.push_back(std::make_unique<vh::Car>("vehicle/car_1", s.model, s.line, nullptr, 200.0, kSpeed, integ));
  cars.back()->initialize(0.0);
  EXPECT_FALSE(vh::derailmentStopRequest(cars).has_value());
  cars.back()->loadState(a, "car/");
  const auto stop = vh::derailmentStopRequest(cars);
  ASSERT_TRUE(stop.has_value());
  EXPECT_EQ(stop->kind, "derailment");
  EXPECT_EQ(stop->time, kept.time);
  const std::map<std::string, std::string> text(stop->text.begin(), stop->text.end());
  EXPECT_EQ(text.at("car"), "vehicle/car_1");
  EXPECT_EQ(text.at("wheelset"), "wheelset_1");
  EXPECT_EQ(text.at("wheel"), kept.side == 0 ? "left" : "right");
  EXPECT_EQ(text.at("kind"), kept.kind == vh::Derailment::Kind::kFlangeClimb ? "flange_climb" : "wheel_lift");
}

TEST(RunningSafety, WheelUnloadingAndDerailmentQuotientOfOneSample) {
  // The scalar forms the car's series use, against their definitions.
  EXPECT_DOUBLE_EQ(vh::wheelUnloadingAt(40e3, 64e3), 24.0 / 64.0);
  EXPECT_DOUBLE_EQ(vh::wheelUnloadingAt(0.0, 64e3), 1.0);  // lifted
  EXPECT_DOUBLE_EQ(vh::derailmentQuotientAt(-30e3, 60e3, 0), 0.5);  // left wheel, rail force to the right
  EXPECT_DOUBLE_EQ(vh::derailmentQuotientAt(-30e3, 60e3, 1), -0.5);
  EXPECT_DOUBLE_EQ(vh::derailmentQuotientAt(10e3, 0.0, 1), 0.0);
}
