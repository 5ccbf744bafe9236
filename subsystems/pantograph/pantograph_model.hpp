#pragma once
// Lumped-mass pantograph as a SecondOrderSystem: the immutable matrices plus the inputs a
// coupling sets (contact forces on the strips, base motion). The state lives in the
// component (pantograph.hpp).
//
// DOFs (z up, m; pitch in rad, positive = front strip attachment up):
//   two_mass, three_mass: 0 = head, 1.. = frames from the top down (stage order).
//   four_mass: 0 = head z, 1 = head pitch, 2 = upper frame, 3 = lower frame,
//              4 = front strip (at +spacing/2 ahead of the head centre), 5 = rear strip.
// The contact bodies ("strips") are the two collector strips for four_mass and the head for
// the two- and three-mass models (one strip).
//
// Loads: static uplift F0 on the lowest stage; base motion through the lowest stage's spring
// and damper, k·z_b + c·ż_b; aerodynamic uplift F_aero(speed) on each strip; the contact
// force F_c,i on strip i, positive when the wire presses down on the strip (compression).
#include <array>
#include <span>
#include <string>
#include <vector>

#include "hstsim/core/linalg.hpp"
#include "hstsim/core/structural_integrator.hpp"
#include "subsystems/pantograph/pantograph_config.hpp"

namespace hstsim::pantograph {

// Throws InputError naming every bad key as "<key_path>.stages[1].mass: must be > 0, got -2":
// the schema's own rules (schema::validate), for configurations built in code.
void validate(const PantographConfig& config, const std::string& key_path = "pantograph");

enum class Clamp {
  kFree,           // nothing held: the pantograph on its base alone
  kHeadClamped,    // head held (two/three-mass: the head DOF; four_mass: head z and pitch)
  kContactClamped  // the contact bodies held (four_mass: both strips; else the head)
};

struct StaticEquilibrium {
  Vector q;                            // displacements of every DOF
  std::vector<double> contact_forces;  // N, per strip, compression positive
};

class PantographModel final : public SecondOrderSystem {
 public:
  static constexpr std::size_t kMaxStrips = 2;

  // Validates (validate(config)) and assembles.
  explicit PantographModel(const PantographConfig& config);

  const SparseMatrix& mass() const override { return M_; }
  const SparseMatrix& damping() const override { return C_; }
  const SparseMatrix& stiffness() const override { return K_; }
  void appliedLoad(double t, VectorCRef q, VectorCRef v, Vector& f) const override;

  // Inputs, held constant over a step. Contact forces: one per strip, compression positive;
  // throws std::invalid_argument on a size mismatch. No allocation.
  void setContactForces(std::span<const double> forces);
  // Base (car roof) vertical displacement and velocity; enters as k·z_b + c·ż_b on the lowest stage.
  void setBaseMotion(double z, double zdot) {
    base_z_ = z;
    base_zdot_ = zdot;
  }
  std::span<const double> contactForces() const { return std::span<const double>(contact_.data(), strips_); }
  // Lateral position of the contact wire on each strip, from the strip centre (m, +y), as set
  // by the coupling with the forces: recorded, checked against strip_half_width. No allocation.
  void setContactLateral(std::span<const double> y);
  std::span<const double> contactLateral() const { return std::span<const double>(lateral_.data(), strips_); }
  double baseDisplacement() const { return base_z_; }
  double baseVelocity() const { return base_zdot_; }
  // Lateral position of the strips' centre from the track centre line (m, +y left), held over a
  // step: 0 for a fixed base; on a car the mount's y plus the carbody's lateral motion at the
  // strip (coupling/pantograph_car). The wire's position on a strip is its y minus this.
  void setBaseLateral(double y) { base_y_ = y; }
  double baseLateral() const { return base_y_; }
  // Vertical force of the base on the lowest stage (N, up positive) at (q, v) with the current
  // base motion: static uplift (the raising mechanism pushes against the base) plus the lowest
  // stage's spring and damper, F0 + k·(z_b − z_low) + c·(ż_b − ż_low). The base receives −this.
  double baseForce(VectorCRef q, VectorCRef v) const {
    return config_.static_uplift + k_base_ * (base_z_ - q(lowest_dof_)) + c_base_ * (base_zdot_ - v(lowest_dof_));
  }

