#pragma once
// One wheelset state evaluated end to end: rigid contact geometry → normal contact with a
// prescribed vertical load per wheel (Hertz) → creepages from the rigid-body kinematics →
// creep forces → forces and moments on the wheels in the track frame.
//
// Frames. Track frame as in contact_geometry.hpp: x̂ forward, Ŷ left, Ẑ up; side 0 left
// (σ = +1), side 1 right (σ = −1); a contact angle δ > 0 leans the normal towards that wheel's
// flange, i.e. inboard. Contact frame of each contact point (right-handed, the same on both
// sides):
//   n   = (0, −σ sinδ, cosδ)    the rail's outward surface normal = direction of the normal force
//                               on the wheel; for δ > 0 it leans inboard, to the flange side (at
//                               flange contact it pushes the left wheel towards −Y, the right +Y)
//   t_x = x̂ − (x̂·n) n, normalised (= x̂ here, since n has no x component)
//   t_y = n × t_x = (0, cosδ, σ sinδ): "lateral", towards +Y (left) on both wheels.
//
// Creepages (of the wheel relative to the rail; the rail at rest but for its longitudinal
// material velocity WheelsetKinematics::railLongitudinalVelocity), exactly from the rigid-body motion
// of the parametrisation P = C + Rx(φ) Rz(ψ) p of contact_geometry.hpp:
//   v = v_C + ω × (P − C),  v_C = (V, ẏ, ż),  ω = φ̇ x̂ + ψ̇ Rx(φ)Ẑ + Ω a,  a = Rx(φ)Rz(ψ)ŷ
//   ξ = v·t_x / V,  η = v·t_y / V,  φ_spin = ω·n / V  [1/m].
// (ω is the time derivative of that rotation; with φ̇ = 0 it differs from ψ̇ Ẑ + Ω a only by
// ψ̇ (Rx(φ)Ẑ − Ẑ) = O(ψ̇ φ).) Ω > 0 rolls forward (rotation about +Y takes the lowest point
// backwards), so straight rolling at radius r gives ξ = 1 − rΩ/V; a yaw ψ gives η ≈ −ψ cosδ;
// the cone gives the spin −σ sinδ Ω/V.
//
// Sign convention relative to the creep-force models (creep_force.hpp, Kalker's): the creepage
// is the slip velocity of the WHEEL over the rail divided by V, and CreepForce (fx, fy, mz) is
// the force (and moment about n) on the WHEEL in the same (t_x, t_y, n) frame, opposing that
// slip (Fx = −G c² C11 ξ, …). This is the frame those models assume: FASTSIM (fastsim.cpp)
// takes the rigid slip at patch point (x, y) as (ξ − φ y, η + φ x) with the leading edge at
// x = +a, i.e. the velocity of the wheel material relative to the rail for a spin ω·n about the
// normal of the right-handed (t_x, t_y, n) — exactly the definitions above. So a driven wheel
// (rΩ > V, ξ < 0) gets Fx > 0, and a wheelset yawed to the left (ψ > 0, η < 0) gets Fy > 0: it
// steers the way it points. On a tread with δ > 0 the spin (−σ sinδ/r0) gives the left wheel a
// spin force along +t_y and the right one along −t_y, i.e. towards the field side on both.
//
// Normal contact (prescribed vertical load Q per wheel). From the rigid pose (ContactGeometry::
// solve, both wheels touching), each wheel w is taken to approach its rail VERTICALLY by δ_w,
// independently of the other wheel and without moving its contact points. Contact point i,
// whose vertical gap at the rigid pose is g_i (= −ContactPoint::penetration: 0 for the main
// point, ≥ 0 for a second point within ContactOptions::twoPointTolerance), then has the normal
// penetration (δ_w − g_i) cosδ_i — the vertical approach projected on the normal; first order
// in the approach (tens of µm at 10–100 kN, against profile radii of 10 mm and more), so the
// change of the contact point and angle with the approach is neglected — and the Hertz force
// H_i = HertzContact(curvatures of i).fromPenetration(that).
// Two points: the second has a rim r (ContactPoint::rim: the highest gap between the two points
// on the wheel). For δ_w ≤ r the two penetrated regions are apart: N_i = H_i(δ_w − g_i). Beyond
// the rim they merge into one region, which no point-contact theory describes; its load
// increment is shared by the depths of the two basins below the rim,
//   N_i = H_i(r − g_i) + w_i [H_i(δ_w − g_i) − H_i(r − g_i)],  w_i = (r − g_i) / Σ_j (r − g_j).
// Why: on flat, nearly conformal treads (S1002 / UIC60 1:40 at 1353 mm back-to-back: a rim only
// 4 µm above the tread and flange-root points at their jump, against a 0.1 mm approach) a local
// minimum of the gap is born or dies (saddle-node) well inside the approach, and two independent
// Hertz patches then switch on or off with tens of kN (+37 kN, −113 kN at the static load) and
// jump again where the points swap roles. With the rule the loads are continuous in δ_w and the
// pose everywhere: a point being born or dying has a zero basin (w → 0, H_i(r − g_i) → 0), the
// pair is symmetric, and a single point keeps the plain Hertz force. Not a validated conformal
// contact model (Kik–Piotrowski or a discretised patch would be): the merged share is an
// interpolation between the two Hertz stiffnesses, chosen once, not fitted.
// The patch of each point is HertzContact::fromForce(N_i).
// Vertical balance: the WHOLE contact force carries the prescribed load, normal and tangential,
//   Q = Σ_i (N_i cosδ_i + σ sinδ_i Fy_i)   (the vertical component of N n + Fx t_x + Fy t_y),
// because t_y = (0, cosδ, σ sinδ) is inclined with the contact plane: at a flange (δ ≈ 1.2 rad)
// a lateral creep force of 0.2–0.3 N lifts or pushes down the wheel by 20–30 % of N. (Nadal's
// notation, for the flange wheel: Q = N cosδ − T sinδ, Y = N sinδ + T cosδ, T = −σ Fy the
// tangential force on the wheel down the flange, Y the force on the rail, outward.) An outer
// iteration on P = Σ N_i cosδ_i: for a given P, δ_w solves Σ_i N_i(δ_w) cosδ_i = P (monotone
// increasing in δ_w; bracketed Newton to 1e-13 relative in the force), the creep forces follow
// from those patches, and P is found by bracketed Illinois iteration so that the resultant's
// vertical component WheelResult::force[2] equals Q to 1e-12 Q (bracket [0, Q] when the creep
// forces lift the wheel, else widened by doubling). Where the creep forces pull the wheel down a
// steep flank (friction down the flange with μ tanδ ≥ 1, e.g. μ = 0.9 with the wheelset yawed
// away from the rail) a saturated patch cannot carry Q at all: the balance is reached only at
// normal forces large enough for the patch to unsaturate (F_linear ∝ N^(2/3)) — meganewtons for
// 10 kN, a wedged flange the rigid pose does not describe; the result says so by its size. No
// root up to 2^60 Q: std::invalid_argument.
// (Up to the wheelset-contact issue 14 the balance was Σ N_i cosδ_i = Q, without the creep
// forces: on S1002 / UIC60 1:40 at y = 6.5 mm, ψ = 15.6 mrad, 10 kN, μ = 0.3 the flange wheel then
// carried 15.2 kN vertically. docs/validation.md has the before/after figures.)
// The prescribed-APPROACH evaluation (evaluateApproach, the dynamic vehicle) needs no iteration:
// the approach fixes the normal forces, and the creep forces' vertical components are in the
// resultant the car's equations of motion receive (WheelResult::force).
// Limitation: the pose is the RIGID one, so once the flange touches, the rigid wheel rides on
// its flange and the tread is lifted — unless the tread is a second local minimum within
// twoPointTolerance (the vehicle's table: within 1 mm) it has no point and carries nothing,
// where elastic contact would share the load.
// Q = 0, or a wheel with no contact (count 0, "lifted"), gives zero forces.
#include <array>

