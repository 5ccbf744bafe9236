#include "subsystems/train/multibody_traction.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "hstsim/core/error.hpp"

namespace hstsim::train {

double MultibodyTractionConfig::frictionAt(double chainage) const {
  for (const traction::AdhesionSection& s : low_adhesion)
    if (chainage >= s.from && chainage < s.to) return s.friction_scale;
  return friction_scale;
}

MultibodyDrives::MultibodyDrives(const MultibodyTractionConfig& config, const std::vector<std::string>& car_types_of_train,
                                 const std::vector<std::string>& formation, const std::vector<vehicle::Car*>& cars, double total_mass)
    : config_(config), cars_(cars) {
  for (std::size_t k = 0; k < config_.car_types.size(); ++k)
    if (std::find(car_types_of_train.begin(), car_types_of_train.end(), config_.car_types[k].name) == car_types_of_train.end())
      throw InputError("multibody_train.traction.car_types[" + std::to_string(k) + "].name: '" + config_.car_types[k].name +
                       "' is not a car type of multibody_train.car_types");
  axles_of_car_.resize(cars_.size());
  for (std::size_t i = 0; i < cars_.size(); ++i) {
    int motored = 0;
    for (const DrivenCarType& t : config_.car_types)
      if (t.name == formation[i]) motored = t.motored_axles;
    const vehicle::CarModel& m = cars_[i]->model();
    const auto& d = m.description();
    for (int w = 0; w < motored && w < static_cast<int>(m.wheelsets().size()); ++w) {
      Axle a;
      a.car = i;
      a.wheelset = w;
      a.body = m.wheelsets()[static_cast<std::size_t>(w)];
      a.bogie = -1;
      for (const vehicle::PlacedElement& e : d.elements)  // the primary suspension's upper body is the bogie frame
        if (e.lower == a.body) a.bogie = e.upper;
      if (a.bogie < 0) throw InputError("multibody_train.traction: wheelset " + std::to_string(w + 1) + " of car " + std::to_string(i + 1) + " has no bogie frame");
      axles_of_car_[i].push_back(axles_.size());
      axles_.push_back(a);
    }
  }
  if (axles_.empty()) throw InputError("multibody_train.traction.car_types: no car of the formation has motored axles");
  wheelsets_of_car_.resize(cars_.size());
  for (std::size_t i = 0; i < cars_.size(); ++i) {
    const vehicle::CarModel& m = cars_[i]->model();
    const DrivenCarType* type = nullptr;
    for (const DrivenCarType& t : config_.car_types)
      if (t.name == formation[i]) type = &t;
    car_type_.push_back(type);
    car_mass_.push_back(m.totalMass());
    total_mass_ += m.totalMass();
    for (int w = 0; w < static_cast<int>(m.wheelsets().size()); ++w) {
      Wheelset ws;
      ws.car = i, ws.wheelset = w, ws.body = m.wheelsets()[static_cast<std::size_t>(w)], ws.bogie = -1;
      for (const vehicle::PlacedElement& e : m.description().elements)
        if (e.lower == ws.body) ws.bogie = e.upper;
      if (ws.bogie < 0) throw InputError("multibody_train.traction: wheelset " + std::to_string(w + 1) + " of car " + std::to_string(i + 1) + " has no bogie frame");
      wheelsets_of_car_[i].push_back(wheelsets_.size());
      wheelsets_.push_back(ws);
    }
  }
  resistance_force_.assign(cars_.size(), 0.0);
  resistance_power_.assign(cars_.size(), 0.0);
  r0_ = cars_.front()->model().contact().rollingRadius();
  // Jerk limit as a rate of the notch: one notch is F_max(0)/M of acceleration (traction) or the
  // service deceleration (braking); the larger gives the slower rate (the longitudinal train's rule).
  notch_rate_ = config_.driver.jerk_limit / std::max(config_.tractive_effort.at(0.0) / total_mass, config_.brake.service_deceleration);
  const std::size_t n = axles_.size() * traction::kMountedStride, ne = resistanceIndex(cars_.size());
  y_.assign(n, 0.0), dy_ = dy_prev_ = y_;
  e_.assign(ne, 0.0), de_ = de_prev_ = e_;
  b_.assign(wheelsets_.size(), 1.0), db_.assign(wheelsets_.size(), 0.0), db_prev_ = db_;
}

double MultibodyDrives::notchTarget(double t, double chainage, double speed) const {
  const traction::DriverConfig& d = config_.driver;
  switch (d.mode) {
    case traction::DriverMode::kNotchTime: return d.programme(t);
    case traction::DriverMode::kNotchChainage: return d.programme(chainage);
    case traction::DriverMode::kTargetSpeed: return std::clamp(d.speed_gain * (d.programme(t) - speed), -1.0, 1.0);
  }
  return 0.0;
}

double MultibodyDrives::lineSpeedNotch(const line::SpeedProfile& profile, double front, double rear, double speed, double* permitted,
                                       double* target) const {
  const LineSpeedConfig& ls = *config_.line_speed;
  const double v = std::max(speed, 0.0), b = ls.braking_deceleration;
  const double ahead = front + v * ls.reaction_time;
  const double occupied = profile.lowestOver(rear, ahead), curve = profile.brakingCurve(ahead, b);
  *permitted = std::min(occupied, curve);
  *target = std::max(*permitted - ls.margin, 0.0);
  // While the braking curve binds, the target falls at b v / v_curve (d/dt of sqrt(V^2 + 2 b d)
  // as the front runs at v): that deceleration as a service-brake notch, so the controller's
  // proportional part only corrects (a P controller alone would trail the curve by
  // b / (service deceleration · gain)).
  const double feed = curve < occupied ? -b * v / std::max(curve, 1e-9) / config_.brake.service_deceleration : 0.0;
  return std::clamp(config_.driver.speed_gain * (*target - v) + feed, -1.0, 1.0);
}

double MultibodyDrives::command(double t, double h, double notch, double speed) {
  const MultibodyBrakeConfig& br = config_.brake;
  const double v = std::abs(speed);
  double torque = 0.0, demand = 0.0;
  electric_command_ = 0.0;
  if (t >= config_.driver.emergency_time) {
    demand = br.emergency_deceleration * total_mass_;  // pneumatic only
  } else if (notch >= 0.0) {
    torque = torqueCommand(notch, speed) * supply_factor_;
  } else {
    // The longitudinal train's blending rule: electric first, the discs for the rest.
    const double b = -notch * br.service_deceleration * total_mass_;
    const double fade = std::clamp((v - br.electric_fade_end) / (br.electric_fade_start - br.electric_fade_end), 0.0, 1.0);
    electric_command_ = config_.electric_brake ? std::min(b, config_.electric_brake->at(v) * fade * regeneration_factor_) : 0.0;
    demand = b - electric_command_;
    const traction::DriveConfig& dc = config_.drive;
    torque = -electric_command_ / static_cast<double>(axles_.size()) * r0_ * dc.gear_efficiency / dc.gear_ratio;
  }
  // Brake cylinders: τ ṗ = demand − p over the step, exactly; the discs take its mean.
  const double tau = br.pneumatic_time_constant, decay = std::exp(-h / tau);
  pneumatic_mean_ = demand + (pneumatic_ - demand) * tau / h * (1.0 - decay);
  pneumatic_ = demand + (pneumatic_ - demand) * decay;
  return torque;
}

double MultibodyDrives::resistanceForce() const {
  double r = 0;
  for (double f : resistance_force_) r -= f;
  return r;
}

void MultibodyDrives::setSupplyVoltage(std::size_t k, double volts) {
  voltage_.at(k) = volts;
  memory_[k] = traction::playOperator(memory_[k], volts, config_.electrical->hysteresis);
}

double MultibodyDrives::wheelsetSpin(const vehicle::Car& c, int body) const {
  return c.speedAt(c.time()) / r0_ + (c.model().options().wheelset_spin ? c.v()(6 * body + 4) : 0.0);
}

double MultibodyDrives::torqueCommand(double notch, double speed) const {
  const traction::DriveConfig& dc = config_.drive;
  const double f = notch * config_.tractive_effort.at(std::abs(speed));
  return f / static_cast<double>(axles_.size()) * r0_ / (dc.gear_ratio * dc.gear_efficiency);
}

double MultibodyDrives::pantographPower() const {
  if (!config_.electrical) return 0.0;
  double wheel = 0;
  for (const Axle& ax : axles_) wheel += ax.out.airgap_power * config_.drive.gear_efficiency;
  const MultibodyElectricalConfig& el = *config_.electrical;
  return (wheel >= 0.0 ? wheel / el.efficiency : wheel * el.efficiency) + el.auxiliary_power;
}

double MultibodyDrives::pantographPower(std::size_t k) const {
  if (!config_.electrical || collecting_[k] == 0.0) return 0.0;
  double n = 0;
  for (double c : collecting_) n += c;
  return pantographPower() / n;
}

double MultibodyDrives::pantographCurrent(std::size_t k) const {
  return collecting_.empty() || collecting_[k] == 0.0 ? 0.0 : pantographPower(k) / voltage_[k];
}

double MultibodyDrives::dcVoltage() const {
  return config_.electrical ? std::sqrt(2.0 * dc_energy_ / config_.electrical->dc_capacitance) : 0.0;
}

double MultibodyDrives::updateSupply(double t, double h) {
  if (!config_.electrical) return supply_factor_ = traction_factor_ = regeneration_factor_ = 1.0;
  const MultibodyElectricalConfig& el = *config_.electrical;
  bool any = false;
  for (std::size_t k = 0; k < collecting_.size(); ++k) {
    bool on = contact_[k] != 0.0;
    for (const ContactLoss& c : el.contact_loss)
      if (c.pantograph == static_cast<int>(k) && t >= c.from && t < c.to) on = false;
    collecting_[k] = on ? 1.0 : 0.0;
    if (!on) lost_[k] += h;
    any = any || on;
  }
  // Collecting: the 4QC holds the link full. Without: the link alone feeds the inverters and the
  // auxiliaries over the step (the power of the step's start: the drives' torques change with
  // the torque lag, much slower than a macro step), Ė = −P, down to its minimum voltage.
  const double e_full = 0.5 * el.dc_capacitance * el.dc_voltage * el.dc_voltage;
  const double e_min = 0.5 * el.dc_capacitance * el.dc_min_voltage * el.dc_min_voltage;
  if (any)
    dc_energy_ = e_full;
  else if (dc_energy_ > e_min)
    dc_energy_ = std::max(e_min, dc_energy_ - std::max(pantographPower(), 0.0) * h);
  // The limits read the lowest (traction) and highest (regeneration) remembered voltage of the
  // collecting pantographs (the longitudinal train's rule); nothing is regenerated without
  // collection.
  double u_low = 0, u_high = 0;
  bool first = true;
  for (std::size_t k = 0; k < collecting_.size(); ++k) {
    if (collecting_[k] == 0.0) continue;
    u_low = first ? memory_[k] : std::min(u_low, memory_[k]);
    u_high = first ? memory_[k] : std::max(u_high, memory_[k]);
    first = false;
  }
  traction_factor_ = any ? el.traction_limit.at(u_low) : (dc_energy_ > e_min ? 1.0 : 0.0);
  regeneration_factor_ = any ? el.regeneration_limit.at(u_high) : 0.0;
  return supply_factor_ = traction_factor_;
}

void MultibodyDrives::initialize(double speed) {
  if (config_.electrical) {
    const MultibodyElectricalConfig& el = *config_.electrical;
    contact_.assign(el.pantographs.size(), 1.0);
    collecting_ = contact_;
    lost_.assign(el.pantographs.size(), 0.0);
    voltage_.assign(el.pantographs.size(), el.nominal_voltage);
    memory_ = voltage_;
    dc_energy_ = 0.5 * el.dc_capacitance * el.dc_voltage * el.dc_voltage;
  }
  traction_factor_ = regeneration_factor_ = supply_factor_ = 1.0;
  pneumatic_ = pneumatic_mean_ = electric_command_ = 0.0;
  std::fill(b_.begin(), b_.end(), 1.0), std::fill(db_.begin(), db_.end(), 0.0), std::fill(db_prev_.begin(), db_prev_.end(), 0.0);
  for (std::size_t a = 0; a < axles_.size(); ++a) traction::mountedDriveInitialState(config_.drive, speed / r0_, y_.data() + a * traction::kMountedStride);
  std::fill(dy_.begin(), dy_.end(), 0.0), std::fill(dy_prev_.begin(), dy_prev_.end(), 0.0);
  std::fill(e_.begin(), e_.end(), 0.0), std::fill(de_.begin(), de_.end(), 0.0), std::fill(de_prev_.begin(), de_prev_.end(), 0.0);
}

void MultibodyDrives::setFriction(std::size_t i, double t) {
  vehicle::Car& c = *cars_[i];
  const auto& ws = c.model().wheelsets();
  const double s = c.chainageAt(t);
  for (std::size_t w = 0; w < ws.size(); ++w)
    c.frictionScale()[w] = config_.frictionAt(s + c.model().description().bodies[static_cast<std::size_t>(ws[w])].x0);
}

void MultibodyDrives::predict(std::size_t i, double dt, bool first) {
  const double phi = first ? 0.0 : 0.5;
  auto step = [&](std::vector<double>& x, std::vector<double>& dx, std::vector<double>& dx_prev, std::size_t from, std::size_t count) {
    for (std::size_t k = from; k < from + count; ++k) {
      x[k] += ((1.0 + phi) * dx[k] - phi * dx_prev[k]) * dt;
      dx_prev[k] = dx[k];
    }
  };
  for (std::size_t a : axles_of_car_[i]) {
    step(y_, dy_, dy_prev_, a * traction::kMountedStride, traction::kMountedStride);
    double& k = y_[a * traction::kMountedStride + traction::kMountedSlipFactor];
    k = std::clamp(k, 0.0, 1.0);
    double& angle = y_[a * traction::kMountedStride + traction::kMountedStatorAngle];
    angle = traction::wrapAngle(angle);
    step(e_, de_, de_prev_, a * kEnergyStride, kEnergyStride);
  }
  step(e_, de_, de_prev_, axles_.size() * kEnergyStride + i, 1);
  for (std::size_t w : wheelsets_of_car_[i]) {
    step(b_, db_, db_prev_, w, 1);
    b_[w] = std::clamp(b_[w], 0.0, 1.0);
    step(e_, de_, de_prev_, discIndex(w), 1);
  }
  step(e_, de_, de_prev_, resistanceIndex(i), 1);
}

void MultibodyDrives::evaluateAxle(std::size_t a, double torque_command, double* dy) {
  Axle& ax = axles_[a];
  const vehicle::Car& c = *cars_[ax.car];
  const double ww = wheelsetSpin(c, ax.body);
  const vehicle::WheelsetMotion& m = c.workspace().motion[static_cast<std::size_t>(ax.wheelset)];
  ax.slip_speed = m.spin * r0_ - m.speed;
  traction::MountedDriveInputs in{ww, ax.slip_speed, torque_command};
  const double* y = y_.data() + a * traction::kMountedStride;
  in.torque_ripple = traction::torqueRipple(config_.torque_ripple, c.time(), y[traction::kMountedStatorAngle]);
  traction::mountedDriveDerivative(config_.drive, y, in, dy, ax.out);
}

void MultibodyDrives::applyLoads(std::size_t i, double torque_command) {
  vehicle::Car& c = *cars_[i];
  for (std::size_t w : wheelsets_of_car_[i]) {
    const Wheelset& ws = wheelsets_[w];
    c.externalLoad()[static_cast<std::size_t>(ws.body)].fill(0.0);
    c.externalLoad()[static_cast<std::size_t>(ws.bogie)].fill(0.0);
  }
  // Disc brakes: the car's share of the pneumatic demand by mass, equal on its wheelsets; the
  // control sets the clamp force that gives it at the pads' friction, the slide protection
  // scales it; the torque opposes the spin (ramped through zero over stop_speed at the rim), its
  // reaction is on the bogie frame that carries the calipers.
  const MultibodyBrakeConfig& br = config_.brake;
  const double share = pneumatic_mean_ * car_mass_[i] / total_mass_ / static_cast<double>(wheelsets_of_car_[i].size());
  for (std::size_t w : wheelsets_of_car_[i]) {
    Wheelset& ws = wheelsets_[w];
    ws.clamp_force = share * r0_ * b_[w] / (br.disc.discs * br.disc.pad_friction * br.disc.friction_radius);
    const double omega = wheelsetSpin(c, ws.body);
    ws.disc_torque = br.disc.discs * br.disc.pad_friction * ws.clamp_force * br.disc.friction_radius * std::clamp(omega * r0_ / br.stop_speed, -1.0, 1.0);
    c.externalLoad()[static_cast<std::size_t>(ws.body)][4] -= ws.disc_torque;
    c.externalLoad()[static_cast<std::size_t>(ws.bogie)][4] += ws.disc_torque;
  }
  // Davis resistance on the carbody, opposing its speed over the track.
  if (const DrivenCarType* t = car_type_[i]) {
    const double v = c.speedAt(c.time()) + c.v()(6 * c.model().description().carbody);
    const double r = t->resistance_a + t->resistance_b * std::abs(v) + t->resistance_c * v * v;
    resistance_force_[i] = -r * std::clamp(v / br.stop_speed, -1.0, 1.0);
    resistance_power_[i] = -resistance_force_[i] * v;
  }
  for (std::size_t a : axles_of_car_[i]) {
    evaluateAxle(a, torque_command, nullptr);
    const Axle& ax = axles_[a];
    c.externalLoad()[static_cast<std::size_t>(ax.body)][4] += ax.out.axle_torque;
    c.externalLoad()[static_cast<std::size_t>(ax.bogie)][4] += ax.out.reaction_torque;
  }
}

void MultibodyDrives::rates(std::size_t i, double torque_command) {
  const vehicle::Car& c = *cars_[i];
  const Vector& v = c.v();
  for (std::size_t a : axles_of_car_[i]) {
    evaluateAxle(a, torque_command, dy_.data() + a * traction::kMountedStride);
    Axle& ax = axles_[a];
    const vehicle::WheelsetForces& f = c.workspace().contact[static_cast<std::size_t>(ax.wheelset)];
    ax.creep_force = f.wheel[0].force[0] + f.wheel[1].force[0];
    const double ww = wheelsetSpin(c, ax.body);
    double* de = de_.data() + a * kEnergyStride;
    de[kAirgap] = ax.out.airgap_power;
    de[kLosses] = ax.out.gear_loss + ax.out.coupling_loss;
    de[kWheelWork] = ax.out.axle_torque * ww + ax.out.reaction_torque * v(6 * ax.bogie + 4);
  }
  double dissipation = 0;
  for (const vehicle::WheelsetForces& f : c.workspace().contact) dissipation -= f.wheel[0].creep_power + f.wheel[1].creep_power;
  de_[axles_.size() * kEnergyStride + i] = dissipation;
  const traction::AntiSlipConfig& sp = config_.brake.slide_protection;
  for (std::size_t w : wheelsets_of_car_[i]) {
    Wheelset& ws = wheelsets_[w];
    const vehicle::WheelsetMotion& m = c.workspace().motion[static_cast<std::size_t>(ws.wheelset)];
    ws.slip_speed = m.spin * r0_ - m.speed;
    // Wheel-slide protection: the anti-slip law on the wheelset's slip, only while it brakes.
    const double slip = std::abs(ws.slip_speed), k = b_[w];
    db_[w] = 0.0;
    if (sp.enabled && pneumatic_mean_ > 0.0) {
      if (slip > sp.slip_speed)
        db_[w] = k > 0.0 ? -sp.cut_rate * (slip - sp.slip_speed) / sp.slip_speed : 0.0;
      else
        db_[w] = k < 1.0 ? sp.ramp_rate : 0.0;
    }
    de_[discIndex(w)] = ws.disc_torque * (wheelsetSpin(c, ws.body) - v(6 * ws.bogie + 4));
  }
  de_[resistanceIndex(i)] = resistance_power_[i];
}

double MultibodyDrives::storedEnergy() const {
  double e = 0;
  for (std::size_t a = 0; a < axles_.size(); ++a) e += traction::mountedDriveStoredEnergy(config_.drive, y_.data() + a * traction::kMountedStride);
  return e;
}

void MultibodyDrives::saveState(StateArchive& a, const std::string& p) const {
  a.putReals(p + "y", y_), a.putReals(p + "dy", dy_), a.putReals(p + "dy_prev", dy_prev_);
  a.putReals(p + "energy", e_), a.putReals(p + "denergy", de_), a.putReals(p + "denergy_prev", de_prev_);
  std::vector<double> out;
  for (const Axle& ax : axles_)
    out.insert(out.end(), {ax.out.motor_torque, ax.out.coupling_torque, ax.out.axle_torque, ax.out.airgap_power, ax.out.gear_loss,
                           ax.out.coupling_loss, ax.out.electrical_power, ax.out.torque_reference, ax.slip_speed, ax.creep_force,
                           ax.out.reaction_torque});
  a.putReals(p + "outputs", out);
  a.putReals(p + "slide", b_), a.putReals(p + "dslide", db_), a.putReals(p + "dslide_prev", db_prev_);
  std::vector<double> ws;
  for (const Wheelset& w : wheelsets_) ws.insert(ws.end(), {w.clamp_force, w.disc_torque, w.slip_speed});
  a.putReals(p + "wheelsets", ws);
  a.putReals(p + "resistance", resistance_force_), a.putReals(p + "resistance_power", resistance_power_);
  a.putReals(p + "brake", std::vector<double>{pneumatic_, pneumatic_mean_, electric_command_});
  if (config_.electrical) {
    a.putReals(p + "contact", contact_), a.putReals(p + "collecting", collecting_), a.putReals(p + "contact_lost", lost_);
    a.putReals(p + "voltage", voltage_), a.putReals(p + "voltage_memory", memory_);
    a.putReals(p + "supply", std::vector<double>{dc_energy_, traction_factor_, regeneration_factor_, supply_factor_});
  }
}

void MultibodyDrives::loadState(const StateArchive& a, const std::string& p) {
  auto get = [&](const char* key, std::vector<double>& x) {
    const auto& r = a.reals(p + key, static_cast<std::int64_t>(x.size()));
    x.assign(r.begin(), r.end());
  };
  get("y", y_), get("dy", dy_), get("dy_prev", dy_prev_), get("energy", e_), get("denergy", de_), get("denergy_prev", de_prev_);
  const auto& out = a.reals(p + "outputs", static_cast<std::int64_t>(11 * axles_.size()));
  for (std::size_t k = 0; k < axles_.size(); ++k) {
    const double* x = out.data() + 11 * k;
    Axle& ax = axles_[k];
    ax.out.motor_torque = x[0], ax.out.coupling_torque = x[1], ax.out.axle_torque = x[2], ax.out.airgap_power = x[3], ax.out.gear_loss = x[4];
    ax.out.coupling_loss = x[5], ax.out.electrical_power = x[6], ax.out.torque_reference = x[7], ax.slip_speed = x[8], ax.creep_force = x[9];
    ax.out.reaction_torque = x[10];
  }
  get("slide", b_), get("dslide", db_), get("dslide_prev", db_prev_);
  const auto& ws = a.reals(p + "wheelsets", static_cast<std::int64_t>(3 * wheelsets_.size()));
  for (std::size_t w = 0; w < wheelsets_.size(); ++w)
    wheelsets_[w].clamp_force = ws[3 * w], wheelsets_[w].disc_torque = ws[3 * w + 1], wheelsets_[w].slip_speed = ws[3 * w + 2];
  get("resistance", resistance_force_), get("resistance_power", resistance_power_);
  const auto& b = a.reals(p + "brake", 3);
  pneumatic_ = b[0], pneumatic_mean_ = b[1], electric_command_ = b[2];
  if (config_.electrical) {
    get("contact", contact_), get("collecting", collecting_), get("contact_lost", lost_), get("voltage", voltage_), get("voltage_memory", memory_);
    const auto& s = a.reals(p + "supply", 4);
    dc_energy_ = s[0], traction_factor_ = s[1], regeneration_factor_ = s[2], supply_factor_ = s[3];
  }
}

}  // namespace hstsim::train
