#include "subsystems/pantograph/pantograph_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "hstsim/core/error.hpp"
#include "hstsim/core/schema_validation.hpp"

namespace hstsim::pantograph {

namespace {

// A spring (or damper) of value k acting on the relative displacement d = Σ coef·q[dof]:
// adds k·g·gᵀ.
void addLink(TripletAssembler& a, std::initializer_list<std::pair<Index, double>> g, double k) {
  for (const auto& [i, ci] : g)
    for (const auto& [j, cj] : g) a.add(i, j, k * ci * cj);
}

}  // namespace

void validate(const PantographConfig& config, const std::string& key_path) { schema::validate(config, key_path); }

PantographModel::PantographModel(const PantographConfig& config) : config_(config) {
  validate(config_);
  assemble();
}

Index PantographModel::stageDof(std::size_t stage) const {
  if (stage >= config_.stages.size()) throw std::out_of_range("PantographModel::stageDof: no stage " + std::to_string(stage));
  if (config_.model != PantographType::kFourMass) return static_cast<Index>(stage);
  return stage == 0 ? 0 : static_cast<Index>(stage + 1);
}

Index PantographModel::stripDof(std::size_t strip) const {
  if (strip >= strips_) throw std::out_of_range("PantographModel::stripDof: no strip " + std::to_string(strip));
  return config_.model == PantographType::kFourMass ? static_cast<Index>(4 + strip) : 0;
}

void PantographModel::assemble() {
  const PantographConfig& c = config_;
  const bool four = c.model == PantographType::kFourMass;
  const std::size_t ns = c.stages.size();
  strips_ = four ? 2 : 1;
  const Index n = four ? 6 : static_cast<Index>(ns);
  TripletAssembler M(n), C(n), K(n);
  for (std::size_t i = 0; i < ns; ++i) {
    const Index d = stageDof(i);
    M.add(d, d, c.stages[i].mass);
    if (i + 1 < ns) {
      const Index below = stageDof(i + 1);
      addLink(K, {{d, 1.0}, {below, -1.0}}, c.stages[i].stiffness);
      addLink(C, {{d, 1.0}, {below, -1.0}}, c.stages[i].damping);
    } else {  // to the base: the base motion enters as a load
      K.add(d, d, c.stages[i].stiffness);
      C.add(d, d, c.stages[i].damping);
      lowest_dof_ = d;
      k_base_ = c.stages[i].stiffness;
      c_base_ = c.stages[i].damping;
    }
  }
  if (four) {
    const Index h = 0, th = 1;
    M.add(th, th, c.head_pitch_inertia);
    K.add(th, th, c.head_pitch_stiffness);
    C.add(th, th, c.head_pitch_damping);
    for (std::size_t s = 0; s < 2; ++s) {
      const Index d = stripDof(s);
      const double arm = s == 0 ? 0.5 * c.strip_spacing : -0.5 * c.strip_spacing;
      const CollectorStrip& st = c.strips[s];
      M.add(d, d, st.mass);
      // Strip suspension acts on z_strip − (z_head + arm·θ).
      addLink(K, {{d, 1.0}, {h, -1.0}, {th, -arm}}, st.stiffness);
      addLink(C, {{d, 1.0}, {h, -1.0}, {th, -arm}}, st.damping);
    }
  }
  M_ = M.build();
  C_ = C.build();
  K_ = K.build();
}

double PantographModel::aeroUplift(std::size_t strip) const {
  if (strip >= strips_) throw std::out_of_range("PantographModel::aeroUplift: no strip " + std::to_string(strip));
  const double v = has_air_speed_ ? air_speed_[strip] : config_.speed;
  return config_.model == PantographType::kFourMass ? config_.strips[strip].aero.at(v) : config_.aero.at(v);
}

void PantographModel::setAirSpeed(std::span<const double> v) {
  if (v.size() != strips_)
    throw std::invalid_argument("pantograph '" + config_.name + "': setAirSpeed needs " + std::to_string(strips_) + " values, got " +
                                std::to_string(v.size()));
  std::copy(v.begin(), v.end(), air_speed_.begin());
  has_air_speed_ = true;
}

void PantographModel::setContactForces(std::span<const double> forces) {
  if (forces.size() != strips_)
    throw std::invalid_argument("pantograph '" + config_.name + "': setContactForces needs " + std::to_string(strips_) +
                                " values, got " + std::to_string(forces.size()));
  std::copy(forces.begin(), forces.end(), contact_.begin());
}

void PantographModel::setContactLateral(std::span<const double> y) {
  if (y.size() != strips_)
    throw std::invalid_argument("pantograph '" + config_.name + "': setContactLateral needs " + std::to_string(strips_) +
                                " values, got " + std::to_string(y.size()));
  std::copy(y.begin(), y.end(), lateral_.begin());
}

void PantographModel::appliedLoad(double, VectorCRef, VectorCRef, Vector& f) const {
  f(lowest_dof_) += config_.static_uplift + k_base_ * base_z_ + c_base_ * base_zdot_;
  for (std::size_t s = 0; s < strips_; ++s) f(stripDof(s)) += aeroUplift(s) - contact_[s];
}

double PantographModel::stripHeight(std::size_t strip, VectorCRef q) const {
  return config_.base_height + config_.reference_height + stripDisplacement(strip, q);
}

double PantographModel::stripPosition(std::size_t strip, double t) const {
  if (strip >= strips_) throw std::out_of_range("PantographModel::stripPosition: no strip " + std::to_string(strip));
  if (config_.model != PantographType::kFourMass) return position(t);
  return position(t) + (strip == 0 ? 0.5 : -0.5) * config_.strip_spacing;
}

bool PantographModel::lateralContactInside(double lateral_offset) const {
  return std::abs(lateral_offset) <= config_.strip_half_width;
}

void PantographModel::checkLateralContact(double lateral_offset, double t, std::size_t strip) const {
  if (lateralContactInside(lateral_offset)) return;
  char b[320];
  char car[48] = "";
  if (config_.car >= 0) std::snprintf(car, sizeof car, " on car %d", config_.car);
  std::snprintf(b, sizeof b,
                "contact wire off the collector strip %zu%s at chainage %.6g m: lateral offset %.4g m from the strip centre exceeds the "
                "half-width strip_half_width = %.4g m (dewirement)",
                strip, car, stripPosition(strip, t), lateral_offset, config_.strip_half_width);
  throw SolverError(config_.name, t, -1, b);
}

std::vector<Index> PantographModel::dofsFor(Clamp clamp) const {
  std::vector<Index> held;
  if (clamp == Clamp::kHeadClamped) {
    held.push_back(headDof());
    if (pitchDof() >= 0) held.push_back(pitchDof());
  } else if (clamp == Clamp::kContactClamped) {
    for (std::size_t s = 0; s < strips_; ++s) held.push_back(stripDof(s));
  }
  std::vector<Index> kept;
  for (Index i = 0; i < dofCount(); ++i)
    if (std::find(held.begin(), held.end(), i) == held.end()) kept.push_back(i);
  return kept;
}

Vector PantographModel::naturalFrequencies(Clamp clamp) const {
  const std::vector<Index> kept = dofsFor(clamp);
  const Index m = static_cast<Index>(kept.size());
  const Matrix Kd(K_), Md(M_);
  Matrix Ks(m, m), Ms(m, m);
  for (Index i = 0; i < m; ++i)
    for (Index j = 0; j < m; ++j) {
      Ks(i, j) = Kd(kept[i], kept[j]);
      Ms(i, j) = Md(kept[i], kept[j]);
    }
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> es(Ks, Ms);
  Vector f = es.eigenvalues().cwiseMax(0.0).cwiseSqrt() / (2.0 * std::numbers::pi);
  return f;
}

Matrix PantographModel::modeShapes() const {
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> es{Matrix(K_), Matrix(M_)};
  return es.eigenvectors();
}

StaticEquilibrium PantographModel::staticEquilibrium(std::span<const double> held) const {
  if (held.size() != strips_)
    throw std::invalid_argument("pantograph '" + config_.name + "': staticEquilibrium needs " + std::to_string(strips_) +
                                " strip displacements, got " + std::to_string(held.size()));
  const Index n = dofCount();
  // Loads without contact forces (base at rest at its current displacement).
  Vector f = Vector::Zero(n);
  f(lowest_dof_) += config_.static_uplift + k_base_ * base_z_;
  for (std::size_t s = 0; s < strips_; ++s) f(stripDof(s)) += aeroUplift(s);

  const std::vector<Index> free = dofsFor(Clamp::kContactClamped);
  const Matrix K(K_);
  Vector q = Vector::Zero(n);
  for (std::size_t s = 0; s < strips_; ++s) q(stripDof(s)) = held[s];
  const Index m = static_cast<Index>(free.size());
  Matrix Kff(m, m);
  Vector rhs(m);
  for (Index i = 0; i < m; ++i) {
    rhs(i) = f(free[i]);
    for (Index j = 0; j < n; ++j) {
      const auto it = std::find(free.begin(), free.end(), j);
      if (it != free.end())
        Kff(i, it - free.begin()) = K(free[i], j);
      else
        rhs(i) -= K(free[i], j) * q(j);
    }
  }
  Eigen::FullPivLU<Matrix> lu(Kff);
  if (!lu.isInvertible())
    throw InputError(config_.name + ": no static equilibrium with the strips held (a free mechanism: a zero "
                     "stiffness between the held strips and a loaded stage)");
  const Vector qf = lu.solve(rhs);
  for (Index i = 0; i < m; ++i) q(free[i]) = qf(i);
  StaticEquilibrium r;
  r.q = q;
  const Vector Kq = K * q;
  for (std::size_t s = 0; s < strips_; ++s) r.contact_forces.push_back(f(stripDof(s)) - Kq(stripDof(s)));
  return r;
}

}  // namespace hstsim::pantograph
