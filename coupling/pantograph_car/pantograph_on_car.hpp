#pragma once
// Pantographs on the car roofs (issue 15): each pantograph whose configuration names a car
// (`pantographs[].car`, `mount`) stands on that car's carbody at its mount point. A staggered
// exchange, like the other couplings: at the start of every exchange interval the coupling reads
// the carbody's state and the pantograph's, and
//  - hands the pantograph its base motion, held over the step: the vertical displacement and
//    velocity of the carbody point at the mount, z + φ·P_y − θ·P_x (P the mount from the
//    carbody's CoG, carbody axes; small rotations, as the car model's own attachments), plus the
//    flexible carbody's elastic displacement there when the car type's modal file has a point at
//    the mount; and the strips' lateral position from the track centre line, mount y + the
//    carbody's lateral motion at the strips' height, y + ψ·P_x − φ·P_s,z (the pantograph is
//    rigid laterally: it rolls with the carbody, so the roll arm is the strip's height above the
//    carbody's CoG), plus the elastic lateral displacement and torsion at the mount point. The
//    contact coupling takes the wire's position on the strip as wire y − this (the dewirement
//    check);
//  - hands the carbody the base reaction at the mount, held over the step: −F_b ẑ with
//    F_b = F0 + k(z_b − z_low) + c(ż_b − ż_low) the force of the base on the pantograph's lowest
//    stage at the same instant (PantographModel::baseForce), its moment P × (−F_b ẑ) about the
//    CoG, and on a flexible carbody the generalised forces −F_b Φ_k,z(mount) — vehicle::Car's
//    attached loads (this coupling's own slot, "pantograph_base": other couplings — the
//    aerodynamic loads — write theirs), which add to the train's car-end loads.
// The pantograph model is vertical only: the contact friction and any aerodynamic drag are not
// passed to the roof. The strips' chainage is the car's (x0 + speed·t, case_config.hpp sets
// them): the carbody's own longitudinal displacement (mm to cm in a train) is left out of the
// contact point's position. Kinematics one way, reactions back: the pantograph's ≈ 22 kg against
// the ≈ 41 t carbody keeps the exchange far from any stability limit
// (shared/reference/coupled_system.md §1).
#include <string>
#include <vector>

#include "hstsim/core/cosim.hpp"
#include "hstsim/core/schema.hpp"
#include "subsystems/pantograph/pantograph.hpp"
#include "subsystems/vehicle/car.hpp"

namespace hstsim::coupling {

struct PantographBaseConfig {
  int interval = 1;  // macro steps between exchanges

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("interval", interval, {"-", "Exchange the base motion and the base reaction every this many macro steps"}, s::between(1, 100000));
  }
};

class PantographsOnCars final : public Coupling {
 public:
  // pantographs: every pantograph of the case (those without a car are left alone); cars: the
  // cars by index (the pantographs' `car`); cars_component: the component that advances them
  // (vehicle or multibody train), a target so that under Gauss–Seidel the exchange runs before
  // the cars advance. Throws InputError when a car index does not exist or a flexible carbody
  // has no modal point at a mount (the case check reports both with file:line:column first).
  PantographsOnCars(std::string name, int interval, const Component& cars_component, std::vector<vehicle::Car*> cars,
                    const std::vector<pantograph::Pantograph*>& pantographs);

  void exchange(double t) override;
  std::vector<const Component*> targets() const override;
  std::vector<const Component*> sources() const override { return targets(); }  // the carbodies and the bases

  std::size_t mountCount() const { return mounts_.size(); }
  // Mount i (in the order of the pantographs list): its pantograph, its car, the mount point
  // from the carbody's CoG (carbody axes), the point of the flexible carbody (−1: rigid).
  const pantograph::Pantograph& pantograph(std::size_t i) const { return *mounts_[i].pantograph; }
  const vehicle::Car& car(std::size_t i) const { return *mounts_[i].car; }
  const vehicle::Vec3& arm(std::size_t i) const { return mounts_[i].arm; }
  int flexiblePoint(std::size_t i) const { return mounts_[i].flex_point; }
  // The base force F_b of the latest exchange (N, on the pantograph, up); the carbody got −F_b.
  double baseForce(std::size_t i) const { return mounts_[i].force; }

 private:
  struct Mount {
    pantograph::Pantograph* pantograph = nullptr;
    vehicle::Car* car = nullptr;
    int carbody = 0;                 // body index
    vehicle::Vec3 arm{};             // mount from the carbody's CoG, carbody axes, m
    double strip_arm = 0;            // strips' reference height above the carbody's CoG, m
    double mount_y = 0;              // m
    int flex_point = -1;
    double force = 0;                // N
    int slot = -1;                   // the car's attached-load slot of this coupling
  };
  const Component& cars_component_;
  std::vector<const Component*> targets_;
  std::vector<Mount> mounts_;
  std::vector<vehicle::Car*> loaded_;  // the cars carrying at least one pantograph (each once)
  std::vector<int> loaded_slots_;      // their attached-load slots
};

}  // namespace hstsim::coupling
