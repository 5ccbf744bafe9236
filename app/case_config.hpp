#pragma once
// The whole case file: one struct per top-level section, each with its schema (core/schema.hpp).
// The application is the composition root: it is the only place that knows every subsystem.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "hstsim/core/cosim.hpp"
#include "hstsim/core/schema.hpp"
#include "hstsim/io/config_visitors.hpp"
#include "coupling/aero_car/aero_loads_on_cars.hpp"
#include "coupling/fsi/fsi_config.hpp"
#include "coupling/pantograph_car/pantograph_on_car.hpp"
#include "coupling/pantograph_catenary/pantograph_contact.hpp"
#include "coupling/wheel_rail/vehicle_contact.hpp"
#include "subsystems/bridge/viaduct_config.hpp"
#include "subsystems/catenary/catenary_config.hpp"
#include "subsystems/catenary/section_window.hpp"
#include "subsystems/mast/mast_config.hpp"
#include "subsystems/ground_motion/ground_motion.hpp"
#include "subsystems/moving_loads/moving_load_train.hpp"
#include "subsystems/train/longitudinal_train.hpp"
#include "subsystems/train/multibody_train.hpp"
#include "subsystems/line/alignment.hpp"
#include "subsystems/line/line_sections.hpp"
#include "subsystems/line/track_irregularity.hpp"
#include "subsystems/moving_loads/moving_sprung_masses.hpp"
#include "subsystems/pantograph/pantograph_config.hpp"
#include "subsystems/power_supply/power_supply_config.hpp"
#include "subsystems/track/track_config.hpp"
#include "subsystems/vehicle/vehicle.hpp"
#include "subsystems/wind/wind_config.hpp"

namespace hstsim::app {

struct CaseInfo {
  std::string name = "case";
  std::string description;

  template <class V>
  void visit(V& v) {
    v.required("name", name, {"-", "Case name (used for the default output folder)"});
    v.optional("description", description, {"-", "Free text stored with the results"});
    v.check(!name.empty() && name.find('/') == std::string::npos, "name", "must be a non-empty name without '/'");
  }
};

struct SimulationConfig {
  double start_time = 0.0;     // s
  double duration = 1.0;       // s
  double macro_step = 1e-3;    // s
  SchedulerOrder order = SchedulerOrder::kGaussSeidel;
  int threads = 1;

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("start_time", start_time, {"s", "Simulated time at the start"});
    v.required("duration", duration, {"s", "Simulated time span"}, s::positive());
    v.optional("macro_step", macro_step, {"s", "Base macro step H of the co-simulation"}, s::Range{0.0, 0.1, true, false});
    v.choice("order", order, {{"gauss_seidel", SchedulerOrder::kGaussSeidel}, {"jacobi", SchedulerOrder::kJacobi}},
             {"-", "Component order in a macro step: sequential with newest values, or concurrent (OpenMP)"});
    v.optional("threads", threads, {"-", "OpenMP threads (command line --threads wins); results do not depend on it"}, s::between(1, 1024));
  }
};

// Deformed-shape snapshots for ParaView (core/field_output.hpp, io/xdmf_writer.hpp): every
// `interval` within [start, end] the meshes of the components that draw themselves (catenary,
// viaduct deck, the cars) are recorded; the run then writes fields.h5 + one XDMF file per mesh.
struct FieldOutputConfig {
  double start = 0.0;  // s
  double end = 0.0;    // s
  double interval = 0.01;
  std::vector<std::string> meshes;  // empty = every mesh

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.required("start", start, {"s", "Time of the first snapshot"});
    v.required("end", end, {"s", "Time of the last snapshot (inclusive)"});
    v.optional("interval", interval, {"s", "Time between snapshots (a multiple of simulation.macro_step)"}, s::positive());
    v.optional("meshes", meshes, {"-", "Meshes to record (catenary, deck, carbodies, wheelsets); empty = every mesh the case has"});
    v.check(end >= start, "end", "must be >= start");
  }
};

struct OutputConfig {
  std::optional<FieldOutputConfig> fields;
  double interval = 1e-3;   // s
  int block_rows = 1024;
  // Level 1 [chosen]: after the byte shuffle, deflate's fast level packs the series within 1 % of
  // level 4 (a 5 s one-car run: 1.84 vs 1.83 MB) at about half its CPU time (zlib was 17 % of
  // that run's instructions at level 4; docs/performance.md).
  int compression = 1;
  // Long runs: the time series only over a time window and/or while the lead car is in a
  // chainage range (empty = everywhere); the per-km statistics cover the whole run.
  std::vector<double> series_window;  // s: [start, end]
  std::vector<double> series_range;   // m: [from, to]

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("interval", interval, {"s", "Time between output rows (a multiple of simulation.macro_step)"}, s::positive());
    v.optional("series_window", series_window, {"s", "[start, end]: write the time series only at these times (empty: the whole run); tables and per-km statistics always cover the whole run"});
    v.optional("series_range", series_range, {"m", "[from, to]: write the time series only while the lead car's centre is in this chainage range (empty: everywhere; with series_window both must hold)"});
    v.check(series_window.empty() || (series_window.size() == 2 && series_window[1] >= series_window[0]), "series_window", "needs [start, end] with end >= start");
    v.check(series_range.empty() || (series_range.size() == 2 && series_range[1] >= series_range[0]), "series_range", "needs [from, to] with to >= from");
    v.optional("block_rows", block_rows, {"-", "Rows buffered per series before a block is written"}, s::between(16, 1 << 20));
    v.optional("compression", compression, {"-", "Deflate level of the result datasets after a byte shuffle (0 = none, 1 = fast, 9 = smallest)"}, s::between(0, 9));
    v.optionalSection("fields", fields, {"", "Deformed-shape snapshots over a time window, written as XDMF + HDF5 for ParaView"});
  }
};

struct CheckpointConfig {
  double segment = 0.1;   // s
  double interval = 1.0;  // s
  int keep = 3;

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("segment", segment, {"s", "Integrators restart every segment (a multiple of macro_step); a signal stops the run at the next segment boundary"}, s::positive());
    v.optional("interval", interval, {"s", "Simulated time between checkpoints (a multiple of segment)"}, s::positive());
    v.optional("keep", keep, {"-", "Checkpoints kept on disk (older ones are deleted)"}, s::between(1, 1000));
  }
};

struct AxleLoadCouplingConfig {
  int interval = 1;
  double predictor_lambda = 0.0;

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("interval", interval, {"-", "Exchange every this many macro steps"}, s::between(1, 100000));
    v.optional("predictor_lambda", predictor_lambda, {"-", "Relaxation-factor predictor λ: f = (1+λ)f_i − λf_(i−1); 0 holds the last value"}, s::between(0.0, 1.0));
  }
};

// The longitudinal train's drives on the traction network (coupling/traction_power).
struct TrainSupplyCouplingConfig {
  int track = 0;

  template <class V>
  void visit(V& v) {
    v.optional("track", track, {"-", "Track of power_supply.line the longitudinal train runs on (0 = the first); the exchange interval is power_supply.interval"},
               schema::atLeast(0));
  }
};

struct CouplingsConfig {
  AxleLoadCouplingConfig axle_loads;
  TrainSupplyCouplingConfig train_supply;
  coupling::PantographContactConfig pantograph_contact;
  coupling::PantographBaseConfig pantograph_base;

  template <class V>
  void visit(V& v) {
    v.section("axle_loads", axle_loads, {"", "Moving axle loads on the bridge deck"});
    v.section("pantograph_contact", pantograph_contact, {"", "Penalty contact between the pantographs' strips and the contact wire"});
    v.section("pantograph_base", pantograph_base, {"", "Pantographs on car roofs (pantographs[].car): carbody motion at the mount to the base, base reaction to the carbody"});
    v.section("train_supply", train_supply, {"", "The longitudinal (or else the multibody) train's pantographs on the traction network (power_supply): power drawn at their chainage, voltage back to the drives"});
  }
};

// EN 50317 / EN 50367 evaluation of the contact forces (hstsim report).
struct CurrentCollectionEvaluation {
  std::vector<double> window;  // m, [start, end] chainage of the pantograph; empty = the central two spans
  double lowpass = 20.0;       // Hz

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("window", window, {"m", "[start, end] chainage window of the pantographs' head positions; empty = the two central spans of an even count >= 4, else the central span"});
    v.optional("lowpass", lowpass, {"Hz", "Zero-phase low-pass applied to the contact force before the statistics"}, s::positive());
    v.check(window.empty() || (window.size() == 2 && window[1] > window[0]), "window", "must be [start, end] with end > start");
  }
};

