#pragma once
// Evaluation of a vehicle run: ride comfort and running safety indices from sampled time
// histories (post-processing; functions allocate their results). Each index names the
// standard it follows; constants tagged [seen] / [recall] as in shared/reference:
//
// - Frequency weightings Wb, Wc, Wd of EN 12299:2009 Annex A (the ISO 2631 family): band
//   limiting (2nd-order Butterworth high-pass f1 = 0.4 Hz, low-pass f2 = 100 Hz),
//   acceleration–velocity transition (f3, f4, Q4) and, for Wb, the upward step (f5, Q5, f6,
//   Q6, gain K) [recall]:
//     Wd: f3 = f4 = 2 Hz,  Q4 = 0.63            (horizontal, seated/standing; checked against
//                                                ISO 2631-1's table, tests/vehicle)
//     Wc: f3 = f4 = 8 Hz,  Q4 = 0.63            (seat back, longitudinal)
//     Wb: f3 = f4 = 16 Hz, Q4 = 0.55, f5 = 2.5 Hz, Q5 = 0.9, f6 = 4 Hz, Q6 = 0.95, K = 0.4
//         (BS 6841 / ISO 2631-4, high-frequency gain 0.4·(4/2.5)² = 1.024; one public EN 12299
//         implementation uses Q4 0.63, Q5 = Q6 0.8 — up to 13 % apart at 10–20 Hz, unsettled)
// - Mean comfort, standard method N_MV (EN 12299 §7 / UIC 513, floor measurement):
//     N_MV = 6 √((a_XP95^Wd)² + (a_YP95^Wd)² + (a_ZP95^Wb)²)
//   a_P95 = 95th percentile of the rms values of consecutive 5 s blocks of the weighted
//   acceleration (m/s²); the standard asks for 5 min (60 blocks) [seen: shared/reference].
// - Sperling ride index W (GB/T 5599; Sperling's Wz), spectral form with the weighting B(f) of
//   shared/reference/vehicle_wheel_rail.md §7 [seen]:  W = (2 ∫ B² G df)^0.15, G the
//   one-sided PSD of the acceleration in (cm/s²)²/Hz over 0.5–40 Hz (Welch, 5 s Hann
//   segments). The factor 2 makes a sinusoid of amplitude A give (B·A)^0.3, the classic
//   single-frequency value 0.896·(A³F(f)/f)^0.1 (within 3 % for 1–12 Hz; tested).
// - Derailment quotient Y/Q (Q/P in Chinese notation) towards the flange and the EN 14363 2 m
//   sliding mean [seen]; the report (app/report.cpp, list `cars`) low-passes the forces first
//   and forms wheel unloading and the wheelset lateral force with their limits.
// - Bogie-frame lateral stability: the Chinese practice criterion — acceleration low-passed
//   at 10 Hz reaching the limit (8 m/s² default) for ≥ 6 consecutive cycles [recall].
#include <cstddef>
#include <span>
#include <vector>

#include "hstsim/core/signal.hpp"

