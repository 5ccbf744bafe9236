#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "hstsim/core/cosim.hpp"

using namespace hstsim;

TEST(RelaxationPredictor, ExtrapolatesLinearlyAndHoldsAtZero) {
  RelaxationPredictor hold(0.0, 1), lin(1.0, 1), half(0.5, 1);
  Vector f(1);
  for (int i = 0; i < 3; ++i) {
    f << 2.0 * i;  // a linear ramp f_i = 2i
    const double h = hold.update(f)(0), l = lin.update(f)(0), m = half.update(f)(0);
    EXPECT_EQ(h, 2.0 * i);
    if (i > 0) {
      EXPECT_EQ(l, 2.0 * (i + 1));     // λ = 1 extrapolates a ramp exactly
      EXPECT_EQ(m, 2.0 * i + 1.0);     // (1+λ)f_i − λf_{i−1}
    }
  }
  StateArchive a;
  lin.save(a, "c");
  RelaxationPredictor copy(1.0, 1);
  copy.load(a, "c");
  f << 6.0;
  EXPECT_EQ(copy.update(f)(0), lin.update(f)(0));
}

namespace {
// Two masses joined by a spring, split into two components that exchange the spring force
// (a staggered co-simulation of a linear system with an exact solution for its total
// momentum: the coupling force is internal, so m1 v1 + m2 v2 must stay 0 up to the lag).
struct PointMass final : Component {
  PointMass(std::string n, double m, double x0) : Component(std::move(n)), m(m), x(x0) {}
  double m, x, v = 0, force = 0;
  int advances = 0;
  void initialize(double) override {}
  void beginSegment(double) override {}
  void advance(double, double h) override {  // symplectic Euler with the held force
    v += h * force / m;
    x += h * v;
    ++advances;
  }
  void declareOutputs(OutputRecorder&) override {}
  void recordOutputs(OutputRecorder&) override {}
  void saveState(StateArchive& a) const override {
    a.putReal(name() + "/x", x);
    a.putReal(name() + "/v", v);
  }
  void loadState(const StateArchive& a) override {
    x = a.real(name() + "/x");
    v = a.real(name() + "/v");
  }
};
struct Spring final : Coupling {
  Spring(PointMass& a, PointMass& b, double k, int interval) : Coupling("spring", interval), a(a), b(b), k(k) {}
  PointMass &a, &b;
  double k;
  int exchanges = 0;
  void exchange(double) override {
    const double f = k * (b.x - a.x - 1.0);
    a.force = f;
    b.force = -f;
    ++exchanges;
  }
  std::vector<const Component*> targets() const override { return {&a, &b}; }
  std::vector<const Component*> sources() const override { return {&a, &b}; }
};

std::pair<double, double> runPair(SchedulerOrder order, int threads, int interval, int steps) {
  PointMass a("a", 1.0, 0.0), b("b", 2.0, 1.1);
  Spring s(a, b, 100.0, interval);
  SchedulerSettings set;
  set.macro_step = 1e-3;
  set.order = order;
  set.threads = threads;
  set.segment_steps = 10 * interval;
  Scheduler sch(set);
  sch.add(a);
  sch.add(b);
  sch.add(s);
  sch.initialize();
  for (int i = 0; i < steps; ++i) sch.step();
  EXPECT_EQ(s.exchanges, 1 + (steps + interval - 1) / interval);  // initial + one per interval
  return {a.x, a.m * a.v + b.m * b.v};
}
}  // namespace

TEST(Scheduler, JacobiIsIndependentOfThreadCountAndConservesMomentum) {
  const auto [x1, p1] = runPair(SchedulerOrder::kJacobi, 1, 1, 2000);
  const auto [x2, p2] = runPair(SchedulerOrder::kJacobi, 2, 1, 2000);
  EXPECT_EQ(x1, x2);  // bitwise
  EXPECT_EQ(p1, p2);
  // Jacobi hands equal and opposite forces to both masses: momentum is exact up to rounding.
  EXPECT_NEAR(p1, 0.0, 1e-12);
}

TEST(Scheduler, GaussSeidelAndMultirateExchange) {
  const auto [xg, pg] = runPair(SchedulerOrder::kGaussSeidel, 1, 1, 2000);
  const auto [xj, pj] = runPair(SchedulerOrder::kJacobi, 1, 1, 2000);
  (void)pg;
  (void)pj;
  // Both orders approximate the same oscillation (period 2π/√(k(1/m1+1/m2)) ≈ 0.51 s); with
  // H = 1 ms their difference is O(H) relative to the 0.1 m amplitude.
  EXPECT_NEAR(xg, xj, 0.01);
  const auto [x5, p5] = runPair(SchedulerOrder::kGaussSeidel, 1, 5, 2000);
  (void)p5;
  EXPECT_NEAR(x5, xg, 0.02);
}

TEST(Scheduler, SegmentMustBeAMultipleOfEveryExchangeInterval) {
  PointMass a("a", 1.0, 0.0), b("b", 1.0, 1.0);
  Spring s(a, b, 1.0, 3);
  SchedulerSettings set;
  set.segment_steps = 10;
  Scheduler sch(set);
  sch.add(a);
  sch.add(b);
  sch.add(s);
  EXPECT_THROW(sch.initialize(), std::invalid_argument);
}

