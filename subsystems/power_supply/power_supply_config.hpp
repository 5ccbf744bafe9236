#pragma once
// The `power_supply:` section of a case: a 2×25 kV autotransformer (AT) traction network along
// the line, solved as a quasi-static 50 Hz phasor network with the trains as loads
// (subsystems/power_supply/README.md). SI units throughout: V, A, W, Ω, Ω/km for line
// impedances as the reference sheet gives them, S/km for the rails' leakage, m for chainage.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "hstsim/core/schema.hpp"

namespace hstsim::power_supply {

// A number for messages: "31000", "0.5", "1.2e+06".
inline std::string num(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}

// One conductor of a track's cross-section. Conductors with the same `group` are bonded in
// parallel (the same voltage everywhere: contact wire + messenger; rails + protective wire) and
// each group becomes one conductor of the reduced C–R–F circuit.
enum class ConductorGroup { kContact, kRail, kFeeder };

struct ConductorConfig {
  std::string name;
  ConductorGroup group = ConductorGroup::kContact;
  double y = 0.0;           // m, lateral from the track centre (+ to the left in the direction of chainage)
  double z = 0.0;           // m, height above the rail
  double diameter = 0.01;   // m
  double gmr = 0.0;         // m, geometric mean radius; 0 = 0.7788·r (solid round conductor)
  double resistance = 0.1;  // Ω/km at the working temperature

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.required("name", name, {"-", "Conductor name (C, M, F, PW, R1, R2 ...)"});
    v.choice("group", group, {{"contact", ConductorGroup::kContact}, {"rail", ConductorGroup::kRail}, {"feeder", ConductorGroup::kFeeder}},
             {"-", "Circuit the conductor is bonded into: contact (C, +25 kV), rail (R, return), feeder (F, -25 kV)"}, true);
    v.required("y", y, {"m", "Lateral position from the track centre (+ left in the direction of increasing chainage)"});
    v.required("z", z, {"m", "Height above the top of rail"}, s::nonNegative());
    v.required("diameter", diameter, {"m", "Conductor diameter"}, s::positive());
    v.optional("gmr", gmr, {"m", "Geometric mean radius; 0 = 0.7788 r of a solid round conductor"}, s::nonNegative());
    v.required("resistance", resistance, {"Ohm/km", "Resistance per km"}, s::positive());
    v.check(gmr <= 0.5 * diameter, "gmr", "must not exceed the conductor's radius");
  }
};

struct TrackConductorsConfig {
  double offset = 0.0;  // m, lateral position of the track centre
  bool mirror = false;  // conductors' y negated (feeder on the other side)

  template <class V>
  void visit(V& v) {
    v.optional("offset", offset, {"m", "Lateral position of the track centre from the line's reference"});
    v.optional("mirror", mirror, {"-", "Negate the conductors' lateral positions on this track (its feeder and protective wire on the outside)"});
  }
};

struct LineConductorsConfig {
  double frequency = 50.0;           // Hz
  double earth_resistivity = 100.0;  // Ω·m
  std::vector<ConductorConfig> conductors;
  std::vector<TrackConductorsConfig> tracks{TrackConductorsConfig{}};
  double rail_earth_conductance = 0.0;  // S/km, rails to earth, distributed

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("frequency", frequency, {"Hz", "Supply frequency"}, s::positive());
    v.optional("earth_resistivity", earth_resistivity, {"Ohm*m", "Earth resistivity rho_e of Carson's earth return"}, s::positive());
    v.list("conductors", conductors, {"", "Conductors of one track's cross-section (repeated on every track)"}, 1, true);
    v.list("tracks", tracks, {"", "Tracks of the line, each with its own set of conductors"}, 1);
    v.optional("rail_earth_conductance", rail_earth_conductance, {"S/km", "Leakage conductance from the rails to earth, distributed along the line"}, s::nonNegative());
    bool c = false, r = false, f = false;
    for (const auto& k : conductors) {
      c = c || k.group == ConductorGroup::kContact;
      r = r || k.group == ConductorGroup::kRail;
      f = f || k.group == ConductorGroup::kFeeder;
    }
    v.check(c && r && f, "conductors", "needs at least one conductor in each group: contact, rail and feeder");
  }
};

