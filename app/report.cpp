#include "app/report.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "app/case_config.hpp"
#include "hstsim/core/error.hpp"
#include "hstsim/core/signal.hpp"
#include "hstsim/io/config_tree.hpp"
#include "hstsim/io/config_visitors.hpp"
#include "hstsim/io/results_file.hpp"
#include "subsystems/vehicle/running_indices.hpp"

namespace hstsim::app {

namespace {
constexpr double kDeckAccelerationCutoffHz = 30.0;  // EN 1990 A2.4.4.2.1: frequencies up to 30 Hz
constexpr double kBallastlessLimit = 5.0;          // m/s², EN 1990 A2.4.4.2.1 (direct fastened track)
constexpr double kBallastedLimit = 3.5;            // m/s², EN 1990 A2.4.4.2.1 (ballasted track)

double maxAbs(const Eigen::VectorXd& x) { return x.size() ? x.cwiseAbs().maxCoeff() : 0.0; }
}  // namespace

std::vector<double> zeroPhaseLowPass(const std::vector<double>& x, double fs, double fc) {
  if (x.size() < 3 || fc >= 0.5 * fs) return x;
  // Bilinear-transform Butterworth biquad (RBJ cookbook form, Q = 1/√2).
  const double w = 2 * std::numbers::pi * fc / fs, c = std::cos(w), a = std::sin(w) / std::sqrt(2.0);
  const double a0 = 1 + a;
  const double b0 = (1 - c) / 2 / a0, b1 = (1 - c) / a0, b2 = b0, a1 = -2 * c / a0, a2 = (1 - a) / a0;
  auto pass = [&](std::vector<double>& y) {
    // Start from the steady state of the first sample to avoid an artificial step.
    double x1 = y[0], x2 = y[0], y1 = y[0], y2 = y[0];
    for (double& v : y) {
      const double out = b0 * v + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2;
      x2 = x1, x1 = v, y2 = y1, y1 = out;
      v = out;
    }
  };
  std::vector<double> y = x;
  pass(y);
  std::reverse(y.begin(), y.end());
  pass(y);
  std::reverse(y.begin(), y.end());
  return y;
}

nlohmann::json currentCollection(const io::ResultsReader& r, const CaseConfig& cfg, const Eigen::MatrixXd& t) {
  nlohmann::json list = nlohmann::json::array();
  const auto window = evaluationWindow(cfg);
  const double fs = t.rows() > 1 ? (t.rows() - 1) / (t(t.rows() - 1, 0) - t(0, 0)) : 0.0;
  // Uplift at the steady arms inside the window: columns "support_<j>_x_<chainage>", of the
  // catenary or of every tension section (catenary_<k>/steady_arm_uplift).
  double uplift = 0;
  const auto series = r.seriesPaths();
  for (const std::string& arm : series) {
    if (arm.rfind("catenary", 0) != 0 || !arm.ends_with("/steady_arm_uplift")) continue;
    const Eigen::MatrixXd u = r.read(arm);
    const auto cols = r.columns(arm);
    for (std::size_t c = 0; c < cols.size(); ++c) {
      const auto at = cols[c].rfind("_x_");
      const double x = at == std::string::npos ? NAN : std::stod(cols[c].substr(at + 3));
      if (x >= window[0] && x <= window[1]) uplift = std::max(uplift, u.col(static_cast<Eigen::Index>(c)).maxCoeff());
    }
  }
  // A sliding window of tension sections: each slot's largest steady-arm uplift and its chainage.
  if (std::find(series.begin(), series.end(), "catenary/max_steady_arm_uplift") != series.end()) {
    const Eigen::MatrixXd u = r.read("catenary/max_steady_arm_uplift"), x = r.read("catenary/max_steady_arm_uplift_x");
    for (Eigen::Index i = 0; i < u.rows(); ++i)
      for (Eigen::Index c = 0; c < u.cols(); ++c)
        if (x(i, c) >= window[0] && x(i, c) <= window[1]) uplift = std::max(uplift, u(i, c));
  }
  for (const auto& pc : cfg.pantographs) {
    const Eigen::MatrixXd f = r.read(pc.name + "/contact_force");
    const Eigen::MatrixXd x = r.read(pc.name + "/position");
    // The pantograph's total contact force (both strips of a four-mass head).
    std::vector<double> total(static_cast<std::size_t>(f.rows()));
    for (Eigen::Index i = 0; i < f.rows(); ++i) total[static_cast<std::size_t>(i)] = f.row(i).sum();
    std::size_t first = total.size(), last = 0;
    for (Eigen::Index i = 0; i < x.rows(); ++i)
      if (x(i, 0) >= window[0] && x(i, 0) <= window[1]) {
        first = std::min(first, static_cast<std::size_t>(i));
        last = static_cast<std::size_t>(i) + 1;
      }
    nlohmann::json p = {{"name", pc.name}, {"window_m", {window[0], window[1]}}};
    if (first >= last || !(fs > 2 * cfg.current_collection.lowpass)) {
      p["error"] = first >= last ? "the pantograph never ran through the evaluation window"
                                 : "output interval too long for the low-pass (need sample rate > 2 × lowpass)";
      list.push_back(p);
      continue;
    }
    const auto s = signal::evaluateContactForce(total, first, last, fs, cfg.current_collection.lowpass);
    double lateral = 0;  // largest excursion of the contact on the strips in the window
    if (std::find(series.begin(), series.end(), pc.name + "/contact_lateral") != series.end()) {
      const Eigen::MatrixXd y = r.read(pc.name + "/contact_lateral");
      for (std::size_t i = first; i < last && i < static_cast<std::size_t>(y.rows()); ++i)
        lateral = std::max(lateral, y.row(static_cast<Eigen::Index>(i)).cwiseAbs().maxCoeff());
    }
    p.update({{"mean_N", s.mean},
              {"std_N", s.std},
              {"std_0_5Hz_N", s.std_0_5Hz},
              {"std_5_20Hz_N", s.std_5_20Hz},
              {"stat_max_N", s.stat_max},
              {"stat_min_N", s.stat_min},
              {"max_N", s.max},
              {"min_N", s.min},
              {"loss_of_contact_pct", s.loss_of_contact_pct},
              // Time without contact in the window (samples with F ≤ 0 × the sample interval).
              {"loss_of_contact_s", s.loss_of_contact_pct / 100.0 * static_cast<double>(last - first) / fs},
              {"max_uplift_at_support_mm", 1e3 * uplift},
              {"max_lateral_contact_offset_m", lateral},
              {"speed_m_s", pc.speed},
              // EN 50367 (AC lines): Fm ≤ 0.00097 v² + 70 N with v in km/h.
              {"en50367_mean_limit_N", 0.00097 * std::pow(3.6 * pc.speed, 2) + 70.0}});
    list.push_back(p);
  }
  return list;
}

// In-train forces: per car end the largest compression and tension (coupler + dampers) and the
// range of the relative displacement; per car the speed range and the largest acceleration.
nlohmann::json longitudinalTrain(const io::ResultsReader& r) {
  const Eigen::MatrixXd v = r.read("longitudinal_train/car_speed"), a = r.read("longitudinal_train/car_acceleration");
  nlohmann::json cars = nlohmann::json::array();
  for (Eigen::Index c = 0; c < v.cols(); ++c)
    cars.push_back({{"car", c + 1},
                    {"min_speed_m_s", v.col(c).minCoeff()},
                    {"max_speed_m_s", v.col(c).maxCoeff()},
                    {"max_abs_acceleration_m_s2", v.rows() ? a.col(c).cwiseAbs().maxCoeff() : 0.0}});
  nlohmann::json out = {{"cars", cars}};
  nlohmann::json ends = nlohmann::json::array();
  const auto paths = r.seriesPaths();
  if (std::find(paths.begin(), paths.end(), "longitudinal_train/end_force") != paths.end()) {
    const Eigen::MatrixXd f = r.read("longitudinal_train/end_force"), d = r.read("longitudinal_train/end_deflection");
    for (Eigen::Index e = 0; e < f.cols(); ++e)
      ends.push_back({{"end", std::to_string(e + 1) + "-" + std::to_string(e + 2)},
                      {"max_compression_N", std::max(0.0, f.col(e).maxCoeff())},
                      {"max_tension_N", std::max(0.0, -f.col(e).minCoeff())},
                      {"max_extension_m", std::max(0.0, d.col(e).maxCoeff())},
                      {"max_closing_m", std::max(0.0, -d.col(e).minCoeff())}});
  }
  out["car_ends"] = ends;
  return out;
}

// Traction power supply: per pantograph the voltage range and the largest current; per
// substation the largest active power and the energy delivered over the run (trapezoidal rule
// over the output rows).
nlohmann::json powerSupply(const io::ResultsReader& r) {
  const Eigen::MatrixXd t = r.read("time");
  nlohmann::json pans = nlohmann::json::array(), subs = nlohmann::json::array();
  const auto paths = r.seriesPaths();
  if (std::find(paths.begin(), paths.end(), "power_supply/pantograph_voltage") != paths.end()) {
    const Eigen::MatrixXd u = r.read("power_supply/pantograph_voltage"), i = r.read("power_supply/pantograph_current");
    const auto names = r.columns("power_supply/pantograph_voltage");
    for (Eigen::Index k = 0; k < u.cols(); ++k)
      pans.push_back({{"name", names[static_cast<std::size_t>(k)]},
                      {"min_voltage_V", u.rows() ? u.col(k).minCoeff() : 0.0},
                      {"max_voltage_V", u.rows() ? u.col(k).maxCoeff() : 0.0},
                      {"max_current_A", i.rows() ? i.col(k).maxCoeff() : 0.0}});
  }
  const Eigen::MatrixXd p = r.read("power_supply/substation_active_power");
  const auto names = r.columns("power_supply/substation_active_power");
  for (Eigen::Index k = 0; k < p.cols(); ++k) {
    double energy = 0;
    for (Eigen::Index row = 1; row < p.rows(); ++row) energy += 0.5 * (p(row, k) + p(row - 1, k)) * (t(row, 0) - t(row - 1, 0));
    subs.push_back({{"name", names[static_cast<std::size_t>(k)]}, {"max_active_power_W", p.rows() ? p.col(k).maxCoeff() : 0.0}, {"energy_J", energy}});
  }
  return {{"pantographs", pans}, {"substations", subs}};
}

// Car ends of the multibody train: the largest compression and tension (coupler + dampers along
// x), the coupler's extension and closing, its largest lateral force and the windshield's yaw
// moment.
nlohmann::json multibodyCarEnds(const io::ResultsReader& r) {
  nlohmann::json ends = nlohmann::json::array();
  const auto paths = r.seriesPaths();
  if (std::find(paths.begin(), paths.end(), "multibody_train/end_force") == paths.end()) return {{"car_ends", ends}};
  const Eigen::MatrixXd f = r.read("multibody_train/end_force"), d = r.read("multibody_train/coupler_deflection"),
                        y = r.read("multibody_train/coupler_lateral_force"), m = r.read("multibody_train/windshield_yaw_moment");
  for (Eigen::Index e = 0; e < f.cols(); ++e)
    ends.push_back({{"end", std::to_string(e + 1) + "-" + std::to_string(e + 2)},
                    {"max_compression_N", std::max(0.0, f.col(e).maxCoeff())},
                    {"max_tension_N", std::max(0.0, -f.col(e).minCoeff())},
                    {"max_extension_m", std::max(0.0, d.col(e).maxCoeff())},
                    {"max_closing_m", std::max(0.0, -d.col(e).minCoeff())},
                    {"max_coupler_lateral_force_N", y.col(e).cwiseAbs().maxCoeff()},
                    {"max_windshield_yaw_moment_N_m", m.col(e).cwiseAbs().maxCoeff()}});
  return {{"car_ends", ends}};
}

// Running safety of one car (issue 14; docs/report.md "running_safety"): the worst value of each
// index over the car's wheels or wheelsets, where and when, against its limit and the limit's source.
struct SafetyGeometry {
  double lateral_range = 0;  // m, the contact table's ± range (0: unknown)
  double flange_height = 0;  // m, the wheel profile's flange height (0: unknown)
};

// The derailment criteria the run used (its `derailment_limits` series; none in results before
// issue 14).
SafetyGeometry runningSafetyGeometry(const io::ResultsReader& r, const std::string& car_prefix) {
  SafetyGeometry g;
  const auto series = r.seriesPaths();
  if (std::find(series.begin(), series.end(), car_prefix + "derailment_limits") == series.end()) return g;
  const Eigen::MatrixXd m = r.read(car_prefix + "derailment_limits");
  if (m.rows() == 0 || m.cols() < 2) return g;
  // A contact without a range (the linear one) records infinity: no limit.
  g.lateral_range = std::isfinite(m(0, 0)) ? m(0, 0) : 0.0;
  g.flange_height = std::isfinite(m(0, 1)) ? m(0, 1) : 0.0;
  return g;
}

class RunningSafety {
 public:
  RunningSafety(const Eigen::MatrixXd& t, const Eigen::MatrixXd& s, Eigen::Index first) : t_(t), s_(s), first_(first) {}
  // x: samples from row `first` on (a sliding mean: the window starting there, `shift` = half the
  // window places it at its centre).
  void consider(const std::string& index, const std::vector<double>& x, std::size_t shift, const std::string& where) {
    if (x.empty()) return;
    const auto it = std::max_element(x.begin(), x.end());
    Worst& w = worst_[index];
    if (w.where.empty() || *it > w.value) {
      const Eigen::Index row = std::min<Eigen::Index>(first_ + static_cast<Eigen::Index>(it - x.begin() + static_cast<std::ptrdiff_t>(shift)), t_.rows() - 1);
      w = {*it, where, t_(row, 0), s_(row, 0)};
    }
  }
  // A value known at an instant between output rows (the derailment record: the run's rows end
  // at or before it, so the series may not reach the value that ended the run).
  void considerEvent(const std::string& index, double value, const std::string& where, double time, double chainage) {
    Worst& w = worst_[index];
    if (w.where.empty() || value > w.value) w = {value, where, time, chainage};
  }
  nlohmann::json report(double axle_load_N, const SafetyGeometry& g) const {
    // The limits, with their sources (shared/reference/vehicle_wheel_rail.md §7; [seen] / [recall]
    // as marked there).
    struct Limit {
      const char* index;
      double limit;
      const char* source;
    };
    const double p0_kN = axle_load_N / 1e3;
    const std::vector<Limit> limits = {
        {"derailment_coefficient", 0.8, "Y/Q <= 0.8: high-speed practice (TB/T, GB/T 5599-2019) [recall]; GB/T 5599-1985: 1.2 limit, 1.0 safe [recall]"},
        {"derailment_coefficient_2m", 0.8, "EN 14363: (Y/Q) 2 m sliding mean <= 0.8 [seen]"},
        {"wheel_unloading", 0.65, "GB/T 5599: dQ/Q <= 0.65 [recall]"},
        {"wheel_unloading_dynamic", 0.8, "dQ/Q <= 0.8, dynamic limit of high-speed practice [recall]"},
        {"wheelset_lateral_force", 0.85 * (10.0 + p0_kN / 3.0) * 1e3, "GB/T 5599: H <= 0.85 (10 + P0/3) kN, P0 the static axle load [recall]"},
        {"guiding_force_sum_2m", (10.0 + p0_kN / 3.0) * 1e3, "EN 14363: (sum Y) 2 m mean <= 10 + 2 Q0/3 kN (Prud'homme, alpha = 1) [recall]"},
        {"wheel_lift", g.flange_height, "derailment criterion of this model: the lift exceeds the flange height (the flange no longer overlaps the rail head)"},
        {"flange_climb", g.flange_height, "the flange height: the contact point at the flange tip"},
        {"lateral_displacement", g.lateral_range, "derailment criterion of this model: the wheelset beyond the contact table (wheel_rail.table_range), the flange climbed over"},
    };
    nlohmann::json out = nlohmann::json::object(), indices = nlohmann::json::object();
    std::string worst_key;
    double worst_ratio = -1;
    for (const Limit& l : limits) {
      const std::string from = std::string(l.index) == "wheel_unloading_dynamic" ? "wheel_unloading" : l.index;
      const auto it = worst_.find(from);
      if (it == worst_.end()) continue;
      const Worst& w = it->second;
      nlohmann::json e = {{"value", w.value}, {"where", w.where}, {"time_s", w.time}, {"chainage_m", w.chainage}, {"source", l.source}};
      if (l.limit > 0) {
        e["limit"] = l.limit;
        e["ratio"] = w.value / l.limit;
        e["ok"] = w.value <= l.limit;
        if (w.value / l.limit > worst_ratio) worst_ratio = w.value / l.limit, worst_key = l.index;
      }
      indices[l.index] = e;
    }
    out["indices"] = indices;
    out["worst_index"] = worst_key;
    out["worst_ratio"] = worst_ratio;
    return out;
  }

