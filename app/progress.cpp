#include "app/progress.hpp"

#include <cstdio>

#include <unistd.h>

namespace hstsim::app {

Progress::Progress(double t_start, double duration, bool enabled)
    : t_start_(t_start), duration_(duration), enabled_(enabled), tty_(isatty(STDERR_FILENO) != 0),
      wall0_(std::chrono::steady_clock::now()), last_(wall0_), t_(t_start) {}

void Progress::update(double t) {
  t_ = t;
  if (!enabled_ || (++calls_ & 63) != 0) return;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  const int decile = static_cast<int>(10 * (t - t_start_) / duration_);
  if (tty_ ? since >= 0.2 : (decile > last_decile_ || since >= 30.0)) {
    last_ = now;
    last_decile_ = decile;
    print(t, false);
  }
}

void Progress::finish() {
  if (enabled_ && tty_) print(t_, true);
}

void Progress::print(double t, bool final) {
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
  const double done = t - t_start_;
  const double frac = duration_ > 0 ? done / duration_ : 1.0;
  const double rtf = wall > 0 ? done / wall : 0.0;
  const double eta = rtf > 0 ? (duration_ - done) / rtf : 0.0;
  if (tty_) {
    std::fprintf(stderr, "\r  t = %10.4f s  %5.1f %%  %7.2fx real time  ETA %6.0f s %s", t, 100 * frac, rtf, eta,
                 final ? "" : "   ");
  } else {
    std::fprintf(stderr, "progress: t = %.4f s (%.0f %%), %.2fx real time, ETA %.0f s\n", t, 100 * frac, rtf, eta);
  }
  std::fflush(stderr);
}

}  // namespace hstsim::app
