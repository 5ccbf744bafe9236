#pragma once
// The traction power supply as a co-simulation component. It has no dynamic state of its own:
// at every macro step it inserts the pantographs at their chainage, solves the network
// (TractionNetwork) and holds the pantograph voltages for the trains. Loads come from two
// sources: the prescribed trains of `power_supply.trains` (position and power tables, driven
// here: the timetable-driven power simulation) and pantographs added by the composition root
// (addPantograph) whose load a coupling sets with setLoad before each advance. The checkpoint
// holds the limiter states and the last solution's pantograph voltages (what a coupling reads
// before the first advance after a restart); every solve starts from the open-circuit voltages
// and the first solve of each segment factorises afresh, so a restarted run is bitwise the same.
#include <string>
#include <vector>

#include "hstsim/core/cosim.hpp"
#include "subsystems/power_supply/traction_network.hpp"

namespace hstsim::power_supply {

class TractionPowerSupply final : public Component {
 public:
  // `solve_every`: macro steps between network solves (power_supply.interval / macro step).
  TractionPowerSupply(std::string name, const PowerSupplyConfig& config, int solve_every = 1);

  // An externally driven pantograph (before initialize). Returns its index k.
  std::size_t addPantograph(const std::string& name, int track);
  std::size_t pantographCount() const { return network_.pantographs().size(); }
  // Input for the next advance: pantograph k at `chainage` (m) draws `power` (W, + motoring,
  // − regeneration) when `collecting`.
  void setLoad(std::size_t k, double chainage, double power, bool collecting);
  // RMS voltage contact wire–rail at pantograph k from the last solve, V.
  double pantographVoltage(std::size_t k) const { return voltage_[k]; }

  void initialize(double t0) override;
  void beginSegment(double) override { fresh_ = true; }
  void advance(double t, double h) override;
  void declareOutputs(OutputRecorder& out) override;
  void recordOutputs(OutputRecorder& out) override;
  void saveState(StateArchive& archive) const override;
  void loadState(const StateArchive& archive) override;
  IntegratorStatistics statistics() const override;

  const TractionNetwork& network() const { return network_; }
  // The prescribed trains' lead-pantograph chainage and power at time t.
  static double trainChainage(const PrescribedTrainConfig& c, double t);
  static double trainPower(const PrescribedTrainConfig& c, double t);

 private:
  void prescribe(double t);
  void solveAt(double t);

  PowerSupplyConfig config_;
  TractionNetwork network_;
  std::size_t prescribed_ = 0;  // pantographs of the prescribed trains come first
  std::vector<int> train_of_;   // prescribed train per pantograph (−1 external)
  std::vector<double> voltage_, row_;
  bool fresh_ = true;
  int solve_every_ = 1;
  std::int64_t step_ = 0;  // macro steps advanced since t0
  long solves_ = 0, iterations_ = 0;
  int series_[10] = {-1, -1, -1, -1, -1, -1, -1, -1, -1, -1};
};

}  // namespace hstsim::power_supply
