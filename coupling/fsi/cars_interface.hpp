#pragma once
// The vehicle's cars as the structure side of the fluid–structure coupling (issue 16): one
// vertex per car, its carbody as a rigid body (a flexible carbody's modes get no aerodynamic
// load here). Frames (docs/fsi.md): the car's track-following frame, right-handed, x forward,
// y left, z up (subsystems/vehicle/README.md); loads about the aerodynamic reference point R,
// given in car coordinates (default: the car middle on the track centre line at rail-top level,
// aerodynamics.md §2).
//  - motion: R moving rigidly with the carbody, small rotations: u_R = u_G + θ × (R − G),
//    u̇_R = u̇_G + θ̇ × (R − G), the rotations θ = (roll, pitch, yaw) and their rates;
//  - loads: (F, M_R) in the track frame → the carbody's attached load (vehicle::Car::attachedLoad,
//    own axes, about the CoG, held over the macro step: LoadApplication::kHeld), with the moment
//    transfer M_G = M_R + (r_R − r_G) × F (aerodynamics.md §2, r_G displaced with the carbody, R
//    fixed to the car's nominal frame) and the small-rotation projection into body axes
//    F_b = F − θ × F, M_b = M_G − θ × M_G.
// The attached loads are this coupling's alone: a case with pantographs on the cars (which write
// the same attached loads) is refused by the case check.
#include <array>
#include <vector>

#include "coupling/fsi/aerodynamic_solver.hpp"
#include "subsystems/vehicle/car.hpp"

namespace hstsim::coupling::fsi {

class CarsAeroInterface final : public FsiStructure {
 public:
  CarsAeroInterface(std::vector<vehicle::Car*> cars, const std::array<double, 3>& reference_point);
  Index vertexCount() const override { return static_cast<Index>(cars_.size()); }
  LoadApplication loadApplication() const override { return LoadApplication::kHeld; }
  void readMotion(Vector& motion) const override;
  void writeLoads(const Vector& loads) override;

 private:
  struct Item {
    vehicle::Car* car = nullptr;
    int carbody = 0;
    vehicle::Vec3 arm{};  // R − G at rest, car axes, m
    int slot = -1;        // the car's attached-load slot of this interface ("fsi")
  };
  std::vector<Item> items_;
  std::vector<vehicle::Car*> cars_;
};

}  // namespace hstsim::coupling::fsi
