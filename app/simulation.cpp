#include "app/simulation.hpp"

#include "app/line_table.hpp"

#include <numeric>

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <span>
#include <unordered_map>

#include "hstsim/core/error.hpp"
#include "coupling/fsi/replay_aerodynamics.hpp"
#include "hstsim/io/accelerogram_reader.hpp"
#include "hstsim/io/force_history_reader.hpp"

namespace hstsim::app {

namespace {
// The accelerogram(s) of the earthquake section, processed into ground motions.
bridge::GroundExcitation groundExcitation(const EarthquakeConfig& e) {
  const ground_motion::GroundMotionConfig& m = e.motion;
  io::AccelerogramOptions o;
  o.dt = m.dt;
  o.unit = m.unit;
  auto read = [&](const std::string& component) {
    if (!std::filesystem::exists(m.file)) throw InputError(m.file + ": earthquake.file: no such accelerogram file");
    const io::Accelerogram a = io::readAccelerogram(m.file, m.format, component, o);
    if (!(a.dt > 0)) throw InputError(m.file + ": earthquake: the record's time step must be > 0");
    return ground_motion::AccelerationRecord{a.dt, a.acceleration};
  };
  const ground_motion::AccelerationRecord primary = read(m.component);
  std::optional<ground_motion::AccelerationRecord> second;
  if (m.direction == ground_motion::Direction::kBoth) second = read(m.second_component);
  ground_motion::GroundMotionSet set = ground_motion::makeGroundMotions(m, primary, second ? &*second : nullptr);
  bridge::GroundExcitation g;
  g.formulation = e.formulation;
  if (const auto* l = set.lateral()) g.lateral = *l;
  if (const auto* v = set.vertical()) g.vertical = *v;
  return g;
}

SchedulerSettings schedulerSettings(const CaseConfig& c, int threads) {
  SchedulerSettings s;
  s.t0 = c.simulation.start_time;
  s.macro_step = c.simulation.macro_step;
  s.order = c.simulation.order;
  s.segment_steps = stepPlan(c).segment_steps;
  s.threads = threads;
  // The run reads states at outputs and snapshots only (a component may run beside the others
  // between them: Scheduler).
  const StepPlan p = stepPlan(c);
  s.observation_steps = p.output_every;
  if (p.field_every > 0) s.observation_steps = std::gcd(s.observation_steps, std::gcd(p.field_every, p.field_first));
  return s;
}

// The structures' long-run statistics (issue 19): contact force per tension section, km and line
// section for every pantograph under the catenary; deck maxima per span of the viaduct (the
// moving-load deck, or the track structure's girders under their span window). Null when the run
// has neither, or when the output rate cannot carry the contact-force low-pass (the report then
// refuses the evaluation too).
std::unique_ptr<line::StructureStatistics> makeStructureStatistics(const CaseConfig& c, bool track_on_viaduct, bool bare_deck) {
  line::StructureStatisticsSettings st;
  st.sample_rate = 1.0 / c.output.interval;
  if (c.line) st.line_sections = c.line->sections;
  if (c.catenary && !c.pantographs.empty() && st.sample_rate > 2.0 * c.current_collection.lowpass) {
    const catenary::CatenaryConfig& k = *c.catenary;
    for (const auto& p : c.pantographs) st.pantographs.push_back(p.name);
    st.contact_lowpass = c.current_collection.lowpass;
    const auto [first, last] = k.supportRange();
    // Tension sections meet at the middle of their overlap, where the strip passes from one
    // contact wire to the next.
    st.tension_bounds.push_back(first);
    for (std::size_t i = 0; i + 1 < k.sections.size(); ++i)
      st.tension_bounds.push_back(k.sections[i + 1].start + 0.5 * k.sections[i].overlap.spans * k.typical_span.length);
    st.tension_bounds.push_back(last);
    st.km_first = first, st.km_last = last;
  }
  if (c.bridge && (track_on_viaduct || bare_deck)) {
    st.deck = track_on_viaduct ? "track_structure/" : "bridge/";
    st.span_window = track_on_viaduct;
    double x = c.bridge->start;
    st.span_bounds.push_back(x);
    for (double span : c.bridge->spans) st.span_bounds.push_back(x += span);
  }
  if (st.pantographs.empty() && st.deck.empty()) return nullptr;
  return std::make_unique<line::StructureStatistics>(std::move(st));
}
}  // namespace

Simulation::~Simulation() {
  try {
    scheduler_.synchronize();
  } catch (...) {
  }
}

Simulation::Simulation(const CaseConfig& config, int threads)
    : config_(config), scheduler_(schedulerSettings(config, threads)) {
  // The run's thread count also bounds the components' own parallel regions (the trains'
  // partitions): `--threads 1` means one thread.
  omp_set_num_threads(threads);
  if (config_.wind) wind_ = wind::makeWindField(*config_.wind);  // a turbulent field is synthesised here, once
  if (config_.vehicle || config_.multibody_train) {
    // The wheel-rail contact is evaluated inside the car's own integration (it is stiff, ~1 kHz):
    // the vehicle component gets the contact model from the coupling library, not a macro-step
    // exchange (subsystems/vehicle/wheel_rail_interface.hpp). So do the cars of a train, whose
    // car-end connections are internal to the train (the cyclic-variable sweep).
    alignment_ = std::make_unique<line::Alignment>(config_.line->alignment);
    if (!config_.line->sections.empty()) {
      // The line's sections: each one's irregularity, joined across the boundaries.
      if (auto ir = line::composeIrregularity(config_.line->sections, config_.line->irregularity, config_.line->section_blend,
                                              readMeasuredFields(config_.line->sections)))
        irregularity_ = std::make_unique<line::TrackIrregularity>(std::move(*ir));
    } else if (config_.line->irregularity) {
      irregularity_ = std::make_unique<line::TrackIrregularity>(line::TrackIrregularity::generate(*config_.line->irregularity));
    }
    wheel_rail_ = std::make_unique<wheel_rail::TableVehicleContact>(*config_.wheel_rail);
  }
  if (config_.vehicle) {
    vehicle_ = std::make_unique<vehicle::Vehicle>("vehicle", *config_.vehicle, *wheel_rail_, *alignment_, irregularity_.get());
    if (!config_.track) scheduler_.add(*vehicle_);
  }
  if (config_.multibody_train) {
    multibody_train_ = std::make_unique<train::MultibodyTrain>("multibody_train", *config_.multibody_train, *wheel_rail_, *alignment_,
                                                               irregularity_.get());
    // The line's speed profile drives the train (case_config.hpp checks where it may): its driver
    // follows it (traction.line_speed), or, prescribed, its frames run at v(s) where it changes.
    if (config_.speedProfileDrivesTrain()) multibody_train_->setSpeedProfile(&*config_.line->speed_profile);
    if (!config_.track) scheduler_.add(*multibody_train_);
  }
  if (vehicle_ || multibody_train_) {
    // The sections' adhesion zones reach every wheelset's creep forces (vehicle/car.hpp).
    friction_zones_ = std::make_unique<line::FrictionZones>(config_.line->sections);
    for (std::size_t i = 0; i < (vehicle_ ? vehicle_->carCount() : multibody_train_->carCount()); ++i)
      (vehicle_ ? vehicle_->car(i) : multibody_train_->car(i)).setFrictionZones(friction_zones_.get());
  }
  if (vehicle_ || multibody_train_) {
    // Per-km and per-section maxima of the cars' running-safety indices, from their own rows.
    std::vector<std::string> names;
    const std::size_t n = vehicle_ ? vehicle_->carCount() : multibody_train_->carCount();
    const double t0 = config_.simulation.start_time, t1 = t0 + config_.simulation.duration;
    double lo = 0, hi = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const vehicle::Car& c = vehicle_ ? vehicle_->car(i) : multibody_train_->car(i);
      names.push_back(c.name());
      const double a = std::min(c.chainageAt(t0), c.chainageAt(t1)), b = std::max(c.chainageAt(t0), c.chainageAt(t1));
      lo = i ? std::min(lo, a) : a, hi = i ? std::max(hi, b) : b;
      // A train on the speed profile runs at most the distance the profile's own motion takes its
      // lead car (all cars run the same distance).
      if (multibody_train_ && multibody_train_->followsSpeedProfile()) {
        const double lead = multibody_train_->car(0).chainageAt(t0);
        hi = std::max(hi, c.chainageAt(t0) + config_.line->speed_profile->chainageAfter(lead, t1 - t0) - lead);
      }
    }
    line::StatisticsSettings st;
    st.km_first = lo, st.km_last = hi;
    st.skip_until = t0 + config_.running_evaluation.skip;
    if (config_.output.series_window.size() == 2) st.window_start = config_.output.series_window[0], st.window_end = config_.output.series_window[1];
    if (config_.output.series_range.size() == 2) st.range_from = config_.output.series_range[0], st.range_to = config_.output.series_range[1];
    statistics_ = std::make_unique<line::LineStatistics>(st, config_.line->sections, std::move(names));
  }
  if (config_.track) {
    coupling::TrackAssemblyInputs in;
    in.viaduct = config_.bridge ? &*config_.bridge : nullptr;
    in.train = config_.train ? &*config_.train : nullptr;
    in.axle_load_interval = config_.couplings.axle_loads.interval;
    in.sprung_masses = config_.sprung_masses ? &*config_.sprung_masses : nullptr;
    // Multibody cars on the rails: the track assembly adds their component first (Gauss–Seidel:
    // cars, rails, slabs + foundation) and wires their wheels to the rails.
    if (vehicle_) in.cars_component = vehicle_.get();
    if (multibody_train_) in.cars_component = multibody_train_.get();
    if (vehicle_)
      for (std::size_t i = 0; i < vehicle_->carCount(); ++i) in.cars.push_back(&vehicle_->car(i));
    if (multibody_train_)
      for (std::size_t i = 0; i < multibody_train_->carCount(); ++i) in.cars.push_back(&multibody_train_->car(i));
    in.macro_step = config_.simulation.macro_step;
    std::optional<bridge::GroundExcitation> quake;
    if (config_.earthquake) quake = groundExcitation(*config_.earthquake);
    in.earthquake = quake ? &*quake : nullptr;
    in.segment_steps = stepPlan(config_).segment_steps;
    // On a viaduct the sliding window stays on the deck.
    if (config_.bridge) {
      in.limit_end = config_.bridge->start;
      for (double span : config_.bridge->spans) in.limit_end += span;
    }
    track_ = std::make_unique<coupling::TrackAssembly>(*config_.track, in);
    track_->addTo(scheduler_);
    // The track's girders in the case's wind (coupling/aero_deck): a load of the structure's residual.
    if (config_.bridge && config_.bridge->wind)
      track_deck_wind_ = coupling::makeTrackDeckWind(*track_, *config_.bridge->wind, *wind_, in.train, config_.simulation.start_time);
  } else if (config_.bridge && config_.sprung_masses) {
    // Sprung masses on the bare deck (the vehicle–bridge interaction setting, coupling/moving_load):
    // masses first, then the deck, both after their exchange.
    bridge_ = std::make_unique<bridge::Viaduct>("bridge", *config_.bridge);
    deck_masses_ = std::make_unique<moving_loads::MovingSprungMasses>("sprung_masses", *config_.sprung_masses);
    deck_masses_contact_ = std::make_unique<coupling::SprungMassesOnDeck>("sprung_masses_on_deck", 1, *deck_masses_, *bridge_);
    scheduler_.add(*deck_masses_);
    scheduler_.add(*bridge_);
    scheduler_.add(*deck_masses_contact_);
  } else if (config_.bridge) {
    train_ = std::make_unique<moving_loads::MovingLoadTrain>("train", *config_.train);
    bridge_ = std::make_unique<bridge::Viaduct>("bridge", *config_.bridge);
    if (config_.earthquake) bridge_->setGroundMotion(groundExcitation(*config_.earthquake));
    // The deck in the case's wind (coupling/aero_deck): a load of the deck's own residual.
    if (config_.bridge->wind)
      deck_wind_ = std::make_unique<coupling::DeckWind>(*bridge_, *config_.bridge->wind, *wind_,
                                                        coupling::trainOnDeck(*config_.train, config_.simulation.start_time));
    axle_loads_ = std::make_unique<coupling::AxleLoadsOnDeck>("axle_loads", config_.couplings.axle_loads.interval,
                                                              config_.couplings.axle_loads.predictor_lambda, *train_, *bridge_);
    // Gauss–Seidel order: the train moves first, so the deck integrates with the newest loads.
    scheduler_.add(*train_);
    scheduler_.add(*bridge_);
    scheduler_.add(*axle_loads_);
  }
  if (config_.catenary) {
    // The line (one catenary, its tension sections, or their sliding window), the pantographs
    // and their contact, seated (coupling/pantograph_catenary/catenary_line).
    coupling::CatenaryLineInputs in;
    in.catenary = &*config_.catenary;
    in.pantographs = config_.pantographs;
    in.contact = config_.couplings.pantograph_contact;
    in.wind = wind_.get();
    in.evaluation_window = evaluationWindow(config_);
    in.t0 = config_.simulation.start_time;
    in.segment = config_.checkpoint.segment;
    coupling::CatenaryLine line = coupling::buildCatenaryLine(in);
    catenaries_ = std::move(line.sections);
    section_window_ = std::move(line.window);
    pantographs_ = std::move(line.pantographs);
    contact_ = std::move(line.contact);
    std::vector<pantograph::Pantograph*> pans;
    for (auto& p : pantographs_) pans.push_back(p.get());
    // Gauss–Seidel order: the small pantographs first, then the catenary, both with the
    // contact forces exchanged at the start of the step.
    for (auto& p : pantographs_) scheduler_.add(*p);
    if (config_.masts) {
      // Masts on the deck (or the ground) carry the poles: deck → masts → pole bases, exchanged
      // before the masts and the catenary advance (coupling/catenary_deck). On tension sections
      // one mast per pole of the line (an overlap pole carries both sections' cantilevers).
      const bridge::DeckMotionSource* deck = track_ ? track_->deck() : bridge_.get();  // the track's girders or the moving-load deck
      if (section_window_) {
        masts_ = coupling::buildMastsOnDeck(*config_.masts, *section_window_, deck);
      } else if (!config_.catenary->sections.empty()) {
        std::vector<catenary::Catenary*> sections;
        for (auto& c : catenaries_) sections.push_back(c.get());
        masts_ = coupling::buildMastsOnDeck(*config_.masts, sections, deck);
      } else {
        masts_ = coupling::buildMastsOnDeck(*config_.masts, *catenaries_.front(), deck, {pans.begin(), pans.end()});
      }
      scheduler_.add(*masts_.masts);
      scheduler_.add(*masts_.coupling);
    }
    if (section_window_) scheduler_.add(*section_window_);
    for (auto& c : catenaries_) scheduler_.add(*c);
    // Pantographs on car roofs: the carbody's motion at the mount to the base, the base reaction
    // back to the carbody (coupling/pantograph_car), exchanged before the cars advance.
    if (std::any_of(config_.pantographs.begin(), config_.pantographs.end(), [](const auto& p) { return p.car >= 0; })) {
      std::vector<vehicle::Car*> cars;
      const Component* cars_component = vehicle_ ? static_cast<const Component*>(vehicle_.get()) : multibody_train_.get();
      if (vehicle_)
        for (std::size_t i = 0; i < vehicle_->carCount(); ++i) cars.push_back(&vehicle_->car(i));
      if (multibody_train_)
        for (std::size_t i = 0; i < multibody_train_->carCount(); ++i) cars.push_back(&multibody_train_->car(i));
      if (!cars_component) throw InputError("pantographs: a pantograph on a car needs a vehicle or multibody_train");
      pantograph_base_ = std::make_unique<coupling::PantographsOnCars>("pantograph_base", config_.couplings.pantograph_base.interval,
                                                                       *cars_component, cars, pans);
      scheduler_.add(*pantograph_base_);
    }
    scheduler_.add(*contact_);
    if (masts_.strip_wire) scheduler_.add(*masts_.strip_wire);  // outputs only, after the catenary
  }
  if (config_.aerodynamics && (vehicle_ || multibody_train_)) {
    // Quasi-steady aerodynamic loads on the carbodies (coupling/aero_car), exchanged before the
    // cars advance (on rigid track, or on the rails of the track assembly, which added the cars'
    // component); each car's table by its position in the formation.
    std::vector<vehicle::Car*> cars;
    std::vector<double> lengths;
    const Component* cars_component = vehicle_ ? static_cast<const Component*>(vehicle_.get()) : multibody_train_.get();
    const std::size_t n = vehicle_ ? vehicle_->carCount() : multibody_train_->carCount();
    for (std::size_t i = 0; i < n; ++i) {
      cars.push_back(vehicle_ ? &vehicle_->car(i) : &multibody_train_->car(i));
      double length = 0;
      if (config_.vehicle) length = config_.vehicle->car.carbody_length;
      else
        for (const auto& ct : config_.multibody_train->car_types)
          if (ct.name == config_.multibody_train->formation[i]) length = ct.carbody_length;
      lengths.push_back(length);
    }
    aero_loads_ = coupling::makeAerodynamicLoadsOnCars(*config_.aerodynamics, *wind_, *cars_component, cars, lengths, config_.simulation.start_time,
                                                       aero_tables_);
    scheduler_.add(*aero_loads_);
  }
  if (config_.longitudinal_train) {
    // On its own: the train's car-end forces are internal to it (the cyclic-variable sweep).
    longitudinal_train_ = std::make_unique<train::LongitudinalTrain>("longitudinal_train", *config_.longitudinal_train);
    scheduler_.add(*longitudinal_train_);
  }
  if (config_.power_supply) {
    // The traction network: its prescribed trains (power_supply.trains) load it at every macro
    // step; it advances last, so a train's pantograph voltage is one macro step old for it.
    const double every = config_.power_supply->interval / config_.simulation.macro_step;
    power_supply_ = std::make_unique<power_supply::TractionPowerSupply>("power_supply", *config_.power_supply,
                                                                        config_.power_supply->interval > 0 ? static_cast<int>(std::llround(every)) : 1);
    scheduler_.add(*power_supply_);
    // The longitudinal train's drives on the network: its pantographs load the network, the
    // voltage limits the drives (coupling/traction_power). Exchanged at the network's solve
    // interval, before the train advances (the train was added first).
    // The multibody train's drives likewise (multibody_train.traction.electrical).
    train::PantographLoad* electric = nullptr;
    if (longitudinal_train_ && longitudinal_train_->pantographCount() > 0)
      electric = longitudinal_train_.get();
    else if (multibody_train_ && multibody_train_->pantographCount() > 0)
      electric = multibody_train_.get();
    if (electric) {
      const int interval = config_.power_supply->interval > 0 ? static_cast<int>(std::llround(every)) : 1;
      train_supply_ = std::make_unique<coupling::TrainOnPowerSupply>("train_supply", interval, *electric, *power_supply_, *config_.power_supply,
                                                                     config_.couplings.train_supply.track);
      scheduler_.add(*train_supply_);
    }
  }
  structure_statistics_ = makeStructureStatistics(config_, track_ && config_.bridge, bridge_ != nullptr);
  if (config_.fsi) {
    // Fluid-structure co-simulation (coupling/fsi, docs/fsi.md): the fluid side is owned by the
    // coupling's window loop, not by the scheduler. Added last, so that it is the last coupling
    // writing the cars' inputs before they advance (implicit iterations re-run the cars' advance).
    namespace fsi = coupling::fsi;
    const fsi::FsiConfig& fc = *config_.fsi;
    const int cars = static_cast<int>(vehicle_->carCount());
    const io::ForceHistoryFile file = io::readForceHistory(fc.file, cars);
    const StepPlan plan = stepPlan(config_);
    const double t0 = config_.simulation.start_time, t_end = scheduler_.timeAt(plan.total);
    if (file.time.front() > t0)
      throw InputError(file.whereFirst() + ": fsi.file: the force history starts at t = " + std::to_string(file.time.front()) +
                       " s, after the run's start t = " + std::to_string(t0) + " s: it must cover the run's time span");
    if (file.time.back() < t_end)
      throw InputError(file.whereLast() + ": fsi.file: the force history ends at t = " + std::to_string(file.time.back()) +
                       " s, before the run's end t = " + std::to_string(t_end) + " s: it must cover the run's time span");
    fsi::ForceHistory history;
    history.time = file.time;
    history.loads = file.loads;
    history.vertices = cars;
    history.source = fc.file;
    if (fc.fluid == fsi::FluidKind::kReplay) {
      fluid_ = std::make_unique<fsi::ReplayAerodynamics>(std::move(history));
    } else {
      fsi::ReducedOrderParameters p;
      p.time_constant = fc.reduced_order.time_constant;
      for (std::size_t j = 0; j < 6; ++j) p.damping[j] = fc.reduced_order.damping[j], p.stiffness[j] = fc.reduced_order.stiffness[j];
      fluid_ = std::make_unique<fsi::ReducedOrderAerodynamics>(std::move(history), p);
    }
    std::vector<vehicle::Car*> cv;
    for (std::size_t i = 0; i < vehicle_->carCount(); ++i) cv.push_back(&vehicle_->car(i));
    cars_aero_ = std::make_unique<fsi::CarsAeroInterface>(cv, std::array<double, 3>{fc.reference_point[0], fc.reference_point[1], fc.reference_point[2]});
    fsi_ = std::make_unique<fsi::FluidStructureCoupling>("fsi", fc.coupling, t0, config_.simulation.macro_step, *vehicle_, *cars_aero_, *fluid_);
    scheduler_.add(*fsi_);
  }
}

