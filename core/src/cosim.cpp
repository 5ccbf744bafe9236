#include "hstsim/core/cosim.hpp"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <numeric>
#include <stdexcept>
#include <thread>
#include <utility>

#include <omp.h>

#include "hstsim/core/stop_request.hpp"

namespace hstsim {

// One thread that runs the advances of the components beside the others, in the order posted.
// At most one advance per component is pending (it is joined before the next is posted), so the
// queue is a fixed ring of one slot per component: nothing is allocated per step.
class Scheduler::Worker {
 public:
  explicit Worker(std::size_t components) : slots_(components), ring_(components) { thread_ = std::thread([this] { run(); }); }
  ~Worker() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    posted_.notify_all();
    thread_.join();
  }

  void post(std::size_t i, Component& c, double t, double h) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      slots_[i] = Slot{&c, t, h, false, nullptr, 0.0};
      ring_[(head_ + count_) % ring_.size()] = i;
      ++count_;
    }
    posted_.notify_one();
  }

  // Waits for component i's advance; returns its wall time on the worker and its failure, if any.
  std::pair<double, std::exception_ptr> wait(std::size_t i) {
    std::unique_lock<std::mutex> lock(mutex_);
    finished_.wait(lock, [&] { return slots_[i].done; });
    Slot& s = slots_[i];
    s.done = false;
    return {s.seconds, std::exchange(s.error, nullptr)};
  }

 private:
  struct Slot {
    Component* component = nullptr;
    double t = 0, h = 0;
    bool done = false;
    std::exception_ptr error;
    double seconds = 0;
  };

  void run() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      posted_.wait(lock, [&] { return stop_ || count_ > 0; });
      if (count_ == 0) return;  // stopping with nothing left to do
      const std::size_t i = ring_[head_];
      head_ = (head_ + 1) % ring_.size();
      --count_;
      Slot job = slots_[i];
      lock.unlock();
      const auto t0 = std::chrono::steady_clock::now();
      std::exception_ptr error;
      try {
        job.component->advance(job.t, job.h);
      } catch (...) {
        error = std::current_exception();
      }
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      lock.lock();
      slots_[i].error = error;
      slots_[i].seconds = seconds;
      slots_[i].done = true;
      finished_.notify_all();
    }
  }

  std::vector<Slot> slots_;
  std::vector<std::size_t> ring_;
  std::size_t head_ = 0, count_ = 0;
  bool stop_ = false;
  std::mutex mutex_;
  std::condition_variable posted_, finished_;
  std::thread thread_;
};

Coupling::Coupling(std::string name, int interval) : name_(std::move(name)), interval_(interval) {
  if (interval_ < 1) throw std::invalid_argument("coupling '" + name_ + "': exchange interval must be >= 1");
}

RelaxationPredictor::RelaxationPredictor(double lambda, Index size)
    : lambda_(lambda), previous_(Vector::Zero(size)), predicted_(Vector::Zero(size)) {}

const Vector& RelaxationPredictor::update(const Vector& f_now) {
  if (has_previous_ && lambda_ != 0.0) {
    predicted_ = (1.0 + lambda_) * f_now - lambda_ * previous_;
  } else {
    predicted_ = f_now;  // first exchange: no history to extrapolate from
  }
  previous_ = f_now;
  has_previous_ = true;
  return predicted_;
}

void RelaxationPredictor::save(StateArchive& a, const std::string& prefix) const {
  a.putReals(prefix + "/previous", std::span(previous_.data(), previous_.size()));
  a.putInt(prefix + "/has_previous", has_previous_ ? 1 : 0);
}

void RelaxationPredictor::load(const StateArchive& a, const std::string& prefix) {
  const auto& p = a.reals(prefix + "/previous", previous_.size());
  previous_ = Eigen::Map<const Vector>(p.data(), static_cast<Index>(p.size()));
  has_previous_ = a.integer(prefix + "/has_previous") != 0;
}