struct SubstationConfig {
  std::string name;
  double chainage = 0.0;                   // m
  bool ideal = false;                      // ideal source: C at +U, F at -U, R at earth
  double grid_voltage = 132e3;             // V, primary
  double short_circuit_power = 5000e6;     // VA
  double grid_x_over_r = 10.0;             // -
  double primary_resistance = 0.1;         // Ω at the primary
  double primary_reactance = 0.05;         // Ω
  double secondary_resistance = 0.05;      // Ω, each 27.5 kV half
  double secondary_reactance = 0.1;        // Ω
  double secondary_voltage = 27.5e3;       // V, no-load, each half
  double earthing_resistance = 0.5;        // Ω, rail node to earth

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.required("name", name, {"-", "Substation name"});
    v.required("chainage", chainage, {"m", "Chainage of the substation"});
    v.optional("ideal", ideal, {"-", "Ideal source: contact wire at +secondary_voltage, feeder at -secondary_voltage, rails at earth (no internal impedance)"});
    v.optional("grid_voltage", grid_voltage, {"V", "Primary (grid) voltage"}, s::positive());
    v.optional("short_circuit_power", short_circuit_power, {"VA", "Grid short-circuit power at the primary"}, s::positive());
    v.optional("grid_x_over_r", grid_x_over_r, {"-", "X/R ratio of the grid's short-circuit impedance"}, s::positive());
    v.optional("primary_resistance", primary_resistance, {"Ohm", "Transformer resistance referred to the primary"}, s::positive());
    v.optional("primary_reactance", primary_reactance, {"Ohm", "Transformer leakage reactance referred to the primary"}, s::positive());
    v.optional("secondary_resistance", secondary_resistance, {"Ohm", "Resistance of each secondary half (27.5 kV side)"}, s::positive());
    v.optional("secondary_reactance", secondary_reactance, {"Ohm", "Leakage reactance of each secondary half"}, s::positive());
    v.optional("secondary_voltage", secondary_voltage, {"V", "No-load voltage of each secondary half (contact wire-rail and rail-feeder)"}, s::positive());
    v.optional("earthing_resistance", earthing_resistance, {"Ohm", "Earthing resistance of the rail node (the secondaries' midpoint)"}, s::positive());
  }
};

struct AutotransformerConfig {
  double chainage = 0.0;                        // m
  double leakage_resistance = 0.1564;           // Ω
  double leakage_reactance = 0.0997;            // Ω
  double magnetising_resistance = 101400.0;     // Ω
  double magnetising_reactance = 279100.0;      // Ω
  double earthing_resistance = 0.5;             // Ω

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.required("chainage", chainage, {"m", "Chainage of the AT post (one AT per track, the tracks paralleled there)"});
    v.optional("leakage_resistance", leakage_resistance, {"Ohm", "Leakage resistance z_g of the 1:1 AT, in its neutral"}, s::positive());
    v.optional("leakage_reactance", leakage_reactance, {"Ohm", "Leakage reactance of z_g"}, s::positive());
    v.optional("magnetising_resistance", magnetising_resistance, {"Ohm", "Magnetising resistance of z_m, across contact wire and feeder"}, s::positive());
    v.optional("magnetising_reactance", magnetising_reactance, {"Ohm", "Magnetising reactance of z_m"}, s::positive());
    v.optional("earthing_resistance", earthing_resistance, {"Ohm", "Earthing resistance of the rail node at the post"}, s::positive());
  }
};

struct PostConfig {
  double chainage = 0.0;  // m
  template <class V>
  void visit(V& v) {
    v.required("chainage", chainage, {"m", "Chainage of the paralleling post (ties the tracks' contact wires, feeders and rails)"});
  }
};

struct SectioningPostConfig {
  double chainage = 0.0;  // m
  bool closed = false;
  template <class V>
  void visit(V& v) {
    v.required("chainage", chainage, {"m", "Chainage of the sectioning post"});
    v.optional("closed", closed, {"-", "Closed: the sections either side are joined (a paralleling post); open: contact wire and feeder split, rails continuous"});
  }
};

struct NeutralSectionConfig {
  double start = 0.0, end = 0.0;  // m
  template <class V>
  void visit(V& v) {
    v.required("start", start, {"m", "Chainage where the neutral section begins"});
    v.required("end", end, {"m", "Chainage where it ends (contact wire and feeder split in the middle; no collection inside)"});
    v.check(end > start, "end", "must be > start");
  }
};

