#include "coupling/wheel_rail/vehicle_contact.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "coupling/wheel_rail/conicity.hpp"
#include "coupling/wheel_rail/kalker.hpp"
#include "coupling/wheel_rail/profile.hpp"
#include "coupling/wheel_rail/table_cache.hpp"

namespace hstsim::wheel_rail {
namespace {

ContactGeometry makeGeometry(const VehicleContactConfig& c) {
  TrackWheelsetGeometry g;
  g.gauge = c.gauge;
  g.gaugeDepth = c.gauge_depth;
  g.flangeBack = c.flange_back;
  g.rollingCircleFromFlangeBack = c.rolling_circle_from_flange_back;
  g.nominalRadius = c.nominal_radius;
  return ContactGeometry(loadProfile(c.wheel_profile), loadProfile(c.rail_profile, c.rail_cant), g);
}

}  // namespace

CreepForceModel makeCreepModel(const VehicleContactConfig& c, const Material& material) {
  switch (c.creep) {
    case VehicleCreepModel::kPolachDry: return CreepForceModel(CreepModel::Polach, material, PolachParameters::dry());
    case VehicleCreepModel::kPolachWet: return CreepForceModel(CreepModel::Polach, material, PolachParameters::wet());
    case VehicleCreepModel::kKalker: return CreepForceModel(CreepModel::KalkerLinear, material);
    case VehicleCreepModel::kShenHedrickElkins: return CreepForceModel(CreepModel::ShenHedrickElkins, material);
    case VehicleCreepModel::kFastsim: return CreepForceModel(CreepModel::Fastsim, material);
  }
  throw std::logic_error("makeCreepModel: unknown model");
}

TableVehicleContact::TableVehicleContact(const VehicleContactConfig& config, const Material& material)
    : config_(config),
      geometry_(makeGeometry(config)),
      table_(cachedContactTable(geometry_, config.table_range, config.table_step, TableCache::fromEnvironment())),
      contact_(geometry_, makeCreepModel(config, material), material),
      z0_(table_.lookup(0.0).pose.z) {
  const ContactState c = table_.lookup(0.0);
  r0_ = 0.5 * (c.wheel[0].points[0].radius + c.wheel[1].points[0].radius);
  // The flange tip over the centred wheelset's rolling radius (profile z: radius increase over
  // the nominal radius at the profile origin).
  const Profile wheel = loadProfile(config.wheel_profile);
  flange_height_ = config.nominal_radius + *std::max_element(wheel.points().z.begin(), wheel.points().z.end()) - r0_;
  b0_ = geometry_.wheelOffset() + 0.5 * (c.wheel[0].points[0].yWheel + c.wheel[1].points[0].yWheel);
}

double TableVehicleContact::staticApproach(double wheel_load, double speed) const {
  // Centred and rolling at `speed` as the time-domain contact sees the car at q = 0 (spin
  // V / rollingRadius()); the prescribed-load solve balances the whole contact force against the
  // load. At rest (V = 0) there is no creepage, only the normal contact.
  WheelsetKinematics k;
  k.speed = speed;
  k.spinVelocity = speed / r0_;
  const WheelsetResult r = contact_.evaluate(table_.lookup(0.0), k, {wheel_load, wheel_load}, config_.friction);
  return 0.5 * (r.wheel[0].approach + r.wheel[1].approach);
}

void TableVehicleContact::evaluate(const vehicle::WheelsetMotion& m, vehicle::WheelsetForces& out) const {
  const auto& rl = m.rail[0];
  const auto& rr = m.rail[1];
  const double y_rail = m.y - 0.5 * (rl.lateral + rr.lateral);
  if (!std::isfinite(y_rail)) throw std::runtime_error("wheelset lateral displacement relative to the rails is not finite");
  // Beyond the table the flange has climbed over (a derailment, recorded by the car): the forces
  // are those at the table's edge, so the step still completes.
  out.lateral = y_rail;
  out.beyond_range = std::abs(y_rail) > config_.table_range;
  const double y = out.beyond_range ? std::copysign(config_.table_range, y_rail) : y_rail;
  ContactState s = table_.lookup(y);
  const double b0 = table_.nominalHalfSpan();
  std::array<double, 2> approach{};
  for (int side = 0; side < 2; ++side) {
    const WheelContact& w = s.wheel[side];
    if (w.count == 0) continue;
    const double sigma = side == 0 ? 1.0 : -1.0;
    const double Yc = sigma * (geometry_.wheelOffset() + w.points[0].yWheel);  // contact point, lateral from the axle centre
    const double touching = (s.pose.z - z0_) + Yc * s.pose.roll + m.rail[side].vertical;
    approach[side] = m.static_approach[side] + touching - (m.z + Yc * m.roll);
    // A second point has its own lever: the wheelset's roll away from the table's rigid roll
    // closes its gap by (Y2 − Yc)(roll_table − roll) more than the first point's. Folded into its
    // gap, so that the approach of each point does not depend on which one the table lists
    // first (the two swap at a contact-point jump).
    for (int i = 1; i < w.count; ++i) {
      const double Yi = sigma * (geometry_.wheelOffset() + w.points[i].yWheel);
      const double shift = (Yi - Yc) * (s.pose.roll - m.roll);
      // The rim lies between the two points (its position is not stored). Where a point is born
      // or dies (a saddle-node of the gap) the rim sits on that point, and its basin below the
      // rim must stay empty there under any roll, or the rim rule loads a vanishing point and
      // the wheel's force steps (tens of kN at 0.1 mm approach and a mrad of roll away from the
      // table's; issue 19, the line's curves). So the rim's lever goes to the point whose basin
      // closes: Y_rim = (b_i Y_c + b_c Y_i) / (b_c + b_i), with b the rigid basins' depths below
      // the rim. Symmetric in the two points (the same approach whichever the table lists first)
      // and midway for equal basins. It holds while the roll's shift stays below the dying or
      // born point's rigid gap (S1002 / UIC60 1:40 at 1353 mm: 10 µm / 7.4 mm = 1.4 mrad at the
      // death, 3.1 mrad at the birth): beyond, the tilted gap's minimum lives past the table's
      // event, which the table at its rigid roll does not hold, and a step remains.
      const double bc = w.points[0].penetration - w.points[i].rim, bi = w.points[i].penetration - w.points[i].rim;
      const double toward = bc + bi > 0.0 ? bc / (bc + bi) : 0.5;
      s.wheel[side].points[i].penetration += shift;
      s.wheel[side].points[i].rim += toward * shift;
    }
  }
  s.pose.y = y;
  s.pose.roll = m.roll;
  s.pose.yaw = m.yaw;
  WheelsetKinematics k;
  k.speed = m.speed;
  k.lateralVelocity = m.lateral_velocity - 0.5 * (rl.lateral_velocity + rr.lateral_velocity);
  k.verticalVelocity = m.vertical_velocity - 0.5 * (rl.vertical_velocity + rr.vertical_velocity);
  k.rollRate = m.roll_rate - (rl.vertical_velocity - rr.vertical_velocity) / (2.0 * b0);
  k.yawRate = m.yaw_rate;
  k.spinVelocity = m.spin;
  k.railLongitudinalVelocity = {rl.longitudinal_velocity, rr.longitudinal_velocity};
  k.creepSpeedFloor = config_.creep_speed_floor;
  const WheelsetResult r = contact_.evaluateApproach(s, k, approach, config_.friction, m.friction_scale);
  out.force = r.force;
  out.moment = r.moment;
  for (int side = 0; side < 2; ++side) {
    const WheelResult& w = r.wheel[side];
    out.wheel[side].force = w.force;
    double N = 0, Ny = 0;
    int loaded = 0;
    for (int i = 0; i < w.count; ++i) {
      N += w.points[i].patch.normal_force;
      Ny += w.points[i].patch.normal_force * w.points[i].geometry.yRail;
      loaded += w.points[i].patch.normal_force > 0.0 ? 1 : 0;
    }
    out.wheel[side].normal = N;
    out.wheel[side].points = loaded;
    // Profile y is outward: + left on the left rail, + right on the right one.
    const double y_rail = N > 0.0 ? Ny / N : (w.count > 0 ? w.points[0].geometry.yRail : 0.0);
    out.wheel[side].rail_contact_lateral = (side == 0 ? 1.0 : -1.0) * y_rail;
    out.wheel[side].approach = approach[side];
    double climb = s.wheel[side].count > 0 ? s.wheel[side].points[0].radius - r0_ : 0.0;
    for (int i = 0; i < w.count; ++i)
      if (w.points[i].patch.normal_force > 0.0) climb = std::max(climb, s.wheel[side].points[i].radius - r0_);
    out.wheel[side].climb = climb;
    double power = 0;
    for (int i = 0; i < w.count; ++i) {
      const PointResult& p = w.points[i];
      const Vec3& u = p.slipVelocity;
      power += p.creep.fx * (u[0] * p.tx[0] + u[1] * p.tx[1] + u[2] * p.tx[2]) + p.creep.fy * (u[0] * p.ty[0] + u[1] * p.ty[1] + u[2] * p.ty[2]);
    }
    out.wheel[side].creep_power = power;
  }
}

namespace {
Curvatures centredCurvatures(const TableVehicleContact& c) {
  const ContactState centred = c.table().lookup(0.0);
  const ContactPoint& p = centred.wheel[0].points[0];
  return {p.curvWheelRolling, p.curvWheelLateral, p.curvRailRolling, p.curvRailLateral};
}
}  // namespace

LinearVehicleContact::LinearVehicleContact(const TableVehicleContact& contact, double A, const Material& material)
    : contact_(contact), material_(material), hertz_(centredCurvatures(contact), material) {
  if (!(A > 0)) throw std::invalid_argument("LinearVehicleContact: the amplitude must be > 0");
  const ContactTable& t = contact.table();
  lambda_ = equivalentConicity(t, A);
  const KinematicPoint k = kinematicAt(t, A);
  eps_ = k.deltaAngle / (2.0 * A);
  rho_ = k.roll / A;
  delta0_ = t.lookup(0.0).wheel[0].points[0].angle;
}

void LinearVehicleContact::evaluate(const vehicle::WheelsetMotion& m, vehicle::WheelsetForces& out) const {
  const double V = m.speed, r0 = contact_.rollingRadius(), b0 = contact_.halfSpan();
  const auto& rl = m.rail[0];
  const auto& rr = m.rail[1];
  const double y = m.y - 0.5 * (rl.lateral + rr.lateral);
  const double vy = m.lateral_velocity - 0.5 * (rl.lateral_velocity + rr.lateral_velocity);
  const double roll_rate = m.roll_rate - (rl.vertical_velocity - rr.vertical_velocity) / (2.0 * b0);
  const double c0 = std::cos(delta0_);
  out = {};
  for (int side = 0; side < 2; ++side) {
    const double sigma = side == 0 ? 1.0 : -1.0;
    // Static patch (creep coefficients) and the linearised normal force.
    const double d0 = m.static_approach[side];
    const ContactPatch p0 = hertz_.fromPenetration(d0 * c0);
    const double N0 = p0.normal_force;
    const double approach = d0 + sigma * b0 * rho_ * y + m.rail[side].vertical - (m.z + sigma * b0 * m.roll);
    const double N = N0 + 1.5 * N0 / d0 * (approach - d0);
    const KalkerCoefficients kc = kalkerCoefficients(p0.a / p0.b, material_.poisson);
    const double Gab = material_.shear_modulus * p0.a * p0.b;
    const double xi = V > 0 ? (V - sigma * b0 * m.yaw_rate - m.spin * r0 * (1.0 + sigma * lambda_ * y / r0) - m.rail[side].longitudinal_velocity) / V : 0.0;
    const double eta = V > 0 ? (vy + r0 * roll_rate) / V - m.yaw : 0.0;
    const double fx = -Gab * kc.c11 * xi, fy = -Gab * kc.c22 * eta;
    const double delta = delta0_ + sigma * eps_ * y;
    const Vec3 f{fx, fy - sigma * N * std::sin(delta), N * std::cos(delta)};
    const Vec3 r{0.0, sigma * b0, -r0};
    out.wheel[side].force = f;
    out.wheel[side].normal = N;
    out.wheel[side].points = 1;
    for (int k = 0; k < 3; ++k) out.force[k] += f[k];
    out.moment[0] += r[1] * f[2] - r[2] * f[1];
    out.moment[1] += r[2] * f[0] - r[0] * f[2];
    out.moment[2] += r[0] * f[1] - r[1] * f[0];
  }
}

}  // namespace hstsim::wheel_rail