#include "coupling/wheel_rail/contact_geometry.hpp"
#include "coupling/wheel_rail/creep_force.hpp"
#include "coupling/wheel_rail/hertz.hpp"
#include "coupling/wheel_rail/kalker.hpp"

namespace hstsim::wheel_rail {

using Vec3 = std::array<double, 3>;

struct WheelsetKinematics {
  double speed = 0;             // V ≥ 0, forward, m/s; V = 0: creepages and creep forces are 0
  double lateralVelocity = 0;   // ẏ, m/s
  double yawRate = 0;           // ψ̇, rad/s
  double verticalVelocity = 0;  // ż, m/s (0 on rigid track at constant y)
  double rollRate = 0;          // φ̇, rad/s (0 on rigid track at constant y)
  // Ω about the axle, rad/s, + rolling forward. Negative (the default) means V/r0, r0 the
  // nominal radius of TrackWheelsetGeometry (a locked wheel is Ω = 0).
  double spinVelocity = -1.0;
  // Velocity of each rail's material along the line at its wheel's contact (+ forward, m/s; a
  // flexible rail's running surface): the rail's part of the slip velocity, so the longitudinal
  // creepage is ((wheel material velocity) − this)·t_x / V. 0: the rail at rest (rigid track).
  std::array<double, 2> railLongitudinalVelocity{};
  // Creep regularisation near standstill: the creepages are referred to max(V, this) (m/s), so
  // below it the creep force is a law in the slip velocity itself (f11 Δv / floor, saturating
  // at the friction limit) and stays bounded as V → 0. 0: none (the creepages per unit V).
  double creepSpeedFloor = 0;
};

struct PointResult {
  ContactPoint geometry;          // from the rigid contact (yRail, angle, radius, curvatures …)
  double gap = 0;                 // vertical gap g_i at the rigid pose, m
  double normalPenetration = 0;   // (δ_w − g_i) cosδ_i, m (≤ 0: not loaded)
  Vec3 position{};                // contact point (on the wheel) relative to the wheelset centre C, track frame, m
  Vec3 tx{}, ty{}, n{};           // contact frame, track components
  Vec3 slipVelocity{};            // velocity of the wheel material at the contact point relative to the rail's (its railLongitudinalVelocity), m/s
  Creepage creepage;              // ξ, η, φ (1/m)
  ContactPatch patch;             // a, b, N, δ, p0
  CreepForce creep;               // Fx, Fy, Mz on the wheel, contact frame
  Vec3 force{};                   // Fx t_x + Fy t_y + N n, on the wheel, track frame, N
  Vec3 moment{};                  // about C: position × force + Mz n, N·m
};

struct WheelResult {
  // Contact points taken from the geometry (0: lifted or Q = 0). A second point whose gap the
  // approach δ_w does not close has the zero patch and zero forces.
  int count = 0;
  std::array<PointResult, 2> points{};
  double verticalLoad = 0;        // Q, N: prescribed (= force[2]), or by approach Σ N_i cosδ_i
  double approach = 0;            // δ_w, m
  Vec3 force{}, moment{};         // sums over the points (moment about C)
};

struct WheelsetResult {
  bool valid = false;             // ContactState::valid of the rigid contact (two-sided)
  WheelsetPose pose;              // rigid pose
  std::array<WheelResult, 2> wheel{};  // [0] left, [1] right
  Vec3 force{}, moment{};         // sums over both wheels (moment about C)
};

class WheelsetContact {
 public:
  // wheelOffset: |Y| of the wheel profile origins (ContactGeometry::wheelOffset()), m;
  // nominalRadius r0, m (for the default Ω = V/r0). material: for Hertz — use the one the
  // CreepForceModel was built with. The model is copied (its FASTSIM grid is built once).
  WheelsetContact(double wheelOffset, double nominalRadius, const CreepForceModel& model, const Material& material = {});
  // The same, offsets from a contact geometry.
  WheelsetContact(const ContactGeometry& geometry, const CreepForceModel& model, const Material& material = {});