namespace {
// A mass that paces itself like the track's slabs + girders: it integrates once every `every`
// macro steps, over their sum, from its own time (Component::advanceInterval).
struct SlowMass final : Component {
  SlowMass(double m, double x0, int every) : Component("slow"), m(m), x(x0), every(every) {}
  double m, x, v = 0, force = 0, time = 0;
  int every, advances = 0;
  double fail_after = 1e300;  // throws once its time passes this
  void initialize(double t0) override { time = t0; }
  void beginSegment(double) override {}
  int advanceInterval() const override { return every; }
  void advance(double t, double h) override {
    if (std::llround((t + h - time) / h) < every) return;
    const double dt = t + h - time;
    v += dt * force / m;
    x += dt * v;
    time = t + h;
    ++advances;
    if (time > fail_after) throw std::runtime_error("slow: failed");
  }
  void declareOutputs(OutputRecorder&) override {}
  void recordOutputs(OutputRecorder&) override {}
  void saveState(StateArchive& a) const override {
    a.putReal("slow/x", x);
    a.putReal("slow/v", v);
    a.putReal("slow/time", time);
  }
  void loadState(const StateArchive& a) override {
    x = a.real("slow/x");
    v = a.real("slow/v");
    time = a.real("slow/time");
  }
};
struct SlowSpring final : Coupling {
  SlowSpring(PointMass& a, SlowMass& b, double k, int interval) : Coupling("spring", interval), a(a), b(b), k(k) {}
  PointMass& a;
  SlowMass& b;
  double k;
  void exchange(double) override {
    const double f = k * (b.x - a.x - 1.0);
    a.force = f;
    b.force = -f;
  }
  std::vector<const Component*> targets() const override { return {&a, &b}; }
  std::vector<const Component*> sources() const override { return {&a, &b}; }
};

struct SlowRun {
  double x_fast, x_slow, momentum;
  int slow_advances;
  bool beside, worker;
};
SlowRun runSlowPair(int threads, int coupling_interval, std::int64_t observation_steps, int steps) {
  PointMass a("fast", 1.0, 0.0);
  SlowMass b(2.0, 1.1, 5);
  SlowSpring s(a, b, 100.0, coupling_interval);
  SchedulerSettings set;
  set.macro_step = 1e-3;
  set.threads = threads;
  set.segment_steps = 50;
  set.observation_steps = observation_steps;
  Scheduler sch(set);
  sch.add(a);
  sch.add(b);
  sch.add(s);
  sch.initialize();
  for (int i = 0; i < steps; ++i) sch.step();
  sch.synchronize();
  return {a.x, b.x, a.m * a.v + b.m * b.v, b.advances, sch.runsBeside(1), sch.hasWorker()};
}
}  // namespace

TEST(Scheduler, AComponentRunsBesideTheOthersWithTheSameBitsOnAnyThreadCount) {
  // 2003 steps: the run ends inside the slow mass's interval, so the final synchronize matters.
  const SlowRun one = runSlowPair(1, 5, 10, 2003);
  const SlowRun two = runSlowPair(2, 5, 10, 2003);
  const SlowRun in_line = runSlowPair(2, 5, 1, 2003);  // observed every step: not beside
  EXPECT_TRUE(one.beside);
  EXPECT_FALSE(one.worker);  // one thread: the early call runs in line
  EXPECT_TRUE(two.beside);
  EXPECT_TRUE(two.worker);
  EXPECT_FALSE(in_line.beside);
  // The same call with the same inputs wherever it runs: bitwise equal.
  EXPECT_EQ(one.x_fast, two.x_fast);
  EXPECT_EQ(one.x_slow, two.x_slow);
  EXPECT_EQ(one.momentum, two.momentum);
  // The early call leaves the slow mass one interval ahead at the end (2005 against 2000 steps);
  // the fast mass, which only sees it at the exchanges, is bitwise the self-paced run's.
  EXPECT_EQ(one.slow_advances, 2005 / 5);
  EXPECT_EQ(in_line.slow_advances, 2000 / 5);
  EXPECT_EQ(one.x_fast, in_line.x_fast);
  // Physics: the spring's equal and opposite forces are held over the same 5 steps by both
  // masses (one 5 ms step against five 1 ms steps), so at the end of an interval the impulses
  // cancel and the total momentum is zero to rounding (the fast mass's five additions of h·f:
  // ≈ 1e-14).
  EXPECT_NEAR(runSlowPair(2, 5, 10, 2000).momentum, 0.0, 1e-12);
}

TEST(Scheduler, AComponentTouchedBetweenItsAdvancesDoesNotRunBeside) {
  // The spring exchanges every step: the slow mass's force changes inside its interval.
  EXPECT_FALSE(runSlowPair(2, 1, 10, 20).beside);
}

TEST(Scheduler, AFailureBesideReachesTheCallerAndNothingKeepsRunning) {
  PointMass a("fast", 1.0, 0.0);
  SlowMass b(2.0, 1.1, 5);
  b.fail_after = 0.0201;  // the advance over 20–25 ms fails
  SlowSpring s(a, b, 100.0, 5);
  SchedulerSettings set;
  set.macro_step = 1e-3;
  set.threads = 2;
  set.segment_steps = 50;
  set.observation_steps = 10;
  Scheduler sch(set);
  sch.add(a);
  sch.add(b);
  sch.add(s);
  sch.initialize();
  int failed_at = -1;
  for (int i = 0; i < 50 && failed_at < 0; ++i) {
    try {
      sch.step();
    } catch (const std::runtime_error&) {
      failed_at = i;
    }
  }
  // Posted at the end of step 20, joined (and rethrown) at the end of step 24.
  EXPECT_EQ(failed_at, 24);
  EXPECT_EQ(b.advances, 5);
}