Scheduler::Scheduler(const SchedulerSettings& settings) : settings_(settings) {
  if (!(settings_.macro_step > 0)) throw std::invalid_argument("macro step must be > 0");
  if (settings_.segment_steps < 1) throw std::invalid_argument("segment must hold at least one macro step");
  if (settings_.observation_steps < 1) throw std::invalid_argument("observation interval must hold at least one macro step");
}

Scheduler::~Scheduler() {
  // An advance still on the worker (a run that failed elsewhere) finishes before the components
  // can go; its own failure no longer matters.
  for (std::size_t i = 0; i < in_flight_.size(); ++i)
    if (in_flight_[i]) worker_->wait(i);
}

void Scheduler::decideBeside() {
  const std::size_t n = components_.size();
  beside_.assign(n, false);
  in_flight_.assign(n, false);
  beside_order_.clear();
  if (settings_.order != SchedulerOrder::kGaussSeidel) return;
  bool any = false;
  for (std::size_t i = 0; i < n; ++i) {
    const Component* c = components_[i];
    const int every = c->advanceInterval();
    if (every <= 1 || settings_.segment_steps % every != 0 || settings_.observation_steps % every != 0) continue;
    if (dynamic_cast<const StopSource*>(c)) continue;  // the run asks it after every step
    bool touched_between = false;
    for (const Coupling* k : couplings_) {
      if (k->interval() % every == 0) continue;
      const auto t = k->targets(), s = k->sources();
      if (std::find(t.begin(), t.end(), c) != t.end() || std::find(s.begin(), s.end(), c) != s.end()) touched_between = true;
    }
    if (touched_between) continue;
    beside_[i] = true;
    beside_order_.push_back(i);
    any = true;
  }
  // Posted in the order of their joins (shortest interval first), so that a join does not wait
  // behind a longer advance posted at the same step (the worker runs them in order).
  std::stable_sort(beside_order_.begin(), beside_order_.end(),
                   [&](std::size_t a, std::size_t b) { return components_[a]->advanceInterval() < components_[b]->advanceInterval(); });
  if (any && settings_.threads > 1) {
    worker_ = std::make_unique<Worker>(n);
    omp_set_num_threads(settings_.threads - 1);
  }
}

void Scheduler::joinBeside(std::size_t i) {
  if (!in_flight_[i]) return;
  const auto t0 = std::chrono::steady_clock::now();
  auto [seconds, error] = worker_->wait(i);
  beside_wait_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  in_flight_[i] = false;
  advance_seconds_[i] += seconds;
  if (error) std::rethrow_exception(error);
}

void Scheduler::synchronize() {
  std::exception_ptr first;
  for (std::size_t i = 0; i < in_flight_.size(); ++i) {
    try {
      joinBeside(i);
    } catch (...) {
      if (!first) first = std::current_exception();
    }
  }
  if (first) std::rethrow_exception(first);
}

void Scheduler::add(Component& c) { components_.push_back(&c); }
void Scheduler::add(Coupling& c) { couplings_.push_back(&c); }

void Scheduler::initialize() {
  before_.assign(components_.size(), {});
  advance_seconds_.assign(components_.size(), 0.0);
  exchange_seconds_.assign(components_.size(), 0.0);
  errors_.assign(components_.size(), nullptr);
  for (Coupling* c : couplings_) {
    std::size_t first = components_.size();
    for (const Component* t : c->targets()) {
      auto it = std::find(components_.begin(), components_.end(), t);
      if (it == components_.end()) throw std::logic_error("coupling '" + c->name() + "' targets an unknown component");
      first = std::min(first, static_cast<std::size_t>(it - components_.begin()));
    }
    if (first == components_.size()) throw std::logic_error("coupling '" + c->name() + "' has no target");
    before_[first].push_back(c);
    // Inputs are not part of a component's checkpoint: every coupling must exchange at each
    // segment boundary so that a restarted run rebuilds them exactly.
    if (settings_.segment_steps % c->interval() != 0) {
      throw std::invalid_argument("coupling '" + c->name() + "': the checkpoint segment must be a multiple of its exchange interval");
    }
  }
  decideBeside();
  step_ = 0;
  const double t0 = time();
  // Initial states first (sources publish their outputs), then the first exchange, so that
  // targets start from consistent inputs at t0.
  for (Component* c : components_) c->initialize(t0);
  for (Coupling* c : couplings_) c->exchange(t0);
  initialized_ = true;
}

