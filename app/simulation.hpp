#pragma once
// The assembled co-simulation of one case: components, couplings and the scheduler, built
// from a validated CaseConfig. The only place that wires subsystems together.
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "app/case_config.hpp"
#include "coupling/aero_car/aero_loads_on_cars.hpp"
#include "coupling/aero_deck/deck_wind_loads.hpp"
#include "coupling/aero_deck/track_deck_wind.hpp"
#include "coupling/catenary_deck/masts_on_deck.hpp"
#include "coupling/fsi/cars_interface.hpp"
#include "coupling/fsi/fsi_coupling.hpp"
#include "coupling/moving_load/axle_loads_on_deck.hpp"
#include "coupling/moving_load/sprung_masses_on_deck.hpp"
#include "coupling/pantograph_car/pantograph_on_car.hpp"
#include "coupling/pantograph_catenary/catenary_line.hpp"
#include "coupling/pantograph_catenary/pantograph_contact.hpp"
#include "coupling/track/track_assembly.hpp"
#include "coupling/traction_power/train_on_supply.hpp"
#include "hstsim/core/cosim.hpp"
#include "hstsim/core/field_output.hpp"
#include "subsystems/bridge/viaduct.hpp"
#include "subsystems/catenary/catenary.hpp"
#include "subsystems/line/line_statistics.hpp"
#include "subsystems/line/section_statistics.hpp"
#include "subsystems/moving_loads/moving_load_train.hpp"
#include "subsystems/moving_loads/moving_sprung_masses.hpp"
#include "subsystems/pantograph/pantograph.hpp"
#include "subsystems/power_supply/power_supply_component.hpp"
#include "subsystems/train/longitudinal_train_component.hpp"
#include "subsystems/train/multibody_train.hpp"
#include "subsystems/vehicle/vehicle.hpp"
#include "subsystems/wind/wind_field.hpp"

namespace hstsim::app {

class Simulation {
 public:
  Simulation(const CaseConfig& config, int threads);
  // Joins the scheduler's worker first: the components it advances go before the scheduler does.
  ~Simulation();

  Scheduler& scheduler() { return scheduler_; }
  const Scheduler& scheduler() const { return scheduler_; }
  // A fresh start at the case's start time: Scheduler::initialize, then the track's static
  // preload (track.static_preload). A restart calls scheduler().initialize() and restore().
  void initialize();
  const CaseConfig& config() const { return config_; }
  // Present when the case has them (nullptr otherwise).
  const bridge::Viaduct* bridge() const { return bridge_.get(); }
  // The catenary (the first tension section of a sectioned line).
  const catenary::Catenary* catenary() const { return catenaries_.empty() ? nullptr : catenaries_.front().get(); }
  std::size_t tensionSectionCount() const { return section_window_ ? section_window_->sectionCount() : catenaries_.size(); }
  const catenary::SectionWindow* sectionWindow() const { return section_window_.get(); }
  const std::vector<std::unique_ptr<pantograph::Pantograph>>& pantographs() const { return pantographs_; }
  const coupling::fsi::FluidStructureCoupling* fsiCoupling() const { return fsi_.get(); }
  const vehicle::Vehicle* vehicle() const { return vehicle_.get(); }
  const train::MultibodyTrain* multibodyTrain() const { return multibody_train_.get(); }
  const coupling::TrackAssembly* track() const { return track_.get(); }
  const coupling::PantographsOnCars* pantographBase() const { return pantograph_base_.get(); }
  const coupling::AerodynamicLoadsOnCars* aerodynamicLoads() const { return aero_loads_.get(); }
  const power_supply::TractionPowerSupply* powerSupply() const { return power_supply_.get(); }
  // The track irregularity the cars run on (generated from line.irregularity), or nullptr.
  const line::TrackIrregularity* irregularity() const { return irregularity_.get(); }
  // The per-km / per-section statistics of the cars (subsystems/line/line_statistics.hpp), or
  // nullptr without cars; its accumulators go into every checkpoint (saveStatistics/loadStatistics).
  const line::LineStatistics* lineStatistics() const { return statistics_.get(); }
  // The contact force per tension section / km / line section and the deck's maxima per span
  // (subsystems/line/section_statistics.hpp), or nullptr without a catenary or a deck.
  const line::StructureStatistics* structureStatistics() const { return structure_statistics_.get(); }
  void saveStatistics(StateArchive& a) const {
    if (statistics_) statistics_->save(a);
    if (structure_statistics_) structure_statistics_->save(a);
  }
  void loadStatistics(const StateArchive& a) {
    if (statistics_) statistics_->load(a);
    if (structure_statistics_) structure_statistics_->load(a);
  }
  // The case's wind field (from wind:), or nullptr.
  const wind::WindField* windField() const { return wind_.get(); }

