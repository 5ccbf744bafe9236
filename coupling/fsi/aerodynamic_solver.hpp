#pragma once
// The fluid side of a partitioned fluid–structure co-simulation (issue 16; docs/fsi.md is the
// adapter's contract). Shaped like preCICE's participant API (shared/reference/environment.md
// §4, aerodynamics.md §9): a rigid-body "mesh" of one vertex per car; the structure writes the
// vertex motion, the fluid advances over a coupling window and returns the generalised loads at
// the window's end; the fluid's state is saved and restored for implicit iterations and
// checkpoints.
//
// Data per vertex (SI, track frame of the car: x along the direction of travel, y towards the
// lee side, z up; aerodynamics.md §0):
//   motion (kMotionSize = 12): displacement of the aerodynamic reference point R from its
//     nominal position (x, y, z, m), the body's small rotations (roll φ, pitch θ, yaw ψ, rad),
//     then their rates (m/s, rad/s);
//   loads (kLoadSize = 6): Fx, Fy, Fz (N) and Mx, My, Mz about R (N·m), in the track frame.
// R is the moment reference point of aerodynamics.md §2 (track centre line, top of rail, car
// middle) unless the structure side says otherwise.
#include <string>

#include "hstsim/core/linalg.hpp"
#include "hstsim/core/state_archive.hpp"

namespace hstsim::coupling::fsi {

inline constexpr Index kMotionSize = 12;
inline constexpr Index kLoadSize = 6;

class AerodynamicSolver {
 public:
  virtual ~AerodynamicSolver() = default;

  virtual Index vertexCount() const = 0;
  // Once, at t0, with the structure's initial motion (kMotionSize per vertex): the loads at t0
  // (kLoadSize per vertex) into `loads` (sized by the caller).
  virtual void initialize(double t0, const Vector& motion, Vector& loads) = 0;
  // Advances the fluid from t to t + dt (one coupling window) given the structure's motion at
  // the window's start and end (a solver that needs the motion inside the window interpolates:
  // linear in the velocities, cubic Hermite in the displacements), and writes the loads at
  // t + dt. In implicit coupling the same window is advanced several times, each time after
  // loadState() of the state saved at t: the result must depend only on that state and the
  // arguments. No allocation, no file I/O (called every window).
  virtual void advance(double t, double dt, const Vector& motion_start, const Vector& motion_end, Vector& loads) = 0;

  // Everything needed to continue deterministically, under `prefix` + "/" (checkpoints and the
  // window-start snapshot of implicit iterations).
  virtual void saveState(StateArchive& archive, const std::string& prefix) const = 0;
  virtual void loadState(const StateArchive& archive, const std::string& prefix) = 0;
};

// How the structure uses the load it is handed for a window (what decides which predictor λ is
// second-order accurate, aerodynamics.md §9; docs/validation.md measures it):
//   kHeld: constant over the window (a rectangle rule: vehicle::Car's attached loads);
//   kEndOfStep: the window-end value of a load linear in time from the previous one (a
//     trapezoidal / Newmark update).
enum class LoadApplication { kHeld, kEndOfStep };

// The structure side as the coupling sees it: a Component whose interface motion it reads and
// whose interface loads it writes.
class FsiStructure {
 public:
  virtual ~FsiStructure() = default;
  virtual Index vertexCount() const = 0;
  virtual LoadApplication loadApplication() const = 0;
  // The motion at the component's current time, kMotionSize per vertex.
  virtual void readMotion(Vector& motion) const = 0;
  // The loads (kLoadSize per vertex about each vertex's reference point, track frame) for the
  // coming window, held or end-of-step as loadApplication() says.
  virtual void writeLoads(const Vector& loads) = 0;
};

}  // namespace hstsim::coupling::fsi
