#include "coupling/moving_load/axle_loads_on_deck.hpp"

namespace hstsim::coupling {

AxleLoadsOnDeck::AxleLoadsOnDeck(std::string name, int interval, double lambda,
                                 const moving_loads::MovingLoadTrain& train, bridge::Viaduct& deck)
    : Coupling(std::move(name), interval), train_(train), deck_(deck),
      predictor_(lambda, static_cast<Index>(train.axleCount())),
      forces_(static_cast<Index>(train.axleCount())), loads_(train.axleCount()) {
  deck_.model().reserveLoads(train.axleCount());
}

void AxleLoadsOnDeck::exchange(double /*t*/) {
  const std::size_t n = train_.axleCount();
  for (std::size_t i = 0; i < n; ++i) forces_(static_cast<Index>(i)) = train_.axleLoad(i);
  const Vector& f = predictor_.update(forces_);
  for (std::size_t i = 0; i < n; ++i) {
    bridge::DeckLoad& l = loads_[i];
    l.x_ref = train_.axlePosition(i);
    l.t_ref = train_.time();
    l.speed = train_.speed();
    l.y = train_.lateralOffset();
    l.force = {0.0, 0.0, -f(static_cast<Index>(i))};  // axle forces act downwards
  }
  deck_.setLoads(loads_);
}

}  // namespace hstsim::coupling
