#include "coupling/wheel_rail/fastsim.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace hstsim::wheel_rail {

Fastsim::Fastsim(const FastsimOptions& options) : options_(options) {
  if (options.nx < 2 || options.ny < 1)
    throw std::invalid_argument("Fastsim: need nx ≥ 2 and ny ≥ 1, got nx = " + std::to_string(options.nx) +
                                ", ny = " + std::to_string(options.ny));
  const int nx = options.nx, ny = options.ny;
  y_.resize(static_cast<std::size_t>(ny));
  half_.resize(static_cast<std::size_t>(ny));
  shape_.resize(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny));
  for (int j = 0; j < ny; ++j) {
    const double y = -1.0 + (2.0 * j + 1.0) / ny, h = std::sqrt(1.0 - y * y);
    y_[static_cast<std::size_t>(j)] = y;
    half_[static_cast<std::size_t>(j)] = h;
    for (int i = 0; i < nx; ++i) {
      const double x = h * (1.0 - (2.0 * i + 1.0) / nx);
      const double q = std::max(0.0, 1.0 - x * x - y * y);
      const double s = options.bound == TractionBound::Parabolic ? q : std::sqrt(q);
      shape_[static_cast<std::size_t>(j * nx + i)] = s;
      shape_sum_ += s * (2.0 * h / nx) * (2.0 / ny);
    }
  }
}

CreepForce Fastsim::evaluate(const ContactPatch& patch, const Creepage& s, double friction,
                             const KalkerCoefficients& k, double shear_modulus) const {
  if (!(patch.normal_force >= 0.0) || !(friction >= 0.0) || !(shear_modulus > 0.0) ||
      !std::isfinite(s.xi + s.eta + s.phi))
    throw std::invalid_argument("Fastsim::evaluate: need N ≥ 0, μ ≥ 0, G > 0 and finite creepages");
  const double a = patch.a, b = patch.b;
  if (patch.normal_force == 0.0 || a <= 0.0 || b <= 0.0) return {};
  const int nx = options_.nx, ny = options_.ny;
  const double g = shear_modulus;
  const double inv_l1 = 3.0 * k.c11 * g / (8.0 * a), inv_l2 = 3.0 * k.c22 * g / (8.0 * a);
  const double inv_l3 = 4.0 * k.c23 * g / (std::numbers::pi * a * std::sqrt(a / b));
  const double bound_scale = friction * patch.normal_force / (a * b * shape_sum_);  // μ p_z = bound_scale·shape
  const double dy = 2.0 * b / ny;
  CreepForce f;
  for (int j = 0; j < ny; ++j) {
    const double y = b * y_[static_cast<std::size_t>(j)], aj = a * half_[static_cast<std::size_t>(j)];
    const double dx = 2.0 * aj / nx, w = dx * dy;
    // No-slip traction gradient ∂p/∂x (the wheel material enters at the leading edge x = a_j
    // unstressed and is sheared as it moves to −a_j): p_x' = ξ/L1 − φy/L3, p_y' = η/L2 + φx/L3.
    const double gx = s.xi * inv_l1 - s.phi * y * inv_l3;
    double px = 0.0, py = 0.0, x_prev = aj;
    for (int i = 0; i < nx; ++i) {
      const double x = aj - (i + 0.5) * dx;
      // Exact integral of the gradient over [x, x_prev] (p_y' is linear in x).
      px -= gx * (x_prev - x);
      py -= s.eta * inv_l2 * (x_prev - x) + 0.5 * s.phi * inv_l3 * (x_prev * x_prev - x * x);
      x_prev = x;
      const double bound = bound_scale * shape_[static_cast<std::size_t>(j * nx + i)];
      // Compared squared: the square root (and no std::hypot, whose overflow guards cost more
      // than the rest of the cell) only where the cell slips. Tractions are far from overflow.
      const double p2 = px * px + py * py;
      if (p2 > bound * bound) {  // slip: traction on the bound, in the direction of the predictor
        const double scale = bound / std::sqrt(p2);
        px *= scale;
        py *= scale;
      }
      f.fx += px * w;
      f.fy += py * w;
      f.mz += (x * py - y * px) * w;
    }
  }
  return f;
}

}  // namespace hstsim::wheel_rail
