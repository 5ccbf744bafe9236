#include "coupling/track/track_assembly.hpp"

#include <functional>
#include <stdexcept>

namespace hstsim::coupling {

namespace {
// The rigid-body displacement that puts a car's bodies onto rails deflected by dz (vertical) and
// dy (lateral) under each wheel (2 per wheelset: left, right): each wheelset follows the mean of
// its two rails (and rolls with their difference over the contact half-span b0); every other
// body, in the order the suspension stacks them, takes the straight line through the bodies it
// rests on (the lower ends of its elements) — its heave and pitch from their heave at their x0,
// its lateral and roll their mean. On a bogie with two wheelsets that is the rigid motion that
// leaves the primary springs' deflections unchanged, on the carbody likewise over its bogies.
Vector rigidLowering(const vehicle::CarModel& model, const std::vector<double>& dz, const std::vector<double>& dy) {
  const vehicle::CarDescription& d = model.description();
  const std::size_t n = d.bodies.size();
  Vector q = Vector::Zero(model.dofCount());
  std::vector<bool> placed(n, false);
  const double b0 = model.contact().halfSpan();
  const std::vector<int>& ws = model.wheelsets();
  for (std::size_t w = 0; w < ws.size(); ++w) {
    const auto i = static_cast<Index>(ws[w]);
    q(6 * i + 1) = 0.5 * (dy[2 * w] + dy[2 * w + 1]);
    q(6 * i + 2) = 0.5 * (dz[2 * w] + dz[2 * w + 1]);
    q(6 * i + 3) = (dz[2 * w] - dz[2 * w + 1]) / (2.0 * b0);  // + lifts the left wheel
    placed[static_cast<std::size_t>(ws[w])] = true;
  }
  for (std::size_t pass = 0; pass < n; ++pass) {
    bool progress = false;
    for (std::size_t b = 0; b < n; ++b) {
      if (placed[b]) continue;
      std::vector<int> below;
      bool ready = true;
      for (const vehicle::PlacedElement& e : d.elements)
        if (e.upper == static_cast<int>(b) && e.lower >= 0) {
          if (!placed[static_cast<std::size_t>(e.lower)]) ready = false;
          if (std::find(below.begin(), below.end(), e.lower) == below.end()) below.push_back(e.lower);
        }
      if (!ready || below.empty()) continue;
      // Least-squares line z(x) = z0 + s (x − x_b) through the bodies below.
      double sx = 0, sz = 0, sxx = 0, sxz = 0, sy = 0, sr = 0;
      const double xb = d.bodies[b].x0;
      for (int l : below) {
        const double x = d.bodies[static_cast<std::size_t>(l)].x0 - xb, z = q(6 * l + 2);
        sx += x, sz += z, sxx += x * x, sxz += x * z, sy += q(6 * l + 1), sr += q(6 * l + 3);
      }
      const double m = static_cast<double>(below.size());
      const double det = m * sxx - sx * sx;
      const double slope = det > 1e-12 ? (m * sxz - sx * sz) / det : 0.0;
      const double z0 = (sz - slope * sx) / m;
      const auto i = static_cast<Index>(b);
      q(6 * i + 1) = sy / m;
      q(6 * i + 2) = z0;
      q(6 * i + 3) = sr / m;
      q(6 * i + 4) = -slope;  // pitch about +y: a point ahead (x > 0) goes down by pitch·x
      placed[b] = progress = true;
    }
    if (!progress) break;
  }
  return q;
}
}  // namespace

TrackAssembly::TrackAssembly(const track::TrackConfig& c, const TrackAssemblyInputs& in) : static_preload_(c.static_preload) {
  if ((in.train != nullptr) + (in.sprung_masses != nullptr) + (in.cars_component != nullptr) != 1)
    throw std::invalid_argument("TrackAssembly: give exactly one of train, sprung_masses or cars");
  rails = std::make_unique<track::Rail>("rail", c.railConfig());
  structure = std::make_unique<track::TrackStructure>("track_structure", c, in.viaduct);
  if (in.earthquake) {
    const bridge::GroundExcitation& g = *in.earthquake;
    structure->setGroundMotion(g);
    rails->model().setGroundMotion(g.lateral ? &*g.lateral : nullptr, g.vertical ? &*g.vertical : nullptr);
  }
  rail_seats = std::make_unique<RailsOnTrackStructure>("rail_seats", c.substructure_interval, *rails, *structure, c.rail_seat_exchange,
                                                       c.substructure_interval * in.macro_step);
  std::function<double(double)> last_axle;
  if (in.train) {
    train = std::make_unique<moving_loads::MovingLoadTrain>("train", *in.train);
    axle_loads = std::make_unique<AxleLoadsOnRails>("axle_loads", in.axle_load_interval, *train, *rails);
    const moving_loads::MovingLoadTrain* t = train.get();
    last_axle = [t](double) { return t->axlePosition(t->axleCount() - 1); };
  } else if (in.cars_component) {
    if (!(in.macro_step > 0)) throw std::invalid_argument("TrackAssembly: the cars need the macro step");
    cars_component = in.cars_component;
    car_wheels = std::make_unique<CarWheels>(in.cars);
    rail_motion = std::make_unique<RailMotionUnderWheels>("rail_motion", 1, in.macro_step, *car_wheels, *cars_component, *rails);
    wheel_forces = std::make_unique<WheelForcesOnRails>("wheel_forces", 1, *car_wheels, *cars_component, *rails);
    const CarWheels* w = car_wheels.get();
    last_axle = [w](double t) { return w->lastWheelset(t); };
  } else {
    sprung_masses = std::make_unique<moving_loads::MovingSprungMasses>("sprung_masses", *in.sprung_masses);
    if (in.earthquake && in.earthquake->vertical) sprung_masses->setGroundMotion(&*in.earthquake->vertical);
    wheel_rail = std::make_unique<SprungMassesOnRails>("wheel_rail", 1, *sprung_masses, *rails);
    const moving_loads::MovingSprungMasses* m = sprung_masses.get();
    last_axle = [m](double t) { return m->axlePosition(m->axleCount() - 1, t); };
  }
  if (c.window.sliding) {
    if (in.segment_steps <= 0) throw std::invalid_argument("TrackAssembly: the sliding window needs the segment length");
    window = std::make_unique<TrackWindow>("track_window", static_cast<int>(in.segment_steps), *rails, *structure, last_axle,
                                           c.window.boundary, c.window.slabs_per_shift, in.limit_end);
  }
}

void TrackAssembly::addTo(Scheduler& s) {
  // Gauss–Seidel order: the loads first, then the rails with the newest wheel forces, then the
  // slabs + foundation with the newest fastener forces; the window shifts before the rail–seat
  // exchange of the same boundary.
  if (train) s.add(*train);
  if (sprung_masses) s.add(*sprung_masses);
  if (cars_component) s.add(*cars_component);
  s.add(*rails);
  s.add(*structure);
  if (window) s.add(*window);
  s.add(*rail_seats);
  if (axle_loads) s.add(*axle_loads);
  if (wheel_rail) s.add(*wheel_rail);
  // Rail motion before the cars advance, their new wheel forces before the rails do.
  if (rail_motion) s.add(*rail_motion);
  if (wheel_forces) s.add(*wheel_forces);
}

double TrackAssembly::railLoadSum() const {
  double sum = 0;
  if (wheel_forces)
    for (const track::RailLoad& l : wheel_forces->loads()) sum -= l.vertical;
  return sum;
}

void TrackAssembly::preload(double t) {
  if (!static_preload_) return;
  // The wheels' static loads are on the rails since the first exchange at t: the axle loads'
  // constant forces, or the masses' contact forces in their equilibrium on the rigid rail
  // (exactly P0/2 per wheel).
  static_state_ = solveTrackStatics(*rails, *structure, *rail_seats, t);
  const Vector zero = Vector::Zero(rails->model().dofCount());
  rails->resetState(t, static_state_.rail_q, zero);
  structure->resetState(t, static_state_.structure_q, static_state_.structure_v);
  rail_seats->resetHistory();  // the secant exchange's previous states were the undeflected track's
  if (cars_component) {
    lowerCarsOntoRails(t);
    return;
  }
  if (!sprung_masses) return;
  // Lower each axle by the static rail deflection under its wheels (relative to the ground:
  // the ground's part is in the masses' state already); the mean of the two rails, which
  // carry the same load.
  Vector q = sprung_masses->displacement(), v = sprung_masses->velocity();
  const moving_loads::SprungMassModel& m = sprung_masses->model();
  for (std::size_t i = 0; i < sprung_masses->axleCount(); ++i) {
    const double x = sprung_masses->axlePosition(i, t);
    const double w = 0.5 * (rails->railMotion(0, x).vertical + rails->railMotion(1, x).vertical);
    q(m.wheelDof(i)) += w;
    q(m.sprungDof(i)) += w;
  }
  sprung_masses->resetState(t, q, v);
  // The deflected rail under the wheels to the masses, their contact forces (P0/2) to the
  // rails; then both restart with the accelerations of those inputs.
  wheel_rail->exchange(t);
  sprung_masses->resetState(t, q, v);
  rails->resetState(t, static_state_.rail_q, zero);
}

void TrackAssembly::lowerCarsOntoRails(double t) {
  // The rails' deflection bowl travels with the train (all cars run at one speed): started with
  // the rates of that translation, the wheels meet a rail whose total rate under them is zero,
  // as in the steady moving-load state, instead of the rate V·∂w/∂x of a bowl standing still
  // (measured on the two-car test case: the start's difference from a run-in reference 4.10 →
  // 3.94 kN; the rest is the static-vs-moving state of the whole track, tests/train_track).
  const Vector rail_v = rails->model().convectedRate(static_state_.rail_q, car_wheels->car(0).speedAt(t));
  rails->resetState(t, static_state_.rail_q, rail_v);
  // The rails' static deflection under every wheel (at the contact point, the ground's part
  // included), as the cars will see it: the rail-motion exchange with the static state.
  rail_motion->exchange(t);
  for (std::size_t c = 0; c < car_wheels->carCount(); ++c) {
    vehicle::Car& car = car_wheels->car(c);
    const auto input = car.railInput();
    std::vector<double> dz(input.size()), dy(input.size());
    for (std::size_t k = 0; k < input.size(); ++k) dz[k] = input[k].vertical, dy[k] = input[k].lateral;
    car.setInitialState(rigidLowering(car.model(), dz, dy), Vector::Zero(car.model().dofCount()));
  }
  // The cars restart there with those inputs (their accelerations, car ends and contact forces
  // of the lowered state), then the rails with the wheel forces of that state.
  cars_component->initialize(t);
  wheel_forces->exchange(t);
  rails->resetState(t, static_state_.rail_q, rail_v);
}

}  // namespace hstsim::coupling
