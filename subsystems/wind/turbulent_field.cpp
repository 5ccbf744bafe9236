#include "subsystems/wind/turbulent_field.hpp"

#include <Eigen/Dense>
#include <unsupported/Eigen/FFT>

#include <chrono>
#include <cmath>
#include <complex>
#include <numbers>
#include <random>

#include "hstsim/core/error.hpp"
#include "subsystems/wind/wind_field.hpp"

namespace hstsim::wind {

namespace {
constexpr double kPi = std::numbers::pi;
}

TurbulentField::TurbulentField(const TurbulenceConfig& c, const MeanWindConfig& mean) : config_(c) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!(c.spacing > 0) || !(c.length > 0) || !(c.duration > 0) || !(c.time_step > 0) || c.heights.empty() || !(mean.speed > 0))
    throw InputError("wind.turbulence: needs spacing, length, duration, time_step > 0, at least one height and mean.speed > 0");
  points_ = c.pointCount();
  levels_ = c.heights.size();
  n_ = c.sampleCount();
  dt_ = c.duration / static_cast<double>(n_);
  const double b = mean.direction * kPi / 180.0;
  sin_ = std::sin(b);
  cos_ = std::cos(b);

  sigma_.resize(3 * levels_);
  length_.resize(3 * levels_);
  mean_speed_.resize(levels_);
  const double ratio[3] = {1.0, c.sigma_ratio_v, c.sigma_ratio_w};
  for (std::size_t l = 0; l < levels_; ++l) {
    mean_speed_[l] = meanSpeedAt(mean, c.heights[l]);
    if (!(mean_speed_[l] > 0)) throw InputError("wind.turbulence.heights: the mean speed at " + std::to_string(c.heights[l]) + " m is 0");
    for (int comp = 0; comp < 3; ++comp) {
      sigma_[static_cast<std::size_t>(comp) * levels_ + l] = ratio[comp] * c.intensity * mean_speed_[l];
      length_[static_cast<std::size_t>(comp) * levels_ + l] =
          componentLengthScale(c.spectrum, static_cast<WindComponent>(comp), c.lengthScale(l));
    }
  }

  const std::size_t M = points_ * levels_, K = n_ / 2;  // lines k = 1 … K−1
  const double df = 1.0 / c.duration;
  // Phases first, in the fixed order (component, frequency, point).
  std::mt19937_64 rng(c.seed);
  std::vector<double> theta(3 * K * M, 0.0);
  for (int comp = 0; comp < 3; ++comp)
    for (std::size_t k = 1; k < K; ++k)
      for (std::size_t m = 0; m < M; ++m) theta[(static_cast<std::size_t>(comp) * K + k) * M + m] = 2.0 * kPi * static_cast<double>(rng() >> 11) * 0x1.0p-53;

  auto pos = [&](std::size_t j) { return std::pair<double, double>{c.start + c.spacing * static_cast<double>(j % points_), c.heights[j / points_]}; };
  // Spectral coefficients B[comp][j][k] = Σ_m H_jm √(2Δf) e^{iθ_mk}.
  std::vector<std::complex<double>> B(3 * M * K, {0.0, 0.0});  // k = 0 … K−1 (k = 0 stays 0)
  Eigen::MatrixXd coh(M, M), H(M, M);
  Eigen::LDLT<Eigen::MatrixXd> ldlt(M);
  Eigen::VectorXcd e(M);
  for (std::size_t k = 1; k < K; ++k) {
    const double f = static_cast<double>(k) * df;
    for (std::size_t i = 0; i < M; ++i)
      for (std::size_t j = 0; j <= i; ++j) {
        const auto [si, zi] = pos(i);
        const auto [sj, zj] = pos(j);
        const double u = 0.5 * (mean_speed_[i / points_] + mean_speed_[j / points_]);
        coh(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = coh(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(i)) =
            davenportCoherence(f, decayedSeparation(si - sj, zi - zj), u);
      }
    ldlt.compute(coh);
    // coh = Pᵀ L D Lᵀ P  →  G = Pᵀ L √D has G Gᵀ = coh.
    Eigen::MatrixXd L = ldlt.matrixL();
    Eigen::VectorXd d = ldlt.vectorD().cwiseMax(0.0).cwiseSqrt();
    H = ldlt.transpositionsP().transpose() * (L * d.asDiagonal());
    for (int comp = 0; comp < 3; ++comp) {
      for (std::size_t m = 0; m < M; ++m) e(static_cast<Eigen::Index>(m)) = std::polar(1.0, theta[(static_cast<std::size_t>(comp) * K + k) * M + m]);
      const Eigen::VectorXcd he = H * e;
      for (std::size_t j = 0; j < M; ++j) {
        const double a = std::sqrt(2.0 * turbulencePsd(c.spectrum, static_cast<WindComponent>(comp), f, sigma(comp, j / points_),
                                                       lengthScale(comp, j / points_), mean_speed_[j / points_]) * df);
        B[(static_cast<std::size_t>(comp) * M + j) * K + k] = a * he(static_cast<Eigen::Index>(j));
      }
    }
  }
  // x_j[n] = Re Σ_k B_k e^{2πi kn/N}: the inverse FFT times N (Eigen's inverse divides by N).
  data_.assign(3 * M * n_, 0.0);
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> spec(n_, {0.0, 0.0}), x;
  for (std::size_t r = 0; r < 3 * M; ++r) {
    std::copy(B.begin() + static_cast<std::ptrdiff_t>(r * K), B.begin() + static_cast<std::ptrdiff_t>((r + 1) * K), spec.begin());
    fft.inv(x, spec);
    for (std::size_t n = 0; n < n_; ++n) data_[r * n_ + n] = x[n].real() * static_cast<double>(n_);
  }
  generation_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double TurbulentField::decayedSeparation(double ds, double dz) const {
  const double y = config_.coherence_decay * ds * sin_, x = config_.coherence_decay_along * ds * cos_, z = config_.coherence_decay_vertical * dz;
  return std::sqrt(x * x + y * y + z * z);
}

double TurbulentField::targetPsd(int comp, std::size_t level, double f) const {
  return turbulencePsd(config_.spectrum, static_cast<WindComponent>(comp), f, sigma(comp, level), lengthScale(comp, level), mean_speed_[level]);
}

void TurbulentField::at(double t, double s, double z, double out[3]) const {
  // Chainage: linear between points, held outside.
  const double last = static_cast<double>(points_ - 1);
  double u = (s - config_.start) / config_.spacing;
  u = u < 0.0 ? 0.0 : (u > last ? last : u);
  const std::size_t p = std::min(static_cast<std::size_t>(u), points_ - 2);
  const double a = u - static_cast<double>(p);
  // Time: periodic.
  double tau = std::fmod(t / dt_, static_cast<double>(n_));
  if (tau < 0) tau += static_cast<double>(n_);
  std::size_t n0 = static_cast<std::size_t>(tau);
  if (n0 >= n_) n0 = n_ - 1;
  const double bt = tau - static_cast<double>(n0);
  const std::size_t n1 = n0 + 1 == n_ ? 0 : n0 + 1;
  // Height: linear between levels, the nearest level outside.
  std::size_t l0 = 0, l1 = 0;
  double wz = 0.0;
  const std::vector<double>& h = config_.heights;
  if (levels_ > 1 && z > h.front()) {
    if (z >= h.back()) {
      l0 = l1 = levels_ - 1;
    } else {
      l1 = static_cast<std::size_t>(std::upper_bound(h.begin(), h.end(), z) - h.begin());
      l0 = l1 - 1;
      wz = (z - h[l0]) / (h[l1] - h[l0]);
    }
  }
  for (int comp = 0; comp < 3; ++comp) {
    auto level = [&](std::size_t l) {
      const double* x0 = series(comp, l, p);
      const double* x1 = x0 + n_;
      return (1 - a) * ((1 - bt) * x0[n0] + bt * x0[n1]) + a * ((1 - bt) * x1[n0] + bt * x1[n1]);
    };
    const double v0 = level(l0);
    out[comp] = wz == 0.0 ? v0 : (1 - wz) * v0 + wz * level(l1);
  }
}

}  // namespace hstsim::wind
