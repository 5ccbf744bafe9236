#include "subsystems/train/multibody_train.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <span>

#include "hstsim/core/error.hpp"
#include "subsystems/train/cyclic_sweep.hpp"
#include "subsystems/vehicle/track_frame.hpp"

namespace hstsim::train {

using vehicle::add;
using vehicle::BodyLoad;
using vehicle::cross;
using vehicle::scale;
using vehicle::sub;
using vehicle::Vec3;

// The whole train as one first-order system for CVODE (scheme monolithic): per car its
// [q, v, z], then the car-end damper strokes.
class MultibodyTrain::WholeTrainSystem final : public FirstOrderSystem {
 public:
  explicit WholeTrainSystem(MultibodyTrain& train) : train_(train) {
    Index o = 0;
    for (const auto& c : train_.cars_) {
      offset_.push_back(o);
      o += 2 * c->model().dofCount() + c->model().internalCount();
    }
    strokes_ = o;
    size_ = o + static_cast<Index>(train_.stroke_.size());
  }
  Index size() const override { return size_; }
  Index offset(std::size_t car) const { return offset_[car]; }
  Index strokes() const { return strokes_; }

  void rhs(double t, const double* y, double* ydot) const override {
    MultibodyTrain& tr = train_;
    const std::size_t n = tr.cars_.size(), m = tr.damper_y_.size();
    for (std::size_t e = 0; e + 1 < n; ++e) {
      const double *qf = y + offset_[e], *qr = y + offset_[e + 1];
      const Index nf = tr.cars_[e]->model().dofCount(), nr = tr.cars_[e + 1]->model().dofCount();
      tr.evaluateEnd(e, t, qf, qf + nf, qr, qr + nr, y + strokes_ + static_cast<Index>(e * m), tr.ends_[e], ydot + strokes_ + static_cast<Index>(e * m));
    }
    for (std::size_t i = 0; i < n; ++i) {
      tr.applyEndLoads(i, t, i > 0 ? &tr.ends_[i - 1] : nullptr, i + 1 < n ? &tr.ends_[i] : nullptr);
      vehicle::Car& c = *tr.cars_[i];
      const Index k = c.model().dofCount(), o = offset_[i];
      for (Index j = 0; j < k; ++j) ydot[o + j] = y[o + k + j];
      c.evaluate(t, y + o, y + o + k, y + o + 2 * k, c.externalLoad().data(), c.externalModalLoad().data(), ydot + o + k, ydot + o + 2 * k);
    }
  }

