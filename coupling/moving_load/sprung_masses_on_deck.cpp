#include "coupling/moving_load/sprung_masses_on_deck.hpp"

namespace hstsim::coupling {

SprungMassesOnDeck::SprungMassesOnDeck(std::string name, int interval, moving_loads::MovingSprungMasses& masses, bridge::Viaduct& deck)
    : Coupling(std::move(name), interval), masses_(masses), deck_(deck), loads_(masses.axleCount()), inputs_(2 * masses.axleCount()) {
  deck_.model().reserveLoads(loads_.size());
}

void SprungMassesOnDeck::exchange(double t) {
  const double speed = masses_.speed();
  const double lo = deck_.model().deckStart(), hi = deck_.model().deckEnd();
  for (std::size_t i = 0; i < masses_.axleCount(); ++i) {
    const double x = masses_.axlePosition(i, t);
    moving_loads::WheelRailInput in;
    if (x >= lo && x <= hi) {
      // The deck's own state is at t (the coupling runs at the step's start, before either side
      // advances). pitch = −∂u_z/∂x, so the convective part of the rate is −V·pitch.
      const bridge::DeckMotion d = deck_.deckMotionAt(x, 0);
      const bridge::DeckMotion v = deck_.deckMotionAt(x, 1);
      in = {d.displacement.z(), v.displacement.z() - speed * d.pitch};
    }
    inputs_[2 * i] = inputs_[2 * i + 1] = in;
  }
  masses_.setRailInput(t, inputs_);
  for (std::size_t i = 0; i < masses_.axleCount(); ++i) {
    bridge::DeckLoad& l = loads_[i];
    l.x_ref = masses_.axlePosition(i, t);
    l.t_ref = t;
    l.speed = speed;
    l.y = 0.0;
    l.force = {0.0, 0.0, -(masses_.contactForce(i, 0) + masses_.contactForce(i, 1))};  // the wheels' reaction on the deck
  }
  deck_.setLoads(loads_);
}

}  // namespace hstsim::coupling
