#include "coupling/wheel_rail/wheelset_contact.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

namespace hstsim::wheel_rail {
namespace {

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 scale(double s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }

Curvatures curvaturesOf(const ContactPoint& p) {
  return {p.curvWheelRolling, p.curvWheelLateral, p.curvRailRolling, p.curvRailLateral};
}

// Normal forces of a wheel's points at the vertical approach d (see the header): Hertz
// H_i(x) = k_i (x cosδ_i)^1.5 at the depth x below point i; a single point N_0 = H_0(d − g_0); two
// points with the rim r between them
//   N_i = H_i(min(d, r) − g_i) + w_i [H_i(d − g_i) − H_i(r − g_i)]  (the bracket only for d > r),
//   w_i = (r − g_i) / Σ_j (r − g_j)   (the depths of the two basins below the rim).
// Each N_i and its slope dN_i/dd are continuous in d, g_i and r, and the pair is symmetric in
// the two points.
struct PointLoads {
  std::array<double, 2> N{}, slope{};
};
PointLoads pointLoads(int n, double d, const std::array<double, 2>& g, const std::array<double, 2>& c, const std::array<double, 2>& k,
                      double rim) {
  PointLoads out;
  auto H = [&](int i, double x, double& dH) {
    if (x <= 0.0) return dH = 0.0;
    const double N = k[i] * std::pow(x * c[i], 1.5);  // as HertzContact::fromPenetration
    dH = 1.5 * N / x;
    return N;
  };
  if (n < 2) {
    if (n == 1) out.N[0] = H(0, d - g[0], out.slope[0]);
    return out;
  }
  const std::array<double, 2> depth{std::max(rim - g[0], 0.0), std::max(rim - g[1], 0.0)};
  const double sum = depth[0] + depth[1];
  for (int i = 0; i < 2; ++i) {
    double dH = 0.0;
    if (d <= rim) {
      out.N[i] = H(i, d - g[i], dH);
      out.slope[i] = dH;
    } else {
      const double w = sum > 0.0 ? depth[i] / sum : 0.5;
      double dRim = 0.0;
      const double atRim = H(i, rim - g[i], dRim);
      out.N[i] = atRim + w * (H(i, d - g[i], dH) - atRim);
      out.slope[i] = w * dH;
    }
  }
  return out;
}

// Normal contact of one wheel with prescribed vertical load Q (see the header): finds the
// vertical approach δ_w with Σ N_i(δ_w) cosδ_i = Q (pointLoads) and fills the patches.
// f(δ_w) = Σ N_i cosδ_i is increasing in δ_w; Newton is kept inside the bracket [lo, hi], with
// bisection as the fallback, against rounding near the kinks g_i and the rim.
void loadWheel(const WheelContact& contact, double Q, const Material& material, WheelResult& w) {
  const int n = contact.count;
  // The patch shape (the costly part of Hertz) is solved once per point, not per iteration.
  const HertzContact h0(curvaturesOf(contact.points[0]), material);
  std::optional<HertzContact> h1;
  if (n > 1) h1.emplace(curvaturesOf(contact.points[1]), material);
  const auto hertz = [&](int i) -> const HertzContact& { return i == 0 ? h0 : *h1; };
  std::array<double, 2> g{}, c{}, k{};
  for (int i = 0; i < n; ++i) {
    g[i] = -contact.points[i].penetration;
    c[i] = std::cos(contact.points[i].angle);
    k[i] = hertz(i).stiffness();
    // A contact normal at or beyond the horizontal cannot carry vertical load; the geometry never
    // reports one (z(y) profiles), so this is a guard, not a case.
    if (!(c[i] > 0.0)) throw std::invalid_argument("WheelsetContact: contact angle beyond ±90°");
  }
  const double rim = n > 1 ? -contact.points[1].rim : 0.0;
  auto total = [&](double d, double* slope) {
    const PointLoads L = pointLoads(n, d, g, c, k, rim);
    double f = 0.0, df = 0.0;
    for (int i = 0; i < n; ++i) f += L.N[i] * c[i], df += L.slope[i] * c[i];
    if (slope) *slope = df;
    return f;
  };
  // Bracket: at the smallest gap nothing is loaded (f = 0 < Q); hi from point 0 alone carrying Q,
  // widened until the total reaches Q (the merged share w_0 < 1 can leave it short).
  double lo = n > 1 ? std::min(g[0], g[1]) : g[0];
  double hi = g[0] + std::pow(Q / (c[0] * k[0]), 2.0 / 3.0) / c[0];
  for (int it = 0; it < 60 && total(hi, nullptr) < Q; ++it) hi = lo + 2.0 * (hi - lo);
  double d = hi;
  for (int it = 0; it < 200; ++it) {
    double df = 0.0;
    const double f = total(d, &df) - Q;
    if (std::abs(f) <= 1e-13 * Q) break;
    (f > 0.0 ? hi : lo) = d;
    double next = df > 0.0 ? d - f / df : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (hi - lo <= 1e-15 * std::abs(hi)) break;
    d = next;
  }
  w.approach = d;
  w.count = n;
  const PointLoads L = pointLoads(n, d, g, c, k, rim);
  for (int i = 0; i < n; ++i) {
    PointResult& p = w.points[i];
    p.gap = g[i];
    p.patch = hertz(i).fromForce(L.N[i]);
    p.normalPenetration = L.N[i] > 0.0 ? p.patch.penetration : (std::min(d, n > 1 ? rim : d) - g[i]) * c[i];
  }
}

// Normal contact of one wheel with a prescribed vertical approach δ_w (the dynamic vehicle's
// wheel): the patches of its points, and the vertical load Q = Σ N_i cosδ_i they carry.
void approachWheel(const WheelContact& contact, double d, const Material& material, const HertzShapeTable& shapes, WheelResult& w) {
  w.approach = d;
  w.count = contact.count;
  w.verticalLoad = 0.0;
  const int n = contact.count;
  std::array<std::optional<HertzContact>, 2> h{};
  std::array<double, 2> g{}, c{}, k{};
  for (int i = 0; i < n; ++i) {
    const ContactPoint& q = contact.points[i];
    c[i] = std::cos(q.angle);
    if (!(c[i] > 0.0)) throw std::invalid_argument("WheelsetContact: contact angle beyond ±90°");
    g[i] = -q.penetration;
    h[i].emplace(shapes.contact(curvaturesOf(q), material));
    k[i] = h[i]->stiffness();
  }
  const double rim = n > 1 ? -contact.points[1].rim : 0.0;
  const PointLoads L = pointLoads(n, d, g, c, k, rim);
  for (int i = 0; i < n; ++i) {
    PointResult& p = w.points[i];
    p.gap = g[i];
    p.patch = L.N[i] > 0.0 ? h[i]->fromForce(L.N[i]) : ContactPatch{};
    p.normalPenetration = L.N[i] > 0.0 ? p.patch.penetration : (std::min(d, n > 1 ? rim : d) - g[i]) * c[i];
    w.verticalLoad += p.patch.normal_force * c[i];
  }
}

}  // namespace

WheelsetContact::WheelsetContact(double wheelOffset, double nominalRadius, const CreepForceModel& model,
                                 const Material& material)
    : wheelOffset_(wheelOffset), nominalRadius_(nominalRadius), model_(model), material_(material) {
  if (!(wheelOffset > 0.0) || !(nominalRadius > 0.0))
    throw std::invalid_argument("WheelsetContact: wheel offset and nominal radius must be positive");
  material_.validate();
}

WheelsetContact::WheelsetContact(const ContactGeometry& geometry, const CreepForceModel& model,
                                 const Material& material)
    : WheelsetContact(geometry.wheelOffset(), geometry.geometry().nominalRadius, model, material) {}

WheelsetResult WheelsetContact::evaluate(const ContactGeometry& geometry, double y, double yaw,
                                         const WheelsetKinematics& kinematics,
                                         const std::array<double, 2>& verticalLoad, double friction) const {
  return evaluate(geometry.solve(y, yaw), kinematics, verticalLoad, friction);
}

WheelsetResult WheelsetContact::evaluate(const ContactTable& table, double y, const WheelsetKinematics& kinematics,
                                         const std::array<double, 2>& verticalLoad, double friction) const {
  const ContactState s = table.lookup(y);
  if (!s.valid) {  // clamped to the table's end: geometry of another y, so no forces
    WheelsetResult r;
    r.pose = s.pose;
    return r;
  }
  return evaluate(s, kinematics, verticalLoad, friction);
}

WheelsetResult WheelsetContact::evaluate(const ContactState& rigid, const WheelsetKinematics& k,
                                         const std::array<double, 2>& verticalLoad, double friction) const {
  for (const double Q : verticalLoad)
    if (!(Q >= 0.0) || !std::isfinite(Q))
      throw std::invalid_argument("WheelsetContact: vertical load must be finite and ≥ 0, got " + std::to_string(Q));
  return solve(rigid, k, verticalLoad, false, friction);
}

WheelsetResult WheelsetContact::evaluateApproach(const ContactState& rigid, const WheelsetKinematics& k,
                                                 const std::array<double, 2>& approach, double friction, double friction_scale) const {
  for (const double d : approach)
    if (!std::isfinite(d)) throw std::invalid_argument("WheelsetContact: approach must be finite");
  return solve(rigid, k, approach, true, friction, friction_scale);
}

WheelsetResult WheelsetContact::solve(const ContactState& rigid, const WheelsetKinematics& k, const std::array<double, 2>& normal,
                                      bool byApproach, double friction, double friction_scale) const {
  // With the creep regularisation a wheelset may roll slightly backwards about rest (its motion
  // relative to a stopped frame); without it the creepages need V ≥ 0.
  if (!std::isfinite(k.speed) || (!(k.speed >= 0.0) && !(k.creepSpeedFloor > 0.0)))
    throw std::invalid_argument("WheelsetContact: speed must be finite and ≥ 0 (a wheelset rolling backwards needs wheel_rail.creep_speed_floor > 0)");

  WheelsetResult r;
  r.pose = rigid.pose;
  r.valid = rigid.valid;
  // Each wheel with contact points is loaded, also when the other has none (a state from
  // ContactGeometry::evaluate at a chosen pose); a failed solve() has no points at all.

  const WheelsetPose& q = rigid.pose;
  const double cf = std::cos(q.roll), sf = std::sin(q.roll), cy = std::cos(q.yaw), sy = std::sin(q.yaw);
  // Columns of R = Rx(φ) Rz(ψ), exactly as in ContactGeometry::frame().
  const Vec3 ax{cy, cf * sy, sf * sy}, ay{-sy, cf * cy, sf * cy}, az{0.0, -sf, cf};
  const double V = k.speed;
  // The creepages' reference speed (the creep regularisation below k.creepSpeedFloor; the
  // creep laws' slip velocity, creepage × this, is the physical one either way).
  const double Vc = std::max(std::abs(V), k.creepSpeedFloor);
  const double Omega = k.spinVelocity < 0.0 ? V / nominalRadius_ : k.spinVelocity;
  // Angular velocity of R(t) = Rx(φ(t)) Rz(ψ(t)) plus the spin about the (rotated) axle.
  const Vec3 omega = add(add(scale(k.rollRate, {1.0, 0.0, 0.0}), scale(k.yawRate, az)), scale(Omega, ay));
  const Vec3 vC{V, k.lateralVelocity, k.verticalVelocity};

  for (int side = 0; side < 2; ++side) {
    const WheelContact& contact = rigid.wheel[side];
    WheelResult& w = r.wheel[side];
    const double sigma = side == 0 ? 1.0 : -1.0;
    // Kinematics of the points (positions, frames, creepages): independent of the loads.
    auto kinematics = [&] {
      for (int i = 0; i < w.count; ++i) {
        PointResult& p = w.points[i];
        const ContactPoint& g = contact.points[i];
        p.geometry = g;
        // Wheel point in wheelset axes: (r sinθ, σ(b_w + y_w), −r cosθ). ContactPoint::x is its
        // track-frame x = cosψ·r sinθ (the z axis has no x component), which gives θ.
        const double st = std::clamp(g.x / (g.radius * cy), -1.0, 1.0), ct = std::sqrt(1.0 - st * st);
        const double px = g.radius * st, py = sigma * (wheelOffset_ + g.yWheel), pz = -g.radius * ct;
        p.position = add(add(scale(px, ax), scale(py, ay)), scale(pz, az));
        const double sd = std::sin(g.angle), cd = std::cos(g.angle);
        p.n = {0.0, -sigma * sd, cd};
        const Vec3 x{1.0, 0.0, 0.0};
        const Vec3 t = add(x, scale(-dot(x, p.n), p.n));
        p.tx = scale(1.0 / std::sqrt(dot(t, t)), t);
        p.ty = cross(p.n, p.tx);
        p.slipVelocity = add(vC, cross(omega, p.position));
        p.slipVelocity[0] -= k.railLongitudinalVelocity[static_cast<std::size_t>(side)];  // relative to the rail's material
        if (Vc > 0.0)  // at standstill the creepages are undefined and the rolling-contact theories do not apply
          p.creepage = {dot(p.slipVelocity, p.tx) / Vc, dot(p.slipVelocity, p.ty) / Vc, dot(omega, p.n) / Vc};
      }
    };
    // Creep forces of the loaded patches and the wheel's resultant (track frame, about C).
    auto forces = [&] {
      w.force = {};
      w.moment = {};
      for (int i = 0; i < w.count; ++i) {
        PointResult& p = w.points[i];
        p.creep = p.patch.normal_force > 0.0 ? model_.evaluate(p.patch, p.creepage, friction, Vc, friction_scale) : CreepForce{};
        p.force = add(add(scale(p.creep.fx, p.tx), scale(p.creep.fy, p.ty)), scale(p.patch.normal_force, p.n));
        p.moment = add(cross(p.position, p.force), scale(p.creep.mz, p.n));
        w.force = add(w.force, p.force);
        w.moment = add(w.moment, p.moment);
      }
    };
    if (byApproach) {
      if (contact.count == 0) continue;  // lifted
      approachWheel(contact, normal[side], material_, shapes_, w);
      if (w.verticalLoad == 0.0) continue;  // not touching
      kinematics();
      forces();
    } else {
      const double Q = normal[side];
      w.verticalLoad = Q;
      if (contact.count == 0 || Q == 0.0) continue;  // lifted or unloaded: zeros
      w.count = contact.count;
      kinematics();
      // The whole contact force balances Q: h(P) = Z(P) − Q = 0, where P = Σ N_i cosδ_i is the
      // vertical share of the normal forces (loadWheel) and Z(P) the vertical component of the
      // wheel's resultant, Σ (N_i cosδ_i + σ sinδ_i Fy_i) with the creep forces at those loads.
      // h(0) = −Q; h is continuous and, wherever the creep forces do not pull the wheel down
      // the flange faster than the normal forces lift it (μ tanδ < 1 at a saturated flange),
      // increasing. Bracketed Illinois to 1e-12 Q; no bracket → no vertical equilibrium.
      auto h = [&](double P) {
        loadWheel(contact, P, material_, w);
        forces();
        return w.force[2] - Q;
      };
      double lo = 0.0, hlo = -Q, hi = Q, hhi = h(Q);
      for (int it = 0; it < 60 && hhi < 0.0; ++it) lo = hi, hlo = hhi, hi *= 2.0, hhi = h(hi);
      if (!(hhi >= 0.0))
        throw std::invalid_argument("WheelsetContact: no vertical equilibrium for the " + std::string(side == 0 ? "left" : "right") +
                                    " wheel: its creep forces pull it down the flange more than its normal forces can lift it");
      double P = hi, hP = hhi;  // the wheel holds the state of the last P evaluated
      int keep = 0;
      for (int it = 0; it < 200 && std::abs(hP) > 1e-12 * Q && hi - lo > 1e-15 * hi; ++it) {
        P = (lo * hhi - hi * hlo) / (hhi - hlo);
        if (!(P > lo && P < hi)) P = 0.5 * (lo + hi);
        hP = h(P);
        if (hP > 0.0) {
          hi = P, hhi = hP;
          if (keep == 1) hlo *= 0.5;
          keep = 1;
        } else {
          lo = P, hlo = hP;
          if (keep == -1) hhi *= 0.5;
          keep = -1;
        }
      }
    }
    r.force = add(r.force, w.force);
    r.moment = add(r.moment, w.moment);
  }
  return r;
}

}  // namespace hstsim::wheel_rail
