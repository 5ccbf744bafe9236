#pragma once
// The case section `longitudinal_train.traction`: drive (per motored axle), effort envelopes,
// adhesion, driver, brakes and the train's electrical side (shared/reference/traction_power.md
// §2, §7, §8, §10, §11). Used by the longitudinal train, which holds all state.
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "hstsim/core/schema.hpp"
#include "subsystems/traction/adhesion.hpp"
#include "subsystems/traction/drive.hpp"
#include "subsystems/traction/effort.hpp"

namespace hstsim::traction {

enum class DriverMode { kNotchTime, kNotchChainage, kTargetSpeed };

// The driver's command: a notch in [−1, 1] (+ traction as a share of the envelope, − service
// brake as a share of the full service brake) as a piecewise-linear programme of time or of the
// lead car's chainage, or a target-speed programme of time followed by a proportional
// controller; the applied notch is rate-limited so that the jerk stays below jerk_limit.
struct DriverConfig {
  DriverMode mode = DriverMode::kNotchTime;
  std::vector<double> at;       // s or m (by mode), ascending
  std::vector<double> notch;    // -, kNotchTime / kNotchChainage
  std::vector<double> target_speed;  // m/s, kTargetSpeed
  double speed_gain = 0.5;      // 1/(m/s), notch per m/s of speed error (target speed)
  double jerk_limit = 0.7;      // m/s³ [recall 0.6–0.8]
  double emergency_time = 1e30;  // s, emergency brake from then on (default: never; finite so the effective case reads back)

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.choice("mode", mode, {{"notch_time", DriverMode::kNotchTime}, {"notch_chainage", DriverMode::kNotchChainage}, {"target_speed", DriverMode::kTargetSpeed}},
             {"-", "notch_time / notch_chainage: notch programme; target_speed: target speed vs time with a proportional controller"});
    v.required("at", at, {"s or m", "Times (notch_time, target_speed) or lead-car chainages (notch_chainage) of the programme, ascending"});
    v.optional("notch", notch, {"-", "Notch at each point: + traction share of the envelope, - service-brake share"}, s::between(-1.0, 1.0));
    v.optional("target_speed", target_speed, {"m/s", "Target speed at each point (target_speed)"}, s::nonNegative());
    v.optional("speed_gain", speed_gain, {"s/m", "Notch per m/s of speed error (target_speed)"}, s::positive());
    v.optional("jerk_limit", jerk_limit, {"m/s^3", "Jerk limit of the applied notch"}, s::positive());
    v.optional("emergency_time", emergency_time, {"s", "Emergency brake (pneumatic only, electric brake off) from this time on"}, s::nonNegative());
    bool ok = !at.empty();
    for (std::size_t i = 1; ok && i < at.size(); ++i) ok = at[i] > at[i - 1];
    v.check(ok, "at", "needs at least one point, ascending");
    const std::vector<double>& values = mode == DriverMode::kTargetSpeed ? target_speed : notch;
    v.check(values.size() == at.size(), mode == DriverMode::kTargetSpeed ? "target_speed" : "notch", "needs one value per point of `at`");
  }
  // Programme value at the abscissa s (time or chainage), held beyond the ends.
  double programme(double s) const;
};

struct BrakeConfig {
  double service_deceleration = 0.9;   // m/s², full service brake (notch −1) [chosen]
  double emergency_deceleration = 1.1; // m/s² [chosen]
  double pneumatic_time_constant = 0.8;// s, brake-cylinder build-up [chosen]
  double electric_fade_start = 2.78;   // m/s (10 km/h): below this the electric brake fades ...
  double electric_fade_end = 1.39;     // m/s (5 km/h): ... to zero here [recall §8]
  double stop_speed = 0.05;            // m/s, the pneumatic brake force is ramped over ±this (no reversal at rest)

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("service_deceleration", service_deceleration, {"m/s^2", "Deceleration of the full service brake"}, s::positive());
    v.optional("emergency_deceleration", emergency_deceleration, {"m/s^2", "Deceleration of the emergency brake (pneumatic only)"}, s::positive());
    v.optional("pneumatic_time_constant", pneumatic_time_constant, {"s", "First-order lag of the pneumatic (disc) brake"}, s::positive());
    v.optional("electric_fade_start", electric_fade_start, {"m/s", "Speed below which the electric brake fades"}, s::positive());
    v.optional("electric_fade_end", electric_fade_end, {"m/s", "Speed at which the electric brake is gone"}, s::nonNegative());
    v.optional("stop_speed", stop_speed, {"m/s", "Speed scale of the pneumatic force's sign at rest"}, s::positive());
    v.check(electric_fade_end < electric_fade_start, "electric_fade_end", "must be below electric_fade_start");
  }
};

