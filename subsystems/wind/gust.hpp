#pragma once
// Gusts as data (aerodynamics.md §4): the speed increment Δu (m/s, at the mean wind's
// reference height, along the mean wind) and the turn of the direction Δβ (rad) that a gust
// adds to the mean wind at time t and chainage s. Built once from the case; evaluation is a
// few flops (a table: a binary search), no allocation.
#include <string>
#include <utility>
#include <vector>

#include "subsystems/wind/wind_config.hpp"

namespace hstsim::wind {

class Gust {
 public:
  // Validates nothing (the config visitor does); `mean` gives ū for the Chinese hat and for
  // the spatial length ū·T of one_minus_cosine / iec_eog.
  Gust(const GustConfig& config, const MeanWindConfig& mean);

  struct Value {
    double speed = 0;      // m/s, increment along the mean wind at the reference height
    double direction = 0;  // rad, counter-clockwise turn of the wind direction
  };
  Value at(double t, double s) const;

  double peakIncrement() const { return amplitude_; }  // m/s
  double length() const { return length_; }            // m, one_minus_cosine / iec_eog spatial length
  const GustConfig& config() const { return config_; }
  void describe(std::vector<std::pair<std::string, std::string>>& out) const;

 private:
  GustConfig config_;
  double mean_speed_ = 0;
  double amplitude_ = 0;         // peak increment
  double length_ = 0;            // m (stationary one_minus_cosine / iec_eog)
  double a_t_ = 0, a_s_ = 0;     // Chinese hat: C_t 2π f_c (1/s), C_s 2π f_c/ū (1/m)
  std::vector<double> table_direction_rad_;
};

// The IEC 61400-1 extreme operating gust's shape, normalised to 1 at its peak ξ = 1/2:
// −0.37 sin(3πξ)(1 − cos 2πξ)/0.74 for ξ ∈ [0, 1], 0 outside (ξ = t/T).
double iecEogShape(double xi);
// ½(1 − cos 2πξ) on [0, 1], 0 outside.
double oneMinusCosineShape(double xi);

}  // namespace hstsim::wind
