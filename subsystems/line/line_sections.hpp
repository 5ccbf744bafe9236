#pragma once
// The line along its chainage as users describe it: consecutive sections, each on one
// structure (embankment, viaduct with its spans and girder type, tunnel), each with its own
// track irregularity if it has one and its adhesion (a friction scale); and the line's speed
// profile (speed vs chainage, linear between points).
//
// What a run does with them: the irregularity of each section is what the cars run on (one
// field per distinct spectrum/seed/scale, the fields joined by a raised-cosine blend across the
// section boundaries, the whole line's samples written to the results); the structures decide
// the per-km statistics' structure columns on rigid track (the cars on rigid track do not feel a
// viaduct's flexibility) and, for a track/bridge model, where its `bridge.start`/`bridge.spans`/
// `track.foundation` come from (structureWindow). The friction scale is the adhesion zone the
// cars' wheelsets run on (FrictionZones: a factor on the contact's friction coefficient under
// each wheelset, vehicle/car.hpp) and is recorded per km. A section's irregularity may be a
// measured file instead of a spectrum. The speed profile drives a multibody train: prescribed,
// its frames run at v(s); with traction.line_speed its driver follows it (subsystems/train/README.md).
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "hstsim/core/schema.hpp"
#include "subsystems/line/track_irregularity.hpp"

namespace hstsim::line {

namespace detail {
inline std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}
}  // namespace detail

enum class Structure { kEmbankment = 0, kViaduct = 1, kTunnel = 2 };
const char* structureName(Structure s);

// A section's own irregularity: spectrum, seed and scale (the sampling — spacing, wavelength
// band — is the line's `irregularity`), or a measured file (io/irregularity_reader.hpp's format:
// rows `s z_left z_right y_left y_right`, constant spacing, m or `# unit: mm`), which must cover
// the section. The file's samples are taken onto the line's grid (copied where the grids
// coincide, else Catmull-Rom interpolated), times scale; within a blend beyond its ends the
// file's end values are held (the blend fades them out, no step).
struct SectionIrregularity {
  IrregularitySpectrum spectrum = IrregularitySpectrum::kChineseHsr;
  int seed = 1;
  double scale = 1.0;
  std::string file;  // measured file (made absolute when the case is read); empty: the spectrum
  bool operator==(const SectionIrregularity&) const = default;

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    visitSpectrum(v, spectrum, "PSD of this section's irregularity (TB/T 3352-2014 ballastless, German low / high)");
    v.optional("seed", seed, {"-", "Seed of this section's random phases"}, s::atLeast(0));
    v.optional("scale", scale, {"-", "Amplitude factor"}, s::nonNegative());
    v.optional("file", file,
               {"-", "Measured irregularity instead of the spectrum (spectrum and seed then unused): rows 's z_left z_right y_left y_right' (m, or '# unit: mm'), "
                     "constant spacing, covering the section; relative to the file that names it"});
  }
};

// A measured file's samples, read by the application (subsystems read no files).
struct MeasuredField {
  std::string file;
  TrackIrregularity samples;
};

struct LineSection {
  double from = 0.0, to = 0.0;  // m
  Structure structure = Structure::kEmbankment;
  std::vector<double> spans;  // m, viaduct: span lengths from its first abutment (sum = to - from)
  std::string girder;         // viaduct: girder type (a file of cases/library, e.g. bridge_cn_32m_box_girder.yaml)
  std::optional<SectionIrregularity> irregularity;  // absent: the line's irregularity
  double friction_scale = 1.0;                      // -, adhesion zone: factor on the wheel-rail friction coefficient

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.required("from", from, {"m", "Chainage where the section begins"});
    v.required("to", to, {"m", "Chainage where the section ends (the next section begins here)"});
    v.choice("structure", structure, {{"embankment", Structure::kEmbankment}, {"viaduct", Structure::kViaduct}, {"tunnel", Structure::kTunnel}},
             {"-", "What the track lies on: embankment (also cuttings, at grade), viaduct (spans + girder), tunnel (rigid base)"}, true);
    v.optional("spans", spans, {"m", "viaduct: span lengths from the first abutment on; they must fill from..to"}, s::positive());
    v.optional("girder", girder, {"-", "viaduct: girder type, a bridge file of the library (e.g. bridge_cn_32m_box_girder.yaml, relative to the case file)"});
    v.optionalSection("irregularity", irregularity, {"", "This section's own irregularity (spectrum, seed, scale); absent = the line's"});
    v.optional("friction_scale", friction_scale, {"-", "Adhesion zone: factor on the wheel-rail friction coefficient (1 = dry rail; e.g. 0.5 wet leaves)"},
               s::between(0.0, 2.0));
    v.check(to > from, "to", "must be greater than from");
    if (structure == Structure::kViaduct) {
      double sum = 0;
      for (double x : spans) sum += x;
      v.check(!spans.empty(), "spans", "a viaduct needs its span list");
      v.check(spans.empty() || std::abs(sum - (to - from)) <= 1e-6 * std::max(1.0, to - from), "spans",
              "the spans (sum " + detail::num(sum) + " m) must fill the viaduct's chainage from..to (" + detail::num(to - from) + " m)");
      v.check(!girder.empty(), "girder", "a viaduct needs its girder type");
    } else {
      v.check(spans.empty() && girder.empty(), "spans", "spans and girder belong to viaducts");
    }
  }
};

