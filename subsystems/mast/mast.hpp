#pragma once
// Catenary masts as cantilevers on a moving base (issue 15).
//
// Each mast bends in two directions (0: along the track, x; 1: across it, y), each by one
// assumed mode φ(s) = (3ξ² − ξ³)/2, ξ = s/H, the static deflection shape under a tip load
// (Rayleigh). With the top mass M_t the generalised quantities are
//   K* = ∫EI φ''² ds = 3EI/H³,       M* = (33/140) m H + M_t,
//   L_u = ∫m φ ds + M_t = (3/8) m H + M_t,    L_θ = ∫m s φ ds + M_t H = (11/40) m H² + M_t H,
// C* = 2ζ√(K* M*), and the absolute displacement at height s is
//   w(s, t) = u_b(t) + s·θ_b(t) + φ(s)·z(t),
//   M* z̈ + C* ż + K* z = −L_u ü_b − L_θ θ̈_b
// (u_b the base translation, θ_b its tilt in that plane: a deck pitch for x, minus the deck roll
// for y). The Rayleigh frequency of the bare uniform cantilever is √(140/11)/1.8751² = 1.5 %
// above Euler–Bernoulli's (tested); `frequency_*` > 0 sets ω_n directly (K* = ω_n² M*).
// Vertically the mast is rigid (its axial frequency is hundreds of Hz): the top moves with the
// base.
//
// Base-excitation transfer of the top (steady state, r = ω/ω_n):
//   translation: w(H)/u_b = 1 + Γ_u r²/(1 − r² + 2iζr),     Γ_u = L_u/M*
//   rotation:    w(H)/θ_b = H + Γ_θ r²/(1 − r² + 2iζr),     Γ_θ = L_θ/M* (m)
//
// Integration (a choice): over a macro step [t, t+h] the base accelerations are held at their
// sampled values and each mode is advanced by the exact solution of the damped oscillator
// under that constant load (a 2×2 propagator computed once per step size). It is unconditionally
// stable and exact for a staircase input; for a harmonic base motion the staircase is the
// harmonic delayed by h/2 with the amplitude sinc(ωh/2), so the magnitude of the transfer is
// reproduced to (ωh)²/24 (the validation's tolerance rests on that).
#include <array>
#include <complex>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hstsim/core/cosim.hpp"
#include "subsystems/mast/mast_config.hpp"

namespace hstsim::mast {

// Absolute motion of a mast's base: translation of the foot (x, y, z) and the tilt of the mast's
// axis (0: ∂x/∂s, the deck pitch; 1: ∂y/∂s, minus the deck roll), with rates.
struct MastBase {
  Eigen::Vector3d u = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero(), a = Eigen::Vector3d::Zero();
  Eigen::Vector2d tilt = Eigen::Vector2d::Zero(), tilt_rate = Eigen::Vector2d::Zero(), tilt_acc = Eigen::Vector2d::Zero();
};

// One bending direction: the generalised single-degree-of-freedom oscillator of the assumed mode.
struct MastMode {
  double mass = 0;                       // M*, kg
  double stiffness = 0;                  // K*, N/m
  double damping_ratio = 0;              // ζ
  double participation_translation = 0;  // Γ_u = L_u / M*
  double participation_rotation = 0;     // Γ_θ = L_θ / M*, m

  double omega() const;      // ω_n, rad/s
  double frequency() const;  // Hz
  // Steady-state top (s = H) displacement per unit base translation / base tilt (complex).
  std::complex<double> translationTransfer(double omega_excitation) const;
  std::complex<double> rotationTransfer(double omega_excitation, double height) const;
};

// `direction` 0: bending along the track (EI_longitudinal), 1: across it (EI_lateral).
MastMode mastMode(const MastConfig& config, int direction);
// φ(s) of the assumed mode at height s (φ(H) = 1).
double mastModeShape(const MastConfig& config, double s);

// Exact propagator of z̈ + 2ζω_n ż + ω_n² z = b (b constant) over a step h.
struct ModePropagator {
  double h = -1;
  double p11 = 1, p12 = 0, p21 = 0, p22 = 1;  // homogeneous part
  double inv_omega2 = 0;                      // 1/ω_n²: the static response to b
  void build(const MastMode& m, double h);
  void step(double& z, double& zd, double b) const;
};

class Masts final : public Component {
 public:
  // One mast at each chainage (the catenary's supports).
  Masts(std::string name, const MastConfig& config, std::vector<double> chainages);

  const MastConfig& config() const { return config_; }
  std::size_t count() const { return chainages_.size(); }
  double chainage(std::size_t i) const { return chainages_[i]; }
  const MastMode& mode(int direction) const { return modes_[static_cast<std::size_t>(direction)]; }

  // Input: the base motion of every mast (held over the macro step).
  void setBaseMotion(std::span<const MastBase> bases);
  const MastBase& base(std::size_t i) const { return bases_[i]; }
  // Absolute displacement and velocity (x, y, z) of mast i at the attachment height: the
  // support point of the messenger and the steady arm.
  Eigen::Vector3d supportDisplacement(std::size_t i) const;
  Eigen::Vector3d supportVelocity(std::size_t i) const;
  // Elastic deflection of the top relative to the base's rigid motion (direction 0 x, 1 y).
  double tipDeflection(std::size_t i, int direction) const { return z_[i][static_cast<std::size_t>(direction)]; }
  double tipDeflectionRate(std::size_t i, int direction) const { return zd_[i][static_cast<std::size_t>(direction)]; }
  // Elastic deflection at height s (φ(s) z).
  double deflectionAt(std::size_t i, int direction, double s) const;

  void initialize(double t0) override;
  void beginSegment(double) override {}
  void advance(double t, double h) override;
  // Series (under name()/, one column per mast): support_longitudinal, support_lateral,
  // support_vertical (absolute displacement of the support point, m), tip_deflection_longitudinal,
  // tip_deflection_lateral (elastic, relative to the base's rigid motion, m), base_lateral,
  // base_vertical (absolute, m), base_roll (deck roll at the base, rad).
  void declareOutputs(OutputRecorder& out) override;
  void recordOutputs(OutputRecorder& out) override;
  void saveState(StateArchive& archive) const override;
  void loadState(const StateArchive& archive) override;

 private:
  MastConfig config_;
  std::vector<double> chainages_;
  std::array<MastMode, 2> modes_;
  std::array<ModePropagator, 2> prop_;
  double phi_attach_ = 1;
  std::vector<MastBase> bases_;
  std::vector<std::array<double, 2>> z_, zd_;
  std::array<int, 8> series_{};
  std::vector<double> row_;
};

}  // namespace hstsim::mast
