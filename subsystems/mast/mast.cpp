#include "subsystems/mast/mast.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "hstsim/core/error.hpp"

namespace hstsim::mast {

double MastMode::omega() const { return std::sqrt(stiffness / mass); }
double MastMode::frequency() const { return omega() / (2 * std::numbers::pi); }

std::complex<double> MastMode::translationTransfer(double w) const {
  const double r = w / omega();
  return 1.0 + participation_translation * r * r / std::complex<double>(1 - r * r, 2 * damping_ratio * r);
}

std::complex<double> MastMode::rotationTransfer(double w, double height) const {
  const double r = w / omega();
  return height + participation_rotation * r * r / std::complex<double>(1 - r * r, 2 * damping_ratio * r);
}

MastMode mastMode(const MastConfig& c, int direction) {
  const double H = c.height, m = c.mass_per_length, Mt = c.top_mass;
  const double EI = direction == 0 ? c.bending_stiffness_longitudinal : c.bending_stiffness_lateral;
  const double f = direction == 0 ? c.frequency_longitudinal : c.frequency_lateral;
  MastMode mode;
  mode.mass = 33.0 / 140.0 * m * H + Mt;
  mode.stiffness = 3 * EI / (H * H * H);
  if (f > 0) {
    const double w = 2 * std::numbers::pi * f;
    mode.stiffness = w * w * mode.mass;
  }
  mode.damping_ratio = c.damping_ratio;
  mode.participation_translation = (3.0 / 8.0 * m * H + Mt) / mode.mass;
  mode.participation_rotation = (11.0 / 40.0 * m * H * H + Mt * H) / mode.mass;
  return mode;
}

double mastModeShape(const MastConfig& c, double s) {
  const double xi = s / c.height;
  return 0.5 * xi * xi * (3 - xi);
}

void ModePropagator::build(const MastMode& m, double step) {
  h = step;
  const double wn = m.omega(), z = m.damping_ratio;
  const double wd = wn * std::sqrt(1 - z * z);
  const double e = std::exp(-z * wn * h), c = std::cos(wd * h), s = std::sin(wd * h);
  p11 = e * (c + z * wn / wd * s);
  p12 = e * s / wd;
  p21 = -e * wn * wn / wd * s;
  p22 = e * (c - z * wn / wd * s);
  inv_omega2 = 1 / (wn * wn);
}

void ModePropagator::step(double& z, double& zd, double b) const {
  // About the static response z_s = b/ω_n² the motion is free: x(h) = P (x(0) − x_s) + x_s.
  const double zs = b * inv_omega2, dz = z - zs;
  z = p11 * dz + p12 * zd + zs;
  zd = p21 * dz + p22 * zd;
}

Masts::Masts(std::string name, const MastConfig& config, std::vector<double> chainages)
    : Component(std::move(name)), config_(config), chainages_(std::move(chainages)) {
  if (!(config_.height > 0 && config_.mass_per_length > 0 && config_.bending_stiffness_lateral > 0 && config_.bending_stiffness_longitudinal > 0))
    throw InputError("masts: height, mass_per_length and bending stiffnesses must be > 0");
  if (!(config_.damping_ratio >= 0 && config_.damping_ratio < 1)) throw InputError("masts.damping_ratio: must be in [0, 1)");
  for (int d = 0; d < 2; ++d) modes_[static_cast<std::size_t>(d)] = mastMode(config_, d);
  phi_attach_ = mastModeShape(config_, config_.attachment());
  const std::size_t n = chainages_.size();
  bases_.assign(n, MastBase{});
  z_.assign(n, {0.0, 0.0});
  zd_.assign(n, {0.0, 0.0});
  row_.resize(n);
}

void Masts::setBaseMotion(std::span<const MastBase> bases) {
  if (bases.size() != bases_.size()) throw std::logic_error("Masts::setBaseMotion: one base per mast");
  std::copy(bases.begin(), bases.end(), bases_.begin());
}

double Masts::deflectionAt(std::size_t i, int d, double s) const { return mastModeShape(config_, s) * z_[i][static_cast<std::size_t>(d)]; }

Eigen::Vector3d Masts::supportDisplacement(std::size_t i) const {
  const MastBase& b = bases_[i];
  const double ha = config_.attachment();
  return {b.u.x() + ha * b.tilt.x() + phi_attach_ * z_[i][0], b.u.y() + ha * b.tilt.y() + phi_attach_ * z_[i][1], b.u.z()};
}

Eigen::Vector3d Masts::supportVelocity(std::size_t i) const {
  const MastBase& b = bases_[i];
  const double ha = config_.attachment();
  return {b.v.x() + ha * b.tilt_rate.x() + phi_attach_ * zd_[i][0], b.v.y() + ha * b.tilt_rate.y() + phi_attach_ * zd_[i][1], b.v.z()};
}

void Masts::initialize(double) {
  // The masts start undeflected relative to their base (the base's motion at the start is the
  // deck's quasi-static state; an initial inertial deflection is not known).
  for (auto& z : z_) z = {0.0, 0.0};
  for (auto& z : zd_) z = {0.0, 0.0};
}

void Masts::advance(double, double h) {
  if (config_.rigid) return;
  for (int d = 0; d < 2; ++d)
    if (prop_[static_cast<std::size_t>(d)].h != h) prop_[static_cast<std::size_t>(d)].build(modes_[static_cast<std::size_t>(d)], h);
  for (std::size_t i = 0; i < bases_.size(); ++i) {
    const MastBase& b = bases_[i];
    for (std::size_t d = 0; d < 2; ++d) {
      const MastMode& m = modes_[d];
      // Per unit modal mass: −Γ_u ü_b − Γ_θ θ̈_b.
      const double load = -m.participation_translation * b.a(static_cast<Eigen::Index>(d)) - m.participation_rotation * b.tilt_acc(static_cast<Eigen::Index>(d));
      prop_[d].step(z_[i][d], zd_[i][d], load);
    }
  }
}

void Masts::declareOutputs(OutputRecorder& out) {
  const std::string p = name() + "/";
  std::vector<std::string> cols;
  for (std::size_t i = 0; i < chainages_.size(); ++i) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "x=%g", chainages_[i]);
    cols.emplace_back(buf);
  }
  series_[0] = out.declare({p + "support_longitudinal", "m", "Absolute longitudinal displacement of each support point (cantilever attachment)", cols});
  series_[1] = out.declare({p + "support_lateral", "m", "Absolute lateral displacement of each support point (cantilever attachment, +y)", cols});
  series_[2] = out.declare({p + "support_vertical", "m", "Absolute vertical displacement of each support point (up positive)", cols});
  series_[3] = out.declare({p + "tip_deflection_longitudinal", "m", "Elastic longitudinal deflection of each mast's top relative to its base's rigid motion", cols});
  series_[4] = out.declare({p + "tip_deflection_lateral", "m", "Elastic lateral deflection of each mast's top relative to its base's rigid motion", cols});
  series_[5] = out.declare({p + "base_lateral", "m", "Absolute lateral displacement of each mast's base", cols});
  series_[6] = out.declare({p + "base_vertical", "m", "Absolute vertical displacement of each mast's base", cols});
  series_[7] = out.declare({p + "base_roll", "rad", "Roll of the deck (rotation about x) at each mast's base", cols});
}

