#pragma once
// Random track irregularities along the line: the Chinese ballastless high-speed spectrum
// (TB/T 3352-2014) and the German low- and high-interference spectra, sampled by harmonic
// superposition with seeded random phases (the same seed gives the same line on every
// machine), or measured samples. Evaluated at any chainage by cubic interpolation, for both
// rails, with the slope (for the rail velocity v·dz/ds seen by a moving wheel).
//
// Conventions: chainage s along the line; y lateral, positive to the LEFT; z up. Components:
// vertical profile v, alignment a, cross level c (left rail higher positive, a height
// difference), gauge g (widening positive). Rails: z_left = v + c/2, z_right = v − c/2,
// y_left = a + g/2, y_right = a − g/2.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "hstsim/core/schema.hpp"

namespace hstsim::line {

enum class IrregularitySpectrum { kChineseHsr, kGermanLow, kGermanHigh };
enum IrregularityComponent : int { kVertical = 0, kAlignment = 1, kCrossLevel = 2, kGauge = 3 };

// One-sided PSD of a component at spatial frequency f (1/m), in m²/(1/m). Chinese: S = A/fⁿ in
// mm²/(1/m) piecewise between the standard's breakpoints (0 outside 0.005–0.5 1/m). German:
// S(Ω) in m²/(rad/m) with Ω = 2πf, converted to the same one-sided density per 1/m (×2π); the
// cross level from the cross-level angle φ over the rail-centre half-distance b = 0.75 m as
// the height difference 2bφ (×4b²).
double irregularityPsd(IrregularitySpectrum spectrum, IrregularityComponent component, double f);

// The `spectrum` key, with the names every irregularity section uses.
template <class V>
void visitSpectrum(V& v, IrregularitySpectrum& spectrum, const char* description) {
  v.choice("spectrum", spectrum,
           {{"chinese_hsr", IrregularitySpectrum::kChineseHsr}, {"german_low", IrregularitySpectrum::kGermanLow},
            {"german_high", IrregularitySpectrum::kGermanHigh}},
           {"-", description});
}

struct IrregularityConfig {
  IrregularitySpectrum spectrum = IrregularitySpectrum::kChineseHsr;
  std::uint64_t seed = 1;         // recorded in the results; same seed, same line
  double wavelength_min = 1.0;    // m, shortest wavelength generated
  double wavelength_max = 120.0;  // m, longest wavelength generated
  double spacing = 0.25;          // m, sample spacing (interpolated between)
  double start = 0.0;             // m, chainage of the first sample
  double length = 1000.0;         // m, generated length (the sample repeats after a power-of-two multiple of spacing ≥ it)
  double scale = 1.0;             // -, amplitude factor applied to every component

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    visitSpectrum(v, spectrum, "PSD: TB/T 3352-2014 ballastless high-speed, or the German low / high interference spectra");
    int seed_value = static_cast<int>(seed);
    v.optional("seed", seed_value, {"-", "Seed of the random phases (the same seed gives the same line)"}, s::atLeast(0));
    seed = static_cast<std::uint64_t>(seed_value);
    v.optional("wavelength_min", wavelength_min, {"m", "Shortest wavelength generated"}, s::positive());
    v.optional("wavelength_max", wavelength_max, {"m", "Longest wavelength generated"}, s::positive());
    v.optional("spacing", spacing, {"m", "Sample spacing along the line (cubic interpolation between samples)"}, s::positive());
    v.optional("start", start, {"m", "Chainage of the first sample"});
    v.optional("length", length, {"m", "Length of line generated"}, s::positive());
    v.optional("scale", scale, {"-", "Amplitude factor on every component"}, s::nonNegative());
    v.check(wavelength_max > wavelength_min, "wavelength_max", "must exceed wavelength_min");
    v.check(wavelength_min >= 4.0 * spacing, "wavelength_min", "must be at least 4 × spacing (sampling of the shortest wave)");
    v.check(length >= wavelength_max, "length", "must be at least wavelength_max");
  }
};

// Irregularity of both rails at a chainage: displacement and its slope d/ds.
struct RailIrregularity {
  double z_left = 0, z_right = 0, y_left = 0, y_right = 0;              // m
  double dz_left = 0, dz_right = 0, dy_left = 0, dy_right = 0;          // -, slopes d/ds
};

class TrackIrregularity {
 public:
  // Harmonic superposition on the sample grid (one inverse FFT per component): lines at
  // f_k = k/(N·spacing) inside [1/wavelength_max, 1/wavelength_min], amplitude √(2 S(f_k) Δf),
  // phases uniform from a 64-bit Mersenne twister seeded with `seed` (mapped to [0, 2π) with
  // exact integer arithmetic, so the line is the same on every platform).
  static TrackIrregularity generate(const IrregularityConfig& config);
  // Measured or prescribed samples at a constant spacing (each vector one component, m).
  TrackIrregularity(double start, double spacing, std::array<std::vector<double>, 4> components, std::string source);
  // From the rails' own irregularities (e.g. io::readIrregularityFile): v = (z_l + z_r)/2,
  // c = z_l − z_r, a = (y_l + y_r)/2, g = y_l − y_r.
  static TrackIrregularity fromRails(double start, double spacing, const std::vector<double>& z_left,
                                     const std::vector<double>& z_right, const std::vector<double>& y_left,
                                     const std::vector<double>& y_right, std::string source);

  RailIrregularity at(double s) const;  // zero outside the sampled range; no allocation
  double component(IrregularityComponent c, double s) const;
  const std::vector<double>& samples(IrregularityComponent c) const { return samples_[c]; }
  double start() const { return start_; }
  double spacing() const { return spacing_; }
  double end() const { return start_ + spacing_ * static_cast<double>(samples_[0].size() - 1); }
  const std::string& source() const { return source_; }

 private:
  // Catmull-Rom cubic on the samples: value and slope.
  void interpolate(int c, double s, double& value, double& slope) const;
  double start_ = 0, spacing_ = 1;
  std::array<std::vector<double>, 4> samples_;
  std::string source_;
};

}  // namespace hstsim::line
