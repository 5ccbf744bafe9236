#include "subsystems/line/delayed_fir.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hstsim::line {

SymmetricFir::SymmetricFir(const signal::IirFilter& causal, double tail) {
  // The impulse response long enough that its own tail is negligible: the poles decay at least
  // as fast as the slowest one, so doubling the length until the last half's |h| sum is below
  // tail² of the whole ends after a few doublings.
  std::vector<double> h;
  for (std::size_t n = 256;; n *= 2) {
    h.assign(n, 0.0);
    h[0] = 1.0;
    causal.filter(h, h);
    double all = 0, last = 0;
    for (std::size_t i = 0; i < n; ++i) all += std::abs(h[i]), last += i >= n / 2 ? std::abs(h[i]) : 0.0;
    if (last <= tail * tail * all) break;
    if (n > (std::size_t{1} << 24)) throw std::invalid_argument("SymmetricFir: the filter's impulse response does not decay");
  }
  const std::size_t n = h.size();
  std::vector<double> g(n, 0.0);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i + k < n; ++i) g[k] += h[i] * h[i + k];
  double total = g[0];
  for (std::size_t k = 1; k < n; ++k) total += 2.0 * std::abs(g[k]);
  std::size_t K = n - 1;
  double tail_sum = 0;
  while (K > 0 && tail_sum + 2.0 * std::abs(g[K]) <= tail * total) tail_sum += 2.0 * std::abs(g[K]), --K;
  taps_.assign(g.begin(), g.begin() + static_cast<std::ptrdiff_t>(K + 1));
}

DelayedFir::DelayedFir(const SymmetricFir& fir, std::size_t width)
    : fir_(&fir), width_(width), ring_(2 * fir.delay() + 1), x_(ring_, 0.0), tags_(ring_ * width, 0.0), out_tags_(width, 0.0) {}

std::size_t DelayedFir::slot(std::int64_t i) const { return static_cast<std::size_t>(i % static_cast<std::int64_t>(ring_)); }

bool DelayedFir::emit(std::int64_t j) {
  const auto K = static_cast<std::int64_t>(fir_->delay());
  if (j + K > count_ - 1 + held_) return false;
  const std::span<const double> g = fir_->taps();
  const double last = x_[slot(count_ - 1)];
  auto at = [&](std::int64_t m) { return m < 0 ? first_ : m >= count_ ? last : x_[slot(m)]; };
  double y = g[0] * at(j);
  for (std::int64_t k = 1; k <= K; ++k) y += g[static_cast<std::size_t>(k)] * (at(j - k) + at(j + k));
  y_ = y;
  std::copy_n(tags_.begin() + static_cast<std::ptrdiff_t>(slot(j) * width_), width_, out_tags_.begin());
  ++emitted_;
  return true;
}

bool DelayedFir::push(double x, std::span<const double> tags) {
  if (count_ == 0) first_ = x;
  x_[slot(count_)] = x;
  std::copy_n(tags.begin(), width_, tags_.begin() + static_cast<std::ptrdiff_t>(slot(count_) * width_));
  ++count_;
  held_ = 0;
  return emit(emitted_);
}

bool DelayedFir::drain() {
  if (emitted_ >= count_) {
    reset();
    return false;
  }
  held_ = std::max(held_, emitted_ + static_cast<std::int64_t>(fir_->delay()) - (count_ - 1));
  return emit(emitted_);
}

void DelayedFir::save(StateArchive& a, const std::string& key) const {
  a.putReals(key + "/x", x_);
  a.putReals(key + "/tags", tags_);
  a.putReal(key + "/first", first_);
  const std::int64_t n[3] = {count_, emitted_, held_};
  a.putInts(key + "/count", n);
}

void DelayedFir::load(const StateArchive& a, const std::string& key) {
  x_ = a.reals(key + "/x", static_cast<std::int64_t>(x_.size()));
  tags_ = a.reals(key + "/tags", static_cast<std::int64_t>(tags_.size()));
  first_ = a.real(key + "/first");
  const std::vector<std::int64_t>& n = a.ints(key + "/count", 3);
  count_ = n[0], emitted_ = n[1], held_ = n[2];
}

}  // namespace hstsim::line
