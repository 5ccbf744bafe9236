#include "subsystems/vehicle/car_model.hpp"

#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

#include <Eigen/Dense>

#include "hstsim/core/error.hpp"

namespace hstsim::vehicle {
namespace {

// Vertical stiffness an element has at rest (it shares the static load in proportion).
double staticVerticalStiffness(const SuspensionElementConfig& e) {
  switch (e.type) {
    case ElementType::kSpringDamper: return e.stiffness[2];
    case ElementType::kAirSpring: return e.air->stiffness;  // the reservoir branch is relaxed at rest
    default: return 0.0;
  }
}

[[noreturn]] void bad(const std::string& key, const std::string& what) { throw InputError(key + ": " + what); }

}  // namespace

CarDescription describeCar(const CarTypeConfig& c, const std::string& key) {
  auto checkBody = [&](const BodyConfig& b, const std::string& k) {
    if (!(b.mass > 0)) bad(key + "." + k + ".mass", "must be > 0");
    if (b.inertia.size() != 3 || !(b.inertia[0] > 0 && b.inertia[1] > 0 && b.inertia[2] > 0)) bad(key + "." + k + ".inertia", "needs three values > 0");
    if (!(b.height > 0)) bad(key + "." + k + ".height", "must be > 0");
  };
  checkBody(c.carbody, "carbody");
  checkBody(c.bogie_frame, "bogie_frame");
  checkBody(c.wheelset, "wheelset");
  if (!(c.bogie_semi_spacing > c.semi_wheelbase && c.semi_wheelbase > 0)) bad(key + ".bogie_semi_spacing", "must exceed semi_wheelbase > 0");

  CarDescription d;
  d.name = c.name;
  d.floor_height = c.floor_height;
  d.carbody_length = c.carbody_length;
  d.carbody_width = c.carbody_width;
  d.carbody_height = c.carbody_height;
  // Over the bogie centres and at mid-car (EN 12299's measuring positions; the first vertical
  // bending of a flexible carbody is largest at mid-car).
  d.floor_points = {c.bogie_semi_spacing, 0.0, -c.bogie_semi_spacing};
  const double L = c.bogie_semi_spacing, a = c.semi_wheelbase;
  auto body = [](const std::string& name, bool ws, const BodyConfig& b, double x0) {
    return CarBody{name, ws, b.mass, {b.inertia[0], b.inertia[1], b.inertia[2]}, x0, b.height};
  };
  d.bodies = {body("carbody", false, c.carbody, 0.0),      body("bogie_front", false, c.bogie_frame, L),
              body("bogie_rear", false, c.bogie_frame, -L), body("wheelset_1", true, c.wheelset, L + a),
              body("wheelset_2", true, c.wheelset, L - a),  body("wheelset_3", true, c.wheelset, -L + a),
              body("wheelset_4", true, c.wheelset, -L - a)};
  auto local = [&](int b, double carx, double y, double z) {
    return Vec3{carx - d.bodies[b].x0, y, z - d.bodies[b].height};
  };
  auto place = [&](const std::vector<SuspensionElementConfig>& stage, const std::string& stage_key, bool primary) {
    std::set<std::string> names;
    for (std::size_t i = 0; i < stage.size(); ++i) {
      const auto& e = stage[i];
      const std::string k = key + "." + stage_key + "[" + std::to_string(i) + "]";
      if (e.name.empty() || !names.insert(e.name).second) bad(k + ".name", "element names must be non-empty and unique in their stage");
      if (e.point_lower.size() != 3 || e.point_upper.size() != 3) bad(k + ".point_lower", "points need [x, y, z]");
      if (e.type == ElementType::kDamper && e.table.velocity.empty() && !(e.damping[static_cast<int>(e.axis)] > 0))
        bad(k + ".damping", "a damper needs a force-velocity table or damping on its axis");
      const bool law_present = (e.type != ElementType::kSeriesDamper || e.series) && (e.type != ElementType::kAirSpring || e.air) &&
                               (e.type != ElementType::kBumpStop || e.stop) &&
                               ((e.type != ElementType::kAntiRollBar && e.type != ElementType::kTorsionSpring) || e.bar);
      if (!law_present) bad(k + ".type", "the element's law (section series, air_spring, stop or bar) is missing");
      if (e.type == ElementType::kBumpStop && e.stop->deflection.empty()) bad(k + ".stop", "a bump stop needs its force table");
      if (e.type == ElementType::kSpringDamper) {
        bool any = false;
        for (int j = 0; j < 3; ++j) any = any || e.stiffness[j] > 0 || e.damping[j] > 0;
        if (!any) bad(k + ".stiffness", "a spring_damper needs some stiffness or damping");
      }
      for (int b : {1, -1}) {               // front, rear bogie
        for (int w : primary ? std::vector<int>{1, -1} : std::vector<int>{1}) {  // leading, trailing wheelset
          for (int side : e.mirror_lateral ? std::vector<int>{1, -1} : std::vector<int>{1}) {
            const int frame = b > 0 ? 1 : 2;
            const int lower = primary ? (b > 0 ? (w > 0 ? 3 : 4) : (w > 0 ? 6 : 5)) : frame;
            const int upper = primary ? frame : 0;
            auto carX = [&](double px) { return primary ? b * (L + w * px) : b * (L + px); };
            PlacedElement p;
            p.lower = lower, p.upper = upper, p.law = e;
            p.p_lower = local(lower, carX(e.point_lower[0]), side * e.point_lower[1], e.point_lower[2]);
            p.p_upper = local(upper, carX(e.point_upper[0]), side * e.point_upper[1], e.point_upper[2]);
            p.name = stage_key + "." + e.name + "@" + d.bodies[lower].name + (e.mirror_lateral ? (side > 0 ? "_left" : "_right") : "");
            d.elements.push_back(std::move(p));
          }
        }
      }
    }
  };
  place(c.primary, "primary", true);
  place(c.secondary, "secondary", false);
  if (c.flexible_carbody) attachFlexibleCarbody(d, *c.flexible_carbody, key);
  return d;
}

void attachFlexibleCarbody(CarDescription& d, const FlexibleCarbodyConfig& modes, const std::string& key) {
  const std::string k = key + ".flexible_carbody";
  if (const std::string e = modes.consistencyError(); !e.empty()) bad(k + "." + e.substr(0, e.find(':')), e.substr(e.find(':') + 2));
  const CarBody& cb = d.bodies[d.carbody];
  FlexibleCarbody f = placeFlexibleCarbody(modes, cb.height);
  auto carCoordinates = [&](const Vec3& p) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "[%.4g, %.4g, %.4g]", p[0] + cb.x0, p[1], p[2] + cb.height);
    return std::string(buf);
  };
  auto find = [&](const Vec3& p, const std::string& what) {
    const int j = f.pointAt(p, modes.tolerance);
    if (j < 0)
      bad(k + ".points", "the modal file '" + modes.name + "' has no point at " + what + " (car coordinates " + carCoordinates(p) +
                             " m, within " + std::to_string(modes.tolerance) + " m)");
    return j;
  };
  for (auto& e : d.elements) {
    if (e.upper == d.carbody) e.flex_upper = find(e.p_upper, "the carbody attachment of " + e.name);
    if (e.lower == d.carbody) e.flex_lower = find(e.p_lower, "the carbody attachment of " + e.name);
    const int j = e.upper == d.carbody ? e.flex_upper : e.flex_lower;
    if ((e.law.type == ElementType::kAntiRollBar || e.law.type == ElementType::kTorsionSpring) && j >= 0 && !f.has_rotation[static_cast<std::size_t>(j)])
      bad(k + ".modes", "point '" + f.point_names[static_cast<std::size_t>(j)] + "' carries the torsion element " + e.name +
                            ": its mode shapes need rotations");
  }
  f.floor.clear();
  for (double x : d.floor_points)
    f.floor.push_back(find({x - cb.x0, 0.0, d.floor_height - cb.height}, "the floor point x = " + std::to_string(x) + " m"));
  d.flexible = std::move(f);
}

