#include "coupling/track/cars_on_rails.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace hstsim::coupling {

CarWheels::CarWheels(std::vector<vehicle::Car*> cars) : cars_(std::move(cars)) {
  if (cars_.empty()) throw std::invalid_argument("CarWheels: no cars");
  for (const vehicle::Car* c : cars_) {
    const vehicle::CarDescription& d = c->model().description();
    std::vector<double> o;
    for (int body : c->model().wheelsets()) o.push_back(d.bodies[static_cast<std::size_t>(body)].x0);
    wheels_ += 2 * o.size();
    offsets_.push_back(std::move(o));
  }
}

double CarWheels::lastWheelset(double t) const {
  double x = std::numeric_limits<double>::infinity();
  for (std::size_t c = 0; c < cars_.size(); ++c)
    for (std::size_t w = 0; w < offsets_[c].size(); ++w) x = std::min(x, wheelsetPosition(c, w, t));
  return x;
}

double CarWheels::firstWheelset(double t) const {
  double x = -std::numeric_limits<double>::infinity();
  for (std::size_t c = 0; c < cars_.size(); ++c)
    for (std::size_t w = 0; w < offsets_[c].size(); ++w) x = std::max(x, wheelsetPosition(c, w, t));
  return x;
}

RailMotionUnderWheels::RailMotionUnderWheels(std::string name, int interval, double macro_step, const CarWheels& wheels,
                                             Component& cars_component, const track::Rail& rails)
    : Coupling(std::move(name), interval),
      wheels_(wheels),
      cars_(cars_component),
      rails_(rails),
      horizon_(interval * macro_step),
      head_(rails.model().config().section.head_height),
      x_(wheels.wheelCount() / 2),
      motion_(wheels.wheelCount()) {}

void RailMotionUnderWheels::exchange(double t) {
  const track::RailModal& model = rails_.model();
  std::size_t j = 0;
  for (std::size_t c = 0; c < wheels_.carCount(); ++c)
    for (std::size_t w = 0; w < wheels_.wheelsetCount(c); ++w) x_[j++] = wheels_.wheelsetPosition(c, w, t);
  // Outside the window the rail motion is zero: the wheels ride on a rigid approach.
  rails_.railMotionAt(x_, motion_);
  j = 0;
  for (std::size_t c = 0; c < wheels_.carCount(); ++c) {
    vehicle::Car& car = wheels_.car(c);
    const double V = car.speedAt(t);
    const vehicle::CarWorkspace& ws = car.workspace();
    auto input = car.railInput();
    for (std::size_t w = 0; w < wheels_.wheelsetCount(c); ++w) {
      const double x = x_[j];
      const track::RailPointMotion* both = &motion_[2 * j++];
      // Absolute rail motion: the rails are relative to the ground under an earthquake (zero
      // without one).
      const ground_motion::GroundState gz = model.groundState(track::RailDirection::kVertical, x, t);
      const ground_motion::GroundState gy = model.groundState(track::RailDirection::kLateral, x, t);
      for (int r = 0; r < 2; ++r) {
        const track::RailPointMotion& m = both[r];
        const double e = ws.contact[w].wheel[static_cast<std::size_t>(r)].rail_contact_lateral;
        const double roll_rate = m.roll_velocity + V * m.roll_slope;
        const double z = m.vertical + m.roll * e + gz.displacement;
        const double dz = m.vertical_velocity + V * m.vertical_slope + roll_rate * e + gz.velocity;
        const double y = m.lateral - m.roll * head_ + gy.displacement;
        const double dy = m.lateral_velocity + V * m.lateral_slope - roll_rate * head_ + gy.velocity;
        // The running surface's material velocity along the line, ∂(u − h·ψ)/∂t at the fixed
        // chainage: the rail's part of the slip velocity (no convective V·∂/∂x, header).
        const double dx = m.headLongitudinalVelocity(head_);
        // At the end of the step, where Zhai's step evaluates the car (see the header).
        input[2 * w + static_cast<std::size_t>(r)] = {y + horizon_ * dy, z + horizon_ * dz, dy, dz, dx};
      }
    }
  }
}

WheelForcesOnRails::WheelForcesOnRails(std::string name, int interval, const CarWheels& wheels, const Component& cars_component,
                                       track::Rail& rails)
    : Coupling(std::move(name), interval), wheels_(wheels), cars_(cars_component), rails_(rails), head_(rails.model().config().section.head_height),
      loads_(wheels.wheelCount()) {
  rails_.reserveLoads(loads_.size());
}

void WheelForcesOnRails::exchange(double t) {
  std::size_t k = 0;
  for (std::size_t c = 0; c < wheels_.carCount(); ++c) {
    const vehicle::Car& car = wheels_.car(c);
    const vehicle::CarWorkspace& ws = car.workspace();
    const double V = car.speedAt(t);
    for (std::size_t w = 0; w < wheels_.wheelsetCount(c); ++w) {
      const double x = wheels_.wheelsetPosition(c, w, t);
      for (int r = 0; r < 2; ++r) {
        const vehicle::WheelForces& f = ws.contact[w].wheel[static_cast<std::size_t>(r)];
        // On the rail: minus the force on the wheel; its moments about the rail axis from the
        // contact point (e across, h up): M_x = e·F_z − h·F_y, and about the lateral axis
        // M_y = h·F_x (the longitudinal creep force at the running surface bends the rail).
        const double Fz = -f.force[2], Fy = -f.force[1], Fx = -f.force[0];
        loads_[k++] = {r, x, t, V, Fz, Fy, f.rail_contact_lateral * Fz - head_ * Fy, Fx, head_ * Fx};
      }
    }
  }
  rails_.setLoads(loads_);
}

}  // namespace hstsim::coupling
