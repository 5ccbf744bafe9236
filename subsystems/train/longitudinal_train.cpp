#include "subsystems/train/longitudinal_train.hpp"

#include <algorithm>
#include <cmath>

#include "hstsim/core/error.hpp"
#include "subsystems/train/cyclic_sweep.hpp"

namespace hstsim::train {

namespace {
constexpr double kGravity = 9.81;  // m/s², as the rest of the project
constexpr double kPsi = 0.5, kPhi = 0.5;  // Zhai's parameters
}  // namespace

double ForceProgramme::at(double t) const {
  if (time.empty() || t < time.front()) return 0.0;
  if (t >= time.back()) return force.back();
  const auto it = std::upper_bound(time.begin(), time.end(), t);
  const std::size_t i = static_cast<std::size_t>(it - time.begin());
  return force[i - 1] + (force[i] - force[i - 1]) * (t - time[i - 1]) / (time[i] - time[i - 1]);
}

LongitudinalTrainModel::LongitudinalTrainModel(const LongitudinalTrainConfig& config)
    : config_(config), types_(config.car_types), damper_(config.connection.damper.asMaxwell()), alignment_(config.line) {
  for (std::size_t i = 0; i < config.formation.size(); ++i) {
    const auto it = std::find_if(types_.begin(), types_.end(), [&](const LongitudinalCarType& t) { return t.name == config.formation[i]; });
    if (it == types_.end()) {
      std::string known;
      for (const LongitudinalCarType& t : types_) known += (known.empty() ? "" : ", ") + t.name;
      throw InputError("longitudinal_train.formation[" + std::to_string(i) + "]: car type '" + config.formation[i] +
                       "' is not in train.car_types (" + known + ")");
    }
    type_of_.push_back(static_cast<std::size_t>(it - types_.begin()));
  }
  if (type_of_.empty()) throw InputError("longitudinal_train.formation: needs at least one car");
  for (std::size_t e = 0; e + 1 < type_of_.size(); ++e) spacing_.push_back(0.5 * (carType(e).length + carType(e + 1).length));
  programmes_.resize(type_of_.size());
  for (std::size_t k = 0; k < config_.forces.size(); ++k) {
    const ForceProgramme& f = config_.forces[k];
    if (f.car < 0 || static_cast<std::size_t>(f.car) >= type_of_.size())
      throw InputError("longitudinal_train.forces[" + std::to_string(k) + "].car: car " + std::to_string(f.car) + " does not exist (the train has " +
                       std::to_string(type_of_.size()) + " cars, 0 = lead)");
    programmes_[static_cast<std::size_t>(f.car)].push_back(k);
  }
  for (std::size_t i = 0; i < type_of_.size(); ++i) {
    total_mass_ += carType(i).mass;
    if (config_.traction)
      for (int a = 0; a < carType(i).motored_axles; ++a) axle_car_.push_back(i);
  }
  if (config_.traction) {
    const traction::TractionConfig& tr = *config_.traction;
    if (config_.integrator != CarIntegrator::kRk4) throw InputError("longitudinal_train.integrator: traction needs integrator: rk4");
    if (axle_car_.empty()) throw InputError("longitudinal_train.traction: no car of the formation has motored axles");
    for (const traction::PantographPlace& p : tr.electrical.pantographs)
      if (p.car < 0 || static_cast<std::size_t>(p.car) >= type_of_.size())
        throw InputError("longitudinal_train.traction.electrical.pantographs: car " + std::to_string(p.car) + " does not exist");
    // Jerk limit as a rate of the notch: one notch is F_max(0)/M of acceleration (traction) or
    // the service deceleration (braking); the larger gives the slower rate.
    const double per_notch = std::max(tr.tractive_effort.at(0.0) / total_mass_, tr.brake.service_deceleration);
    notch_rate_ = tr.driver.jerk_limit / per_notch;
  }
  if (config.partitions < 1 || static_cast<std::size_t>(config.partitions) > type_of_.size())
    throw InputError("longitudinal_train.partitions: must be between 1 and the number of cars (" + std::to_string(type_of_.size()) + ")");
}

LongitudinalTrainState LongitudinalTrainModel::initialState() const {
  const std::size_t n = carCount(), m = endCount();
  LongitudinalTrainState s;
  s.x.resize(n);
  s.v.assign(n, config_.initial_speed);
  s.a.assign(n, 0.0);
  s.a_prev.assign(n, 0.0);
  s.stroke.assign(m, 0.0);
  s.stroke_rate.assign(m, 0.0);
  s.stroke_rate_prev.assign(m, 0.0);
  s.snap_x.resize(n);
  s.snap_v.resize(n);
  s.snap_stroke.resize(m);
  s.start_x.resize(n);
  s.start_v.resize(n);
  s.start_a.resize(n);
  s.start_stroke.resize(m);
  s.start_stroke_rate.resize(m);
  s.x[0] = config_.lead_chainage;
  for (std::size_t i = 1; i < n; ++i) s.x[i] = s.x[i - 1] - spacing_[i - 1];
  if (config_.integrator == CarIntegrator::kRk4) s.a.assign(n, 0.0);
  // Consistent start: accelerations and stroke rates of the initial state.
  for (std::size_t i = 0; i < n; ++i) {
    const double front = i > 0 ? -pairForce(i - 1, s.x[i - 1], s.v[i - 1], s.x[i], s.v[i], s.stroke[i - 1]) : 0.0;
    const double rear = i + 1 < n ? pairForce(i, s.x[i], s.v[i], s.x[i + 1], s.v[i + 1], s.stroke[i]) : 0.0;
    s.a[i] = acceleration(i, 0.0, s.x[i], s.v[i], front, rear);
  }
  for (std::size_t e = 0; e < m; ++e) s.stroke_rate[e] = strokeRate(e, s.x[e], s.x[e + 1], s.stroke[e]);
  if (config_.integrator == CarIntegrator::kRk4) {
    const std::size_t size = driveOffset(axleCount());
    s.y.assign(size, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      s.y[i] = s.x[i];
      s.y[n + i] = s.v[i];
    }
    s.k1.assign(size, 0.0);
    s.k2.assign(size, 0.0);
    s.k3.assign(size, 0.0);
    s.k4.assign(size, 0.0);
    s.ytmp.assign(size, 0.0);
    if (config_.traction) {
      const traction::ElectricalConfig& e = config_.traction->electrical;
      s.y[globalOffset() + kDcEnergy] = 0.5 * e.dc_capacitance * e.dc_voltage * e.dc_voltage;
      for (std::size_t a = 0; a < axleCount(); ++a)
        traction::driveInitialState(config_.traction->drive, config_.initial_speed, &s.y[driveOffset(a)]);
      const std::size_t k = e.pantographs.size();
      s.supply_voltage.assign(k, e.nominal_voltage);
      s.supply_memory.assign(k, e.nominal_voltage);
      s.collecting.assign(k, 1.0);
    }
    derivative(s, 0.0, s.y.data(), s.k1.data(), nullptr);
    for (std::size_t i = 0; i < n; ++i) s.a[i] = s.k1[n + i];
  }
  return s;
}

double LongitudinalTrainModel::resistance(std::size_t car, double v) const {
  const LongitudinalCarType& c = carType(car);
  const double speed = std::abs(v);
  if (speed == 0.0) return 0.0;
  return std::copysign(c.resistance_a + c.resistance_b * speed + c.resistance_c * speed * speed, v);
}

double LongitudinalTrainModel::externalForce(std::size_t car, double t, double x, double v) const {
  const LongitudinalCarType& c = carType(car);
  double f = 0.0;
  for (std::size_t k : programmes_[car]) f += config_.forces[k].at(t);
  const double speed = std::abs(v);
  if (speed > 0.0) f -= std::copysign(c.resistance_a + c.resistance_b * speed + c.resistance_c * speed * speed, v);
  const double grade = alignment_.vertical(x).grade;
  f -= c.mass * kGravity * grade / std::sqrt(1.0 + grade * grade);
  return f;
}

double LongitudinalTrainModel::pairForce(std::size_t end, double x_front, double v_front, double x_rear, double v_rear,
                                         double stroke) const {
  const double delta = x_front - x_rear - spacing_[end];
  const CarEndConnection& c = config_.connection;
  double f = c.coupler.at(delta, v_front - v_rear);
  if (c.damper_count > 0) f += c.damper_count * damper_.force(delta, stroke);
  return f;
}

double LongitudinalTrainModel::strokeRate(std::size_t end, double x_front, double x_rear, double stroke) const {
  if (config_.connection.damper_count == 0) return 0.0;
  return damper_.strokeRate(x_front - x_rear - spacing_[end], stroke);
}

double LongitudinalTrainModel::acceleration(std::size_t car, double t, double x, double v, double front_force,
                                            double rear_force) const {
  const LongitudinalCarType& c = carType(car);
  return (externalForce(car, t, x, v) + front_force + rear_force) / (c.mass * (1.0 + c.rotating_mass_factor));
}

double LongitudinalTrainModel::endDeflection(const LongitudinalTrainState& s, std::size_t end) const {
  return s.x[end] - s.x[end + 1] - spacing_[end];
}

double LongitudinalTrainModel::endForce(const LongitudinalTrainState& s, std::size_t end) const {
  return pairForce(end, s.x[end], s.v[end], s.x[end + 1], s.v[end + 1], s.stroke[end]);
}

void LongitudinalTrainModel::step(LongitudinalTrainState& s, double h) const {
  if (config_.integrator == CarIntegrator::kRk4)
    stepRk4(s, h);
  else if (config_.integrator == CarIntegrator::kExplicit)
    stepExplicit(s, h);
  else
    stepImplicit(s, h);
  s.time += h;
  ++s.steps;
}

void LongitudinalTrainModel::stepExplicit(LongitudinalTrainState& s, double h) const {
  const std::size_t n = carCount();
  const bool first = s.steps == 0;
  const double psi = first ? 0.0 : kPsi, phi = first ? 0.0 : kPhi;
  const double t1 = s.time + h;
  // Zhai's new positions, velocities and strokes depend on each car's own state only: they
  // are computed for all cars first and are what every neighbour reads.
  for (std::size_t i = 0; i < n; ++i) {
    s.snap_x[i] = s.x[i] + s.v[i] * h + (0.5 + psi) * s.a[i] * h * h - psi * s.a_prev[i] * h * h;
    s.snap_v[i] = s.v[i] + (1.0 + phi) * s.a[i] * h - phi * s.a_prev[i] * h;
  }
  for (std::size_t e = 0; e + 1 < n; ++e)
    s.snap_stroke[e] = s.stroke[e] + h * ((1.0 + phi) * s.stroke_rate[e] - phi * s.stroke_rate_prev[e]);

  auto advance = [&](std::size_t i) {
    s.x[i] = s.snap_x[i];
    s.v[i] = s.snap_v[i];
    s.a_prev[i] = s.a[i];
    if (i > 0) {
      s.stroke[i - 1] = s.snap_stroke[i - 1];
      s.stroke_rate_prev[i - 1] = s.stroke_rate[i - 1];
    }
  };
  // The new acceleration of car i and the new stroke rate of its front car end.
  auto evaluate = [&](std::size_t i, double xf, double vf, double xr, double vr, double rear_stroke) {
    double front = 0.0, rear = 0.0;
    if (i > 0) {
      front = -pairForce(i - 1, xf, vf, s.x[i], s.v[i], s.stroke[i - 1]);
      s.stroke_rate[i - 1] = strokeRate(i - 1, xf, s.x[i], s.stroke[i - 1]);
    }
    if (i + 1 < n) rear = pairForce(i, s.x[i], s.v[i], xr, vr, rear_stroke);
    s.a[i] = acceleration(i, t1, s.x[i], s.v[i], front, rear);
  };

  if (config_.scheme == TrainScheme::kMonolithic) {
    for (std::size_t i = 0; i < n; ++i) advance(i);
    for (std::size_t i = 0; i < n; ++i) {
      const double xf = i > 0 ? s.x[i - 1] : 0.0, vf = i > 0 ? s.v[i - 1] : 0.0;
      const double xr = i + 1 < n ? s.x[i + 1] : 0.0, vr = i + 1 < n ? s.v[i + 1] : 0.0;
      evaluate(i, xf, vf, xr, vr, i + 1 < n ? s.stroke[i] : 0.0);
    }
    return;
  }
  cyclicSweep(n, config_.partitions, [&](std::size_t i, bool front_is_new) {
    advance(i);
    const double xf = i == 0 ? 0.0 : (front_is_new ? s.x[i - 1] : s.snap_x[i - 1]);
    const double vf = i == 0 ? 0.0 : (front_is_new ? s.v[i - 1] : s.snap_v[i - 1]);
    const double xr = i + 1 < n ? s.snap_x[i + 1] : 0.0, vr = i + 1 < n ? s.snap_v[i + 1] : 0.0;
    evaluate(i, xf, vf, xr, vr, i + 1 < n ? s.snap_stroke[i] : 0.0);
  });
}

double LongitudinalTrainModel::solveCar(LongitudinalTrainState& s, std::size_t i, double t1, double h, const CarStart& c,
                                        double xf, double vf, double xr, double vr, double rear_stroke) const {
  const std::size_t n = carCount();
  const LongitudinalCarType& type = carType(i);
  const double mass = type.mass * (1.0 + type.rotating_mass_factor);
  double stroke = c.stroke;
  // Residual of the car's equation at a trial acceleration; also settles the front end's
  // stroke by the trapezoidal rule (fixed point: contracts while h/2·k/c < 1, i.e. for any
  // practical step).
  auto residual = [&](double a) {
    const double x = c.x + h * c.v + h * h * (0.25 * c.a + 0.25 * a);
    const double v = c.v + h * (0.5 * c.a + 0.5 * a);
    double front = 0.0, rear = 0.0;
    if (i > 0) {
      for (int it = 0; it < 50; ++it) {
        const double next = c.stroke + 0.5 * h * (c.stroke_rate + strokeRate(i - 1, xf, x, stroke));
        const bool done = std::abs(next - stroke) <= 1e-15 + 1e-13 * std::abs(next);
        stroke = next;
        if (done) break;
      }
      front = -pairForce(i - 1, xf, vf, x, v, stroke);
    }
    if (i + 1 < n) rear = pairForce(i, x, v, xr, vr, rear_stroke);
    return mass * a - (externalForce(i, t1, x, v) + front + rear);
  };
  const double previous = s.a[i];
  double a = previous;
  for (int it = 0; it < 30; ++it) {
    const double r = residual(a);
    const double eps = 1e-7 * (1.0 + std::abs(a));
    const double slope = (residual(a + eps) - r) / eps;
    const double da = -r / slope;
    a += da;
    if (std::abs(da) <= 1e-13 * (1.0 + std::abs(a))) break;
  }
  residual(a);  // the stroke at the converged acceleration
  s.a[i] = a;
  s.x[i] = c.x + h * c.v + h * h * (0.25 * c.a + 0.25 * a);
  s.v[i] = c.v + h * (0.5 * c.a + 0.5 * a);
  if (i > 0) {
    s.stroke[i - 1] = stroke;
    s.stroke_rate[i - 1] = strokeRate(i - 1, xf, s.x[i], stroke);
  }
  return std::abs(a - previous);
}

void LongitudinalTrainModel::stepImplicit(LongitudinalTrainState& s, double h) const {
  const std::size_t n = carCount();
  const double t1 = s.time + h;
  s.start_x = s.x;  // sized once: assignment of equal sizes does not allocate
  s.start_v = s.v;
  s.start_a = s.a;
  s.start_stroke = s.stroke;
  s.start_stroke_rate = s.stroke_rate;
  // Predictions at the step end (constant acceleration) for neighbours not yet advanced.
  for (std::size_t i = 0; i < n; ++i) {
    s.snap_x[i] = s.x[i] + h * s.v[i] + 0.5 * h * h * s.a[i];
    s.snap_v[i] = s.v[i] + h * s.a[i];
  }
  for (std::size_t e = 0; e + 1 < n; ++e) s.snap_stroke[e] = s.stroke[e] + h * s.stroke_rate[e];
  auto start = [&](std::size_t i) {
    return CarStart{s.start_x[i], s.start_v[i], s.start_a[i], i > 0 ? s.start_stroke[i - 1] : 0.0,
                    i > 0 ? s.start_stroke_rate[i - 1] : 0.0};
  };

  if (config_.scheme == TrainScheme::kCyclic) {
    cyclicSweep(n, config_.partitions, [&](std::size_t i, bool front_is_new) {
      const double xf = i == 0 ? 0.0 : (front_is_new ? s.x[i - 1] : s.snap_x[i - 1]);
      const double vf = i == 0 ? 0.0 : (front_is_new ? s.v[i - 1] : s.snap_v[i - 1]);
      const double xr = i + 1 < n ? s.snap_x[i + 1] : 0.0, vr = i + 1 < n ? s.snap_v[i + 1] : 0.0;
      solveCar(s, i, t1, h, start(i), xf, vf, xr, vr, i + 1 < n ? s.snap_stroke[i] : 0.0);
    });
    return;
  }
  // Monolithic: sweeps from the predictions until no car's acceleration moves by more than
  // 1e-10 m/s² (the coupled implicit solution; typically 3–6 sweeps at h = 1e-3 s).
  std::copy(s.snap_x.begin(), s.snap_x.end(), s.x.begin());
  std::copy(s.snap_v.begin(), s.snap_v.end(), s.v.begin());
  std::copy(s.snap_stroke.begin(), s.snap_stroke.end(), s.stroke.begin());
  for (int sweep = 0;; ++sweep) {
    if (sweep == 200) throw SolverError("train", t1, -1, "the monolithic implicit step did not converge in 200 sweeps");
    double change = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double xf = i > 0 ? s.x[i - 1] : 0.0, vf = i > 0 ? s.v[i - 1] : 0.0;
      const double xr = i + 1 < n ? s.x[i + 1] : 0.0, vr = i + 1 < n ? s.v[i + 1] : 0.0;
      change = std::max(change, solveCar(s, i, t1, h, start(i), xf, vf, xr, vr, i + 1 < n ? s.stroke[i] : 0.0));
    }
    ++s.sweeps;
    if (change <= 1e-10) break;
  }
}

}  // namespace hstsim::train