void Simulation::initialize() {
  scheduler_.initialize();
  if (track_) {
    const double t0 = scheduler_.time();
    track_->preload(t0);
    // The preload lowered the cars onto the deflected rails: the pantographs on their roofs
    // take the carbodies' static position as their base and are seated again against the wire
    // (no start transient from the base's sink).
    if (pantograph_base_) {
      pantograph_base_->exchange(t0);
      contact_->seatPantographs(t0);
      for (auto& p : pantographs_) p->initialize(t0);
    }
  }
}

namespace {
// Between the components and the results file: keeps each series' path at declaration, and at
// every output instant notes the first series whose row holds an infinite value or one beyond
// kDiverged (a diverged integration or exchange), so that the run fails naming it instead of
// writing overflowing values and then NaN to the end. NaN passes: outputs use it for "no value"
// (an empty section slot of the catenary's window), and a diverging run crosses the bound
// before it overflows. No output of this system comes near 1e15 in SI units (forces ~1e7 N,
// stresses ~1e9 Pa, a whole line's traction energy ~1e11 J), while a diverging exchange grows
// by orders of magnitude per step, so the bound costs a diverging run a few steps and flags no
// real one.
constexpr double kDiverged = 1e15;
class DivergedRowCheck final : public OutputRecorder {
 public:
  DivergedRowCheck(OutputRecorder& inner, std::unordered_map<int, std::string>& paths) : inner_(inner), paths_(paths) {}
  int declare(const SeriesSpec& spec) override {
    const int id = inner_.declare(spec);
    paths_[id] = spec.path;
    return id;
  }
  void record(int series, std::span<const double> row) override {
    inner_.record(series, row);
    if (bad_ >= 0) return;
    for (std::size_t j = 0; j < row.size(); ++j)
      if (std::abs(row[j]) > kDiverged) {  // also ±inf; NaN compares false
        bad_ = series, column_ = j;
        return;
      }
  }
  int bad() const { return bad_; }
  std::size_t column() const { return column_; }