 private:
  struct Worst {
    double value = 0;
    std::string where;
    double time = 0, chainage = 0;
  };
  const Eigen::MatrixXd& t_;
  const Eigen::MatrixXd& s_;
  Eigen::Index first_;
  std::map<std::string, Worst> worst_;
};

// The derailment record of a run that one ended (root attributes derailment_*), or null.
nlohmann::json derailmentRecord(const io::ResultsReader& r) {
  if (!r.hasAttribute("derailment_car")) return nullptr;
  nlohmann::json d = {{"message", r.hasAttribute("stop_message") ? r.attribute("stop_message") : std::string()}};
  for (const char* k : {"car", "wheelset", "wheel", "kind"}) d[k] = r.attribute(std::string("derailment_") + k);
  for (const char* k : {"time_s", "chainage_m", "value_m", "limit_m"}) d[k] = r.numericAttribute(std::string("derailment_") + k);
  for (const char* k : {"car_index", "wheelset_index"}) d[k] = static_cast<int>(std::lround(r.numericAttribute(std::string("derailment_") + k)));
  return d;
}

// Running-safety and ride indices of every car (docs/validation.md, "Vehicle indices").
// component: "vehicle" (one car) or "multibody_train" (every car of the train).
nlohmann::json carsReport(const io::ResultsReader& r, const CaseConfig& cfg, const Eigen::MatrixXd& t, const std::string& component) {
  nlohmann::json list = nlohmann::json::array();
  const auto series = r.seriesPaths();
  const double fs = t.rows() > 1 ? (t.rows() - 1) / (t(t.rows() - 1, 0) - t(0, 0)) : 0.0;
  const auto& ev = cfg.running_evaluation;
  Eigen::Index first = 0;
  while (first < t.rows() && t(first, 0) < t(0, 0) + ev.skip) ++first;
  for (int car = 1;; ++car) {
    const std::string p = component + "/car_" + std::to_string(car) + "/";
    if (std::find(series.begin(), series.end(), p + "wheel_vertical_force") == series.end()) break;
    nlohmann::json c = {{"name", "car_" + std::to_string(car)}};
    const Eigen::Index n = t.rows() - first;
    if (n < 16 || !(fs > 2 * std::max(ev.force_lowpass, ev.bogie_lowpass))) {
      c["error"] = n < 16 ? "too few output rows after running_evaluation.skip" : "output interval too long for the low-pass filters";
      list.push_back(c);
      continue;
    }
    auto column = [&](const Eigen::MatrixXd& m, Eigen::Index k) {
      return std::vector<double>(m.col(k).data() + first, m.col(k).data() + m.rows());
    };
    const Eigen::MatrixXd Q = r.read(p + "wheel_vertical_force"), Y = r.read(p + "wheel_lateral_force");
    const Eigen::MatrixXd s = r.read(p + "chainage");
    const auto wheels = r.columns(p + "wheel_vertical_force");
    // The static wheel loads of the car's statics (results before issue 14 lack them: the mean).
    const bool has_static = std::find(series.begin(), series.end(), p + "static_wheel_load") != series.end();
    const Eigen::MatrixXd Q_static = has_static ? r.read(p + "static_wheel_load") : Eigen::MatrixXd();
    RunningSafety safety(t, s, first);
    const double speed = (s(s.rows() - 1, 0) - s(0, 0)) / (t(t.rows() - 1, 0) - t(0, 0));
    // EN 14363: Y/Q as the 2 m sliding mean of the running distance.
    const auto window = static_cast<std::size_t>(std::max<long>(1, std::lround(2.0 / std::max(speed, 1e-9) * fs)));
    double yq_max = 0, yq2_max = 0, yq2_p9985 = 0, unload_max = 0, h_max = 0, axle_load = 0;
    std::string yq_wheel, unload_wheel;
    nlohmann::json per_wheel = nlohmann::json::array();
    for (Eigen::Index w = 0; w < Q.cols(); ++w) {
      const auto q = signal::lowpassZeroPhase(column(Q, w), fs, ev.force_lowpass), y = signal::lowpassZeroPhase(column(Y, w), fs, ev.force_lowpass);
      const auto yq = vehicle::derailmentQuotient(y, q, static_cast<int>(w % 2));
      const auto yq2 = vehicle::slidingMean(yq, window);
      double q_static = 0;
      if (has_static && Q_static.rows() > 0) {
        q_static = Q_static(0, w);
      } else {
        for (double v : q) q_static += v / static_cast<double>(q.size());
      }
      double m1 = 0, m2 = 0, un = 0;
      for (double v : yq) m1 = std::max(m1, v);
      for (double v : yq2) m2 = std::max(m2, v);
      std::vector<double> unloading(q.size());
      for (std::size_t i = 0; i < q.size(); ++i) un = std::max(un, unloading[i] = vehicle::wheelUnloadingAt(q[i], q_static));
      const std::string& wheel_name = wheels[static_cast<std::size_t>(w)];
      safety.consider("derailment_coefficient", yq, 0, wheel_name);
      safety.consider("derailment_coefficient_2m", yq2, window / 2, wheel_name);
      safety.consider("wheel_unloading", unloading, 0, wheel_name);
      per_wheel.push_back({{"wheel", wheel_name}, {"static_load_N", q_static}, {"derailment_coefficient_max", m1},
                           {"derailment_coefficient_2m_max", m2}, {"wheel_unloading_max", un}});
      if (m1 > yq_max) yq_max = m1, yq_wheel = wheels[static_cast<std::size_t>(w)];
      yq2_max = std::max(yq2_max, m2);
      // EN 14363: the 2 m means' 0.15 % extremes rejected (their 99.85 % percentile).
      if (!yq2.empty()) yq2_p9985 = std::max(yq2_p9985, signal::percentile(yq2, 99.85));
      if (un > unload_max) unload_max = un, unload_wheel = wheels[static_cast<std::size_t>(w)];
    }
    // Wheelset lateral force H and its limit 0.85 (10 + P0/3) kN, P0 the static axle load in kN.
    const Eigen::MatrixXd H = r.read(p + "wheelset_lateral_force");
    const auto wheelset_names = r.columns(p + "wheelset_lateral_force");
    for (Eigen::Index w = 0; w < H.cols(); ++w) {
      std::vector<double> h = signal::lowpassZeroPhase(column(H, w), fs, ev.force_lowpass);
      for (double& v : h) h_max = std::max(h_max, v = std::abs(v));
      safety.consider("wheelset_lateral_force", h, 0, wheelset_names[static_cast<std::size_t>(w)]);
      axle_load = std::max(axle_load, per_wheel[2 * w]["static_load_N"].get<double>() + per_wheel[2 * w + 1]["static_load_N"].get<double>());
    }
    const double h_limit = 0.85 * (10.0 + axle_load / 1e3 / 3.0) * 1e3;
    // EN 14363 (the sheet §7): ΣY_2m ≤ α (10 + 2Q0/3) kN, α = 1 (passenger vehicles), Q0 the static
    // wheel load = half the axle load: the 2 m sliding mean of H, its max and 99.85 % percentile;
    // running stability from the sliding rms of H over 100 m, band-passed at f0 ± 2 Hz, against
    // (10 + P0/3)/2 kN.
    const auto window100 = static_cast<std::size_t>(std::max<long>(1, std::lround(100.0 / std::max(speed, 1e-9) * fs)));
    double h2_max = 0, h2_p9985 = 0, h_rms = 0, h_f0 = 0;
    std::vector<std::vector<double>> stability_rms;  // every signal's sliding rms, for the ramp-down
    std::vector<double> stability_limits;
    // EN 14363's stability rms needs a record long enough for its f0 search (a PSD line in
    // 1 … 12 Hz: ≥ 1/12 s after the skip); a shorter run reports the other indices and says why
    // these are missing instead of failing.
    std::string stability_error;
    auto stability = [&](const std::vector<double>& x) -> std::optional<vehicle::SlidingRmsStability> {
      try {
        return vehicle::slidingRmsStability(x, fs, window100);
      } catch (const std::invalid_argument& e) {
        stability_error = e.what();
        return std::nullopt;
      }
    };
    for (Eigen::Index w = 0; w < H.cols(); ++w) {
      const auto h = signal::lowpassZeroPhase(column(H, w), fs, ev.force_lowpass);
      std::vector<double> habs = vehicle::slidingMean(h, window);
      for (double& v : habs) v = std::abs(v);
      safety.consider("guiding_force_sum_2m", habs, window / 2, wheelset_names[static_cast<std::size_t>(w)]);
      if (!habs.empty()) h2_max = std::max(h2_max, *std::max_element(habs.begin(), habs.end())), h2_p9985 = std::max(h2_p9985, signal::percentile(habs, 99.85));
      if (std::optional<vehicle::SlidingRmsStability> st = stability(column(H, w))) {
        if (st->rms_max > h_rms) h_rms = st->rms_max, h_f0 = st->frequency;
        stability_rms.push_back(std::move(st->rms));
      }
    }
    const double sum_y_limit = (10.0 + axle_load / 1e3 / 3.0) * 1e3;
    stability_limits.assign(stability_rms.size(), 0.5 * sum_y_limit);
    // Wheel lift, flange climb and the wheelsets' lateral displacement against the rails
    // (unfiltered: geometric quantities).
    for (const auto& [key, what] : {std::pair{"wheel_lift", "wheel_lift"}, std::pair{"flange_climb", "flange_climb"},
                                    std::pair{"wheelset_rail_lateral_displacement", "lateral_displacement"}}) {
      if (std::find(series.begin(), series.end(), p + key) == series.end()) continue;
      const Eigen::MatrixXd m = r.read(p + key);
      const auto names = r.columns(p + key);
      for (Eigen::Index k = 0; k < m.cols(); ++k) {
        std::vector<double> x = column(m, k);
        for (double& v : x) v = std::abs(v);
        safety.consider(what, x, 0, names[static_cast<std::size_t>(k)]);
      }
    }
    // A derailment of this car ended the run: its record's value enters the index it exceeded.
    if (r.hasAttribute("derailment_car") && r.attribute("derailment_car") + "/" == p) {
      const std::string kind = r.attribute("derailment_kind");
      const std::string where = r.attribute("derailment_wheelset") + (kind == "wheel_lift" ? "_" + r.attribute("derailment_wheel") : std::string());
      safety.considerEvent(kind == "wheel_lift" ? "wheel_lift" : "lateral_displacement", std::abs(r.numericAttribute("derailment_value_m")), where,
                           r.numericAttribute("derailment_time_s"), r.numericAttribute("derailment_chainage_m"));
    }
    // EN 14067-6 crosswind criterion (aerodynamics.md §3) when the run had wind on the cars: per
    // bogie the mean ΔQ/Q0 of its windward wheels after the crosswind low-pass, the max over the run.
    if (std::find(series.begin(), series.end(), "aerodynamics/" + p + "yaw_angle") != series.end() && Q.cols() % 4 == 0) {
      std::vector<std::vector<double>> unloading;
      for (Eigen::Index w = 0; w < Q.cols(); ++w) {
        const double q0 = per_wheel[static_cast<std::size_t>(w)]["static_load_N"].get<double>();
        std::vector<double> x = column(Q, w);
        for (double& v : x) v = vehicle::wheelUnloadingAt(v, q0);
        unloading.push_back(fs > 2 * ev.crosswind_lowpass ? signal::lowpassZeroPhase(x, fs, ev.crosswind_lowpass) : x);
      }
      const vehicle::CrosswindUnloading cw = vehicle::crosswindUnloading(unloading, 2);
      nlohmann::json gears = nlohmann::json::array();
      for (std::size_t g = 0; g < cw.gear_max.size(); ++g) gears.push_back({{"bogie", g + 1}, {"windward_mean_unloading_max", cw.gear_max[g]}});
      c["crosswind"] = {{"bogies", gears},
                        {"windward_mean_unloading_max", cw.max},
                        {"bogie", cw.gear + 1},
                        {"time_s", t(first + static_cast<Eigen::Index>(cw.sample), 0)},
                        {"limit", 0.9},
                        {"lowpass_Hz", ev.crosswind_lowpass},
                        {"ok", cw.max <= 0.9},
                        {"source", "EN 14067-6 wheel-unloading criterion dQ/Q0 <= 0.9, mean over a bogie's windward wheels [recall, aerodynamics.md section 3]"}};
    }
    c["running_safety"] = safety.report(axle_load, runningSafetyGeometry(r, p));
    c.update({{"speed_m_s", speed},
              {"wheels", per_wheel},
              {"derailment_coefficient_max", yq_max},
              {"derailment_coefficient_max_wheel", yq_wheel},
              {"derailment_coefficient_2m_max", yq2_max},
              {"wheel_unloading_max", unload_max},
              {"wheel_unloading_max_wheel", unload_wheel},
              {"wheelset_lateral_force_max_N", h_max},
              {"wheelset_lateral_force_limit_N", h_limit},
              {"derailment_coefficient_2m_p99_85", yq2_p9985},
              {"guiding_force_sum_2m_max_N", h2_max},
              {"guiding_force_sum_2m_p99_85_N", h2_p9985},
              {"guiding_force_sum_2m_limit_N", sum_y_limit},
              {"stability_guiding_force_rms_max_N", h_rms},
              {"stability_guiding_force_rms_limit_N", 0.5 * sum_y_limit},
              {"stability_frequency_Hz", h_f0},
              {"static_axle_load_N", axle_load}});
    // Carbody floor accelerations (peak, rms) and Sperling's index at each floor point.
    const Eigen::MatrixXd a = r.read(p + "carbody_acceleration");
    const auto names = r.columns(p + "carbody_acceleration");
    nlohmann::json acc = nlohmann::json::object(), sperling = nlohmann::json::object(), nmv = nlohmann::json::object();
    for (Eigen::Index k = 0; k < a.cols(); ++k) {
      const auto x = column(a, k);
      const auto st = signal::windowStatistics(x);
      const std::string& name = names[static_cast<std::size_t>(k)];
      const bool vertical = name.find("vertical") != std::string::npos;
      acc[name] = {{"peak_m_s2", std::max(std::abs(st.max), std::abs(st.min))}, {"rms_m_s2", std::sqrt(st.std * st.std + st.mean * st.mean)}};
      if (name.find("longitudinal") == std::string::npos)
        sperling[name] = vehicle::sperlingIndex(vertical ? vehicle::SperlingDirection::kVertical : vehicle::SperlingDirection::kLateral, x, fs);
      // EN 12299 N_MV per floor point from its three columns (longitudinal, lateral, vertical in
      // order): 5 s blocks after 5 s settling; a shorter record gives its rms as an indication
      // (`blocks` 0).
      if (name.find("longitudinal") != std::string::npos && k + 2 < a.cols() && fs >= 100.0) {
        const std::vector<double> y = column(a, k + 1), z = column(a, k + 2);
        const double settle = static_cast<double>(x.size()) / fs >= 10.0 ? 5.0 : 0.0;
        const vehicle::MeanComfort m = vehicle::meanComfortNmv(x, y, z, fs, settle);
        nmv[name.substr(0, name.find("_longitudinal"))] = {
            {"n_mv", m.n_mv}, {"a_x_p95_m_s2", m.a_x_p95}, {"a_y_p95_m_s2", m.a_y_p95}, {"a_z_p95_m_s2", m.a_z_p95}, {"blocks", m.blocks}};
      }
    }
    c["carbody_acceleration"] = acc;
    c["sperling"] = sperling;
    c["comfort_nmv"] = nmv;
    // Flexible carbody: dynamic stress and strain at its output points (about the static state).
    for (const char* what : {"stress", "strain"}) {
      const std::string key = std::string("carbody_") + what;
      if (std::find(series.begin(), series.end(), p + key) == series.end()) continue;
      const Eigen::MatrixXd m = r.read(p + key);
      const auto points = r.columns(p + key);
      const std::string unit = std::string(what) == "stress" ? "_Pa" : "";
      nlohmann::json per_point = nlohmann::json::object();
      for (Eigen::Index k = 0; k < m.cols(); ++k) {
        const auto st = signal::windowStatistics(column(m, k));
        per_point[points[static_cast<std::size_t>(k)]] = {{"max_abs" + unit, std::max(std::abs(st.max), std::abs(st.min))},
                                                          {"rms" + unit, std::sqrt(st.std * st.std + st.mean * st.mean)}};
      }
      c[key] = per_point;
    }
    // Bogie-frame lateral acceleration, low-passed (Chinese practice: ≤ 10 Hz; 8-10 m/s² for 6
    // consecutive cycles means hunting): the peak against 8 m/s² and the longest run of cycles
    // above it.
    const Eigen::MatrixXd b = r.read(p + "bogie_lateral_acceleration");
    double bogie = 0;
    std::size_t cycles = 0;
    for (Eigen::Index k = 0; k < b.cols(); ++k) {
      const vehicle::BogieStability st = vehicle::bogieFrameStability(column(b, k), fs, 8.0, 6, ev.bogie_lowpass);
      bogie = std::max(bogie, st.peak);
      cycles = std::max(cycles, st.max_consecutive_cycles);
    }
    c["bogie_lateral_acceleration_max_m_s2"] = bogie;
    // EN 14363 simplified method: sliding rms of the bogie frame's lateral acceleration over 100 m,
    // f0 ± 2 Hz, against (12 − m+/5)/2 m/s², m+ the bogie mass (frame and two wheelsets) in t.
    double bogie_rms = 0, bogie_f0 = 0;
    std::vector<std::vector<double>> bogie_rms_series;
    for (Eigen::Index k = 0; k < b.cols(); ++k) {
      if (std::optional<vehicle::SlidingRmsStability> st = stability(column(b, k))) {
        if (st->rms_max > bogie_rms) bogie_rms = st->rms_max, bogie_f0 = st->frequency;
        bogie_rms_series.push_back(std::move(st->rms));
      }
    }
    if (!stability_error.empty()) c["stability_error"] = "EN 14363 stability rms not evaluated: " + stability_error;
    c["stability_bogie_acceleration_rms_max_m_s2"] = bogie_rms;
    c["stability_bogie_frequency_Hz"] = bogie_f0;
    if (cfg.vehicle) {
      const double bogie_mass_t = (cfg.vehicle->car.bogie_frame.mass + 2.0 * cfg.vehicle->car.wheelset.mass) / 1e3;
      c["stability_bogie_acceleration_rms_limit_m_s2"] = 0.5 * (12.0 - bogie_mass_t / 5.0);
      for (auto& r_b : bogie_rms_series) stability_rms.push_back(std::move(r_b)), stability_limits.push_back(0.5 * (12.0 - bogie_mass_t / 5.0));
    }
    // Ramp-down: the nonlinear critical speed (after the settling time of the starting kick).
    if (cfg.vehicle && cfg.vehicle->deceleration > 0.0) {
      const Eigen::MatrixXd q = r.read(p + "body_displacement"), v = r.read(p + "speed");
      const auto dofs = r.columns(p + "body_displacement");
      std::vector<std::vector<double>> y;
      for (std::size_t k = 0; k < dofs.size(); ++k)
        if (dofs[k].rfind("wheelset_", 0) == 0 && dofs[k].size() > 2 && dofs[k].compare(dofs[k].size() - 2, 2, "_y") == 0) {
          const Eigen::VectorXd col = q.col(static_cast<Eigen::Index>(k));
          y.emplace_back(col.data(), col.data() + col.size());
        }
      const std::vector<double> speeds(v.col(0).data(), v.col(0).data() + v.rows());
      const auto window = static_cast<std::size_t>(std::max<long>(1, std::lround(ev.hunting_window * fs)));
      const auto settle = static_cast<std::size_t>(std::max<long>(0, std::lround(ev.hunting_settle * fs)));
      const double vc = vehicle::rampDownCriticalSpeed(speeds, y, window, ev.hunting_amplitude, settle);
      c["ramp_down_critical_speed_m_s"] = vc > 0 ? nlohmann::json(vc) : nlohmann::json(nullptr);
      c["ramp_down_hunting_at_start"] = vehicle::rampDownHuntsAtStart(y, window, ev.hunting_amplitude, settle);
      // EN 14363's criterion instead of the amplitude: the last 100 m window, after the settling,
      // in which a ΣY or bogie-acceleration sliding rms exceeds its limit.
      const double ve = vehicle::rampDownLimitExceededSpeed(speeds, stability_rms, stability_limits, window100, settle);
      c["ramp_down_en14363_critical_speed_m_s"] = ve > 0 ? nlohmann::json(ve) : nlohmann::json(nullptr);
    }
    c["bogie_lateral_acceleration_limit_m_s2"] = 8.0;
    c["bogie_cycles_above_limit"] = cycles;
    c["bogie_unstable"] = cycles >= 6;
    list.push_back(c);
  }
  return list;
}

namespace {
// Maxima of the track window (docs/report.md, `track`).
template <class Has>
nlohmann::json trackReport(const io::ResultsReader& r, const Has& has) {
  auto minOf = [&](const char* s) { return r.read(s).minCoeff(); };
  auto maxOf = [&](const char* s) { return r.read(s).maxCoeff(); };
  nlohmann::json rail = {{"max_deflection_at_supports_m", -std::min(0.0, minOf("rail/support_vertical_displacement_min"))},
                         {"max_fastener_force_N", std::max(0.0, maxOf("rail/fastener_vertical_force_max"))},
                         {"max_lateral_displacement_m", maxAbs(r.read("rail/rail_lateral_displacement").reshaped())}};
  if (has("sprung_masses/rail_under_wheel_extrema"))
    rail["max_deflection_under_wheels_m"] = -std::min(0.0, r.read("sprung_masses/rail_under_wheel_extrema").col(0).minCoeff());
  nlohmann::json t = {{"rail", rail},
                      {"slab", {{"max_seat_deflection_m", -std::min(0.0, minOf("track_structure/seat_vertical_displacement_min"))}}},
                      {"mortar",
                       {{"max_pressure_Pa", maxOf("track_structure/mortar_pressure_max")},
                        {"max_vertical_force_N", maxOf("track_structure/mortar_vertical_force")}}}};
  nlohmann::json f = {{"max_vertical_reaction_N", maxOf("track_structure/foundation_vertical_reaction")}};
  if (has("track_structure/midspan_displacement")) {
    const Eigen::MatrixXd u = r.read("track_structure/midspan_displacement");
    f["max_midspan_deflection_m"] = -std::min(0.0, u.minCoeff());
    f["max_midspan_uplift_m"] = std::max(0.0, u.maxCoeff());
    if (has("track_structure/midspan_lateral_displacement"))
      f["max_midspan_lateral_displacement_m"] = maxAbs(r.read("track_structure/midspan_lateral_displacement").reshaped());
    t["bridge"] = f;
  } else {
    t["embankment"] = f;
  }
  if (has("sprung_masses/contact_force_extrema")) {
    const Eigen::MatrixXd c = r.read("sprung_masses/contact_force_extrema");
    t["wheels"] = {{"min_contact_force_N", c.col(0).minCoeff()}, {"max_contact_force_N", c.col(1).maxCoeff()}};
  }
  return t;
}
}  // namespace

namespace {
// The per-km and per-section tables of subsystems/line/line_statistics.hpp, one object per row
// (its columns by name), with the limits the maxima are read against. The maxima are of the
// unfiltered rows (the report's running_safety filters the full series at 20 Hz first), so a
// km over a limit is a place to look at, not yet an exceedance by the standard's evaluation.
nlohmann::json lineStatistics(const io::ResultsReader& r, bool sections) {
  nlohmann::json out = {{"limits", {{"yq_max", 0.8}, {"unloading_max", 0.65}}},
                        {"note", "maxima of the unfiltered output rows per car and km (car centre's chainage); limits: Y/Q 0.8, dQ/Q 0.65 (report running_safety)"}};
  auto rows = [&](const std::string& path) {
    const Eigen::MatrixXd m = r.read(path);
    const std::vector<std::string> cols = r.columns(path);
    nlohmann::json list = nlohmann::json::array();
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      nlohmann::json row = nlohmann::json::object();
      for (std::size_t c = 0; c < cols.size(); ++c) row[cols[c]] = m(i, static_cast<Eigen::Index>(c));
      list.push_back(std::move(row));
    }
    return list;
  };
  out["per_km"] = rows("statistics/per_km");
  if (sections) out["per_section"] = rows("statistics/per_section");
  double yq = 0, dq = 0;
  for (const auto& row : out["per_km"]) yq = std::max(yq, row["yq_max"].get<double>()), dq = std::max(dq, row["unloading_max"].get<double>());
  out["yq_max"] = yq;
  out["unloading_max"] = dq;
  return out;
}
}  // namespace

