#pragma once
// Couplings of the track window (coupling/track/README.md):
//  RailsOnTrackStructure — fastener forces of the rails onto the slab seats, the seats' motion
//      back as the fasteners' base motion (staggered, every track.substructure_interval macro
//      steps, the rate at which the slabs + deck advance);
//  AxleLoadsOnRails — a MovingLoadTrain's constant axle forces, half on each rail (with its
//      braking ratio: a forward force at the running surface too);
//  SprungMassesOnRails — the wheel–rail contact of MovingSprungMasses: rail motion under each
//      wheel to the masses, contact forces to the rails (every macro step).
// Every rail load carries its position and speed, so the rails evaluate it at x(t) inside the step.
#include <functional>
#include <vector>

#include "hstsim/core/cosim.hpp"
#include "subsystems/moving_loads/moving_load_train.hpp"
#include "subsystems/moving_loads/moving_sprung_masses.hpp"
#include "subsystems/track/rail.hpp"
#include "subsystems/track/track_structure.hpp"

namespace hstsim::coupling {

class RailsOnTrackStructure final : public Coupling {
 public:
  // The rails' supports must be the structure's seats (TrackConfig::railConfig does that).
  // step: the substructure step (interval × macro step) over which the exchanged values act;
  // with `midpoint` both sides' states are predicted to its middle (q + step/2 · v), with `secant`
  // from the last two exchanged displacements (q + (q − q_prev)/2).
  RailsOnTrackStructure(std::string name, int interval, track::Rail& rails, track::TrackStructure& structure,
                        track::RailSeatExchange mode = track::RailSeatExchange::kHeld, double step = 0.0);

  void exchange(double t) override;
  // The exchange for given states instead of the components' current ones: the seats' motion
  // (q, v) to the rails' fastener bases, the fastener forces of the rail state (rail_q,
  // rail_v) on those bases to the seats (not yet assembled: TrackStructureModel::
  // assembleFastenerLoads). The static preload iterates on it (track_statics.hpp).
  void transfer(double t, VectorCRef rail_q, VectorCRef rail_v, VectorCRef q, VectorCRef v);
  std::vector<const Component*> targets() const override { return {&rails_, &structure_}; }
  std::vector<const Component*> sources() const override { return {&rails_, &structure_}; }
  // secant: the previous exchange's displacements are state (a restart continues with them).
  void saveState(StateArchive& archive) const override;
  void loadState(const StateArchive& archive) override;
  // secant: forget the previous exchange (the static preload restarted both sides from another
  // state); the next exchange takes q − step·v in its place, i.e. predicts once as midpoint does.
  void resetHistory() { history_ = false; }

 private:
  void exchangeSecant(double t);

  track::Rail& rails_;
  track::TrackStructure& structure_;
  std::vector<track::SupportBaseMotion> base_;
  std::vector<track::FastenerForce> forces_;
  track::RailSeatExchange mode_;
  double step_;
  Vector rail_q_mid_, q_mid_;  // the predicted states (midpoint, secant), sized once (again after a span-window shift)
  // secant: the displacements of the previous exchange, its time and both windows' starts then
  // (a window shift or a span-window rebuild changes the bases: the history is not used across it).
  Vector rail_q_prev_, q_prev_;
  double t_prev_ = 0, rail_start_prev_ = 0, structure_start_prev_ = 0;
  bool history_ = false;
};

// The sliding window (track_bridge.md §5): at its exchanges (segment boundaries) shifts the
// rails by whole slabs' worth of supports and the slab row by the same slabs, once the train's
// last axle is more than `rear_boundary` + one shift ahead of the window start, as
// long as the shifted window ends before `limit_end` (the deck's end on a viaduct). Nested:
// spans (TrackStructure's span window) and slabs enter and leave whole, the rails' supports
// stay on the seats.
class TrackWindow final : public Coupling {
 public:
  TrackWindow(std::string name, int interval, track::Rail& rails, track::TrackStructure& structure,
              std::function<double(double)> last_axle, double rear_boundary, int slabs_per_shift, double limit_end);

  void exchange(double t) override;
  std::vector<const Component*> targets() const override { return {&rails_, &structure_}; }
  std::vector<const Component*> sources() const override { return {&rails_, &structure_}; }
  int shifts() const { return shifts_; }

 private:
  track::Rail& rails_;
  track::TrackStructure& structure_;
  std::function<double(double)> last_axle_;
  double rear_, limit_end_;
  int slabs_;
  int shifts_ = 0;
};

class AxleLoadsOnRails final : public Coupling {
 public:
  AxleLoadsOnRails(std::string name, int interval, const moving_loads::MovingLoadTrain& train, track::Rail& rails);

  void exchange(double t) override;
  std::vector<const Component*> targets() const override { return {&rails_}; }
  std::vector<const Component*> sources() const override { return {&train_}; }

 private:
  const moving_loads::MovingLoadTrain& train_;
  track::Rail& rails_;
  double head_;  // running surface above the rail axis: the braking force's lever
  std::vector<track::RailLoad> loads_;
};

class SprungMassesOnRails final : public Coupling {
 public:
  SprungMassesOnRails(std::string name, int interval, moving_loads::MovingSprungMasses& masses, track::Rail& rails);

  void exchange(double t) override;
  std::vector<const Component*> targets() const override { return {&masses_, &rails_}; }
  std::vector<const Component*> sources() const override { return {&masses_, &rails_}; }

 private:
  moving_loads::MovingSprungMasses& masses_;
  track::Rail& rails_;
  std::vector<track::RailLoad> loads_;
  std::vector<moving_loads::WheelRailInput> inputs_;
  std::vector<double> x_;                     // axle chainages of the exchange
  std::vector<track::RailPointMotion> motion_;  // rail motion under them, 2 per axle
};

}  // namespace hstsim::coupling
