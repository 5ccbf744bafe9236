#pragma once
// The `wind:` section of a case: one description of the air for every subsystem that feels it.
// Conventions in wind_field.hpp. SI units; the direction in degrees as engineers give it.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "hstsim/core/schema.hpp"

namespace hstsim::wind {

inline std::string shortNumber(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}

enum class HeightProfile { kUniform, kPowerLaw, kLogLaw };

struct MeanWindConfig {
  double speed = 0.0;             // m/s at reference_height
  double reference_height = 4.0;  // m above the ground (EN 14067-6 refers its wind to 4 m above top of rail)
  double direction = 90.0;        // deg, β_w ∈ [0, 360): 0 head wind, 90 from the left, 270 from the right
  HeightProfile profile = HeightProfile::kUniform;
  double exponent = 0.16;         // -, power law U ∝ z^α (α = 0.16: open country, chosen default)
  double roughness_length = 0.05; // m, log law U ∝ ln(z/z0) (z0 = 0.05 m: open terrain, chosen default)

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("speed", speed, {"m/s", "Mean wind speed at reference_height"}, s::nonNegative());
    v.optional("reference_height", reference_height, {"m", "Height above the ground where speed applies"}, s::positive());
    v.optional("direction", direction,
               {"deg", "Direction the wind comes from, from the direction of travel, counter-clockwise seen from above: 0 head wind, 90 from the left, 270 from the right"},
               s::Range{0.0, 360.0, false, true});
    v.choice("profile", profile,
             {{"uniform", HeightProfile::kUniform}, {"power_law", HeightProfile::kPowerLaw}, {"log_law", HeightProfile::kLogLaw}},
             {"-", "Height profile of the mean speed: uniform, power law (exponent) or logarithmic (roughness_length)"});
    v.optional("exponent", exponent, {"-", "Power-law exponent alpha of U(z) = U_ref (z/z_ref)^alpha"}, s::between(0.0, 1.0));
    v.optional("roughness_length", roughness_length, {"m", "Log-law roughness length z0 of U(z) = U_ref ln(z/z0)/ln(z_ref/z0)"}, s::positive());
    v.check(profile != HeightProfile::kLogLaw || reference_height > roughness_length, "roughness_length", "must be below reference_height");
  }
};

enum class GustShape { kChineseHat, kTable, kOneMinusCosine, kIecEog };

// The analytic "Chinese hat" of aerodynamics.md §4:
//   Δu(τ, s) = A σ_u exp(−√((C_t 2π f_c τ)² + (C_s 2π f_c s/ū)²)),  σ_u = I_u ū,
// τ time from the peak, s distance from the centre, ū the mean speed at reference_height.
// DEFAULTS ARE CHOSEN — NOT EN 14067-6 ANNEX VALUES (the sheet only gives ranges:
// A ≈ 2.8–3.5, I_u ≈ 0.12–0.2 at 4 m; f_c, C_t, C_s unknown). cases/library/
// gust_chinese_hat_chosen.yaml writes them out.
struct ChineseHatConfig {
  double peak_factor = 3.0;               // -, A [chosen: middle of the sheet's 2.8–3.5]
  double intensity = 0.15;                // -, I_u [chosen: middle of 0.12–0.2]
  double characteristic_frequency = 0.1;  // Hz, f_c [chosen]
  double time_decay = 1.0;                // -, C_t [chosen]
  double space_decay = 1.0;               // -, C_s [chosen]

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("peak_factor", peak_factor, {"-", "A, peak factor (default 3.0: chosen, not an EN 14067-6 Annex value)"}, s::positive());
    v.optional("intensity", intensity, {"-", "I_u, turbulence intensity sigma_u/U (default 0.15: chosen, not an EN 14067-6 Annex value)"}, s::positive());
    v.optional("characteristic_frequency", characteristic_frequency,
               {"Hz", "f_c, characteristic frequency (default 0.1: chosen, not an EN 14067-6 Annex value)"}, s::positive());
    v.optional("time_decay", time_decay, {"-", "C_t, decay constant in time (default 1.0: chosen, not an EN 14067-6 Annex value)"}, s::nonNegative());
    v.optional("space_decay", space_decay, {"-", "C_s, decay constant in space (default 1.0: chosen, not an EN 14067-6 Annex value)"}, s::positive());
  }
};

