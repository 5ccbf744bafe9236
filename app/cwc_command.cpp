#include "app/cwc_command.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "app/runner.hpp"
#include "app/simulation.hpp"
#include "hstsim/core/error.hpp"
#include "hstsim/core/signal.hpp"
#include "subsystems/vehicle/running_indices.hpp"

namespace hstsim::app {

namespace fs = std::filesystem;

CwcBisection characteristicWindSpeed(const std::function<double(double)>& f, double target, double lo, double hi, double tol, int max_widenings) {
  CwcBisection b;
  auto g = [&](double u) {
    ++b.evaluations;
    return f(u) - target;
  };
  double glo = g(lo), ghi = g(hi);
  for (int k = 0; k < max_widenings && glo > 0 && lo > 0; ++k) {
    hi = lo, ghi = glo;
    lo *= 0.5;
    glo = g(lo);
  }
  for (int k = 0; k < max_widenings && ghi < 0; ++k) {
    lo = hi, glo = ghi;
    hi *= 1.5;
    ghi = g(hi);
  }
  if (!(glo <= 0 && ghi >= 0)) {
    b.wind_speed = std::numeric_limits<double>::quiet_NaN();
    b.lo = lo, b.hi = hi;
    b.note = "no sign change of (criterion - " + std::to_string(target) + ") in [" + std::to_string(lo) + ", " + std::to_string(hi) +
             "] m/s after widening: the criterion is not reached (or not monotone) at this speed and wind angle";
    return b;
  }
  while (hi - lo > tol) {
    const double mid = 0.5 * (lo + hi);
    if (g(mid) < 0) lo = mid;
    else hi = mid;
  }
  b.lo = lo, b.hi = hi;
  b.wind_speed = 0.5 * (lo + hi);
  return b;
}

namespace {
double carMass(const vehicle::CarTypeConfig& t) { return t.carbody.mass + 2 * t.bogie_frame.mass + 4 * t.wheelset.mass; }

// The cars of the simulation, in formation order.
std::vector<const vehicle::Car*> carsOf(const Simulation& sim) {
  std::vector<const vehicle::Car*> cars;
  if (sim.vehicle())
    for (std::size_t i = 0; i < sim.vehicle()->carCount(); ++i) cars.push_back(&sim.vehicle()->car(i));
  if (sim.multibodyTrain())
    for (std::size_t i = 0; i < sim.multibodyTrain()->carCount(); ++i) cars.push_back(&sim.multibodyTrain()->car(i));
  return cars;
}
}  // namespace

CwcEvaluator::CwcEvaluator(CaseConfig c, CwcSettings s) : config_(std::move(c)), settings_(s) {
  if (!config_.aerodynamics || !config_.wind || !(config_.vehicle || config_.multibody_train))
    throw InputError("cwc: the case needs the cars (vehicle or multibody_train), a wind section and an aerodynamics section");
  const auto& tb = config_.aerodynamics->tables;
  const std::size_t n = config_.vehicle ? 1 : config_.multibody_train->formation.size();
  for (std::size_t i = 0; i < n; ++i) {
    tables_.push_back(coupling::AeroCoefficientTable::read(i == 0 ? tb.head : i + 1 == n ? tb.tail : tb.middle));
    if (config_.vehicle) masses_.push_back(carMass(config_.vehicle->car));
    else
      for (const auto& ct : config_.multibody_train->car_types)
        if (ct.name == config_.multibody_train->formation[i]) masses_.push_back(carMass(ct));
  }
  if (config_.vehicle && config_.vehicle->deceleration != 0.0) throw InputError("cwc: the CWC runs at constant speed: vehicle.deceleration must be 0");
}

double CwcEvaluator::rigid(double speed, double direction, double U) const {
  const auto& ac = *config_.aerodynamics;
  wind::MeanWindConfig m = config_.wind->mean;
  m.speed = U;
  m.direction = direction;
  const wind::SteadyWind field(m);
  const wind::ApparentWind a = wind::apparentWind(speed, field.mean(0.0, ac.ground_height + ac.reference_height), 0.0);
  double worst = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < tables_.size(); ++i) {
    const coupling::CarAeroLoad l = coupling::quasiSteadyLoad(tables_[i], a, ac.air_density, ac.lee_rail_arm);
    const double mlee = 0.5 * ac.air_density * a.speed * a.speed * tables_[i].area() * tables_[i].length() * l.lee_rail_coefficient;
    worst = std::max(worst, mlee / (masses_[i] * vehicle::kGravity * ac.lee_rail_arm));
  }
  return worst;
}