// Speed vs chainage, linear between the points; constant beyond the first and last.
struct SpeedProfile {
  std::vector<double> chainage;  // m, ascending
  std::vector<double> speed;     // m/s

  double at(double s) const;
  // Whether the speed is the same (to 1e-9 relative) everywhere in [s0, s1].
  bool constantOver(double s0, double s1) const;
  // Whether every point has the same speed (to 1e-9 relative): a profile that changes nothing.
  bool uniform() const;
  // The lowest speed over [s0, s1]: what a train occupying that stretch may run at (a speed
  // limit holds until the train's rear has left it).
  double lowestOver(double s0, double s1) const;
  // The braking curve at s for a deceleration b: the highest speed at s from which braking at b
  // keeps the train at or below the profile everywhere ahead, min over s' >= s of
  // sqrt(V(s')^2 + 2 b (s' - s)) (exact on the linear pieces: the square is a convex quadratic
  // in s' on each, so its minimum is at a piece's end or its stationary point). No allocation.
  double brakingCurve(double s, double deceleration) const;
  // The chainage reached from s after a time t >= 0 running at the profile's speed, ds/dt = V(s)
  // (exact on each linear piece: V grows exponentially in time there).
  double chainageAfter(double s, double t) const;

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.required("chainage", chainage, {"m", "Chainages of the profile's points (ascending)"});
    v.required("speed", speed, {"m/s", "Speed at each point (linear between; constant beyond the ends)"}, s::positive());
    bool ascending = true;
    for (std::size_t i = 1; i < chainage.size(); ++i) ascending = ascending && chainage[i] > chainage[i - 1];
    v.check(!chainage.empty() && chainage.size() == speed.size(), "speed", "needs one speed per chainage (at least one point)");
    v.check(ascending, "chainage", "must be strictly ascending");
  }
};

// "" when the sections follow each other without gap or overlap, else the message, with the
// index of the offending section in *at.
std::string sectionsError(const std::vector<LineSection>& sections, std::size_t* at);

// The section at chainage s (the last one whose from <= s; the first/last beyond the ends).
const LineSection& sectionAt(const std::vector<LineSection>& sections, double s);

// The metres of each structure (index Structure) inside [s0, s1].
std::array<double, 3> structureLengths(const std::vector<LineSection>& sections, double s0, double s1);

// The irregularity the cars run on along the sections: one field per distinct section
// irregularity (the line's `base` for sections without their own), each generated over the
// range its sections cover with the base's sampling, on one grid from the first section's
// start; across each boundary between sections of different fields the two are joined by a
// raised-cosine blend of length `blend` centred on it. Without a base and without any section
// irregularity: nullopt (perfect rails). A section with a measured file takes its samples from
// `measured` (by file name; InputError when missing).
std::optional<TrackIrregularity> composeIrregularity(const std::vector<LineSection>& sections, const std::optional<IrregularityConfig>& base,
                                                     double blend, const std::vector<MeasuredField>& measured = {});

// The line's adhesion zones for the cars' contact: the sections' friction scales by chainage,
// only the stretches whose scale is not 1 (neighbouring sections of one scale joined). A step at
// a zone boundary, as the sections give it (no blend: a wet or contaminated stretch begins where
// it begins; the contact patch, ~10 mm long, passes it within one step).
class FrictionZones {
 public:
  explicit FrictionZones(const std::vector<LineSection>& sections);
  // The factor at chainage s: the zone's scale in [from, to), 1 outside every zone (exactly, so
  // a wheelset outside the zones keeps its bits). No allocation.
  double at(double s) const;
  bool empty() const { return from_.empty(); }
  std::size_t size() const { return from_.size(); }

 private:
  std::vector<double> from_, to_, scale_;
};

// A track or bridge model's window on the line: the structure of the sections under
// [s0, s1] when they are all of one kind — for a viaduct its first abutment and spans, joined
// over neighbouring viaduct sections (one girder type) — or the error naming the boundary the
// window would cross (a model on one structure cannot cross an abutment).
struct StructureWindow {
  Structure structure = Structure::kEmbankment;
  double start = 0;             // m, viaduct: chainage of the first abutment
  std::vector<double> spans;    // m, viaduct
  std::string girder;
  std::string error;            // "" when the window is on one structure
};
StructureWindow structureWindow(const std::vector<LineSection>& sections, double s0, double s1);

}  // namespace hstsim::line