// A gust added to the mean wind, along the mean wind's direction (plus, for a table, a turn of
// the direction). `stationary` (default, the CEN reading of §4): a function of the chainage s
// only — fixed in space, the train runs through it, so its time dependence comes from the
// train's motion. Otherwise a function of time (the Chinese hat: of both).
// The increment is scaled with height like the mean wind: Δu(z) = Δu·f(z)/f(z_ref).
struct GustConfig {
  GustShape shape = GustShape::kChineseHat;
  double centre = 0.0;       // m, chainage of the gust's peak
  double peak_time = 0.0;    // s, time of the peak (non-stationary gusts)
  bool stationary = true;
  double amplitude = 0.0;    // m/s, peak increment (chinese_hat: 0 = A·I_u·ū)
  double length = 0.0;       // m, one_minus_cosine / iec_eog spatial extent (0 = ū·duration)
  double duration = 10.5;    // s, one_minus_cosine / iec_eog duration T (IEC 61400-1 EOG: 10.5 s)
  ChineseHatConfig chinese_hat;
  std::vector<double> table_position, table_speed, table_direction;  // m from the centre, m/s, deg

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.choice("shape", shape,
             {{"chinese_hat", GustShape::kChineseHat}, {"table", GustShape::kTable}, {"one_minus_cosine", GustShape::kOneMinusCosine}, {"iec_eog", GustShape::kIecEog}},
             {"-", "Gust shape: chinese_hat (aerodynamics.md section 4 analytic form), table (u(s) from the centre), one_minus_cosine, iec_eog (IEC 61400-1 extreme operating gust)"});
    v.optional("centre", centre, {"m", "Chainage of the gust's peak"});
    v.optional("peak_time", peak_time, {"s", "Time of the peak (non-stationary gusts)"});
    v.optional("stationary", stationary, {"-", "true: fixed in space, a function of the chainage only (the train runs through it); false: a function of time (chinese_hat: of time and chainage)"});
    v.optional("amplitude", amplitude, {"m/s", "Peak speed increment (chinese_hat: 0 = peak_factor x intensity x mean speed)"}, s::nonNegative());
    v.optional("length", length, {"m", "one_minus_cosine, iec_eog: spatial extent of a stationary gust (0 = mean speed x duration, s = U tau)"}, s::nonNegative());
    v.optional("duration", duration, {"s", "one_minus_cosine, iec_eog: duration T (IEC 61400-1 EOG: 10.5 s)"}, s::positive());
    v.section("chinese_hat", chinese_hat, {"", "Constants of the Chinese hat (defaults chosen, not EN 14067-6 Annex values)"});
    v.optional("table_position", table_position, {"m", "table: distance from the centre (ascending; zero outside)"});
    v.optional("table_speed", table_speed, {"m/s", "table: speed increment at each table_position"});
    v.optional("table_direction", table_direction, {"deg", "table: turn of the wind direction at each table_position (counter-clockwise +; empty = none)"});
    bool ascending = true;
    for (std::size_t i = 1; i < table_position.size(); ++i) ascending = ascending && table_position[i] > table_position[i - 1];
    v.check(shape != GustShape::kTable || (table_position.size() >= 2 && ascending), "table_position", "needs at least two strictly ascending positions");
    v.check(shape != GustShape::kTable || table_speed.size() == table_position.size(), "table_speed", "needs one value per table_position");
    v.check(table_direction.empty() || table_direction.size() == table_position.size(), "table_direction", "needs one value per table_position or none");
    v.check(shape != GustShape::kTable || stationary, "stationary", "a table gust is a function of the chainage: it must be stationary");
  }
};

enum class TurbulenceSpectrum { kKaimal, kVonKarman };