 private:
  MultibodyTrain& train_;
  std::vector<Index> offset_;
  Index strokes_ = 0, size_ = 0;
};

std::vector<double> endDamperPositions(const MultibodyTrainConfig& c) {
  if (c.connection.damper_count == 1) return {0.0};
  if (c.connection.damper_count == 2) return {c.attachment.damper_lateral, -c.attachment.damper_lateral};
  return {};
}

CarEndPoints findCarEndPoints(const vehicle::CarDescription& d, const MultibodyTrainConfig& c, std::size_t type, bool front) {
  CarEndPoints ep;
  if (!d.flexible || !c.car_types[type].flexible_carbody) return ep;
  const auto& modes = *c.car_types[type].flexible_carbody;
  const vehicle::CarBody& b = d.bodies[static_cast<std::size_t>(d.carbody)];
  auto find = [&](const Vec3& P, const std::string& what) {
    const int j = d.flexible->pointAt(P, modes.tolerance);
    if (j < 0) {
      char where[96];
      std::snprintf(where, sizeof where, "[%.4g, %.4g, %.4g]", P[0] + b.x0, P[1], P[2] + b.height);
      throw InputError("the modal file '" + modes.name + "' has no point at the " + what + " (car coordinates " + where + " m, within " +
                       std::to_string(modes.tolerance) + " m); scripts/carbody_beam_modes.py adds the car-end points of a train library file");
    }
    return j;
  };
  const double sign = front ? 1.0 : -1.0, half = 0.5 * c.car_spacing;
  const std::string end = front ? "front" : "rear";
  ep.coupler = find({sign * (half - c.attachment.coupler_pivot) - b.x0, 0.0, c.attachment.coupler_height - b.height}, end + " coupler pivot");
  const std::vector<double> ys = endDamperPositions(c);
  for (std::size_t k = 0; k < ys.size(); ++k) {
    char what[64];
    std::snprintf(what, sizeof what, "%s end damper at y = %.3g m", end.c_str(), ys[k]);
    ep.dampers[k] = find({sign * (half - c.attachment.damper_end) - b.x0, ys[k], c.attachment.damper_height - b.height}, what);
  }
  return ep;
}

std::string carEndPointsError(const MultibodyTrainConfig& c) {
  for (std::size_t t = 0; t < c.car_types.size(); ++t) {
    if (!c.car_types[t].flexible_carbody || !vehicle::flexibleCarbodyMismatch(c.car_types[t]).empty() ||
        !c.car_types[t].flexible_carbody->consistencyError().empty())
      continue;  // rigid, or reported by the car type's own check
    try {
      const vehicle::CarDescription d = vehicle::describeCar(c.car_types[t], "car");
      findCarEndPoints(d, c, t, true);
      findCarEndPoints(d, c, t, false);
    } catch (const InputError& e) {
      return "car type '" + c.car_types[t].name + "': " + e.what();
    }
  }
  return {};
}

MultibodyTrain::MultibodyTrain(std::string name, const MultibodyTrainConfig& config, const vehicle::WheelRailContactModel& contact,
                               const line::Alignment& alignment, const line::TrackIrregularity* irregularity)
    : Component(std::move(name)), config_(config), alignment_(alignment), free_(config.longitudinal_motion == LongitudinalMotion::kFree),
      damper_(config.connection.damper.asMaxwell()) {
  const auto& c = config_;
  damper_y_ = endDamperPositions(c);
  // One model per car type, and one for the held car's type with its carbody held.
  std::vector<int> model_of_type(c.car_types.size(), -1);
  int held_model = -1;
  auto makeModel = [&](std::size_t type, bool held) {
    vehicle::CarOptions options;
    options.wheelset_spin = c.wheelset_spin;
    options.hold_carbody_longitudinal = held;
    options.static_speed = c.speed;
    options.bearings_free_spin = c.longitudinal_motion == LongitudinalMotion::kFree;
    models_.push_back(std::make_unique<vehicle::CarModel>(
        vehicle::describeCar(c.car_types[type], "multibody_train.car_types[" + std::to_string(type) + "]"), contact, options));
    return static_cast<int>(models_.size()) - 1;
  };
  vehicle::CarIntegratorSettings car_settings = c.integrator;
  // Monolithic: the cars are state holders and evaluators; CVODE integrates the whole train.
  if (c.scheme == MultibodyScheme::kMonolithic) car_settings.method = vehicle::CarIntegration::kZhai;
  for (std::size_t i = 0; i < c.formation.size(); ++i) {
    std::size_t type = 0;
    while (c.car_types[type].name != c.formation[i]) ++type;
    int m;
    if (!free_ && static_cast<int>(i) == c.held_car) {
      if (held_model < 0) held_model = makeModel(type, true);
      m = held_model;
    } else {
      if (model_of_type[type] < 0) model_of_type[type] = makeModel(type, false);
      m = model_of_type[type];
    }
    cars_.push_back(std::make_unique<vehicle::Car>(this->name() + "/car_" + std::to_string(i + 1), *models_[static_cast<std::size_t>(m)],
                                                   alignment, irregularity, c.start - static_cast<double>(i) * c.car_spacing, c.speed,
                                                   car_settings, 0.0, c.irregularity_ramp));
  }
  ends_.resize(cars_.size() - 1);
  if (free_) {
    const double r0 = contact.rollingRadius();
    for (const auto& car : cars_)
      for (const vehicle::CarBody& b : car->model().description().bodies) effective_mass_ += b.mass + (b.wheelset ? b.inertia[1] / (r0 * r0) : 0.0);
  }
  if (c.traction) {
    std::vector<std::string> types;
    for (const auto& t : c.car_types) types.push_back(t.name);
    std::vector<vehicle::Car*> cars;
    double mass = 0;
    for (const auto& car : cars_) cars.push_back(car.get()), mass += car->model().totalMass();
    drives_ = std::make_unique<MultibodyDrives>(*c.traction, types, c.formation, cars, mass);
  }
  // Flexible carbodies: the modal points at the car-end attachments, so that the car-end loads
  // act on the modes and the attachments move with them.
  end_points_.resize(cars_.size());
  for (std::size_t i = 0; i < cars_.size(); ++i) {
    const auto& d = cars_[i]->model().description();
    if (!d.flexible) continue;
    std::size_t type = 0;
    while (c.car_types[type].name != c.formation[i]) ++type;
    try {
      if (i > 0) end_points_[i][0] = findCarEndPoints(d, c, type, true);
      if (i + 1 < cars_.size()) end_points_[i][1] = findCarEndPoints(d, c, type, false);
    } catch (const InputError& e) {
      throw InputError("multibody_train.car_types[" + std::to_string(type) + "].flexible_carbody.points: " + e.what());
    }
  }
  for (std::size_t e = 0; e < ends_.size(); ++e) {
    ends_[e].modal_front.assign(static_cast<std::size_t>(cars_[e]->model().modeCount()), 0.0);
    ends_[e].modal_rear.assign(static_cast<std::size_t>(cars_[e + 1]->model().modeCount()), 0.0);
  }
  stroke_.assign(ends_.size() * damper_y_.size(), 0.0);
  stroke_rate_ = stroke_rate_prev_ = stroke_;
  errors_.assign(static_cast<std::size_t>(c.partitions), nullptr);
  for (int g = 0; g + 1 < c.partitions; ++g) {
    Boundary B;
    B.front_car = partitionRange(cars_.size(), c.partitions, g).second - 1;
    B.rear_car = B.front_car + 1;
    const Index nf = cars_[B.front_car]->model().dofCount(), nr = cars_[B.rear_car]->model().dofCount();
    B.qf = B.vf = B.af = B.ghost_qf = B.ghost_vf = Vector::Zero(nf);
    B.qr = B.vr = B.ar = B.ghost_qr = B.ghost_vr = Vector::Zero(nr);
    B.z.assign(damper_y_.size(), 0.0);
    B.zdot = B.ghost_z = B.zdot_scratch = B.z;
    B.front_view = ends_[B.front_car];
    boundaries_.push_back(std::move(B));
  }
  std::size_t rows = 1;
  for (const auto& car : cars_) rows = std::max(rows, vehicle::carSeriesRowSize(car->model()));
  const std::size_t pantographs = c.traction && c.traction->electrical ? c.traction->electrical->pantographs.size() : 0;
  row_.assign(std::max({rows, ends_.size(), drives_ ? drives_->wheelsetCount() : std::size_t{0}, pantographs}), 0.0);
  if (c.scheme == MultibodyScheme::kMonolithic) {
    whole_ = std::make_unique<WholeTrainSystem>(*this);
    OdeSettings o;
    o.rtol = c.integrator.rtol;
    o.max_step = c.integrator.max_step;
    o.atol = Vector::Constant(whole_->size(), c.integrator.atol_displacement);
    for (std::size_t i = 0; i < cars_.size(); ++i)
      o.atol.segment(whole_->offset(i) + cars_[i]->model().dofCount(), cars_[i]->model().dofCount()).setConstant(c.integrator.atol_velocity);
    ode_ = std::make_unique<OdeIntegrator>(this->name(), *whole_, o);
  }
}

MultibodyTrain::~MultibodyTrain() = default;

void MultibodyTrain::evaluateEnd(std::size_t e, double t, const double* qf, const double* vf, const double* qr, const double* vr,
                                 const double* z, CarEndState& out, double* zdot) const {
  const vehicle::Car &front = *cars_[e], &rear = *cars_[e + 1];
  const auto& df = front.model().description();
  const auto& dr = rear.model().description();
  const int cf = df.carbody, cr = dr.carbody;
  const vehicle::CarBody &bf = df.bodies[static_cast<std::size_t>(cf)], &br = dr.bodies[static_cast<std::size_t>(cr)];
  const double V = front.frameMotionFree() ? front.speedAt(t) : config_.speed, L = config_.car_spacing;
  const double sf = front.chainageAt(t) + bf.x0, sr = rear.chainageAt(t) + br.x0;
  const vehicle::TrackFrame Tf = vehicle::trackFrame(alignment_.at(sf), V, 0.0), Tr = vehicle::trackFrame(alignment_.at(sr), V, 0.0);
  const vehicle::FramePlacement pl = vehicle::placeRelative(Tf, Tr, sr - sf, V);
  auto vec = [](const double* x, int body, int k) { return Vec3{x[6 * body + k], x[6 * body + k + 1], x[6 * body + k + 2]}; };
  const Vec3 uf = vec(qf, cf, 0), thf = vec(qf, cf, 3), duf = vec(vf, cf, 0), omf = vec(vf, cf, 3);
  const Vec3 ur = vec(qr, cr, 0), thr = vec(qr, cr, 3), dur = vec(vr, cr, 0), omr = vec(vr, cr, 3);
  // Flexible carbodies: the modal coordinates follow the bodies' DOFs; the attachment points of
  // this end on each (−1: rigid).
  const vehicle::FlexibleCarbody* flex_f = df.flexible ? &*df.flexible : nullptr;
  const vehicle::FlexibleCarbody* flex_r = dr.flexible ? &*dr.flexible : nullptr;
  const std::size_t nbf = df.bodies.size(), nbr = dr.bodies.size();
  const CarEndPoints& at_f = end_points_[e][1];
  const CarEndPoints& at_r = end_points_[e + 1][0];
  // Motion of a carbody point P (relative to its CoG, own axes; modal point j or −1) from its
  // nominal place, in the front carbody's frame (the car model's first-order point motion).
  auto frontPoint = [&](const Vec3& P, int j, Vec3& u, Vec3& du) {
    u = add(uf, cross(thf, P));
    du = add(duf, cross(omf, P));
    if (flex_f && j >= 0) u = add(u, flex_f->elastic(j, qf + 6 * nbf)), du = add(du, flex_f->elastic(j, vf + 6 * nbf));
  };
  auto rearPoint = [&](const Vec3& P, int j, Vec3& u, Vec3& du) {
    const Vec3 rel{P[0], P[1], br.height + P[2]};
    u = add(add(pl.e, cross(pl.dtheta, rel)), add(ur, cross(thr, P)));
    du = add(add(pl.de, cross(pl.ddtheta, rel)), add(dur, cross(omr, P)));
    if (flex_r && j >= 0) u = add(u, flex_r->elastic(j, qr + 6 * nbr)), du = add(du, flex_r->elastic(j, vr + 6 * nbr));
  };
  out.front.fill(0.0);
  out.rear.fill(0.0);
  std::fill(out.modal_front.begin(), out.modal_front.end(), 0.0);
  std::fill(out.modal_rear.begin(), out.modal_rear.end(), 0.0);
  // The generalised forces of a force F (body axes) at modal point j: Φ_k(j)·F.
  auto addModal = [](const vehicle::FlexibleCarbody* flex, int j, const Vec3& F, std::vector<double>& Q) {
    if (!flex || j < 0) return;
    const std::size_t nm = Q.size();
    for (std::size_t k = 0; k < nm; ++k) {
      const Vec3& phi = flex->displacement[static_cast<std::size_t>(j) * nm + k];
      Q[k] += phi[0] * F[0] + phi[1] * F[1] + phi[2] * F[2];
    }
  };
  // A force f (front frame axes) at P on the front carbody and −f at Q on the rear one.
  auto applyPair = [&](const Vec3& P, int jP, const Vec3& Q, int jQ, const Vec3& f) {
    const Vec3 mf = cross(add(P, cross(thf, P)), f);
    const Vec3 fr = scale(-1.0, sub(f, cross(pl.dtheta, f)));  // into the rear frame's axes
    const Vec3 mr = cross(add(Q, cross(thr, Q)), fr);
    for (int k = 0; k < 3; ++k) {
      out.front[static_cast<std::size_t>(k)] += f[static_cast<std::size_t>(k)];
      out.front[static_cast<std::size_t>(3 + k)] += mf[static_cast<std::size_t>(k)];
      out.rear[static_cast<std::size_t>(k)] += fr[static_cast<std::size_t>(k)];
      out.rear[static_cast<std::size_t>(3 + k)] += mr[static_cast<std::size_t>(k)];
    }
    addModal(flex_f, jP, f, out.modal_front);
    addModal(flex_r, jQ, fr, out.modal_rear);
  };

  // Coupler: a bar between the pivots; the law on the change of their distance, along the bar.
  const auto& at = config_.attachment;
  const double c = at.coupler_pivot;
  const Vec3 Pf{-(0.5 * L - c) - bf.x0, 0.0, at.coupler_height - bf.height};
  const Vec3 Pr{(0.5 * L - c) - br.x0, 0.0, at.coupler_height - br.height};
  Vec3 u1, du1, u2, du2;
  frontPoint(Pf, at_f.coupler, u1, du1);
  rearPoint(Pr, at_r.coupler, u2, du2);
  // Nominal pivot places in the front frame: −L/2 + c − x0 and −L/2 − c − x0 (x0 the front
  // carbody's CoG ahead of its car centre), 2c apart; u1, u2 are the motions from there.
  const Vec3 bar = add(Vec3{2.0 * c, 0.0, 0.0}, sub(u1, u2));
  const double len = std::sqrt(bar[0] * bar[0] + bar[1] * bar[1] + bar[2] * bar[2]);
  const Vec3 dir = scale(1.0 / len, bar);
  const Vec3 rate = sub(du1, du2);
  out.coupler_deflection = len - 2.0 * c;
  out.coupler_force = config_.connection.coupler.at(out.coupler_deflection, dir[0] * rate[0] + dir[1] * rate[1] + dir[2] * rate[2]);
  const Vec3 fc = scale(out.coupler_force, dir);
  out.coupler_lateral = fc[1];
  applyPair(Pf, at_f.coupler, Pr, at_r.coupler, fc);

  // End dampers along x.
  out.damper_force = 0.0;
  for (std::size_t k = 0; k < damper_y_.size(); ++k) {
    const double a = at.damper_end;
    const Vec3 Df{-(0.5 * L - a) - bf.x0, damper_y_[k], at.damper_height - bf.height};
    const Vec3 Dr{(0.5 * L - a) - br.x0, damper_y_[k], at.damper_height - br.height};
    frontPoint(Df, at_f.dampers[k], u1, du1);
    rearPoint(Dr, at_r.dampers[k], u2, du2);
    const double d = u1[0] - u2[0];
    const double F = damper_.force(d, z[k]);
    zdot[k] = damper_.strokeRate(d, z[k]);
    out.damper_force += F;
    applyPair(Df, at_f.dampers[k], Dr, at_r.dampers[k], Vec3{F, 0.0, 0.0});
  }
  out.longitudinal_force = fc[0] + out.damper_force;

  // Windshield: moments from the relative rotation (rear − front, front axes).
  const Vec3 rel = sub(add(thr, pl.dtheta), thf), rel_rate = sub(add(omr, pl.ddtheta), omf);
  const auto& w = config_.connection.windshield;
  const Vec3 M{0.0, w.moment(rel[1], rel_rate[1]), w.moment(rel[2], rel_rate[2])};
  out.windshield_pitch = M[1];
  out.windshield_yaw = M[2];
  out.relative_yaw = rel[2];
  const Vec3 Mr = sub(M, cross(pl.dtheta, M));
  for (int k = 0; k < 3; ++k) {
    out.front[static_cast<std::size_t>(3 + k)] -= M[static_cast<std::size_t>(k)];
    out.rear[static_cast<std::size_t>(3 + k)] += Mr[static_cast<std::size_t>(k)];
  }
}

void MultibodyTrain::applyEndLoads(std::size_t i, double t, const CarEndState* front_end, const CarEndState* rear_end) {
  vehicle::Car& c = *cars_[i];
  const auto cb = static_cast<std::size_t>(c.model().description().carbody);
  BodyLoad& l = c.externalLoad()[cb];
  l.fill(0.0);
  for (const ForceProgramme& f : config_.forces)
    if (f.car == static_cast<int>(i)) l[0] += f.at(t);
  if (drives_) l[0] += drives_->carbodyForce(i);  // Davis resistance
  if (front_end)
    for (std::size_t k = 0; k < 6; ++k) l[k] += front_end->rear[k];
  if (rear_end)
    for (std::size_t k = 0; k < 6; ++k) l[k] += rear_end->front[k];
  const std::span<double> modal = c.externalModalLoad();
  std::fill(modal.begin(), modal.end(), 0.0);
  for (std::size_t k = 0; k < modal.size(); ++k) {
    if (front_end) modal[k] += front_end->modal_rear[k];
    if (rear_end) modal[k] += rear_end->modal_front[k];
  }
}

void MultibodyTrain::initialize(double t0) {
  t_ = t0;
  t0_ = t0;
  has_previous_ = false;
  std::fill(stroke_.begin(), stroke_.end(), 0.0);
  if (free_) {
    frame_acceleration_ = 0.0;
    notch_ = 0.0;
    for (std::size_t i = 0; i < cars_.size(); ++i)
      cars_[i]->setFrameMotion(t0, config_.start - static_cast<double>(i) * config_.car_spacing, config_.speed, 0.0);
  }
  if (profile_ && ode_) throw InputError(name() + ": a speed profile needs scheme cyclic (the monolithic scheme is the constant-speed reference)");
  if (!free_ && profile_) {
    // The frames at the profile's speed from here on (the speed at t0 is the case's, checked equal
    // to the profile's); the acceleration at t0 is the profile's own rate V dV/ds, so the cars'
    // initial accelerations carry its inertial loads. Each advance then sets the step's piece.
    const vehicle::Car& lead = *cars_.front();
    const double s = lead.chainageAt(t0), V = lead.speedAt(t0), ds = 1e-3;
    frame_acceleration_ = V * (profile_->at(s + ds) - profile_->at(s - ds)) / (2.0 * ds);
    for (auto& car : cars_) car->setFrameMotion(t0, car->chainageAt(t0), V, frame_acceleration_);
  }
  if (drives_) {
    drives_->initialize(config_.speed);
    torque_command_ = 0.0;
    if (free_ && profile_) lineSpeedTarget(t0, config_.speed);
    for (std::size_t i = 0; i < cars_.size(); ++i) drives_->setFriction(i, t0), drives_->applyLoads(i, torque_command_);
  }
  for (auto& c : cars_) c->initialize(t0);
  const std::size_t m = damper_y_.size();
  for (std::size_t e = 0; e < ends_.size(); ++e)
    evaluateEnd(e, t0, cars_[e]->q().data(), cars_[e]->v().data(), cars_[e + 1]->q().data(), cars_[e + 1]->v().data(), stroke_.data() + e * m,
                ends_[e], stroke_rate_.data() + e * m);
  for (std::size_t i = 0; i < cars_.size(); ++i) {
    applyEndLoads(i, t0, i > 0 ? &ends_[i - 1] : nullptr, i + 1 < cars_.size() ? &ends_[i] : nullptr);
    cars_[i]->initialize(t0);  // again, with the car-end loads
    if (drives_) drives_->rates(i, torque_command_);
  }
  if (ode_) {
    Vector y(whole_->size());
    for (std::size_t i = 0; i < cars_.size(); ++i) {
      const vehicle::Car& c = *cars_[i];
      const Index n = c.model().dofCount(), o = whole_->offset(i);
      y.segment(o, n) = c.q();
      y.segment(o + n, n) = c.v();
      y.segment(o + 2 * n, c.model().internalCount()) = c.internal();
    }
    y.tail(static_cast<Index>(stroke_.size())) = Eigen::Map<const Vector>(stroke_.data(), static_cast<Index>(stroke_.size()));
    ode_->reinit(t0, y);
  }
}

void MultibodyTrain::beginSegment(double t) {
  if (ode_) ode_->restart(t);
}

void MultibodyTrain::snapshotBoundaries() {
  const std::size_t m = damper_y_.size();
  for (Boundary& B : boundaries_) {
    const vehicle::Car &f = *cars_[B.front_car], &r = *cars_[B.rear_car];
    B.qf = f.q(), B.vf = f.v(), B.af = f.a();
    B.qr = r.q(), B.vr = r.v(), B.ar = r.a();
    for (std::size_t k = 0; k < m; ++k) B.z[k] = stroke_[B.front_car * m + k], B.zdot[k] = stroke_rate_[B.front_car * m + k];
  }
}

void MultibodyTrain::partitionStep(int g, double t_new, double tau, bool first) {
  const std::size_t n = cars_.size(), m = damper_y_.size();
  const int P = config_.partitions;
  const double dt = config_.integrator.step, phi = first ? 0.0 : 0.5;
  const auto [begin, end] = partitionRange(n, P, g);
  // Predict: the cars' new displacements and velocities, and the strokes of the car ends each
  // car owns (its front end).
  for (std::size_t i = begin; i < end; ++i) {
    cars_[i]->predictStep(t_new);
    if (drives_) {
      // The drives' states to t_new, their torques with the car's new spin (loads held over the
      // car's evaluation at t_new), the friction under its wheelsets there.
      drives_->predict(i, dt, first);
      drives_->setFriction(i, t_new);
      drives_->applyLoads(i, torque_command_);
    }
    if (i == 0) continue;
    for (std::size_t k = (i - 1) * m; k < i * m; ++k) {
      stroke_[k] += ((1.0 + phi) * stroke_rate_[k] - phi * stroke_rate_prev_[k]) * dt;
      stroke_rate_prev_[k] = stroke_rate_[k];
    }
  }
  // The neighbouring partitions' boundary cars, extrapolated from the macro step's start.
  auto extrapolate = [tau](const Vector& q, const Vector& v, const Vector& a, Vector& q_out, Vector& v_out) {
    for (Index j = 0; j < q.size(); ++j) {
      q_out(j) = q(j) + tau * (v(j) + 0.5 * tau * a(j));
      v_out(j) = v(j) + tau * a(j);
    }
  };
  Boundary* front_boundary = g > 0 ? &boundaries_[static_cast<std::size_t>(g - 1)] : nullptr;
  Boundary* rear_boundary = g + 1 < P ? &boundaries_[static_cast<std::size_t>(g)] : nullptr;
  if (front_boundary) extrapolate(front_boundary->qf, front_boundary->vf, front_boundary->af, front_boundary->ghost_qf, front_boundary->ghost_vf);
  if (rear_boundary) {
    extrapolate(rear_boundary->qr, rear_boundary->vr, rear_boundary->ar, rear_boundary->ghost_qr, rear_boundary->ghost_vr);
    for (std::size_t k = 0; k < m; ++k) rear_boundary->ghost_z[k] = rear_boundary->z[k] + tau * rear_boundary->zdot[k];
  }
  // Car ends from the new states: the partition's own ends and its front boundary end (owned by
  // its first car), and its view of the rear boundary end.
  for (std::size_t i = std::max<std::size_t>(begin, 1); i < end; ++i) {
    const std::size_t e = i - 1;
    const bool ghost = i == begin;
    const double* qf = ghost ? front_boundary->ghost_qf.data() : cars_[e]->q().data();
    const double* vf = ghost ? front_boundary->ghost_vf.data() : cars_[e]->v().data();
    evaluateEnd(e, t_new, qf, vf, cars_[i]->q().data(), cars_[i]->v().data(), stroke_.data() + e * m, ends_[e], stroke_rate_.data() + e * m);
  }
  if (rear_boundary)
    evaluateEnd(end - 1, t_new, cars_[end - 1]->q().data(), cars_[end - 1]->v().data(), rear_boundary->ghost_qr.data(), rear_boundary->ghost_vr.data(),
                rear_boundary->ghost_z.data(), rear_boundary->front_view, rear_boundary->zdot_scratch.data());
  // Finish: each car's accelerations with its car-end loads.
  for (std::size_t i = begin; i < end; ++i) {
    const CarEndState* rear_end = i + 1 < n ? (i + 1 == end && rear_boundary ? &rear_boundary->front_view : &ends_[i]) : nullptr;
    applyEndLoads(i, t_new, i > 0 ? &ends_[i - 1] : nullptr, rear_end);
    cars_[i]->finishStep();
    if (drives_) drives_->rates(i, torque_command_);
  }
}

std::size_t MultibodyTrain::pantographCount() const {
  return config_.traction && config_.traction->electrical ? config_.traction->electrical->pantographs.size() : 0;
}

double MultibodyTrain::pantographChainage(std::size_t k) const {
  const traction::PantographPlace& p = config_.traction->electrical->pantographs.at(k);
  return cars_[static_cast<std::size_t>(p.car)]->chainageAt(t_) + p.offset;
}

double MultibodyTrain::relativeForce() const {
  const double r0 = cars_.front()->model().contact().rollingRadius();
  double f = 0;
  for (const auto& car : cars_) {
    const auto& bodies = car->model().description().bodies;
    const bool spin = car->model().options().wheelset_spin;
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      f += bodies[b].mass * car->a()(static_cast<Index>(6 * b));
      if (bodies[b].wheelset && spin) f += bodies[b].inertia[1] / r0 * car->a()(static_cast<Index>(6 * b + 4));
    }
  }
  return f;
}