namespace {
// A table of the results (statistics/...), one object per row, its columns by name.
nlohmann::json tableRows(const io::ResultsReader& r, const std::string& path) {
  const Eigen::MatrixXd m = r.read(path);
  const std::vector<std::string> cols = r.columns(path);
  nlohmann::json list = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::object();
    for (std::size_t c = 0; c < cols.size(); ++c) {
      const double v = m(i, static_cast<Eigen::Index>(c));
      row[cols[c]] = std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v);
    }
    list.push_back(std::move(row));
  }
  return list;
}

// The structures' statistics of subsystems/line/section_statistics.hpp: the tables' rows, their
// limits, and the worst span / tension section against them. pantograph_speeds: m/s, by the
// tables' pantograph index (the EN 50367 mean-force limit depends on the speed).
nlohmann::json structureStatistics(const io::ResultsReader& r, const std::function<bool(const std::string&)>& table,
                                   const std::vector<double>& pantograph_speeds) {
  nlohmann::json out = nlohmann::json::object();
  if (table("statistics/per_span")) {
    nlohmann::json spans = tableRows(r, "statistics/per_span");
    nlohmann::json worst = nullptr;
    double worst_a = -1;
    for (auto& row : spans) {
      const double a = row["acc_filtered_max"].get<double>();
      row["acc_ok"] = a <= kBallastlessLimit;
      if (a > worst_a) worst_a = a, worst = row;
    }
    out["per_span"] = spans;
    out["deck_limits"] = {{"acc_filtered_max", kBallastlessLimit},
                          {"acc_filtered_max_ballasted", kBallastedLimit},
                          {"source", "EN 1990 A2.4.4.2.1: deck vertical acceleration <= 5 m/s^2 direct fastened track, <= 3.5 m/s^2 ballasted, "
                                     "frequencies up to 30 Hz [recall, coupled_system.md section 5]; the slab track and the moving-load deck use 5 m/s^2"}};
    if (!worst.is_null()) out["worst_span"] = {{"span", worst["span"]}, {"from", worst["from"]}, {"to", worst["to"]}, {"acc_filtered_max", worst_a},
                                                {"limit", kBallastlessLimit}, {"ratio", worst_a / kBallastlessLimit}, {"ok", worst_a <= kBallastlessLimit}};
  }
  // EN 50367 (AC lines, the sheet pantograph_catenary.md section 3 [seen]): Fm <= 0.00097 v^2 + 70 N,
  // v in km/h; Fm - 3 sigma > 0 (no statistical loss of contact) and sigma <= 0.3 Fm as the
  // common quality criteria [recall].
  auto contact = [&](nlohmann::json rows) {
    for (auto& row : rows) {
      const auto p = static_cast<std::size_t>(row["pantograph"].get<double>());
      const double v = p < pantograph_speeds.size() ? pantograph_speeds[p] : 0.0, fm = row["mean"].get<double>();
      const double limit = 0.00097 * std::pow(3.6 * v, 2) + 70.0;
      row["en50367_mean_limit"] = limit;
      row["mean_ok"] = fm <= limit;
      row["stat_min_ok"] = row["stat_min"].get<double>() > 0.0;
      row["std_ok"] = row["std"].get<double>() <= 0.3 * fm;
    }
    return rows;
  };
  const std::array<std::pair<const char*, const char*>, 3> contact_tables{{{"contact_per_tension_section", "statistics/contact_per_tension_section"},
                                                                          {"contact_per_km", "statistics/contact_per_km"},
                                                                          {"contact_per_section", "statistics/contact_per_section"}}};
  for (const auto& [key, path] : contact_tables)
    if (table(path)) out[key] = contact(tableRows(r, path));
  if (out.contains("contact_per_tension_section")) {
    // The worst section: the smallest Fm - 3 sigma (nearest a statistical loss of contact).
    const nlohmann::json* worst = nullptr;
    for (const auto& row : out["contact_per_tension_section"])
      if (!worst || row["stat_min"].get<double>() < (*worst)["stat_min"].get<double>()) worst = &row;
    if (worst) out["worst_tension_section"] = *worst;
    out["contact_limits"] = {{"source",
                              "EN 50367 (AC): Fm <= 0.00097 v^2 + 70 N, v in km/h [seen]; Fm - 3 sigma > 0 and sigma <= 0.3 Fm, common quality criteria [recall] "
                              "(pantograph_catenary.md section 3); the force low-passed as the report's pantographs evaluation (20 Hz zero phase)"}};
  }
  return out;
}
}  // namespace