// Earthquake excitation of the viaduct (docs/case-format.md, "Earthquake"): the keys of
// ground_motion::GroundMotionConfig (its baseline section reused as is) plus the formulation.
// `file` is opened as given: an absolute path, or relative to the working directory of
// hstsim (the application does not know the case file's folder when it builds the model;
// a restart must be run from the same folder).
struct EarthquakeConfig {
  ground_motion::GroundMotionConfig motion;
  bridge::EarthquakeFormulation formulation = bridge::EarthquakeFormulation::kAbsolute;

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    auto& m = motion;
    v.required("file", m.file, {"-", "Accelerogram file: absolute, or relative to the case file"});
    v.optional("format", m.format, {"-", "caltech_vol2, two_column, peer_at2 or time_acceleration"});
    v.check(m.format == "caltech_vol2" || m.format == "two_column" || m.format == "peer_at2" || m.format == "time_acceleration",
            "format", "must be caltech_vol2, two_column, peer_at2 or time_acceleration");
    v.optional("component", m.component, {"-", "Component of the file to use (two_column: FN or FP)"});
    v.optional("second_component", m.second_component, {"-", "direction both: the component used vertically"});
    v.choice("direction", m.direction,
             {{"lateral", ground_motion::Direction::kLateral}, {"vertical", ground_motion::Direction::kVertical}, {"both", ground_motion::Direction::kBoth}},
             {"-", "Direction of the excitation: lateral, vertical, or both (component lateral, second_component vertical)"});
    v.check(m.direction != ground_motion::Direction::kBoth || !m.second_component.empty(), "second_component", "is required for direction both");
    v.optional("target_pga", m.target_pga, {"m/s^2", "Scale the corrected record to this peak ground acceleration; 0 = as recorded"}, s::nonNegative());
    v.optional("start_time", m.start_time, {"s", "Simulation time of the record's first listed sample (kept filter pads begin earlier; the bridge starts quasi-statically with the ground)"});
    v.optional("apparent_velocity", m.apparent_velocity, {"m/s", "Apparent wave speed along the line (wave passage, delay (x - reference_chainage)/c); 0 = uniform"}, s::nonNegative());
    v.optional("reference_chainage", m.reference_chainage, {"m", "Chainage where the record applies without delay"});
    v.optional("dt", m.dt, {"s", "Sample interval when the file states none (two_column)"}, s::nonNegative());
    v.optional("unit", m.unit, {"-", "Acceleration unit of the file when the format needs it (m/s^2, cm/s^2, gal, g)"});
    v.choice("formulation", formulation,
             {{"absolute", bridge::EarthquakeFormulation::kAbsolute}, {"relative", bridge::EarthquakeFormulation::kRelative}},
             {"-", "absolute: prescribed support displacements (multi-support); relative: -M r a_g, uniform excitation only"});
    v.check(formulation != bridge::EarthquakeFormulation::kRelative || m.apparent_velocity == 0.0, "formulation",
            "the relative formulation needs uniform excitation (apparent_velocity: 0)");
    v.section("baseline", m.baseline, {"", "Baseline correction (Boore 2001)"});
  }
};

// The line the vehicle runs on: its geometry, optionally random track irregularities, and the
// line as users describe it (subsystems/line/line_sections.hpp): sections along the chainage with
// their structures, irregularities and adhesion, and a speed profile. A whole line usually lives
// in its own file (`line: {include: LINE.yaml}`); its sections may come from a CSV table
// (`sections_table`, read into `sections` when the case is loaded: the effective case holds them).
struct LineConfig {
  line::AlignmentConfig alignment;
  std::optional<line::IrregularityConfig> irregularity;
  std::vector<line::LineSection> sections;
  std::string sections_table;  // CSV file (relative to the case file); app/line_table.hpp
  std::string sections_table_read;  // not a key: the table the sections were read from (for messages)
  std::optional<line::SpeedProfile> speed_profile;
  // 20 m [chosen]: a few of the shortest wavelengths of interest (1-120 m) and well under a car
  // length, so a section's own irregularity starts within one bogie passage of its boundary
  // without a step in the rails (a 1 mm step is 1.5 MN of Hertz force, vehicle/car.hpp).
  double section_blend = 20.0;

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.section("alignment", alignment, {"", "Horizontal alignment (straights, transitions, curves with cant) and vertical profile"});
    v.optionalSection("irregularity", irregularity, {"", "Random track irregularities (TB/T 3352 or German spectra, seeded); absent = perfect rails. With sections: the sampling (spacing, wavelengths) and the irregularity of sections without their own (start and length then come from the sections)"});
    v.list("sections", sections, {"", "The line along its chainage: consecutive sections (no gap, no overlap), each on one structure, with its own irregularity and adhesion if given"});
    v.optional("sections_table", sections_table, {"-", "CSV table of the sections (columns from,to,structure,spans,girder,spectrum,seed,scale,friction_scale,irregularity_file; spans as 'N*L' or 'L1 L2 ...'), relative to the case file; read into sections"});
    v.optionalSection("speed_profile", speed_profile, {"", "Speed vs chainage (linear between points) at the lead car's centre: a prescribed multibody train runs at it (the frames' acceleration on every body), one with traction.line_speed follows it through its driver"});
    v.optional("section_blend", section_blend, {"m", "Length of the raised-cosine join between the irregularities of neighbouring sections"}, s::nonNegative());
    std::size_t at = 0;
    const std::string e = line::sectionsError(sections, &at);
    const std::string where = "sections[" + std::to_string(at) + "].from";  // the section that does not join
    v.check(e.empty(), where.c_str(), e);
  }
};

// Running-safety and ride indices of the cars (hstsim report, list `cars`).
struct RunningEvaluation {
  double skip = 0.5;            // s, excluded at the start (the transient onto the line)
  double force_lowpass = 20.0;  // Hz, wheel-rail forces before Y/Q, ΔQ/Q and H
  double bogie_lowpass = 10.0;  // Hz, bogie-frame lateral acceleration (stability check)
  double hunting_window = 1.0;      // s, ramp-down criterion window
  double hunting_amplitude = 1e-4;  // m, ramp-down criterion amplitude
  double hunting_settle = 5.0;      // s, ramp-down: the starting kick's decay, not counted
  double crosswind_lowpass = 2.0;   // Hz, EN 14067-6 wheel unloading before the running-gear mean (parameter: the standard's filter unverified)

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("skip", skip, {"s", "Time at the start of the run left out of the indices (the car's transient onto the line)"}, s::nonNegative());
    v.optional("force_lowpass", force_lowpass, {"Hz", "Zero-phase low-pass of the wheel-rail forces before Y/Q, wheel unloading and wheelset lateral force"}, s::positive());
    v.optional("bogie_lowpass", bogie_lowpass, {"Hz", "Zero-phase low-pass of the bogie-frame lateral acceleration (stability check)"}, s::positive());
    v.optional("hunting_window", hunting_window, {"s", "Ramp-down (vehicle.deceleration > 0): window over which a wheelset's lateral amplitude is taken"}, s::positive());
    v.optional("hunting_amplitude", hunting_amplitude, {"m", "Ramp-down: the car hunts while some wheelset's amplitude (half peak-to-peak) over the window is at least this"}, s::positive());
    v.optional("crosswind_lowpass", crosswind_lowpass, {"Hz", "Zero-phase low-pass of the wheel unloading before the EN 14067-6 crosswind criterion (mean over each bogie's windward wheels); 2 Hz chosen, the standard's filter is unverified"}, s::positive());
    v.optional("hunting_settle", hunting_settle, {"s", "Ramp-down: windows holding samples before this time hold the decay of the starting disturbance and are not counted as hunting (a kick that dies out is not a limit cycle); the car hunts at the start if a wheelset's amplitude in the first counted window is at least hunting_amplitude"}, s::nonNegative());
  }
};

struct CaseConfig {
  CaseInfo info;
  SimulationConfig simulation;
  OutputConfig output;
  CheckpointConfig checkpoint;
  std::optional<bridge::ViaductConfig> bridge;
  std::optional<moving_loads::MovingLoadConfig> train;
  std::optional<EarthquakeConfig> earthquake;
  std::optional<track::TrackConfig> track;
  std::optional<moving_loads::SprungMassConfig> sprung_masses;
  std::optional<catenary::CatenaryConfig> catenary;
  std::optional<mast::MastConfig> masts;
  std::vector<pantograph::PantographConfig> pantographs;
  std::optional<train::LongitudinalTrainConfig> longitudinal_train;
  std::optional<LineConfig> line;
  std::optional<vehicle::VehicleConfig> vehicle;
  std::optional<train::MultibodyTrainConfig> multibody_train;
  std::optional<wheel_rail::VehicleContactConfig> wheel_rail;
  std::optional<wind::WindConfig> wind;
  std::optional<coupling::AerodynamicsConfig> aerodynamics;
  std::optional<power_supply::PowerSupplyConfig> power_supply;
  std::optional<coupling::fsi::FsiConfig> fsi;
  CouplingsConfig couplings;
  CurrentCollectionEvaluation current_collection;
  RunningEvaluation running_evaluation;