double MultibodyTrain::relativeMomentum() const {
  const double r0 = cars_.front()->model().contact().rollingRadius();
  double p = 0;
  for (const auto& car : cars_) {
    const auto& bodies = car->model().description().bodies;
    const bool spin = car->model().options().wheelset_spin;
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      p += bodies[b].mass * car->v()(static_cast<Index>(6 * b));
      if (bodies[b].wheelset && spin) p += bodies[b].inertia[1] / r0 * car->v()(static_cast<Index>(6 * b + 4));
    }
  }
  return p;
}

// The frames may move in any way: the cars' equations carry the frames' acceleration exactly.
// They are made to follow the train's mean motion, so that the bodies' motion relative to them
// stays small (the car model is linearised about its frames, and the irregularity is sampled
// at the frames' chainage): for each macro step a constant acceleration
//   A ← A + [Σ m a_x + Σ (J/r0) a_spin] / M_eff + [Σ m v_x + Σ (J/r0) v_spin] / (M_eff h),
// from the relative accelerations and velocities at the step's start. The first term is the
// part of the train's acceleration the frames missed (the relative accelerations are
// (a_train − A) for every body when the train accelerates as a whole, (a_train − A)/r0 for
// every spin); the second returns the relative momentum the last step's constant A left
// (deadbeat in one step, so the relative speed does not wander). Serial, in car order: the same
// bits for any thread count and partitioning of the same cars.
double MultibodyTrain::lineSpeedTarget(double t, double speed) {
  // The train's front and rear: the lead car's front and the last car's rear coupler planes.
  const double half = 0.5 * config_.car_spacing;
  return drives_->lineSpeedNotch(*profile_, cars_.front()->chainageAt(t) + half, cars_.back()->chainageAt(t) - half, speed, &permitted_, &target_);
}

