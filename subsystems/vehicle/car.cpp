#include "subsystems/vehicle/car.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <numbers>
#include <stdexcept>

#include "hstsim/core/error.hpp"
#include "subsystems/line/line_sections.hpp"

namespace hstsim::vehicle {

Car::Car(std::string name, const CarModel& model, const line::Alignment& alignment, const line::TrackIrregularity* irregularity,
         double start, double speed, const CarIntegratorSettings& settings, double deceleration, double irregularity_ramp)
    : name_(std::move(name)), model_(model), alignment_(alignment), irregularity_(irregularity), start_(start), speed_(speed),
      deceleration_(deceleration), ramp_(irregularity_ramp),
      friction_scale_(model.wheelsets().size(), 1.0), settings_(settings), rail_input_(2 * model.wheelsets().size()), external_(static_cast<std::size_t>(model.bodyCount()), BodyLoad{}),
      external_modal_(static_cast<std::size_t>(model.modeCount()), 0.0),
      attached_(external_.size(), BodyLoad{}), attached_modal_(external_modal_.size(), 0.0), combined_(external_.size(), BodyLoad{}),
      combined_modal_(external_modal_.size(), 0.0), ws_(model.makeWorkspace()) {
  if (!(speed > 0)) throw InputError(name_ + ": speed must be > 0");
  if (!(deceleration >= 0)) throw InputError(name_ + ": deceleration must be >= 0");
  if (!(irregularity_ramp >= 0)) throw InputError(name_ + ": irregularity_ramp must be >= 0");
  const Index n = model_.dofCount(), m = model_.internalCount();
  q_ = v_ = a_ = a_prev_ = Vector::Zero(n);
  z_ = zdot_ = zdot_prev_ = Vector::Zero(m);
  y_ = Vector::Zero(2 * n + m);
  if (settings_.method == CarIntegration::kBdf) {
    OdeSettings o;
    o.rtol = settings_.rtol;
    o.max_step = settings_.max_step;
    o.atol = Vector::Constant(2 * n + m, settings_.atol_displacement);
    o.atol.segment(n, n).setConstant(settings_.atol_velocity);
    ode_ = std::make_unique<OdeIntegrator>(name_, static_cast<const FirstOrderSystem&>(*this), o);
  }
}

void Car::setInitialState(const Vector& q, const Vector& v) {
  if (q.size() != q_.size() || v.size() != v_.size()) throw std::invalid_argument(name_ + ": initial state of the wrong size");
  q_ = q;
  v_ = v;
}

void Car::setFrameMotion(double t0, double chainage, double speed, double acceleration) {
  free_ = {true, t0, chainage, speed, acceleration};
}

void Car::setFrictionZones(const line::FrictionZones* zones) {
  zones_ = zones && !zones->empty() ? zones : nullptr;
  friction_effective_.assign(friction_scale_.size(), 1.0);
}

const double* Car::frictionAt(double t) const {
  if (!zones_) return friction_scale_.data();
  const double s = chainageAt(t);
  const auto& ws = model_.wheelsets();
  const auto& bodies = model_.description().bodies;
  for (std::size_t w = 0; w < ws.size(); ++w)
    friction_effective_[w] = friction_scale_[w] * zones_->at(s + bodies[static_cast<std::size_t>(ws[w])].x0);
  return friction_effective_.data();
}

void Car::rampAt(double t, double& f, double& df) const {
  const double run = chainageAt(t) - start_;
  f = 1.0, df = 0.0;
  if (ramp_ > 0.0 && run < ramp_) {
    const double u = std::max(run, 0.0) / ramp_;
    f = 0.5 - 0.5 * std::cos(std::numbers::pi * u);
    df = run > 0.0 ? 0.5 * std::numbers::pi / ramp_ * std::sin(std::numbers::pi * u) : 0.0;
  }
}

void Car::evaluateAt(double t, const double* q, const double* v, const double* z, double* a, double* zdot) const {
  evaluate(t, q, v, z, external_.data(), external_modal_.data(), a, zdot);
}

int Car::attachedSlot(const std::string& owner) {
  for (std::size_t i = 0; i < slots_.size(); ++i)
    if (slots_[i].owner == owner) return static_cast<int>(i);
  slots_.push_back({owner, std::vector<BodyLoad>(external_.size(), BodyLoad{}), std::vector<double>(external_modal_.size(), 0.0)});
  return static_cast<int>(slots_.size() - 1);
}

void Car::sumAttached() const {
  // Slot 0 first, then the others in their order: one slot is its loads bitwise.
  for (std::size_t i = 0; i < attached_.size(); ++i) {
    attached_[i] = slots_.empty() ? BodyLoad{} : slots_[0].loads[i];
    for (std::size_t s = 1; s < slots_.size(); ++s)
      for (std::size_t k = 0; k < 6; ++k) attached_[i][k] += slots_[s].loads[i][k];
  }
  for (std::size_t k = 0; k < attached_modal_.size(); ++k) {
    attached_modal_[k] = slots_.empty() ? 0.0 : slots_[0].modal[k];
    for (std::size_t s = 1; s < slots_.size(); ++s) attached_modal_[k] += slots_[s].modal[k];
  }
}

const std::vector<BodyLoad>& Car::attachedLoads() const {
  sumAttached();
  return attached_;
}

const std::vector<double>& Car::attachedModalLoads() const {
  sumAttached();
  return attached_modal_;
}

void Car::evaluate(double t, const double* q, const double* v, const double* z, const BodyLoad* external, const double* external_modal, double* a,
                   double* zdot) const {
  try {
    // Prescribed motion: the run ends where the speed does. Free frames (a train's own motion)
    // may come to rest (multibody_train.cpp stops them at V = 0 rather than reversing them; the
    // contact then needs wheel_rail.creep_speed_floor), to the rounding of V0 + A τ.
    if (free_.on ? speedAt(t) < -1e-9 : !(speedAt(t) > 0))
      throw std::runtime_error("the car has come to a stop (speed " + std::to_string(speedAt(t)) + " m/s)");
    double f, df;
    rampAt(t, f, df);
    if (!slots_.empty()) {
      sumAttached();
      for (std::size_t i = 0; i < combined_.size(); ++i)
        for (std::size_t k = 0; k < 6; ++k) combined_[i][k] = (external ? external[i][k] : 0.0) + attached_[i][k];
      for (std::size_t k = 0; k < combined_modal_.size(); ++k) combined_modal_[k] = (external_modal ? external_modal[k] : 0.0) + attached_modal_[k];
      external = combined_.data();
      external_modal = combined_modal_.data();
    }
    model_.evaluate(alignment_, irregularity_, chainageAt(t), speedAt(t), frameAcceleration(), rail_input_.data(), q, v, z, a, zdot, ws_, f, df,
                    external, external_modal_.empty() ? nullptr : external_modal, frictionAt(t));
  } catch (const SolverError&) {
    throw;
  } catch (const std::exception& e) {
    throw SolverError(name_, t, 0, e.what());
  }
}

void Car::rhs(double t, const double* y, double* ydot) const {
  const Index n = model_.dofCount();
  for (Index i = 0; i < n; ++i) ydot[i] = y[n + i];
  double f, df;
  rampAt(t, f, df);
  const BodyLoad* external = external_.data();
  const double* external_modal = external_modal_.data();
  if (!slots_.empty()) {
    sumAttached();
    for (std::size_t i = 0; i < combined_.size(); ++i)
      for (std::size_t k = 0; k < 6; ++k) combined_[i][k] = external_[i][k] + attached_[i][k];
    for (std::size_t k = 0; k < combined_modal_.size(); ++k) combined_modal_[k] = external_modal_[k] + attached_modal_[k];
    external = combined_.data();
    external_modal = combined_modal_.data();
  }
  model_.evaluate(alignment_, irregularity_, chainageAt(t), speedAt(t), frameAcceleration(), rail_input_.data(), y, y + n, y + 2 * n, ydot + n,
                  ydot + 2 * n, ws_, f, df, external, external_modal_.empty() ? nullptr : external_modal, frictionAt(t));
}

void Car::initialize(double t0) {
  t_ = t0;
  z_.setZero();
  derailment_ = {};
  evaluateAt(t_, q_.data(), v_.data(), z_.data(), a_.data(), zdot_.data());
  checkDerailment();
  has_previous_ = false;
  if (ode_) {
    y_ << q_, v_, z_;
    ode_->reinit(t_, y_);
  }
}

void Car::beginSegment(double t) {
  if (ode_) ode_->restart(t);
}

void Car::zhaiStep(double t_new) {
  predictStep(t_new);
  finishStep();
}

void Car::predictStep(double t_new) {
  const double dt = settings_.step;  // t_new − t_ up to the round-off of t (advanceTo checks the macro step)
  // ψ = φ = ½, and 0 on the first step (no A_{n−1} yet).
  const double psi = has_previous_ ? 0.5 : 0.0, phi = psi, dt2 = dt * dt;
  const Index n = q_.size();
  for (Index i = 0; i < n; ++i) {
    const double an = a_(i), ap = a_prev_(i);
    q_(i) += v_(i) * dt + (0.5 + psi) * an * dt2 - psi * ap * dt2;
    v_(i) += (1.0 + phi) * an * dt - phi * ap * dt;
    a_prev_(i) = an;
  }
  for (Index i = 0; i < z_.size(); ++i) {
    const double zn = zdot_(i);
    z_(i) += ((1.0 + phi) * zn - phi * zdot_prev_(i)) * dt;
    zdot_prev_(i) = zn;
  }
  has_previous_ = true;
  t_ = t_new;
}

void Car::finishStep() {
  evaluateAt(t_, q_.data(), v_.data(), z_.data(), a_.data(), zdot_.data());
  ++steps_;
  checkDerailment();
}

double Car::wheelLift(std::size_t w, int side) const {
  const WheelForces& f = ws_.contact[w].wheel[static_cast<std::size_t>(side)];
  return f.normal > 0.0 ? 0.0 : std::max(0.0, -f.approach);
}

void Car::checkDerailment() {
  if (derailment_.occurred) return;
  const WheelRailContactModel& contact = model_.contact();
  for (std::size_t w = 0; w < ws_.contact.size(); ++w) {
    const WheelsetForces& f = ws_.contact[w];
    Derailment d;
    if (f.beyond_range) {
      // The flange-side wheel: a wheelset displaced to the left presses its left flange.
      d = {true, Derailment::Kind::kFlangeClimb, static_cast<int>(w), f.lateral > 0.0 ? 0 : 1, t_, chainageAt(t_), f.lateral,
           contact.lateralRange()};
    } else {
      for (int side = 0; side < 2 && !d.occurred; ++side)
        if (const double lift = wheelLift(w, side); lift > contact.flangeHeight())
          d = {true, Derailment::Kind::kWheelLift, static_cast<int>(w), side, t_, chainageAt(t_), lift, contact.flangeHeight()};
    }
    if (d.occurred) {
      derailment_ = d;
      return;
    }
  }
}

void Car::setState(double t, const double* q, const double* v, const double* z) {
  t_ = t;
  q_ = Eigen::Map<const Vector>(q, q_.size());
  v_ = Eigen::Map<const Vector>(v, v_.size());
  z_ = Eigen::Map<const Vector>(z, z_.size());
  evaluateAt(t_, q_.data(), v_.data(), z_.data(), a_.data(), zdot_.data());
  checkDerailment();
}

void Car::pullState() {
  const Index n = model_.dofCount(), m = model_.internalCount();
  const Vector& y = ode_->state();
  q_ = y.head(n);
  v_ = y.segment(n, n);
  z_ = y.tail(m);
  evaluateAt(t_, q_.data(), v_.data(), z_.data(), a_.data(), zdot_.data());
  checkDerailment();
}

void Car::advanceTo(double t_end) {
  if (ode_) {
    ode_->advanceTo(t_end);
    t_ = t_end;
    pullState();
    return;
  }
  const double span = t_end - t_;
  const long steps = std::lround(span / settings_.step);
  if (steps < 1 || std::abs(steps * settings_.step - span) > 1e-9 * std::max(span, 1e-12))
    throw SolverError(name_, t_, 0, "the macro step is not a multiple of the vehicle's zhai step");
  const double t0 = t_;
  for (long k = 1; k <= steps; ++k)
    zhaiStep(k == steps ? t_end : t0 + static_cast<double>(k) * settings_.step);  // no drift from repeated addition
}

void Car::saveState(StateArchive& a, const std::string& p) const {
  auto put = [&](const char* key, const Vector& x) { a.putReals(p + key, std::span<const double>(x.data(), static_cast<std::size_t>(x.size()))); };
  a.putReal(p + "time", t_);
  put("q", q_), put("v", v_), put("z", z_), put("a_prev", a_prev_), put("zdot_prev", zdot_prev_);
  a.putInt(p + "has_previous", has_previous_ ? 1 : 0);
  std::vector<double> rails;
  for (const auto& r : rail_input_) rails.insert(rails.end(), {r.lateral, r.vertical, r.lateral_velocity, r.vertical_velocity});
  a.putReals(p + "rail_input", rails);
  std::vector<double> longitudinal;
  for (const auto& r : rail_input_) longitudinal.push_back(r.longitudinal_velocity);
  a.putReals(p + "rail_input_longitudinal", longitudinal);
  std::vector<double> loads;
  for (const auto& l : external_) loads.insert(loads.end(), l.begin(), l.end());
  a.putReals(p + "external_load", loads);
  if (!external_modal_.empty()) a.putReals(p + "external_modal_load", external_modal_);
  for (const AttachedSlot& slot : slots_) {  // the accelerations at the checkpoint were evaluated with them
    std::vector<double> att;
    for (const auto& l : slot.loads) att.insert(att.end(), l.begin(), l.end());
    a.putReals(p + "attached_load/" + slot.owner, att);
    if (!slot.modal.empty()) a.putReals(p + "attached_modal_load/" + slot.owner, slot.modal);
  }
  if (free_.on) {
    a.putReals(p + "frame_motion", std::vector<double>{free_.t0, free_.chainage, free_.speed, free_.acceleration});
    a.putReals(p + "friction_scale", friction_scale_);
  }
  if (derailment_.occurred) {
    const Derailment& d = derailment_;
    a.putInts(p + "derailment/ints", std::vector<std::int64_t>{static_cast<std::int64_t>(d.kind), d.wheelset, d.side});
    a.putReals(p + "derailment/reals", std::vector<double>{d.time, d.chainage, d.value, d.limit});
  }
}

void Car::loadState(const StateArchive& a, const std::string& p) {
  auto get = [&](const char* key, Vector& x) {
    const auto& r = a.reals(p + key, x.size());
    x = Eigen::Map<const Vector>(r.data(), x.size());
  };
  t_ = a.real(p + "time");
  get("q", q_), get("v", v_), get("z", z_), get("a_prev", a_prev_), get("zdot_prev", zdot_prev_);
  has_previous_ = a.integer(p + "has_previous") != 0;
  const auto& rails = a.reals(p + "rail_input", static_cast<std::int64_t>(4 * rail_input_.size()));
  for (std::size_t i = 0; i < rail_input_.size(); ++i)
    rail_input_[i] = {rails[4 * i], rails[4 * i + 1], rails[4 * i + 2], rails[4 * i + 3]};
  // Checkpoints written before the rails' longitudinal velocity reached the cars have none: zero.
  if (a.has(p + "rail_input_longitudinal")) {
    const auto& lon = a.reals(p + "rail_input_longitudinal", static_cast<std::int64_t>(rail_input_.size()));
    for (std::size_t i = 0; i < rail_input_.size(); ++i) rail_input_[i].longitudinal_velocity = lon[i];
  }
  const auto& loads = a.reals(p + "external_load", static_cast<std::int64_t>(6 * external_.size()));
  for (std::size_t i = 0; i < external_.size(); ++i)
    for (std::size_t k = 0; k < 6; ++k) external_[i][k] = loads[6 * i + k];
  if (!external_modal_.empty()) {
    const auto& modal = a.reals(p + "external_modal_load", static_cast<std::int64_t>(external_modal_.size()));
    external_modal_.assign(modal.begin(), modal.end());
  }
  for (AttachedSlot& slot : slots_) {  // the couplings that own them have asked for their slots again
    const auto& att = a.reals(p + "attached_load/" + slot.owner, static_cast<std::int64_t>(6 * slot.loads.size()));
    for (std::size_t i = 0; i < slot.loads.size(); ++i)
      for (std::size_t k = 0; k < 6; ++k) slot.loads[i][k] = att[6 * i + k];
    if (!slot.modal.empty()) {
      const auto& modal = a.reals(p + "attached_modal_load/" + slot.owner, static_cast<std::int64_t>(slot.modal.size()));
      slot.modal.assign(modal.begin(), modal.end());
    }
  }
  if (a.has(p + "frame_motion")) {
    const auto& m = a.reals(p + "frame_motion", 4);
    free_ = {true, m[0], m[1], m[2], m[3]};
    const auto& fs = a.reals(p + "friction_scale", static_cast<std::int64_t>(friction_scale_.size()));
    friction_scale_.assign(fs.begin(), fs.end());
  }
  derailment_ = {};
  if (a.has(p + "derailment/ints")) {
    const auto& i = a.ints(p + "derailment/ints", 3);
    const auto& r = a.reals(p + "derailment/reals", 4);
    derailment_ = {true, static_cast<Derailment::Kind>(i[0]), static_cast<int>(i[1]), static_cast<int>(i[2]), r[0], r[1], r[2], r[3]};
  }
  evaluateAt(t_, q_.data(), v_.data(), z_.data(), a_.data(), zdot_.data());
  if (ode_) {
    y_ << q_, v_, z_;
    ode_->reinit(t_, y_);
  }
}

IntegratorStatistics Car::statistics() const {
  if (ode_) return ode_->statistics();
  IntegratorStatistics s;
  s.steps = steps_;
  s.residual_evaluations = steps_ + 1;
  return s;
}

}  // namespace hstsim::vehicle
