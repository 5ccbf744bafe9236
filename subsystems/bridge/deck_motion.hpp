#pragma once
// The viaduct deck as something other models stand on and sample (the catenary's masts, the
// strip–wire output of coupling/catenary_deck): the moving-load `Viaduct` and the girders inside
// a track's `track::TrackStructure` both implement it, so a coupling reads either deck the same
// way. Queries read the source's newest state (its own time); none allocates.
#include "subsystems/bridge/viaduct_config.hpp"
#include "subsystems/ground_motion/ground_motion.hpp"

#include <optional>

#include <Eigen/Core>

namespace hstsim::bridge {

struct DeckMotion {
  Eigen::Vector3d displacement = Eigen::Vector3d::Zero();  // of the girder axis, m
  double roll = 0;                                          // rotation about x, rad
  double pitch = 0;                                         // rotation about y (−∂u_z/∂x), rad
};

// Earthquake excitation at the supports (environment.md §1).
//  absolute: the ground DOFs (pier bases, the ground side of the abutment bearings and of
//            rigid-pier or spring-pier supports, rigidly fixed girder ends) get the prescribed
//            ground displacement u_g(t − (x − x_ref)/c_app) in the excited direction(s); the
//            free DOFs are absolute and carry the load −K_fg u_g − C_fg u̇_g − M_fg ü_g
//            (M_fg: the consistent mass of the elements touching the ground). C_fg is the
//            coupling block of the same damping as the free DOFs: Rayleigh αM + βK on the
//            full (free + ground) matrices plus the bearing dashpots; modal damping has no
//            ground coupling. The mass-proportional part αM therefore damps ABSOLUTE velocity:
//            under rigid ground translation it adds the force −α(M_ff r + M_fg 1) u̇_g that the
//            relative formulation does not have (environment.md notes the difference); the
//            stiffness-proportional part and the dashpots act on deformation only.
//  relative: uniform excitation only. q are displacements relative to the rigidly moving
//            ground, f = −(M_ff r + M_fg 1) a_g(t) with r the rigid translation influence
//            vector (1 on the lateral / vertical DOFs); damping acts on relative velocity.
// deckMotion(x, q, t) gives the absolute motion in both formulations.
struct GroundExcitation {
  std::optional<ground_motion::GroundMotion> lateral, vertical;
  EarthquakeFormulation formulation = EarthquakeFormulation::kAbsolute;
};

class DeckMotionSource {
 public:
  virtual ~DeckMotionSource() = default;
  // The configured viaduct (all of its spans, whatever part of it a model holds).
  virtual const ViaductConfig& deckConfig() const = 0;
  // The time of the newest state.
  virtual double deckTime() const = 0;
  // Absolute motion of the girder axis (translation, roll, pitch) at chainage x on the
  // configured deck at deckTime(), or its time derivative of order `derivative` (0, 1, 2);
  // ground motion included (both earthquake formulations).
  virtual DeckMotion deckMotionAt(double x, int derivative) const = 0;
  // The earthquake at the supports (nullptr: the ground is at rest).
  virtual const GroundExcitation* deckGroundExcitation() const = 0;

  // The configured deck's extent [start, start + Σ spans].
  double configuredDeckStart() const { return deckConfig().start; }
  double configuredDeckEnd() const {
    double x = deckConfig().start;
    for (double s : deckConfig().spans) x += s;
    return x;
  }
  bool onConfiguredDeck(double x) const { return x >= configuredDeckStart() && x <= configuredDeckEnd(); }
  // The ground's rigid motion at chainage x at deckTime() (order `derivative`; wave passage
  // included): lateral and vertical translation, no rotation; zero without an earthquake.
  DeckMotion groundMotionAt(double x, int derivative) const;
};

}  // namespace hstsim::bridge