void MultibodyTrain::prescribeFrameMotion(double t, double h) {
  // A = (V(s + (V + A h / 2) h) - V) / h by fixed-point iteration from A = 0: it contracts by
  // |dV/ds| h / 2 (1e-5 for 0.01 1/s and 1 ms), so four iterations reach round-off. The speed at
  // each step's end is then the profile's at the lead car's chainage there (no drift); inside the
  // step it is linear in time, against the exact motion on a piece, V e^{k t}: a difference of
  // O(k^2 V h^2), 1e-10 m/s. Serial and from the cars' state only: the same bits on a restart.
  const vehicle::Car& lead = *cars_.front();
  const double s = lead.chainageAt(t), V = lead.speedAt(t);
  double A = 0.0;
  for (int k = 0; k < 4; ++k) A = (profile_->at(s + (V + 0.5 * A * h) * h) - V) / h;
  frame_acceleration_ = A;
  for (auto& car : cars_) car->setFrameMotion(t, car->chainageAt(t), V, A);
}

void MultibodyTrain::updateFrameMotion(double t, double h) {
  frame_acceleration_ += (relativeForce() + relativeMomentum() / h) / effective_mass_;
  // The frames stop at rest rather than reverse (a braked train at a standstill: the bodies'
  // motion about rest is relative to them, exactly as at speed); V0 + A τ rounds to ±ulp.
  double V = cars_.front()->speedAt(t);
  if (V <= 1e-12 && frame_acceleration_ < 0.0) V = 0.0, frame_acceleration_ = 0.0;
  else if (V + frame_acceleration_ * h < 0.0) frame_acceleration_ = -V / h;
  for (auto& car : cars_) car->setFrameMotion(t, car->chainageAt(t), V, frame_acceleration_);
  if (drives_) {
    const double target = profile_ && drives_->config().line_speed ? lineSpeedTarget(t, V) : drives_->notchTarget(t, cars_.front()->chainageAt(t), V);
    // The longitudinal train's applied-notch law (rate-limited first-order approach), one
    // explicit step per macro step; the torque command and the brakes' demand are held over the step.
    const double step = std::clamp((target - notch_) / 0.1, -drives_->notchRate(), drives_->notchRate()) * h;
    notch_ = std::abs(step) < std::abs(target - notch_) ? notch_ + step : target;
    drives_->updateSupply(t, h);
    torque_command_ = drives_->command(t, h, notch_, V);
  }
}

