#include "subsystems/power_supply/power_supply_component.hpp"

#include <algorithm>
#include <cmath>

#include "hstsim/core/error.hpp"

namespace hstsim::power_supply {

namespace {
// Linear interpolation in a table, held beyond its ends.
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (x.size() == 1 || at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const auto it = std::upper_bound(x.begin(), x.end(), at);
  const std::size_t i = static_cast<std::size_t>(it - x.begin()) - 1;
  return y[i] + (at - x[i]) / (x[i + 1] - x[i]) * (y[i + 1] - y[i]);
}
double direction(const PrescribedTrainConfig& c) {
  if (!c.time.empty()) return c.chainage.back() >= c.chainage.front() ? 1.0 : -1.0;
  return c.speed >= 0 ? 1.0 : -1.0;
}
}  // namespace

double TractionPowerSupply::trainChainage(const PrescribedTrainConfig& c, double t) {
  return c.time.empty() ? c.start + c.speed * t : interpolate(c.time, c.chainage, t);
}

double TractionPowerSupply::trainPower(const PrescribedTrainConfig& c, double t) {
  return c.power_time.empty() ? interpolate(c.power_chainage, c.power, trainChainage(c, t)) : interpolate(c.power_time, c.power, t);
}

TractionPowerSupply::TractionPowerSupply(std::string name, const PowerSupplyConfig& config, int solve_every)
    : Component(std::move(name)), config_(config), network_(config), solve_every_(std::max(solve_every, 1)) {
  std::vector<PantographInput> p;
  for (std::size_t i = 0; i < config_.trains.size(); ++i) {
    const auto& tc = config_.trains[i];
    for (int k = 0; k < tc.pantographs; ++k) {
      PantographInput in;
      in.name = tc.name + "/" + std::to_string(k + 1);
      in.track = tc.track;
      p.push_back(in);
      train_of_.push_back(static_cast<int>(i));
    }
  }
  prescribed_ = p.size();
  network_.setPantographs(std::move(p));
  voltage_.assign(network_.pantographs().size(), 0.0);
}

std::size_t TractionPowerSupply::addPantograph(const std::string& name, int track) {
  if (track < 0 || track >= static_cast<int>(config_.line.tracks.size()))
    throw InputError("power_supply: pantograph '" + name + "' on track " + std::to_string(track) + ": there is no such track");
  std::vector<PantographInput> p = network_.pantographs();
  PantographInput in;
  in.name = name;
  in.track = track;
  p.push_back(in);
  network_.setPantographs(std::move(p));
  train_of_.push_back(-1);
  voltage_.assign(network_.pantographs().size(), 0.0);
  return network_.pantographs().size() - 1;
}

void TractionPowerSupply::setLoad(std::size_t k, double chainage, double power, bool collecting) {
  PantographInput& p = network_.pantographs()[k];
  p.chainage = chainage;
  p.load.power = power;
  p.load.collecting = collecting;
}

void TractionPowerSupply::prescribe(double t) {
  auto& p = network_.pantographs();
  std::size_t k = 0;
  for (const auto& tc : config_.trains) {
    const double lead = trainChainage(tc, t), dir = direction(tc);
    // The main circuit breaker opens while any pantograph of the train is in a neutral section
    // (or beyond the line's ends): the train does not collect there.
    bool collecting = true;
    for (int j = 0; j < tc.pantographs; ++j) {
      const double x = lead - dir * tc.pantograph_spacing * j;
      collecting = collecting && !network_.inNeutralSection(x) && x >= config_.start && x <= config_.end;
    }
    const double power = trainPower(tc, t) / tc.pantographs;
    for (int j = 0; j < tc.pantographs; ++j, ++k) {
      p[k].chainage = lead - dir * tc.pantograph_spacing * j;
      p[k].load.power = power;
      p[k].load.collecting = collecting;
    }
  }
}

void TractionPowerSupply::solveAt(double t) {
  prescribe(t);
  network_.solve(t, fresh_, name());
  fresh_ = false;
  ++solves_;
  iterations_ += network_.lastIterations();
  for (std::size_t k = 0; k < voltage_.size(); ++k) voltage_[k] = std::abs(network_.pantographVoltage(k));
}

void TractionPowerSupply::initialize(double t0) {
  for (auto& p : network_.pantographs()) p.load.traction_fraction = p.load.regeneration_fraction = 1.0;
  fresh_ = true;
  step_ = 0;
  solveAt(t0);
}

void TractionPowerSupply::advance(double t, double h) {
  ++step_;
  if (step_ % solve_every_ == 0) solveAt(t + h);
}

void TractionPowerSupply::declareOutputs(OutputRecorder& out) {
  std::vector<std::string> pans, subs, subs_i, ats;
  for (const auto& p : network_.pantographs()) pans.push_back(p.name);
  for (const auto& s : config_.substations) {
    subs.push_back(s.name);
    subs_i.push_back(s.name + "_contact");
    subs_i.push_back(s.name + "_feeder");
  }
  for (std::size_t a = 0; a < config_.autotransformers.size(); ++a) ats.push_back("at_" + std::to_string(a + 1));
  const std::string n = name() + "/";
  int i = 0;
  if (!pans.empty()) {
    series_[i++] = out.declare({n + "pantograph_chainage", "m", "Chainage of each pantograph", pans});
    series_[i++] = out.declare({n + "pantograph_voltage", "V", "RMS voltage contact wire-rail at each pantograph", pans});
    series_[i++] = out.declare({n + "pantograph_current", "A", "RMS current drawn at each pantograph (0 when not collecting)", pans});
    series_[i++] = out.declare({n + "pantograph_power", "W", "Active power drawn at each pantograph (+ motoring, - regeneration), after limitation", pans});
    series_[i++] = out.declare({n + "rail_potential", "V", "RMS rail potential against remote earth at each pantograph", pans});
    series_[i++] = out.declare({n + "limitation", "-", "Admitted fraction of the full current (1 = no limitation)", pans});
  } else {
    i = 6;
  }
  series_[i++] = out.declare({n + "substation_active_power", "W", "Active power each substation delivers at its terminals", subs});
  series_[i++] = out.declare({n + "substation_reactive_power", "var", "Reactive power each substation delivers", subs});
  series_[i++] = out.declare({n + "substation_current", "A", "RMS current out of each substation's contact-wire terminal and into its feeder terminal", subs_i});
  if (!ats.empty()) series_[i++] = out.declare({n + "at_current", "A", "RMS current from the rails into each AT post's neutrals (all tracks)", ats});
  row_.assign(std::max<std::size_t>({pans.size(), subs_i.size(), ats.size(), 1}), 0.0);
}

void TractionPowerSupply::recordOutputs(OutputRecorder& out) {
  const std::size_t m = network_.pantographs().size();
  auto put = [&](int series, std::size_t count, auto value) {
    for (std::size_t k = 0; k < count; ++k) row_[k] = value(k);
    out.record(series, std::span<const double>(row_.data(), count));
  };
  if (m > 0) {
    put(series_[0], m, [&](std::size_t k) { return network_.pantographs()[k].chainage; });
    put(series_[1], m, [&](std::size_t k) { return voltage_[k]; });
    put(series_[2], m, [&](std::size_t k) { return std::abs(network_.pantographCurrent(k)); });
    put(series_[3], m, [&](std::size_t k) { return (network_.pantographVoltage(k) * std::conj(network_.pantographCurrent(k))).real(); });
    put(series_[4], m, [&](std::size_t k) { return std::abs(network_.railPotential(k)); });
    put(series_[5], m, [&](std::size_t k) { return network_.limitationFraction(k); });
  }
  const std::size_t s = network_.substationCount();
  put(series_[6], s, [&](std::size_t k) { return network_.substationPower(k).real(); });
  put(series_[7], s, [&](std::size_t k) { return network_.substationPower(k).imag(); });
  put(series_[8], 2 * s, [&](std::size_t k) {
    return std::abs(k % 2 == 0 ? network_.substationContactCurrent(k / 2) : network_.substationFeederCurrent(k / 2));
  });
  if (network_.autotransformerCount() > 0)
    put(series_[9], network_.autotransformerCount(), [&](std::size_t k) { return std::abs(network_.autotransformerCurrent(k)); });
}

void TractionPowerSupply::saveState(StateArchive& archive) const {
  const std::string p = name() + "/";
  std::vector<double> tr, rg;
  for (const auto& q : network_.pantographs()) {
    tr.push_back(q.load.traction_fraction);
    rg.push_back(q.load.regeneration_fraction);
  }
  archive.putReals(p + "traction_fraction", tr);
  archive.putReals(p + "regeneration_fraction", rg);
  archive.putReals(p + "pantograph_voltage", voltage_);
  archive.putInt(p + "solves", solves_);
  archive.putInt(p + "step", step_);
  archive.putInt(p + "iterations", iterations_);
}

void TractionPowerSupply::loadState(const StateArchive& archive) {
  const std::string p = name() + "/";
  const auto n = static_cast<std::int64_t>(network_.pantographs().size());
  const auto& tr = archive.reals(p + "traction_fraction", n);
  const auto& rg = archive.reals(p + "regeneration_fraction", n);
  const auto& v = archive.reals(p + "pantograph_voltage", n);
  for (std::size_t k = 0; k < network_.pantographs().size(); ++k) {
    network_.pantographs()[k].load.traction_fraction = tr[k];
    network_.pantographs()[k].load.regeneration_fraction = rg[k];
  }
  voltage_.assign(v.begin(), v.end());
  solves_ = archive.integer(p + "solves");
  step_ = archive.integer(p + "step");
  iterations_ = archive.integer(p + "iterations");
  fresh_ = true;
}

IntegratorStatistics TractionPowerSupply::statistics() const {
  IntegratorStatistics s;
  s.linear_solver_setups = network_.network().factorisations() + network_.network().refactorisations();
  s.nonlinear_iterations = iterations_;
  return s;
}

}  // namespace hstsim::power_supply
