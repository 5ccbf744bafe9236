#pragma once
// Track-following (trajectory) frames of the line (seed §2.1): a frame with its origin on the
// centre line at rail-top level at chainage s, x along the tangent, y left in the canted track
// plane, z normal to it, moving along the line at the speed V. The car model places every body
// in its own frame; a train places the carbodies of neighbouring cars the same way.
#include <array>

#include "subsystems/line/alignment.hpp"
#include "subsystems/vehicle/wheel_rail_interface.hpp"

namespace hstsim::vehicle {

using Mat3 = std::array<std::array<double, 3>, 3>;

struct TrackFrame {
  line::AlignmentPoint geometry;
  Vec3 omega{}, domega{};  // angular velocity of the frame and its rate, own axes
  Vec3 a0{};               // acceleration of the origin, own axes
  Vec3 g{};                // gravity, own axes
  Mat3 rotation{};         // frame axes in the plan/elevation system (columns)
};

// The frame at the line point G moving at V with the rate of speed dV:
// ω_f = V (−φ', −κ sinφ − z'', κ cosφ) (the cant rolls the frame by −φ about x),
// ω̇_f = (0, 0, V² κ' cosφ) + dV/V ω_f, a_O = (dV, V²(κ cosφ − z'' sinφ), V²(κ sinφ + z'' cosφ)).
TrackFrame trackFrame(const line::AlignmentPoint& G, double V, double dV);

// Placement of `frame` relative to the reference frame `ref`, in the reference frame's axes:
// origin offset e minus the nominal offset (nominal_dx, 0, 0), its rate, the small relative
// rotation and its rate (exact from the line geometry, first order in the rotation).
struct FramePlacement {
  Vec3 e{}, de{}, dtheta{}, ddtheta{};
};
FramePlacement placeRelative(const TrackFrame& ref, const TrackFrame& frame, double nominal_dx, double V);

// Small-vector helpers shared by the multibody models.
inline Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 scale(double s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline Vec3 cross(const Vec3& a, const Vec3& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }

}  // namespace hstsim::vehicle
