#include "coupling/wheel_rail/creep_force.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace hstsim::wheel_rail {
namespace {

CreepForce scaled(const CreepForce& f, double s) { return {f.fx * s, f.fy * s, f.mz * s}; }

// Cubic saturation of Vermeulen–Johnson, used by Shen–Hedrick–Elkins:
// F' = μN(x − x²/3 + x³/27) = μN[1 − (1 − x/3)³] for x = F/(μN) ≤ 3, else μN.
CreepForce cubicSaturation(const CreepForce& lin, double mu_n) {
  const double f = std::hypot(lin.fx, lin.fy);
  if (mu_n <= 0.0) return {};
  if (f == 0.0) return lin;  // F'/F → 1 as F → 0 (pure spin moment with Fy = 0 stays linear)
  const double x = f / mu_n;
  const double fs = x < 3.0 ? mu_n * (x - x * x / 3.0 + x * x * x / 27.0) : mu_n;
  return scaled(lin, fs / f);
}

}  // namespace

void PolachParameters::validate() const {
  if (!(k_S >= 0.0 && k_S <= k_A && k_A <= 1.0 && k_A > 0.0) || !(mu0 >= 0.0) || !(A >= 0.0 && A <= 1.0) ||
      !(B >= 0.0))
    throw std::invalid_argument("PolachParameters: need 0 ≤ k_S ≤ k_A ≤ 1, k_A > 0, μ0 ≥ 0, 0 ≤ A ≤ 1, B ≥ 0");
}

double polachFriction(const PolachParameters& p, double w) { return p.mu0 * ((1.0 - p.A) * std::exp(-p.B * w) + p.A); }

CreepForceModel::CreepForceModel(CreepModel model, const Material& material, const PolachParameters& polach,
                                 const FastsimOptions& fastsim)
    : model_(model), material_(material), polach_(polach), fastsim_(fastsim) {
  material_.validate();
  polach_.validate();
}

CreepForce CreepForceModel::evaluate(const ContactPatch& patch, const Creepage& s, double friction_unscaled,
                                     double speed, double friction_scale) const {
  const double friction = friction_unscaled * friction_scale;  // × 1 is exact: unscaled runs keep their bits
  if (!(patch.normal_force >= 0.0) || !std::isfinite(patch.normal_force))
    throw std::invalid_argument("CreepForceModel::evaluate: normal force must be finite and ≥ 0");
  if (!(friction >= 0.0) || !(speed >= 0.0) || !std::isfinite(s.xi + s.eta + s.phi))
    throw std::invalid_argument("CreepForceModel::evaluate: need μ ≥ 0, V ≥ 0 and finite creepages");
  if (patch.normal_force == 0.0 || patch.a <= 0.0 || patch.b <= 0.0) return {};  // lifted wheel
  const KalkerCoefficients k = kalkerCoefficients(patch.a / patch.b, material_.poisson);
  const double g = material_.shear_modulus, n = patch.normal_force, mu_n = friction * n;

  switch (model_) {
    case CreepModel::KalkerLinear: {
      const CreepForce lin = kalkerLinear(patch, s, k, g);
      const double f = std::hypot(lin.fx, lin.fy);
      return f > mu_n ? scaled(lin, mu_n / f) : lin;
    }
    case CreepModel::VermeulenJohnson: {
      const CreepForce lin = kalkerLinear(patch, {s.xi, s.eta, 0.0}, k, g);
      return cubicSaturation({lin.fx, lin.fy, 0.0}, mu_n);
    }
    case CreepModel::ShenHedrickElkins:
      return cubicSaturation(kalkerLinear(patch, s, k, g), mu_n);
    case CreepModel::Polach: {
      // Polach (1999, VSD 33 suppl.; 2005 for k_A, k_S and falling friction), written in
      // Polach's convention (forces along the creepages) and negated at the end. Spin enters
      // twice: through the lateral creepage s_yC = s_y + ψa where it increases |s_y|, and as the
      // lateral force F_yS of the spin, which tends to Kalker's G c³ C23 ψ for small creepage
      // (tests/wheel_rail_contact checks both limits).
      const double a = patch.a, b = patch.b;
      const double sy_c = std::abs(s.eta + s.phi * a) > std::abs(s.eta) ? s.eta + s.phi * a : s.eta;
      const double sc = std::hypot(s.xi, sy_c);
      const double mu = polachFriction(polach_, speed * sc) * friction_scale;
      if (sc == 0.0 || mu <= 0.0) return {};
      CreepForce f{0.0, 0.0, 0.0};
      const double sv = std::hypot(s.xi, s.eta);
      if (sv > 0.0) {
        const double cjj = std::hypot(k.c11 * s.xi / sv, k.c22 * s.eta / sv);
        const double eps = 0.25 * g * std::numbers::pi * a * b * cjj * sc / (n * mu);
        // With u = k_A ε and k_S ≤ k_A the bracket is ≤ u/(1 + u²) + atan u, which rises
        // monotonically to π/2 (derivative 2/(1 + u²)²): hence F ≤ μN.
        const double ka = polach_.k_A * eps;
        const double fr = 2.0 * n * mu / std::numbers::pi * (ka / (1.0 + ka * ka) + std::atan(polach_.k_S * eps));
        f.fx = fr * s.xi / sc;
        f.fy = fr * s.eta / sc;
      }
      if (s.phi != 0.0) {
        const double ks = 1.0 + 6.3 * (1.0 - std::exp(-a / b));
        const double em = 8.0 / 3.0 * g * b * std::sqrt(a * b) / (n * mu) * k.c23 * sc / ks;
        const double d = (em * em - 1.0) / (em * em + 1.0);
        const double q = 1.0 - d * d;
        const double km = std::abs(em) * (d * d * d / 3.0 - d * d / 2.0 + 1.0 / 6.0) - std::sqrt(q * q * q) / 3.0;
        f.fy += -9.0 / 16.0 * a * n * mu * km * ks * s.phi / sc;
      }
      // The spin term is added to the creep force, so the sum can exceed μN slightly where both
      // are large; the Coulomb bound is enforced as for Kalker's linear theory.
      const double ft = std::hypot(f.fx, f.fy);
      const double scale = ft > mu * n ? mu * n / ft : 1.0;
      return {-f.fx * scale, -f.fy * scale, 0.0};
    }
    case CreepModel::Fastsim:
      return fastsim_.evaluate(patch, s, friction, k, g);
  }
  return {};
}

}  // namespace hstsim::wheel_rail
