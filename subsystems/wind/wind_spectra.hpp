#pragma once
// Spectra, coherence and aerodynamic admittance of turbulent wind (aerodynamics.md §5).
// One-sided PSDs in (m/s)²/Hz of frequency f (Hz) at a point with mean speed U (m/s),
// standard deviation σ (m/s) and integral length scale L (m) of that component.
#include <span>
#include <vector>

#include "subsystems/wind/wind_config.hpp"

namespace hstsim::wind {

enum WindComponent : int { kAlongWind = 0, kAcrossWind = 1, kVertical = 2 };

// Kaimal, IEC 61400-1: S(f) = 4σ²(L/U)/(1 + 6fL/U)^(5/3) for every component (with that
// component's σ and L). ∫₀^∞ S df = σ² exactly.
double kaimalPsd(double f, double sigma, double length_scale, double mean_speed);

// von Kármán (aerodynamics.md §5 table): f_L = fL/U,
//   u:    fS/σ² = 4f_L/(1 + 70.8f_L²)^(5/6)
//   v, w: fS/σ² = 4f_L(1 + 755.2f_L²)/(1 + 283.2f_L²)^(11/6)
// Both integrate to 0.9998596·σ² over [0, ∞) (the constants 70.8, 755.2, 283.2 are rounded).
double vonKarmanPsdU(double f, double sigma, double length_scale, double mean_speed);
double vonKarmanPsdVW(double f, double sigma, double length_scale, double mean_speed);

double turbulencePsd(TurbulenceSpectrum spectrum, WindComponent component, double f, double sigma, double length_scale,
                     double mean_speed);

// Length scale of component v or w from the u scale, as each spectrum's standard writes it:
// Kaimal IEC L_v = L_u·2.7/8.1, L_w = L_u·0.66/8.1; von Kármán (isotropic) L_v = L_w = L_u/2.
double componentLengthScale(TurbulenceSpectrum spectrum, WindComponent component, double length_scale_u);

// Davenport co-coherence exp(−f·(C Δ)/U): `decayed_separation` = √((C_yΔy)² + (C_zΔz)²) (m).
double davenportCoherence(double f, double decayed_separation, double mean_speed);

// Aerodynamic admittance |χ(f)|² (aerodynamics.md §5):
//   Liepmann:          1/(1 + 2π² f B/U), B a characteristic width (m);
//   first-order lag:   1/(1 + (2π f τ)²), τ a time constant (s), e.g. L_car/U_rel.
double liepmannAdmittance2(double f, double width, double mean_speed);
double firstOrderAdmittance2(double f, double time_constant);

enum class Admittance { kLiepmann, kFirstOrder };
struct AdmittanceConfig {
  Admittance model = Admittance::kLiepmann;
  double width = 0.0;          // m, Liepmann B
  double mean_speed = 0.0;     // m/s, Liepmann U
  double time_constant = 0.0;  // s, first-order τ
  double operator()(double f) const {
    return model == Admittance::kLiepmann ? liepmannAdmittance2(f, width, mean_speed) : firstOrderAdmittance2(f, time_constant);
  }
};

// Filters a uniformly sampled wind history (sample step dt) by the admittance: the Fourier
// amplitudes of the fluctuation about the mean are multiplied by |χ(f)| = √χ², the mean
// (f = 0) passes with χ(0) = 1; zero phase (χ taken real), the record treated as periodic.
// Start-up / post-processing use (allocates).
std::vector<double> applyAdmittance(std::span<const double> x, double dt, const AdmittanceConfig& chi);

}  // namespace hstsim::wind
