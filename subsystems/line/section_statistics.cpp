#include "subsystems/line/section_statistics.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace hstsim::line {

namespace {
constexpr double kKm = 1000.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A span counts as modelled when its ends lie inside the span window to this (m): the window's
// ends are the same sums of span lengths as the spans' own, up to round-off.
constexpr double kSpanTolerance = 1e-6;
constexpr std::size_t kSpanWidth = 12;  // SpanCell's doubles in a checkpoint
}  // namespace

StructureStatistics::StructureStatistics(StructureStatisticsSettings settings) : s_(std::move(settings)) {
  const double fs = s_.sample_rate;
  if (!s_.pantographs.empty()) {
    contact_fir_ = SymmetricFir(signal::IirFilter::butterworthLowpass(4, s_.contact_lowpass, fs));
    const std::size_t np = s_.pantographs.size();
    force_.assign(np, 0.0), position_.assign(np, 0.0);
    contact_filter_.assign(np, DelayedFir(contact_fir_, kContactBins));
    km0_ = static_cast<long>(std::floor(s_.km_first / kKm));
    km_count_ = std::max(0L, static_cast<long>(std::floor(s_.km_last / kKm)) - km0_ + 1);
    const std::array<std::size_t, kContactBins> bins{s_.tension_bounds.size() > 1 ? s_.tension_bounds.size() - 1 : 0,
                                                     static_cast<std::size_t>(km_count_), s_.line_sections.size()};
    for (int k = 0; k < kContactBins; ++k) contact_[k].assign(bins[static_cast<std::size_t>(k)] * np, ContactCell{});
  }
  if (!s_.deck.empty() && s_.span_bounds.size() > 1) {
    // The report leaves the acceleration unfiltered when 30 Hz is beyond Nyquist (report.cpp).
    if (s_.deck_cutoff < 0.5 * fs) deck_fir_ = SymmetricFir(signal::IirFilter::butterworthLowpass(2, s_.deck_cutoff, fs));
    spans_ = s_.span_bounds.size() - 1;
    uz_.assign(spans_, 0.0), uy_.assign(spans_, 0.0), az_.assign(spans_, 0.0), ay_.assign(spans_, 0.0);
    history_.assign(4 * spans_, 0.0);
    deck_filter_.assign(spans_, DelayedFir(deck_fir_, 1));
    span_cells_.assign(spans_, SpanCell{});
  }
}

int StructureStatistics::declare(const SeriesSpec& spec) {
  const int id = inner_->declare(spec);
  for (std::size_t p = 0; p < s_.pantographs.size(); ++p) {
    if (spec.path == s_.pantographs[p] + "/contact_force") watch_[id] = {kForce, static_cast<int>(p)};
    if (spec.path == s_.pantographs[p] + "/position") watch_[id] = {kPosition, static_cast<int>(p)};
  }
  if (spans_ > 0 && spec.path.rfind(s_.deck, 0) == 0) {
    const std::string leaf = spec.path.substr(s_.deck.size());
    if (leaf == "midspan_displacement") watch_[id] = {kDisplacement, 0};
    if (leaf == "midspan_lateral_displacement") watch_[id] = {kLateral, 0}, has_uy_ = true;
    if (leaf == "midspan_acceleration") watch_[id] = {kAcceleration, 0}, has_az_ = true;
    if (leaf == "midspan_lateral_acceleration") watch_[id] = {kLateralAcceleration, 0}, has_ay_ = true;
    if (leaf == "span_window") watch_[id] = {kSpanWindow, 0};
    if (leaf == "bearing_force") {
      // Columns bearing_<b>_x_<chainage> (bridge/viaduct.cpp), in chainage order.
      bearing_.assign(spec.columns.size(), 0.0);
      std::vector<std::size_t> span_of(spec.columns.size(), spans_);
      double previous = -std::numeric_limits<double>::infinity();
      std::size_t previous_span = spans_;
      for (std::size_t c = 0; c < spec.columns.size(); ++c) {
        const std::size_t at = spec.columns[c].rfind("_x_");
        if (at == std::string::npos) continue;
        const double x = std::stod(spec.columns[c].substr(at + 3));
        // Chainages are printed to 0.01 m: a bearing within 0.01 m of a span end is at it.
        std::size_t span = spans_;
        for (std::size_t k = 0; k < spans_ && span == spans_; ++k)
          if (x >= s_.span_bounds[k] - 0.01 && x <= s_.span_bounds[k + 1] + 0.01) span = k;
        if (span + 1 < spans_ && std::abs(x - s_.span_bounds[span + 1]) <= 0.01 && std::abs(x - previous) <= 0.01 && previous_span == span) ++span;
        span_of[c] = span, previous = x, previous_span = span;
      }
      // Each span's columns [begin[s], begin[s + 1]): the columns are in chainage order, so a
      // span's bearings are contiguous.
      bearing_begin_.assign(spans_ + 1, spec.columns.size());
      for (std::size_t c = spec.columns.size(); c-- > 0;)
        if (span_of[c] < spans_) bearing_begin_[span_of[c]] = c;
      for (std::size_t k = spans_; k-- > 0;) bearing_begin_[k] = std::min(bearing_begin_[k], bearing_begin_[k + 1]);
      watch_[id] = {kBearing, 0};
    }
  }
  return id;
}

