#pragma once
// Co-simulation core: components own their state and advance alone; couplings move interface
// quantities between them; the scheduler runs macro steps (docs/architecture.md has the
// picture of one step).
//
// Time is kept as an integer count of base macro steps, t = t0 + k·H, so that a run and a
// run restarted from a checkpoint compute exactly the same instants.
#include <cstdint>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "hstsim/core/linalg.hpp"
#include "hstsim/core/output.hpp"
#include "hstsim/core/state_archive.hpp"
#include "hstsim/core/structural_integrator.hpp"

namespace hstsim {

class Component {
 public:
  explicit Component(std::string name) : name_(std::move(name)) {}
  virtual ~Component() = default;
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  const std::string& name() const { return name_; }

  // Sets the initial state at t0 (inputs from the couplings' first exchange are already set).
  virtual void initialize(double t0) = 0;
  // Fixed segment boundary: adaptive integrators restart here, in a fresh run and in a
  // restarted one alike (software.md), so both take the same steps.
  virtual void beginSegment(double t) = 0;
  // Advances the component's own state from t to t + h using only its current inputs.
  // Runs concurrently with other components under the Jacobi order: touch nothing else.
  virtual void advance(double t, double h) = 0;
  // Macro steps one advance of the component covers (1: every step). n > 1: the component paces
  // itself — it is called every macro step and integrates only at the last of each n, from its own
  // time to t + h, with the inputs of the latest exchange. Under the Gauss–Seidel order on more
  // than one thread the scheduler may then make that one call early, on a worker thread beside
  // the other components' steps (Scheduler, "beside"), where it can show that nothing reads or
  // writes the component in between. So such an advance must read nothing another component
  // changes: only its own state, its inputs and constants (pure functions of time count).
  virtual int advanceInterval() const { return 1; }

  virtual void declareOutputs(OutputRecorder& out) = 0;
  virtual void recordOutputs(OutputRecorder& out) = 0;

  // Checkpoint contract: everything needed to continue deterministically from a segment
  // boundary, under the prefix name() + "/".
  virtual void saveState(StateArchive& archive) const = 0;
  virtual void loadState(const StateArchive& archive) = 0;

  virtual IntegratorStatistics statistics() const { return {}; }

 private:
  std::string name_;
};

class Coupling {
 public:
  // `interval`: exchange every `interval` base macro steps (couplings' natural rates differ
  // by two orders of magnitude: numerics.md).
  Coupling(std::string name, int interval);
  virtual ~Coupling() = default;
  Coupling(const Coupling&) = delete;
  Coupling& operator=(const Coupling&) = delete;

  const std::string& name() const { return name_; }
  int interval() const { return interval_; }

  // Reads the sources' outputs (newest values) and writes the targets' inputs. t is the start
  // of the macro step whose advance the inputs are for.
  virtual void exchange(double t) = 0;
  // Components whose inputs exchange() writes: under Gauss–Seidel the coupling runs just
  // before the first of them advances.
  virtual std::vector<const Component*> targets() const = 0;
  // Components whose state exchange() reads. The scheduler runs a component beside the others
  // only while no coupling reads or writes it, so every coupling must say what it reads.
  virtual std::vector<const Component*> sources() const = 0;

  virtual void saveState(StateArchive& /*archive*/) const {}
  virtual void loadState(const StateArchive& /*archive*/) {}

 private:
  std::string name_;
  int interval_;
};

// The seed method's relaxation-factor predictor for interface forces handed across a macro
// step: f̃_{i+1} = (1 + λ) f_i − λ f_{i−1}; λ = 0 holds the last value.
class RelaxationPredictor {
 public:
  RelaxationPredictor(double lambda, Index size);
  // Takes the newly exchanged value f_i, returns the prediction for the coming interval.
  const Vector& update(const Vector& f_now);
  double lambda() const { return lambda_; }
  void save(StateArchive& a, const std::string& prefix) const;
  void load(const StateArchive& a, const std::string& prefix);