void MultibodyTrain::pushMonolithicState() {
  const Vector& y = ode_->state();
  const std::size_t m = damper_y_.size();
  for (std::size_t k = 0; k < stroke_.size(); ++k) stroke_[k] = y(whole_->strokes() + static_cast<Index>(k));
  for (std::size_t e = 0; e < ends_.size(); ++e) {
    const double *qf = y.data() + whole_->offset(e), *qr = y.data() + whole_->offset(e + 1);
    evaluateEnd(e, t_, qf, qf + cars_[e]->model().dofCount(), qr, qr + cars_[e + 1]->model().dofCount(), stroke_.data() + e * m, ends_[e],
                stroke_rate_.data() + e * m);
  }
  for (std::size_t i = 0; i < cars_.size(); ++i) {
    applyEndLoads(i, t_, i > 0 ? &ends_[i - 1] : nullptr, i + 1 < cars_.size() ? &ends_[i] : nullptr);
    const Index n = cars_[i]->model().dofCount(), o = whole_->offset(i);
    cars_[i]->setState(t_, y.data() + o, y.data() + o + n, y.data() + o + 2 * n);
  }
}

void MultibodyTrain::advance(double t, double h) {
  const double t_end = t + h;
  if (ode_) {
    ode_->advanceTo(t_end);
    t_ = t_end;
    pushMonolithicState();
    return;
  }
  const double step = config_.integrator.step;
  const long steps = std::lround(h / step);
  if (steps < 1 || std::abs(static_cast<double>(steps) * step - h) > 1e-9 * h)
    throw SolverError(name(), t, 0, "the macro step is not a multiple of the train's zhai step");
  if (free_) updateFrameMotion(t, h);
  else if (profile_) prescribeFrameMotion(t, h);
  snapshotBoundaries();
  const int P = config_.partitions;
  std::fill(errors_.begin(), errors_.end(), nullptr);
  const bool started = has_previous_;
#pragma omp parallel for schedule(static) if (P > 1)
  for (int g = 0; g < P; ++g) {
    try {
      for (long k = 1; k <= steps; ++k) {
        const double t_new = k == steps ? t_end : t + static_cast<double>(k) * step;
        partitionStep(g, t_new, t_new - t, !started && k == 1);
      }
    } catch (...) {
      errors_[static_cast<std::size_t>(g)] = std::current_exception();
    }
  }
  for (const auto& e : errors_)
    if (e) std::rethrow_exception(e);  // the front-most partition's error: the same for any thread count
  has_previous_ = true;
  steps_ += steps;
  t_ = t_end;
}

