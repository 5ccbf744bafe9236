#pragma once
// Moving-load coupling: hands the axle forces of a MovingLoadTrain to a Viaduct deck. The
// positions travel with the train's constant speed inside the macro step (the deck evaluates
// x_ref + v·(t − t_ref) at every residual call), so the load moves continuously; the force
// magnitudes go through the relaxation-factor predictor.
#include "hstsim/core/cosim.hpp"
#include "subsystems/bridge/viaduct.hpp"
#include "subsystems/moving_loads/moving_load_train.hpp"

namespace hstsim::coupling {

class AxleLoadsOnDeck final : public Coupling {
 public:
  AxleLoadsOnDeck(std::string name, int interval, double lambda, const moving_loads::MovingLoadTrain& train,
                  bridge::Viaduct& deck);

  void exchange(double t) override;
  std::vector<const Component*> targets() const override { return {&deck_}; }
  std::vector<const Component*> sources() const override { return {&train_}; }
  void saveState(StateArchive& archive) const override { predictor_.save(archive, "couplings/" + name()); }
  void loadState(const StateArchive& archive) override { predictor_.load(archive, "couplings/" + name()); }

 private:
  const moving_loads::MovingLoadTrain& train_;
  bridge::Viaduct& deck_;
  RelaxationPredictor predictor_;
  Vector forces_;
  std::vector<bridge::DeckLoad> loads_;
};

}  // namespace hstsim::coupling
