#include "coupling/aero_car/aero_loads_on_cars.hpp"

#include <cmath>
#include <numbers>

#include "hstsim/core/error.hpp"

namespace hstsim::coupling {

CarAeroLoad quasiSteadyLoad(const AeroCoefficientTable& table, const wind::ApparentWind& air, double rho, double b0) {
  CarAeroLoad l;
  l.yaw = air.yaw;
  l.speed = air.speed;
  l.from_left = air.from_left;
  l.c = table.at(air.yaw);
  l.lee_rail_coefficient = leeRailMomentCoefficient(l.c, b0, table.length());
  const double q = 0.5 * rho * air.speed * air.speed * table.area();
  const double qd = q * table.length();
  // Lee side −y for wind from the left, +y from the right (aerodynamics.md §0 → y-left axes).
  const double side = air.from_left ? -1.0 : 1.0;
  l.at_reference = {q * l.c.cfx, side * q * l.c.cfy, q * l.c.cfz, -side * qd * l.c.cmx, -qd * l.c.cmy, side * qd * l.c.cmz};
  return l;
}

std::array<double, 6> transferLoad(const std::array<double, 6>& a, const vehicle::Vec3& d) {
  return {a[0], a[1], a[2], a[3] + d[1] * a[2] - d[2] * a[1], a[4] + d[2] * a[0] - d[0] * a[2], a[5] + d[0] * a[1] - d[1] * a[0]};
}

std::unique_ptr<AerodynamicLoadsOnCars> makeAerodynamicLoadsOnCars(const AerodynamicsConfig& ac, const wind::WindField& wind,
                                                                   const Component& cars_component, std::vector<vehicle::Car*> cars,
                                                                   std::vector<double> lengths, double start_time,
                                                                   std::vector<std::unique_ptr<AeroCoefficientTable>>& tables) {
  auto table = [&](const std::string& file, const char* position) -> const AeroCoefficientTable* {
    for (const auto& t : tables)
      if (t->file() == file && t->position() == position) return t.get();
    tables.push_back(std::make_unique<AeroCoefficientTable>(AeroCoefficientTable::read(file)));
    const AeroCoefficientTable& t = *tables.back();
    if (t.ground() != ac.ground)
      throw InputError(file + ":1:1: aerodynamics.tables." + position + ": the table is for ground '" + t.ground() + "', the case's aerodynamics.ground is '" +
                       ac.ground + "' (each ground configuration has its own table)");
    if (t.position() != position)
      throw InputError(file + ":1:1: aerodynamics.tables." + position + ": the table is for the " + t.position() + " car (its '# position:' line)");
    return &t;
  };
  const std::size_t n = cars.size();
  std::vector<const AeroCoefficientTable*> per_car;
  for (std::size_t i = 0; i < n; ++i)
    per_car.push_back(i == 0 ? table(ac.tables.head, "head") : i + 1 == n ? table(ac.tables.tail, "tail") : table(ac.tables.middle, "middle"));
  return std::make_unique<AerodynamicLoadsOnCars>("aerodynamics", ac, wind, cars_component, std::move(cars), std::move(per_car), std::move(lengths),
                                                  start_time);
}

AerodynamicLoadsOnCars::AerodynamicLoadsOnCars(std::string name, const AerodynamicsConfig& config, const wind::WindField& wind,
                                               const Component& cars_component, std::vector<vehicle::Car*> cars,
                                               std::vector<const AeroCoefficientTable*> tables, std::vector<double> lengths, double start_time)
    : Coupling(std::move(name), config.interval),
      config_(config),
      wind_(wind),
      cars_component_(cars_component),
      cars_(std::move(cars)),
      tables_(std::move(tables)),
      lengths_(std::move(lengths)),
      start_time_(start_time) {
  if (cars_.empty() || tables_.size() != cars_.size() || lengths_.size() != cars_.size())
    throw std::invalid_argument("coupling '" + this->name() + "': one table and one length per car");
  const double z = config_.ground_height + config_.reference_height;
  for (std::size_t i = 0; i < cars_.size(); ++i) {
    const vehicle::Car& c = *cars_[i];
    if (c.model().description().flexible)
      throw InputError("aerodynamics: car " + c.name() +
                       " has a flexible carbody: the aerodynamic loads act on rigid carbodies only (a six-component table does not say how the air load spreads over the modal points)");
    if (config_.admittance && !((config_.admittance_length > 0 ? config_.admittance_length : lengths_[i]) > 0))
      throw InputError("aerodynamics.admittance: car " + c.name() + ": its car type gives no carbody_length: give aerodynamics.admittance_length");
    // The mean wind at the car's speed over the run must lie inside the table.
    const double s = c.chainageAt(start_time);
    const wind::ApparentWind a = wind::apparentWind(c.speedAt(start_time), wind_.mean(s, z), 0.0);
    if (!tables_[i]->covers(a.yaw)) {
      const double d = a.yaw * 180.0 / std::numbers::pi;
      throw InputError(tables_[i]->rangeError(d, d, "the mean wind on car " + c.name() + " (" + std::to_string(c.speedAt(start_time)) + " m/s)"));
    }
  }
  loads_.resize(cars_.size());
  filtered_.assign(2 * cars_.size(), 0.0);
  for (vehicle::Car* c : cars_) slots_.push_back(c->attachedSlot("aerodynamics"));
}

void AerodynamicLoadsOnCars::exchange(double t) {
  const double z = config_.ground_height + config_.reference_height;
  double ramp = 1.0;
  if (config_.ramp > 0 && t - start_time_ < config_.ramp) ramp = 0.5 * (1.0 - std::cos(std::numbers::pi * std::max(0.0, t - start_time_) / config_.ramp));
  const double dt = t - last_exchange_;
  for (std::size_t i = 0; i < cars_.size(); ++i) {
    vehicle::Car& car = *cars_[i];
    const vehicle::CarDescription& d = car.model().description();
    const int cb = d.carbody;
    const double* q = car.q().data() + 6 * cb;
    const double lateral = config_.aerodynamic_damping ? car.v()(6 * cb + 1) : 0.0;
    wind::ApparentWind a = wind::apparentWind(car.speedAt(t), wind_.velocity(t, car.chainageAt(t), z), lateral);
    if (config_.admittance) {
      double& fx = filtered_[2 * i];
      double& fy = filtered_[2 * i + 1];
      if (!filter_started_) {
        fx = a.wx, fy = a.wy;
      } else {
        const double L = config_.admittance_length > 0 ? config_.admittance_length : lengths_[i];
        const double alpha = 1.0 - std::exp(-dt * std::max(a.speed, 1e-9) / L);
        fx += alpha * (a.wx - fx);
        fy += alpha * (a.wy - fy);
      }
      a.wx = fx, a.wy = fy;
      a.speed = std::hypot(fx, fy);
      a.yaw = std::atan2(std::abs(fy), -fx);
      a.from_left = fy <= 0.0;
    }
    CarAeroLoad l = quasiSteadyLoad(*tables_[i], a, config_.air_density, config_.lee_rail_arm);
    for (double& x : l.at_reference) x *= ramp;
    loads_[i] = l;
    // R = (car middle, centre line, top of rail); G = the carbody CoG displaced by q.
    const vehicle::CarBody& b = d.bodies[static_cast<std::size_t>(cb)];
    const vehicle::Vec3 r{-b.x0 - q[0], -q[1], -b.height - q[2]};
    const std::array<double, 6> g = transferLoad(l.at_reference, r);
    // Into the carbody's own axes: v − θ × v (small rotations θ = (q3, q4, q5)).
    auto rotate = [&](double x, double y, double zz, double* out) {
      out[0] = x - (q[4] * zz - q[5] * y);
      out[1] = y - (q[5] * x - q[3] * zz);
      out[2] = zz - (q[3] * y - q[4] * x);
    };
    vehicle::BodyLoad& target = car.attachedLoad(slots_[i])[static_cast<std::size_t>(cb)];
    double f[3], m[3];
    rotate(g[0], g[1], g[2], f);
    rotate(g[3], g[4], g[5], m);
    // This coupling's own slot of the carbody's attached load (a pantograph's base reaction on the
    // same roof has its own: the car adds them).
    target = {f[0], f[1], f[2], m[0], m[1], m[2]};
  }
  filter_started_ = true;
  last_exchange_ = t;
}

void AerodynamicLoadsOnCars::saveState(StateArchive& archive) const {
  const std::string p = name() + "/";
  archive.putReals(p + "filtered", filtered_);
  archive.putInt(p + "filter_started", filter_started_ ? 1 : 0);
  archive.putReal(p + "last_exchange", last_exchange_);
}

void AerodynamicLoadsOnCars::loadState(const StateArchive& archive) {
  const std::string p = name() + "/";
  filtered_ = archive.reals(p + "filtered", static_cast<std::int64_t>(filtered_.size()));
  filter_started_ = archive.integer(p + "filter_started") != 0;
  last_exchange_ = archive.real(p + "last_exchange");
}

void AerodynamicLoadsOnCars::declareOutputs(OutputRecorder& out) {
  ids_.clear();
  for (const vehicle::Car* c : cars_) {
    const std::string p = "aerodynamics/" + c->name() + "/";
    Ids id;
    id.yaw = out.declare({p + "yaw_angle", "rad", "Yaw angle psi of the apparent wind (latest exchange)", {"psi"}});
    id.speed = out.declare({p + "apparent_wind_speed", "m/s", "Apparent wind speed U_rel (horizontal)", {"U_rel"}});
    id.force = out.declare({p + "aerodynamic_force", "N", "Aerodynamic force about the reference point (track centre line, top of rail, car middle), track axes: x along, y left, z up", {"Fx", "Fy", "Fz"}});
    id.moment = out.declare({p + "aerodynamic_moment", "N m", "Aerodynamic moment about the reference point, track axes (y left)", {"Mx", "My", "Mz"}});
    id.lee = out.declare({p + "lee_rail_moment_coefficient", "-", "C_Mx,lee = C_Mx + (b0/d0) C_Fz at psi", {"CMx_lee"}});
    ids_.push_back(id);
  }
}

void AerodynamicLoadsOnCars::recordOutputs(OutputRecorder& out) {
  for (std::size_t i = 0; i < cars_.size(); ++i) {
    const CarAeroLoad& l = loads_[i];
    const Ids& id = ids_[i];
    out.record(id.yaw, std::span<const double>(&l.yaw, 1));
    out.record(id.speed, std::span<const double>(&l.speed, 1));
    out.record(id.force, std::span<const double>(l.at_reference.data(), 3));
    out.record(id.moment, std::span<const double>(l.at_reference.data() + 3, 3));
    out.record(id.lee, std::span<const double>(&l.lee_rail_coefficient, 1));
  }
}

}  // namespace hstsim::coupling
