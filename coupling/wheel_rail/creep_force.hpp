#pragma once
// Creep-force models of wheel–rail contact behind one interface, selected by CreepModel.
// Sign convention of Kalker's linear theory throughout: forces on the wheel oppose the creepage.
#include "coupling/wheel_rail/fastsim.hpp"
#include "coupling/wheel_rail/hertz.hpp"
#include "coupling/wheel_rail/kalker.hpp"

namespace hstsim::wheel_rail {

enum class CreepModel {
  KalkerLinear,       // linear theory, then capped at |F| = μN (scaled along with Mz)
  VermeulenJohnson,   // ξ, η only (the theory has no spin; Mz = 0); cubic saturation
  ShenHedrickElkins,  // Kalker linear with spin, cubic saturation of |F|, Fx, Fy, Mz scaled
  Polach,             // Polach 2005 with k_A, k_S and falling friction, spin as Polach 1999 (lateral force); Mz = 0
  Fastsim,            // Kalker's simplified theory, see fastsim.hpp
};

// Polach (2005) parameters. μ = μ0[(1 − A) e^(−B w) + A], w = slip velocity, m/s. The member
// defaults are Polach's 1999 model: no reduction (k_A = k_S = 1) and constant μ = 0.3.
// Required: 0 ≤ k_S ≤ k_A ≤ 1 (then |F| ≤ μN, see creep_force.cpp), μ0 ≥ 0, 0 ≤ A ≤ 1, B ≥ 0.
struct PolachParameters {
  double k_A = 1.0;  // reduction of the initial slope in the adhesion area
  double k_S = 1.0;  // reduction in the slip area
  double mu0 = 0.3;  // maximum friction coefficient (at zero slip velocity)
  double A = 1.0;    // μ∞/μ0
  double B = 0.0;    // exponential decrease rate, s/m
  static PolachParameters dry() { return {1.00, 0.40, 0.55, 0.40, 0.60}; }  // Polach 2005, dry rail
  static PolachParameters wet() { return {0.30, 0.10, 0.30, 0.40, 0.20}; }  // Polach 2005, wet rail
  void validate() const;  // throws std::invalid_argument
};

double polachFriction(const PolachParameters& p, double slip_velocity);  // μ(w), w in m/s

class CreepForceModel {
 public:
  explicit CreepForceModel(CreepModel model, const Material& material = {},
                           const PolachParameters& polach = PolachParameters::dry(),
                           const FastsimOptions& fastsim = {});

  // patch: a, b, N (e.g. from HertzContact). friction: μ ≥ 0 for every model but Polach, which
  // takes μ from its parameters (μ0 and the falling law) and ignores it. speed: rolling speed
  // V ≥ 0, m/s, only used by Polach for the slip velocity w = V·s_C (s_C: creepage including spin).
  // Throws std::invalid_argument for N < 0, μ < 0, V < 0 or non-finite creepage; allocates nothing.
  // friction_scale multiplies the friction of every model (Polach: its μ(w)), for a
  // low-adhesion stretch of rail.
  CreepForce evaluate(const ContactPatch& patch, const Creepage& creepage, double friction,
                      double speed = 0.0, double friction_scale = 1.0) const;
  CreepModel model() const { return model_; }

 private:
  CreepModel model_;
  Material material_;
  PolachParameters polach_;
  wheel_rail::Fastsim fastsim_;
};

}  // namespace hstsim::wheel_rail