  template <class V>
  void visit(V& v) {
    v.section("case", info, {"", "Name and description"}, true);
    v.section("simulation", simulation, {"", "Time span, macro step and scheduler"}, true);
    v.section("output", output, {"", "Results file"});
    v.section("checkpoint", checkpoint, {"", "Segments and checkpoints"});
    v.optionalSection("bridge", bridge, {"", "Viaduct (frame-element girders, bearings, piers); needs train, or carries the track"});
    v.optionalSection("train", train, {"", "Train of moving axle loads on the bridge deck, or on the rails when there is a track"});
    v.optionalSection("earthquake", earthquake, {"", "Earthquake ground motion at the viaduct's supports; needs bridge"});
    v.optionalSection("track", track, {"", "Ballastless track window: rails on fasteners on FE slabs on CA mortar, on the bridge deck or an embankment; loaded by train or sprung_masses"});
    v.optionalSection("sprung_masses", sprung_masses, {"", "Train of moving sprung masses (wheelset on Hertz springs, sprung mass on the primary suspension) on the track's rails, or without a track directly on the bridge's deck (vehicle-bridge interaction); needs track or bridge"});
    v.optionalSection("catenary", catenary, {"", "Overhead contact line (3D FE catenary); needs pantographs"});
    v.optionalSection("masts", masts,
                      {"", "Catenary masts at every support: cantilevers with their first bending modes, standing on the viaduct deck or the ground; needs catenary"});
    v.list("pantographs", pantographs, {"", "Pantographs running under the catenary (lumped-mass models)"});
    v.optionalSection("longitudinal_train", longitudinal_train,
                      {"", "Longitudinal train dynamics: cars, car-end connections, traction/braking, car-by-car (cyclic-variable) integration"});
    v.optionalSection("line", line, {"", "Line geometry and track irregularities for the vehicle"});
    v.optionalSection("vehicle", vehicle, {"", "Multibody vehicle (one car at constant speed, rigid track); needs line and wheel_rail"});
    v.optionalSection("multibody_train", multibody_train,
                      {"", "Train of multibody cars (vehicle library car types) with car-end connections, car by car (cyclic-variable method) in partitions; needs line and wheel_rail"});
    v.optionalSection("wheel_rail", wheel_rail, {"", "Wheel-rail contact of the vehicle: profiles, contact table, creep model"});
    v.optionalSection("wind", wind, {"", "The case's wind (mean, gust, turbulence), sampled by every subsystem that feels wind (catenary wires, cars, the viaduct's deck)"});
    v.optionalSection("aerodynamics", aerodynamics,
                      {"", "Quasi-steady aerodynamic loads on the cars from the wind (coefficient tables per car position, coupling/aero_car); needs wind and vehicle or multibody_train"});
    v.optionalSection("power_supply", power_supply,
                      {"", "2x25 kV autotransformer traction power network along the line, solved at every macro step with the trains as loads (prescribed trains in power_supply.trains)"});
    v.optionalSection("fsi", fsi, {"", "Fluid-structure co-simulation of the vehicle's cars with a fluid side (replayed force history or reduced-order model), explicit or implicit coupling (docs/fsi.md); needs vehicle on rigid track"});
    v.section("couplings", couplings, {"", "Coupling exchange settings"});
    v.section("current_collection", current_collection, {"", "Evaluation of the contact forces (EN 50317 / EN 50367 statistics in hstsim report)"});
    v.section("running_evaluation", running_evaluation, {"", "Running-safety and ride indices of the vehicle's cars (hstsim report, list cars)"});
    v.check(track.has_value() || bridge.has_value() == (train.has_value() || sprung_masses.has_value()), "bridge",
            "bridge and train (or sprung_masses) come together (the train's axle loads or the masses run on the bridge)");
    v.check(track.has_value() || !(train && sprung_masses), "sprung_masses", "on a bare deck give either train (axle loads) or sprung_masses, not both");
    v.check(!earthquake || bridge.has_value(), "earthquake", "the earthquake excites the viaduct: needs bridge");
    v.check(!fsi || (vehicle.has_value() && !track.has_value()), "fsi", "the fluid-structure coupling drives the vehicle's cars on rigid track: needs vehicle and no track");
    v.check(!(fsi && aerodynamics), "fsi",
            "fsi and aerodynamics both load the cars' carbodies (the fluid side's loads, the quasi-steady loads): give one of them");
    v.check(!fsi || std::none_of(pantographs.begin(), pantographs.end(), [](const auto& p) { return p.car >= 0; }), "fsi",
            "the fluid-structure coupling and pantographs on the cars both write the cars' attached loads: not together yet");
    v.check(!sprung_masses || track.has_value() || bridge.has_value(), "sprung_masses", "the sprung masses run on the track's rails or on the bridge's deck: needs track or bridge");
    if (sprung_masses && bridge && !track) {
      // On the bare deck (coupling/moving_load/sprung_masses_on_deck): the exchange is every macro step.
      v.check(!earthquake, "earthquake", "sprung_masses on the bare deck under an earthquake are not available: put them on a track (track section)");
      v.check(!bridge->wind, "bridge.wind", "sprung_masses on the bare deck with deck wind are not available: put them on a track (track section)");
      const double n = std::round(simulation.macro_step / sprung_masses->integrator.max_step);
      v.check(sprung_masses->integrator.method != IntegrationMethod::kSdirk ||
                  (n >= 1 && std::abs(n * sprung_masses->integrator.max_step - simulation.macro_step) <= 1e-9 * simulation.macro_step),
              "sprung_masses", "with sprung_masses.integrator.method sdirk, simulation.macro_step must be a multiple of its max_step");
    }
    if (bridge && bridge->wind) {
      // The deck's wind loads (coupling/aero_deck) sample the case's one wind field at the deck's
      // height over the whole deck and the whole run.
      v.check(wind.has_value(), "bridge.wind", "the deck's wind loads sample the case's wind field: the case needs a wind section");
      // With a track the girders' state is absolute (the track needs the absolute formulation and
      // elastic bearings under an earthquake), so the air's velocity less the deck's is the relative
      // one. The moving-load viaduct's relative formulation and rigidly pinned girder ends carry
      // the ground's motion outside the deck's DOFs: refused there.
      v.check(!earthquake || track.has_value(), "bridge.wind",
              "wind on the moving-load viaduct's deck together with an earthquake is not available (its state is relative to the ground, or its pinned girder ends move outside it, while the air does not move with the ground): leave one out, or run the train on a track");
      if (wind && wind->turbulence) {
        const auto& t = *wind->turbulence;
        double deck_end = bridge->start;
        for (double span : bridge->spans) deck_end += span;
        const double t1 = t.start + t.spacing * static_cast<double>(t.pointCount() - 1);
        v.check(t.start <= bridge->start && t1 >= deck_end, "wind",
                "wind.turbulence must cover the deck: start <= " + slab::detail::num(bridge->start) + " m and start + length >= " + slab::detail::num(deck_end) + " m");
        v.check(t.duration >= simulation.start_time + simulation.duration, "wind",
                "wind.turbulence.duration must be at least the run's end time (start_time + duration): the series is periodic");
        const auto [lo, hi] = std::minmax_element(t.heights.begin(), t.heights.end());
        v.check(t.heights.empty() || (bridge->wind->deck_height >= *lo && bridge->wind->deck_height <= *hi), "bridge.wind.deck_height",
                "the deck samples the turbulence at deck_height = " + slab::detail::num(bridge->wind->deck_height) +
                    " m: it must lie within wind.turbulence.heights (each level has its own intensity and length scale; list the deck's height as a level)");
      }
    }
    v.check(!(wind && bridge && !track && !bridge->wind), "bridge",
            "the case has wind and a viaduct: give bridge.wind (the deck section's height and coefficients), so that the deck feels the same air as the rest");
    v.check(!(train && train->braking_ratio != 0.0 && !track), "train.braking_ratio",
            "the braking force acts on the rails of a track (the moving loads on a bare deck are vertical): give a track section or remove braking_ratio");
    if (track) {
      const int loads = int(train.has_value()) + int(sprung_masses.has_value()) + int(vehicle.has_value()) + int(multibody_train.has_value());
      v.check(loads == 1, "track",
              "the track is loaded by exactly one of train (constant axle loads), sprung_masses, vehicle or multibody_train (cars on the rails)");
      v.check(track->foundation != track::Foundation::kViaduct || bridge.has_value(), "track", "track.foundation viaduct needs a bridge section");
      v.check(track->foundation != track::Foundation::kTransition || bridge.has_value(), "track",
              "track.foundation transition needs a bridge section (its start is the abutment)");
      if (bridge && track->foundation == track::Foundation::kTransition) {
        double deck_end = bridge->start;
        for (double span : bridge->spans) deck_end += span;
        const double slab_end = track->start + track->windowLength();
        v.check(track->start < bridge->start && slab_end > bridge->start && slab_end <= deck_end, "track",
                "with foundation transition the slab window [" + slab::detail::num(track->start) + ", " + slab::detail::num(slab_end) +
                    "] m must start on the embankment, before the abutment at bridge.start = " + slab::detail::num(bridge->start) +
                    " m, and end on the deck (by " + slab::detail::num(deck_end) + " m)");
        v.check(!track->window.sliding, "track", "window.sliding is not available with foundation transition (the window is fixed across the abutment)");
        v.check(!earthquake, "earthquake", "an earthquake needs track.foundation viaduct (the embankment's subgrade of a transition has no ground-motion input)");
      }
      v.check(track->foundation != track::Foundation::kEmbankment || !bridge.has_value(), "track", "track.foundation embankment: leave the bridge section out");
      v.check(!earthquake || earthquake->formulation == bridge::EarthquakeFormulation::kAbsolute, "earthquake",
              "with a track, earthquake.formulation must be absolute (the wheels ride on the rails' absolute motion)");
      v.check(!earthquake || !bridge || !bridge->bearings.rigid, "bridge",
              "with a track under an earthquake the bearings must be elastic (bridge.bearings.rigid: false)");
      if (bridge && track->foundation == track::Foundation::kViaduct) {
        // Nested windows (bridge ⊃ slab ⊃ rail): the slabs must lie on the deck, and a span
        // window cuts the girders at the supports, which a continuous girder does not have.
        double deck_end = bridge->start;
        for (double span : bridge->spans) deck_end += span;
        const double slab_end = track->start + track->windowLength();
        v.check(track->start >= bridge->start && slab_end <= deck_end, "track",
                "the slab window [" + slab::detail::num(track->start) + ", " + slab::detail::num(slab_end) +
                    "] m (track.start + slab_count x (slab length + slab_gap)) must lie on the viaduct's deck [" +
                    slab::detail::num(bridge->start) + ", " + slab::detail::num(deck_end) + "] m");
        v.check(!(track->window.sliding && track->window.span_window && bridge->continuous), "bridge",
                "a continuous girder (bridge.continuous: true) cannot be cut into the sliding window's span window; "
                "use simply supported spans or track.window.span_window: false (the whole viaduct modelled)");
      }
      double train_length = train ? (train->axle_offsets.empty() ? moving_loads::axleOffsets(train->formation).back() : train->axle_offsets.back())
                                 : sprung_masses ? (sprung_masses->axle_offsets.empty() ? moving_loads::axleOffsets(sprung_masses->formation).back()
                                                                                      : sprung_masses->axle_offsets.back())
                                                 : 0.0;
      // Multibody cars: from the last car's rear wheelset to the lead car's front wheelset.
      const double cars_length = carsWheelSpan();
      if (cars_length > 0) train_length = cars_length;
      v.check(train_length < track->windowLength(), "track",
              "the track window (slab_count x (slab length + slab_gap) = " + slab::detail::num(track->windowLength()) +
                  " m) is shorter than the train (" + slab::detail::num(train_length) + " m from the first to the last axle)");
      if (vehicle || multibody_train) {
        const vehicle::CarIntegratorSettings& ci = vehicle ? vehicle->integrator : multibody_train->integrator;
        v.check(ci.method == vehicle::CarIntegration::kZhai && std::abs(ci.step - simulation.macro_step) <= 1e-9 * simulation.macro_step,
                vehicle ? "vehicle" : "multibody_train",
                "integrator: cars on the track's rails exchange the rail motion and their wheel forces every step: the integrator must be zhai with step = simulation.macro_step (" +
                    slab::detail::num(simulation.macro_step) + " s)");
        const double rear = carsRearWheelsetAt(simulation.start_time), front = rear + cars_length;
        const double r0 = track->railWindowStart(), r1 = r0 + track->windowLength();
        v.check(rear >= r0 && front <= r1, vehicle ? "vehicle" : "multibody_train",
                "start: every wheel must start on the rails' window [" + slab::detail::num(r0) + ", " + slab::detail::num(r1) + "] m: the wheelsets span [" +
                    slab::detail::num(rear) + ", " + slab::detail::num(front) + "] m at the start");
      }
      const double needed = train_length + 2 * track->window.boundary + track->window.slabs_per_shift * track->slabPitch();
      v.check(!track->window.sliding || needed <= track->windowLength(), "track",
              "with window.sliding the track window (" + slab::detail::num(track->windowLength()) +
                  " m) must hold the train (" + slab::detail::num(train_length) + " m), a boundary of window.boundary at both ends and one shift: at least " +
                  slab::detail::num(needed) + " m");
      const double Hs = simulation.macro_step * track->substructure_interval;
      auto fits = [&](const IntegratorSettings& s, double step) {
        const double n = std::round(step / s.max_step);
        return s.method != IntegrationMethod::kSdirk || (n >= 1 && std::abs(n * s.max_step - step) <= 1e-9 * step);
      };
      v.check(fits(track->rail.integrator, simulation.macro_step), "track",
              "with track.rail.integrator.method sdirk, simulation.macro_step must be a multiple of its max_step (the fixed step)");
      v.check(fits(track->integrator, Hs), "track",
              "with track.integrator.method sdirk, substructure_interval x simulation.macro_step must be a multiple of its max_step");
      v.check(!sprung_masses || fits(sprung_masses->integrator, simulation.macro_step), "sprung_masses",
              "with sprung_masses.integrator.method sdirk, simulation.macro_step must be a multiple of its max_step");
      const double n_seg = std::round(checkpoint.segment / Hs);
      v.check(n_seg >= 1 && std::abs(n_seg * Hs - checkpoint.segment) <= 1e-9 * checkpoint.segment, "checkpoint",
              "checkpoint.segment must be a multiple of track.substructure_interval macro steps");
    }
    v.check(catenary.has_value() == !pantographs.empty(), "catenary", "catenary and pantographs come together");
    checkMasts(v);
    if (power_supply) power_supply->checkRun(v, simulation.start_time, simulation.start_time + simulation.duration);
    if (power_supply && (longitudinal_train || (multibody_train && multibody_train->traction && multibody_train->traction->electrical)))
      v.check(couplings.train_supply.track < static_cast<int>(power_supply->line.tracks.size()), "couplings",
              "couplings.train_supply.track must name a track of power_supply.line.tracks (it has " + std::to_string(power_supply->line.tracks.size()) + ")");
    v.check(bridge.has_value() || track.has_value() || catenary.has_value() || vehicle.has_value() || longitudinal_train.has_value() ||
                multibody_train.has_value() || power_supply.has_value(), "case",
            "nothing to simulate: give bridge + train or sprung_masses, track + train or sprung_masses, catenary + pantographs, line + vehicle + wheel_rail, line + multibody_train + wheel_rail, longitudinal_train and/or power_supply");
    v.check(!(vehicle && multibody_train), "multibody_train", "give either vehicle (one car) or multibody_train, not both");
    v.check((vehicle.has_value() || multibody_train.has_value()) == wheel_rail.has_value() && (!(vehicle || multibody_train) || line.has_value()), "vehicle",
            "vehicle (or multibody_train), wheel_rail and line come together (the cars run on the line through their wheel-rail contact)");
    if (multibody_train && wheel_rail) {
      bool radius = true;
      for (const auto& ct : multibody_train->car_types) radius = radius && std::abs(ct.wheelset.height - wheel_rail->nominal_radius) <= 1e-3;
      v.check(radius, "multibody_train.car_types", "every car type's wheelset.height (the axle height) must equal wheel_rail.nominal_radius within 1 mm");
    }
    if (multibody_train && line && (!line->sections.empty() || line->speed_profile)) {
      // The whole train's path over the run, car centres.
      const auto& mt = *multibody_train;
      double half = 0;
      for (const auto& ct : mt.car_types) half = std::max(half, ct.bogie_semi_spacing + ct.semi_wheelbase);
      const double T0 = simulation.start_time, T1 = simulation.start_time + simulation.duration;
      double lead0 = mt.start + mt.speed * T0, lead1 = mt.start + mt.speed * T1;
      const bool follows = mt.traction && mt.traction->line_speed, drives = speedProfileDrivesTrain();
      const line::SpeedProfile* p = line->speed_profile ? &*line->speed_profile : nullptr;
      // Where the profile drives the train, it runs the profile's own motion (prescribed), or at
      // most that far (the driver keeps below it).
      if (drives) lead1 = p->chainageAfter(lead0, T1 - T0);
      const double s0 = lead0 - mt.car_spacing * static_cast<double>(mt.formation.size() - 1) - half, s1 = lead1 + half;
      if (!line->sections.empty())
        v.check(line->sections.front().from <= s0 && line->sections.back().to >= s1, "line.sections",
                "the sections (" + line::detail::num(line->sections.front().from) + " .. " + line::detail::num(line->sections.back().to) +
                    " m) must cover the wheels' path over the run (" + line::detail::num(s0) + " .. " + line::detail::num(s1) + " m)");
      v.check(!follows || p, "multibody_train.traction.line_speed", "the driver follows line.speed_profile: give the line its speed_profile");
      if (p) {
        const bool free = mt.longitudinal_motion == train::LongitudinalMotion::kFree;
        if (follows) {
          // The driver follows the profile from the speed the train has; above the permitted speed
          // at the start (the profile over the train, the braking curve ahead) it would begin with
          // an overspeed no driver could have let happen.
          const train::LineSpeedConfig& ls = *mt.traction->line_speed;
          const double front = lead0 + 0.5 * mt.car_spacing, rear = lead0 - mt.car_spacing * (static_cast<double>(mt.formation.size()) - 0.5);
          const double ahead = front + mt.speed * ls.reaction_time;
          const double permitted = std::min(p->lowestOver(rear, ahead), p->brakingCurve(ahead, ls.braking_deceleration));
          v.check(mt.speed <= permitted * (1.0 + 1e-9), "multibody_train.speed",
                  "must not exceed the line's speed at the start: line.speed_profile permits " + line::detail::num(permitted) + " m/s over the train (" +
                      line::detail::num(rear) + " .. " + line::detail::num(front) + " m) and its braking curves ahead");
        } else {
          v.check(std::abs(p->at(lead0) - mt.speed) <= 1e-9 * mt.speed, "multibody_train.speed",
                  "must be the line's speed there: line.speed_profile gives " + line::detail::num(p->at(lead0)) + " m/s at " + line::detail::num(lead0) + " m");
          v.check(!free || p->constantOver(lead0, lead1), "line.speed_profile",
                  "the speed profile changes between " + line::detail::num(lead0) + " and " + line::detail::num(lead1) +
                      " m (the lead car's path) and the train's speed is free: let its driver follow the profile (multibody_train.traction.line_speed) or cut the run where the speed changes");
        }
        if (drives) {
          v.check(mt.scheme == train::MultibodyScheme::kCyclic, "multibody_train.scheme",
                  "a speed profile that drives the train needs scheme cyclic (the monolithic scheme is the constant-speed reference)");
          v.check(!track && !bridge, "line.speed_profile",
                  "a speed profile that drives the train is available on rigid track only (the track and bridge models follow a train at constant speed): give the profile one speed over the run or cut the run where it changes");
        }
      }
    }
    if (multibody_train && line && line->irregularity && line->sections.empty() && line->sections_table.empty()) {
      const auto& mt = *multibody_train;
      double half = 0;
      for (const auto& ct : mt.car_types) half = std::max(half, ct.bogie_semi_spacing + ct.semi_wheelbase);
      const double s0 = mt.start - mt.car_spacing * static_cast<double>(mt.formation.size() - 1) + mt.speed * simulation.start_time - half;
      const double s1 = mt.start + mt.speed * (simulation.start_time + simulation.duration) + half;
      v.check(line->irregularity->start <= s0 && line->irregularity->start + line->irregularity->length >= s1, "line",
              "line.irregularity must cover the wheels' path: from the last car's rear wheelset at the start to the lead car's front wheelset at the end");
    }
    v.check(!vehicle || vehicle->speed - vehicle->deceleration * (simulation.start_time + simulation.duration) > 0.0, "vehicle",
            "vehicle.deceleration would stop the car before the end of the run (speed - deceleration * t must stay > 0)");
    v.check(!vehicle || !wheel_rail || std::abs(vehicle->car.wheelset.height - wheel_rail->nominal_radius) <= 1e-3, "vehicle",
            "vehicle.car.wheelset.height (the axle height) must equal wheel_rail.nominal_radius (the wheel radius at the profile origin) within 1 mm");
    if (vehicle && line && line->irregularity && line->sections.empty() && line->sections_table.empty()) {
      // The irregularity sample must cover every wheel's path over the run.
      const auto& ir = *line->irregularity;
      const double half = vehicle->car.bogie_semi_spacing + vehicle->car.semi_wheelbase;
      const double t0 = simulation.start_time;
      const double s0 = vehicle->start + (vehicle->speed - 0.5 * vehicle->deceleration * t0) * t0 - half;
      const double T = simulation.start_time + simulation.duration;
      const double s1 = vehicle->start + (vehicle->speed - 0.5 * vehicle->deceleration * T) * T + half;
      v.check(ir.start <= s0 && ir.start + ir.length >= s1, "line",
              "line.irregularity must cover the wheels' path: from start - (bogie_semi_spacing + semi_wheelbase) to the car's last chainage + the same");
    }
    {
      std::set<std::string> names{"time", "bridge", "train", "catenary", "masts", "rail", "track_structure", "sprung_masses", "vehicle", "longitudinal_train", "multibody_train", "power_supply"};
      bool unique = true;
      for (const auto& p : pantographs) unique = names.insert(p.name).second && unique;
      v.check(unique, "pantographs", "pantograph names must differ from each other and from time, bridge, train, catenary, rail, track_structure, sprung_masses, vehicle, longitudinal_train, multibody_train");
    }
    v.check(!catenary || couplings.pantograph_contact.friction == 0.0 || catenary->axial_dofs, "couplings",
            "couplings.pantograph_contact.friction > 0 needs catenary.axial_dofs: true (the friction acts along the wire)");
    checkPantographsOnCars(v);
    checkAerodynamics(v);
    if (catenary) {
      // The first to the last support of the line (of all its tension sections).
      const auto [first, last] = catenary->supportRange();
      bool inside = true;
      for (const auto& p : pantographs) {
        // x0 is the chainage at t = 0; the run covers [start_time, start_time + duration].
        const double half = 0.5 * p.strip_spacing;  // strips at ±half
        const double x_a = p.x0 + p.speed * simulation.start_time, x_b = p.x0 + p.speed * (simulation.start_time + simulation.duration);
        inside = inside && x_a - half >= first && x_a + half <= last && x_b - half >= first && x_b + half <= last;
      }
      v.check(inside, "pantographs", "every pantograph must stay under the catenary for the whole run (its chainage x0 + speed × t, t from start_time to start_time + duration, within the supports' chainages)");
      if (inside && catenary->window.sliding) checkSectionWindow(v);
      if (wind) {
        // The wires sample the case's wind field: they need a drag diameter; a spatial gust
        // must fit on the line; the turbulent field's points must cover the wires (anchors
        // included) and its period the run.
        const double ext = catenary->anchoring.extension, w0 = first - ext, w1 = last + ext;
        v.check(catenary->wind.contact_wire.diameter > 0 && catenary->wind.messenger.diameter > 0, "catenary",
                "the case has wind: catenary.wind.contact_wire.diameter and catenary.wind.messenger.diameter must be > 0 (the wires' drag)");
        const double extent = wind::gustExtent(*wind);
        v.check(extent <= last - first, "wind",
                "wind.gust is longer (" + slab::detail::num(extent) + " m" +
                    (wind->gust && wind->gust->shape == wind::GustShape::kChineseHat ? std::string(", where the chinese_hat exceeds 1 % of its peak") : std::string()) +
                    ") than the line (the catenary's " + slab::detail::num(last - first) + " m)");
        if (wind->turbulence) {
          const auto& t = *wind->turbulence;
          const double t1 = t.start + t.spacing * static_cast<double>(t.pointCount() - 1);
          v.check(t.start <= w0 && t1 >= w1, "wind",
                  "wind.turbulence must cover the catenary's wires: start <= " + slab::detail::num(w0) + " m and start + length >= " + slab::detail::num(w1) + " m");
          v.check(t.duration >= simulation.start_time + simulation.duration, "wind",
                  "wind.turbulence.duration must be at least the run's end time (start_time + duration): the series is periodic");
        }
      }
    }
    const double H = simulation.macro_step;
    auto multiple = [](double a, double b) {
      const double n = std::round(a / b);
      return n >= 1 && std::abs(n * b - a) <= 1e-9 * a;
    };
    v.check(multiple(output.interval, H), "output", "output.interval must be a multiple of simulation.macro_step");
    v.check(!output.fields || multiple(output.fields->interval, H), "output", "output.fields.interval must be a multiple of simulation.macro_step");
    if (output.fields) {
      // The meshes this case can draw (the components that are field sources).
      std::vector<std::string> have;
      if (catenary && catenary->sections.empty()) have.push_back("catenary");
      if (catenary && !catenary->window.sliding)  // one mesh per tension section, named as its component (none for a sliding window: its meshes change)
        for (std::size_t k = 0; k < catenary->sections.size(); ++k) have.push_back("catenary_" + std::to_string(k + 1));
      if (bridge && !track) have.push_back("deck");
      if (vehicle || multibody_train) {
        auto drawn = [](const vehicle::CarTypeConfig& c) { return c.carbody_length > 0 && c.carbody_width > 0 && c.carbody_height > c.floor_height; };
        bool boxes = vehicle && drawn(vehicle->car);
        if (multibody_train)
          for (const auto& t : multibody_train->car_types) boxes = boxes || drawn(t);
        if (boxes) have.push_back("carbodies");
        have.push_back("wheelsets");
      }
      std::string list;
      for (const auto& h : have) list += (list.empty() ? "" : ", ") + h;
      v.check(!have.empty(), "output", "output.fields: this case has no mesh to draw (meshes exist for catenary, bridge without a track: deck, vehicle or multibody_train: wheelsets, and carbodies for car types with carbody_length, carbody_width and carbody_height)");
      for (const auto& m : output.fields->meshes)
        v.check(std::find(have.begin(), have.end(), m) != have.end(), "output", "output.fields.meshes: '" + m + "' is not a mesh of this case (it has: " + list + ")");
    }
    v.check(multiple(checkpoint.segment, H), "checkpoint", "checkpoint.segment must be a multiple of simulation.macro_step");
    v.check(multiple(checkpoint.interval, checkpoint.segment), "checkpoint", "checkpoint.interval must be a multiple of checkpoint.segment");
    v.check(multiple(simulation.duration, H), "simulation", "simulation.duration must be a multiple of simulation.macro_step");
    auto fixedStepFits = [&](const IntegratorSettings& s) { return s.method != IntegrationMethod::kSdirk || multiple(H, s.max_step); };
    v.check(!bridge || track || fixedStepFits(bridge->integrator), "bridge",
            "with bridge.integrator.method sdirk, simulation.macro_step must be a multiple of bridge.integrator.max_step (the fixed step; with a track the girders use track.integrator)");
    v.check(!catenary || catenary->integrator.method != IntegrationMethod::kSdirk || multiple(catenary->advance_interval * H, catenary->integrator.max_step), "catenary",
            "with catenary.integrator.method sdirk, catenary.advance_interval x simulation.macro_step (the catenary's advance) must be a multiple of catenary.integrator.max_step (the fixed step)");
    v.check(!power_supply || power_supply->interval == 0.0 || (multiple(power_supply->interval, H) && multiple(checkpoint.segment, power_supply->interval)), "power_supply",
            "power_supply.interval must be a multiple of simulation.macro_step, and checkpoint.segment a multiple of it");
    v.check(!longitudinal_train || multiple(H, longitudinal_train->time_step), "longitudinal_train",
            "simulation.macro_step must be a multiple of longitudinal_train.time_step");
    bool pantograph_steps = true;
    for (const auto& p : pantographs) pantograph_steps = pantograph_steps && fixedStepFits(p.integrator);
    v.check(pantograph_steps, "pantographs",
            "with a pantograph's integrator.method sdirk, simulation.macro_step must be a multiple of its integrator.max_step");
    v.check(!vehicle || vehicle->integrator.method != vehicle::CarIntegration::kZhai || multiple(H, vehicle->integrator.step), "vehicle",
            "with vehicle.integrator.method zhai, simulation.macro_step must be a multiple of vehicle.integrator.step");
    v.check(!multibody_train || multibody_train->scheme == train::MultibodyScheme::kMonolithic || multiple(H, multibody_train->integrator.step),
            "multibody_train", "with scheme cyclic, simulation.macro_step must be a multiple of multibody_train.integrator.step");
    // The track's sliding window, its deck-wind switch and its slabs + girders, which run beside
    // the cars (core Scheduler), read the cars' positions as a function of time only.
    v.check(!track || !multibody_train || multibody_train->longitudinal_motion == train::LongitudinalMotion::kPrescribed, "multibody_train",
            "longitudinal_motion free (traction drives) is not available on a flexible track yet: the track follows a train at a prescribed speed");
    v.check(!bridge || multiple(checkpoint.segment, couplings.axle_loads.interval * H), "couplings",
            "checkpoint.segment must be a multiple of couplings.axle_loads.interval macro steps");
    v.check(!catenary || multiple(checkpoint.segment, couplings.pantograph_contact.interval * H), "couplings",
            "checkpoint.segment must be a multiple of couplings.pantograph_contact.interval macro steps");
    v.check(!catenary || multiple(checkpoint.segment, couplings.pantograph_base.interval * H), "couplings",
            "checkpoint.segment must be a multiple of couplings.pantograph_base.interval macro steps");
    v.check(!catenary || multiple(checkpoint.segment, catenary->advance_interval * H), "catenary.advance_interval",
            "checkpoint.segment must be a multiple of catenary.advance_interval macro steps (the catenary's segments begin where it has advanced)");
    v.check(!catenary || multiple(output.interval, catenary->advance_interval * H), "catenary.advance_interval",
            "output.interval must be a multiple of catenary.advance_interval macro steps (the catenary's state is recorded where it has advanced)");
  }

