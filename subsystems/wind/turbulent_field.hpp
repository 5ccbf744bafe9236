#pragma once
// A seeded turbulent wind field (aerodynamics.md §5), synthesised once at start-up and then
// only evaluated.
//
// Points: chainages s_p = start + p·spacing (p = 0 … P−1, the last at or beyond start + length)
// at every level z_l of `heights`: M = P·levels points. Components u (along the mean wind),
// v (horizontal, 90° counter-clockwise from u seen from above) and w (up), mutually
// independent, each with σ_c(z) = ratio_c·I_u·U(z) and its length scale (wind_spectra.hpp).
// Cross-spectra S_jk(f) = √(S_j(f) S_k(f))·coh_jk(f), coh the Davenport co-coherence with the
// decayed separation √((C_y Δs|sin β|)² + (C_x Δs|cos β|)² + (C_z Δz)²) and Ū the mean of the
// two points' mean speeds; so S = D Coh D with D = diag(√S_j), and one factorisation of the
// coherence matrix per frequency serves u, v and w: H = D·Pᵀ L √Δ from Eigen's pivoted LDLᵀ
// of Coh (clipping round-off negatives of Δ to 0; Coh → all ones as f → 0).
// Synthesis (Shinozuka & Deodatis 1991, single-indexed frequencies f_k = k/T, k = 1 … N/2−1):
//   x_j(t) = Σ_k Σ_m |H_jm(f_k)| √(2Δf) cos(2π f_k t + θ_mk),
// evaluated by one inverse FFT per point and component; θ_mk uniform in [0, 2π) from a 64-bit
// Mersenne twister seeded with `seed`, mapped exactly ((r >> 11)·2⁻⁵³·2π), drawn in the fixed
// order component, frequency, point — so a seed gives the same field bitwise on every machine
// and thread count. Each series is periodic with period T = N·dt (N the power of two ≥
// duration/time_step, dt = duration/N ≤ time_step). Single-indexed frequencies make the field
// ergodic over the ensemble, not sample by sample (Deodatis 1996's double indexing is not
// used): a single seed's sample PSD scatters about the target.
//
// Cost (start-up, once): N/2 pivoted LDLᵀ of M×M (≈ M³/3 flop each) + 3·M² N/2 complex
// multiply-adds + 3M FFTs of N; memory 3·M·N doubles. Measured figures: subsystems/wind/README.md.
//
// Evaluation: linear in the chainage between points (held at the end points outside), linear
// in time (periodic), linear in height between levels (the nearest level outside): a lookup
// and 12 or 24 multiply-adds, no allocation.
#include <cstddef>
#include <vector>

#include "subsystems/wind/wind_config.hpp"
#include "subsystems/wind/wind_spectra.hpp"

namespace hstsim::wind {

class TurbulentField {
 public:
  TurbulentField(const TurbulenceConfig& config, const MeanWindConfig& mean);

  // Fluctuation (u along the mean wind, v across it, w up), m/s, at (t, s, z).
  void at(double t, double s, double z, double out[3]) const;

  std::size_t pointCount() const { return points_; }
  std::size_t levelCount() const { return levels_; }
  std::size_t sampleCount() const { return n_; }
  double spacing() const { return config_.spacing; }
  double start() const { return config_.start; }
  double timeStep() const { return dt_; }
  double period() const { return config_.duration; }
  // The synthesised samples of one component at one point: sampleCount() values at t = n·dt.
  const double* series(int component, std::size_t level, std::size_t point) const {
    return data_.data() + ((static_cast<std::size_t>(component) * levels_ + level) * points_ + point) * n_;
  }
  // Target one-sided PSD of a component at a level, (m/s)²/Hz.
  double targetPsd(int component, std::size_t level, double f) const;
  double sigma(int component, std::size_t level) const { return sigma_[static_cast<std::size_t>(component) * levels_ + level]; }
  double lengthScale(int component, std::size_t level) const { return length_[static_cast<std::size_t>(component) * levels_ + level]; }
  double meanSpeed(std::size_t level) const { return mean_speed_[level]; }
  // Decayed separation √((C_yΔy)² + (C_xΔx)² + (C_zΔz)²) of two points (m).
  double decayedSeparation(double ds, double dz) const;
  double generationSeconds() const { return generation_seconds_; }
  const TurbulenceConfig& config() const { return config_; }

 private:
  TurbulenceConfig config_;
  std::size_t points_ = 0, levels_ = 0, n_ = 0;
  double dt_ = 0, sin_ = 0, cos_ = 0;
  std::vector<double> sigma_, length_, mean_speed_;
  std::vector<double> data_;  // [component][level][point][sample]
  double generation_seconds_ = 0;
};

}  // namespace hstsim::wind
