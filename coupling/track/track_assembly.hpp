#pragma once
// The coupled track window put together: rails, slabs + foundation, their coupling, the loads
// (constant axle loads or sprung masses) and optionally the sliding window, added to a
// scheduler in the Gauss–Seidel order loads → rails → slabs (app/simulation.cpp, the tests and
// bench/track_viaduct.cpp all build it here).
#include <cstdint>
#include <memory>

#include "coupling/track/cars_on_rails.hpp"
#include "coupling/track/track_statics.hpp"

namespace hstsim::coupling {

struct TrackAssemblyInputs {
  const bridge::ViaductConfig* viaduct = nullptr;         // foundation viaduct
  const moving_loads::MovingLoadConfig* train = nullptr;  // either constant axle loads …
  int axle_load_interval = 1;
  const moving_loads::SprungMassConfig* sprung_masses = nullptr;  // … or sprung masses …
  // … or multibody cars: the component owning them (a Vehicle or a MultibodyTrain, added to the
  // scheduler first by addTo) and its cars.
  Component* cars_component = nullptr;
  std::vector<vehicle::Car*> cars;
  double macro_step = 0;  // the scheduler's base step (the cars' rail input is extrapolated over it)
  const bridge::GroundExcitation* earthquake = nullptr;  // absolute formulation
  std::int64_t segment_steps = 0;  // the sliding window checks at every segment boundary
  double limit_end = 1e300;        // the window stays before this chainage (the deck's end)
};

struct TrackAssembly {
  std::unique_ptr<moving_loads::MovingLoadTrain> train;
  std::unique_ptr<moving_loads::MovingSprungMasses> sprung_masses;
  std::unique_ptr<track::Rail> rails;
  std::unique_ptr<track::TrackStructure> structure;
  std::unique_ptr<RailsOnTrackStructure> rail_seats;
  std::unique_ptr<AxleLoadsOnRails> axle_loads;
  std::unique_ptr<SprungMassesOnRails> wheel_rail;
  Component* cars_component = nullptr;  // not owned
  std::unique_ptr<CarWheels> car_wheels;
  std::unique_ptr<RailMotionUnderWheels> rail_motion;   // rails → cars
  std::unique_ptr<WheelForcesOnRails> wheel_forces;     // cars → rails
  std::unique_ptr<TrackWindow> window;  // with track.window.sliding

  TrackAssembly(const track::TrackConfig& config, const TrackAssemblyInputs& in);
  void addTo(Scheduler& scheduler);
  // With track.static_preload (a fresh run, after Scheduler::initialize at t): every
  // component restarts from the coupled static state under the wheels' static loads — rails
  // and slabs + foundation from solveTrackStatics, velocities zero (under an earthquake the
  // structure's quasi-static ground rate), the sprung masses lowered by the rail's static
  // deflection under their wheels (z_w = w_rail − δ0, z_s = z_w − m_s g/k_s: their own
  // equilibrium on the deflected rail). Multibody cars are lowered onto the deflected rails as
  // rigid bodies (lowerCarsOntoRails), so their suspensions and contacts keep their static
  // forces. Not at a restart: the checkpoint has the state.
  void preload(double t);
  const TrackStaticState& staticState() const { return static_state_; }
  // Sum of the vertical wheel loads on the rails (N, + down) as last exchanged.
  double railLoadSum() const;
  // The viaduct deck under the track (the girders in the structure), for what stands on it (the
  // catenary's masts); nullptr on an embankment.
  const bridge::DeckMotionSource* deck() const { return structure->hasDeck() ? structure.get() : nullptr; }

 private:
  void lowerCarsOntoRails(double t);
  bool static_preload_ = true;
  TrackStaticState static_state_;
};

}  // namespace hstsim::coupling