  // The sliding window by tension sections (catenary.window): at every segment boundary of the run
  // the sections under and ahead of the strips (catenary::windowSections, the component's own rule)
  // must fit in the slots.
  template <class V>
  void checkSectionWindow(V& v) {
    std::vector<catenary::StripPath> strips;
    for (const auto& p : pantographs) {
      const double half = p.model == pantograph::PantographType::kFourMass ? 0.5 * p.strip_spacing : 0.0;
      strips.push_back({p.x0 + half, p.speed});
      if (half != 0.0) strips.push_back({p.x0 - half, p.speed});
    }
    const double Ts = checkpoint.segment;
    if (!(Ts > 0)) return;
    const auto& w = catenary->window;
    for (std::int64_t j = 0; static_cast<double>(j) * Ts < simulation.duration - 1e-9 * Ts; ++j) {
      const double t = simulation.start_time + static_cast<double>(j) * Ts;
      const auto [first, last] = catenary::windowSections(*catenary, strips, t, Ts);
      const auto [lo, hi] = catenary::stripExtent(strips, t, t + Ts, 0.0);
      if (first >= last) {
        v.check(false, "catenary.window", "at t = " + slab::detail::num(t) + " s the pantographs' strips (x = " + slab::detail::num(lo) + " to " +
                                              slab::detail::num(hi) + " m) are under no tension section of catenary.sections");
        return;
      }
      if (last - first > static_cast<std::size_t>(w.slots)) {
        v.check(false, "catenary.window.slots",
                "the window holds " + std::to_string(w.slots) + " section(s), but at t = " + slab::detail::num(t) + " s the pantographs' strips (x = " +
                    slab::detail::num(lo) + " to " + slab::detail::num(hi) + " m over the coming checkpoint segment, + run_in " + slab::detail::num(w.run_in) +
                    " m ahead) need sections " + std::to_string(first + 1) + " to " + std::to_string(last) + " (" + std::to_string(last - first) +
                    "): give slots >= " + std::to_string(last - first) + ", or a shorter checkpoint.segment or run_in");
        return;
      }
    }
  }