  const PantographConfig& config() const { return config_; }
  const std::string& name() const { return config_.name; }
  Index dofCount() const { return M_.rows(); }
  std::size_t stripCount() const { return strips_; }
  Index headDof() const { return 0; }
  Index pitchDof() const { return config_.model == PantographType::kFourMass ? 1 : -1; }
  Index stageDof(std::size_t stage) const;  // stage 0 = head
  Index stripDof(std::size_t strip) const;
  double stripDisplacement(std::size_t strip, VectorCRef q) const { return q(stripDof(strip)); }
  double stripVelocity(std::size_t strip, VectorCRef v) const { return v(stripDof(strip)); }
  // Strip top above the rail: base_height + reference_height + strip displacement.
  double stripHeight(std::size_t strip, VectorCRef q) const;
  // Chainage of strip i at time t: x0 + speed·t (+ spacing/2 for the front, − for the rear strip).
  double position(double t) const { return config_.x0 + config_.speed * t; }
  double stripPosition(std::size_t strip, double t) const;
  // Aerodynamic uplift on strip i, N (the head's for two/three-mass): F_aero(v) with v the air
  // speed along the running direction at the strip (setAirSpeed) or, until one is set, the
  // configured speed (still air).
  double aeroUplift(std::size_t strip) const;
  // The air speed along the pantograph's running direction at each strip, m/s, held over a macro
  // step: the running speed plus the along-track head-wind component of the case's wind at the
  // strip (coupling/pantograph_catenary samples it). The F(v) curve of EN 50367 / EN 50318 is for
  // still air, so the along-track relative speed is its consistent argument; a crosswind's lateral
  // component does not enter it.
  void setAirSpeed(std::span<const double> v);
  bool hasAirSpeed() const { return has_air_speed_; }
  std::span<const double> airSpeed() const { return std::span<const double>(air_speed_.data(), strips_); }

  // Lateral position of the contact point relative to the strip centre, m. True when within
  // ±strip_half_width; checkLateralContact throws SolverError (naming the pantograph, time,
  // offset and half-width; flag −1) when the contact wire is off the strip.
  bool lateralContactInside(double lateral_offset) const;
  // The message names the strip's chainage at t and, for a pantograph on a car, the car.
  void checkLateralContact(double lateral_offset, double t, std::size_t strip = 0) const;

  // Natural frequencies in Hz, ascending: generalised eigenvalues of (K, M) with the DOFs of
  // `clamp` removed (dense; the model has at most 6 DOFs). Zero-stiffness chains give 0 Hz.
  Vector naturalFrequencies(Clamp clamp = Clamp::kFree) const;
  // Mass-normalised mode shapes of the free pantograph (columns, ascending frequency).
  Matrix modeShapes() const;

  // Static equilibrium with each strip held at the given displacement (a rigid contact) under
  // static + aerodynamic uplift and the current base displacement: q and the contact forces
  // (compression positive) that hold the strips. Their sum is F0 + Σ F_aero − k_low·(z_low − z_b).
  StaticEquilibrium staticEquilibrium(std::span<const double> strip_displacements) const;

 private:
  void assemble();
  std::vector<Index> dofsFor(Clamp clamp) const;

  PantographConfig config_;
  std::size_t strips_ = 1;
  Index lowest_dof_ = 0;
  double k_base_ = 0, c_base_ = 0;  // lowest stage's spring/damper to the base
  SparseMatrix M_, C_, K_;
  std::array<double, kMaxStrips> contact_{};
  std::array<double, kMaxStrips> lateral_{};
  std::array<double, kMaxStrips> air_speed_{};
  bool has_air_speed_ = false;
  double base_z_ = 0, base_zdot_ = 0, base_y_ = 0;
};

}  // namespace hstsim::pantograph