void StructureStatistics::record(int series, std::span<const double> row) {
  inner_->record(series, row);
  const auto it = watch_.find(series);
  if (it == watch_.end()) return;
  const Watch& w = it->second;
  const auto p = static_cast<std::size_t>(w.index);
  auto copy = [&](std::vector<double>& to) { std::copy_n(row.begin(), std::min(row.size(), to.size()), to.begin()); };
  switch (w.kind) {
    case kForce: {
      double f = 0;
      for (double v : row) f += v;
      force_[p] = f;
      break;
    }
    case kPosition: position_[p] = row[0]; break;
    case kDisplacement: copy(uz_); break;
    case kLateral: copy(uy_); break;
    case kAcceleration: copy(az_); break;
    case kLateralAcceleration: copy(ay_); break;
    case kSpanWindow: window_[0] = row[0], window_[1] = row[1]; break;
    case kBearing: copy(bearing_); break;
    default: break;
  }
}

long StructureStatistics::tensionBin(double x) const {
  const auto& b = s_.tension_bounds;
  if (b.size() < 2 || x < b.front() || x >= b.back()) return -1;
  return static_cast<long>(std::upper_bound(b.begin(), b.end(), x) - b.begin()) - 1;
}

long StructureStatistics::kmBin(double x) const {
  const long k = static_cast<long>(std::floor(x / kKm)) - km0_;
  return k >= 0 && k < km_count_ ? k : -1;
}

long StructureStatistics::lineSectionBin(double x) const {
  const auto& ls = s_.line_sections;
  if (ls.empty() || x < ls.front().from || x >= ls.back().to) return -1;
  return static_cast<long>(&sectionAt(ls, x) - ls.data());
}

StructureStatistics::ContactCell& StructureStatistics::contactCell(int kind, std::size_t bin, std::size_t pan) {
  return contact_[kind][bin * s_.pantographs.size() + pan];
}

void StructureStatistics::filteredContact(std::size_t pan, double y, std::span<const double> tags) {
  for (int k = 0; k < kContactBins; ++k) {
    if (tags[static_cast<std::size_t>(k)] < 0) continue;
    ContactCell& c = contactCell(k, static_cast<std::size_t>(tags[static_cast<std::size_t>(k)]), pan);
    c.samples += 1;
    const double d = y - c.mean;
    c.mean += d / c.samples;
    c.m2 += d * (y - c.mean);
    c.max = std::max(c.max, y), c.min = std::min(c.min, y);
  }
}

void StructureStatistics::contactSample(std::size_t p, double) {
  const double x = position_[p], f = force_[p];
  const std::array<double, kContactBins> tags{static_cast<double>(tensionBin(x)), static_cast<double>(kmBin(x)), static_cast<double>(lineSectionBin(x))};
  for (int k = 0; k < kContactBins; ++k) {
    if (tags[static_cast<std::size_t>(k)] < 0) continue;
    ContactCell& c = contactCell(k, static_cast<std::size_t>(tags[static_cast<std::size_t>(k)]), p);
    c.raw_samples += 1;
    c.lost += f <= 0.0 ? 1.0 : 0.0;  // as signal::evaluateContactForce: raw samples with F <= 0
  }
  DelayedFir& fir = contact_filter_[p];
  if (fir.push(f, tags)) filteredContact(p, fir.y(), fir.tags());
}

void StructureStatistics::filteredDeck(std::size_t s, double y, double t) {
  SpanCell& c = span_cells_[s];
  if (std::abs(y) > c.acc_f) c.acc_f = std::abs(y), c.acc_f_t = t;
}

