#include "subsystems/line/line_sections.hpp"

#include <algorithm>
#include <cmath>

#include "hstsim/core/error.hpp"

namespace hstsim::line {

namespace {
constexpr double kPiLine = 3.14159265358979323846;
}  // namespace

const char* structureName(Structure s) {
  switch (s) {
    case Structure::kEmbankment: return "embankment";
    case Structure::kViaduct: return "viaduct";
    case Structure::kTunnel: return "tunnel";
  }
  return "?";
}

double SpeedProfile::at(double s) const {
  if (chainage.empty()) return 0.0;
  if (s <= chainage.front()) return speed.front();
  if (s >= chainage.back()) return speed.back();
  const auto it = std::upper_bound(chainage.begin(), chainage.end(), s);
  const std::size_t i = static_cast<std::size_t>(it - chainage.begin());
  const double u = (s - chainage[i - 1]) / (chainage[i] - chainage[i - 1]);
  return speed[i - 1] + u * (speed[i] - speed[i - 1]);
}

bool SpeedProfile::constantOver(double s0, double s1) const {
  const double v = at(s0);
  auto same = [&](double x) { return std::abs(x - v) <= 1e-9 * v; };
  if (!same(at(s1))) return false;
  for (std::size_t i = 0; i < chainage.size(); ++i)
    if (chainage[i] > s0 && chainage[i] < s1 && !same(speed[i])) return false;
  return true;
}

bool SpeedProfile::uniform() const {
  for (double v : speed)
    if (std::abs(v - speed.front()) > 1e-9 * speed.front()) return false;
  return true;
}

double SpeedProfile::lowestOver(double s0, double s1) const {
  double v = std::min(at(s0), at(s1));
  for (std::size_t i = 0; i < chainage.size(); ++i)
    if (chainage[i] > s0 && chainage[i] < s1) v = std::min(v, speed[i]);
  return v;
}

double SpeedProfile::brakingCurve(double s, double b) const {
  double best = at(s) * at(s);  // s' = s
  // The pieces ahead of s: [x_i, x_{i+1}] clipped to s' >= s; beyond the last point V is
  // constant and the curve only grows. A piece starting where 2 b (s' - s) >= best cannot
  // lower the minimum (the curve there is at least sqrt(2 b (s' - s))).
  // Stationary point of (V_i + k (s' - x_i))^2 + 2 b (s' - s) on piece i: V(s') = -b / k,
  // inside the piece (and ahead of s) only where the profile falls faster than the curve (k < 0).
  auto stationary = [&](std::size_t i) {
    const double k = (speed[i + 1] - speed[i]) / (chainage[i + 1] - chainage[i]);
    if (!(k < 0.0)) return;
    const double xs = chainage[i] + (-b / k - speed[i]) / k;
    if (xs > std::max(s, chainage[i]) && xs < chainage[i + 1]) best = std::min(best, (b / k) * (b / k) + 2.0 * b * (xs - s));
  };
  const auto it = std::upper_bound(chainage.begin(), chainage.end(), s);
  const std::size_t first = static_cast<std::size_t>(it - chainage.begin());
  if (first > 0 && first < chainage.size()) stationary(first - 1);  // the piece s lies on
  for (std::size_t i = first; i < chainage.size(); ++i) {
    const double x = chainage[i];
    if (2.0 * b * (x - s) >= best) break;
    best = std::min(best, speed[i] * speed[i] + 2.0 * b * (x - s));
    if (i + 1 < chainage.size()) stationary(i);
  }
  return std::sqrt(best);
}

double SpeedProfile::chainageAfter(double s, double t) const {
  // Before the first point and after the last the speed is constant; on a piece of slope k,
  // V = v0 e^{k tau}, s = s0 + v0 (e^{k tau} - 1) / k, and the piece's end is reached after
  // ln(V_end / v0) / k.
  while (t > 0.0) {
    const auto it = std::upper_bound(chainage.begin(), chainage.end(), s);
    const double v0 = at(s);
    if (it == chainage.end()) return s + v0 * t;
    const double end = *it;
    if (it == chainage.begin()) {
      const double tau = (end - s) / v0;
      if (t <= tau) return s + v0 * t;
      t -= tau, s = end;
      continue;
    }
    const std::size_t i = static_cast<std::size_t>(it - chainage.begin());
    const double k = (speed[i] - speed[i - 1]) / (chainage[i] - chainage[i - 1]);
    const double tau = std::abs(k) * (end - s) <= 1e-12 * v0 ? (end - s) / v0 : std::log(speed[i] / v0) / k;
    if (t <= tau) return std::abs(k) * (end - s) <= 1e-12 * v0 ? s + v0 * t : s + v0 * std::expm1(k * t) / k;
    t -= tau, s = end;
  }
  return s;
}

std::string sectionsError(const std::vector<LineSection>& sections, std::size_t* at) {
  // Chainages are joined exactly: a section begins where the previous one ends, to a micrometre
  // (values typed in a file; anything larger is a real gap or overlap a user wants to hear about).
  constexpr double kJoin = 1e-6;
  for (std::size_t i = 1; i < sections.size(); ++i) {
    const double prev = sections[i - 1].to, from = sections[i].from;
    if (std::abs(from - prev) <= kJoin) continue;
    if (at) *at = i;
    const std::string which = "section " + std::to_string(i + 1) + " (from " + detail::num(from) + " m)";
    if (from > prev) return which + " leaves a gap of " + detail::num(from - prev) + " m after section " + std::to_string(i) + " (to " + detail::num(prev) + " m): sections must follow each other without gap";
    return which + " overlaps section " + std::to_string(i) + " (to " + detail::num(prev) + " m) by " + detail::num(prev - from) + " m: sections must follow each other without overlap";
  }
  return "";
}

const LineSection& sectionAt(const std::vector<LineSection>& sections, double s) {
  // Binary search on the sections' starts: no allocation (called per output row).
  const auto it = std::upper_bound(sections.begin(), sections.end(), s, [](double x, const LineSection& sec) { return x < sec.from; });
  if (it == sections.begin()) return sections.front();
  return *(it - 1);
}

FrictionZones::FrictionZones(const std::vector<LineSection>& sections) {
  for (const LineSection& s : sections) {
    if (s.friction_scale == 1.0) continue;
    if (!from_.empty() && to_.back() == s.from && scale_.back() == s.friction_scale) {
      to_.back() = s.to;
      continue;
    }
    from_.push_back(s.from), to_.push_back(s.to), scale_.push_back(s.friction_scale);
  }
}

double FrictionZones::at(double s) const {
  // The last zone starting at or before s.
  const auto it = std::upper_bound(from_.begin(), from_.end(), s);
  if (it == from_.begin()) return 1.0;
  const std::size_t k = static_cast<std::size_t>(it - from_.begin()) - 1;
  return s < to_[k] ? scale_[k] : 1.0;
}

std::array<double, 3> structureLengths(const std::vector<LineSection>& sections, double s0, double s1) {
  std::array<double, 3> m{0, 0, 0};
  for (const LineSection& sec : sections) {
    const double a = std::max(s0, sec.from), b = std::min(s1, sec.to);
    if (b > a) m[static_cast<std::size_t>(sec.structure)] += b - a;
  }
  return m;
}

std::optional<TrackIrregularity> composeIrregularity(const std::vector<LineSection>& sections, const std::optional<IrregularityConfig>& base,
                                                     double blend, const std::vector<MeasuredField>& measured) {
  if (sections.empty()) return std::nullopt;
  // Which field each section runs on (-1: perfect rails).
  std::vector<SectionIrregularity> fields;
  std::vector<int> field_of(sections.size(), -1);
  for (std::size_t i = 0; i < sections.size(); ++i) {
    std::optional<SectionIrregularity> own = sections[i].irregularity;
    if (!own && base) own = SectionIrregularity{base->spectrum, static_cast<int>(base->seed), base->scale, {}};
    if (!own) continue;
    const auto it = std::find(fields.begin(), fields.end(), *own);
    field_of[i] = static_cast<int>(it - fields.begin());
    if (it == fields.end()) fields.push_back(*own);
  }
  if (fields.empty()) return std::nullopt;
  const IrregularityConfig sampling = base ? *base : IrregularityConfig{};
  const double h = sampling.spacing, s0 = sections.front().from, s1 = sections.back().to;
  const double half = 0.5 * blend;
  // Each field over the range of its sections (and half a blend beyond), on the line's grid.
  std::vector<TrackIrregularity> generated;
  std::vector<long> offset;  // grid index of each field's first sample
  for (std::size_t f = 0; f < fields.size(); ++f) {
    if (!fields[f].file.empty()) {
      // A measured field on the line's grid over the sections' range and half a blend beyond
      // (the file's end values held there).
      const auto m = std::find_if(measured.begin(), measured.end(), [&](const MeasuredField& x) { return x.file == fields[f].file; });
      if (m == measured.end()) throw InputError("line sections: the measured irregularity " + fields[f].file + " was not read");
      const TrackIrregularity& t = m->samples;
      const long first = static_cast<long>(std::floor((t.start() - half - s0) / h)) - 2;
      const long last = static_cast<long>(std::ceil((t.end() + half - s0) / h)) + 2;
      std::array<std::vector<double>, 4> c;
      for (int comp = 0; comp < 4; ++comp) {
        auto& out = c[static_cast<std::size_t>(comp)];
        out.resize(static_cast<std::size_t>(last - first + 1));
        const auto& y = t.samples(static_cast<IrregularityComponent>(comp));
        for (long j = first; j <= last; ++j) {
          const double x = std::clamp(s0 + h * static_cast<double>(j), t.start(), t.end());
          // On a common grid the sample itself (bit for bit), else the file's cubic.
          const double u = (x - t.start()) / t.spacing();
          const double k = std::round(u);
          const double value = std::abs(u - k) <= 1e-9 ? y[static_cast<std::size_t>(k)] : t.component(static_cast<IrregularityComponent>(comp), x);
          out[static_cast<std::size_t>(j - first)] = fields[f].scale == 1.0 ? value : fields[f].scale * value;
        }
      }
      generated.emplace_back(s0 + h * static_cast<double>(first), h, std::move(c), fields[f].file);
      offset.push_back(first);
      continue;
    }
    double lo = s1, hi = s0;
    for (std::size_t i = 0; i < sections.size(); ++i)
      if (field_of[i] == static_cast<int>(f)) lo = std::min(lo, sections[i].from), hi = std::max(hi, sections[i].to);
    const long first = static_cast<long>(std::floor((lo - half - s0) / h)) - 2;
    IrregularityConfig c = sampling;
    c.spectrum = fields[f].spectrum;
    c.seed = static_cast<std::uint64_t>(fields[f].seed);
    c.scale = fields[f].scale;
    c.start = s0 + h * static_cast<double>(first);
    c.length = std::max(hi + half + 4 * h - c.start, c.wavelength_max);
    generated.push_back(TrackIrregularity::generate(c));
    offset.push_back(first);
  }
  auto value = [&](int f, int comp, long j) {
    if (f < 0) return 0.0;
    const auto& v = generated[static_cast<std::size_t>(f)].samples(static_cast<IrregularityComponent>(comp));
    const long k = j - offset[static_cast<std::size_t>(f)];
    return k >= 0 && k < static_cast<long>(v.size()) ? v[static_cast<std::size_t>(k)] : 0.0;
  };
  const long n = static_cast<long>(std::floor((s1 - s0) / h + 1e-9)) + 1;
  std::array<std::vector<double>, 4> comps;
  for (auto& c : comps) c.assign(static_cast<std::size_t>(std::max(n, 4L)), 0.0);
  std::size_t i = 0;
  for (long j = 0; j < static_cast<long>(comps[0].size()); ++j) {
    const double s = s0 + h * static_cast<double>(j);
    while (i + 1 < sections.size() && s >= sections[i + 1].from) ++i;
    int fa = field_of[i], fb = fa;
    double w = 0;  // weight of fb
    // The nearest boundary within half a blend where the field changes: raised cosine across it.
    if (i + 1 < sections.size() && sections[i + 1].from - s < half && field_of[i + 1] != fa) {
      const double d = s - sections[i + 1].from;  // in (-half, 0]
      fb = field_of[i + 1];
      w = 0.5 * (1.0 - std::cos(kPiLine * (d + half) / blend));
    } else if (i > 0 && s - sections[i].from < half && field_of[i - 1] != fa) {
      const double d = s - sections[i].from;  // in [0, half)
      fb = fa;
      fa = field_of[i - 1];
      w = 0.5 * (1.0 - std::cos(kPiLine * (d + half) / blend));
    }
    for (int c = 0; c < 4; ++c) comps[static_cast<std::size_t>(c)][static_cast<std::size_t>(j)] = (1.0 - w) * value(fa, c, j) + w * value(fb, c, j);
  }
  std::string source = "line sections:";
  // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "..." + std::string&&.
  for (std::size_t f = 0; f < fields.size(); ++f) {
    if (f) source += ",";
    if (!fields[f].file.empty()) {
      source += " measured ";
      source += fields[f].file;
      continue;
    }
    source += " seed ";
    source += std::to_string(fields[f].seed);
  }
  source += " (blend ";
  source += detail::num(blend);
  source += " m)";
  return TrackIrregularity(s0, h, std::move(comps), source);
}

StructureWindow structureWindow(const std::vector<LineSection>& sections, double s0, double s1) {
  StructureWindow w;
  if (sections.empty()) {
    w.error = "the line has no sections";
    return w;
  }
  std::size_t a = 0;
  while (a + 1 < sections.size() && sections[a].to <= s0) ++a;
  std::size_t b = a;
  while (b + 1 < sections.size() && sections[b + 1].from < s1) ++b;
  w.structure = sections[a].structure;
  for (std::size_t i = a + 1; i <= b; ++i)
    if (sections[i].structure != w.structure || (w.structure == Structure::kViaduct && sections[i].girder != sections[a].girder)) {
      w.error = "the model's window " + detail::num(s0) + " .. " + detail::num(s1) + " m crosses the boundary at " + detail::num(sections[i].from) +
                " m between " + structureName(sections[i - 1].structure) + " and " + structureName(sections[i].structure) +
                (sections[i].structure == w.structure ? " of another girder type" : "") +
                ": a track or bridge model on one structure cannot cross it (the sliding track window does not pass an abutment); cut the run there";
      return w;
    }
  if (w.structure != Structure::kViaduct) return w;
  // The whole viaduct: its neighbouring viaduct sections of the same girder on both sides.
  while (a > 0 && sections[a - 1].structure == Structure::kViaduct && sections[a - 1].girder == sections[a].girder) --a;
  while (b + 1 < sections.size() && sections[b + 1].structure == Structure::kViaduct && sections[b + 1].girder == sections[b].girder) ++b;
  w.start = sections[a].from;
  w.girder = sections[a].girder;
  for (std::size_t i = a; i <= b; ++i) w.spans.insert(w.spans.end(), sections[i].spans.begin(), sections[i].spans.end());
  return w;
}

}  // namespace hstsim::line