namespace hstsim::vehicle {

enum class ComfortWeighting { kWb, kWc, kWd };

// The analogue weighting as second-order sections (for signal::IirFilter::fromAnalog), its
// exact response, and the digital filter at `sample_rate` (bilinear; sample_rate ≥ 400 Hz keeps
// the 100 Hz band limit within 3 %, and 0.5–20 Hz within 0.2 %).
std::vector<signal::AnalogSection> comfortWeightingSections(ComfortWeighting w);
double comfortWeightingGain(ComfortWeighting w, double f_hz);
signal::IirFilter comfortWeightingFilter(ComfortWeighting w, double sample_rate);

struct MeanComfort {
  double a_x_p95 = 0, a_y_p95 = 0, a_z_p95 = 0;  // m/s², 95th percentiles of the 5 s weighted rms
  double n_mv = 0;                                // -, EN 12299 N_MV
  std::size_t blocks = 0;                         // 5 s blocks evaluated (the standard: 60)
};
// Floor accelerations (m/s², longitudinal x, lateral y, vertical z, equal lengths) sampled at
// `sample_rate`. The weighting filter runs causally over the whole record (as a measuring
// instrument), the first `settle_s` seconds are discarded (filter start-up), then complete 5 s
// blocks are evaluated. A record too short for one block after settling gives the rms of what
// remains as its only value (blocks = 0: not the standard's evaluation, an indication only);
// std::invalid_argument when nothing remains.
MeanComfort meanComfortNmv(std::span<const double> ax, std::span<const double> ay, std::span<const double> az,
                           double sample_rate, double settle_s = 5.0);

enum class SperlingDirection { kVertical, kLateral };
// B(f) of the spectral Sperling form (vertical = lateral / 1.25).
double sperlingWeighting(SperlingDirection d, double f_hz);
// Sperling's single-frequency formula W = 0.896·(A³·F(f)/f)^0.1, A the amplitude in cm/s², with
// the correction factor F(f) of GB 5599 [recall]: vertical 0.325 f² (0.5–5.9 Hz), 400/f²
// (5.9–20 Hz), 1 above; lateral 0.8 f² (0.5–5.4 Hz), 650/f² (5.4–26 Hz), 1 above.
double sperlingSingleFrequency(SperlingDirection d, double amplitude_cm_s2, double f_hz);
// W of an acceleration record (m/s²): spectral form over 0.5–40 Hz with 5 s Welch segments (the
// whole record as one segment when shorter; at least 8 samples, else std::invalid_argument).
double sperlingIndex(SperlingDirection d, std::span<const double> a, double sample_rate);

// Y/Q of a wheel (the derailment coefficient): the lateral force of the rail on the wheel
// towards the track centre over the vertical force. Y is the recorded force (+ to the left);
// side 0 left (a rail force towards −y presses its flange), 1 right. Q ≤ 0 (wheel lifted) gives 0.
std::vector<double> derailmentQuotient(std::span<const double> y, std::span<const double> q, int side);
// The same for one sample (the car's output series use it; no allocation).
inline double derailmentQuotientAt(double y, double q, int side) { return q > 0.0 ? (side == 0 ? -y : y) / q : 0.0; }
// Wheel unloading ΔQ/Q of a wheel (GB/T 5599's ΔP/P): ΔQ = Q_static − Q against the static wheel
// load Q_static (> 0); 1 for a lifted wheel, negative for a loaded one.
inline double wheelUnloadingAt(double q, double q_static) { return (q_static - q) / q_static; }

// Means of every full window of `window` samples (n − window + 1 values; none when the record is
// shorter than one window): EN 14363's sliding mean over a running distance. O(n), compensated
// running sum.
std::vector<double> slidingMean(std::span<const double> x, std::size_t window);

struct BogieStability {
  double peak = 0;                   // m/s², max |a| after the 10 Hz low-pass
  std::size_t max_consecutive_cycles = 0;  // longest run of cycles whose half-wave peaks all reach the limit
  bool unstable = false;             // max_consecutive_cycles ≥ cycles_required
};
BogieStability bogieFrameStability(std::span<const double> a_lateral, double sample_rate, double limit = 8.0,
                                   std::size_t cycles_required = 6, double lowpass_hz = 10.0);

// EN 14363's sliding-rms running-stability criterion (its normal method on the sum of the
// guiding forces ΣY of a wheelset, its simplified method on the bogie frame's lateral
// acceleration): the signal band-passed at f0 ± 2 Hz — f0 the instability frequency, taken here
// as the peak of the Welch PSD (4 s Hann segments, or the whole record when shorter) within
// [f_min, f_max] unless given — by a zero-phase Butterworth of order 2 (4 poles, forward and
// backward), then the rms over every full window of `window` samples (the standard's 100 m of
// running distance; one window over the whole record when it is shorter). The limits, [recall]:
// (ΣY)_rms,lim = (10 + P0/3)/2 kN (P0 the static axle load in kN), (ÿ+)_rms,lim = (12 − m+/5)/2
// m/s² (m+ the bogie mass in t).
struct SlidingRmsStability {
  double frequency = 0;     // Hz, f0
  double rms_max = 0;       // max of the sliding rms, in the signal's unit
  std::vector<double> rms;  // the sliding rms of the window starting at each sample
};
SlidingRmsStability slidingRmsStability(std::span<const double> x, double sample_rate, std::size_t window, double f0 = 0.0,
                                        double f_min = 1.0, double f_max = 12.0);

// Ramp-down method of the nonlinear critical speed: the car decelerates slowly from a speed at
// which it hunts; hunting is taken to persist while some wheelset's lateral displacement, over a
// sliding window of `window` samples, has an amplitude (half its peak-to-peak range) of at least
// `amplitude`. The starting disturbance is not hunting: windows holding samples before `settle`
// (the kick's decay) are not counted — without that, a car that never hunts would report the
// speed at which its initial kick died out. Returns the speed at the end of the last counted
// window that still hunts, or a negative value when none does.
double rampDownCriticalSpeed(std::span<const double> speed, const std::vector<std::vector<double>>& y, std::size_t window,
                             double amplitude, std::size_t settle);

// Whether the ramp-down's premise holds: some wheelset still oscillates with at least
// `amplitude` in the first counted window (samples settle .. settle + window), i.e. the car
// hunts at the starting speed. When it does not, its critical speed lies above that speed.
bool rampDownHuntsAtStart(const std::vector<std::vector<double>>& y, std::size_t window, double amplitude, std::size_t settle);

// The ramp-down with EN 14363's instability criterion instead of an amplitude: the speed at the
// end of the last sliding-rms window (slidingRmsStability's `rms`, window of `window` samples)
// that starts at or after `settle` and exceeds its signal's limit — any of the signals (ΣY of
// every wheelset, lateral acceleration of every bogie frame), each with its own limit. Negative
// when no window exceeds.
double rampDownLimitExceededSpeed(std::span<const double> speed, const std::vector<std::vector<double>>& rms, const std::vector<double>& limits,
                                  std::size_t window, std::size_t settle);

// EN 14067-6 crosswind wheel-unloading criterion (shared/reference/aerodynamics.md §3): per
// running gear (bogie) the mean of ΔQ/Q0 over its windward wheels (one per wheelset), the running
// gear with the largest mean governs, the maximum over the record is taken. `unloading`: one series
// of ΔQ/Q0 per wheel in the car's wheel order (wheelset 0 left, wheelset 0 right, wheelset 1 left,
// …), already low-pass filtered (the cut-off is the caller's parameter); consecutive groups of
// `wheelsets_per_gear` wheelsets form a running gear (2 for the two bogies of a standard car). The
// windward side is taken per sample as the side with the larger mean unloading (the side the wind
// unloads; no wind direction is needed, and for a steady crosswind it is the windward side
// throughout). Returns per running gear its series of windward means.
std::vector<std::vector<double>> runningGearUnloading(const std::vector<std::vector<double>>& unloading, std::size_t wheelsets_per_gear = 2);

struct CrosswindUnloading {
  std::vector<double> gear_max;  // per running gear: max over the record of its windward mean
  double max = 0;                // the governing value
  std::size_t gear = 0;          // its running gear (0 = front)
  std::size_t sample = 0;        // the sample of the maximum
};
CrosswindUnloading crosswindUnloading(const std::vector<std::vector<double>>& unloading, std::size_t wheelsets_per_gear = 2);

}  // namespace hstsim::vehicle
