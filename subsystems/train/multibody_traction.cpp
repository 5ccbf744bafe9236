#include "subsystems/train/multibody_traction.hpp"

#include <algorithm>
#include <cmath>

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
  r0_ = cars_.front()->model().contact().rollingRadius();
  // Jerk limit as a rate of the notch: one notch is F_max(0)/M of acceleration (as the longitudinal train).
  notch_rate_ = config_.driver.jerk_limit / (config_.tractive_effort.at(0.0) / total_mass);
  const std::size_t n = axles_.size() * traction::kMountedStride, ne = axles_.size() * kEnergyStride + cars_.size();
  y_.assign(n, 0.0), dy_ = dy_prev_ = y_;
  e_.assign(ne, 0.0), de_ = de_prev_ = e_;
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
  return wheel / el.efficiency + el.auxiliary_power;
}

double MultibodyDrives::pantographCurrent(std::size_t k) const {
  if (!config_.electrical || collecting_[k] == 0.0) return 0.0;
  double n = 0;
  for (double c : collecting_) n += c;
  return pantographPower() / (n * config_.electrical->nominal_voltage);
}

double MultibodyDrives::dcVoltage() const {
  return config_.electrical ? std::sqrt(2.0 * dc_energy_ / config_.electrical->dc_capacitance) : 0.0;
}

double MultibodyDrives::updateSupply(double t, double h) {
  if (!config_.electrical) return traction_factor_ = 1.0;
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
    dc_energy_ = std::max(e_min, dc_energy_ - pantographPower() * h);
  traction_factor_ = any || dc_energy_ > e_min ? 1.0 : 0.0;
  return traction_factor_;
}

void MultibodyDrives::initialize(double speed) {
  if (config_.electrical) {
    const MultibodyElectricalConfig& el = *config_.electrical;
    contact_.assign(el.pantographs.size(), 1.0);
    collecting_ = contact_;
    lost_.assign(el.pantographs.size(), 0.0);
    dc_energy_ = 0.5 * el.dc_capacitance * el.dc_voltage * el.dc_voltage;
  }
  traction_factor_ = 1.0;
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
    step(e_, de_, de_prev_, a * kEnergyStride, kEnergyStride);
  }
  step(e_, de_, de_prev_, axles_.size() * kEnergyStride + i, 1);
}

void MultibodyDrives::evaluateAxle(std::size_t a, double torque_command, double* dy) {
  Axle& ax = axles_[a];
  const vehicle::Car& c = *cars_[ax.car];
  const double ww = c.speedAt(c.time()) / r0_ + (c.model().options().wheelset_spin ? c.v()(6 * ax.body + 4) : 0.0);
  const vehicle::WheelsetMotion& m = c.workspace().motion[static_cast<std::size_t>(ax.wheelset)];
  ax.slip_speed = m.spin * r0_ - m.speed;
  traction::MountedDriveInputs in{ww, ax.slip_speed, torque_command};
  traction::mountedDriveDerivative(config_.drive, y_.data() + a * traction::kMountedStride, in, dy, ax.out);
}

void MultibodyDrives::applyLoads(std::size_t i, double torque_command) {
  vehicle::Car& c = *cars_[i];
  for (std::size_t a : axles_of_car_[i]) {
    const Axle& ax = axles_[a];
    c.externalLoad()[static_cast<std::size_t>(ax.body)].fill(0.0);
    c.externalLoad()[static_cast<std::size_t>(ax.bogie)].fill(0.0);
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
    const double ww = c.speedAt(c.time()) / r0_ + (c.model().options().wheelset_spin ? v(6 * ax.body + 4) : 0.0);
    double* de = de_.data() + a * kEnergyStride;
    de[kAirgap] = ax.out.airgap_power;
    de[kLosses] = ax.out.gear_loss + ax.out.coupling_loss;
    de[kWheelWork] = ax.out.axle_torque * ww + ax.out.reaction_torque * v(6 * ax.bogie + 4);
  }
  double dissipation = 0;
  for (const vehicle::WheelsetForces& f : c.workspace().contact) dissipation -= f.wheel[0].creep_power + f.wheel[1].creep_power;
  de_[axles_.size() * kEnergyStride + i] = dissipation;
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
  if (config_.electrical) {
    a.putReals(p + "contact", contact_), a.putReals(p + "collecting", collecting_), a.putReals(p + "contact_lost", lost_);
    a.putReals(p + "supply", std::vector<double>{dc_energy_, traction_factor_});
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
  if (config_.electrical) {
    get("contact", contact_), get("collecting", collecting_), get("contact_lost", lost_);
    const auto& s = a.reals(p + "supply", 2);
    dc_energy_ = s[0], traction_factor_ = s[1];
  }
}

}  // namespace hstsim::train