  // Online: rigid contact from geometry.solve(y, yaw).
  WheelsetResult evaluate(const ContactGeometry& geometry, double y, double yaw, const WheelsetKinematics& kinematics,
                          const std::array<double, 2>& verticalLoad, double friction) const;
  // From the precomputed table (yaw 0): table.lookup(y); outside the table: valid = false and
  // zero forces (the lookup is clamped, its geometry belongs to another y).
  WheelsetResult evaluate(const ContactTable& table, double y, const WheelsetKinematics& kinematics,
                          const std::array<double, 2>& verticalLoad, double friction) const;
  // From a given contact state (pose and contact points; the gaps of its points need not be
  // zero). Every wheel with points is loaded, whatever rigid.valid says (it is copied to the
  // result). Allocates nothing. Throws std::invalid_argument for a negative or non-finite load,
  // V < 0, μ < 0 (from the creep model, once a patch is loaded) or curvatures for which Hertz
  // has no solution.
  WheelsetResult evaluate(const ContactState& rigid, const WheelsetKinematics& kinematics,
                          const std::array<double, 2>& verticalLoad, double friction) const;

  // The same with a prescribed vertical approach δ_w per wheel (m) instead of the load: each
  // point i of wheel w is loaded by Hertz at the normal penetration (δ_w − g_i) cosδ_i, two
  // merged points by the rim rule above (the dynamic vehicle, whose wheelset z and roll give the approach); WheelResult::verticalLoad is
  // then the Σ N_i cosδ_i this gives. A wheel whose points all stay open carries nothing. The
  // patch shapes come from a HertzShapeTable (1e-9 of the exact solve, no iteration).
  // friction_scale: factor on the creep model's friction (creep_force.hpp).
  WheelsetResult evaluateApproach(const ContactState& rigid, const WheelsetKinematics& kinematics,
                                  const std::array<double, 2>& approach, double friction, double friction_scale = 1.0) const;

  const CreepForceModel& creepModel() const { return model_; }
  const Material& material() const { return material_; }
  double nominalRadius() const { return nominalRadius_; }

 private:
  WheelsetResult solve(const ContactState& rigid, const WheelsetKinematics& kinematics, const std::array<double, 2>& normal,
                       bool byApproach, double friction, double friction_scale = 1.0) const;
  double wheelOffset_, nominalRadius_;
  CreepForceModel model_;
  Material material_;
  HertzShapeTable shapes_;  // patch shapes for evaluateApproach (the time loop)
};

}  // namespace hstsim::wheel_rail