// A piecewise-linear fraction of the load's full current against the pantograph voltage.
struct LimitCurveConfig {
  std::vector<double> voltage;   // V, increasing
  std::vector<double> fraction;  // -, in [0, 1]
  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("voltage", voltage, {"V", "Pantograph voltages (RMS, contact wire-rail), increasing"}, s::positive());
    v.optional("fraction", fraction, {"-", "Admissible fraction of the full current at each voltage"}, s::fraction());
    bool increasing = voltage.size() >= 2;
    for (std::size_t i = 1; i < voltage.size(); ++i) increasing = increasing && voltage[i] > voltage[i - 1];
    v.check(increasing && voltage.size() == fraction.size(), "voltage", "needs at least two increasing voltages and as many fractions");
    bool monotone = true, up = fraction.size() >= 2 && fraction.back() >= fraction.front();
    for (std::size_t i = 1; i < fraction.size(); ++i) monotone = monotone && (up ? fraction[i] >= fraction[i - 1] : fraction[i] <= fraction[i - 1]);
    v.check(monotone, "fraction", "must be monotone (rising for traction, falling for regeneration)");
  }
};

enum class LoadModel { kConstantPower, kConstantCurrent };

struct LoadConfig {
  LoadModel model = LoadModel::kConstantPower;
  bool limitation = true;
  // EN 50163 levels, defaults of traction_power.md §10 [chosen]: full current down to U_min1 =
  // 19 kV, none at U_min2 = 17.5 kV; regeneration full up to U_max1 = 27.5 kV, none at U_max2 = 29 kV.
  LimitCurveConfig traction_limit{{17.5e3, 19e3}, {0.0, 1.0}};
  LimitCurveConfig regeneration_limit{{27.5e3, 29e3}, {1.0, 0.0}};
  double hysteresis = 0.0;      // V
  double power_factor = 1.0;    // -
  bool leading = false;
  double tolerance = 1e-9;      // relative, on the pantograph voltages
  int max_iterations = 50;

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.choice("model", model, {{"constant_power", LoadModel::kConstantPower}, {"constant_current", LoadModel::kConstantCurrent}},
             {"-", "Train load: constant power (Newton on the pantograph voltages) or constant current (P / U_n, one linear solve)"});
    v.optional("limitation", limitation, {"-", "Current limitation under low voltage (traction) and high voltage (regeneration)"});
    v.section("traction_limit", traction_limit, {"", "I_max(U) / I_full for motoring (EN 50388-like, default full to 19 kV, zero at 17.5 kV)"});
    v.section("regeneration_limit", regeneration_limit, {"", "I_max(U) / I_full for regeneration (default full to 27.5 kV, zero at 29 kV)"});
    v.optional("hysteresis", hysteresis, {"V", "Width of the limiter's hysteresis: a limited current recovers along the curve shifted by this voltage"}, s::nonNegative());
    v.optional("power_factor", power_factor, {"-", "Power factor cos(phi) of the trains at the pantograph"}, s::Range{0.0, 1.0, true, false});
    v.optional("leading", leading, {"-", "Leading (capacitive) instead of lagging reactive power"});
    v.optional("tolerance", tolerance, {"-", "Newton tolerance on the pantograph voltages, relative to U_n = 25 kV"}, s::Range{0.0, 1e-3, true, false});
    v.optional("max_iterations", max_iterations, {"-", "Newton iterations before the load flow is reported as not converged"}, s::between(1, 1000));
  }
};

// A prescribed train (the timetable-driven power simulation): it moves along the chainage and
// draws a prescribed pantograph power, shared equally by its collecting pantographs.
struct PrescribedTrainConfig {
  std::string name;
  int track = 0;
  double start = 0.0;               // m, lead pantograph's chainage at t = 0 (with speed)
  double speed = 0.0;               // m/s (negative: towards lower chainage)
  std::vector<double> time;         // s, chainage-time table (instead of start + speed)
  std::vector<double> chainage;     // m
  std::vector<double> power_time;   // s, power table against time ...
  std::vector<double> power_chainage;  // m, ... or against the lead pantograph's chainage
  std::vector<double> power;        // W, + motoring, − regeneration
  int pantographs = 1;
  double pantograph_spacing = 200.0;  // m, behind the lead one (opposite to the direction of travel)

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.required("name", name, {"-", "Train name"});
    v.optional("track", track, {"-", "Track index (0 = power_supply.line.tracks[0])"}, s::atLeast(0));
    v.optional("start", start, {"m", "Lead pantograph's chainage at t = 0 (with speed)"});
    v.optional("speed", speed, {"m/s", "Constant speed, + towards increasing chainage"});
    v.optional("time", time, {"s", "Times of a chainage-time table (instead of start and speed), increasing"});
    v.optional("chainage", chainage, {"m", "Lead pantograph's chainage at each time (linear in between, held beyond)"});
    v.optional("power_time", power_time, {"s", "Times of the power table (give either power_time or power_chainage)"});
    v.optional("power_chainage", power_chainage, {"m", "Lead pantograph chainages of the power table"});
    v.required("power", power, {"W", "Pantograph power of the whole train (+ motoring, - regeneration), linear in between, held beyond"});
    v.optional("pantographs", pantographs, {"-", "Raised pantographs (they share the power)"}, s::between(1, 8));
    v.optional("pantograph_spacing", pantograph_spacing, {"m", "Distance between consecutive pantographs (the others trail the lead one)"}, s::positive());
    auto increasing = [](const std::vector<double>& x) {
      for (std::size_t i = 1; i < x.size(); ++i)
        if (!(x[i] > x[i - 1])) return false;
      return true;
    };
    v.check(time.size() == chainage.size(), "chainage", "needs one chainage per time");
    v.check(increasing(time), "time", "must increase");
    v.check(power_time.empty() != power_chainage.empty(), "power", "give the power against power_time or against power_chainage (one of them)");
    v.check(power.size() == power_time.size() + power_chainage.size(), "power", "needs one power per power_time (or power_chainage) entry");
    v.check(increasing(power_time) && increasing(power_chainage), "power", "power_time / power_chainage must increase");
  }
};