// A seeded turbulent field (aerodynamics.md §5): u (along the mean wind), v (horizontal, across
// it), w (vertical), synthesised once at start-up (Shinozuka–Deodatis) at fixed points along
// the track [start, start + length] every `spacing`, at every level of `heights`, as periodic
// time series of period `duration` sampled every `time_step`; evaluated by interpolation.
struct TurbulenceConfig {
  TurbulenceSpectrum spectrum = TurbulenceSpectrum::kKaimal;
  double intensity = 0.15;             // -, σ_u/U(z) at every level [chosen default]
  double sigma_ratio_v = 0.8, sigma_ratio_w = 0.5;  // IEC 61400-1 Kaimal
  std::vector<double> heights{4.0};    // m above the ground, one level each
  std::vector<double> length_scales;   // m, L_u per level; empty = IEC 8.1·0.7·min(z, 60)
  double coherence_decay = 10.0;       // -, Davenport C for separations across the wind [chosen]
  double coherence_decay_along = 10.0; // -, for separations along the wind [chosen]
  double coherence_decay_vertical = 10.0;  // -, between levels [chosen]
  double start = 0.0, length = 0.0;    // m, chainage range of the points
  double spacing = 4.0;                // m
  double duration = 0.0;               // s, period of the series (>= the run)
  double time_step = 0.05;             // s
  std::uint64_t seed = 1;

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.choice("spectrum", spectrum, {{"kaimal", TurbulenceSpectrum::kKaimal}, {"von_karman", TurbulenceSpectrum::kVonKarman}},
             {"-", "Spectra of u, v, w: kaimal (IEC 61400-1) or von_karman"});
    v.optional("intensity", intensity, {"-", "Turbulence intensity I_u = sigma_u / U(z) at every level"}, s::positive());
    v.optional("sigma_ratio_v", sigma_ratio_v, {"-", "sigma_v / sigma_u (IEC: 0.8)"}, s::nonNegative());
    v.optional("sigma_ratio_w", sigma_ratio_w, {"-", "sigma_w / sigma_u (IEC: 0.5)"}, s::nonNegative());
    v.optional("heights", heights, {"m", "Heights above the ground of the generated levels (ascending; car height, deck, wires)"}, s::positive());
    v.optional("length_scales", length_scales, {"m", "Integral length scale L_u per level (empty: IEC 8.1 x 0.7 min(z, 60 m); v, w from the spectrum's ratios)"}, s::positive());
    v.optional("coherence_decay", coherence_decay, {"-", "Davenport decay C for separations across the mean wind"}, s::positive());
    v.optional("coherence_decay_along", coherence_decay_along, {"-", "Davenport decay C for separations along the mean wind"}, s::positive());
    v.optional("coherence_decay_vertical", coherence_decay_vertical, {"-", "Davenport decay C_z between levels"}, s::positive());
    v.required("start", start, {"m", "First chainage of the generated points"});
    v.required("length", length, {"m", "Chainage range of the generated points"}, s::positive());
    v.optional("spacing", spacing, {"m", "Spacing of the generated points along the track"}, s::positive());
    v.required("duration", duration, {"s", "Period of the generated series (at least the run's end time)"}, s::positive());
    v.optional("time_step", time_step, {"s", "Time step of the generated series (resolved up to 1/(2 time_step))"}, s::positive());
    int seed_value = static_cast<int>(seed);
    v.optional("seed", seed_value, {"-", "Seed of the random phases (the same seed gives the same field)"}, s::atLeast(0));
    seed = static_cast<std::uint64_t>(seed_value);
    bool ascending = true;
    for (std::size_t i = 1; i < heights.size(); ++i) ascending = ascending && heights[i] > heights[i - 1];
    v.check(!heights.empty() && ascending, "heights", "needs at least one height, strictly ascending");
    v.check(length_scales.empty() || length_scales.size() == heights.size(), "length_scales", "needs one value per height or none");
    v.check(spacing <= 0.25 * minLengthScale(), "spacing",
            "must be at most a quarter of the smallest length scale L_u (" + shortNumber(minLengthScale()) + " m), so the interpolation resolves the eddies");
    v.check(length >= 2 * spacing, "length", "must hold at least three points (2 x spacing)");
    v.check(duration >= 8 * time_step, "duration", "must hold at least 8 time steps");
    v.check(static_cast<double>(pointCount()) * static_cast<double>(heights.size()) <= 2000.0, "spacing",
            "gives more than 2000 points (length / spacing + 1) x heights: the dense per-frequency factorisation would take too long");
    v.check(static_cast<double>(pointCount()) * static_cast<double>(heights.size()) * static_cast<double>(sampleCount()) <= 4194304.0, "duration",
            "points x heights x samples (duration / time_step, rounded up to a power of two) exceeds 2^22: the field would need more than 200 MB");
  }

  double lengthScale(std::size_t level) const {
    return length_scales.empty() ? 8.1 * 0.7 * std::min(heights[level], 60.0) : length_scales[level];
  }
  double minLengthScale() const {
    double m = 1e300;
    for (std::size_t i = 0; i < heights.size(); ++i) m = std::min(m, lengthScale(i));
    return m;
  }
  std::size_t sampleCount() const {
    std::size_t n = 8;
    while (time_step > 0 && static_cast<double>(n) * time_step < duration * (1.0 - 1e-12) && n < (std::size_t{1} << 40)) n <<= 1;
    return n;
  }
  std::size_t pointCount() const { return spacing > 0 ? static_cast<std::size_t>(std::ceil(length / spacing - 1e-9)) + 1 : 0; }
};

struct WindConfig {
  MeanWindConfig mean;
  std::optional<GustConfig> gust;
  std::optional<TurbulenceConfig> turbulence;

  template <class V>
  void visit(V& v) {
    v.section("mean", mean, {"", "Mean wind: speed, direction, height profile"});
    v.optionalSection("gust", gust, {"", "A gust added to the mean wind (absent: none)"});
    v.optionalSection("turbulence", turbulence, {"", "A seeded turbulent field added to the mean wind (absent: none)"});
    v.check(!gust || gust->shape != GustShape::kChineseHat || mean.speed > 0, "gust", "a chinese_hat gust needs mean.speed > 0 (its length scale is U/(2 pi f_c C_s))");
    v.check(!gust || gust->shape != GustShape::kIecEog || !gust->stationary || gust->length > 0 || mean.speed > 0, "gust",
            "a stationary iec_eog gust with length 0 takes its length from mean.speed x duration: mean.speed must be > 0");
    v.check(!gust || gust->shape != GustShape::kOneMinusCosine || !gust->stationary || gust->length > 0 || mean.speed > 0, "gust",
            "a stationary one_minus_cosine gust with length 0 takes its length from mean.speed x duration: mean.speed must be > 0");
    v.check(!turbulence || mean.speed > 0, "turbulence", "needs mean.speed > 0 (sigma_u = intensity x U, and the spectra scale with L/U)");
  }
};

// Spatial extent of a stationary gust (m): one_minus_cosine, iec_eog: its length; table: its
// positions' range; chinese_hat: where it exceeds 1 % of its peak, 2·ln(100)·ū/(2π f_c C_s).
// 0 for a non-stationary gust that is uniform along the line.
double gustExtent(const WindConfig& config);

}  // namespace hstsim::wind