struct PantographPlace {
  int car = 0;          // index in the formation
  double offset = 0.0;  // m, ahead of the car's centre

  template <class V>
  void visit(V& v) {
    v.required("car", car, {"-", "Car carrying the pantograph (0 = lead)"}, schema::atLeast(0));
    v.optional("offset", offset, {"m", "Position ahead of the car's centre"});
  }
};

struct ElectricalConfig {
  double efficiency = 0.85;            // -, η pantograph ↔ wheel [seen: a planning model's 0.85]
  double auxiliary_power = 2.0e5;      // W [chosen]
  double nominal_voltage = 25.0e3;     // V RMS
  LimitTable traction_limit{{17.5e3, 19.0e3}, {0.0, 1.0}};   // [chosen §10]
  LimitTable regeneration_limit{{27.5e3, 29.0e3}, {1.0, 0.0}};  // [chosen §10]
  double hysteresis = 200.0;           // V, width of the play operator on the voltage [chosen]
  double dc_capacitance = 0.06;        // F, all DC links of the train together [chosen: 10 mF per motor car, 6 motor cars]
  double dc_voltage = 3000.0;          // V
  double dc_min_voltage = 2700.0;      // V, the inverters stop below it
  std::vector<PantographPlace> pantographs;

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("efficiency", efficiency, {"-", "Efficiency pantograph to wheel (transformer, converters, motor, gear)"}, s::Range{0.0, 1.0, true, false});
    v.optional("auxiliary_power", auxiliary_power, {"W", "Auxiliary power of the train"}, s::nonNegative());
    v.optional("nominal_voltage", nominal_voltage, {"V", "Supply voltage (RMS) while nothing sets it"}, s::positive());
    v.section("traction_limit", traction_limit, {"", "I_max/I_rated vs pantograph voltage when motoring"});
    v.section("regeneration_limit", regeneration_limit, {"", "I_max/I_rated vs pantograph voltage when regenerating"});
    v.optional("hysteresis", hysteresis, {"V", "Width of the hysteresis (play) on the voltage the limits read"}, s::nonNegative());
    v.optional("dc_capacitance", dc_capacitance, {"F", "DC-link capacitance of the train"}, s::positive());
    v.optional("dc_voltage", dc_voltage, {"V", "DC-link voltage while collecting"}, s::positive());
    v.optional("dc_min_voltage", dc_min_voltage, {"V", "DC-link voltage below which traction stops"}, s::positive());
    v.list("pantographs", pantographs, {"", "Collecting pantographs (car, offset)"}, 1);
    v.check(dc_min_voltage < dc_voltage, "dc_min_voltage", "must be below dc_voltage");
  }
};

struct TractionConfig {
  DriveConfig drive;
  EffortEnvelope tractive_effort;
  EffortEnvelope electric_brake;
  AdhesionConfig adhesion;
  DriverConfig driver;
  BrakeConfig brake;
  ElectricalConfig electrical;
  std::vector<RippleComponent> torque_ripple;  // on every motor's air-gap torque

  template <class V>
  void visit(V& v) {
    v.section("drive", drive, {"", "Drive chain of every motored axle"});
    v.section("tractive_effort", tractive_effort, {"", "Tractive-effort envelope of the whole train vs speed"}, true);
    v.section("electric_brake", electric_brake, {"", "Electric (regenerative) brake envelope of the whole train vs speed"}, true);
    v.section("adhesion", adhesion, {"", "Wheel-rail adhesion (Curtius-Kniffler with the Open Rails slip curve), low-adhesion sections"});
    v.section("driver", driver, {"", "Driver's command programme"}, true);
    v.section("brake", brake, {"", "Brake blending: electric first, pneumatic disc brakes on all cars for the rest"});
    v.section("electrical", electrical, {"", "The train as an electrical load: pantographs, efficiency, voltage limits, DC link"});
    v.list("torque_ripple", torque_ripple, {"", "Torque ripple on every motor's air-gap torque, T_e (1 + sum a_k sin phi_k), phi_k = 2 pi f_k t + phi0 (fixed frequency) or n_k theta_s + phi0 (a multiple of the stator frequency, theta_s the motor's stator angle)"});
  }
};

}  // namespace hstsim::traction