std::string flexibleCarbodyMismatch(const CarTypeConfig& config) {
  if (!config.flexible_carbody || !config.flexible_carbody->consistencyError().empty()) return {};
  CarTypeConfig rigid = config;
  rigid.flexible_carbody.reset();
  CarDescription d;
  try {
    d = describeCar(rigid, "car");
  } catch (const InputError&) {
    return {};  // reported by describeCar itself
  }
  try {
    attachFlexibleCarbody(d, *config.flexible_carbody, "car");
  } catch (const InputError& e) {
    const std::string m = e.what();
    const std::string prefix = "car.flexible_carbody.";
    return m.rfind(prefix, 0) == 0 ? m.substr(prefix.size()) : m;
  }
  return {};
}

CarModel::CarModel(CarDescription description, const WheelRailContactModel& contact, CarOptions options)
    : d_(std::move(description)), contact_(contact), options_(options) {
  const int n = bodyCount();
  if (n == 0) throw InputError(d_.name + ": a car needs bodies");
  for (int i = 0; i < n; ++i) {
    const auto& b = d_.bodies[i];
    if (!(b.mass > 0) || !(b.inertia[0] > 0 && b.inertia[1] > 0 && b.inertia[2] > 0))
      throw InputError(d_.name + "." + b.name + ": mass and inertias must be > 0");
    if (b.wheelset) {
      wheelsets_.push_back(i);
      if (std::abs(b.height - contact_.nominalRadius()) > 1e-3)
        throw InputError(d_.name + "." + b.name + ".height: the axle height " + std::to_string(b.height) +
                         " m must equal the wheel profile's nominal radius " + std::to_string(contact_.nominalRadius()) + " m (within 1 mm)");
    }
  }
  if (wheelsets_.empty()) throw InputError(d_.name + ": needs at least one wheelset");
  for (auto& e : d_.elements) {
    if (e.lower < 0 || e.lower >= n || e.upper < 0 || e.upper >= n || e.lower == e.upper)
      throw InputError(d_.name + "." + e.name + ": connects unknown or identical bodies");
    if (e.law.type == ElementType::kSeriesDamper || e.law.type == ElementType::kAirSpring) e.state = internal_++;
    const int np = d_.flexible ? static_cast<int>(d_.flexible->position.size()) : 0;
    if (e.flex_lower >= np || e.flex_upper >= np || (e.flex_lower >= 0 && e.lower != d_.carbody) || (e.flex_upper >= 0 && e.upper != d_.carbody))
      throw InputError(d_.name + "." + e.name + ": names a point of the flexible carbody it does not attach to");
  }
  if (d_.flexible) {
    const FlexibleCarbody& fx = *d_.flexible;
    for (int k = 0; k < fx.modeCount(); ++k)
      if (!(fx.omega[k] > 0) || !(fx.zeta[k] >= 0) || !(fx.modal_mass[k] > 0))
        throw InputError(d_.name + ".flexible_carbody." + fx.mode_names[k] + ": frequency and modal mass must be > 0, damping ratio >= 0");
    if (fx.floor.size() != d_.floor_points.size()) throw InputError(d_.name + ".flexible_carbody: the floor points are not placed on the modes");
  }
  computeStatics();
  // The preloads' projection on the modes: η = 0 is the statically deflected carbody.
  static_modal_force_.assign(static_cast<std::size_t>(modeCount()), 0.0);
  for (const auto& e : d_.elements)
    for (int j : {e.flex_upper, e.flex_lower}) {
      if (j < 0) continue;
      const double sign = j == e.flex_upper ? 1.0 : -1.0;
      for (int k = 0; k < modeCount(); ++k)
        static_modal_force_[k] += sign * e.preload * d_.flexible->displacement[static_cast<std::size_t>(j * modeCount() + k)][2];
    }
}