nlohmann::json buildReport(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw InputError(path.string() + ": no such results file");
  const io::ResultsReader r(path);
  nlohmann::json j;
  auto attr = [&](const char* name) { return r.hasAttribute(name) ? r.attribute(name) : std::string(); };
  auto num = [&](const char* name) { return r.hasAttribute(name) ? r.numericAttribute(name) : 0.0; };
  j["case"] = {{"name", attr("case_name")}, {"description", attr("case_description")}};
  const Eigen::MatrixXd t = r.read("time");
  const double wall = num("wall_time_s"), simulated = num("simulated_time_s");
  j["run"] = {{"hstsim_version", attr("hstsim_version")},
              {"completed", num("completed") == 1.0},
              {"start_time_s", t.rows() ? t(0, 0) : 0.0},
              {"end_time_s", t.rows() ? t(t.rows() - 1, 0) : 0.0},
              {"output_rows", t.rows()},
              {"wall_time_s", wall},
              {"macro_steps", num("macro_steps")},
              {"integrator_steps", num("integrator_steps")},
              {"integration_time_s", num("integration_time_s")},
              {"output_time_s", num("output_time_s")},
              {"peak_memory_mib", num("peak_memory_mib")},
              {"real_time_factor", wall > 0 ? simulated / wall : 0.0},
              {"stopped_by", attr("stopped_by")}};
  // Wall time by component (its advance, and the exchanges that feed it), Gauss–Seidel order.
  if (r.hasAttribute("components")) {
    nlohmann::json split = nlohmann::json::object();
    std::stringstream names(attr("components"));
    for (std::string n; std::getline(names, n, ',');)
      split[n] = {{"advance_s", num(("time_advance_" + n + "_s").c_str())}, {"exchange_s", num(("time_exchange_" + n + "_s").c_str())}};
    j["run"]["time_by_component"] = split;
  }

  const auto series = r.seriesPaths();
  auto has = [&](const std::string& s) { return std::find(series.begin(), series.end(), s) != series.end(); };
  if (has("bridge/midspan_displacement")) {
    const Eigen::MatrixXd u = r.read("bridge/midspan_displacement");
    const Eigen::MatrixXd a = r.read("bridge/midspan_acceleration");
    const double fs = t.rows() > 1 ? (t.rows() - 1) / (t(t.rows() - 1, 0) - t(0, 0)) : 0.0;
    nlohmann::json spans = nlohmann::json::array();
    double worst_u = 0, worst_a = 0, worst_af = 0;
    for (Eigen::Index s = 0; s < u.cols(); ++s) {
      const Eigen::VectorXd us = u.col(s), as = a.col(s);
      std::vector<double> av(as.data(), as.data() + as.size());
      const std::vector<double> af = fs > 0 ? zeroPhaseLowPass(av, fs, kDeckAccelerationCutoffHz) : av;
      double amax_f = 0;
      for (double v : af) amax_f = std::max(amax_f, std::abs(v));
      const double down = us.size() ? std::max(0.0, -us.minCoeff()) : 0.0;
      const double up = us.size() ? std::max(0.0, us.maxCoeff()) : 0.0;
      spans.push_back({{"span", s + 1},
                       {"max_deflection_m", down},
                       {"max_uplift_m", up},
                       {"max_acceleration_m_s2", maxAbs(as)},
                       {"max_acceleration_30hz_m_s2", amax_f}});
      worst_u = std::max(worst_u, down);
      worst_a = std::max(worst_a, maxAbs(as));
      worst_af = std::max(worst_af, amax_f);
    }
    nlohmann::json b = {{"spans", spans},
                        {"max_deflection_m", worst_u},
                        {"max_acceleration_m_s2", worst_a},
                        {"max_acceleration_30hz_m_s2", worst_af},
                        {"acceleration_limit_m_s2", kBallastlessLimit},
                        {"acceleration_ok", worst_af <= kBallastlessLimit}};
    if (has("bridge/bearing_force")) b["max_bearing_force_N"] = maxAbs(r.read("bridge/bearing_force").reshaped());
    // Absolute lateral deck displacement (the earthquake's direction; absolute in both
    // earthquake formulations, relative to the fixed ground without one).
    if (has("bridge/midspan_lateral_displacement"))
      b["max_lateral_displacement_m"] = maxAbs(r.read("bridge/midspan_lateral_displacement").reshaped());
    // The deck in the wind (bridge.wind, coupling/aero_deck): per span the lateral response at
    // midspan and the resultant wind load, mean and extreme over the run.
    if (has("deck_wind/span_load") && has("bridge/midspan_lateral_acceleration")) {
      const Eigen::MatrixXd uy = r.read("bridge/midspan_lateral_displacement"), ay = r.read("bridge/midspan_lateral_acceleration");
      const Eigen::MatrixXd rx = r.read("bridge/midspan_twist"), f = r.read("deck_wind/span_load");
      nlohmann::json w = nlohmann::json::array();
      for (Eigen::Index s = 0; s < uy.cols(); ++s)
        w.push_back({{"span", s + 1},
                     {"mean_lateral_displacement_m", uy.col(s).mean()},
                     {"max_lateral_displacement_m", maxAbs(uy.col(s))},
                     {"max_lateral_acceleration_m_s2", maxAbs(ay.col(s))},
                     {"max_twist_rad", maxAbs(rx.col(s))},
                     {"mean_lateral_load_N", f.col(3 * s).mean()},
                     {"max_lateral_load_N", maxAbs(f.col(3 * s))},
                     {"mean_vertical_load_N", f.col(3 * s + 1).mean()}});
      b["wind"] = {{"spans", w}};
    }
    j["bridge"] = b;
  }
  // Earthquake: the ground motion the supports saw (max over supports and output rows).
  if (has("bridge/ground_acceleration")) {
    const Eigen::MatrixXd ga = r.read("bridge/ground_acceleration"), gd = r.read("bridge/ground_displacement");
    const auto cols = r.columns("bridge/ground_acceleration");
    double pga_lat = 0, pga_vert = 0, pgd_lat = 0, pgd_vert = 0;
    for (std::size_t c = 0; c < cols.size(); ++c) {
      const bool lateral = cols[c].size() >= 8 && cols[c].compare(cols[c].size() - 8, 8, "_lateral") == 0;
      const double a = maxAbs(ga.col(static_cast<Eigen::Index>(c))), d = maxAbs(gd.col(static_cast<Eigen::Index>(c)));
      (lateral ? pga_lat : pga_vert) = std::max(lateral ? pga_lat : pga_vert, a);
      (lateral ? pgd_lat : pgd_vert) = std::max(lateral ? pgd_lat : pgd_vert, d);
    }
    nlohmann::json e = {{"peak_ground_acceleration_m_s2", std::max(pga_lat, pga_vert)},
                        {"peak_ground_acceleration_lateral_m_s2", pga_lat},
                        {"peak_ground_acceleration_vertical_m_s2", pga_vert},
                        {"peak_ground_displacement_lateral_m", pgd_lat},
                        {"peak_ground_displacement_vertical_m", pgd_vert}};
    if (has("bridge/bearing_lateral_force")) e["max_bearing_lateral_force_N"] = maxAbs(r.read("bridge/bearing_lateral_force").reshaped());
    if (r.hasAttribute("effective_case")) {
      CaseConfig cfg;
      io::readConfig(io::ConfigTree::parse(attr("effective_case"), path.string() + ":effective_case"), cfg);
      if (cfg.earthquake) {
        e["record"] = cfg.earthquake->motion.file;
        e["target_pga_m_s2"] = cfg.earthquake->motion.target_pga;
        e["apparent_velocity_m_s"] = cfg.earthquake->motion.apparent_velocity;
        e["formulation"] = cfg.earthquake->formulation == bridge::EarthquakeFormulation::kAbsolute ? "absolute" : "relative";
      }
    }
    j["earthquake"] = e;
  }
  if (has("track_structure/mortar_pressure_max")) j["track"] = trackReport(r, has);
  if (r.hasAttribute("effective_case")) {
    CaseConfig cfg;
    io::readConfig(io::ConfigTree::parse(attr("effective_case"), path.string() + ":effective_case"), cfg);
    if (cfg.catenary) j["pantographs"] = currentCollection(r, cfg, t);
    if (cfg.vehicle) j["cars"] = carsReport(r, cfg, t, "vehicle");
    if (cfg.multibody_train) {
      j["cars"] = carsReport(r, cfg, t, "multibody_train");
      j["multibody_train"] = multibodyCarEnds(r);
    }
    if (cfg.vehicle || cfg.multibody_train) {
      // The derailment record (null without one), also in the derailed car's running_safety.
      const nlohmann::json d = derailmentRecord(r);
      j["running_safety"] = {{"derailment", d}};
      if (!d.is_null())
        for (auto& c : j["cars"])
          if (c["name"].get<std::string>() == "car_" + std::to_string(d["car_index"].get<int>())) c["running_safety"]["derailment"] = d;
    }
  }
  // Tables are not series: whether the run wrote its statistics (a run without cars has none).
  auto table = [&](const std::string& path) {
    try {
      return !r.columns(path).empty();
    } catch (const std::exception&) {
      return false;
    }
  };
  if (table("statistics/per_km")) j["line_statistics"] = lineStatistics(r, table("statistics/per_section"));
  if (table("statistics/per_span") || table("statistics/contact_per_km")) {
    std::vector<double> speeds;
    if (r.hasAttribute("effective_case")) {
      CaseConfig cfg;
      io::readConfig(io::ConfigTree::parse(attr("effective_case"), path.string() + ":effective_case"), cfg);
      for (const auto& pc : cfg.pantographs) speeds.push_back(pc.speed);
    }
    j["structure_statistics"] = structureStatistics(r, table, speeds);
  }
  if (has("longitudinal_train/car_speed")) j["longitudinal_train"] = longitudinalTrain(r);
  if (has("power_supply/substation_active_power")) j["power_supply"] = powerSupply(r);
  return j;
}

