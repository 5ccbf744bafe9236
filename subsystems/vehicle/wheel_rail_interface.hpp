#pragma once
// What the car model needs from wheel–rail contact, as an interface the coupling library
// implements (coupling/wheel_rail/vehicle_contact.hpp). The contact is stiff (≈ 1 kHz,
// numerics.md), so it is evaluated inside the car's own integration, at every evaluation of the
// equations of motion, not exchanged once per macro step; the vehicle subsystem may include only
// core and other subsystems (docs/architecture.md), so it sees the contact through this class
// and the application hands it the implementation.
//
// Frames: the wheelset's track-following frame at its own chainage: x forward along the centre
// line, y to the LEFT in the plane of the (canted) track, z up, origin on the centre line at the
// top of the (undisturbed) rails. Wheel/rail 0 = left, 1 = right.
#include <array>
#include <limits>

namespace hstsim::vehicle {

using Vec3 = std::array<double, 3>;

// Motion of one rail under a wheel, in the wheelset's track frame: what the track gives the
// wheel. Rigid track with irregularities: the irregularity and its rate V·d/ds; a flexible track
// adds its rail deflection and velocity (coupling/track/cars_on_rails writes it).
// longitudinal_velocity is the rail material's velocity along the line at the contact (the
// running surface's, u̇ − h·ψ̇ of the flexible rail, at the fixed chainage): it enters the
// longitudinal creepage as the rail's part of the slip velocity (zero on rigid track).
struct RailMotion {
  double lateral = 0;            // m, + left
  double vertical = 0;           // m, + up
  double lateral_velocity = 0;   // m/s
  double vertical_velocity = 0;  // m/s
  double longitudinal_velocity = 0;  // m/s, + forward
};

// Wheelset pose and rates relative to its track frame (small angles).
struct WheelsetMotion {
  double speed = 0;          // V, m/s, forward speed of the frame
  double y = 0, z = 0;       // m: lateral, vertical displacement of the axle centre from its nominal position
  double roll = 0, yaw = 0;  // rad: roll about x (+ lifts the left wheel), yaw about z (+ nose left)
  double lateral_velocity = 0, vertical_velocity = 0;  // m/s
  double roll_rate = 0;      // rad/s, absolute about x (includes the frame's roll rate on cant ramps)
  double yaw_rate = 0;       // rad/s, absolute about z (includes the frame's V·κ on curves)
  double spin = 0;           // rad/s about the axle (+ rolling forward)
  // Factor on the contact's friction coefficient (a low-adhesion stretch of rail: wet, leaves);
  // 1 everywhere unless the car's user sets it (MultibodyTrain with traction).
  double friction_scale = 1.0;
  // Vertical approach of each wheel to its rail at the reference pose (q = 0): the Hertz
  // approach under the static wheel load, so that q = 0 is the static equilibrium.
  std::array<double, 2> static_approach{};
  std::array<RailMotion, 2> rail{};
};

struct WheelForces {
  Vec3 force{};              // on the wheel, track frame, N (sum over its contact points)
  double normal = 0;         // sum of the normal forces, N
  int points = 0;            // contact points carrying load (0: wheel lifted)
  // Lateral position of the contact on the rail head, from the rail profile's origin (the head's
  // centre line), track frame (+ left), the normal-force-weighted mean over the points: where a
  // flexible rail takes the wheel's force (its eccentricity twists the rail).
  double rail_contact_lateral = 0;  // m
  // Running safety. approach: the Hertz approach of the wheel's first contact point to its rail,
  // m (< 0 when the wheel is lifted: its vertical separation from the rail is −approach).
  // climb: radius of the highest loaded contact point over the centred wheelset's rolling
  // radius, m (how far the contact has climbed up the flange; 0 centred).
  double approach = 0;
  double climb = 0;
  // Rate of work of the tangential creep forces on the wheel's slip velocity relative to the
  // rail, summed over the points, W (≤ 0: the power dissipated in the contact is −creep_power).
  double creep_power = 0;
};

struct WheelsetForces {
  Vec3 force{}, moment{};    // on the wheelset, track frame; moment about the axle centre
  std::array<WheelForces, 2> wheel{};
  // The wheelset's lateral displacement relative to its rails (the contact's lookup position), m,
  // and whether it lay beyond the contact's lateral range (lateralRange()): then the forces are
  // those at the range's edge and the car records a derailment (flange climbed over).
  double lateral = 0;
  bool beyond_range = false;
};

class WheelRailContactModel {
 public:
  virtual ~WheelRailContactModel() = default;
  // Contact forces for the wheelset's motion. Must not allocate. A wheelset beyond the lateral
  // range is not an error (a derailment is a result): the forces are clamped at the range's edge
  // and out.beyond_range set. Throws std::runtime_error when the contact cannot be evaluated at
  // all (a non-finite state); the car names the wheelset and the time.
  virtual void evaluate(const WheelsetMotion& motion, WheelsetForces& out) const = 0;
  // Vertical approach (m) of a centred wheel whose whole contact force (normal and creep) carries
  // the vertical load (N), rolling at `speed` (m/s; 0: at rest, the normal force alone). The
  // rolling wheel's spin creep force has a vertical component at the contact angle, so at speed
  // the normal force carries a little less than the load.
  virtual double staticApproach(double wheel_load, double speed) const = 0;
  virtual double nominalRadius() const = 0;  // wheel radius at the profile origin (the axle height), m
  // Rolling radius of the centred wheelset (mean of both wheels), m: a wheelset rolling straight
  // without longitudinal creepage turns at V / rollingRadius().
  virtual double rollingRadius() const = 0;
  virtual double halfSpan() const = 0;  // b0: half the lateral distance between the centred wheelset's contact points, m
  // Running safety: the ± lateral range of wheelset positions the contact describes (m; beyond
  // it the flange has climbed over: a derailment), and the flange height (m, the wheel profile's
  // flange tip over the centred rolling radius: a wheel lifted further no longer overlaps the rail head).
  virtual double lateralRange() const { return std::numeric_limits<double>::infinity(); }
  virtual double flangeHeight() const { return std::numeric_limits<double>::infinity(); }
};

}  // namespace hstsim::vehicle