double CarModel::totalMass() const {
  double m = 0;
  for (const auto& b : d_.bodies) m += b.mass;
  return m;
}

// Linear statics of the vertical load paths: unknowns z, roll, pitch of every body (a wheelset's
// pitch is its spin: no vertical role), vertical springs of the elements and a stiff spring per
// wheel at its contact point. The wheel spring's value only matters where the load paths are
// statically indeterminate (it is 1e9 N/m, the order of the linearised Hertz stiffness,
// numerics.md).
void CarModel::computeStatics() {
  const int n = bodyCount();
  const double kWheel = 1e9;
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * n);
  auto gradient = [&](int body, const Vec3& p, double sign, Eigen::VectorXd& g) {
    const bool ws = d_.bodies[body].wheelset;
    g(3 * body) += sign;
    g(3 * body + 1) += sign * p[1];
    if (!ws) g(3 * body + 2) += -sign * p[0];
  };
  for (int i = 0; i < n; ++i) {
    f(3 * i) = -d_.bodies[i].mass * kGravity;
    if (d_.bodies[i].wheelset) K(3 * i + 2, 3 * i + 2) = 1.0;  // spin: decoupled (identity row)
  }
  std::vector<Eigen::VectorXd> grads;
  for (const auto& e : d_.elements) {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(3 * n);
    gradient(e.upper, e.p_upper, 1.0, g);
    gradient(e.lower, e.p_lower, -1.0, g);
    K += staticVerticalStiffness(e.law) * g * g.transpose();
    grads.push_back(std::move(g));
  }
  const double b0 = contact_.halfSpan();
  std::vector<Eigen::VectorXd> wheel_grads;
  for (int w : wheelsets_)
    for (int side = 0; side < 2; ++side) {
      Eigen::VectorXd g = Eigen::VectorXd::Zero(3 * n);
      gradient(w, {0.0, side == 0 ? b0 : -b0, -d_.bodies[w].height}, 1.0, g);
      K += kWheel * g * g.transpose();
      wheel_grads.push_back(std::move(g));
    }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(K);
  if (lu.rank() < 3 * n)
    throw InputError(d_.name + ": a body has no vertical support (the vertical springs and wheels leave the car statically unstable)");
  const Eigen::VectorXd u = lu.solve(f);
  for (std::size_t i = 0; i < d_.elements.size(); ++i)
    d_.elements[i].preload = -staticVerticalStiffness(d_.elements[i].law) * grads[i].dot(u);
  static_load_.clear();
  static_approach_.clear();
  for (const auto& g : wheel_grads) {
    const double Q = -kWheel * g.dot(u);
    if (!(Q > 0)) throw InputError(d_.name + ": a wheel carries no static load (" + std::to_string(Q) + " N)");
    static_load_.push_back(Q);
    static_approach_.push_back(contact_.staticApproach(Q, options_.static_speed));
  }
}