double CwcEvaluator::operator()(double speed, double direction, double U) const {
  if (settings_.method == CwcMethod::kRigid) return rigid(speed, direction, U);
  CaseConfig c = config_;
  if (c.vehicle) c.vehicle->speed = speed;
  if (c.multibody_train) c.multibody_train->speed = speed;
  c.wind->mean.speed = U;
  c.wind->mean.direction = direction;
  const bool quasi = settings_.method == CwcMethod::kQuasiStatic;
  if (quasi) {
    // The equilibrium under the mean wind: perfect rails, the mean wind only, the load ramped in.
    if (c.line) c.line->irregularity.reset();
    wind::WindConfig steady;
    steady.mean = c.wind->mean;
    c.wind = steady;
    c.aerodynamics->ramp = settings_.ramp;
    c.simulation.duration = settings_.duration;
  }
  Simulation sim(c, 1);
  sim.initialize();
  Scheduler& sch = sim.scheduler();
  const StepPlan plan = stepPlan(c);
  const double H = c.simulation.macro_step;
  const auto cars = carsOf(sim);
  // ΔQ/Q0 series per car and wheel.
  std::vector<std::vector<std::vector<double>>> u(cars.size());
  for (std::size_t k = 0; k < cars.size(); ++k) u[k].resize(2 * cars[k]->model().wheelsets().size());
  const std::int64_t every = quasi ? 1 : std::max<std::int64_t>(1, plan.output_every);
  const double t_from = quasi ? c.simulation.start_time + settings_.duration - settings_.window : c.simulation.start_time + c.running_evaluation.skip;
  for (std::int64_t k = 0; k < plan.total; ++k) {
    sch.step();
    // A derailment (a windward wheel lifted past its flange height: the car overturns) ends
    // the run as it does in `hstsim run`; the wheel has unloaded fully, ΔQ/Q0 = 1, so the
    // point is above any criterion < 1 and the bisection goes on below it. Stepping on would
    // integrate a car rolling over its rails, outside what the contact model describes.
    if (stopRequest(sch)) return std::numeric_limits<double>::infinity();
    if ((k + 1) % every != 0 || sch.time() < t_from - 1e-9 * H) continue;
    for (std::size_t i = 0; i < cars.size(); ++i) {
      const vehicle::Car& car = *cars[i];
      const auto& ws = car.workspace();
      for (std::size_t w = 0; w < car.model().wheelsets().size(); ++w)
        for (int side = 0; side < 2; ++side)
          u[i][2 * w + static_cast<std::size_t>(side)].push_back(
              vehicle::wheelUnloadingAt(ws.contact[w].wheel[static_cast<std::size_t>(side)].force[2], car.model().staticWheelLoad(static_cast<int>(w), side)));
    }
  }
  double worst = -std::numeric_limits<double>::infinity();
  settled_change_ = 0;
  for (std::size_t i = 0; i < cars.size(); ++i) {
    if (u[i].empty() || u[i][0].size() < 4) throw InputError("cwc: too few samples in the evaluation window (run longer than the window / skip)");
    if (quasi) {
      // The window's mean per wheel (settled: the two halves' means are compared).
      std::vector<std::vector<double>> mean(u[i].size()), first(u[i].size()), second(u[i].size());
      for (std::size_t w = 0; w < u[i].size(); ++w) {
        const auto& x = u[i][w];
        const std::size_t h = x.size() / 2;
        double a = 0, b = 0;
        for (std::size_t j = 0; j < h; ++j) a += x[j];
        for (std::size_t j = h; j < x.size(); ++j) b += x[j];
        mean[w] = {(a + b) / static_cast<double>(x.size())};
        first[w] = {a / static_cast<double>(h)};
        second[w] = {b / static_cast<double>(x.size() - h)};
      }
      const double m = vehicle::crosswindUnloading(mean).max;
      const double d = vehicle::crosswindUnloading(second).max - vehicle::crosswindUnloading(first).max;
      settled_change_ = std::max(settled_change_, std::abs(d) / std::max(std::abs(m), 1e-12));
      worst = std::max(worst, m);
    } else {
      const double fs = 1.0 / (static_cast<double>(every) * H);
      std::vector<std::vector<double>> f;
      for (const auto& x : u[i]) f.push_back(fs > 2 * c.running_evaluation.crosswind_lowpass ? signal::lowpassZeroPhase(x, fs, c.running_evaluation.crosswind_lowpass) : x);
      worst = std::max(worst, vehicle::crosswindUnloading(f).max);
    }
  }
  return worst;
}