 private:
  OutputRecorder& inner_;
  std::unordered_map<int, std::string>& paths_;
  int bad_ = -1;
  std::size_t column_ = 0;
};
}  // namespace

double Simulation::leadChainage() const {
  const double t = scheduler_.time();
  if (multibody_train_) return multibody_train_->car(0).chainageAt(t);
  if (vehicle_) return vehicle_->car(0).chainageAt(t);
  return 0.0;
}

OutputRecorder& Simulation::statisticsChain(OutputRecorder& results) {
  OutputRecorder* head = &results;
  if (statistics_) statistics_->bind(*head), head = statistics_.get();
  if (structure_statistics_) structure_statistics_->bind(*head), head = structure_statistics_.get();
  return *head;
}

void Simulation::declareOutputs(OutputRecorder& results) {
  DivergedRowCheck out(statisticsChain(results), series_paths_);
  time_series_ = out.declare({"time", "s", "Simulated time of each output row", {"t"}});
  for (Component* c : scheduler_.components()) c->declareOutputs(out);
  if (aero_loads_) aero_loads_->declareOutputs(out);
  if (deck_wind_) deck_wind_->outputs.declareOutputs(out);
  if (track_deck_wind_) track_deck_wind_->outputs.declareOutputs(out);
  if (fsi_) {
    std::vector<std::string> cols;
    for (std::size_t i = 0; i < vehicle_->carCount(); ++i)
      for (const char* j : {"Fx", "Fy", "Fz", "Mx", "My", "Mz"}) cols.push_back("car_" + std::to_string(i) + "_" + j);
    fsi_loads_series_ = out.declare({"fsi/fluid_loads", "N", "The fluid side's newest loads per car (N; moments N*m) about the reference point, car track frame", cols});
    fsi_handed_series_ = out.declare({"fsi/applied_loads", "N", "The loads handed to the cars for the current window (prediction or iterate; N, moments N*m)", cols});
    fsi_iterations_series_ = out.declare({"fsi/iterations", "-", "Coupling iterations of the newest window (implicit; 0 explicit) and its relative load residual", {"iterations", "residual"}});
    fsi_row_.assign(cols.size(), 0.0);
  }
}