namespace hstsim::train {

// ---------------------------------------------------------------------------------------------
// integrator rk4: the whole train, its car ends and (with traction) its drives as one ODE.

void LongitudinalTrainModel::derivative(const LongitudinalTrainState& s, double t, const double* y, double* dy,
                                        TractionSnapshot* snap) const {
  const std::size_t n = carCount(), m = endCount(), g = globalOffset();
  const double* x = y;
  const double* v = y + n;
  const double* stroke = y + 2 * n;
  std::fill(dy, dy + driveOffset(axleCount()), 0.0);
  double* acc = dy + n;  // forces first, divided by the masses at the end
  for (std::size_t i = 0; i < n; ++i) {
    dy[i] = v[i];
    const LongitudinalCarType& c = carType(i);
    double f = 0.0;
    for (std::size_t k : programmes_[i]) f += config_.forces[k].at(t);
    const double r = resistance(i, v[i]);
    const double grade = alignment_.vertical(x[i]).grade;
    const double fg = c.mass * kGravity * grade / std::sqrt(1.0 + grade * grade);
    acc[i] = f - r - fg;
    dy[g + kWorkResistance] += r * v[i];
    dy[g + kWorkGrade] += fg * v[i];
  }
  for (std::size_t e = 0; e < m; ++e) {
    const double f = pairForce(e, x[e], v[e], x[e + 1], v[e + 1], stroke[e]);
    acc[e] += f;
    acc[e + 1] -= f;
    dy[2 * n + e] = strokeRate(e, x[e], x[e + 1], stroke[e]);
    dy[g + kWorkEnds] -= f * (v[e] - v[e + 1]);
  }
  if (config_.traction) {
    const traction::TractionConfig& tr = *config_.traction;
    const traction::ElectricalConfig& el = tr.electrical;
    const traction::DriveConfig& dc = tr.drive;
    // Driver.
    const bool emergency = t >= tr.driver.emergency_time;
    double target = 0.0;
    switch (tr.driver.mode) {
      case traction::DriverMode::kNotchTime: target = tr.driver.programme(t); break;
      case traction::DriverMode::kNotchChainage: target = tr.driver.programme(x[0]); break;
      case traction::DriverMode::kTargetSpeed:
        target = std::clamp(tr.driver.speed_gain * (tr.driver.programme(t) - v[0]), -1.0, 1.0);
        break;
    }
    const double notch = y[g + kNotch];
    dy[g + kNotch] = std::clamp((target - notch) / 0.1, -notch_rate_, notch_rate_);
    // Supply: the lowest (traction) / highest (regeneration) remembered voltage of the
    // collecting pantographs; without collection the DC link carries traction until it is
    // drawn down to its minimum voltage, and nothing can be regenerated.
    bool any = false;
    double u_low = 0.0, u_high = 0.0;
    for (std::size_t k = 0; k < s.collecting.size(); ++k) {
      if (s.collecting[k] == 0.0) continue;
      u_low = any ? std::min(u_low, s.supply_memory[k]) : s.supply_memory[k];
      u_high = any ? std::max(u_high, s.supply_memory[k]) : s.supply_memory[k];
      any = true;
    }
    const double e_min = 0.5 * el.dc_capacitance * el.dc_min_voltage * el.dc_min_voltage;
    const bool dc_on = any || y[g + kDcEnergy] > e_min;
    const double f_trac = any ? el.traction_limit.at(u_low) : (dc_on ? 1.0 : 0.0);
    const double f_regen = any ? el.regeneration_limit.at(u_high) : 0.0;
    const double speed = std::abs(v[0]);
    const double axles = static_cast<double>(axleCount());
    double torque = 0.0, e_cmd = 0.0, demand = 0.0;
    if (emergency) {
      demand = tr.brake.emergency_deceleration * total_mass_;
    } else if (notch >= 0.0) {
      const double f = notch * tr.tractive_effort.at(speed) * f_trac;
      torque = f / axles * dc.wheel_radius / (dc.gear_ratio * dc.gear_efficiency);
    } else {
      const double b = -notch * tr.brake.service_deceleration * total_mass_;
      const double fade = std::clamp((speed - tr.brake.electric_fade_end) / (tr.brake.electric_fade_start - tr.brake.electric_fade_end), 0.0, 1.0);
      e_cmd = std::min(b, tr.electric_brake.at(speed) * fade * f_regen);
      demand = b - e_cmd;
      torque = -e_cmd / axles * dc.wheel_radius * dc.gear_efficiency / dc.gear_ratio;
    }
    const double pn = y[g + kPneumatic];
    dy[g + kPneumatic] = (demand - pn) / tr.brake.pneumatic_time_constant;
    // Pneumatic brake shares by mass; on a car with drives the discs act on its motored axles'
    // wheels (their spin is a state), on the other axles and on trailers on the car.
    for (std::size_t i = 0; i < n; ++i) {
      const LongitudinalCarType& c = carType(i);
      const double share = pn * c.mass / total_mass_;
      const double on_car = share * (1.0 - static_cast<double>(c.motored_axles) / c.axles);
      const double f = -on_car * std::clamp(v[i] / tr.brake.stop_speed, -1.0, 1.0);
      acc[i] += f;
      dy[g + kWorkPneumatic] -= f * v[i];
    }
    // Drives.
    double wheel_power = 0.0, effort = 0.0, airgap_power = 0.0;
    for (std::size_t a = 0; a < axleCount(); ++a) {
      const std::size_t i = axle_car_[a];
      const LongitudinalCarType& c = carType(i);
      traction::DriveInputs in;
      in.speed = v[i];
      in.normal_load = c.mass * kGravity / (2.0 * c.axles);
      in.mu_max = tr.adhesion.scaleAt(x[i]) * traction::curtiusKniffler(v[i]);
      in.torque_command = torque;
      in.brake_force = pn * c.mass / total_mass_ / c.axles;
      in.brake_speed = tr.brake.stop_speed;
      in.torque_ripple = traction::torqueRipple(tr.torque_ripple, t, y[driveOffset(a) + traction::kStatorAngle]);
      traction::DriveOutputs o;
      traction::driveDerivative(dc, tr.adhesion, y + driveOffset(a), in, dy + driveOffset(a), o);
      acc[i] += o.force;
      effort += o.force;
      wheel_power += o.force * v[i];
      dy[g + kWorkAirgap] += o.airgap_power;
      dy[g + kWorkElectric] += o.electrical_power;
      dy[g + kLossGear] += o.gear_loss;
      dy[g + kLossCoupling] += o.coupling_loss;
      dy[g + kLossAxle] += o.axle_loss;
      dy[g + kLossSlip] += o.slip_loss;
      dy[g + kWorkPneumatic] += o.brake_power;
      airgap_power += o.airgap_power;
      if (snap) {
        snap->axles[a] = o;
        snap->torque_command[a] = torque;
      }
    }
    dy[g + kWorkWheel] = wheel_power;
    // The supply sees the motors: P_panto = P/η + P_aux motoring, P·η + P_aux regenerating, with
    // P the motors' shaft power referred to the wheel (air-gap power × η_gear, the §10
    // P_wheel in steady running) — not the creep forces, which also carry the pneumatic brake
    // and the rotating masses' inertia.
    const double p_drive = airgap_power * dc.gear_efficiency;
    const double p_panto = dc_on ? (p_drive >= 0.0 ? p_drive / el.efficiency : p_drive * el.efficiency) + el.auxiliary_power : 0.0;
    if (any) {
      dy[g + kEnergyPantograph] = p_panto;
    } else if (y[g + kDcEnergy] > e_min) {
      dy[g + kDcEnergy] = -std::max(p_panto, 0.0);  // the DC link feeds the inverters and the auxiliaries
    }
    if (snap) {
      snap->tractive_effort = effort;
      snap->wheel_power = wheel_power;
      snap->pantograph_power = any ? p_panto : 0.0;
      snap->pneumatic_force = -pn;  // commanded total (discs on wheels and on cars)
      snap->electric_command = e_cmd;
      snap->notch = notch;
      snap->traction_factor = f_trac;
      snap->regeneration_factor = f_regen;
      snap->dc_link_on = dc_on;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const LongitudinalCarType& c = carType(i);
    acc[i] /= c.mass * (1.0 + c.rotating_mass_factor);
  }
}

void LongitudinalTrainModel::stepRk4(LongitudinalTrainState& s, double h) const {
  const std::size_t size = s.y.size();
  const double t = s.time;
  auto stage = [&](const std::vector<double>& k, double c) {
    for (std::size_t j = 0; j < size; ++j) s.ytmp[j] = s.y[j] + c * h * k[j];
  };
  derivative(s, t, s.y.data(), s.k1.data(), nullptr);
  stage(s.k1, 0.5);
  derivative(s, t + 0.5 * h, s.ytmp.data(), s.k2.data(), nullptr);
  stage(s.k2, 0.5);
  derivative(s, t + 0.5 * h, s.ytmp.data(), s.k3.data(), nullptr);
  stage(s.k3, 1.0);
  derivative(s, t + h, s.ytmp.data(), s.k4.data(), nullptr);
  for (std::size_t j = 0; j < size; ++j) s.y[j] += h / 6.0 * (s.k1[j] + 2.0 * s.k2[j] + 2.0 * s.k3[j] + s.k4[j]);
  for (std::size_t a = 0; a < axleCount(); ++a) traction::driveClamp(&s.y[driveOffset(a)]);
  const std::size_t n = carCount(), m = endCount();
  for (std::size_t i = 0; i < n; ++i) {
    s.x[i] = s.y[i];
    s.v[i] = s.y[n + i];
    s.a[i] = s.k4[n + i];  // at the step end's stage (outputs only)
  }
  for (std::size_t e = 0; e < m; ++e) {
    s.stroke[e] = s.y[2 * n + e];
    s.stroke_rate[e] = s.k4[2 * n + e];
  }
}

TractionSnapshot LongitudinalTrainModel::makeSnapshot() const {
  TractionSnapshot snap;
  snap.axles.resize(axleCount());
  snap.torque_command.resize(axleCount());
  return snap;
}

void LongitudinalTrainModel::evaluate(LongitudinalTrainState& s, TractionSnapshot& snap) const {
  derivative(s, s.time, s.y.data(), s.ytmp.data(), &snap);  // ytmp: stage scratch, free between steps
}

double LongitudinalTrainModel::mechanicalEnergy(const LongitudinalTrainState& s) const {
  const std::size_t n = carCount();
  double e = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const LongitudinalCarType& c = carType(i);
    e += 0.5 * c.mass * (1.0 + c.rotating_mass_factor) * s.y[n + i] * s.y[n + i];
  }
  if (config_.traction)
    for (std::size_t a = 0; a < axleCount(); ++a) e += traction::driveStoredEnergy(config_.traction->drive, &s.y[driveOffset(a)]);
  return e;
}

double LongitudinalTrainModel::energyResidual(const LongitudinalTrainState& s, double e0) const {
  const double* w = &s.y[globalOffset()];
  return w[kWorkAirgap] - (mechanicalEnergy(s) - e0 + w[kWorkResistance] + w[kWorkGrade] + w[kLossGear] + w[kLossCoupling] +
                           w[kLossAxle] + w[kLossSlip] + w[kWorkPneumatic] + w[kWorkEnds]);
}

std::size_t LongitudinalTrainModel::pantographCount() const {
  return config_.traction ? config_.traction->electrical.pantographs.size() : 0;
}

double LongitudinalTrainModel::pantographChainage(const LongitudinalTrainState& s, std::size_t k) const {
  const traction::PantographPlace& p = config_.traction->electrical.pantographs.at(k);
  return s.x[static_cast<std::size_t>(p.car)] + p.offset;
}

double LongitudinalTrainModel::pantographPower(const LongitudinalTrainState& s, const TractionSnapshot& snap, std::size_t k) const {
  if (!config_.traction || s.collecting.at(k) == 0.0) return 0.0;
  std::size_t collecting = 0;
  for (double c : s.collecting) collecting += c != 0.0;
  return snap.pantograph_power / static_cast<double>(collecting);
}

void LongitudinalTrainModel::setSupplyVoltage(LongitudinalTrainState& s, std::size_t k, double volts) const {
  s.supply_voltage.at(k) = volts;
  s.supply_memory[k] = traction::playOperator(s.supply_memory[k], volts, config_.traction->electrical.hysteresis);
}

void LongitudinalTrainModel::setCollecting(LongitudinalTrainState& s, std::size_t k, bool on) const {
  const bool was_any = std::any_of(s.collecting.begin(), s.collecting.end(), [](double c) { return c != 0.0; });
  s.collecting.at(k) = on ? 1.0 : 0.0;
  // Collection back: the 4QC recharges the DC link (taken as immediate at the exchange).
  if (on && !was_any) {
    const traction::ElectricalConfig& el = config_.traction->electrical;
    s.y[globalOffset() + kDcEnergy] = 0.5 * el.dc_capacitance * el.dc_voltage * el.dc_voltage;
  }
}

}  // namespace hstsim::train
