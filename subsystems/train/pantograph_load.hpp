#pragma once
// A train as an electrical load on the traction network (issue 17; traction_power.md §10): what
// the power-supply coupling (coupling/traction_power) needs of the longitudinal and of the
// multibody train, once per exchange.
#include <cstddef>

#include "hstsim/core/cosim.hpp"

namespace hstsim::train {

class PantographLoad {
 public:
  virtual ~PantographLoad() = default;
  virtual const Component& loadComponent() const = 0;  // the train component itself (the coupling's source and target)
  virtual std::size_t pantographCount() const = 0;
  virtual double pantographChainage(std::size_t k) const = 0;  // m, now
  virtual double pantographPower(std::size_t k) const = 0;     // W drawn (+ motoring, − regeneration)
  virtual void setSupplyVoltage(std::size_t k, double volts) = 0;  // V RMS at the pantograph, held until the next exchange
  virtual void setCollecting(std::size_t k, bool on) = 0;      // false: no current (neutral section, loss of contact)
};

}  // namespace hstsim::train