void Scheduler::save(StateArchive& archive) {
  synchronize();
  archive.putInt("scheduler/step", step_);
  archive.putReal("scheduler/time", time());
  for (const Component* c : components_) c->saveState(archive);
  for (const Coupling* c : couplings_) c->saveState(archive);
}

void Scheduler::restore(const StateArchive& archive) {
  if (!initialized_) throw std::logic_error("Scheduler::restore before initialize");
  synchronize();
  step_ = archive.integer("scheduler/step");
  for (Component* c : components_) c->loadState(archive);
  for (Coupling* c : couplings_) c->loadState(archive);
  segment_started_ = -1;
}

void Scheduler::beginSegment() {
  const double t = time();
  for (Component* c : components_) c->beginSegment(t);
  segment_started_ = step_;
}

void Scheduler::stepGaussSeidel(double t, double h) {
  // Wall time per component and per exchange (two clock reads each, ≈ 50 ns against the
  // ≥ µs a component's step costs): the performance record's split by subsystem.
  using clock = std::chrono::steady_clock;
  const std::size_t n = components_.size();
  for (std::size_t i = 0; i < n; ++i) {
    auto t0 = clock::now();
    for (Coupling* c : before_[i])
      if (due(*c)) c->exchange(t);
    auto t1 = clock::now();
    exchange_seconds_[i] += std::chrono::duration<double>(t1 - t0).count();
    if (beside_[i]) continue;  // advanced at the end of the step that starts its interval
    components_[i]->advance(t, h);
    advance_seconds_[i] += std::chrono::duration<double>(clock::now() - t1).count();
  }
  for (const std::size_t i : beside_order_)
    if ((step_ + 1) % components_[i]->advanceInterval() == 0) joinBeside(i);  // its interval ends with this step
  for (const std::size_t i : beside_order_) {
    const std::int64_t every = components_[i]->advanceInterval();
    if (step_ % every != 0) continue;
    // Its interval starts here: the self-paced call it would make at the interval's last step.
    const double t_last = timeAt(step_ + every - 1);
    if (worker_) {
      worker_->post(i, *components_[i], t_last, h);
      in_flight_[i] = true;
    } else {
      auto t0 = clock::now();
      components_[i]->advance(t_last, h);
      advance_seconds_[i] += std::chrono::duration<double>(clock::now() - t0).count();
    }
  }
}

void Scheduler::step() {
  if (!initialized_) throw std::logic_error("Scheduler::step before initialize");
  if (atSegmentBoundary() && segment_started_ != step_) beginSegment();
  const double t = time();
  const double h = settings_.macro_step;
  if (settings_.order == SchedulerOrder::kGaussSeidel) {
    try {
      stepGaussSeidel(t, h);
    } catch (...) {
      try {
        synchronize();  // nothing may keep running on a component the failure will unwind
      } catch (...) {
      }
      throw;
    }
  } else {
    // Jacobi: every exchange sees the state at t, then all components advance at once. The
    // exchanges run in a fixed order on this thread and each component integrates serially,
    // so the result does not depend on the thread count.
    for (Coupling* c : couplings_)
      if (due(*c)) c->exchange(t);
    const int n = static_cast<int>(components_.size());
    std::vector<std::exception_ptr>& errors = errors_;  // sized once in initialize(): no allocation per step
#pragma omp parallel for schedule(static) num_threads(settings_.threads) if (settings_.threads > 1)
    for (int i = 0; i < n; ++i) {
      try {
        components_[i]->advance(t, h);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
    for (auto& e : errors) {
      if (e) {
        const std::exception_ptr first = e;
        std::fill(errors.begin(), errors.end(), nullptr);
        std::rethrow_exception(first);
      }
    }
  }
  ++step_;
}

}  // namespace hstsim

