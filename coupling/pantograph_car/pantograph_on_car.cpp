#include "coupling/pantograph_car/pantograph_on_car.hpp"

#include <algorithm>
#include <cmath>

#include "hstsim/core/error.hpp"

namespace hstsim::coupling {

PantographsOnCars::PantographsOnCars(std::string name, int interval, const Component& cars_component, std::vector<vehicle::Car*> cars,
                                     const std::vector<pantograph::Pantograph*>& pantographs)
    : Coupling(std::move(name), interval), cars_component_(cars_component) {
  targets_.push_back(&cars_component_);
  for (pantograph::Pantograph* p : pantographs) {
    const pantograph::PantographConfig& pc = p->model().config();
    if (pc.car < 0) continue;
    if (static_cast<std::size_t>(pc.car) >= cars.size())
      throw InputError(pc.name + ".car: there is no car " + std::to_string(pc.car) + " (the train has " + std::to_string(cars.size()) +
                       (cars.size() == 1 ? " car)" : " cars)"));
    Mount m;
    m.pantograph = p;
    m.car = cars[static_cast<std::size_t>(pc.car)];
    const vehicle::CarDescription& d = m.car->model().description();
    m.carbody = d.carbody;
    const vehicle::CarBody& b = d.bodies[static_cast<std::size_t>(m.carbody)];
    m.arm = {pc.mount.x - b.x0, pc.mount.y, pc.mount.height - b.height};
    m.strip_arm = pc.mount.height + pc.reference_height - b.height;
    m.mount_y = pc.mount.y;
    if (d.flexible) {
      m.flex_point = d.flexible->pointAt(m.arm, d.flexible->tolerance);
      if (m.flex_point < 0)
        throw InputError(pc.name + ".mount: the car's flexible carbody (its modal file) has no point at the mount [" + std::to_string(pc.mount.x) +
                         ", " + std::to_string(pc.mount.y) + ", " + std::to_string(pc.mount.height) +
                         "] m (car coordinates): add one, so that the base follows the carbody's elastic motion there");
    }
    m.slot = m.car->attachedSlot("pantograph_base");
    mounts_.push_back(m);
    targets_.push_back(p);
    if (std::find(loaded_.begin(), loaded_.end(), m.car) == loaded_.end()) loaded_.push_back(m.car), loaded_slots_.push_back(m.slot);
    // At rest the strips stand over the mount: the first contact exchange sees it.
    p->setBaseLateral(m.mount_y);
  }
  if (mounts_.empty()) throw std::invalid_argument("coupling '" + this->name() + "': no pantograph stands on a car");
  for (std::size_t i = 0; i < loaded_.size(); ++i) {
    for (auto& l : loaded_[i]->attachedLoad(loaded_slots_[i])) l.fill(0.0);
    for (double& l : loaded_[i]->attachedModalLoad(loaded_slots_[i])) l = 0.0;
  }
}

std::vector<const Component*> PantographsOnCars::targets() const { return targets_; }

void PantographsOnCars::exchange(double) {
  for (std::size_t i = 0; i < loaded_.size(); ++i) {
    for (auto& l : loaded_[i]->attachedLoad(loaded_slots_[i])) l.fill(0.0);
    for (double& l : loaded_[i]->attachedModalLoad(loaded_slots_[i])) l = 0.0;
  }
  for (Mount& m : mounts_) {
    const vehicle::Car& car = *m.car;
    const std::size_t i = 6 * static_cast<std::size_t>(m.carbody);
    const Vector& q = car.q();
    const Vector& v = car.v();
    const double* qb = q.data() + i;
    const double* vb = v.data() + i;
    const vehicle::Vec3& P = m.arm;
    // Carbody point at the mount (rigid part), small rotations (φ, θ, ψ) = (q3, q4, q5).
    double z = qb[2] + qb[3] * P[1] - qb[4] * P[0];
    double zdot = vb[2] + vb[3] * P[1] - vb[4] * P[0];
    double y = m.mount_y + qb[1] + qb[5] * P[0] - qb[3] * m.strip_arm;
    const vehicle::FlexibleCarbody* flex = car.model().description().flexible ? &*car.model().description().flexible : nullptr;
    const int nb = car.model().bodyCount(), nm = car.model().modeCount();
    if (flex && m.flex_point >= 0) {
      const double* eta = q.data() + 6 * nb;
      const double* deta = v.data() + 6 * nb;
      const vehicle::Vec3 u = flex->elastic(m.flex_point, eta), du = flex->elastic(m.flex_point, deta);
      z += u[2];
      zdot += du[2];
      y += u[1];
      // The point's elastic roll (torsion) carries the strips above it sideways.
      if (flex->has_rotation[static_cast<std::size_t>(m.flex_point)]) {
        double roll = 0;
        for (int k = 0; k < nm; ++k) roll += flex->rotation[static_cast<std::size_t>(m.flex_point * nm + k)][0] * eta[k];
        y -= roll * (m.strip_arm - P[2]);
      }
    }
    pantograph::Pantograph& pan = *m.pantograph;
    pan.setBaseMotion(z, zdot);
    pan.setBaseLateral(y);
    // The reaction at the same instant, from the base motion just set.
    m.force = pan.model().baseForce(pan.displacement(), pan.velocity());
    const double fz = -m.force;
    vehicle::BodyLoad& l = m.car->attachedLoad(m.slot)[static_cast<std::size_t>(m.carbody)];
    l[2] += fz;
    l[3] += P[1] * fz;   // (P × f)_x = P_y f_z
    l[4] -= P[0] * fz;   // (P × f)_y = −P_x f_z
    if (flex && m.flex_point >= 0) {
      const std::span<double> modal = m.car->attachedModalLoad(m.slot);
      for (int k = 0; k < nm; ++k) modal[static_cast<std::size_t>(k)] += flex->displacement[static_cast<std::size_t>(m.flex_point * nm + k)][2] * fz;
    }
  }
}

}  // namespace hstsim::coupling
