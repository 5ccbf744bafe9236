#include "coupling/traction_power/train_on_supply.hpp"

namespace hstsim::coupling {

TrainOnPowerSupply::TrainOnPowerSupply(std::string name, int interval, train::PantographLoad& train, power_supply::TractionPowerSupply& supply,
                                       const power_supply::PowerSupplyConfig& config, int track)
    : Coupling(std::move(name), interval), train_(train), supply_(supply) {
  for (std::size_t k = 0; k < train_.pantographCount(); ++k)
    index_.push_back(supply_.addPantograph(train_.loadComponent().name() + "_pantograph_" + std::to_string(k + 1), track));
  for (const auto& n : config.neutral_sections) neutral_.push_back({n.start, n.end});
}

bool TrainOnPowerSupply::inNeutralSection(double s) const {
  for (const auto& n : neutral_)
    if (s >= n[0] && s <= n[1]) return true;
  return false;
}

void TrainOnPowerSupply::exchange(double) {
  for (std::size_t k = 0; k < index_.size(); ++k) {
    const double s = train_.pantographChainage(k);
    const bool collecting = !inNeutralSection(s);
    train_.setCollecting(k, collecting);
    supply_.setLoad(index_[k], s, collecting ? train_.pantographPower(k) : 0.0, collecting);
    train_.setSupplyVoltage(k, supply_.pantographVoltage(index_[k]));
  }
}

}  // namespace hstsim::coupling