void MultibodyTrain::declareOutputs(OutputRecorder& out) {
  car_series_.clear();
  for (const auto& c : cars_) car_series_.push_back(vehicle::declareCarSeries(out, *c));
  const std::string p = name() + "/";
  if (free_ && profile_ && drives_ && drives_->config().line_speed)
    line_speed_series_ = out.declare({p + "line_speed", "m/s", "The line-speed driver: the permitted speed (line.speed_profile over the train's length and its braking curves ahead) and the driver's target",
                                      {"permitted", "target"}});
  if (free_ || profile_)
    frame_series_ = out.declare({p + "frame_motion", "SI", "Free longitudinal motion: the frames' speed (m/s) and acceleration (m/s^2), the lead car's chainage (m), the driver's applied notch (-)",
                                 {"speed", "acceleration", "lead_chainage", "notch"}});
  if (drives_) {
    std::vector<std::string> axles;
    for (std::size_t a = 0; a < drives_->axleCount(); ++a)
      axles.push_back("car_" + std::to_string(drives_->axle(a).car + 1) + "_axle_" + std::to_string(drives_->axle(a).wheelset + 1));
    const std::string q = p + "traction/";
    auto& s = traction_series_;
    s.motor_torque = out.declare({q + "motor_torque", "N*m", "Motor air-gap torque T_e", axles});
    s.axle_torque = out.declare({q + "axle_torque", "N*m", "Torque of the gear on the wheelset", axles});
    s.reaction = out.declare({q + "reaction_torque", "N*m", "Torque of the drive unit on the bogie frame, -(axle torque + rotor spin-up)", axles});
    s.reference = out.declare({q + "torque_reference", "N*m", "Torque command after the anti-slip factor", axles});
    s.slip_factor = out.declare({q + "slip_factor", "-", "Anti-slip torque factor", axles});
    s.slip_speed = out.declare({q + "slip_speed", "m/s", "Wheelset circumferential speed minus its speed over the rail", axles});
    s.creep_force = out.declare({q + "creep_force", "N", "Longitudinal creep force of the wheelset's two wheels (contact model)", axles});
    s.motor_speed = out.declare({q + "motor_speed", "rad/s", "Motor speed", axles});
    s.energy = out.declare({q + "energy", "J", "Train totals: air-gap work, gear and coupling losses, drive work on wheelsets and bogies, creep dissipation of all wheels, drives' stored energy, "
                                                 "disc brakes' dissipation, work against the Davis resistance",
                            {"airgap", "losses", "wheel_work", "creep_dissipation", "stored", "disc_brakes", "resistance"}});
    std::vector<std::string> wheelsets;
    for (std::size_t w = 0; w < drives_->wheelsetCount(); ++w)
      wheelsets.push_back("car_" + std::to_string(drives_->wheelset(w).car + 1) + "_wheelset_" + std::to_string(drives_->wheelset(w).wheelset + 1));
    s.disc_torque = out.declare({q + "disc_torque", "N*m", "Disc brake torque on each wheelset (its reaction on the bogie frame)", wheelsets});
    s.slide_factor = out.declare({q + "slide_factor", "-", "Wheel-slide protection's factor on each wheelset's disc torque", wheelsets});
    s.wheelset_slip = out.declare({q + "wheelset_slip", "m/s", "Each wheelset's circumferential speed minus its speed over the rail", wheelsets});
    s.brake = out.declare({q + "brake", "N", "Train totals: pneumatic demand after the brake cylinders' lag, electric brake commanded, disc brake force at the rail (sum of T_b/r0), Davis resistance",
                           {"pneumatic_demand", "electric_command", "disc_force", "resistance"}});
    if (drives_->config().electrical.has_value()) {
      std::vector<std::string> pans;
      for (std::size_t k = 0; k < pantographCount(); ++k) pans.push_back("pantograph_" + std::to_string(k + 1));
      s.supply = out.declare({q + "supply", "SI", "Pantograph power of the train (W), DC-link voltage (V), factor on the torque command (-)",
                              {"pantograph_power", "dc_voltage", "traction_factor"}});
      s.current = out.declare({q + "pantograph_current", "A", "Current through each pantograph (RMS at its held voltage; 0 without contact)", pans});
      s.voltage = out.declare({q + "pantograph_voltage", "V", "Voltage each pantograph holds (RMS: the network's last solve, else the nominal voltage)", pans});
      s.contact_loss = out.declare({q + "contact_loss", "%", "Share of the time since the start each pantograph has been without contact (EN 50317-like percentage of loss)", pans});
    }
  }
  std::vector<std::string> ends;
  for (std::size_t e = 0; e < ends_.size(); ++e) ends.push_back(std::to_string(e + 1) + "-" + std::to_string(e + 2));
  if (ends.empty()) return;
  end_series_.force = out.declare({p + "end_force", "N", "Longitudinal car-end force, coupler + end dampers (< 0 tension)", ends});
  end_series_.deflection = out.declare({p + "coupler_deflection", "m", "Change of the coupler's pivot distance (+ extension)", ends});
  end_series_.lateral = out.declare({p + "coupler_lateral_force", "N", "Lateral component of the coupler force on the front car (+ left)", ends});
  end_series_.yaw_moment = out.declare({p + "windshield_yaw_moment", "N*m", "Windshield moment about the vertical axis on the rear car", ends});
  end_series_.relative_yaw = out.declare({p + "relative_yaw", "rad", "Yaw of the rear carbody relative to the front one", ends});
}