  // The time series (a "time" column first), then every component's outputs.
  void declareOutputs(OutputRecorder& out);
  // Every component's row at this instant; a row with a value beyond 1e15 or infinite (a diverged
  // integration) is written and then fails the run with a SolverError naming its series.
  void recordOutputs(OutputRecorder& out);
  IntegratorStatistics statistics() const;
  // Snapshots (output.fields): declares the series of every recorded mesh,
  // fields/<mesh>/displacement_<b> (columns t, then x, y, z of the points of block b: points
  // b·1000 … b·1000 + 999), and returns the meshes (the runner writes their
  // reference points and cells as tables); recordFields appends one row per mesh.
  std::vector<FieldMesh> declareFields(OutputRecorder& out);
  void recordFields(OutputRecorder& out);

 private:
  // One mesh's snapshot series: blocks of at most kFieldBlockPoints points each (an HDF5
  // attribute — the column names — holds at most 64 KiB).
  static constexpr std::size_t kFieldBlockPoints = 1000;
  struct FieldSeries {
    const FieldSource* source;
    std::size_t mesh;
    std::vector<int> series;         // one per block
    std::vector<double> values;      // 3 per point (sized once)
    std::vector<double> row;         // t, then one block's values (sized once)
  };
  std::vector<FieldSeries> fields_;
  CaseConfig config_;
  std::unique_ptr<moving_loads::MovingLoadTrain> train_;
  std::unique_ptr<bridge::Viaduct> bridge_;
  std::unique_ptr<coupling::AxleLoadsOnDeck> axle_loads_;
  std::unique_ptr<moving_loads::MovingSprungMasses> deck_masses_;      // sprung_masses on the bare deck (no track)
  std::unique_ptr<coupling::SprungMassesOnDeck> deck_masses_contact_;
  // The track window (rails, slabs + foundation) and its loads.
  std::unique_ptr<coupling::TrackAssembly> track_;
  std::vector<std::unique_ptr<pantograph::Pantograph>> pantographs_;
  std::unique_ptr<wind::WindField> wind_;  // the case's wind, built once (before every subsystem that samples it)
  // One component, "catenary", or one per tension section, "catenary_1", "catenary_2", ...
  std::vector<std::unique_ptr<catenary::Catenary>> catenaries_;
  std::unique_ptr<catenary::SectionWindow> section_window_;  // catenary.window.sliding (then catenaries_ is empty)
  std::unique_ptr<coupling::PantographCatenaryContact> contact_;
  coupling::MastsAssembly masts_;  // the catenary's masts on the deck or the ground (issue 15)
  std::unique_ptr<coupling::PantographsOnCars> pantograph_base_;  // pantographs on car roofs
  std::unique_ptr<train::LongitudinalTrain> longitudinal_train_;
  std::unique_ptr<power_supply::TractionPowerSupply> power_supply_;  // the traction network (issue 17)
  std::unique_ptr<coupling::TrainOnPowerSupply> train_supply_;       // the longitudinal (or else the multibody) train's drives on it
  std::unique_ptr<line::Alignment> alignment_;
  std::unique_ptr<line::TrackIrregularity> irregularity_;
  std::unique_ptr<line::LineStatistics> statistics_;
  std::unique_ptr<line::StructureStatistics> structure_statistics_;
  // The recorder the components' rows go to first: the structures' statistics, the cars' (which
  // may drop rows outside the asked series window), the results.
  OutputRecorder& statisticsChain(OutputRecorder& results);
  std::unique_ptr<line::FrictionZones> friction_zones_;  // the line's adhesion zones under the cars' wheelsets
  double leadChainage() const;
  std::unique_ptr<wheel_rail::TableVehicleContact> wheel_rail_;
  std::unique_ptr<vehicle::Vehicle> vehicle_;
  // Fluid-structure co-simulation of the vehicle's cars (fsi section; coupling/fsi).
  std::unique_ptr<coupling::fsi::AerodynamicSolver> fluid_;
  std::unique_ptr<coupling::fsi::CarsAeroInterface> cars_aero_;
  std::unique_ptr<coupling::fsi::FluidStructureCoupling> fsi_;
  int fsi_loads_series_ = -1, fsi_handed_series_ = -1, fsi_iterations_series_ = -1;
  std::vector<double> fsi_row_;
  std::unique_ptr<train::MultibodyTrain> multibody_train_;
  std::vector<std::unique_ptr<coupling::AeroCoefficientTable>> aero_tables_;  // head, middle, tail (as given)
  std::unique_ptr<coupling::AerodynamicLoadsOnCars> aero_loads_;
  std::unique_ptr<coupling::DeckWind> deck_wind_;  // wind on the viaduct's deck (bridge.wind)
  std::unique_ptr<coupling::TrackDeckWind> track_deck_wind_;  // the same on the track's girders
  Scheduler scheduler_;
  int time_series_ = -1;
  std::unordered_map<int, std::string> series_paths_;  // series id -> path, for the diverged-run check
  void recordRows(OutputRecorder& out);
};

}  // namespace hstsim::app
