#include "coupling/pantograph_catenary/pantograph_contact.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hstsim::coupling {

namespace {
// Strip displacements of `model` held at the wire heights `wire(i)` plus the penetration of
// their static contact force: a fixed point, contracting because the frame springs that change
// the force with the strip height are far below k_c.
template <class WireHeight>
std::vector<double> seatedStrips(const pantograph::PantographModel& model, WireHeight wire, double kc,
                                 pantograph::StaticEquilibrium& eq) {
  const std::size_t n = model.stripCount();
  std::vector<double> z(n, 0.0);
  const Vector zero = Vector::Zero(model.dofCount());
  for (int it = 0; it < 50; ++it) {
    double change = 0.0;
    eq = model.staticEquilibrium(z);
    for (std::size_t i = 0; i < n; ++i) {
      const double zi = wire(i) - model.stripHeight(i, zero) + std::max(0.0, eq.contact_forces[i]) / kc;
      change = std::max(change, std::abs(zi - z[i]));
      z[i] = zi;
    }
    if (change < 1e-12) break;
  }
  eq = model.staticEquilibrium(z);
  return z;
}
}  // namespace

double workingReferenceHeight(const pantograph::PantographConfig& config, double working_height, double contact_stiffness) {
  // Raising the reference by the lowest stage's displacement leaves every spring but that one
  // as it was and unstresses it; the contact force then changes by k_low·z_low and with it the
  // penetration, so repeat until the displacement vanishes (a few iterations).
  pantograph::PantographConfig c = config;
  const std::size_t lowest = c.stages.size() - 1;
  for (int it = 0; it < 50; ++it) {
    const pantograph::PantographModel model(c);
    pantograph::StaticEquilibrium eq;
    seatedStrips(model, [&](std::size_t) { return working_height; }, contact_stiffness, eq);
    const double z_low = eq.q(model.stageDof(lowest));
    c.reference_height += z_low;
    if (std::abs(z_low) < 1e-12) break;
  }
  return c.reference_height;
}

double meanWorkingHeight(catenary::Catenary& catenary, double x0, double x1, double force, double spacing) {
  catenary::CatenaryFe& fe = catenary.model();
  const Index n = fe.dofCount();
  const Vector zero = Vector::Zero(n);
  Vector base = Vector::Zero(n), loaded = Vector::Zero(n);
  const int samples = std::max(1, static_cast<int>(std::ceil((x1 - x0) / spacing))) + (x1 > x0 ? 1 : 0);
  double sum = 0.0;
  for (int k = 0; k < samples; ++k) {
    const double x = samples > 1 ? x0 + (x1 - x0) * k / (samples - 1) : x0;
    // The nodal load of the point force: the applied load with and without it.
    catenary::WireLoad l;
    l.x_ref = x;
    l.force = Eigen::Vector3d(0.0, 0.0, force);
    fe.setContactLoads({});
    base.setZero();
    fe.appliedLoad(0.0, zero, zero, base);
    fe.setContactLoads(std::span(&l, 1));
    loaded.setZero();
    fe.appliedLoad(0.0, zero, zero, loaded);
    fe.setContactLoads({});
    sum += fe.contactWirePosition(x, fe.staticEquilibrium(loaded - base)).z();
  }
  return sum / samples;
}

PantographCatenaryContact::PantographCatenaryContact(std::string name, const PantographContactConfig& config,
                                                     catenary::Catenary& catenary,
                                                     std::vector<pantograph::Pantograph*> pantographs)
    : Coupling(std::move(name), config.interval), config_(config), catenary_(catenary), pantographs_(std::move(pantographs)) {
  if (!(config_.stiffness > 0.0)) throw std::invalid_argument("pantograph contact: stiffness must be > 0");
  std::size_t strips = 0;
  for (const auto* p : pantographs_) {
    forces_.emplace_back(p->model().stripCount(), 0.0);
    lateral_.emplace_back(p->model().stripCount(), 0.0);
    strips += p->model().stripCount();
  }
  loads_.resize(strips);
  catenary_.model().reserveContactLoads(strips);
}

std::vector<const Component*> PantographCatenaryContact::targets() const {
  std::vector<const Component*> t(pantographs_.begin(), pantographs_.end());
  t.push_back(&catenary_);
  return t;
}