CarWorkspace CarModel::makeWorkspace() const {
  CarWorkspace ws;
  ws.frames.resize(d_.bodies.size());
  ws.suspension_load.resize(d_.bodies.size());
  ws.contact.resize(wheelsets_.size());
  ws.motion.resize(wheelsets_.size());
  ws.element_force.resize(d_.elements.size());
  ws.modal_force.resize(static_cast<std::size_t>(modeCount()));
  return ws;
}

void CarModel::evaluate(const line::Alignment& alignment, const line::TrackIrregularity* irregularity, double chainage, double V,
                        double dV, const RailMotion* rail_input, const double* q, const double* v, const double* z, double* a, double* zdot,
                        CarWorkspace& ws, double f, double df, const BodyLoad* external, const double* external_modal,
                        const double* friction_scale) const {
  const int n = bodyCount();
  // Frames of every body and their placement relative to the carbody's frame.
  for (int i = 0; i < n; ++i) {
    static_cast<TrackFrame&>(ws.frames[i]) = trackFrame(alignment.at(chainage + d_.bodies[i].x0), V, dV);
  }
  const TrackFrame& Fc = ws.frames[d_.carbody];
  const double x0c = d_.bodies[d_.carbody].x0;
  for (int i = 0; i < n; ++i) {
    CarWorkspace::Frame& F = ws.frames[i];
    if (i == d_.carbody) {
      F.e = F.de = F.dtheta = F.ddtheta = Vec3{};
      continue;
    }
    const FramePlacement p = placeRelative(Fc, F, d_.bodies[i].x0 - x0c, V);
    F.e = p.e, F.de = p.de, F.dtheta = p.dtheta, F.ddtheta = p.ddtheta;
  }

  for (auto& l : ws.suspension_load) l.fill(0.0);
  ws.holding_force = 0.0;
  auto translation = [&](int i) { return Vec3{q[6 * i], q[6 * i + 1], q[6 * i + 2]}; };
  auto rateT = [&](int i) { return Vec3{v[6 * i], v[6 * i + 1], v[6 * i + 2]}; };
  // Rotation the attachments see (a wheelset's axleboxes do not spin).
  auto attachRot = [&](int i) { return Vec3{q[6 * i + 3], d_.bodies[i].wheelset ? 0.0 : q[6 * i + 4], q[6 * i + 5]}; };
  auto attachRate = [&](int i) { return Vec3{v[6 * i + 3], d_.bodies[i].wheelset ? 0.0 : v[6 * i + 4], v[6 * i + 5]}; };
  // Flexible carbody: modal coordinates η after the bodies' DOFs; point j moves by Σ Φ_k(j) η_k.
  const FlexibleCarbody* flex = d_.flexible ? &*d_.flexible : nullptr;
  const int nm = modeCount();
  const double* eta = q + 6 * n;
  const double* deta = v + 6 * n;
  for (double& Q : ws.modal_force) Q = 0.0;
  auto pointMotion = [&](int i, const Vec3& P, int j, Vec3& u, Vec3& du) {
    const CarWorkspace::Frame& F = ws.frames[i];
    const Vec3 rel{P[0], P[1], d_.bodies[i].height + P[2]};
    u = add(add(F.e, cross(F.dtheta, rel)), add(translation(i), cross(attachRot(i), P)));
    du = add(add(F.de, cross(F.ddtheta, rel)), add(rateT(i), cross(attachRate(i), P)));
    if (j >= 0) u = add(u, flex->elastic(j, eta)), du = add(du, flex->elastic(j, deta));
  };
  // A two-point element is massless: its two end forces F and −F act at one point, the midpoint
  // of its deflected ends, so that it exerts no net moment on the car (angular momentum is
  // conserved). `shift` moves the body's point of application from its attachment point to that
  // midpoint (car-frame axes). With F at one end and −F at the other the pair would carry the
  // couple (span + d) × F: with the vertical preloads the weight of a carbody shifted sideways
  // on its suspension would not reach the wheels (the P-Δ moment), and the air springs' shear
  // force would roll the car through their 0.2 m height. Putting the couple at the midpoint
  // shares the element's end moment equally between its two bodies (a symmetric shear element).
  auto applyForce = [&](int i, const Vec3& P, int j, const Vec3& force_car, const Vec3& shift) {
    const CarWorkspace::Frame& F = ws.frames[i];
    const Vec3 f = sub(force_car, cross(F.dtheta, force_car));
    const Vec3 arm = add(add(P, cross(attachRot(i), P)), sub(shift, cross(F.dtheta, shift)));
    const Vec3 m = cross(arm, f);
    auto& l = ws.suspension_load[i];
    for (int k = 0; k < 3; ++k) l[k] += f[k], l[3 + k] += m[k];
    for (int k = 0; j >= 0 && k < nm; ++k) {  // generalised forces Φ_k·F
      const Vec3& phi = flex->displacement[static_cast<std::size_t>(j * nm + k)];
      ws.modal_force[k] += phi[0] * f[0] + phi[1] * f[1] + phi[2] * f[2];
    }
  };
  // Rotation of an element's end about axis ax: the carbody point's elastic part Σ Ψ_ax,k η_k.
  auto elasticRotation = [&](int j, int ax) {
    double r = 0;
    for (int k = 0; j >= 0 && k < nm; ++k) r += flex->rotation[static_cast<std::size_t>(j * nm + k)][static_cast<std::size_t>(ax)] * eta[k];
    return r;
  };

  for (std::size_t k = 0; k < d_.elements.size(); ++k) {
    const PlacedElement& e = d_.elements[k];
    const SuspensionElementConfig& law = e.law;
    if (law.type == ElementType::kAntiRollBar || law.type == ElementType::kTorsionSpring) {
      // A torsion spring on the relative rotation about one axis (the anti-roll bar: x, roll).
      const int ax = law.type == ElementType::kAntiRollBar ? 0 : static_cast<int>(law.axis);
      const double rel = (ws.frames[e.upper].dtheta[ax] + q[6 * e.upper + 3 + ax] + elasticRotation(e.flex_upper, ax)) -
                         (ws.frames[e.lower].dtheta[ax] + q[6 * e.lower + 3 + ax] + elasticRotation(e.flex_lower, ax));
      const double M = law.bar->moment(rel);
      ws.suspension_load[e.upper][3 + ax] += M;
      ws.suspension_load[e.lower][3 + ax] -= M;
      for (int m = 0; m < nm; ++m) {  // generalised forces Ψ_ax,k M
        if (e.flex_upper >= 0) ws.modal_force[m] += flex->rotation[static_cast<std::size_t>(e.flex_upper * nm + m)][static_cast<std::size_t>(ax)] * M;
        if (e.flex_lower >= 0) ws.modal_force[m] -= flex->rotation[static_cast<std::size_t>(e.flex_lower * nm + m)][static_cast<std::size_t>(ax)] * M;
      }
      ws.element_force[k] = M;
      continue;
    }
    Vec3 ua, dua, ub, dub;
    pointMotion(e.lower, e.p_lower, e.flex_lower, ua, dua);
    pointMotion(e.upper, e.p_upper, e.flex_upper, ub, dub);
    const Vec3 d = sub(ub, ua), dd = sub(dub, dua);
    Vec3 F{};  // on the upper body, carbody-frame axes
    const int ax = static_cast<int>(law.axis);
    switch (law.type) {
      case ElementType::kSpringDamper:
        for (int j = 0; j < 3; ++j) F[j] = -law.stiffness[j] * d[j] - law.damping[j] * dd[j];
        F[2] += e.preload;
        ws.element_force[k] = F[2];
        break;
      case ElementType::kDamper:
        F[ax] = law.table.velocity.empty() ? -law.damping[ax] * dd[ax] : -law.table.at(dd[ax]);
        ws.element_force[k] = F[ax];
        break;
      case ElementType::kSeriesDamper:
        F[ax] = law.series->force(d[ax], z[e.state]);
        zdot[e.state] = law.series->strokeRate(d[ax], z[e.state]);
        ws.element_force[k] = F[ax];
        break;
      case ElementType::kAirSpring:
        F[0] = -law.air->shear_stiffness * d[0];
        F[1] = -law.air->shear_stiffness * d[1];
        F[2] = e.preload + law.air->force(d[2], z[e.state]);
        zdot[e.state] = law.air->strokeRate(d[2], z[e.state]);
        ws.element_force[k] = F[2];
        break;
      case ElementType::kBumpStop:
        F[ax] = law.stop->at(d[ax]);
        ws.element_force[k] = F[ax];
        break;
      case ElementType::kAntiRollBar:
      case ElementType::kTorsionSpring: break;
    }
    // Both end forces through the midpoint of the deflected ends (car frame): the element's
    // nominal span (an air spring is 0.2 m tall) plus its deflection d.
    const CarBody& bu = d_.bodies[e.upper];
    const CarBody& bl = d_.bodies[e.lower];
    const Vec3 span{bu.x0 + e.p_upper[0] - bl.x0 - e.p_lower[0], e.p_upper[1] - e.p_lower[1], bu.height + e.p_upper[2] - bl.height - e.p_lower[2]};
    const Vec3 half = scale(0.5, add(span, d));
    applyForce(e.upper, e.p_upper, e.flex_upper, F, scale(-1.0, half));
    const double spin_before = ws.suspension_load[e.lower][4];
    applyForce(e.lower, e.p_lower, e.flex_lower, scale(-1.0, F), half);
    if (options_.bearings_free_spin && d_.bodies[e.lower].wheelset) {
      // The axlebox, not the spinning axle, takes the moment about y: it reaches the frame the
      // axlebox hangs on (through its arm and springs), so the pair keeps its moment balance.
      const double m = ws.suspension_load[e.lower][4] - spin_before;
      ws.suspension_load[e.lower][4] = spin_before;
      ws.suspension_load[e.upper][4] += m;
    }
  }

  if (external)
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < 6; ++k) ws.suspension_load[i][k] += external[i][k];
  if (external_modal)
    for (std::size_t k = 0; k < ws.modal_force.size(); ++k) ws.modal_force[k] += external_modal[k];

  // Wheel–rail contact of every wheelset in its own frame.
  for (std::size_t w = 0; w < wheelsets_.size(); ++w) {
    const int i = wheelsets_[w];
    const CarWorkspace::Frame& F = ws.frames[i];
    WheelsetMotion& m = ws.motion[w];
    m.speed = V + v[6 * i];
    m.y = q[6 * i + 1], m.z = q[6 * i + 2], m.roll = q[6 * i + 3], m.yaw = q[6 * i + 5];
    m.lateral_velocity = v[6 * i + 1], m.vertical_velocity = v[6 * i + 2];
    m.roll_rate = v[6 * i + 3] + F.omega[0];
    m.yaw_rate = v[6 * i + 5] + F.omega[2];
    m.spin = V / contact_.rollingRadius() + (options_.wheelset_spin ? v[6 * i + 4] : 0.0);
    m.static_approach = {static_approach_[2 * w], static_approach_[2 * w + 1]};
    m.friction_scale = friction_scale ? friction_scale[w] : 1.0;
    line::RailIrregularity r{};
    if (irregularity) r = irregularity->at(chainage + d_.bodies[i].x0);
    // The rails as the wheel meets them: f·r, at the rate V (f r' + f' r).
    m.rail[0] = {f * r.y_left, f * r.z_left, V * (f * r.dy_left + df * r.y_left), V * (f * r.dz_left + df * r.z_left)};
    m.rail[1] = {f * r.y_right, f * r.z_right, V * (f * r.dy_right + df * r.y_right), V * (f * r.dz_right + df * r.z_right)};
    if (rail_input)
      for (int side = 0; side < 2; ++side) {
        const RailMotion& in = rail_input[2 * w + side];
        m.rail[side].lateral += in.lateral, m.rail[side].vertical += in.vertical;
        m.rail[side].lateral_velocity += in.lateral_velocity, m.rail[side].vertical_velocity += in.vertical_velocity;
        m.rail[side].longitudinal_velocity += in.longitudinal_velocity;
      }
    contact_.evaluate(m, ws.contact[w]);
  }

  // Equations of motion of every body in its own frame.
  std::size_t w = 0;
  for (int i = 0; i < n; ++i) {
    const CarBody& b = d_.bodies[i];
    const CarWorkspace::Frame& F = ws.frames[i];
    Vec3 force{ws.suspension_load[i][0], ws.suspension_load[i][1], ws.suspension_load[i][2]};
    Vec3 moment{ws.suspension_load[i][3], ws.suspension_load[i][4], ws.suspension_load[i][5]};
    if (b.wheelset) {
      force = add(force, ws.contact[w].force);
      moment = add(moment, ws.contact[w].moment);
      ++w;
    }
    const Vec3 rho{q[6 * i], q[6 * i + 1], b.height + q[6 * i + 2]}, drho = rateT(i);
    const Vec3 frame_terms = add(add(F.a0, cross(F.domega, rho)), add(cross(F.omega, cross(F.omega, rho)), scale(2.0, cross(F.omega, drho))));
    for (int k = 0; k < 3; ++k) a[6 * i + k] = force[k] / b.mass + F.g[k] - frame_terms[k];
    const Vec3 omega{v[6 * i + 3] + F.omega[0], v[6 * i + 4] + F.omega[1], v[6 * i + 5] + F.omega[2]};
    Vec3 H{b.inertia[0] * omega[0], b.inertia[1] * omega[1], b.inertia[2] * omega[2]};
    if (b.wheelset) H[1] += b.inertia[1] * V / contact_.rollingRadius();
    const Vec3 gyro = cross(omega, H);
    for (int k = 0; k < 3; ++k) a[6 * i + 3 + k] = (moment[k] - gyro[k]) / b.inertia[k] - F.domega[k];
    // The spin DOF is relative to V/r0, whose rate is dV/r0.
    if (b.wheelset) a[6 * i + 4] = options_.wheelset_spin ? a[6 * i + 4] - dV / contact_.rollingRadius() : 0.0;
    if (i == d_.carbody && d_.bodies.size() > 1 && options_.hold_carbody_longitudinal) {
      ws.holding_force = -b.mass * a[6 * i];
      a[6 * i] = 0.0;
    }
  }
  // Modal equations in the mean-axis frame (flexible_carbody.hpp: the rigid accelerations and
  // gravity do not load the modes).
  for (int k = 0; k < nm; ++k) {
    ws.modal_force[k] -= static_modal_force_[k];
    const double w = flex->omega[k];
    a[6 * n + k] = ws.modal_force[k] / flex->modal_mass[k] - 2.0 * flex->zeta[k] * w * deta[k] - w * w * eta[k];
  }
}

}  // namespace hstsim::vehicle
