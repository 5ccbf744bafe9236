#include "subsystems/line/line_statistics.hpp"

#include <algorithm>
#include <cmath>

namespace hstsim::line {

namespace {
constexpr double kKm = 1000.0;
constexpr int kWidth = 1 + LineStatistics::kCount;  // samples, then the maxima
constexpr double kNone = -std::numeric_limits<double>::infinity();
}  // namespace

const std::array<const char*, LineStatistics::kCount>& LineStatistics::quantityNames() {
  static const std::array<const char*, kCount> n{"yq_max", "unloading_max", "h_max", "lift_max", "q_max", "carbody_lateral_acc_max", "carbody_vertical_acc_max"};
  return n;
}
const std::array<const char*, LineStatistics::kCount>& LineStatistics::quantityUnits() {
  static const std::array<const char*, kCount> u{"-", "-", "N", "m", "N", "m/s^2", "m/s^2"};
  return u;
}

LineStatistics::LineStatistics(StatisticsSettings settings, std::vector<LineSection> sections, std::vector<std::string> cars)
    : settings_(settings), sections_(std::move(sections)), car_names_(std::move(cars)), car_chainage_(car_names_.size(), 0.0) {
  km0_ = static_cast<long>(std::floor(settings_.km_first / kKm));
  km_count_ = std::max(0L, static_cast<long>(std::floor(settings_.km_last / kKm)) - km0_ + 1);
  const std::size_t nc = car_names_.size();
  acc_[0].assign(static_cast<std::size_t>(km_count_) * nc * kWidth, kNone);
  acc_[1].assign(sections_.size() * nc * kWidth, kNone);
  for (auto& a : acc_)
    for (std::size_t i = 0; i < a.size(); i += kWidth) a[i] = 0.0;
}

int LineStatistics::carIndex(const std::string& prefix) const {
  const auto it = std::find(car_names_.begin(), car_names_.end(), prefix);
  return it == car_names_.end() ? -1 : static_cast<int>(it - car_names_.begin());
}

double* LineStatistics::cell(int kind, std::size_t bin, int car) {
  return acc_[static_cast<std::size_t>(kind)].data() + (bin * car_names_.size() + static_cast<std::size_t>(car)) * kWidth;
}

int LineStatistics::declare(const SeriesSpec& spec) {
  const int id = inner_->declare(spec);
  if (spec.path.rfind("fields/", 0) == 0) fields_.insert(id);
  const std::size_t slash = spec.path.rfind('/');
  if (slash == std::string::npos) return id;
  const std::string prefix = spec.path.substr(0, slash), leaf = spec.path.substr(slash + 1);
  static const std::array<std::pair<const char*, int>, 7> kinds{{{"chainage", -2},
                                                                 {"derailment_coefficient", kYQ},
                                                                 {"wheel_unloading", kUnloading},
                                                                 {"wheelset_lateral_force", kH},
                                                                 {"wheel_lift", kLift},
                                                                 {"wheel_vertical_force", kQ},
                                                                 {"carbody_acceleration", kAccLateral}}};
  for (const auto& [name, kind] : kinds) {
    if (leaf != name) continue;
    const int car = carIndex(prefix);
    if (car < 0) return id;
    if (kind == kAccLateral) {
      // Columns x, y, z per floor point: lateral from column 1, vertical from column 2.
      watch_[id] = Watch{car, kAccLateral, 3, 1};
    } else {
      watch_[id] = Watch{car, kind, 1, 0};
    }
  }
  return id;
}

void LineStatistics::beginRow(double t, double lead) {
  keep_row_ = t >= settings_.window_start && t <= settings_.window_end && lead >= settings_.range_from && lead <= settings_.range_to;
  count_row_ = t >= settings_.skip_until;
}

void LineStatistics::record(int series, std::span<const double> row) {
  const auto it = watch_.find(series);
  if (it != watch_.end() && count_row_) {
    const Watch& w = it->second;
    if (w.kind == -2) {
      car_chainage_[static_cast<std::size_t>(w.car)] = row[0];
      const double s = row[0];
      // The row's samples are counted once, at the chainage (the car's first series).
      const long km = static_cast<long>(std::floor(s / kKm)) - km0_;
      if (km >= 0 && km < km_count_) cell(0, static_cast<std::size_t>(km), w.car)[0] += 1.0;
      if (!sections_.empty() && s >= sections_.front().from && s < sections_.back().to) {
        const std::size_t k = static_cast<std::size_t>(&sectionAt(sections_, s) - sections_.data());
        cell(1, k, w.car)[0] += 1.0;
      }
    } else {
      const double s = car_chainage_[static_cast<std::size_t>(w.car)];
      auto update = [&](double* c) {
        auto fold = [&](int q, int offset, int stride, bool absolute) {
          double m = c[1 + q];
          for (std::size_t j = static_cast<std::size_t>(offset); j < row.size(); j += static_cast<std::size_t>(stride))
            m = std::max(m, absolute ? std::abs(row[j]) : row[j]);
          c[1 + q] = m;
        };
        switch (w.kind) {
          case kYQ: fold(kYQ, 0, 1, false); break;
          case kUnloading: fold(kUnloading, 0, 1, false); break;
          case kH: fold(kH, 0, 1, true); break;
          case kLift: fold(kLift, 0, 1, false); break;
          case kQ: fold(kQ, 0, 1, true); break;
          case kAccLateral:
            fold(kAccLateral, 1, 3, true);
            fold(kAccVertical, 2, 3, true);
            break;
          default: break;
        }
      };
      const long km = static_cast<long>(std::floor(s / kKm)) - km0_;
      if (km >= 0 && km < km_count_) update(cell(0, static_cast<std::size_t>(km), w.car));
      if (!sections_.empty() && s >= sections_.front().from && s < sections_.back().to)
        update(cell(1, static_cast<std::size_t>(&sectionAt(sections_, s) - sections_.data()), w.car));
    }
  }
  if (keep_row_) {
    inner_->record(series, row);
    return;
  }
  // Outside the asked window/range only the snapshots (fields/, their own window) pass.
  if (fields_.count(series)) inner_->record(series, row);
}

void LineStatistics::save(StateArchive& a) const {
  a.putReals("line_statistics/per_km", acc_[0]);
  a.putReals("line_statistics/per_section", acc_[1]);
}

void LineStatistics::load(const StateArchive& a) {
  acc_[0] = a.reals("line_statistics/per_km", static_cast<std::int64_t>(acc_[0].size()));
  acc_[1] = a.reals("line_statistics/per_section", static_cast<std::int64_t>(acc_[1].size()));
}

std::vector<LineStatistics::Table> LineStatistics::tables() const {
  std::vector<Table> out;
  const std::size_t nc = car_names_.size();
  if (nc == 0) return out;
  const auto& qn = quantityNames();
  std::string units = "samples -, lengths m";
  for (int q = 0; q < kCount; ++q) units += std::string(", ") + qn[static_cast<std::size_t>(q)] + " " + quantityUnits()[static_cast<std::size_t>(q)];
  std::string cars;
  for (std::size_t c = 0; c < nc; ++c) cars += (c ? ", " : "") + std::to_string(c) + " = " + car_names_[c];
  {
    Table t;
    t.spec.path = "statistics/per_km";
    t.spec.unit = units;
    t.spec.description = "Per km of line and per car (binned by the car centre's chainage): output rows counted, metres of each structure in the km, the lowest "
                         "friction scale in it, and the maxima over the rows of Y/Q towards the flange, dQ/Q, |H|, wheel lift, |Q| (over the car's wheels / "
                         "wheelsets, unfiltered as recorded) and |carbody acceleration| lateral and vertical (over its floor points). Cars: " + cars;
    t.spec.columns = {"km_from", "km_to", "car", "samples", "embankment_m", "viaduct_m", "tunnel_m", "friction_scale"};
    for (const char* q : qn) t.spec.columns.push_back(q);
    for (long k = 0; k < km_count_; ++k)
      for (std::size_t c = 0; c < nc; ++c) {
        const double* v = acc_[0].data() + (static_cast<std::size_t>(k) * nc + c) * kWidth;
        if (v[0] == 0.0) continue;
        const double from = kKm * static_cast<double>(km0_ + k), to = from + kKm;
        const std::array<double, 3> m = sections_.empty() ? std::array<double, 3>{0, 0, 0} : structureLengths(sections_, from, to);
        double friction = 1.0;
        for (const LineSection& s : sections_)
          if (s.to > from && s.from < to) friction = std::min(friction, s.friction_scale);
        t.values.insert(t.values.end(), {from, to, static_cast<double>(c), v[0], m[0], m[1], m[2], friction});
        t.values.insert(t.values.end(), v + 1, v + kWidth);
        ++t.rows;
      }
    out.push_back(std::move(t));
  }
  if (!sections_.empty()) {
    Table t;
    t.spec.path = "statistics/per_section";
    t.spec.unit = units;
    t.spec.description = "Per line section and per car, as statistics/per_km; structure 0 embankment, 1 viaduct, 2 tunnel. Cars: " + cars;
    t.spec.columns = {"section", "from", "to", "structure", "car", "samples", "friction_scale"};
    for (const char* q : qn) t.spec.columns.push_back(q);
    for (std::size_t k = 0; k < sections_.size(); ++k)
      for (std::size_t c = 0; c < nc; ++c) {
        const double* v = acc_[1].data() + (k * nc + c) * kWidth;
        if (v[0] == 0.0) continue;
        const LineSection& s = sections_[k];
        t.values.insert(t.values.end(), {static_cast<double>(k + 1), s.from, s.to, static_cast<double>(static_cast<int>(s.structure)), static_cast<double>(c), v[0],
                                         s.friction_scale});
        t.values.insert(t.values.end(), v + 1, v + kWidth);
        ++t.rows;
      }
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace hstsim::line
