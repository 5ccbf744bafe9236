#pragma once
// The air the line's structures move through (issue 16; shared/reference/aerodynamics.md).
// One WindField per case: every subsystem that feels wind (the cars, the pantographs, the
// catenary wires, the viaduct deck) samples the same field, so they all see the same air.
//
// Axes: the line's track axes as everywhere in hstsim — x along increasing chainage (the
// direction of travel), y to the LEFT in the track plane, z up. The wind direction β_w is the
// angle from the direction of travel to the direction the wind comes FROM, counter-clockwise
// seen from above: 0 = head wind, 90° = crosswind from the left (lee side right), 180° = tail
// wind, 270° = crosswind from the right. A mean wind of speed U from β_w moves the air with
// velocity −U·(cos β_w, sin β_w, 0). aerodynamics.md §0 puts y towards the lee side; the car's
// aerodynamic loads convert (coupling code), the field does not.
//
// Models hold no state (Drake): a field is built once from the case (a turbulent field is
// synthesised from its seed at start-up) and is then only evaluated, from any thread; a
// checkpoint needs nothing of it, and a restarted run rebuilds the same field from the case.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "subsystems/wind/wind_config.hpp"

namespace hstsim::wind {

struct AirVelocity {
  double x = 0, y = 0, z = 0;  // m/s, track axes (x along chainage, y left, z up)
};

class WindField {
 public:
  virtual ~WindField() = default;
  // Air velocity at time t (s), chainage s (m) and height z (m) above the ground at that
  // chainage (on a viaduct: the deck's height above the ground plus the height above the deck).
  virtual AirVelocity velocity(double t, double s, double z) const = 0;
  // Its time-independent part (the mean wind), for static equilibria and the run-in.
  virtual AirVelocity mean(double s, double z) const = 0;
  // Provenance written as results-file attributes: (key, value) pairs naming the model, its
  // parameters and its seed, so that a run can be reproduced from its results.
  virtual std::vector<std::pair<std::string, std::string>> describe() const = 0;
};

// Apparent wind on a body moving along +x at `speed` (m/s) with lateral velocity
// `lateral_velocity` (m/s, +y = left) through air moving at `air`:
//   relative air velocity w = air − (speed, lateral_velocity, 0),
//   magnitude U_rel = |w| (horizontal part; the vertical part does not enter the yaw angle),
//   yaw ψ = atan2(|w_y|, −w_x) ∈ [0, π], the angle between the oncoming relative air and the
//   body's axis (aerodynamics.md §1: ψ = atan2(U sin β_w, v + U cos β_w) for the mean wind);
//   from_left = true when the relative air comes from the left (w_y < 0), i.e. the lee side is
//   the right-hand side.
struct ApparentWind {
  double speed = 0;   // m/s, U_rel (horizontal)
  double yaw = 0;     // rad, ψ ∈ [0, π]
  bool from_left = true;
  double wx = 0, wy = 0, wz = 0;  // m/s, the relative air velocity w itself
};
ApparentWind apparentWind(double speed, const AirVelocity& air, double lateral_velocity = 0.0);

// The height profile of the mean wind speed: U(z) = U_ref·f(z)/f(z_ref).
double meanSpeedAt(const MeanWindConfig& mean, double z);

// A wind that does not vary in time: the mean wind of the case, uniform along the line.
class SteadyWind final : public WindField {
 public:
  explicit SteadyWind(const MeanWindConfig& mean);
  AirVelocity velocity(double t, double s, double z) const override;
  AirVelocity mean(double s, double z) const override;
  std::vector<std::pair<std::string, std::string>> describe() const override;

 private:
  MeanWindConfig config_;
  double cos_, sin_;
};

class Gust;
class TurbulentField;

// The case's wind: the mean wind, plus the gust (along the mean wind, turning its direction if
// the gust says so) and the turbulent fluctuation (gust.hpp, turbulent_field.hpp):
//   speed(t, s, z) = U(z) + Δu(t, s)·f(z)/f(z_ref),   direction β_w + Δβ(t, s)   (horizontal)
//   air = −speed·(cos β, sin β, 0) + u'·e_u + v'·e_v + w'·e_z,
// with e_u = −(cos β_w, sin β_w) the mean wind's direction of motion and e_v = (sin β_w,
// −cos β_w) = e_u turned by +90° (counter-clockwise seen from above). f(z) is the mean profile's shape (meanSpeedAt with speed 1): the gust scales with
// height like the mean wind. The turbulence is synthesised in the constructor (start-up).
class CaseWind final : public WindField {
 public:
  explicit CaseWind(const WindConfig& config);
  ~CaseWind() override;
  AirVelocity velocity(double t, double s, double z) const override;
  AirVelocity mean(double s, double z) const override;
  std::vector<std::pair<std::string, std::string>> describe() const override;

  const Gust* gust() const { return gust_.get(); }
  const TurbulentField* turbulence() const { return turbulence_.get(); }

 private:
  WindConfig config_;
  MeanWindConfig shape_;  // the mean profile with speed 1
  SteadyWind steady_;
  double beta_, cos_, sin_;
  std::unique_ptr<Gust> gust_;
  std::unique_ptr<TurbulentField> turbulence_;
};

// The case's wind field: the mean wind, plus what the case adds to it (gusts, turbulence).
// Validates the configuration (InputError naming the key under "wind").
std::unique_ptr<WindField> makeWindField(const WindConfig& config);

}  // namespace hstsim::wind