void Simulation::recordOutputs(OutputRecorder& results) {
  if (statistics_) statistics_->beginRow(scheduler_.time(), leadChainage());
  DivergedRowCheck out(statisticsChain(results), series_paths_);
  recordRows(out);
  if (structure_statistics_) structure_statistics_->endRow(scheduler_.time());
  if (out.bad() >= 0) {
    const std::string& path = series_paths_.at(out.bad());
    throw SolverError(path.substr(0, path.find('/')), scheduler_.time(), 0,
                      "'" + path + "' (column " + std::to_string(out.column() + 1) +
                          ") is beyond 1e15 (SI) or infinite: the integration diverged (an exchange interval or step beyond its stability limit, see the "
                          "couplings' READMEs); this output row is written, the last checkpoint is from before");
  }
}

void Simulation::recordRows(OutputRecorder& out) {
  const std::array<double, 1> t{scheduler_.time()};
  out.record(time_series_, t);
  for (Component* c : scheduler_.components()) c->recordOutputs(out);
  if (aero_loads_) aero_loads_->recordOutputs(out);
  if (deck_wind_) deck_wind_->outputs.recordOutputs(out);
  if (track_deck_wind_) track_deck_wind_->outputs.recordOutputs(out);
  if (fsi_) {
    const Vector& f = fsi_->fluidLoads();
    const Vector& h = fsi_->handedLoads();
    for (std::size_t j = 0; j < fsi_row_.size(); ++j) fsi_row_[j] = f[static_cast<Index>(j)];
    out.record(fsi_loads_series_, fsi_row_);
    for (std::size_t j = 0; j < fsi_row_.size(); ++j) fsi_row_[j] = h[static_cast<Index>(j)];
    out.record(fsi_handed_series_, fsi_row_);
    const bool implicit = fsi_->config().scheme == coupling::fsi::FsiScheme::kImplicit;
    const std::array<double, 2> it{implicit ? static_cast<double>(fsi_->statistics().last_iterations) : 0.0,
                                   implicit ? fsi_->statistics().last_residual : 0.0};
    out.record(fsi_iterations_series_, it);
  }
}

