#include "coupling/fsi/fsi_coupling.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "hstsim/core/error.hpp"

namespace hstsim::coupling::fsi {

FluidStructureCoupling::FluidStructureCoupling(std::string name, const FsiCouplingConfig& config, double t0, double macro_step,
                                               Component& structure_component, FsiStructure& structure, AerodynamicSolver& fluid)
    : Coupling(std::move(name), config.interval),
      config_(config),
      t0_(t0),
      h_(macro_step),
      structure_component_(structure_component),
      structure_(structure),
      fluid_(fluid),
      predictor_(config.lambda, kLoadSize * structure.vertexCount()),
      n_(kLoadSize * structure.vertexCount()) {
  if (fluid_.vertexCount() != structure_.vertexCount())
    throw std::invalid_argument("coupling '" + this->name() + "': the fluid side has " + std::to_string(fluid_.vertexCount()) +
                                " vertices, the structure " + std::to_string(structure_.vertexCount()));
  const Index m = kMotionSize * structure_.vertexCount();
  motion_prev_ = Vector::Zero(m);
  motion_ = Vector::Zero(m);
  for (Vector* v : {&f_now_, &f_prev_, &handed_, &f_iter_, &f_hat_, &r_, &r_prev_, &dr_}) *v = Vector::Zero(n_);
}

std::int64_t FluidStructureCoupling::stepOf(double t) const { return std::llround((t - t0_) / h_); }

void FluidStructureCoupling::exchange(double t) {
  if (config_.scheme == FsiScheme::kExplicit)
    exchangeExplicit(t);
  else
    iterateWindow(t);
}

void FluidStructureCoupling::exchangeExplicit(double t) {
  if (!started_) {
    structure_.readMotion(motion_prev_);
    fluid_.initialize(t, motion_prev_, f_now_);
    t_last_ = t;
    started_ = true;
    handed_ = predictor_.update(f_now_);  // the first exchange: no history, f̃ = f_0
    structure_.writeLoads(handed_);
    return;
  }
  if (t == t_last_) {  // the scheduler's first step repeats the initial exchange at t0: nothing new
    structure_.writeLoads(handed_);
    return;
  }
  structure_.readMotion(motion_);
  f_prev_ = f_now_;
  fluid_.advance(t_last_, t - t_last_, motion_prev_, motion_, f_now_);
  motion_prev_ = motion_;
  t_last_ = t;
  ++stats_.windows;
  handed_ = predictor_.update(f_now_);
  structure_.writeLoads(handed_);
}

void FluidStructureCoupling::handOver(const Vector& f_iterate) {
  if (structure_.loadApplication() == LoadApplication::kHeld)
    handed_ = 0.5 * (f_now_ + f_iterate);  // the trapezoidal average over the window
  else
    handed_ = f_iterate;
  structure_.writeLoads(handed_);
}

void FluidStructureCoupling::iterateWindow(double t) {
  if (!started_) {
    structure_.readMotion(motion_prev_);
    fluid_.initialize(t, motion_prev_, f_now_);
    f_prev_ = f_now_;
    started_ = true;
  } else if (t == t_last_) {  // this window has been iterated already (the first step at t0)
    structure_.writeLoads(handed_);
    return;
  } else {
    structure_.readMotion(motion_prev_);
  }
  const std::int64_t k0 = stepOf(t);
  const int steps = interval();
  const double w = static_cast<double>(steps) * h_;
  structure_component_.saveState(structure_snapshot_);
  fluid_.saveState(fluid_snapshot_, name() + "/window_start");
  f_iter_ = (1.0 + config_.lambda) * f_now_ - config_.lambda * f_prev_;
  double omega = config_.relaxation == FsiRelaxation::kAitken ? config_.initial_relaxation : config_.omega;
  bool converged = false;
  int k = 0;
  double rel = 0;
  for (; k < config_.max_iterations; ++k) {
    if (k > 0) {
      structure_component_.loadState(structure_snapshot_);
      fluid_.loadState(fluid_snapshot_, name() + "/window_start");
    }
    structure_component_.beginSegment(t);
    handOver(f_iter_);
    for (int j = 0; j < steps; ++j) {
      const double tj = t0_ + static_cast<double>(k0 + j) * h_;
      structure_component_.advance(tj, h_);
    }
    structure_.readMotion(motion_);
    fluid_.advance(t, w, motion_prev_, motion_, f_hat_);
    r_ = f_hat_ - f_iter_;
    const double rn = r_.norm(), fn = f_hat_.norm();
    rel = fn > 0 ? rn / fn : (rn > 0 ? INFINITY : 0.0);
    if (rn <= config_.tolerance * fn) {
      converged = true;
      ++k;
      break;
    }
    if (k + 1 == config_.max_iterations) {
      ++k;
      break;  // keep f_iter_: the fluid's state is the one computed from it
    }
    if (config_.relaxation == FsiRelaxation::kAitken && k > 0) {
      dr_ = r_ - r_prev_;
      const double d2 = dr_.squaredNorm();
      if (d2 > 0) omega = -omega * r_prev_.dot(dr_) / d2;
    }
    r_prev_ = r_;
    f_iter_ += omega * r_;
  }
  stats_.windows += 1;
  stats_.iterations += k;
  stats_.last_iterations = k;
  stats_.last_residual = rel;
  if (!converged) {
    if (config_.on_max_iterations == OnMaxIterations::kError) {
      char msg[256];
      std::snprintf(msg, sizeof msg,
                    "implicit coupling iterations did not converge in %d iterations (relative load residual %.3g > tolerance %.3g) in the window starting at t = %.9g s",
                    k, rel, config_.tolerance, t);
      throw SolverError("coupling " + name(), t, k, msg);
    }
    if (stats_.unconverged_windows == 0) stats_.first_unconverged_time = t;
    ++stats_.unconverged_windows;
  }
  // Accept iterate f_iter_: the structure back to the window start with its load; the scheduler's
  // advance repeats the iterate's advance bit for bit. The fluid is at t + W already.
  structure_component_.loadState(structure_snapshot_);
  structure_component_.beginSegment(t);
  handOver(f_iter_);
  f_prev_ = f_now_;
  f_now_ = f_hat_;
  t_last_ = t;
}

void FluidStructureCoupling::saveState(StateArchive& a) const {
  const std::string p = "couplings/" + name() + "/";
  fluid_.saveState(a, p + "fluid");
  predictor_.save(a, p + "predictor");
  a.putInt(p + "started", started_ ? 1 : 0);
  a.putReal(p + "t_last", t_last_);
  a.putReals(p + "motion_prev", std::span(motion_prev_.data(), motion_prev_.size()));
  a.putReals(p + "f_now", std::span(f_now_.data(), f_now_.size()));
  a.putReals(p + "f_prev", std::span(f_prev_.data(), f_prev_.size()));
  a.putReals(p + "handed", std::span(handed_.data(), handed_.size()));
  const std::int64_t counts[] = {stats_.windows, stats_.iterations, stats_.unconverged_windows, stats_.last_iterations};
  a.putInts(p + "statistics", counts);
  const double reals[] = {stats_.first_unconverged_time, stats_.last_residual};
  a.putReals(p + "statistics_real", reals);
}

void FluidStructureCoupling::loadState(const StateArchive& a) {
  const std::string p = "couplings/" + name() + "/";
  fluid_.loadState(a, p + "fluid");
  predictor_.load(a, p + "predictor");
  started_ = a.integer(p + "started") != 0;
  t_last_ = a.real(p + "t_last");
  auto get = [&](const char* key, Vector& x) {
    const auto& r = a.reals(p + key, x.size());
    x = Eigen::Map<const Vector>(r.data(), x.size());
  };
  get("motion_prev", motion_prev_), get("f_now", f_now_), get("f_prev", f_prev_), get("handed", handed_);
  const auto& c = a.ints(p + "statistics", 4);
  stats_.windows = c[0], stats_.iterations = c[1], stats_.unconverged_windows = c[2], stats_.last_iterations = static_cast<int>(c[3]);
  const auto& r = a.reals(p + "statistics_real", 2);
  stats_.first_unconverged_time = r[0], stats_.last_residual = r[1];
}

}  // namespace hstsim::coupling::fsi
