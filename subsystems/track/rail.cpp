#include "subsystems/track/rail.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace hstsim::track {

Rail::Rail(std::string name, const RailConfig& config)
    : Component(std::move(name)), model_(config) {
  if (config.stepping == RailStepping::kModeGroups)
    stepper_ = std::make_unique<RailModalStepper>(this->name(), model_, config.integrator.max_step);
  else
    integrator_ = std::make_unique<StructuralIntegrator>(this->name(), model_, config.integrator);
  points_ = config.output_points;
  if (points_.empty()) points_.push_back(model_.windowStart() + 0.5 * config.window_length);
}

void Rail::initialize(double t0) {
  const Vector zero = Vector::Zero(model_.dofCount());
  if (stepper_) stepper_->reinit(t0, zero, zero);
  else integrator_->reinit(t0, zero, zero, integrator_->consistentAcceleration(t0, zero, zero));
}

void Rail::resetState(double t, const Vector& q, const Vector& v) {
  if (q.size() != model_.dofCount() || v.size() != model_.dofCount())
    throw std::invalid_argument("Rail::resetState: state size differs from the model's " + std::to_string(model_.dofCount()));
  if (stepper_) stepper_->reinit(t, q, v);
  else integrator_->reinit(t, q, v, integrator_->consistentAcceleration(t, q, v));
}

void Rail::shiftWindow(double t, int supports) {
  Vector q, v;
  model_.shiftWindow(supports, displacement(), velocity(), q, v);
  resetState(t, q, v);
}

void Rail::beginSegment(double t) {
  if (stepper_) stepper_->restart(t);
  else integrator_->restart(t);
}

void Rail::advance(double t, double h) {
  if (stepper_) stepper_->advanceTo(t + h);
  else integrator_->advanceTo(t + h);
}

void Rail::declareOutputs(OutputRecorder& out) {
  std::vector<std::string> cols;
  for (const char* side : {"left", "right"})
    for (double x : points_) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%s_x_%.2f", side, x);
      cols.push_back(buf);
    }
  const std::string p = name() + "/";
  series_w_ = out.declare({p + "rail_vertical_displacement", "m", "Vertical displacement of the rail axis (up positive)", cols});
  series_v_ = out.declare({p + "rail_lateral_displacement", "m", "Lateral displacement of the rail axis (+y)", cols});
  series_phi_ = out.declare({p + "rail_roll", "rad", "Rail roll about +x", cols});
  series_fmax_ = out.declare({p + "fastener_vertical_force_max", "N",
                              "Largest fastener compression on each rail (dynamic part; positive = pressed down)", {"left", "right"}});
  series_wmin_ = out.declare({p + "support_vertical_displacement_min", "m",
                              "Most depressed rail point over all supports of each rail (vertical displacement, up positive)", {"left", "right"}});
  series_start_ = out.declare({p + "window_start", "m", "Chainage of the rail window's start (moves with a sliding window)", {"x"}});
  series_u_ = out.declare({p + "rail_longitudinal_displacement", "m", "Longitudinal (axial) displacement of the rail axis (+x)", cols});
  series_fx_max_ = out.declare({p + "fastener_longitudinal_force_max", "N", "Largest longitudinal fastener force magnitude on each rail", {"left", "right"}});
  series_fx_sum_ = out.declare({p + "fastener_longitudinal_force_sum", "N",
                                "Sum of the longitudinal fastener forces on the seats over each rail's supports (+x)", {"left", "right"}});
  row_.assign(2 * points_.size(), 0.0);
  forces_.resize(model_.supportCount());
  support_w_.resize(static_cast<Index>(model_.supportCount()));
}

void Rail::recordOutputs(OutputRecorder& out) {
  const std::size_t np = points_.size();
  auto fill = [&](auto get) {
    for (int r = 0; r < 2; ++r)
      for (std::size_t i = 0; i < np; ++i) row_[r * np + i] = get(railMotion(r, points_[i]));
    return std::span<const double>(row_.data(), 2 * np);
  };
  out.record(series_w_, fill([](const RailPointMotion& p) { return p.vertical; }));
  out.record(series_v_, fill([](const RailPointMotion& p) { return p.lateral; }));
  out.record(series_phi_, fill([](const RailPointMotion& p) { return p.roll; }));
  // Every support of a rail through the support sums (one FFT per field on evenly spaced
  // supports), not support by support: O(n log n) instead of O(modes × supports) per row, which
  // made the rails' outputs ≈ 10 % of the whole system's time loop (docs/performance.md).
  double fmax[2] = {0.0, 0.0}, wmin[2] = {0.0, 0.0}, fx_max[2] = {0.0, 0.0}, fx_sum[2] = {0.0, 0.0};
  for (int r = 0; r < 2; ++r) {
    fastenerForces(r, forces_);
    for (const FastenerForce& f : forces_) {
      fmax[r] = std::max(fmax[r], -f.vertical);
      fx_max[r] = std::max(fx_max[r], std::abs(f.longitudinal));
      fx_sum[r] += f.longitudinal;
    }
    model_.supportSums(static_cast<int>(RailDirection::kVertical),
                       displacement().data() + model_.dofOffset(r, RailDirection::kVertical), support_w_);
    for (Index s = 0; s < support_w_.size(); ++s) wmin[r] = std::min(wmin[r], support_w_(s));
  }
  out.record(series_fmax_, std::span<const double>(fmax, 2));
  out.record(series_wmin_, std::span<const double>(wmin, 2));
  const double x0 = model_.windowStart();
  out.record(series_start_, std::span<const double>(&x0, 1));
  out.record(series_u_, fill([](const RailPointMotion& p) { return p.longitudinal; }));
  out.record(series_fx_max_, std::span<const double>(fx_max, 2));
  out.record(series_fx_sum_, std::span<const double>(fx_sum, 2));
}

void Rail::saveState(StateArchive& archive) const {
  const std::string p = name() + "/";
  archive.putReal(p + "window_start", model_.windowStart());
  if (stepper_) stepper_->saveState(archive, p);
  else integrator_->saveState(archive, p);
}

void Rail::loadState(const StateArchive& archive) {
  const std::string p = name() + "/";
  // A sliding window: move to the checkpoint's position first (the state is loaded after).
  if (archive.has(p + "window_start")) {
    const long supports = std::lround((archive.real(p + "window_start") - model_.windowStart()) / model_.config().support_spacing);
    if (supports != 0) {
      Vector q, v;
      const Vector zero = Vector::Zero(model_.dofCount());
      model_.shiftWindow(static_cast<int>(supports), zero, zero, q, v);
    }
  }
  if (stepper_) stepper_->loadState(archive, p);
  else integrator_->loadState(archive, p);
}

}  // namespace hstsim::track
