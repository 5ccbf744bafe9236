#pragma once
// Long-run statistics of the structures, online (issue 19): per pantograph the contact force's
// statistics per tension section, per km and per line section, and per span of the viaduct the
// deck's maxima at midspan. An OutputRecorder placed between the components and the rest of the
// output chain (it passes every row on unchanged); Simulation calls endRow() after each output
// row, when the row's series are all in.
//
// Contact force (the report's `pantographs` evaluation, per bin): the pantograph's total force
// (its strips summed), low-passed as the report does — the fourth-order Butterworth at
// current_collection.lowpass, zero phase — by its exact FIR equivalent (delayed_fir.hpp), each
// filtered sample binned by the head's chainage at its own instant; per bin samples, Fm, σ
// (population, Welford's update: no cancellation of Σx² − n·mean²), Fm ± 3σ, max and min of the
// filtered force, and the share of raw samples with F ≤ 0 (loss of contact). Tension-section bins
// partition the line at the middle of each overlap (where the strip passes from one contact
// wire to the next); a single catenary is one section.
//
// Deck (the report's `bridge` evaluation, per span): the girder's vertical displacement at
// midspan (largest downward −u_z, largest upward, and when), the lateral |u_y|, the vertical
// acceleration raw and low-passed as the report does (second-order Butterworth at 30 Hz, zero
// phase, its FIR equivalent), the lateral acceleration and the bearings' vertical forces where the
// model records them (bridge/bearing_force: a bearing belongs to the span whose end it is at — of
// two bearings at one pier, the first column to the span ending there, the second to the next). A deck
// without an acceleration series (the track structure's girders) gets the acceleration from the
// displacement rows by the central second difference (u[i+1] − 2u[i] + u[i−1])/Δt², whose gain is
// 1 − (ωΔt)²/12 + …: −0.3 % at 30 Hz for 1 ms rows. Under a span window a span's statistics gather
// while it is modelled (its chainage inside the track structure's span_window); its filter starts
// afresh each time it enters.
//
// The accumulators and the filters' rings are the state a checkpoint keeps (save/load); no
// allocation per row.
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include "hstsim/core/output.hpp"
#include "hstsim/core/state_archive.hpp"
#include "subsystems/line/delayed_fir.hpp"
#include "subsystems/line/line_sections.hpp"

namespace hstsim::line {

struct StructureStatisticsSettings {
  double sample_rate = 1000;  // Hz: 1 / output.interval
  // Pantographs (series prefixes, e.g. "pantograph"); empty: no contact-force tables.
  std::vector<std::string> pantographs;
  double contact_lowpass = 20;  // Hz, current_collection.lowpass
  // Tension-section bin boundaries (n + 1 increasing chainages, m).
  std::vector<double> tension_bounds;
  double km_first = 0, km_last = 0;  // m: the km bins covered
  std::vector<LineSection> line_sections;
  // Deck: the component's series prefix ("bridge/" or "track_structure/"), empty for none, and the
  // spans' chainages (spans + 1, m).
  std::string deck;
  std::vector<double> span_bounds;
  bool span_window = false;        // the spans exist while inside <deck>span_window
  double deck_cutoff = 30;         // Hz, the report's deck-acceleration low-pass
};

class StructureStatistics final : public OutputRecorder {
 public:
  explicit StructureStatistics(StructureStatisticsSettings settings);

  void bind(OutputRecorder& inner) { inner_ = &inner; }
  int declare(const SeriesSpec& spec) override;
  void record(int series, std::span<const double> row) override;
  // After every output row at time t.
  void endRow(double t);

  void save(StateArchive& a) const;
  void load(const StateArchive& a);

  struct Table {
    SeriesSpec spec;
    std::vector<double> values;
    std::size_t rows = 0;
  };
  // statistics/contact_per_tension_section, contact_per_km, contact_per_section (if line
  // sections), per_span: rows with samples only. The pending filtered samples are drained on a
  // copy (the samples after the last held at its value).
  std::vector<Table> tables() const;

  // The filters' delays in samples (the tests' window margins).
  std::size_t contactDelay() const { return contact_fir_.delay(); }
  std::size_t deckDelay() const { return deck_fir_.delay(); }

 private:
  enum Kind : int { kForce, kPosition, kDisplacement, kLateral, kAcceleration, kLateralAcceleration, kSpanWindow, kBearing };
  struct Watch {
    int kind = 0, index = 0;
  };
  // Welford's running mean and M2 per bin, with the extremes.
  struct ContactCell {
    double samples = 0, mean = 0, m2 = 0, max = -std::numeric_limits<double>::infinity(), min = std::numeric_limits<double>::infinity();
    double raw_samples = 0, lost = 0;
  };
  static constexpr int kContactBins = 3;  // tension section, km, line section
  struct SpanCell {
    double samples = 0;
    double down = -std::numeric_limits<double>::infinity(), down_t = 0, up = -std::numeric_limits<double>::infinity(), lateral = 0;
    double acc = 0, acc_t = 0, acc_f = 0, acc_f_t = 0, acc_y = 0;
    double acc_samples = 0;
    double bearing = 0;  // largest |bearing force| of the span's own bearings
  };
  void contactSample(std::size_t pan, double t);
  void spanSample(std::size_t span, double t, bool exists);
  void filteredContact(std::size_t pan, double y, std::span<const double> tags);
  void filteredDeck(std::size_t span, double y, double t);
  ContactCell& contactCell(int kind, std::size_t bin, std::size_t pan);
  long tensionBin(double x) const;
  long kmBin(double x) const;
  long lineSectionBin(double x) const;

  StructureStatisticsSettings s_;
  OutputRecorder* inner_ = nullptr;
  std::unordered_map<int, Watch> watch_;
  SymmetricFir contact_fir_, deck_fir_;
  long km0_ = 0, km_count_ = 0;
  // Per pantograph: this row's force and chainage, its filter.
  std::vector<double> force_, position_;
  std::vector<DelayedFir> contact_filter_;
  std::vector<ContactCell> contact_[kContactBins];
  // Per span: this row's values, the last two displacements (second difference), its filter.
  std::size_t spans_ = 0;
  std::vector<double> uz_, uy_, az_, ay_;
  bool has_az_ = false, has_ay_ = false, has_uy_ = false;
  double window_[2] = {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  std::vector<double> history_;  // per span: u[i−1], u[i−2], t[i−1], rows seen in this existence
  std::vector<DelayedFir> deck_filter_;
  std::vector<SpanCell> span_cells_;
  // The moving-load deck's bearing_force columns: this row's values and each column's span.
  std::vector<double> bearing_;
  std::vector<std::size_t> bearing_begin_;  // per span + 1: its bearings' columns (contiguous, chainage order)
};

}  // namespace hstsim::line