void MultibodyTrain::recordOutputs(OutputRecorder& out) {
  for (std::size_t i = 0; i < cars_.size(); ++i) vehicle::recordCarSeries(out, *cars_[i], car_series_[i], row_);
  if (free_ || profile_) {
    const double r[4] = {frameSpeed(), frame_acceleration_, cars_.front()->chainageAt(t_), notch_};
    out.record(frame_series_, std::span<const double>(r, 4));
  }
  if (line_speed_series_ >= 0) {
    const double r[2] = {permitted_, target_};
    out.record(line_speed_series_, std::span<const double>(r, 2));
  }
  if (drives_) {
    const std::size_t na = drives_->axleCount();
    auto put = [&](int series, auto value) {
      for (std::size_t a = 0; a < na; ++a) row_[a] = value(a);
      out.record(series, std::span<const double>(row_.data(), na));
    };
    const MultibodyDrives& d = *drives_;
    put(traction_series_.motor_torque, [&](std::size_t a) { return d.axle(a).out.motor_torque; });
    put(traction_series_.axle_torque, [&](std::size_t a) { return d.axle(a).out.axle_torque; });
    put(traction_series_.reaction, [&](std::size_t a) { return d.axle(a).out.reaction_torque; });
    put(traction_series_.reference, [&](std::size_t a) { return d.axle(a).out.torque_reference; });
    put(traction_series_.slip_factor, [&](std::size_t a) { return d.state(a)[traction::kMountedSlipFactor]; });
    put(traction_series_.slip_speed, [&](std::size_t a) { return d.axle(a).slip_speed; });
    put(traction_series_.creep_force, [&](std::size_t a) { return d.axle(a).creep_force; });
    put(traction_series_.motor_speed, [&](std::size_t a) { return d.state(a)[traction::kMountedMotorSpeed]; });
    double e[7] = {0, 0, 0, 0, d.storedEnergy(), 0, 0};
    for (std::size_t a = 0; a < na; ++a)
      e[0] += d.energy(a, MultibodyDrives::kAirgap), e[1] += d.energy(a, MultibodyDrives::kLosses), e[2] += d.energy(a, MultibodyDrives::kWheelWork);
    for (std::size_t i = 0; i < cars_.size(); ++i) e[3] += d.creepDissipation(i), e[6] += d.resistanceWork(i);
    double disc = 0;
    for (std::size_t w = 0; w < d.wheelsetCount(); ++w) e[5] += d.discDissipation(w), disc += d.wheelset(w).disc_torque;
    out.record(traction_series_.energy, std::span<const double>(e, 7));
    const double r0 = cars_.front()->model().contact().rollingRadius();
    const double b[4] = {d.pneumaticForce(), d.electricBrakeCommand(), disc / r0, d.resistanceForce()};
    out.record(traction_series_.brake, std::span<const double>(b, 4));
    const std::size_t nw = d.wheelsetCount();
    auto wput = [&](int series, auto value) {
      for (std::size_t w = 0; w < nw; ++w) row_[w] = value(w);
      out.record(series, std::span<const double>(row_.data(), nw));
    };
    wput(traction_series_.disc_torque, [&](std::size_t w) { return d.wheelset(w).disc_torque; });
    wput(traction_series_.slide_factor, [&](std::size_t w) { return d.slideFactor(w); });
    wput(traction_series_.wheelset_slip, [&](std::size_t w) { return d.wheelset(w).slip_speed; });
    if (drives_->config().electrical.has_value()) {
      const double r[3] = {d.pantographPower(), d.dcVoltage(), d.tractionFactor()};
      out.record(traction_series_.supply, std::span<const double>(r, 3));
      const std::size_t np = d.pantographCount();
      const double elapsed = t_ - t0_;
      for (std::size_t k = 0; k < np; ++k) row_[k] = d.pantographCurrent(k);
      out.record(traction_series_.current, std::span<const double>(row_.data(), np));
      for (std::size_t k = 0; k < np; ++k) row_[k] = d.supplyVoltage(k);
      out.record(traction_series_.voltage, std::span<const double>(row_.data(), np));
      for (std::size_t k = 0; k < np; ++k) row_[k] = elapsed > 0.0 ? 100.0 * d.contactLossTime(k) / elapsed : 0.0;
      out.record(traction_series_.contact_loss, std::span<const double>(row_.data(), np));
    }
  }
  if (ends_.empty()) return;
  auto put = [&](int series, auto value) {
    for (std::size_t e = 0; e < ends_.size(); ++e) row_[e] = value(ends_[e]);
    out.record(series, std::span<const double>(row_.data(), ends_.size()));
  };
  put(end_series_.force, [](const CarEndState& s) { return s.longitudinal_force; });
  put(end_series_.deflection, [](const CarEndState& s) { return s.coupler_deflection; });
  put(end_series_.lateral, [](const CarEndState& s) { return s.coupler_lateral; });
  put(end_series_.yaw_moment, [](const CarEndState& s) { return s.windshield_yaw; });
  put(end_series_.relative_yaw, [](const CarEndState& s) { return s.relative_yaw; });
}

