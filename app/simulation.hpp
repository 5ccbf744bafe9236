#pragma once
// The assembled co-simulation of one case: components, couplings and the scheduler, built
// from a validated CaseConfig. The only place that wires subsystems together.
#include <memory>

#include "app/case_config.hpp"
#include "coupling/moving_load/axle_loads_on_deck.hpp"
#include "hstsim/core/cosim.hpp"
#include "subsystems/bridge/viaduct.hpp"
#include "subsystems/moving_loads/moving_load_train.hpp"

namespace hstsim::app {

class Simulation {
 public:
  Simulation(const CaseConfig& config, int threads);

  Scheduler& scheduler() { return scheduler_; }
  const Scheduler& scheduler() const { return scheduler_; }
  const CaseConfig& config() const { return config_; }
  const bridge::Viaduct& bridge() const { return bridge_; }

  // The time series (a "time" column first), then every component's outputs.
  void declareOutputs(OutputRecorder& out);
  void recordOutputs(OutputRecorder& out);
  IntegratorStatistics statistics() const;

 private:
  CaseConfig config_;
  moving_loads::MovingLoadTrain train_;
  bridge::Viaduct bridge_;
  coupling::AxleLoadsOnDeck axle_loads_;
  Scheduler scheduler_;
  int time_series_ = -1;
};

}  // namespace hstsim::app
