#include "coupling/fsi/replay_aerodynamics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "hstsim/core/error.hpp"

namespace hstsim::coupling::fsi {

void ForceHistory::at(double t, Vector& out) const {
  const std::size_t n = time.size();
  const std::size_t w = static_cast<std::size_t>(kLoadSize * vertices);
  if (n == 0 || !(t >= time.front() && t <= time.back()))
    throw SolverError("fsi replay " + source, t, 0,
                      "the force history covers [" + std::to_string(n ? time.front() : 0.0) + ", " + std::to_string(n ? time.back() : 0.0) +
                          "] s only");
  // The sample interval [t_i, t_{i+1}] holding t (t_i ≤ t); at a sample time the sample is
  // returned unchanged (interpolating with weight 0 would turn a −0 into +0).
  std::size_t i = static_cast<std::size_t>(std::upper_bound(time.begin(), time.end(), t) - time.begin());
  i = i == 0 ? 0 : i - 1;
  if (i + 1 >= n || t == time[i]) {  // at a sample: the sample itself, bit for bit (also the sign of a zero)
    for (std::size_t j = 0; j < w; ++j) out[static_cast<Index>(j)] = loads[i * w + j];
    return;
  }
  const double s = (t - time[i]) / (time[i + 1] - time[i]);
  for (std::size_t j = 0; j < w; ++j) out[static_cast<Index>(j)] = (1.0 - s) * loads[i * w + j] + s * loads[(i + 1) * w + j];
}

ReplayAerodynamics::ReplayAerodynamics(ForceHistory history) : history_(std::move(history)) {
  if (history_.vertices < 1) throw std::invalid_argument("fsi replay: no vertex");
}

void ReplayAerodynamics::initialize(double t0, const Vector&, Vector& loads) { history_.at(t0, loads); }

void ReplayAerodynamics::advance(double t, double dt, const Vector&, const Vector&, Vector& loads) { history_.at(t + dt, loads); }

ReducedOrderAerodynamics::ReducedOrderAerodynamics(ForceHistory forcing, const ReducedOrderParameters& p)
    : forcing_(std::move(forcing)), p_(p) {
  if (forcing_.vertices < 1) throw std::invalid_argument("fsi reduced-order model: no vertex");
  if (!(p_.time_constant >= 0)) throw std::invalid_argument("fsi reduced-order model: time constant must be >= 0");
  const Index n = kLoadSize * forcing_.vertices;
  f_ = Vector::Zero(n), g0_ = Vector::Zero(n), g1_ = Vector::Zero(n);
}

void ReducedOrderAerodynamics::target(double t, const Vector& motion, Vector& out) const {
  forcing_.at(t, out);
  for (Index v = 0; v < forcing_.vertices; ++v)
    for (Index j = 0; j < kLoadSize; ++j) {
      const double u = motion[v * kMotionSize + j], du = motion[v * kMotionSize + 6 + j];
      out[v * kLoadSize + j] -= p_.damping[static_cast<std::size_t>(j)] * du + p_.stiffness[static_cast<std::size_t>(j)] * u;
    }
}

void ReducedOrderAerodynamics::initialize(double t0, const Vector& motion, Vector& loads) {
  t_ = t0;
  target(t0, motion, f_);  // starts in the quasi-steady state of the initial load
  loads = f_;
}

void ReducedOrderAerodynamics::advance(double t, double dt, const Vector& ms, const Vector& me, Vector& loads) {
  target(t, ms, g0_);
  target(t + dt, me, g1_);
  if (p_.time_constant == 0.0) {
    f_ = g1_;
  } else {
    // τ ḟ + f = g, g linear over the window: f(dt) = e f0 + (1 − e) g0 + (g1 − g0)(1 − (τ/dt)(1 − e)).
    const double e = std::exp(-dt / p_.time_constant);
    const double b = 1.0 - p_.time_constant / dt * (1.0 - e);
    f_ = e * f_ + (1.0 - e) * g0_ + b * (g1_ - g0_);
  }
  t_ = t + dt;
  loads = f_;
}

void ReducedOrderAerodynamics::saveState(StateArchive& a, const std::string& prefix) const {
  a.putReal(prefix + "/time", t_);
  a.putReals(prefix + "/loads", std::span(f_.data(), f_.size()));
}

void ReducedOrderAerodynamics::loadState(const StateArchive& a, const std::string& prefix) {
  t_ = a.real(prefix + "/time");
  const auto& r = a.reals(prefix + "/loads", f_.size());
  f_ = Eigen::Map<const Vector>(r.data(), f_.size());
}

}  // namespace hstsim::coupling::fsi
