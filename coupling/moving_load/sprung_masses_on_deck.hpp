#pragma once
// Moving sprung masses directly on a Viaduct deck (no track layer): the vehicle–bridge
// interaction (VBI) setting of the literature (Yang & Yau 1997, Biggs's sprung mass), where the
// suspension's foot rides on the girder. Every macro step: the deck's vertical displacement and
// total rate ∂u_z/∂t + V ∂u_z/∂x under every axle → the masses' contact (its wheels'
// "rail" input, extrapolated linearly inside their step), and the wheels' contact forces of the
// exchange instant → the deck as loads moving at the masses' speed (evaluated at x(t) inside the
// deck's step). The same point and the same vertical direction serve kinematics and load, so the
// exchanged power is consistent. Off the deck (before the first abutment, after the last) the
// wheels ride on a rigid approach: zero input, and the deck ignores the load.
//
// Both wheels of an axle act at the girder axis (y = 0): the masses are vertical only, and the
// benchmark is a plane beam; the deck's torsion is not loaded.
//
// Stability (same scheme as SprungMassesOnRails, coupling/track/README.md): the stiff contact is
// implicit inside the masses' integration against the extrapolated deck motion; the deck gets the
// contact force held over its step. The loop gain is the contact stiffness against the deck's
// local mass: k_H ≈ 2e9 N/m per axle on a girder node of ≈ 1–2 t, ω ≈ 1e3 rad/s, ω·H ≈ 0.1 at
// 0.1 ms — well inside the bound ω·H < 2 of an explicit exchange.
#include <vector>

#include "hstsim/core/cosim.hpp"
#include "subsystems/bridge/viaduct.hpp"
#include "subsystems/moving_loads/moving_sprung_masses.hpp"

namespace hstsim::coupling {

class SprungMassesOnDeck final : public Coupling {
 public:
  SprungMassesOnDeck(std::string name, int interval, moving_loads::MovingSprungMasses& masses, bridge::Viaduct& deck);

  void exchange(double t) override;
  std::vector<const Component*> targets() const override { return {&masses_, &deck_}; }
  std::vector<const Component*> sources() const override { return {&masses_, &deck_}; }

 private:
  moving_loads::MovingSprungMasses& masses_;
  bridge::Viaduct& deck_;
  std::vector<bridge::DeckLoad> loads_;
  std::vector<moving_loads::WheelRailInput> inputs_;
};

}  // namespace hstsim::coupling
