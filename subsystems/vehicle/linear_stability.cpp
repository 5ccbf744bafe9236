#include "subsystems/vehicle/linear_stability.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>

namespace hstsim::vehicle {

StabilityResult linearStability(const CarModel& model, double V, double min_frequency, double max_frequency) {
  const int n = model.dofCount(), m = model.internalCount(), N = 2 * n + m;
  const line::Alignment straight(line::AlignmentConfig{});
  CarWorkspace ws = model.makeWorkspace();
  Eigen::VectorXd y = Eigen::VectorXd::Zero(N), f_plus(N), f_minus(N);
  auto rhs = [&](const Eigen::VectorXd& s, Eigen::VectorXd& f) {
    f.head(n) = s.segment(n, n);
    model.evaluate(straight, nullptr, 0.0, V, 0.0, nullptr, s.data(), s.data() + n, s.data() + 2 * n, f.data() + n, f.data() + 2 * n, ws);
  };
  // Central differences; 1e-7 (m, rad, m/s) is far inside every linear range of the model
  // (bump-stop gaps of 20 mm, damper blow-off at 4 mm/s) and well above rounding.
  constexpr double h = 1e-7;
  Eigen::MatrixXd J(N, N);
  for (int j = 0; j < N; ++j) {
    y(j) = h;
    rhs(y, f_plus);
    y(j) = -h;
    rhs(y, f_minus);
    y(j) = 0.0;
    J.col(j) = (f_plus - f_minus) / (2.0 * h);
  }
  const Eigen::EigenSolver<Eigen::MatrixXd> es(J, true);
  StabilityResult r;
  r.speed = V;
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) {
    const std::complex<double> s = es.eigenvalues()(i);
    const double f = s.imag() / (2.0 * std::numbers::pi);
    const bool divergent = std::abs(s.imag()) < 1e-9 && s.real() > 1e-6;
    if (!divergent && !(f > min_frequency && f < max_frequency)) continue;  // each conjugate pair once; neutral and contact modes out
    const int nb = model.bodyCount();
    double lateral = 0, total = 0;
    for (int b = 0; b < nb; ++b)
      for (int k = 0; k < 6; ++k) {
        const double a2 = std::norm(es.eigenvectors()(6 * b + k, i));
        total += a2;
        if (k == 1 || k == 3 || k == 5) lateral += a2;
      }
    Eigenmode e{s, f, divergent ? -1.0 : -s.real() / std::abs(s), total > 0 ? lateral / total : 0.0, std::vector<double>(n, 0.0)};
    double energy = 0;
    for (int k = 6 * nb; k < n; ++k) {  // flexible carbody modes: modal mass × amplitude²
      e.energy_share[k] = model.description().flexible->modal_mass[k - 6 * nb] * std::norm(es.eigenvectors()(k, i));
      energy += e.energy_share[k];
    }
    for (int b = 0; b < nb; ++b) {
      const auto& body = model.description().bodies[b];
      for (int k = 0; k < 6; ++k) {
        if (body.wheelset && k == 4) continue;
        const double inertia = k < 3 ? body.mass : body.inertia[k - 3];
        e.energy_share[6 * b + k] = inertia * std::norm(es.eigenvectors()(6 * b + k, i));
        energy += e.energy_share[6 * b + k];
      }
    }
    if (energy > 0)
      for (double& x : e.energy_share) x /= energy;
    r.modes.push_back(std::move(e));
  }
  std::sort(r.modes.begin(), r.modes.end(), [](const Eigenmode& a, const Eigenmode& b) { return a.damping_ratio < b.damping_ratio; });
  for (const auto& e : r.modes)
    if (e.lateral_share > 0.5) {
      r.least_damped = e;
      break;
    }
  return r;
}

CarbodyModes carbodyModes(const CarModel& model, double speed) {
  const StabilityResult r = linearStability(model, speed, 0.05, 5.0);
  const int c = 6 * model.description().carbody;
  auto pick = [&](int dof) {
    Eigenmode best;
    double share = -1;
    for (const auto& e : r.modes)
      if (e.damping_ratio > -1.0 && e.energy_share[c + dof] > share) share = e.energy_share[c + dof], best = e;
    return best;
  };
  return {pick(1), pick(2), pick(3), pick(4), pick(5)};
}

double linearCriticalSpeed(const CarModel& model, double v_low, double v_high, double scan_step, double tolerance) {
  auto zeta = [&](double v) { return linearStability(model, v).least_damped.damping_ratio; };
  double a = v_low, za = zeta(a);
  if (za <= 0) return a;
  for (double b = std::min(v_low + scan_step, v_high); ; b = std::min(b + scan_step, v_high)) {
    const double zb = zeta(b);
    if (zb <= 0) {
      while (b - a > tolerance) {
        const double c = 0.5 * (a + b);
        (zeta(c) > 0 ? a : b) = c;
      }
      return 0.5 * (a + b);
    }
    a = b;
    if (b >= v_high) return -1.0;
  }
}

}  // namespace hstsim::vehicle