CwcBisection CwcEvaluator::point(double speed, double direction) const {
  const auto rigid_f = [&](double U) { return rigid(speed, direction, U); };
  const CwcBisection r = characteristicWindSpeed(rigid_f, settings_.criterion, 1.0, 100.0, settings_.method == CwcMethod::kRigid ? settings_.tolerance : 1e-3);
  if (settings_.method == CwcMethod::kRigid || std::isnan(r.wind_speed)) return r;
  const auto f = [&](double U) { return (*this)(speed, direction, U); };
  CwcBisection b = characteristicWindSpeed(f, settings_.criterion, 0.7 * r.wind_speed, r.wind_speed, settings_.tolerance);
  return b;
}

namespace {
std::string methodName(CwcMethod m) { return m == CwcMethod::kQuasiStatic ? "quasi-static" : m == CwcMethod::kTimeDomain ? "time-domain" : "rigid"; }

nlohmann::json evaluatePoint(const CwcEvaluator& e, double v, double beta) {
  const auto t0 = std::chrono::steady_clock::now();
  const CwcBisection b = e.point(v, beta);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::json j = {{"speed_m_s", v},
                      {"speed_km_h", v * 3.6},
                      {"wind_direction_deg", beta},
                      {"characteristic_wind_speed_m_s", std::isnan(b.wind_speed) ? nlohmann::json(nullptr) : nlohmann::json(b.wind_speed)},
                      {"bracket_m_s", {b.lo, b.hi}},
                      {"evaluations", b.evaluations},
                      {"wall_time_s", wall},
                      {"settled_change", e.lastSettledChange()}};
  if (!b.note.empty()) j["note"] = b.note;
  if (!std::isnan(b.wind_speed)) {
    const double r = beta * std::numbers::pi / 180.0;
    const double wx = v + b.wind_speed * std::cos(r), wy = b.wind_speed * std::sin(r);
    j["yaw_angle_deg"] = std::atan2(std::abs(wy), wx) * 180.0 / std::numbers::pi;
    j["apparent_wind_speed_m_s"] = std::hypot(wx, wy);
  }
  return j;
}
}  // namespace