void MultibodyTrain::saveState(StateArchive& a) const {
  const std::string p = name() + "/";
  a.putReal(p + "time", t_);
  a.putInt(p + "steps", steps_);
  a.putInt(p + "has_previous", has_previous_ ? 1 : 0);
  a.putReals(p + "stroke", stroke_);
  a.putReals(p + "stroke_rate", stroke_rate_);
  a.putReals(p + "stroke_rate_prev", stroke_rate_prev_);
  // The car-end results as the steps left them (at partition boundaries the rear side's view,
  // which a restart cannot recompute without the macro step's snapshot): the outputs.
  std::vector<double> ends;
  for (const CarEndState& e : ends_) {
    ends.insert(ends.end(), {e.coupler_force, e.coupler_deflection, e.coupler_lateral, e.damper_force, e.longitudinal_force, e.windshield_yaw,
                             e.windshield_pitch, e.relative_yaw});
    ends.insert(ends.end(), e.front.begin(), e.front.end());
    ends.insert(ends.end(), e.rear.begin(), e.rear.end());
  }
  a.putReals(p + "car_ends", ends);
  for (const auto& c : cars_) c->saveState(a, c->name() + "/");
  if (ode_) ode_->saveState(a, p + "ode/");
  if (free_) a.putReals(p + "free_motion", std::vector<double>{frame_acceleration_, notch_, torque_command_});
  if (profile_) a.putReals(p + "line_speed", std::vector<double>{frame_acceleration_, permitted_, target_});
  if (drives_) drives_->saveState(a, p + "traction/");
}

void MultibodyTrain::loadState(const StateArchive& a) {
  const std::string p = name() + "/";
  t_ = a.real(p + "time");
  steps_ = a.integer(p + "steps");
  has_previous_ = a.integer(p + "has_previous") != 0;
  auto get = [&](const char* key, std::vector<double>& x) {
    const auto& r = a.reals(p + key, static_cast<std::int64_t>(x.size()));
    x.assign(r.begin(), r.end());
  };
  get("stroke", stroke_), get("stroke_rate", stroke_rate_), get("stroke_rate_prev", stroke_rate_prev_);
  for (auto& c : cars_) c->loadState(a, c->name() + "/");  // with the saved car-end loads: the same accelerations
  constexpr std::size_t kPerEnd = 20;
  const auto& ends = a.reals(p + "car_ends", static_cast<std::int64_t>(kPerEnd * ends_.size()));
  for (std::size_t e = 0; e < ends_.size(); ++e) {
    const double* x = ends.data() + kPerEnd * e;
    CarEndState& s = ends_[e];
    s.coupler_force = x[0], s.coupler_deflection = x[1], s.coupler_lateral = x[2], s.damper_force = x[3], s.longitudinal_force = x[4];
    s.windshield_yaw = x[5], s.windshield_pitch = x[6], s.relative_yaw = x[7];
    std::copy(x + 8, x + 14, s.front.begin());
    std::copy(x + 14, x + 20, s.rear.begin());
  }
  if (ode_) ode_->loadState(a, p + "ode/");
  if (free_) {
    const auto& m = a.reals(p + "free_motion", 3);
    frame_acceleration_ = m[0], notch_ = m[1], torque_command_ = m[2];
  }
  if (profile_) {
    const auto& m = a.reals(p + "line_speed", 3);
    frame_acceleration_ = m[0], permitted_ = m[1], target_ = m[2];
  }
  if (drives_) drives_->loadState(a, p + "traction/");
}

IntegratorStatistics MultibodyTrain::statistics() const {
  if (ode_) return ode_->statistics();
  IntegratorStatistics s;
  s.steps = steps_;
  s.residual_evaluations = steps_ * static_cast<long>(cars_.size());
  return s;
}

}  // namespace hstsim::train
