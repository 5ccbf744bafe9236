#include "subsystems/pantograph/pantograph.hpp"

#include <algorithm>
#include <stdexcept>

namespace hstsim::pantograph {

Pantograph::Pantograph(const PantographConfig& config)
    : Component(config.name), model_(config),
      integrator_(std::make_unique<StructuralIntegrator>(name(), model_, config.integrator)),
      q0_(Vector::Zero(model_.dofCount())), v0_(Vector::Zero(model_.dofCount())) {}

void Pantograph::setInitialState(const Vector& q, const Vector& v) {
  if (q.size() != model_.dofCount() || v.size() != model_.dofCount())
    throw std::invalid_argument("pantograph '" + name() + "': initial state needs " +
                                std::to_string(model_.dofCount()) + " values per vector");
  q0_ = q;
  v0_ = v;
}

void Pantograph::initialize(double t0) {
  integrator_->reinit(t0, q0_, v0_, integrator_->consistentAcceleration(t0, q0_, v0_));
}

void Pantograph::beginSegment(double t) {
  integrator_->restart(t);
}

void Pantograph::advance(double t, double h) { integrator_->advanceTo(t + h); }

void Pantograph::declareOutputs(OutputRecorder& out) {
  const std::string p = name() + "/";
  const bool four = model_.config().model == PantographType::kFourMass;
  std::vector<std::string> strips = four ? std::vector<std::string>{"front", "rear"} : std::vector<std::string>{"head"};
  std::vector<std::string> frames;
  for (std::size_t i = 1; i < model_.config().stages.size(); ++i)
    frames.push_back(i + 1 == model_.config().stages.size() ? "lower_frame" : "upper_frame");
  if (frames.size() == 1) frames[0] = "frame";
  series_head_ = out.declare({p + "head_displacement", "m", "Vertical displacement of the head (up positive)", {"head"}});
  series_pitch_ = four ? out.declare({p + "head_pitch", "rad", "Pitch of the head (front strip attachment up positive)", {"head"}}) : -1;
  series_strip_ = out.declare({p + "strip_displacement", "m", "Vertical displacement of each contact body (up positive)", strips});
  series_force_ = out.declare({p + "contact_force", "N", "Contact force on each strip as set by the coupling (compression positive)", strips});
  series_lateral_ = out.declare({p + "contact_lateral", "m", "Lateral position of the contact wire on each strip, from its centre (+y)", strips});
  series_frame_ = out.declare({p + "frame_displacement", "m", "Vertical displacement of the frame stages below the head", frames});
  series_position_ = out.declare({p + "position", "m", "Chainage of the head centre", {"x"}});
  if (model_.config().car >= 0) {
    // On a car: the base motion the carbody imposes and the force the base carries.
    series_base_ = out.declare({p + "base_motion", "m", "Base on the car roof: vertical displacement (up) and the strips' lateral position from the track centre line (left)", {"vertical", "lateral"}});
    series_base_force_ = out.declare({p + "base_force", "N", "Vertical force of the base on the pantograph (up positive); the carbody receives minus this at the mount", {"z"}});
  }
  row_.assign(std::max<std::size_t>(model_.config().stages.size(), 2), 0.0);
}

void Pantograph::recordOutputs(OutputRecorder& out) {
  const auto q = displacement();
  row_[0] = q(model_.headDof());
  out.record(series_head_, std::span<const double>(row_.data(), 1));
  if (series_pitch_ >= 0) {
    row_[0] = q(model_.pitchDof());
    out.record(series_pitch_, std::span<const double>(row_.data(), 1));
  }
  const std::size_t ns = model_.stripCount();
  for (std::size_t s = 0; s < ns; ++s) row_[s] = model_.stripDisplacement(s, q);
  out.record(series_strip_, std::span<const double>(row_.data(), ns));
  out.record(series_force_, model_.contactForces());
  out.record(series_lateral_, model_.contactLateral());
  const std::size_t nf = model_.config().stages.size() - 1;
  for (std::size_t i = 0; i < nf; ++i) row_[i] = q(model_.stageDof(i + 1));
  out.record(series_frame_, std::span<const double>(row_.data(), nf));
  row_[0] = position();
  out.record(series_position_, std::span<const double>(row_.data(), 1));
  if (series_base_ >= 0) {
    row_[0] = model_.baseDisplacement();
    row_[1] = model_.baseLateral();
    out.record(series_base_, std::span<const double>(row_.data(), 2));
    row_[0] = model_.baseForce(q, velocity());
    out.record(series_base_force_, std::span<const double>(row_.data(), 1));
  }
}

void Pantograph::saveState(StateArchive& archive) const {
  const std::string p = name() + "/";
  integrator_->saveState(archive, p);
  archive.putReals(p + "contact_force", model_.contactForces());
  archive.putReals(p + "contact_lateral", model_.contactLateral());
  const double base[2] = {model_.baseDisplacement(), model_.baseVelocity()};
  archive.putReals(p + "base_motion", base);
  if (model_.config().car >= 0) archive.putReal(p + "base_lateral", model_.baseLateral());
  if (model_.hasAirSpeed()) archive.putReals(p + "air_speed", model_.airSpeed());
}

void Pantograph::loadState(const StateArchive& archive) {
  const std::string p = name() + "/";
  model_.setContactForces(archive.reals(p + "contact_force", static_cast<std::int64_t>(model_.stripCount())));
  model_.setContactLateral(archive.reals(p + "contact_lateral", static_cast<std::int64_t>(model_.stripCount())));
  const auto& base = archive.reals(p + "base_motion", 2);
  model_.setBaseMotion(base[0], base[1]);
  if (model_.config().car >= 0) model_.setBaseLateral(archive.real(p + "base_lateral"));
  if (archive.has(p + "air_speed")) model_.setAirSpeed(archive.reals(p + "air_speed", static_cast<std::int64_t>(model_.stripCount())));
  integrator_->loadState(archive, p);
}

}  // namespace hstsim::pantograph