  // Pantographs on cars (pantographs[].car, issue 15): the car must exist, the mount lie on its
  // roof (within the car type's carbody_length x carbody_width about the car centre), the cars
  // run on rigid track at constant speed on a straight, level line (the catenary is built
  // straight); then the pantograph's speed and x0 follow the car: speed = the car's, x0 = the
  // car centre's chainage at t = 0 + mount.x (given values must agree).
  // The masts stand at the catenary's supports: on the deck they must lie on it (issue 15).
  template <class V>
  void checkMasts(V& v) {
    if (!masts) return;
    v.check(catenary.has_value(), "masts", "the masts carry the catenary's supports: needs catenary");
    if (!catenary) return;
    const bool on_deck = masts->foundation != mast::MastFoundation::kGround;
    // On a track the deck is its structure's girders: the track must rest on the viaduct.
    const bool has_deck = bridge.has_value() && (!track || track->foundation != track::Foundation::kEmbankment);
    v.check(!on_deck || has_deck, "masts",
            "masts.foundation deck or deck_and_ground needs a viaduct: a bridge section (the moving-load deck, or the track's "
            "foundation viaduct or transition); use foundation ground");
    if (!on_deck || !has_deck) return;
    double deck_end = bridge->start;
    for (double span : bridge->spans) deck_end += span;
    // The poles: every support of the catenary, or of every tension section (an overlap's pole listed twice).
    std::vector<double> x;
    if (catenary->sections.empty()) {
      x.push_back(catenary->start);
      for (const auto& sp : catenary->effectiveSpans()) x.push_back(x.back() + sp.length);
    } else {
      for (const auto& sec : catenary->sections)
        for (int j = 0; j <= sec.span_count; ++j) x.push_back(sec.start + j * catenary->typical_span.length);
    }
    std::string outside;
    std::size_t inside = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (x[i] >= bridge->start && x[i] <= deck_end) ++inside;
      else if (outside.empty()) outside = "support " + std::to_string(i) + " at x = " + slab::detail::num(x[i]) + " m";
    }
    const std::string deck = "[" + slab::detail::num(bridge->start) + ", " + slab::detail::num(deck_end) + "] m";
    v.check(masts->foundation != mast::MastFoundation::kDeck || outside.empty(), "masts",
            "masts.foundation is deck, but the catenary's " + outside + " is outside the deck " + deck +
                " (use foundation deck_and_ground to stand it on the ground)");
    v.check(inside > 0, "masts",
            "masts.foundation " + std::string(masts->foundation == mast::MastFoundation::kDeck ? "deck" : "deck_and_ground") +
                ": no catenary support stands on the deck " + deck + " (the catenary's supports from x = " + slab::detail::num(x.front()) +
                " to " + slab::detail::num(x.back()) + " m do not match the bridge)");
  }

  template <class V>
  void checkPantographsOnCars(V& v) {
    for (std::size_t i = 0; i < pantographs.size(); ++i) {
      pantograph::PantographConfig& pc = pantographs[i];
      if (pc.car < 0) continue;
      const std::string key = "pantographs[" + std::to_string(i) + "]";
      const bool cars = vehicle.has_value() || multibody_train.has_value();
      v.check(cars, (key + ".car").c_str(), "a pantograph on a car needs the cars: a vehicle or multibody_train section");
      if (!cars) continue;
      const std::size_t count = vehicle ? 1 : multibody_train->formation.size();
      v.check(static_cast<std::size_t>(pc.car) < count, (key + ".car").c_str(),
              "there is no car " + std::to_string(pc.car) + ": the " + (vehicle ? std::string("vehicle is one car (0)") : "train has " + std::to_string(count) + " cars (0 .. " + std::to_string(count - 1) + ")"));
      if (static_cast<std::size_t>(pc.car) >= count) continue;
      const vehicle::CarTypeConfig* type = nullptr;
      if (vehicle) type = &vehicle->car;
      else
        for (const auto& ct : multibody_train->car_types)
          if (ct.name == multibody_train->formation[static_cast<std::size_t>(pc.car)]) type = &ct;
      if (!type) continue;  // the formation check reports it
      const double L = type->carbody_length, W = type->carbody_width;
      v.check(L > 0 && W > 0, (key + ".car").c_str(),
              "car type '" + type->name + "' gives no carbody_length and carbody_width: a pantograph's mount must lie on its roof, give them in the car type");
      if (L > 0 && W > 0) {
        v.check(std::abs(pc.mount.x) <= 0.5 * L, (key + ".mount.x").c_str(),
                "the mount is beyond the roof: |x| must be <= carbody_length/2 = " + slab::detail::num(0.5 * L) + " m (car type '" + type->name + "'), got " + slab::detail::num(pc.mount.x));
        v.check(std::abs(pc.mount.y) <= 0.5 * W, (key + ".mount.y").c_str(),
                "the mount is beyond the roof: |y| must be <= carbody_width/2 = " + slab::detail::num(0.5 * W) + " m (car type '" + type->name + "'), got " + slab::detail::num(pc.mount.y));
        v.check(pc.mount.height > type->carbody.height, (key + ".mount.height").c_str(),
                "the mount must lie above the carbody's centre of mass (" + slab::detail::num(type->carbody.height) + " m above the rail): it is on the roof");
      }
      v.check(!vehicle || vehicle->deceleration == 0.0, (key + ".car").c_str(),
              "a pantograph runs at constant speed: vehicle.deceleration must be 0 with a pantograph on the car");
      v.check(!multibody_train || multibody_train->longitudinal_motion == train::LongitudinalMotion::kPrescribed, (key + ".car").c_str(),
              "a pantograph runs at constant speed: multibody_train.longitudinal_motion must be prescribed with a pantograph on a car");
      v.check(!speedProfileDrivesTrain(), (key + ".car").c_str(),
              "a pantograph runs at constant speed: line.speed_profile must not change over the run with a pantograph on a car");
      bool straight = line && line->alignment.vertical.empty();
      if (line)
        for (const auto& e : line->alignment.elements) straight = straight && e.type == line::AlignmentElementType::kStraight;
      v.check(straight, (key + ".car").c_str(),
              "the catenary is straight and level: a pantograph on a car needs line.alignment with straight elements only and no vertical profile");
      const double speed = vehicle ? vehicle->speed : multibody_train->speed;
      const double centre = vehicle ? vehicle->start : multibody_train->start - multibody_train->car_spacing * static_cast<double>(pc.car);
      const double x0 = centre + pc.mount.x;
      v.check(pc.speed == 0.0 || pc.speed == speed, (key + ".speed").c_str(),
              "on a car the pantograph runs at the car's speed (" + slab::detail::num(speed) + " m/s): leave speed out");
      v.check(pc.x0 == 0.0 || std::abs(pc.x0 - x0) <= 1e-9 * std::max(1.0, std::abs(x0)), (key + ".x0").c_str(),
              "on a car the pantograph's chainage follows the car (car centre + mount.x = " + slab::detail::num(x0) + " m at t = 0): leave x0 out");
      pc.speed = speed;
      pc.x0 = x0;
    }
  }

  // Aerodynamic loads on the cars (issue 16): the cars and the wind must exist, the table of every
  // car position the formation has must be given, and the ground configuration must fit the line
  // (pantographs on the cars combine: each coupling has its own slot of the carbody's attached load).
  template <class V>
  void checkAerodynamics(V& v) {
    if (!aerodynamics) return;
    v.check(wind.has_value(), "aerodynamics", "the aerodynamic loads come from the wind: give a wind section");
    v.check(vehicle.has_value() || multibody_train.has_value(), "aerodynamics", "the aerodynamic loads act on the cars: needs vehicle or multibody_train");
    // Each ground configuration is its own table set (aerodynamics.md §2, §8): the coupled line's
    // foundation says which ones fit, and the car's height above the ground follows from it.
    const std::string& g = aerodynamics->ground;
    const bool on_viaduct = g == "viaduct" || g == "viaduct_barrier";
    if (track) {
      v.check(track->foundation != track::Foundation::kTransition, "aerodynamics",
              "track.foundation transition changes the ground configuration at the abutment (embankment, then viaduct): one aerodynamics.ground per run, run the two sides separately");
      v.check(track->foundation != track::Foundation::kViaduct || on_viaduct, "aerodynamics.ground",
              "the track is on a viaduct (track.foundation viaduct): the ground configuration must be viaduct or viaduct_barrier, got '" + g + "'");
      v.check(track->foundation != track::Foundation::kEmbankment || g == "embankment", "aerodynamics.ground",
              "the track is on an embankment (track.foundation embankment): the ground configuration must be embankment, got '" + g + "'");
    }
    v.check(!(on_viaduct || g == "embankment") || aerodynamics->ground_height > 0, "aerodynamics.ground_height",
            "on a " + g + " the car sits at the deck (or embankment crest) height, where the wind is stronger: give the top of rail's height above the surrounding ground (> 0 m)");
    if (bridge && on_viaduct && track && track->foundation == track::Foundation::kViaduct)
      v.check(aerodynamics->ground_height > bridge->piers.height, "aerodynamics.ground_height",
              "the top of rail lies above the pier tops: ground_height must exceed bridge.piers.height (" + slab::detail::num(bridge->piers.height) + " m), got " +
                  slab::detail::num(aerodynamics->ground_height));
    const std::size_t n = vehicle ? 1 : multibody_train ? multibody_train->formation.size() : 0;
    const auto& tb = aerodynamics->tables;
    v.check(n == 0 || !tb.head.empty(), "aerodynamics.tables.head", "the lead car (or the car on its own) needs the head table");
    v.check(n < 2 || !tb.tail.empty(), "aerodynamics.tables.tail", "a train's last car needs the tail table");
    v.check(n < 3 || !tb.middle.empty(), "aerodynamics.tables.middle", "the cars between the lead and the last car need the middle table");
    // A flexible carbody takes the air load as a line load over its length onto its modes
    // (coupling/aero_car): the car type must give that length.
    auto flexibleWithoutLength = [](const vehicle::CarTypeConfig& t) { return t.flexible_carbody.has_value() && !(t.carbody_length > 0); };
    if (vehicle)
      v.check(!flexibleWithoutLength(vehicle->car), "vehicle.car.carbody_length",
              "the car has a flexible carbody under aerodynamic loads: the air load spreads over the carbody's length onto its modes, give carbody_length (m)");
    if (multibody_train)
      for (const auto& t : multibody_train->car_types)
        v.check(!flexibleWithoutLength(t), "multibody_train.car_types",
                "car type '" + t.name + "' has a flexible carbody under aerodynamic loads: the air load spreads over the carbody's length onto its modes, give its carbody_length (m)");
    // The line load is integrated over the mode shapes interpolated between the modal file's
    // points with rotations (coupling/aero_car modalLineWeights): it needs two such points at
    // distinct x (within the file's tolerance) on the carbody's length.
    auto fewStations = [](const vehicle::CarTypeConfig& t, std::string& message) {
      if (!t.flexible_carbody || !(t.carbody_length > 0)) return false;
      const vehicle::FlexibleCarbodyConfig& f = *t.flexible_carbody;
      std::vector<double> xs;
      for (const auto& p : f.points) {
        bool rotation = false;
        for (const auto& m : f.modes)
          for (const auto& sh : m.shape) rotation = rotation || (sh.point == p.name && sh.rotation.size() == 3);
        const double x = p.position[0];
        if (rotation && x >= -0.5 * t.carbody_length - f.tolerance && x <= 0.5 * t.carbody_length + f.tolerance) xs.push_back(x);
      }
      std::sort(xs.begin(), xs.end());
      int stations = 0;
      for (std::size_t i = 0; i < xs.size(); ++stations) {
        std::size_t k = i + 1;
        while (k < xs.size() && xs[k] - xs[i] <= f.tolerance) ++k;
        i = k;
      }
      if (stations >= 2) return false;
      message = "the modal file (" + f.name + ") has " + std::to_string(stations) +
                " point(s) with rotations at distinct x along the carbody (|x| <= carbody_length/2 = " + slab::detail::num(0.5 * t.carbody_length) +
                " m): the aerodynamic line load is integrated over the mode shapes interpolated between such points; give at least two points with `rotation` along the carbody";
      return true;
    };
    std::string few;
    if (vehicle && fewStations(vehicle->car, few)) v.check(false, "vehicle.car.flexible_carbody", few);
    if (multibody_train)
      for (std::size_t i = 0; i < multibody_train->car_types.size(); ++i)
        if (fewStations(multibody_train->car_types[i], few)) {
          const std::string key = "multibody_train.car_types[" + std::to_string(i) + "].flexible_carbody";
          v.check(false, key.c_str(), "car type '" + multibody_train->car_types[i].name + "': " + few);
        }
  }

  // Whether line.speed_profile drives the multibody train: its driver follows it
  // (traction.line_speed, free motion), or, prescribed, the profile changes over the lead car's
  // path (elsewhere the train keeps its constant-speed motion, bit for bit as without a profile).
  bool speedProfileDrivesTrain() const {
    if (!multibody_train || !line || !line->speed_profile) return false;
    const auto& mt = *multibody_train;
    if (mt.traction && mt.traction->line_speed) return mt.longitudinal_motion == train::LongitudinalMotion::kFree;
    if (mt.longitudinal_motion != train::LongitudinalMotion::kPrescribed) return false;
    const line::SpeedProfile& p = *line->speed_profile;
    const double lead0 = mt.start + mt.speed * simulation.start_time;
    return !p.constantOver(lead0, p.chainageAfter(lead0, simulation.duration));
  }

  // Multibody cars (vehicle or multibody_train): the distance from the last car's rear wheelset
  // to the lead car's front wheelset (0 without cars), and the rear wheelset's chainage at t.
  double carsWheelSpan() const {
    if (vehicle) return 2.0 * (vehicle->car.bogie_semi_spacing + vehicle->car.semi_wheelbase);
    if (!multibody_train || multibody_train->formation.empty()) return 0.0;
    const auto& mt = *multibody_train;
    return mt.car_spacing * static_cast<double>(mt.formation.size() - 1) + carHalfSpan(mt.formation.front()) + carHalfSpan(mt.formation.back());
  }
  double carsRearWheelsetAt(double t) const {
    if (vehicle) return vehicle->start + (vehicle->speed - 0.5 * vehicle->deceleration * t) * t - carsWheelSpan() / 2;
    if (!multibody_train || multibody_train->formation.empty()) return 0.0;
    const auto& mt = *multibody_train;
    return mt.start + mt.speed * t - mt.car_spacing * static_cast<double>(mt.formation.size() - 1) - carHalfSpan(mt.formation.back());
  }

 private:
  double carHalfSpan(const std::string& type) const {
    for (const auto& ct : multibody_train->car_types)
      if (ct.name == type) return ct.bogie_semi_spacing + ct.semi_wheelbase;
    return 0.0;
  }
};

