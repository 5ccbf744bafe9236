#include "app/simulation.hpp"

#include <array>

namespace hstsim::app {

namespace {
SchedulerSettings schedulerSettings(const CaseConfig& c, int threads) {
  SchedulerSettings s;
  s.t0 = c.simulation.start_time;
  s.macro_step = c.simulation.macro_step;
  s.order = c.simulation.order;
  s.segment_steps = stepPlan(c).segment_steps;
  s.threads = threads;
  return s;
}
}  // namespace

Simulation::Simulation(const CaseConfig& config, int threads)
    : config_(config),
      train_("train", config.train),
      bridge_("bridge", config.bridge),
      axle_loads_("axle_loads", config.couplings.axle_loads.interval, config.couplings.axle_loads.predictor_lambda,
                  train_, bridge_),
      scheduler_(schedulerSettings(config, threads)) {
  // Gauss–Seidel order: the train moves first, so the deck integrates with the newest loads.
  scheduler_.add(train_);
  scheduler_.add(bridge_);
  scheduler_.add(axle_loads_);
}

void Simulation::declareOutputs(OutputRecorder& out) {
  time_series_ = out.declare({"time", "s", "Simulated time of each output row", {"t"}});
  for (Component* c : scheduler_.components()) c->declareOutputs(out);
}

void Simulation::recordOutputs(OutputRecorder& out) {
  const std::array<double, 1> t{scheduler_.time()};
  out.record(time_series_, t);
  for (Component* c : scheduler_.components()) c->recordOutputs(out);
}

IntegratorStatistics Simulation::statistics() const {
  IntegratorStatistics s;
  for (const Component* c : scheduler_.components()) s += c->statistics();
  return s;
}

}  // namespace hstsim::app
