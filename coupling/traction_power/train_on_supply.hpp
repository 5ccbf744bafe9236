#pragma once
// The electro-mechanical loop between a train's drives (longitudinal or multibody) and the traction power
// supply (issue 17; traction_power.md §10, §11.2–3). Every exchange:
//  - each pantograph of the train loads the network at its chainage with the power the drives
//    draw there (+ motoring, − regenerating; P_panto of §10, from the train's current state);
//  - it takes back the network's voltage at that point, which limits the drives' traction and
//    regeneration (I_max(U) with hysteresis, subsystems/traction);
//  - inside a neutral section of the line (power_supply.neutral_sections) the pantograph does not
//    collect: the drives run on the DC link's hold-up, then lose their torque (the train coasts
//    through), and the network sees no load there.
// The voltage reaches the train one exchange late (the train advances before the network in
// Gauss–Seidel order, with the voltage of the last solve): electrical transients last
// milliseconds, the train's mechanics seconds, so the lag of one exchange interval (1 ms–0.1 s)
// is the time loop §10 proposes. The state the loop needs (the voltage held by the train, its
// collection flags and the limiters' hysteresis) lives in the two components' checkpoints, so the
// coupling itself has none.
#include <array>
#include <string>
#include <vector>

#include "hstsim/core/cosim.hpp"
#include "subsystems/power_supply/power_supply_component.hpp"
#include "subsystems/train/pantograph_load.hpp"

namespace hstsim::coupling {

class TrainOnPowerSupply final : public Coupling {
 public:
  // Adds one network pantograph per train pantograph (on `track` of the line) to the supply;
  // call before the scheduler initialises.
  // The train: the longitudinal or the multibody train (train::PantographLoad).
  TrainOnPowerSupply(std::string name, int interval, train::PantographLoad& train, power_supply::TractionPowerSupply& supply,
                     const power_supply::PowerSupplyConfig& config, int track);

  void exchange(double t) override;
  std::vector<const Component*> targets() const override { return {&train_.loadComponent(), &supply_}; }
  std::vector<const Component*> sources() const override { return {&train_.loadComponent(), &supply_}; }

  // True when chainage s lies inside a neutral section.
  bool inNeutralSection(double s) const;

 private:
  train::PantographLoad& train_;
  power_supply::TractionPowerSupply& supply_;
  std::vector<std::size_t> index_;            // network pantograph of train pantograph k
  std::vector<std::array<double, 2>> neutral_;  // [start, end] of each neutral section, m
};

}  // namespace hstsim::coupling