std::vector<FieldMesh> Simulation::declareFields(OutputRecorder& out) {
  std::vector<FieldMesh> meshes;
  fields_.clear();
  if (!config_.output.fields) return meshes;
  const auto& wanted = config_.output.fields->meshes;
  for (const Component* c : scheduler_.components()) {
    const auto* source = dynamic_cast<const FieldSource*>(c);
    if (!source) continue;
    std::vector<FieldMesh> own = source->fieldMeshes();
    for (std::size_t i = 0; i < own.size(); ++i) {
      if (!wanted.empty() && std::find(wanted.begin(), wanted.end(), own[i].name) == wanted.end()) continue;
      const std::size_t n = own[i].pointCount();
      FieldSeries f{source, i, {}, std::vector<double>(3 * n), std::vector<double>(1 + 3 * std::min(n, kFieldBlockPoints))};
      for (std::size_t b = 0; b * kFieldBlockPoints < n; ++b) {
        const std::size_t first = b * kFieldBlockPoints, last = std::min(n, first + kFieldBlockPoints);
        std::vector<std::string> columns{"t"};
        for (std::size_t p = first; p < last; ++p)
          for (const char* axis : {"_x", "_y", "_z"}) {
            std::string name = std::to_string(p);  // (built by appending: GCC 12 warns falsely on "p" + to_string)
            name.insert(name.begin(), 'p');
            name += axis;
            columns.push_back(std::move(name));
          }
        f.series.push_back(out.declare({"fields/" + own[i].name + "/displacement_" + std::to_string(b), "m",
                                        own[i].description + ": time (first column), then the displacement of points " + std::to_string(first) + " to " +
                                            std::to_string(last - 1) + " from their reference position (fields/" + own[i].name + "/points)",
                                        columns}));
      }
      fields_.push_back(std::move(f));
      meshes.push_back(std::move(own[i]));
    }
  }
  return meshes;
}

void Simulation::recordFields(OutputRecorder& out) {
  for (FieldSeries& f : fields_) {
    f.source->fieldDisplacement(f.mesh, f.values);
    f.row[0] = scheduler_.time();
    const std::size_t n = f.values.size() / 3;
    for (std::size_t b = 0; b < f.series.size(); ++b) {
      const std::size_t first = b * kFieldBlockPoints, count = std::min(n - first, kFieldBlockPoints);
      std::copy_n(f.values.begin() + static_cast<std::ptrdiff_t>(3 * first), 3 * count, f.row.begin() + 1);
      out.record(f.series[b], std::span<const double>(f.row).first(1 + 3 * count));
    }
  }
}

IntegratorStatistics Simulation::statistics() const {
  IntegratorStatistics s;
  for (const Component* c : scheduler_.components()) s += c->statistics();
  return s;
}

}  // namespace hstsim::app