double PantographCatenaryContact::penetration(std::size_t p, std::size_t i, double t, double& lateral) const {
  const pantograph::Pantograph& pan = *pantographs_[p];
  const double x = pan.model().stripPosition(i, t);
  const Eigen::Vector3d wire = catenary_.model().contactWirePosition(x, catenary_.displacement());
  // The wire's lateral position (stagger, wind) must stay on the strip: a dewirement is a
  // failure of the run, reported with the pantograph, the time and the offset.
  // The strips' centre is at the base's lateral position: 0 for a fixed base on the track
  // centre line (then this is wire.y() bitwise), the mount's y plus the carbody's lateral motion
  // at the strip for a pantograph on a car (coupling/pantograph_car).
  lateral = wire.y() - pan.model().baseLateral();
  pan.model().checkLateralContact(lateral, t, i);
  return pan.model().stripHeight(i, pan.displacement()) - wire.z();
}

void PantographCatenaryContact::sampleWind(const wind::WindField& wind, double rail_height) {
  wind_ = &wind;
  rail_height_ = rail_height;
}

void PantographCatenaryContact::setAirSpeeds(std::size_t p, double t, const double* z) {
  pantograph::Pantograph& pan = *pantographs_[p];
  const double speed = pan.model().config().speed, dir = speed >= 0.0 ? 1.0 : -1.0;
  const std::size_t n = pan.model().stripCount();
  for (std::size_t i = 0; i < n; ++i) {
    // The air's velocity relative to the strip, along −(running direction): a head wind (air
    // moving against the travel, air.x < 0 for a pantograph running along +x) adds to the speed.
    const wind::AirVelocity a = wind_->velocity(t, pan.model().stripPosition(i, t), rail_height_ + z[i]);
    air_[i] = dir * (speed - a.x);
  }
  pan.setAirSpeed(std::span<const double>(air_.data(), n));
}

void PantographCatenaryContact::exchange(double t) {
  std::size_t k = 0;
  for (std::size_t p = 0; p < pantographs_.size(); ++p) {
    pantograph::Pantograph& pan = *pantographs_[p];
    if (wind_) {
      std::array<double, pantograph::PantographModel::kMaxStrips> z{};
      for (std::size_t i = 0; i < pan.model().stripCount(); ++i) z[i] = pan.model().stripHeight(i, pan.displacement());
      setAirSpeeds(p, t, z.data());
    }
    for (std::size_t i = 0; i < forces_[p].size(); ++i, ++k) {
      const double f = config_.stiffness * std::max(0.0, penetration(p, i, t, lateral_[p][i]));
      forces_[p][i] = f;
      // Friction on the wire points along the strip's travel relative to the wire (the wire's
      // own axial velocity is negligible against the running speed).
      const double dir = pan.model().config().speed >= 0.0 ? 1.0 : -1.0;
      loads_[k].x_ref = pan.model().stripPosition(i, t);
      loads_[k].t_ref = t;
      loads_[k].speed = pan.model().config().speed;
      loads_[k].force = Eigen::Vector3d(dir * config_.friction * f, 0.0, f);
    }
    pan.setContactForces(forces_[p]);
    pan.setContactLateral(lateral_[p]);
  }
  catenary_.setContactLoads(loads_);
}

void PantographCatenaryContact::seatPantographs(double t0) {
  for (std::size_t p = 0; p < pantographs_.size(); ++p) {
    pantograph::Pantograph& pan = *pantographs_[p];
    const auto& model = pan.model();
    pantograph::StaticEquilibrium eq;
    const Vector& q_cat = catenary_.staticState();
    if (wind_) {
      // Seated, the strips are at the wire: its static height is where they sample the air.
      std::array<double, pantograph::PantographModel::kMaxStrips> z{};
      for (std::size_t i = 0; i < model.stripCount(); ++i) z[i] = catenary_.model().contactWirePosition(model.stripPosition(i, t0), q_cat).z();
      setAirSpeeds(p, t0, z.data());
    }
    seatedStrips(model, [&](std::size_t i) { return catenary_.model().contactWirePosition(model.stripPosition(i, t0), q_cat).z(); },
                 config_.stiffness, eq);
    pan.setInitialState(eq.q, Vector::Zero(model.dofCount()));
    for (double& f : eq.contact_forces) f = std::max(0.0, f);
    forces_[p] = eq.contact_forces;
    pan.setContactForces(forces_[p]);
  }
}

}  // namespace hstsim::coupling
