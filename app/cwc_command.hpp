#pragma once
// `hstsim cwc CASE --speeds v1,... --wind-angles a1,... [--method quasi-static|time-domain|rigid]
// [-j N] [-o DIR]`: the EN 14067-6 characteristic wind curve of the case's cars
// (shared/reference/aerodynamics.md §3): for each train speed v (m/s) and wind direction β_w
// (deg, the case's convention: 90 = from the left) the mean wind speed U_c (m/s, at the case's
// wind reference height) at which the governing running gear's mean windward wheel unloading
// ΔQ/Q0 reaches 0.9 (vehicle::crosswindUnloading).
//
// Methods (each evaluation of the criterion at one U):
//  - quasi-static: the car's equilibrium under the mean wind load: the case on perfect rails
//    (its irregularity removed) with the steady mean wind, the loads ramped in over `ramp` s
//    (half-cosine), run to `duration` s; the criterion is the mean over the last `window` s (the
//    suspension has settled: the change between the window's halves is reported).
//  - time-domain: a full run of the case as it is (its irregularity, its wind — gusts and
//    turbulence when the case's wind has them) with the mean wind speed replaced by U; the
//    criterion after running_evaluation.skip and the crosswind low-pass, max over the run.
//  - rigid: the rigid-car closed form ΔQ/Q0 = ½ρU_rel²A0d0 C_Mx,lee(ψ)/(m g b0) per car (m its
//    total mass), no run: the oracle of the bisection (§3, §11.5) and the bracket of the others.
// Bisection (characteristicWindSpeed): the response is assumed monotone increasing in U (verify per
// case: the table's C_Mx,lee(ψ) must grow with ψ); the bracket's signs are checked (widened up to
// 8 times when they do not differ), then bisected to `tolerance` (0.1 m/s). Bracket per point: the
// rigid car's U_c,r (suspension lowers U_c, aerodynamics.md §3) gives [0.7, 1.0]·U_c,r for the
// run-based methods; rigid itself starts from [1, 100] m/s. Every point's bracket depends on that
// point only (not on the previous speed, as a warm start would): the curve is bitwise the same for
// any -j.
// Points run in a pool of forked processes (-j, default the cores); each writes its JSON, the
// parent writes DIR/cwc.csv, DIR/cwc.json and the figure DIR/cwc.png (python/hstsim).
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "app/case_config.hpp"

namespace hstsim::app {

enum class CwcMethod { kQuasiStatic, kTimeDomain, kRigid };

struct CwcSettings {
  CwcMethod method = CwcMethod::kQuasiStatic;
  double criterion = 0.9;   // ΔQ/Q0
  double tolerance = 0.1;   // m/s, final bracket width
  double ramp = 5.0;        // s, quasi-static: load fade-in (slow against the ≈ 0.6 Hz carbody lateral-roll mode: a 2 s ramp left ±10 % oscillation in the window)
  double duration = 7.0;    // s, quasi-static run (settled to ±0.2 % after 6 s with the 5 s ramp, CRH380A-like car)
  double window = 1.0;      // s, quasi-static: averaging window at the end
};

struct CwcOptions {
  std::filesystem::path case_file;
  std::vector<std::string> overrides;
  std::vector<double> speeds;  // m/s
  std::vector<double> angles{90.0};  // deg
  CwcSettings settings;
  int jobs = 0;
  std::filesystem::path output_dir;  // empty: results/<case>_cwc
  bool plot = true;
};

struct CwcBisection {
  double wind_speed = 0;  // m/s, midpoint of the final bracket; NaN when no bracket was found
  double lo = 0, hi = 0;  // final bracket
  int evaluations = 0;
  std::string note;       // why there is no value
};
// Finds U with criterion(U) = target, criterion increasing in U, from the bracket [lo, hi].
CwcBisection characteristicWindSpeed(const std::function<double(double)>& criterion, double target, double lo, double hi, double tolerance,
                                     int max_widenings = 8);

// The criterion of a case's cars at (train speed, wind direction, mean wind speed).
class CwcEvaluator {
 public:
  CwcEvaluator(CaseConfig config, CwcSettings settings);
  // max over the cars' running gears of the mean windward ΔQ/Q0 (see the methods above).
  double operator()(double speed, double direction_deg, double wind_speed) const;
  // The rigid-car value whatever the method.
  double rigid(double speed, double direction_deg, double wind_speed) const;
  // The point: its bisection (bracket as above).
  CwcBisection point(double speed, double direction_deg) const;
  // Quasi-static: the relative change of the criterion between the two halves of the last window
  // at the latest evaluation (a measure of how settled the run was).
  double lastSettledChange() const { return settled_change_; }

 private:
  CaseConfig config_;
  CwcSettings settings_;
  std::vector<coupling::AeroCoefficientTable> tables_;  // per car
  std::vector<double> masses_;                          // per car, kg
  mutable double settled_change_ = 0;
};

int cwc(const CwcOptions& options);

}  // namespace hstsim::app
