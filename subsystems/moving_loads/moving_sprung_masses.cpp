#include "subsystems/moving_loads/moving_sprung_masses.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>

#include "hstsim/core/error.hpp"

namespace hstsim::moving_loads {

SprungMassModel::SprungMassModel(const SprungMassConfig& config) : config_(config) {
  offsets_ = config_.axle_offsets.empty() ? axleOffsets(config_.formation) : config_.axle_offsets;
  if (offsets_.empty()) throw InputError("sprung_masses.axle_offsets: at least one axle is needed");
  for (std::size_t i = 1; i < offsets_.size(); ++i)
    if (!(offsets_[i] >= offsets_[i - 1])) throw InputError("sprung_masses.axle_offsets: must be ascending (behind the leading axle)");
  const SprungMassAxle& a = config_.axle;
  const double wheel_load = 0.5 * staticAxleLoad();
  hertz_ = a.contact == SprungMassAxle::Contact::kHertz;
  if (hertz_ && a.contact_stiffness > 0)
    throw InputError("sprung_masses.axle.contact_stiffness: applies to contact: linearised only (hertz takes hertz_coefficient)");
  k_h_ = a.contact_stiffness > 0 ? a.contact_stiffness : 1.5 * std::cbrt(wheel_load) / a.hertz_coefficient;
  const Index n = static_cast<Index>(2 * offsets_.size());
  TripletAssembler M(n), C(n), K(n);
  for (std::size_t i = 0; i < offsets_.size(); ++i) {
    const Index w = wheelDof(i), s = sprungDof(i);
    M.add(w, w, a.wheel_mass);
    M.add(s, s, a.sprung_mass);
    for (auto [r, c, sign] : {std::tuple{w, w, 1.0}, std::tuple{s, s, 1.0}, std::tuple{w, s, -1.0}, std::tuple{s, w, -1.0}}) {
      K.add(r, c, sign * a.suspension_stiffness);
      C.add(r, c, sign * a.suspension_damping);
    }
    if (!hertz_) K.add(w, w, 2.0 * k_h_);  // both wheels' contact springs (hertz: internal force)
  }
  M_ = M.build();
  C_ = C.build();
  K_ = K.build();
  rail_.assign(2 * offsets_.size(), WheelRailInput{});
}

double SprungMassModel::staticAxleLoad() const {
  return (config_.axle.wheel_mass + config_.axle.sprung_mass) * config_.gravity;
}

double SprungMassModel::staticCompression() const {
  const double p0 = 0.5 * staticAxleLoad();
  return hertz_ ? config_.axle.hertz_coefficient * std::cbrt(p0 * p0) : p0 / k_h_;
}

void SprungMassModel::staticState(Vector& q) const {
  q = Vector::Zero(static_cast<Index>(2 * offsets_.size()));
  const SprungMassAxle& a = config_.axle;
  for (std::size_t i = 0; i < offsets_.size(); ++i) {
    q(wheelDof(i)) = -staticCompression();
    q(sprungDof(i)) = q(wheelDof(i)) - a.sprung_mass * config_.gravity / a.suspension_stiffness;
  }
}

void SprungMassModel::setRailInput(double t_ex, std::span<const WheelRailInput> per_wheel) {
  if (per_wheel.size() != rail_.size())
    throw std::invalid_argument("SprungMassModel::setRailInput: " + std::to_string(per_wheel.size()) + " wheels given, " +
                                std::to_string(rail_.size()) + " expected");
  t_ex_ = t_ex;
  std::copy(per_wheel.begin(), per_wheel.end(), rail_.begin());
}

double SprungMassModel::railAt(std::size_t axle, int rail, double t) const {
  const WheelRailInput& r = rail_[2 * axle + static_cast<std::size_t>(rail)];
  return r.displacement + r.rate * (t - t_ex_);
}

void SprungMassModel::appliedLoad(double t, VectorCRef, VectorCRef, Vector& f) const {
  const double g = config_.gravity;
  for (std::size_t i = 0; i < offsets_.size(); ++i) {
    f(wheelDof(i)) += -config_.axle.wheel_mass * g;
    if (!hertz_) f(wheelDof(i)) += k_h_ * (railAt(i, 0, t) + railAt(i, 1, t));
    f(sprungDof(i)) += -config_.axle.sprung_mass * g;
  }
}

double SprungMassModel::contactForce(std::size_t axle, int rail, double t, double z_w) const {
  const double delta = railAt(axle, rail, t) - z_w;
  if (!hertz_) return k_h_ * delta;
  if (!(delta > 0)) return 0.0;  // the wheel has left the rail: no tension
  const double x = delta / config_.axle.hertz_coefficient;
  return x * std::sqrt(x);
}

SparseMatrix SprungMassModel::tangentPattern() const {
  const Index n = static_cast<Index>(2 * offsets_.size());
  std::vector<Triplet> t;
  for (std::size_t i = 0; i < offsets_.size(); ++i) t.emplace_back(wheelDof(i), wheelDof(i), 0.0);
  SparseMatrix p(n, n);
  p.setFromTriplets(t.begin(), t.end());
  p.makeCompressed();
  return p;
}

void SprungMassModel::internalForce(double t, VectorCRef q, VectorCRef, Vector& g) const {
  for (std::size_t i = 0; i < offsets_.size(); ++i)
    g(wheelDof(i)) -= contactForce(i, 0, t, q(wheelDof(i))) + contactForce(i, 1, t, q(wheelDof(i)));
}

void SprungMassModel::internalTangent(double t, VectorCRef q, VectorCRef, SparseMatrix& kt, SparseMatrix&) const {
  // dF/dz_w = −(3/2)·F/δ = −(3/2)·√δ / G^{3/2}; g = −F, so dg/dz_w = (3/2)·√δ / G^{3/2}. The
  // pattern holds the wheel diagonals in DOF order (column i of the compressed matrix).
  const double G = config_.axle.hertz_coefficient;
  const double c = 1.5 / (G * std::sqrt(G));
  for (std::size_t i = 0; i < offsets_.size(); ++i) {
    double k = 0;
    for (int r = 0; r < 2; ++r) {
      const double delta = railAt(i, r, t) - q(wheelDof(i));
      if (delta > 0) k += c * std::sqrt(delta);
    }
    kt.coeffRef(wheelDof(i), wheelDof(i)) = k;
  }
}

std::uint64_t SprungMassModel::tangentSignature(double t, VectorCRef q, VectorCRef) const {
  // FNV-1a over one bucket per wheel: −1 out of contact, else ⌊ln δ / ln 1.25²⌋ (the tangent
  // goes as √δ, so a factor 1.25 in the tangent is 1.5625 in δ).
  std::uint64_t h = 1469598103934665603ull;
  const double step = 2.0 * std::log(1.25);
  for (std::size_t i = 0; i < offsets_.size(); ++i)
    for (int r = 0; r < 2; ++r) {
      const double delta = railAt(i, r, t) - q(wheelDof(i));
      const std::int64_t bucket = delta > 0 ? static_cast<std::int64_t>(std::floor(std::log(delta) / step)) : -1000;
      h = (h ^ static_cast<std::uint64_t>(bucket)) * 1099511628211ull;
    }
  return h;
}

// ---------------------------------------------------------------------------------------

MovingSprungMasses::MovingSprungMasses(std::string name, const SprungMassConfig& config)
    : Component(std::move(name)), model_(config),
      integrator_(std::make_unique<StructuralIntegrator>(this->name(), model_, config.integrator)) {}

double MovingSprungMasses::contactForce(std::size_t axle, int rail) const {
  return model_.contactForce(axle, rail, time(), displacement()(model_.wheelDof(axle)));
}

void MovingSprungMasses::initialize(double t0) {
  t0_ = t0;
  Vector q;
  model_.staticState(q);
  Vector v = Vector::Zero(q.size());
  if (ground_)
    for (std::size_t i = 0; i < axleCount(); ++i) {
      const ground_motion::GroundState g = ground_->at(t0, axlePosition(i, t0));
      for (Index d : {model_.wheelDof(i), model_.sprungDof(i)}) {
        q(d) += g.displacement;
        v(d) += g.velocity;
      }
    }
  integrator_->reinit(t0, q, v, integrator_->consistentAcceleration(t0, q, v));
}

void MovingSprungMasses::resetState(double t, const Vector& q, const Vector& v) {
  if (q.size() != model_.mass().rows() || v.size() != model_.mass().rows())
    throw std::invalid_argument("MovingSprungMasses::resetState: state size differs from the model's " + std::to_string(model_.mass().rows()));
  integrator_->reinit(t, q, v, integrator_->consistentAcceleration(t, q, v));
}

void MovingSprungMasses::beginSegment(double t) { integrator_->restart(t); }

void MovingSprungMasses::advance(double t, double h) { integrator_->advanceTo(t + h); }

void MovingSprungMasses::declareOutputs(OutputRecorder& out) {
  std::vector<std::string> cols;
  for (std::size_t i = 0; i < axleCount(); ++i)
    for (const char* side : {"left", "right"}) cols.push_back("axle_" + std::to_string(i + 1) + "_" + side);
  const std::string p = name() + "/";
  series_force_ = out.declare({p + "contact_force", "N", "Wheel-rail contact force on each wheel (up on the wheel; static = half the axle load)", cols});
  series_extrema_ = out.declare({p + "contact_force_extrema", "N", "Smallest and largest contact force over all wheels", {"min", "max"}});
  series_rail_ = out.declare({p + "rail_under_wheel_extrema", "m", "Smallest and largest vertical rail displacement under the wheels (absolute, up positive)", {"min", "max"}});
  series_position_ = out.declare({p + "leading_axle_position", "m", "Chainage of the leading axle", {"x"}});
  std::vector<std::string> axles;
  for (std::size_t i = 0; i < axleCount(); ++i) axles.push_back("axle_" + std::to_string(i + 1));
  series_acceleration_ = out.declare({p + "sprung_acceleration", "m/s^2", "Vertical acceleration of each axle's sprung mass (up positive; 0 in static equilibrium)", axles});
  row_.assign(2 * axleCount(), 0.0);
  acc_row_.assign(axleCount(), 0.0);
}

void MovingSprungMasses::recordOutputs(OutputRecorder& out) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < axleCount(); ++i)
    for (int r = 0; r < 2; ++r) {
      const double f = contactForce(i, r);
      row_[2 * i + static_cast<std::size_t>(r)] = f;
      lo = std::min(lo, f);
      hi = std::max(hi, f);
    }
  out.record(series_force_, row_);
  const double ex[2] = {lo, hi};
  out.record(series_extrema_, std::span<const double>(ex, 2));
  double rlo = std::numeric_limits<double>::infinity(), rhi = -rlo;
  for (std::size_t i = 0; i < axleCount(); ++i)
    for (int r = 0; r < 2; ++r) {
      const double w = model_.railAt(i, r, time());
      rlo = std::min(rlo, w);
      rhi = std::max(rhi, w);
    }
  const double rex[2] = {rlo, rhi};
  out.record(series_rail_, std::span<const double>(rex, 2));
  const double x = axlePosition(0, time());
  out.record(series_position_, std::span<const double>(&x, 1));
  for (std::size_t i = 0; i < axleCount(); ++i) acc_row_[i] = sprungAcceleration(i);
  out.record(series_acceleration_, acc_row_);
}

double MovingSprungMasses::sprungAcceleration(std::size_t axle) const {
  const SprungMassAxle& a = model_.config().axle;
  const Index w = model_.wheelDof(axle), s = model_.sprungDof(axle);
  const auto q = displacement();
  const auto v = velocity();
  const double suspension = a.suspension_stiffness * (q(w) - q(s)) + a.suspension_damping * (v(w) - v(s));
  return suspension / a.sprung_mass - model_.config().gravity;
}

void MovingSprungMasses::saveState(StateArchive& archive) const {
  archive.putReal(name() + "/t0", t0_);
  integrator_->saveState(archive, name() + "/");
}

void MovingSprungMasses::loadState(const StateArchive& archive) {
  t0_ = archive.real(name() + "/t0");
  integrator_->loadState(archive, name() + "/");
}

}  // namespace hstsim::moving_loads