 private:
  double lambda_;
  Vector previous_, predicted_;
  bool has_previous_ = false;
};

enum class SchedulerOrder { kGaussSeidel, kJacobi };

struct SchedulerSettings {
  double t0 = 0.0;
  double macro_step = 1e-3;  // base macro step H, s
  SchedulerOrder order = SchedulerOrder::kGaussSeidel;
  std::int64_t segment_steps = 100;  // integrators restart every this many macro steps
  int threads = 1;                   // threads: OpenMP threads for the Jacobi order; see Scheduler for Gauss–Seidel
  // The run reads the components' states (outputs, snapshots) only at steps that are multiples of
  // this: a component whose advance interval does not divide it never runs beside the others.
  std::int64_t observation_steps = 1;
};

// "Beside" (Gauss–Seidel order): a component with advanceInterval() n > 1 (the track's slabs and
// girders, the catenary) whose every coupling — reading or writing it — exchanges at multiples of
// n, whose state the run observes at multiples of n only (outputs, snapshots; the segment too),
// and that is no StopSource, makes its one advance per n steps at the end of step k (k a
// multiple of n, every exchange of step k done): the same call with the same inputs it would
// make at step k + n − 1, since nothing touches it in between. On one thread that call runs
// there; on more it runs on a worker thread, joined at the end of step k + n − 1, while the main
// thread runs the other components' steps k+1 … k+n−1. Both give the same bits, and the same as
// the self-paced call of a component that does not qualify. With a worker, the main thread's
// own parallel regions (the trains' partitions) get the threads it leaves
// (omp_set_num_threads(threads − 1)).
class Scheduler {
 public:
  explicit Scheduler(const SchedulerSettings& settings);
  ~Scheduler();

  // Components advance in the order added (Gauss–Seidel order).
  void add(Component& c);
  void add(Coupling& c);

  // First exchange and initial states at t0; then the first segment begins.
  void initialize();
  // Restores every component and coupling from `archive` (written by save() at a segment
  // boundary) and begins the segment there.
  void restore(const StateArchive& archive);
  void save(StateArchive& archive);

  // One base macro step. Begins a new segment first when the step index is a multiple of
  // segment_steps.
  void step();

  std::int64_t stepIndex() const { return step_; }
  double time() const { return timeAt(step_); }
  double timeAt(std::int64_t k) const { return settings_.t0 + static_cast<double>(k) * settings_.macro_step; }
  bool atSegmentBoundary() const { return step_ % settings_.segment_steps == 0; }
  const SchedulerSettings& settings() const { return settings_; }
  const std::vector<Component*>& components() const { return components_; }
  // Gauss–Seidel order: wall time spent so far in each component's advance and in the
  // exchanges run just before it (index as components()); zeros in Jacobi order. A component
  // running beside: its advances' time on the worker.
  const std::vector<double>& advanceSeconds() const { return advance_seconds_; }
  const std::vector<double>& exchangeSeconds() const { return exchange_seconds_; }
  // Whether component i runs beside the others (decided in initialize()), whether on a worker
  // thread, and the main thread's time spent waiting for the worker at the joins.
  bool runsBeside(std::size_t i) const { return i < beside_.size() && beside_[i]; }
  bool hasWorker() const { return worker_ != nullptr; }
  double besideWaitSeconds() const { return beside_wait_seconds_; }
  // Joins every advance still running on the worker (its state is then the one the one-thread
  // run has at this step). The run calls it before it reads states off the observation grid —
  // a checkpoint at a derailment, the statistics at the end; save() calls it too. A failure of
  // such an advance is rethrown here.
  void synchronize();

 private:
  void beginSegment();
  bool due(const Coupling& c) const { return step_ % c.interval() == 0; }
  void decideBeside();
  void stepGaussSeidel(double t, double h);
  void joinBeside(std::size_t i);

  class Worker;

  SchedulerSettings settings_;
  std::vector<Component*> components_;
  std::vector<Coupling*> couplings_;
  // Gauss–Seidel: the couplings exchanged just before component i advances.
  std::vector<std::vector<Coupling*>> before_;
  std::vector<double> advance_seconds_, exchange_seconds_;
  std::vector<std::exception_ptr> errors_;  // Jacobi: one slot per component for exceptions thrown in parallel
  std::vector<bool> beside_;                // per component: runs beside (Gauss–Seidel, threads > 1)
  std::vector<bool> in_flight_;             // per component: an advance running on the worker
  std::vector<std::size_t> beside_order_;   // the components running beside, by advance interval
  double beside_wait_seconds_ = 0;
  std::unique_ptr<Worker> worker_;
  std::int64_t step_ = 0;
  std::int64_t segment_started_ = -1;
  bool initialized_ = false;
};

}  // namespace hstsim