void Masts::recordOutputs(OutputRecorder& out) {
  const std::size_t n = chainages_.size();
  auto put = [&](int series, auto value) {
    for (std::size_t i = 0; i < n; ++i) row_[i] = value(i);
    out.record(series_[static_cast<std::size_t>(series)], std::span<const double>(row_.data(), n));
  };
  put(0, [&](std::size_t i) { return supportDisplacement(i).x(); });
  put(1, [&](std::size_t i) { return supportDisplacement(i).y(); });
  put(2, [&](std::size_t i) { return supportDisplacement(i).z(); });
  put(3, [&](std::size_t i) { return z_[i][0]; });
  put(4, [&](std::size_t i) { return z_[i][1]; });
  put(5, [&](std::size_t i) { return bases_[i].u.y(); });
  put(6, [&](std::size_t i) { return bases_[i].u.z(); });
  put(7, [&](std::size_t i) { return -bases_[i].tilt.y(); });
}

void Masts::saveState(StateArchive& archive) const {
  const std::string p = name() + "/";
  std::vector<double> s;
  s.reserve(chainages_.size() * 19);
  for (std::size_t i = 0; i < chainages_.size(); ++i) {
    s.insert(s.end(), {z_[i][0], z_[i][1], zd_[i][0], zd_[i][1]});
    const MastBase& b = bases_[i];
    for (const Eigen::Vector3d* x : {&b.u, &b.v, &b.a}) s.insert(s.end(), {x->x(), x->y(), x->z()});
    for (const Eigen::Vector2d* x : {&b.tilt, &b.tilt_rate, &b.tilt_acc}) s.insert(s.end(), {x->x(), x->y()});
  }
  archive.putReals(p + "state", s);
}

void Masts::loadState(const StateArchive& archive) {
  const std::size_t n = chainages_.size();
  const auto& s = archive.reals(name() + "/state", static_cast<std::int64_t>(n * 19));
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    z_[i] = {s[k], s[k + 1]};
    zd_[i] = {s[k + 2], s[k + 3]};
    k += 4;
    MastBase& b = bases_[i];
    for (Eigen::Vector3d* x : {&b.u, &b.v, &b.a}) {
      *x = Eigen::Vector3d(s[k], s[k + 1], s[k + 2]);
      k += 3;
    }
    for (Eigen::Vector2d* x : {&b.tilt, &b.tilt_rate, &b.tilt_acc}) {
      *x = Eigen::Vector2d(s[k], s[k + 1]);
      k += 2;
    }
  }
}

}  // namespace hstsim::mast
