#pragma once
// The report's zero-phase filters, online. `hstsim report` filters a whole record forward and
// backward with a causal Butterworth filter (signal::IirFilter::filtfilt): away from the record's
// ends its output is the record convolved with the autocorrelation g[k] = Σ_n h[n] h[n+|k|] of the
// causal filter's impulse response h — an even, hence linear-phase with zero delay, FIR of infinite
// length whose gain is |H|² exactly. SymmetricFir keeps g up to the lag K beyond which the sum of
// |g| is below `tail` of the whole (the poles' decay makes K finite: ≈ 0.3 s for the 20 Hz
// fourth-order low-pass); DelayedFir evaluates it from a ring buffer K samples late, so an
// output row's filtered value is known K rows after it. Samples before the first and after the
// last are held at the first / last value (the report instead reflects the record about its end
// values): the two differ only within K samples of a record's ends.
// No allocation after construction: push() and its state are fixed-size; the state is what a
// checkpoint keeps, so a restarted run filters on bit for bit.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "hstsim/core/signal.hpp"
#include "hstsim/core/state_archive.hpp"

namespace hstsim::line {

class SymmetricFir {
 public:
  SymmetricFir() : taps_{1.0} {}  // the identity (no filter)
  // The filtfilt equivalent of `causal`: taps g[0..K] (g[−k] = g[k]).
  explicit SymmetricFir(const signal::IirFilter& causal, double tail = 1e-12);
  std::size_t delay() const { return taps_.size() - 1; }  // K
  std::span<const double> taps() const { return taps_; }

 private:
  std::vector<double> taps_;
};

// One channel of a symmetric FIR with `width` tags carried along with each sample (the sample's
// bins, its time): push(x, tags) returns true when the sample K pushes back is filtered, then
// y() and tags() are that sample's.
class DelayedFir {
 public:
  DelayedFir() = default;
  DelayedFir(const SymmetricFir& fir, std::size_t width);
  bool push(double x, std::span<const double> tags);
  // After the last sample: push its value again (with its tags) so the pending samples come
  // out; returns false once none is pending. The channel then starts afresh (reset()).
  bool drain();
  void reset() { count_ = 0, emitted_ = 0; }
  double y() const { return y_; }
  std::span<const double> tags() const { return std::span<const double>(out_tags_); }
  bool empty() const { return count_ == 0; }

  void save(StateArchive& a, const std::string& key) const;
  void load(const StateArchive& a, const std::string& key);

 private:
  std::size_t slot(std::int64_t i) const;  // ring index of sample i
  bool emit(std::int64_t j);               // filters sample j if all its neighbours are in
  const SymmetricFir* fir_ = nullptr;
  std::size_t width_ = 0, ring_ = 0;
  std::vector<double> x_, tags_, out_tags_;
  std::int64_t count_ = 0;    // samples pushed (drained ones not counted)
  std::int64_t emitted_ = 0;  // samples filtered
  std::int64_t held_ = 0;     // drain pushes since the last sample
  double first_ = 0;         // sample 0: the value before it
  double y_ = 0;
};

}  // namespace hstsim::line
