#include "coupling/aero_car/aero_loads_on_cars.hpp"

#include <algorithm>
#include <cmath>
#include <span>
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

ModalLineWeights modalLineWeights(const vehicle::FlexibleCarbody& f, double a, double b, double line_z, const std::string& car) {
  const int nm = f.modeCount();
  const double tol = f.tolerance;
  std::vector<int> order;
  for (std::size_t j = 0; j < f.position.size(); ++j)
    if (f.has_rotation[j]) order.push_back(static_cast<int>(j));
  std::stable_sort(order.begin(), order.end(), [&](int p, int q) { return f.position[static_cast<std::size_t>(p)][0] < f.position[static_cast<std::size_t>(q)][0]; });
  auto off = [&](int j) {
    const vehicle::Vec3& p = f.position[static_cast<std::size_t>(j)];
    return std::hypot(p[1], p[2] - line_z);
  };
  ModalLineWeights w;
  for (std::size_t i = 0; i < order.size();) {
    // The points at one x: the one nearest the line (the first of the file on a tie).
    const double x = f.position[static_cast<std::size_t>(order[i])][0];
    int best = order[i];
    std::size_t k = i + 1;
    for (; k < order.size() && f.position[static_cast<std::size_t>(order[k])][0] - x <= tol; ++k)
      if (off(order[k]) < off(best) || (off(order[k]) == off(best) && order[k] < best)) best = order[k];
    w.stations.push_back(best);
    i = k;
  }
  std::size_t inside = 0;
  for (int j : w.stations) {
    const double x = f.position[static_cast<std::size_t>(j)][0];
    if (x >= a - tol && x <= b + tol) ++inside;
  }
  if (inside < 2)
    throw InputError("aerodynamics: car " + car + ": its flexible carbody's modal file has " + std::to_string(inside) +
                     " point(s) with rotations at distinct x along the car's aerodynamic length [" + std::to_string(a) + ", " + std::to_string(b) +
                     "] m (from the CoG): the air load's line is integrated over the mode shapes interpolated between such points; give at least two (with `rotation`) along the carbody");
  const std::size_t n = w.stations.size();
  std::vector<double> xs(n), sh(n * 3 * static_cast<std::size_t>(nm));
  for (std::size_t s = 0; s < n; ++s) {
    const int j = w.stations[s];
    const vehicle::Vec3& p = f.position[static_cast<std::size_t>(j)];
    xs[s] = p[0];
    const double dy = -p[1], dz = line_z - p[2];
    for (int m = 0; m < nm; ++m) {
      const vehicle::Vec3& u = f.displacement[static_cast<std::size_t>(j * nm + m)];
      const vehicle::Vec3& r = f.rotation[static_cast<std::size_t>(j * nm + m)];
      double* o = sh.data() + (s * static_cast<std::size_t>(nm) + static_cast<std::size_t>(m)) * 3;
      // u + r × d with d = (0, dy, dz): the cross-section moves rigidly.
      o[0] = u[1] - r[0] * dz;
      o[1] = u[2] + r[0] * dy;
      o[2] = r[0];
    }
  }
  // A natural cubic spline through the stations per mode and component (zero curvature at the
  // end stations: a free end carries no bending moment), linear beyond them (continuing the end
  // slope), integrated exactly over [a, b]: two-point Gauss on each piece between break points
  // (exact for cubics). Second derivatives by the tridiagonal system (Thomas algorithm).
  const std::size_t nc = 3 * static_cast<std::size_t>(nm);
  std::vector<double> curv(n * nc, 0.0);  // second derivatives M, per station and (mode, component)
  auto y = [&](std::size_t s, std::size_t c) { return sh[s * nc + c]; };
  if (n > 2) {
    std::vector<double> diag(n), rhs(n), sup(n);
    for (std::size_t c = 0; c < nc; ++c) {
      // Interior rows i = 1 … n−2: h_{i−1} M_{i−1} + 2(h_{i−1} + h_i) M_i + h_i M_{i+1} = 6 (Δ_i − Δ_{i−1}).
      for (std::size_t i = 1; i + 1 < n; ++i) {
        const double h0 = xs[i] - xs[i - 1], h1 = xs[i + 1] - xs[i];
        diag[i] = 2.0 * (h0 + h1);
        sup[i] = h1;
        rhs[i] = 6.0 * ((y(i + 1, c) - y(i, c)) / h1 - (y(i, c) - y(i - 1, c)) / h0);
        if (i > 1) {
          const double l = h0 / diag[i - 1];
          diag[i] -= l * sup[i - 1];
          rhs[i] -= l * rhs[i - 1];
        }
      }
      for (std::size_t i = n - 2; i >= 1; --i) {
        const double next = i + 2 < n ? curv[(i + 1) * nc + c] : 0.0;
        curv[i * nc + c] = (rhs[i] - sup[i] * next) / diag[i];
      }
    }
  }
  auto value = [&](double x, std::size_t c) {
    if (x <= xs[0]) {
      const double h = xs[1] - xs[0];
      const double slope = (y(1, c) - y(0, c)) / h - h * (2.0 * curv[c] + curv[nc + c]) / 6.0;
      return y(0, c) + (x - xs[0]) * slope;
    }
    if (x >= xs[n - 1]) {
      const double h = xs[n - 1] - xs[n - 2];
      const double slope = (y(n - 1, c) - y(n - 2, c)) / h + h * (curv[(n - 2) * nc + c] + 2.0 * curv[(n - 1) * nc + c]) / 6.0;
      return y(n - 1, c) + (x - xs[n - 1]) * slope;
    }
    std::size_t s = 0;
    while (s + 2 < n && x > xs[s + 1]) ++s;
    const double h = xs[s + 1] - xs[s], t = (x - xs[s]) / h, u = 1.0 - t;
    const double m0 = curv[s * nc + c], m1 = curv[(s + 1) * nc + c];
    return u * y(s, c) + t * y(s + 1, c) - h * h / 6.0 * ((u - u * u * u) * m0 + (t - t * t * t) * m1);
  };
  std::vector<double> breaks{a};
  for (double x : xs)
    if (x > a && x < b) breaks.push_back(x);
  breaks.push_back(b);
  const double g = 0.5 / std::sqrt(3.0);
  w.weights.assign(nc, 0.0);
  for (std::size_t c = 0; c < nc; ++c) {
    double sum = 0;
    for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
      const double mid = 0.5 * (breaks[i] + breaks[i + 1]), len = breaks[i + 1] - breaks[i];
      sum += 0.5 * len * (value(mid - g * len, c) + value(mid + g * len, c));
    }
    w.weights[c] = sum / (b - a);
  }
  return w;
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
    const vehicle::CarDescription& d = c.model().description();
    if (d.flexible) {
      if (!(lengths_[i] > 0))
        throw InputError("aerodynamics: car " + c.name() +
                         " has a flexible carbody: the air load spreads over the car's length onto its modes: give the car type's carbody_length");
      const vehicle::CarBody& b = d.bodies[static_cast<std::size_t>(d.carbody)];
      // The line through R (top of rail, centre line), over the car's length about its middle.
      modal_.push_back(modalLineWeights(*d.flexible, -0.5 * lengths_[i] - b.x0, 0.5 * lengths_[i] - b.x0, -b.height, c.name()));
    } else {
      modal_.emplace_back();
    }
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
    const std::vector<double>& w = modal_[i].weights;
    if (!w.empty()) {
      // The line load (F_y, F_z, M_x about R, carbody axes) per unit length on the modes.
      double mr[3];
      rotate(l.at_reference[3], l.at_reference[4], l.at_reference[5], mr);
      const std::span<double> modal = car.attachedModalLoad(slots_[i]);
      for (std::size_t k = 0; k < modal.size(); ++k) modal[k] = f[1] * w[3 * k] + f[2] * w[3 * k + 1] + mr[0] * w[3 * k + 2];
    }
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
