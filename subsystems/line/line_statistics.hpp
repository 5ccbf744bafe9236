#pragma once
// Long-run statistics computed online, between the components and the results file: an
// OutputRecorder that passes every row on (or drops the time series' rows outside the asked
// window/range) and, from the cars' own rows, keeps per car and per bin of chainage the maxima
// of the running-safety indices and the carbody accelerations. Bins: every km of the line
// (floor(s / 1000 m)) and every line section. The values are the rows the cars record (the same
// doubles: unfiltered Y/Q towards the flange, ΔQ/Q, |H|, wheel lift, |Q|, |carbody acceleration|
// lateral and vertical at the floor points), binned by the car centre's chainage. No allocation
// per row; the accumulators are the state a checkpoint keeps (save/load), so a restarted run
// writes the same tables bit for bit. Series are recognised by their leaf names under a car's
// prefix (vehicle/car_outputs.hpp): <car>/chainage, derailment_coefficient, wheel_unloading,
// wheelset_lateral_force, wheel_lift, wheel_vertical_force, carbody_acceleration.
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "hstsim/core/output.hpp"
#include "hstsim/core/state_archive.hpp"
#include "subsystems/line/line_sections.hpp"

namespace hstsim::line {

struct StatisticsSettings {
  double km_first = 0, km_last = 0;  // m: the km bins cover [floor(km_first/1000), floor(km_last/1000)] km
  double skip_until = -std::numeric_limits<double>::infinity();  // s: rows before are not counted (the start transient)
  // The time series' rows are written only while t is in [window_start, window_end] and the lead
  // car's centre in [range_from, range_to] (tables and snapshots always).
  double window_start = -std::numeric_limits<double>::infinity(), window_end = std::numeric_limits<double>::infinity();
  double range_from = -std::numeric_limits<double>::infinity(), range_to = std::numeric_limits<double>::infinity();
};

class LineStatistics final : public OutputRecorder {
 public:
  // The quantities kept per car and bin (their maxima), in the tables' column order after the
  // bin's columns and "samples".
  enum Quantity : int { kYQ, kUnloading, kH, kLift, kQ, kAccLateral, kAccVertical, kCount };
  static const std::array<const char*, kCount>& quantityNames();
  static const std::array<const char*, kCount>& quantityUnits();

  // cars: the cars' series prefixes (Car::name()), in formation order.
  LineStatistics(StatisticsSettings settings, std::vector<LineSection> sections, std::vector<std::string> cars);

  // Each call to Simulation::declareOutputs/recordOutputs passes the results file here first.
  void bind(OutputRecorder& inner) { inner_ = &inner; }
  // Before every output row: its time and the lead car's chainage (the series filter).
  void beginRow(double t, double lead_chainage);

  int declare(const SeriesSpec& spec) override;
  void record(int series, std::span<const double> row) override;

  std::size_t carCount() const { return car_names_.size(); }
  const std::vector<std::string>& carNames() const { return car_names_; }
  void save(StateArchive& a) const;
  void load(const StateArchive& a);

  // The tables: statistics/per_km (km_from, km_to, car, samples, embankment_m, viaduct_m,
  // tunnel_m, friction_scale, then the quantities) and statistics/per_section (section, from,
  // to, structure (0 embankment, 1 viaduct, 2 tunnel), car, samples, friction_scale, the
  // quantities); rows only where some car has samples, car by car within a bin.
  struct Table {
    SeriesSpec spec;
    std::vector<double> values;
    std::size_t rows = 0;
  };
  std::vector<Table> tables() const;

 private:
  struct Watch {
    int car = -1;
    int kind = -1;  // -2 chainage, else Quantity
    int stride = 1, offset = 0;  // carbody_acceleration: every 3rd column from offset
  };
  int carIndex(const std::string& prefix) const;
  double* cell(int bin_kind, std::size_t bin, int car);
  StatisticsSettings settings_;
  std::vector<LineSection> sections_;
  OutputRecorder* inner_ = nullptr;
  std::unordered_map<int, Watch> watch_;  // series id (of the inner recorder) -> what it is
  std::vector<std::string> car_names_;
  std::vector<double> car_chainage_;      // current row's chainage per car
  long km0_ = 0, km_count_ = 0;
  // [bin kind][bin][car][1 + kCount]: samples, then the maxima; sized at construction.
  std::array<std::vector<double>, 2> acc_;
  std::unordered_set<int> fields_;       // snapshot series: never dropped (their own window)
  bool keep_row_ = true, count_row_ = true;
};

}  // namespace hstsim::line