// The evaluation window of the contact forces (current_collection.window), by default the two
// central spans of an even count ≥ 4 (EN 50318's reference model evaluates central spans well
// away from the ends), otherwise the central span. Needs a catenary.
inline std::array<double, 2> evaluationWindow(const CaseConfig& cfg) {
  if (!cfg.current_collection.window.empty()) return {cfg.current_collection.window[0], cfg.current_collection.window[1]};
  std::vector<double> x{cfg.catenary->start};
  for (const auto& sp : cfg.catenary->effectiveSpans()) x.push_back(x.back() + sp.length);
  const std::size_t n = x.size() - 1, mid = n / 2;
  if (n >= 4 && n % 2 == 0) return {x[mid - 1], x[mid + 1]};
  return {x[mid], x[mid + 1]};
}

// Integer step counts derived from the (validated) times.
struct StepPlan {
  std::int64_t total, output_every, segment_steps, checkpoint_every;
  // Snapshots at steps k with field_first <= k <= field_last and (k - field_first) % field_every == 0;
  // field_every = 0: none.
  std::int64_t field_every = 0, field_first = 0, field_last = -1;
  bool fieldStep(std::int64_t k) const { return field_every > 0 && k >= field_first && k <= field_last && (k - field_first) % field_every == 0; }
};
inline StepPlan stepPlan(const CaseConfig& c) {
  const double H = c.simulation.macro_step;
  auto steps = [&](double t) { return static_cast<std::int64_t>(std::llround(t / H)); };
  StepPlan p{steps(c.simulation.duration), steps(c.output.interval), steps(c.checkpoint.segment), steps(c.checkpoint.interval)};
  if (const auto& f = c.output.fields) {
    p.field_every = steps(f->interval);
    p.field_first = static_cast<std::int64_t>(std::ceil((f->start - c.simulation.start_time) / H - 1e-9));
    if (p.field_first < 0) p.field_first = 0;
    p.field_last = static_cast<std::int64_t>(std::floor((f->end - c.simulation.start_time) / H + 1e-9));
  }
  return p;
}

}  // namespace hstsim::app

// The schema walks over the whole case are instantiated once, in case_config_io.cpp: each
// translation unit that instantiated them itself spent ≈ 40 s of its -O3 compile on them.
namespace hstsim::io {
extern template void readConfig<app::CaseConfig>(const ConfigNode&, app::CaseConfig&, const std::string&);
extern template std::string writeConfig<app::CaseConfig>(const app::CaseConfig&);
extern template std::string documentSchema<app::CaseConfig>(const app::CaseConfig&, const std::string&);
}  // namespace hstsim::io
