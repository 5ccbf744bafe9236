#pragma once
// The wheels of multibody cars (vehicle::Car, of a Vehicle or a MultibodyTrain) on the flexible
// rails of the track window: the train–track coupling of the train-on-the-flexible-line issue.
//
// Two couplings, both every macro step, so that each side gets the newest values of the other
// (Gauss–Seidel; the cars are added to the scheduler before the rails):
//  RailMotionUnderWheels (before the cars advance) — the rail motion under every wheel to the
//      car's rail input (Car::railInput(), added to the line's irregularity): vertical at the
//      contact point w + φ·e (e its lateral position on the head, from the car's last contact
//      evaluation), lateral at the running surface v − φ·h (h = rail.section.head_height), their
//      total rates ∂/∂t + V ∂/∂x, plus the ground motion under an earthquake (the rails are
//      relative to the ground, the wheels need the absolute rail). Extrapolated to the end of the
//      step with those rates: Zhai's explicit step evaluates the car's accelerations at the new
//      state, t + H, and that is where the input is used. And the running surface's longitudinal
//      velocity u̇ − h·ψ̇ at the fixed chainage, the rail's part of the wheel's longitudinal slip:
//      a creepage is the relative velocity of the two materials in contact, so the rate is the
//      material one; the convective V·∂u_head/∂x (the strain the patch rolls over) cancels
//      against the rolling contact's transport term (coupling/track/README.md derives it). The
//      wheel's longitudinal force and the rail's longitudinal load then exchange the power
//      F_x·(u̇ − h·ψ̇) on both sides.
//  WheelForcesOnRails (after the cars, before the rails advance) — every wheel's contact force of
//      the cars' new state, on the rail: vertical, lateral and longitudinal at the rail axis, the
//      moment about it of both at the contact point (e·F_z − h·F_y) and the longitudinal force's
//      moment about the lateral axis (h·F_x), as loads moving with the wheels.
// Both use the same point (x of the wheelset, e and h) for the kinematics and the loads, so the
// exchanged power is consistent. Why this exchange is stable: coupling/track/README.md.
#include <vector>

#include "hstsim/core/cosim.hpp"
#include "subsystems/track/rail.hpp"
#include "subsystems/vehicle/car.hpp"

namespace hstsim::coupling {

// Where the wheels of a set of cars are: per car, its wheelsets' offsets from the car centre.
class CarWheels {
 public:
  explicit CarWheels(std::vector<vehicle::Car*> cars);
  std::size_t carCount() const { return cars_.size(); }
  vehicle::Car& car(std::size_t c) const { return *cars_[c]; }
  std::size_t wheelsetCount(std::size_t c) const { return offsets_[c].size(); }
  double wheelsetPosition(std::size_t c, std::size_t w, double t) const { return cars_[c]->chainageAt(t) + offsets_[c][w]; }
  std::size_t wheelCount() const { return wheels_; }
  // The rearmost wheelset's chainage at t (the sliding window follows it).
  double lastWheelset(double t) const;
  // The frontmost and rearmost wheelset's chainage at t.
  double firstWheelset(double t) const;

 private:
  std::vector<vehicle::Car*> cars_;
  std::vector<std::vector<double>> offsets_;
  std::size_t wheels_ = 0;
};

class RailMotionUnderWheels final : public Coupling {
 public:
  // cars_component: the Vehicle or MultibodyTrain that owns the cars (its inputs are written).
  RailMotionUnderWheels(std::string name, int interval, double macro_step, const CarWheels& wheels, Component& cars_component,
                        const track::Rail& rails);
  void exchange(double t) override;
  std::vector<const Component*> targets() const override { return {&cars_}; }
  std::vector<const Component*> sources() const override { return {&cars_, &rails_}; }

 private:
  const CarWheels& wheels_;
  Component& cars_;
  const track::Rail& rails_;
  double horizon_, head_;
  std::vector<double> x_;                     // wheelset chainages of the exchange, car by car
  std::vector<track::RailPointMotion> motion_;  // rail motion under them, 2 per wheelset
};

class WheelForcesOnRails final : public Coupling {
 public:
  // cars_component: the Vehicle or MultibodyTrain that owns the cars (their contact forces are read).
  WheelForcesOnRails(std::string name, int interval, const CarWheels& wheels, const Component& cars_component, track::Rail& rails);
  void exchange(double t) override;
  std::vector<const Component*> targets() const override { return {&rails_}; }
  std::vector<const Component*> sources() const override { return {&cars_}; }
  const std::vector<track::RailLoad>& loads() const { return loads_; }

 private:
  const CarWheels& wheels_;
  const Component& cars_;
  track::Rail& rails_;
  double head_;
  std::vector<track::RailLoad> loads_;
};

}  // namespace hstsim::coupling