void StructureStatistics::spanSample(std::size_t s, double t, bool exists) {
  double* h = history_.data() + 4 * s;  // u[i-1], u[i-2], t[i-1], rows in this existence
  DelayedFir& fir = deck_filter_[s];
  if (!exists) {
    // The span left the window (or is not in it yet): the pending filtered samples come out
    // with the last acceleration held, and its next entry starts afresh.
    while (fir.drain()) filteredDeck(s, fir.y(), fir.tags()[0]);
    h[3] = 0;
    return;
  }
  SpanCell& c = span_cells_[s];
  const double u = uz_[s];
  c.samples += 1;
  if (-u > c.down) c.down = -u, c.down_t = t;
  c.up = std::max(c.up, u);
  if (has_uy_) c.lateral = std::max(c.lateral, std::abs(uy_[s]));
  if (has_ay_) c.acc_y = std::max(c.acc_y, std::abs(ay_[s]));
  if (!bearing_.empty())
    for (std::size_t b = bearing_begin_[s]; b < bearing_begin_[s + 1]; ++b) c.bearing = std::max(c.bearing, std::abs(bearing_[b]));
  double a = kNaN, ta = t;
  if (has_az_) {
    a = az_[s];
  } else if (h[3] >= 2) {
    // The central second difference: the acceleration at the previous row.
    const double dt = 1.0 / s_.sample_rate;
    a = (u - 2.0 * h[0] + h[1]) / (dt * dt), ta = h[2];
  }
  h[1] = h[0], h[0] = u, h[2] = t, h[3] += 1;
  if (std::isnan(a)) return;
  c.acc_samples += 1;
  if (std::abs(a) > c.acc) c.acc = std::abs(a), c.acc_t = ta;
  const double tag[1] = {ta};
  if (fir.push(a, tag)) filteredDeck(s, fir.y(), fir.tags()[0]);
}

void StructureStatistics::endRow(double t) {
  for (std::size_t p = 0; p < s_.pantographs.size(); ++p) contactSample(p, t);
  for (std::size_t s = 0; s < spans_; ++s) {
    const bool exists = !s_.span_window ||
                        (s_.span_bounds[s] >= window_[0] - kSpanTolerance && s_.span_bounds[s + 1] <= window_[1] + kSpanTolerance);
    spanSample(s, t, exists);
  }
}

void StructureStatistics::save(StateArchive& a) const {
  const std::string k = "structure_statistics/";
  for (int b = 0; b < kContactBins; ++b) {
    std::vector<double> v;
    v.reserve(contact_[b].size() * 7);
    for (const ContactCell& c : contact_[b]) v.insert(v.end(), {c.samples, c.mean, c.m2, c.max, c.min, c.raw_samples, c.lost});
    a.putReals(k + "contact_" + std::to_string(b), v);
  }
  for (std::size_t p = 0; p < contact_filter_.size(); ++p) contact_filter_[p].save(a, k + "contact_filter_" + std::to_string(p));
  if (spans_ > 0) {
    std::vector<double> v;
    for (const SpanCell& c : span_cells_) v.insert(v.end(), {c.samples, c.down, c.down_t, c.up, c.lateral, c.acc, c.acc_t, c.acc_f, c.acc_f_t, c.acc_y, c.acc_samples, c.bearing});
    a.putReals(k + "spans", v);
    a.putReals(k + "span_history", history_);
    a.putReals(k + "span_window", std::span<const double>(window_, 2));
    // Only the spans modelled now carry a filter state (a line's viaducts have many more).
    for (std::size_t s = 0; s < spans_; ++s)
      if (!deck_filter_[s].empty()) deck_filter_[s].save(a, k + "deck_filter_" + std::to_string(s));
  }
}

void StructureStatistics::load(const StateArchive& a) {
  const std::string k = "structure_statistics/";
  for (int b = 0; b < kContactBins; ++b) {
    const std::vector<double>& v = a.reals(k + "contact_" + std::to_string(b), static_cast<std::int64_t>(contact_[b].size() * 7));
    for (std::size_t i = 0; i < contact_[b].size(); ++i) {
      const double* c = v.data() + 7 * i;
      contact_[b][i] = ContactCell{c[0], c[1], c[2], c[3], c[4], c[5], c[6]};
    }
  }
  for (std::size_t p = 0; p < contact_filter_.size(); ++p) contact_filter_[p].load(a, k + "contact_filter_" + std::to_string(p));
  if (spans_ > 0) {
    const std::vector<double>& v = a.reals(k + "spans", static_cast<std::int64_t>(spans_ * kSpanWidth));
    for (std::size_t s = 0; s < spans_; ++s) {
      const double* c = v.data() + kSpanWidth * s;
      span_cells_[s] = SpanCell{c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8], c[9], c[10], c[11]};
    }
    history_ = a.reals(k + "span_history", static_cast<std::int64_t>(history_.size()));
    const std::vector<double>& w = a.reals(k + "span_window", 2);
    window_[0] = w[0], window_[1] = w[1];
    for (std::size_t s = 0; s < spans_; ++s) {
      const std::string key = k + "deck_filter_" + std::to_string(s);
      if (a.has(key + "/x")) deck_filter_[s].load(a, key);
      else deck_filter_[s].reset();
    }
  }
}