struct PowerSupplyConfig {
  double start = 0.0;  // m, electrified line's ends
  double end = 0.0;
  double nominal_voltage = 25e3;  // V
  LineConductorsConfig line;
  std::vector<SubstationConfig> substations;
  std::vector<AutotransformerConfig> autotransformers;
  std::vector<PostConfig> paralleling_posts;
  std::vector<SectioningPostConfig> sectioning_posts;
  std::vector<NeutralSectionConfig> neutral_sections;
  LoadConfig load;
  std::vector<PrescribedTrainConfig> trains;
  double merge_distance = 0.01;  // m
  double interval = 0.0;         // s, 0 = every macro step

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.required("start", start, {"m", "Chainage where the electrified line begins"});
    v.optional("interval", interval, {"s", "Time between network solves (a multiple of simulation.macro_step; the voltages are held in between); 0 = every macro step"}, s::nonNegative());
    v.required("end", end, {"m", "Chainage where it ends"});
    v.optional("nominal_voltage", nominal_voltage, {"V", "Nominal voltage U_n (contact wire-rail), constant-current loads draw P / U_n"}, s::positive());
    v.section("line", line, {"", "Conductors (simplified Carson impedances, bonded and Kron-reduced to C-R-F per track)"}, true);
    v.list("substations", substations, {"", "Traction substations (2 x 27.5 kV secondaries, midpoint to the rails)"}, 1, true);
    v.list("autotransformers", autotransformers, {"", "Autotransformer posts (one 1:1 AT per track, tracks paralleled)"});
    v.list("paralleling_posts", paralleling_posts, {"", "Paralleling posts without AT (the tracks' conductors tied)"});
    v.list("sectioning_posts", sectioning_posts, {"", "Sectioning posts (open: the feeding sections either side are split)"});
    v.list("neutral_sections", neutral_sections, {"", "Neutral sections (split in the middle, no current collection inside)"});
    v.section("load", load, {"", "Load model of the trains"});
    v.list("trains", trains, {"", "Prescribed trains driven by the power supply itself (timetable-driven power simulation)"});
    v.optional("merge_distance", merge_distance, {"m", "Points of the network closer than this share one node (a train at a post)"}, s::positive());
    v.check(end > start, "end", "must be > start");
    auto within = [&](double x) { return x >= start && x <= end; };
    for (std::size_t i = 0; i < substations.size(); ++i)
      v.check(within(substations[i].chainage), ("substations[" + std::to_string(i) + "].chainage").c_str(),
              "the substation lies outside the electrified line [start, end]");
    for (std::size_t i = 0; i < autotransformers.size(); ++i)
      v.check(within(autotransformers[i].chainage), ("autotransformers[" + std::to_string(i) + "].chainage").c_str(),
              "the autotransformer lies outside the electrified line [start, end]");
    for (std::size_t i = 0; i < paralleling_posts.size(); ++i)
      v.check(within(paralleling_posts[i].chainage), ("paralleling_posts[" + std::to_string(i) + "].chainage").c_str(),
              "the paralleling post lies outside the electrified line [start, end]");
    for (std::size_t i = 0; i < sectioning_posts.size(); ++i)
      v.check(sectioning_posts[i].chainage > start && sectioning_posts[i].chainage < end, ("sectioning_posts[" + std::to_string(i) + "].chainage").c_str(),
              "the sectioning post must lie inside the electrified line (start, end)");
    for (std::size_t i = 0; i < neutral_sections.size(); ++i)
      v.check(neutral_sections[i].start > start && neutral_sections[i].end < end, ("neutral_sections[" + std::to_string(i) + "]").c_str(),
              "the neutral section must lie inside the electrified line (start, end)");
    for (std::size_t i = 0; i < trains.size(); ++i)
      v.check(trains[i].track < static_cast<int>(line.tracks.size()), ("trains[" + std::to_string(i) + "].track").c_str(),
              "there is no such track in power_supply.line.tracks");
    // Every feeding section (between the line's ends, open sectioning posts and neutral
    // sections) needs a substation: otherwise its contact wire and feeder float (an isolated
    // network, a singular admittance matrix).
    struct Split {
      double x;
      std::string key;
    };
    std::vector<Split> splits;
    for (std::size_t i = 0; i < sectioning_posts.size(); ++i)
      if (!sectioning_posts[i].closed) splits.push_back({sectioning_posts[i].chainage, "sectioning_posts[" + std::to_string(i) + "]"});
    for (std::size_t i = 0; i < neutral_sections.size(); ++i)
      splits.push_back({0.5 * (neutral_sections[i].start + neutral_sections[i].end), "neutral_sections[" + std::to_string(i) + "]"});
    for (std::size_t i = 1; i < splits.size(); ++i)
      for (std::size_t j = i; j > 0 && splits[j - 1].x > splits[j].x; --j) std::swap(splits[j - 1], splits[j]);
    for (std::size_t k = 0; k <= splits.size(); ++k) {
      const double a = k == 0 ? start : splits[k - 1].x, b = k == splits.size() ? end : splits[k].x;
      bool fed = false;
      for (const auto& ss : substations) fed = fed || (ss.chainage >= a && ss.chainage <= b);
      const std::string key = k < splits.size() ? splits[k].key : (k > 0 ? splits[k - 1].key : std::string("substations"));
      v.check(fed, key.c_str(),
              "the feeding section from " + num(a) + " m to " + num(b) + " m has no substation: its contact wire and feeder are isolated");
    }
  }

  // The pantograph chainages of prescribed train i at time t.
  double leadChainage(const PrescribedTrainConfig& c, double t) const {
    if (c.time.empty()) return c.start + c.speed * t;
    if (t <= c.time.front()) return c.chainage.front();
    if (t >= c.time.back()) return c.chainage.back();
    std::size_t i = 1;
    while (c.time[i] < t) ++i;
    return c.chainage[i - 1] + (t - c.time[i - 1]) / (c.time[i] - c.time[i - 1]) * (c.chainage[i] - c.chainage[i - 1]);
  }
  static double travelDirection(const PrescribedTrainConfig& c) {
    if (!c.time.empty()) return c.chainage.back() >= c.chainage.front() ? 1.0 : -1.0;
    return c.speed >= 0 ? 1.0 : -1.0;
  }

  // Rules that need the run's time span (called by the case, keys from the case's root): every
  // prescribed train stays on the electrified line and does not start in a neutral section.
  template <class V>
  void checkRun(V& v, double t0, double t1) const {
    for (std::size_t i = 0; i < trains.size(); ++i) {
      const auto& c = trains[i];
      std::vector<double> times{t0, t1};
      for (double t : c.time)
        if (t > t0 && t < t1) times.push_back(t);
      double lo = 1e300, hi = -1e300;
      for (double t : times)
        for (int j = 0; j < c.pantographs; ++j) {
          const double x = leadChainage(c, t) - travelDirection(c) * c.pantograph_spacing * j;
          lo = std::min(lo, x);
          hi = std::max(hi, x);
        }
      const std::string key = "power_supply.trains[" + std::to_string(i) + "]";
      v.check(lo >= start && hi <= end, key.c_str(),
              "train '" + c.name + "' runs beyond the electrified line [" + num(start) + ", " + num(end) + "] m during the run (its pantographs cover " +
                  num(lo) + " to " + num(hi) + " m): an isolated train");
      bool neutral = false;
      for (int j = 0; j < c.pantographs; ++j) {
        const double x = leadChainage(c, t0) - travelDirection(c) * c.pantograph_spacing * j;
        for (const auto& ns : neutral_sections) neutral = neutral || (x >= ns.start && x <= ns.end);
      }
      v.check(!neutral, key.c_str(), "train '" + c.name + "' starts with a pantograph in a neutral section: an isolated train");
    }
  }
};

}  // namespace hstsim::power_supply
