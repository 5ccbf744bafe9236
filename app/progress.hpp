#pragma once
// Progress on stderr: on a terminal one updating line (simulated time, %, real-time factor,
// ETA); otherwise a plain line every 10 % or 30 s, so logs of batch runs stay short.
#include <chrono>

namespace hstsim::app {

class Progress {
 public:
  Progress(double t_start, double duration, bool enabled);
  void update(double t);  // cheap: looks at the clock only every 64 calls
  void finish();

 private:
  void print(double t, bool final);
  double t_start_, duration_;
  bool enabled_, tty_;
  long calls_ = 0;
  std::chrono::steady_clock::time_point wall0_, last_;
  int last_decile_ = 0;
  double t_ = 0;
};

}  // namespace hstsim::app