namespace {
double nmvAt(const nlohmann::json& car, const char* point) {
  const auto& n = car["comfort_nmv"];
  return n.contains(point) ? n[point].value("n_mv", 0.0) : 0.0;
}
}  // namespace

std::string formatReport(const nlohmann::json& j) {
  std::ostringstream o;
  char line[512];
  o << "case: " << j["case"]["name"].get<std::string>() << "\n";
  const auto& run = j["run"];
  const std::string stopped = run.value("stopped_by", std::string());
  std::snprintf(line, sizeof line, "run: t = %.4g .. %.4g s, %s, %.1fx real time\n", run["start_time_s"].get<double>(),
                run["end_time_s"].get<double>(),
                run["completed"].get<bool>() ? "completed" : !stopped.empty() ? ("ended by " + stopped).c_str() : "NOT completed",
                run["real_time_factor"].get<double>());
  o << line;
  if (j.contains("running_safety") && !j["running_safety"]["derailment"].is_null())
    o << "DERAILMENT: " << j["running_safety"]["derailment"]["message"].get<std::string>() << "\n";
  if (j.contains("bridge")) {
    const auto& b = j["bridge"];
    o << "bridge midspans:\n  span   max deflection [mm]   max uplift [mm]   max accel [m/s2]   max accel <=30 Hz [m/s2]\n";
    for (const auto& s : b["spans"]) {
      std::snprintf(line, sizeof line, "  %4d   %19.3f   %15.3f   %16.3f   %24.3f\n", s["span"].get<int>(),
                    1e3 * s["max_deflection_m"].get<double>(), 1e3 * s["max_uplift_m"].get<double>(),
                    s["max_acceleration_m_s2"].get<double>(), s["max_acceleration_30hz_m_s2"].get<double>());
      o << line;
    }
    std::snprintf(line, sizeof line,
                  "  worst: deflection %.3f mm, deck acceleration %.3f m/s2 (<=30 Hz; EN 1990 limit %.1f m/s2: %s)\n",
                  1e3 * b["max_deflection_m"].get<double>(), b["max_acceleration_30hz_m_s2"].get<double>(),
                  b["acceleration_limit_m_s2"].get<double>(), b["acceleration_ok"].get<bool>() ? "ok" : "EXCEEDED");
    o << line;
    if (b.contains("max_bearing_force_N")) {
      std::snprintf(line, sizeof line, "  max dynamic bearing force %.1f kN\n", 1e-3 * b["max_bearing_force_N"].get<double>());
      o << line;
    }
    if (b.contains("wind")) {
      o << "bridge deck wind (midspan; loads per span, +y left):\n"
           "  span   lateral mean/max [mm]   lateral accel max [m/s2]   twist max [mrad]   lateral load mean/max [kN]   lift mean [kN]\n";
      for (const auto& s : b["wind"]["spans"]) {
        std::snprintf(line, sizeof line, "  %4d   %10.3f / %8.3f   %24.4f   %16.4f   %12.1f / %11.1f   %14.1f\n", s["span"].get<int>(),
                      1e3 * s["mean_lateral_displacement_m"].get<double>(), 1e3 * s["max_lateral_displacement_m"].get<double>(),
                      s["max_lateral_acceleration_m_s2"].get<double>(), 1e3 * s["max_twist_rad"].get<double>(), 1e-3 * s["mean_lateral_load_N"].get<double>(),
                      1e-3 * s["max_lateral_load_N"].get<double>(), 1e-3 * s["mean_vertical_load_N"].get<double>());
        o << line;
      }
    }
  }
  if (j.contains("earthquake") && j["bridge"].contains("max_lateral_displacement_m")) {
    std::snprintf(line, sizeof line, "  max lateral deck displacement %.3f mm (absolute)\n", 1e3 * j["bridge"]["max_lateral_displacement_m"].get<double>());
    o << line;
  }
  if (j.contains("earthquake")) {
    const auto& e = j["earthquake"];
    std::snprintf(line, sizeof line,
                  "earthquake: peak ground acceleration %.3f m/s2 (lateral %.3f, vertical %.3f), peak ground displacement lateral %.1f mm, vertical %.1f mm\n",
                  e["peak_ground_acceleration_m_s2"].get<double>(), e["peak_ground_acceleration_lateral_m_s2"].get<double>(),
                  e["peak_ground_acceleration_vertical_m_s2"].get<double>(), 1e3 * e["peak_ground_displacement_lateral_m"].get<double>(),
                  1e3 * e["peak_ground_displacement_vertical_m"].get<double>());
    o << line;
    if (e.contains("max_bearing_lateral_force_N")) {
      std::snprintf(line, sizeof line, "  max lateral bearing force %.1f kN\n", 1e-3 * e["max_bearing_lateral_force_N"].get<double>());
      o << line;
    }
  }
  if (j.contains("track")) {
    const auto& t = j["track"];
    std::snprintf(line, sizeof line,
                  "track: rail deflection at supports %.3f mm, fastener force %.1f kN, slab seat %.3f mm, mortar pressure %.1f kPa\n",
                  1e3 * t["rail"]["max_deflection_at_supports_m"].get<double>(), 1e-3 * t["rail"]["max_fastener_force_N"].get<double>(),
                  1e3 * t["slab"]["max_seat_deflection_m"].get<double>(), 1e-3 * t["mortar"]["max_pressure_Pa"].get<double>());
    o << line;
    if (t.contains("bridge")) {
      std::snprintf(line, sizeof line, "  bridge under the track: midspan deflection %.3f mm, bearing reactions up to %.1f kN\n",
                    1e3 * t["bridge"]["max_midspan_deflection_m"].get<double>(), 1e-3 * t["bridge"]["max_vertical_reaction_N"].get<double>());
      o << line;
    }
    if (t.contains("wheels")) {
      std::snprintf(line, sizeof line, "  wheel-rail contact force %.1f .. %.1f kN\n", 1e-3 * t["wheels"]["min_contact_force_N"].get<double>(),
                    1e-3 * t["wheels"]["max_contact_force_N"].get<double>());
      o << line;
    }
  }
  if (j.contains("pantographs")) {
    o << "current collection (contact force, 20 Hz low-pass, evaluation window):\n";
    for (const auto& p : j["pantographs"]) {
      const auto w = p["window_m"];
      if (p.contains("error")) {
        o << "  " << p["name"].get<std::string>() << ": " << p["error"].get<std::string>() << "\n";
        continue;
      }
      std::snprintf(line, sizeof line,
                    "  %s  [%.1f, %.1f] m: Fm %.1f N (EN 50367 limit %.1f), sigma %.1f N (0-5 Hz %.1f, 5-20 Hz %.1f),\n"
                    "      Fm+3s %.1f, Fm-3s %.1f, max %.1f, min %.1f N, loss of contact %.2f %%, max uplift at support %.1f mm\n",
                    p["name"].get<std::string>().c_str(), w[0].get<double>(), w[1].get<double>(), p["mean_N"].get<double>(),
                    p["en50367_mean_limit_N"].get<double>(), p["std_N"].get<double>(), p["std_0_5Hz_N"].get<double>(),
                    p["std_5_20Hz_N"].get<double>(), p["stat_max_N"].get<double>(), p["stat_min_N"].get<double>(),
                    p["max_N"].get<double>(), p["min_N"].get<double>(), p["loss_of_contact_pct"].get<double>(),
                    p["max_uplift_at_support_mm"].get<double>());
      o << line;
    }
  }
  if (j.contains("cars")) {
    o << "cars (indices after running_evaluation.skip; docs/validation.md names the standards):\n";
    for (const auto& c : j["cars"]) {
      if (c.contains("error")) {
        o << "  " << c["name"].get<std::string>() << ": " << c["error"].get<std::string>() << "\n";
        continue;
      }
      const auto& sp = c["sperling"];
      std::snprintf(line, sizeof line,
                    "  %s at %.1f m/s: Y/Q max %.3f (2 m mean %.3f), wheel unloading %.3f, wheelset lateral force %.1f kN (limit %.1f),\n"
                    "      bogie lateral acceleration %.2f m/s2 (limit 8), Sperling front lateral %.2f vertical %.2f, rear lateral %.2f vertical %.2f,\n"
                    "      comfort N_MV front %.2f rear %.2f\n",
                    c["name"].get<std::string>().c_str(), c["speed_m_s"].get<double>(), c["derailment_coefficient_max"].get<double>(),
                    c["derailment_coefficient_2m_max"].get<double>(), c["wheel_unloading_max"].get<double>(),
                    1e-3 * c["wheelset_lateral_force_max_N"].get<double>(), 1e-3 * c["wheelset_lateral_force_limit_N"].get<double>(),
                    c["bogie_lateral_acceleration_max_m_s2"].get<double>(), sp.value("front_lateral", 0.0), sp.value("front_vertical", 0.0),
                    sp.value("rear_lateral", 0.0), sp.value("rear_vertical", 0.0), nmvAt(c, "front"), nmvAt(c, "rear"));
      o << line;
      if (c.contains("stability_error")) o << "      " << c["stability_error"].get<std::string>() << "\n";
      if (c.contains("crosswind")) {
        const auto& cw = c["crosswind"];
        std::snprintf(line, sizeof line, "      crosswind (EN 14067-6): bogie mean windward dQ/Q0 max %.3f (bogie %d, t = %.4g s, %.3g Hz low-pass) / limit 0.9%s\n",
                      cw["windward_mean_unloading_max"].get<double>(), cw["bogie"].get<int>(), cw["time_s"].get<double>(), cw["lowpass_Hz"].get<double>(),
                      cw["ok"].get<bool>() ? "" : "  EXCEEDED");
        o << line;
      }
      if (c.contains("running_safety") && c["running_safety"].contains("indices")) {
        const auto& rs = c["running_safety"];
        o << "      running safety (worst / limit, where, when; source in --json):\n";
        for (const auto& [key, e] : rs["indices"].items()) {
          const bool metres = key == "wheel_lift" || key == "flange_climb" || key == "lateral_displacement";
          const bool newton = key == "wheelset_lateral_force" || key == "guiding_force_sum_2m";
          const double f = metres ? 1e3 : newton ? 1e-3 : 1.0;
          const char* unit = metres ? " mm" : newton ? " kN" : "";
          std::snprintf(line, sizeof line, "        %-26s %9.3f%s / %s  %-22s t = %.4g s, s = %.1f m%s\n", key.c_str(), f * e["value"].get<double>(), unit,
                        e.contains("limit") ? (std::to_string(f * e["limit"].get<double>()).substr(0, 7) + unit).c_str() : "-",
                        e["where"].get<std::string>().c_str(), e["time_s"].get<double>(), e["chainage_m"].get<double>(),
                        e.contains("ok") && !e["ok"].get<bool>() ? "  EXCEEDED" : "");
          o << line;
        }
        if (!rs["worst_index"].get<std::string>().empty()) {
          std::snprintf(line, sizeof line, "        worst against its limit: %s (%.0f %% of the limit)\n", rs["worst_index"].get<std::string>().c_str(),
                        100.0 * rs["worst_ratio"].get<double>());
          o << line;
        }
      }
    }
  }
  if (j.contains("longitudinal_train")) {
    o << "longitudinal train: car ends (coupler + dampers)\n   end    max compression [kN]   max tension [kN]   extension / closing [mm]\n";
    for (const auto& e : j["longitudinal_train"]["car_ends"]) {
      std::snprintf(line, sizeof line, "  %5s   %20.1f   %16.1f   %8.1f / %.1f\n", e["end"].get<std::string>().c_str(),
                    1e-3 * e["max_compression_N"].get<double>(), 1e-3 * e["max_tension_N"].get<double>(),
                    1e3 * e["max_extension_m"].get<double>(), 1e3 * e["max_closing_m"].get<double>());
      o << line;
    }
  }
  if (j.contains("power_supply")) {
    o << "power supply: pantographs\n  pantograph        min voltage [kV]   max voltage [kV]   max current [A]\n";
    for (const auto& e : j["power_supply"]["pantographs"]) {
      std::snprintf(line, sizeof line, "  %-16s  %16.3f   %16.3f   %15.1f\n", e["name"].get<std::string>().c_str(), 1e-3 * e["min_voltage_V"].get<double>(),
                    1e-3 * e["max_voltage_V"].get<double>(), e["max_current_A"].get<double>());
      o << line;
    }
    o << "power supply: substations\n  substation        max active power [MW]   energy [MWh]\n";
    for (const auto& e : j["power_supply"]["substations"]) {
      std::snprintf(line, sizeof line, "  %-16s  %21.3f   %12.4f\n", e["name"].get<std::string>().c_str(), 1e-6 * e["max_active_power_W"].get<double>(),
                    e["energy_J"].get<double>() / 3.6e9);
      o << line;
    }
  }
  if (j.contains("multibody_train")) {
    o << "multibody train: car ends\n   end    max compression [kN]   max tension [kN]   coupler lateral [kN]   windshield yaw [kN m]\n";
    for (const auto& e : j["multibody_train"]["car_ends"]) {
      std::snprintf(line, sizeof line, "  %5s   %20.2f   %16.2f   %20.2f   %21.2f\n", e["end"].get<std::string>().c_str(),
                    1e-3 * e["max_compression_N"].get<double>(), 1e-3 * e["max_tension_N"].get<double>(),
                    1e-3 * e["max_coupler_lateral_force_N"].get<double>(), 1e-3 * e["max_windshield_yaw_moment_N_m"].get<double>());
      o << line;
    }
  }
  if (j.contains("line_statistics")) {
    // The worst km of each index over every car (the per-km maxima of the unfiltered rows).
    const auto& ls = j["line_statistics"];
    const auto& rows = ls["per_km"];
    auto worst = [&](const char* key, double& v, double& km, int& car) {
      v = -1e300, km = 0, car = 0;
      for (const auto& r : rows)
        if (r[key].get<double>() > v) v = r[key].get<double>(), km = r["km_from"].get<double>(), car = static_cast<int>(r["car"].get<double>());
    };
    std::snprintf(line, sizeof line, "line statistics: %zu rows (km x car, statistics/per_km); worst km of each index (unfiltered rows):\n", rows.size());
    o << line;
    for (const auto& [key, label] : {std::pair{"yq_max", "Y/Q"}, std::pair{"unloading_max", "dQ/Q"}, std::pair{"h_max", "|H| [N]"},
                                     std::pair{"carbody_lateral_acc_max", "carbody lateral [m/s^2]"},
                                     std::pair{"carbody_vertical_acc_max", "carbody vertical [m/s^2]"}}) {
      if (rows.empty()) break;
      double v, km;
      int car;
      worst(key, v, km, car);
      std::snprintf(line, sizeof line, "  %-26s %10.4g at km %.0f, car %d\n", label, v, km / 1000.0, car + 1);
      o << line;
    }
  }
  if (j.contains("structure_statistics")) {
    const auto& ss = j["structure_statistics"];
    if (ss.contains("worst_span")) {
      const auto& w = ss["worst_span"];
      std::snprintf(line, sizeof line, "deck per span (statistics/per_span, %zu spans): worst span %d [%.1f, %.1f] m, acceleration <=30 Hz %.3f m/s2 / limit %.1f%s\n",
                    ss["per_span"].size(), static_cast<int>(w["span"].get<double>()), w["from"].get<double>(), w["to"].get<double>(),
                    w["acc_filtered_max"].get<double>(), w["limit"].get<double>(), w["ok"].get<bool>() ? "" : "  EXCEEDED");
      o << line;
    }
    if (ss.contains("contact_per_tension_section")) {
      o << "contact force per tension section (statistics/contact_per_tension_section; 20 Hz low-pass):\n"
           "  section  pantograph   from [m]     to [m]   Fm [N] (limit)    sigma   Fm-3s   Fm+3s     max     min  loss [%]\n";
      for (const auto& row : ss["contact_per_tension_section"]) {
        std::snprintf(line, sizeof line, "  %7.0f  %10.0f  %9.1f  %9.1f  %6.1f (%5.1f)  %7.1f  %6.1f  %6.1f  %6.1f  %6.1f  %8.2f%s\n", row["tension_section"].get<double>(),
                      row["pantograph"].get<double>() + 1, row["from"].get<double>(), row["to"].get<double>(), row["mean"].get<double>(),
                      row["en50367_mean_limit"].get<double>(), row["std"].get<double>(), row["stat_min"].get<double>(), row["stat_max"].get<double>(),
                      row["max"].get<double>(), row["min"].get<double>(), row["loss_of_contact_pct"].get<double>(),
                      row["mean_ok"].get<bool>() && row["stat_min_ok"].get<bool>() ? "" : "  LIMIT");
        o << line;
      }
    }
  }
  return o.str();
}

}  // namespace hstsim::app
