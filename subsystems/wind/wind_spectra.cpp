#include "subsystems/wind/wind_spectra.hpp"

#include <unsupported/Eigen/FFT>

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

namespace hstsim::wind {

constexpr double kPi = std::numbers::pi;

double kaimalPsd(double f, double sigma, double L, double U) {
  if (!(f >= 0.0)) return 0.0;
  return 4.0 * sigma * sigma * (L / U) / std::pow(1.0 + 6.0 * f * L / U, 5.0 / 3.0);
}

double vonKarmanPsdU(double f, double sigma, double L, double U) {
  if (!(f >= 0.0)) return 0.0;
  const double fl = f * L / U;
  return 4.0 * sigma * sigma * (L / U) / std::pow(1.0 + 70.8 * fl * fl, 5.0 / 6.0);
}

double vonKarmanPsdVW(double f, double sigma, double L, double U) {
  if (!(f >= 0.0)) return 0.0;
  const double fl = f * L / U;
  return 4.0 * sigma * sigma * (L / U) * (1.0 + 755.2 * fl * fl) / std::pow(1.0 + 283.2 * fl * fl, 11.0 / 6.0);
}

double turbulencePsd(TurbulenceSpectrum spectrum, WindComponent c, double f, double sigma, double L, double U) {
  if (spectrum == TurbulenceSpectrum::kKaimal) return kaimalPsd(f, sigma, L, U);
  return c == kAlongWind ? vonKarmanPsdU(f, sigma, L, U) : vonKarmanPsdVW(f, sigma, L, U);
}

double componentLengthScale(TurbulenceSpectrum spectrum, WindComponent c, double Lu) {
  if (c == kAlongWind) return Lu;
  if (spectrum == TurbulenceSpectrum::kKaimal) return Lu * (c == kAcrossWind ? 2.7 : 0.66) / 8.1;
  return 0.5 * Lu;
}

double davenportCoherence(double f, double decayed_separation, double U) { return std::exp(-std::abs(f) * decayed_separation / U); }

double liepmannAdmittance2(double f, double B, double U) { return 1.0 / (1.0 + 2.0 * kPi * kPi * std::abs(f) * B / U); }

double firstOrderAdmittance2(double f, double tau) {
  const double x = 2.0 * kPi * f * tau;
  return 1.0 / (1.0 + x * x);
}

std::vector<double> applyAdmittance(std::span<const double> x, double dt, const AdmittanceConfig& chi) {
  const std::size_t n = x.size();
  if (n < 2 || !(dt > 0)) throw std::invalid_argument("applyAdmittance: need at least 2 samples and dt > 0");
  Eigen::FFT<double> fft;
  std::vector<double> in(x.begin(), x.end());
  std::vector<std::complex<double>> X;
  fft.fwd(X, in);  // full spectrum, length n
  const double df = 1.0 / (static_cast<double>(n) * dt);
  for (std::size_t k = 1; k < n; ++k) {
    const std::size_t m = k <= n / 2 ? k : n - k;  // |frequency index| (negative frequencies mirror)
    X[k] *= std::sqrt(chi(static_cast<double>(m) * df));
  }
  std::vector<double> out;
  fft.inv(out, X);
  return out;
}

}  // namespace hstsim::wind