std::vector<StructureStatistics::Table> StructureStatistics::tables() const {
  // The pending samples drained on a copy: the run may go on (tables are also read mid-run).
  StructureStatistics c(*this);
  for (std::size_t p = 0; p < c.contact_filter_.size(); ++p) {
    DelayedFir& f = c.contact_filter_[p];
    while (f.drain()) c.filteredContact(p, f.y(), f.tags());
  }
  for (std::size_t s = 0; s < c.spans_; ++s) {
    DelayedFir& f = c.deck_filter_[s];
    while (f.drain()) c.filteredDeck(s, f.y(), f.tags()[0]);
  }
  std::vector<Table> out;
  const std::size_t np = s_.pantographs.size();
  std::string pans;
  for (std::size_t p = 0; p < np; ++p) pans += (p ? ", " : "") + std::to_string(p) + " = " + s_.pantographs[p];
  const char* what[kContactBins] = {"tension_section", "km", "section"};
  const char* paths[kContactBins] = {"statistics/contact_per_tension_section", "statistics/contact_per_km", "statistics/contact_per_section"};
  for (int b = 0; b < kContactBins; ++b) {
    if (np == 0 || c.contact_[b].empty()) continue;
    Table t;
    t.spec.path = paths[b];
    t.spec.unit = "chainages m, forces N, loss_of_contact_pct %, samples -";
    t.spec.description = std::string("Contact force per ") + (b == 0 ? "tension section (bins from the first support to the middle of each overlap to the last support)" : b == 1 ? "km of line" : "line section") +
                         " and pantograph, binned by the head's chainage: the total force low-passed as `hstsim report` does (Butterworth, order 4, " +
                         std::to_string(s_.contact_lowpass) + " Hz, zero phase; online by its FIR equivalent), its samples, mean Fm, population sigma, Fm +/- 3 sigma, max, min; the share of raw samples with F <= 0. Pantographs: " + pans;
    t.spec.columns = {what[b], "from", "to", "pantograph", "samples", "mean", "std", "stat_max", "stat_min", "max", "min", "loss_of_contact_pct"};
    const std::size_t bins = c.contact_[b].size() / np;
    for (std::size_t k = 0; k < bins; ++k)
      for (std::size_t p = 0; p < np; ++p) {
        const ContactCell& e = c.contact_[b][k * np + p];
        if (e.samples == 0) continue;
        double from = 0, to = 0, label = static_cast<double>(k + 1);
        if (b == 0) from = s_.tension_bounds[k], to = s_.tension_bounds[k + 1];
        if (b == 1) from = kKm * static_cast<double>(km0_ + static_cast<long>(k)), to = from + kKm, label = from / kKm;
        if (b == 2) from = s_.line_sections[k].from, to = s_.line_sections[k].to;
        const double sd = std::sqrt(e.m2 / e.samples);
        t.values.insert(t.values.end(), {label, from, to, static_cast<double>(p), e.samples, e.mean, sd, e.mean + 3.0 * sd, e.mean - 3.0 * sd, e.max, e.min,
                                         e.raw_samples > 0 ? 100.0 * e.lost / e.raw_samples : 0.0});
        ++t.rows;
      }
    out.push_back(std::move(t));
  }
  if (spans_ > 0) {
    Table t;
    t.spec.path = "statistics/per_span";
    t.spec.unit = "chainages m, displacements m, accelerations m/s^2, bearing forces N, times s, samples -";
    t.spec.description = "Deck at each span's midspan (" + s_.deck +
                         "), over the output rows while the span is modelled: largest downward displacement -u_z and its time, largest upward u_z, largest "
                         "|u_y|, largest |vertical acceleration| raw and low-passed as `hstsim report` does (Butterworth, order 2, 30 Hz, zero phase; online by "
                         "its FIR equivalent) with their times, largest |lateral acceleration|, largest |vertical bearing force| of the span's own bearings (dynamic part; NaN: not recorded). " +
                         std::string(has_az_ ? "Acceleration as recorded." : "Acceleration from the displacement rows by the central second difference.");
    t.spec.columns = {"span", "from", "to", "samples", "deflection_max", "deflection_time", "uplift_max", "lateral_max",
                      "acc_max", "acc_time", "acc_filtered_max", "acc_filtered_time", "lateral_acc_max", "bearing_force_max"};
    for (std::size_t s = 0; s < spans_; ++s) {
      const SpanCell& e = c.span_cells_[s];
      if (e.samples == 0) continue;
      t.values.insert(t.values.end(), {static_cast<double>(s + 1), s_.span_bounds[s], s_.span_bounds[s + 1], e.samples, e.down, e.down_t, e.up,
                                       has_uy_ ? e.lateral : kNaN, e.acc, e.acc_t, e.acc_f, e.acc_f_t, has_ay_ ? e.acc_y : kNaN, bearing_.empty() ? kNaN : e.bearing});
      ++t.rows;
    }
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace hstsim::line