int cwc(const CwcOptions& o) {
  if (o.speeds.empty()) throw InputError("cwc: --speeds needs at least one train speed (m/s)");
  for (double v : o.speeds)
    if (!(v > 0)) throw InputError("cwc: --speeds: every train speed must be > 0 m/s");
  for (double a : o.angles)
    if (!(a >= 0 && a < 360)) throw InputError("cwc: --wind-angles: every wind direction must lie in [0, 360) deg, got " + std::to_string(a));
  const CaseConfig cfg = loadCase(o.case_file, o.overrides);
  const CwcEvaluator evaluator(cfg, o.settings);
  // Every point's mean wind must lie inside the tables at the largest wind speed a bracket may
  // reach: checked where it is needed (the table's file:line:column when it is not).
  const fs::path out = o.output_dir.empty() ? fs::path("results") / (cfg.info.name + "_cwc") : o.output_dir;
  fs::create_directories(out / "points");
  struct Point {
    double v, beta;
  };
  std::vector<Point> points;
  for (double beta : o.angles)
    for (double v : o.speeds) points.push_back({v, beta});
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  const auto t0 = std::chrono::steady_clock::now();
  auto pointFile = [&](std::size_t i) { return out / "points" / ("point_" + std::to_string(i) + ".json"); };
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
  int failures = 0;
  std::string first_error;
  int first_code = 0;
  std::fflush(nullptr);
  auto reap = [&]() {
    int status = 0;
    const pid_t pid = ::wait(&status);
    if (pid <= 0) return;
    const std::size_t i = running[pid];
    running.erase(pid);
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 2;
    if (code != 0) {
      ++failures;
      std::ifstream in(pointFile(i).string() + ".error");
      std::stringstream ss;
      ss << in.rdbuf();
      if (first_error.empty()) first_error = ss.str(), first_code = code;
    }
  };
  while (next < points.size() || !running.empty()) {
    if (next < points.size() && static_cast<int>(running.size()) < jobs) {
      const std::size_t i = next++;
      const pid_t pid = ::fork();
      if (pid < 0) throw IoError("cwc: fork failed");
      if (pid == 0) {
        int code = 0;
        std::string text;
        try {
          text = evaluatePoint(evaluator, points[i].v, points[i].beta).dump(2);
        } catch (const Error& e) {
          code = static_cast<int>(e.exitCode());
          text = e.what();
        } catch (const std::exception& e) {
          code = 2;
          text = e.what();
        }
        try {
          writeFileAtomically(code == 0 ? pointFile(i) : fs::path(pointFile(i).string() + ".error"), text);
        } catch (...) {
          code = 3;
        }
        std::fflush(nullptr);
        ::_exit(code);
      }
      running[pid] = i;
      continue;
    }
    reap();
  }
  if (failures) throw Error(static_cast<ExitCode>(first_code == 0 ? 2 : first_code), first_error);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::json j;
  j["case"] = cfg.info.name;
  j["method"] = methodName(o.settings.method);
  j["criterion"] = o.settings.criterion;
  j["tolerance_m_s"] = o.settings.tolerance;
  j["wind_reference_height_m"] = cfg.aerodynamics->ground_height + cfg.aerodynamics->reference_height;
  j["jobs"] = jobs;
  j["wall_time_s"] = wall;
  j["points"] = nlohmann::json::array();
  std::ostringstream csv;
  csv << "speed_m_s,speed_km_h,wind_direction_deg,characteristic_wind_speed_m_s,yaw_angle_deg,apparent_wind_speed_m_s,evaluations,wall_time_s\n";
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::ifstream in(pointFile(i));
    const nlohmann::json p = nlohmann::json::parse(in);
    j["points"].push_back(p);
    char line[256];
    const auto& u = p["characteristic_wind_speed_m_s"];
    std::snprintf(line, sizeof line, "%.6g,%.6g,%.6g,%s,%s,%s,%d,%.3f\n", p["speed_m_s"].get<double>(), p["speed_km_h"].get<double>(),
                  p["wind_direction_deg"].get<double>(), u.is_null() ? "" : std::to_string(u.get<double>()).c_str(),
                  p.contains("yaw_angle_deg") ? std::to_string(p["yaw_angle_deg"].get<double>()).c_str() : "",
                  p.contains("apparent_wind_speed_m_s") ? std::to_string(p["apparent_wind_speed_m_s"].get<double>()).c_str() : "",
                  p["evaluations"].get<int>(), p["wall_time_s"].get<double>());
    csv << line;
    std::printf("v = %6.2f m/s (%5.1f km/h), beta_w = %5.1f deg: U_c = %s m/s (%d evaluations, %.2f s)\n", p["speed_m_s"].get<double>(),
                p["speed_km_h"].get<double>(), p["wind_direction_deg"].get<double>(), u.is_null() ? "-" : std::to_string(u.get<double>()).substr(0, 6).c_str(),
                p["evaluations"].get<int>(), p["wall_time_s"].get<double>());
  }
  writeFileAtomically(out / "cwc.json", j.dump(2) + "\n");
  writeFileAtomically(out / "cwc.csv", csv.str());
  std::printf("characteristic wind curve (%s, %zu points, %d jobs, %.2f s wall): %s\n", methodName(o.settings.method).c_str(), points.size(), jobs, wall,
              (out / "cwc.csv").string().c_str());
  return 0;
}

}  // namespace hstsim::app
