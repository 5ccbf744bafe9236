#include "subsystems/vehicle/car_outputs.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <span>
#include <string>

#include "subsystems/vehicle/running_indices.hpp"

namespace hstsim::vehicle {

std::size_t carSeriesRowSize(const CarModel& model) {
  const auto& d = model.description();
  const std::size_t outputs = d.flexible ? 2 * d.flexible->outputs.size() : 0;
  return std::max({static_cast<std::size_t>(model.dofCount()), outputs, 3 * d.floor_points.size(), 2 * model.wheelsets().size()});
}

CarSeries declareCarSeries(OutputRecorder& out, const Car& car) {
  const CarModel& model = car.model();
  const auto& d = model.description();
  std::vector<std::string> dofs, wheels, wheelsets;
  for (const auto& b : d.bodies)
    for (const char* q : {"x", "y", "z", "roll", "pitch", "yaw"}) dofs.push_back(b.name + "_" + q);
  if (d.flexible)
    for (const auto& m : d.flexible->mode_names) dofs.push_back("carbody_mode_" + m);
  for (int w : model.wheelsets()) {
    wheelsets.push_back(d.bodies[w].name);
    wheels.push_back(d.bodies[w].name + "_left");
    wheels.push_back(d.bodies[w].name + "_right");
  }
  std::vector<std::string> floors, bogies;
  for (std::size_t i = 0; i < d.floor_points.size(); ++i) {
    const std::string f = d.floor_points[i] > 0 ? "front" : d.floor_points[i] < 0 ? "rear" : "centre";
    floors.push_back(f + "_longitudinal");
    floors.push_back(f + "_lateral");
    floors.push_back(f + "_vertical");
  }
  for (const auto& b : d.bodies)
    if (!b.wheelset && &b != &d.bodies[d.carbody]) bogies.push_back(b.name);
  const std::string p = car.name() + "/";
  CarSeries s;
  s.chainage = out.declare({p + "chainage", "m", "Chainage of the car centre", {"s"}});
  s.speed = out.declare({p + "speed", "m/s", "Running speed", {"V"}});
  s.bodies = out.declare({p + "body_displacement", "m, rad", "Displacements and rotations of every body in its track-following frame", dofs});
  s.wheel_q = out.declare({p + "wheel_vertical_force", "N", "Vertical wheel-rail force Q on each wheel (track frame)", wheels});
  s.wheel_y = out.declare({p + "wheel_lateral_force", "N", "Lateral wheel-rail force Y on each wheel (track frame, + left)", wheels});
  s.wheelset_y = out.declare({p + "wheelset_lateral_force", "N", "Wheelset lateral force H = Y_left + Y_right (+ left)", wheelsets});
  s.carbody_acc = out.declare({p + "carbody_acceleration", "m/s^2",
                               "Carbody acceleration at the floor points over the bogie centres, relative to the track frame (longitudinal + forward, lateral + left, vertical + up)", floors});
  s.bogie_acc = out.declare({p + "bogie_lateral_acceleration", "m/s^2", "Lateral acceleration of each bogie frame's CoG relative to its track frame", bogies});
  s.holding = out.declare({p + "holding_force", "N", "Longitudinal force holding the carbody at the prescribed speed (traction + forward)", {"F"}});
  s.static_q = out.declare({p + "static_wheel_load", "N", "Static wheel load Q_static of each wheel (the car's statics; constant)", wheels});
  s.yq = out.declare({p + "derailment_coefficient", "-", "Derailment coefficient Y/Q of each wheel, the lateral force towards the flange over Q (unfiltered; 0 when Q <= 0)", wheels});
  s.unloading = out.declare({p + "wheel_unloading", "-", "Wheel unloading dQ/Q = (Q_static - Q) / Q_static of each wheel (unfiltered)", wheels});
  s.lift = out.declare({p + "wheel_lift", "m", "Vertical separation of each wheel from its rail while it carries no normal force (0 in contact)", wheels});
  s.climb = out.declare({p + "flange_climb", "m", "Flange climb of each wheel: radius increase of its highest loaded contact point over the rolling circle", wheels});
  s.rail_lateral = out.declare({p + "wheelset_rail_lateral_displacement", "m",
                                "Lateral displacement of each wheelset relative to its rails (+ left; beyond the contact's lateral range: derailment)", wheelsets});
  s.limits = out.declare({p + "derailment_limits", "m", "Derailment criteria (constant): the contact's lateral range and the flange height", {"lateral_range", "flange_height"}});
  if (d.flexible && !d.flexible->outputs.empty()) {
    std::vector<std::string> points;
    for (int j : d.flexible->outputs) points.push_back(d.flexible->point_names[static_cast<std::size_t>(j)]);
    s.stress = out.declare({p + "carbody_stress", "Pa", "Dynamic stress at the carbody output points from the stress modes (about the static state)", points});
    s.strain = out.declare({p + "carbody_strain", "-", "Dynamic strain at the carbody output points from the strain modes (about the static state)", points});
  }
  return s;
}

void recordCarSeries(OutputRecorder& out, const Car& c, const CarSeries& s, std::vector<double>& row) {
  const CarModel& model = c.model();
  const auto& d = model.description();
  const CarWorkspace& ws = c.workspace();
  row[0] = c.chainageAt(c.time());
  out.record(s.chainage, std::span<const double>(row.data(), 1));
  row[0] = c.speedAt(c.time());
  out.record(s.speed, std::span<const double>(row.data(), 1));
  out.record(s.bodies, std::span<const double>(c.q().data(), static_cast<std::size_t>(c.q().size())));
  const std::size_t nw = model.wheelsets().size();
  for (std::size_t w = 0; w < nw; ++w) {
    row[2 * w] = ws.contact[w].wheel[0].force[2];
    row[2 * w + 1] = ws.contact[w].wheel[1].force[2];
  }
  out.record(s.wheel_q, std::span<const double>(row.data(), 2 * nw));
  for (std::size_t w = 0; w < nw; ++w) {
    row[2 * w] = ws.contact[w].wheel[0].force[1];
    row[2 * w + 1] = ws.contact[w].wheel[1].force[1];
  }
  out.record(s.wheel_y, std::span<const double>(row.data(), 2 * nw));
  for (std::size_t w = 0; w < nw; ++w) row[w] = ws.contact[w].wheel[0].force[1] + ws.contact[w].wheel[1].force[1];
  out.record(s.wheelset_y, std::span<const double>(row.data(), nw));
  const int cb = d.carbody;
  const auto& a = c.a();
  const CarBody& body = d.bodies[cb];
  for (std::size_t i = 0; i < d.floor_points.size(); ++i) {
    const double rx = d.floor_points[i] - body.x0, rz = d.floor_height - body.height;
    row[3 * i] = a(6 * cb) + a(6 * cb + 4) * rz;
    row[3 * i + 1] = a(6 * cb + 1) + a(6 * cb + 5) * rx - a(6 * cb + 3) * rz;
    row[3 * i + 2] = a(6 * cb + 2) - a(6 * cb + 4) * rx;
    if (d.flexible) {  // the elastic part Σ Φ_k(P) η̈_k
      const Vec3 u = d.flexible->elastic(d.flexible->floor[i], a.data() + 6 * model.bodyCount());
      for (int k = 0; k < 3; ++k) row[3 * i + static_cast<std::size_t>(k)] += u[static_cast<std::size_t>(k)];
    }
  }
  out.record(s.carbody_acc, std::span<const double>(row.data(), 3 * d.floor_points.size()));
  std::size_t nb = 0;
  for (int i = 0; i < static_cast<int>(d.bodies.size()); ++i)
    if (!d.bodies[i].wheelset && i != cb) row[nb++] = a(6 * i + 1);
  out.record(s.bogie_acc, std::span<const double>(row.data(), nb));
  row[0] = ws.holding_force;
  out.record(s.holding, std::span<const double>(row.data(), 1));
  const auto per_wheel = [&](int series, auto value) {
    for (std::size_t w = 0; w < nw; ++w)
      for (int side = 0; side < 2; ++side) row[2 * w + static_cast<std::size_t>(side)] = value(w, side);
    out.record(series, std::span<const double>(row.data(), 2 * nw));
  };
  const auto wheel = [&](std::size_t w, int side) -> const WheelForces& { return ws.contact[w].wheel[static_cast<std::size_t>(side)]; };
  per_wheel(s.static_q, [&](std::size_t w, int side) { return model.staticWheelLoad(static_cast<int>(w), side); });
  per_wheel(s.yq, [&](std::size_t w, int side) { return derailmentQuotientAt(wheel(w, side).force[1], wheel(w, side).force[2], side); });
  per_wheel(s.unloading, [&](std::size_t w, int side) { return wheelUnloadingAt(wheel(w, side).force[2], model.staticWheelLoad(static_cast<int>(w), side)); });
  per_wheel(s.lift, [&](std::size_t w, int side) { return c.wheelLift(w, side); });
  per_wheel(s.climb, [&](std::size_t w, int side) { return wheel(w, side).climb; });
  for (std::size_t w = 0; w < nw; ++w) row[w] = ws.contact[w].lateral;
  out.record(s.rail_lateral, std::span<const double>(row.data(), nw));
  row[0] = model.contact().lateralRange(), row[1] = model.contact().flangeHeight();
  out.record(s.limits, std::span<const double>(row.data(), 2));
  if (s.stress >= 0) {
    const FlexibleCarbody& fx = *d.flexible;
    const double* eta = c.q().data() + 6 * model.bodyCount();
    const std::size_t no = fx.outputs.size();
    for (std::size_t o = 0; o < no; ++o) {
      row[o] = fx.stressAt(fx.outputs[o], eta);
      row[no + o] = fx.strainAt(fx.outputs[o], eta);
    }
    out.record(s.stress, std::span<const double>(row.data(), no));
    out.record(s.strain, std::span<const double>(row.data() + no, no));
  }
}

std::optional<StopRequest> derailmentStopRequest(const std::vector<std::unique_ptr<Car>>& cars) {
  const Car* first = nullptr;
  std::size_t index = 0;
  for (std::size_t i = 0; i < cars.size(); ++i) {
    const Derailment& d = cars[i]->derailment();
    if (d.occurred && (!first || d.time < first->derailment().time)) first = cars[i].get(), index = i;
  }
  if (!first) return std::nullopt;
  const Derailment& d = first->derailment();
  const auto& desc = first->model().description();
  const std::string wheelset = desc.bodies[static_cast<std::size_t>(first->model().wheelsets()[static_cast<std::size_t>(d.wheelset)])].name;
  const std::string wheel = d.side == 0 ? "left" : "right";
  const bool climb = d.kind == Derailment::Kind::kFlangeClimb;
  StopRequest r;
  r.kind = "derailment";
  r.time = d.time;
  char line[400];
  std::snprintf(line, sizeof line, "derailment of %s, %s, %s wheel at t = %.6g s, chainage %.3f m: %s %.2f mm (limit %.2f mm)", first->name().c_str(),
                wheelset.c_str(), wheel.c_str(), d.time, d.chainage,
                climb ? "flange climbed over, wheelset lateral displacement relative to the rails" : "wheel lift", 1e3 * d.value, 1e3 * d.limit);
  r.message = line;
  r.text = {{"car", first->name()}, {"wheelset", wheelset}, {"wheel", wheel}, {"kind", climb ? "flange_climb" : "wheel_lift"}};
  r.numbers = {{"car_index", static_cast<double>(index + 1)}, {"wheelset_index", static_cast<double>(d.wheelset + 1)}, {"time_s", d.time},
               {"chainage_m", d.chainage}, {"value_m", d.value}, {"limit_m", d.limit}};
  return r;
}

namespace {
constexpr double kContactHalfSpacing = 0.75;  // m, nominal lateral position of the wheels' contact points

bool drawsCarbody(const CarDescription& d) { return d.carbody_length > 0 && d.carbody_width > 0 && d.carbody_height > d.floor_height; }
bool anyCarbody(const std::vector<std::unique_ptr<Car>>& cars) {
  for (const auto& c : cars)
    if (drawsCarbody(c->model().description())) return true;
  return false;
}
// The box corners relative to the carbody's CoG, in VTK's hexahedron order (bottom face, then top).
std::array<Vec3, 8> boxCorners(const CarDescription& d) {
  const CarBody& b = d.bodies[static_cast<std::size_t>(d.carbody)];
  const double hx = 0.5 * d.carbody_length, hy = 0.5 * d.carbody_width;
  const double z0 = d.floor_height - b.height, z1 = d.carbody_height - b.height;
  return {{{-hx, -hy, z0}, {hx, -hy, z0}, {hx, hy, z0}, {-hx, hy, z0}, {-hx, -hy, z1}, {hx, -hy, z1}, {hx, hy, z1}, {-hx, hy, z1}}};
}
// Body i's point r (relative to its CoG, body axes) displaced by the body's translation and small
// rotation, plus the car's travel since t0.
void pointMotion(const Car& car, int body, const Vec3& r, double travel, double* out) {
  const Vector& q = car.q();
  const Index o = 6 * body;
  const double ox = q(o + 3), oy = q(o + 4), oz = q(o + 5);  // roll, pitch, yaw
  out[0] = travel + q(o) + (oy * r[2] - oz * r[1]);
  out[1] = q(o + 1) + (oz * r[0] - ox * r[2]);
  out[2] = q(o + 2) + (ox * r[1] - oy * r[0]);
}
}  // namespace

std::vector<FieldMesh> carFieldMeshes(const std::vector<std::unique_ptr<Car>>& cars, double t0) {
  std::vector<FieldMesh> meshes;
  auto add = [](FieldMesh& m, double x, double y, double z) { m.points.insert(m.points.end(), {x, y, z}); };
  if (anyCarbody(cars)) {
    FieldMesh m;
    m.name = "carbodies";
    m.description = "Carbody boxes (carbody_length x carbody_width, floor to roof), rigid-body motion, travel since t0 included";
    m.cell_type = FieldMesh::CellType::kHexahedron;
    for (const auto& c : cars) {
      const CarDescription& d = c->model().description();
      if (!drawsCarbody(d)) continue;
      const CarBody& b = d.bodies[static_cast<std::size_t>(d.carbody)];
      const int first = static_cast<int>(m.pointCount());
      for (const Vec3& r : boxCorners(d)) add(m, c->chainageAt(t0) + b.x0 + r[0], r[1], b.height + r[2]);
      for (int k = 0; k < 8; ++k) m.cells.push_back(first + k);
    }
    meshes.push_back(std::move(m));
  }
  FieldMesh w;
  w.name = "wheelsets";
  w.description = "Axles between the wheels' nominal contact points (+-0.75 m) at the axle height, travel since t0 included";
  w.cell_type = FieldMesh::CellType::kLine;
  for (const auto& c : cars) {
    const CarDescription& d = c->model().description();
    for (int ws : c->model().wheelsets()) {
      const CarBody& b = d.bodies[static_cast<std::size_t>(ws)];
      const int first = static_cast<int>(w.pointCount());
      add(w, c->chainageAt(t0) + b.x0, kContactHalfSpacing, b.height);
      add(w, c->chainageAt(t0) + b.x0, -kContactHalfSpacing, b.height);
      w.cells.insert(w.cells.end(), {first, first + 1});
    }
  }
  meshes.push_back(std::move(w));
  return meshes;
}

void carFieldDisplacement(const std::vector<std::unique_ptr<Car>>& cars, double t0, std::size_t mesh, std::span<double> out) {
  const bool boxes = anyCarbody(cars);
  std::size_t k = 0;
  if (boxes && mesh == 0) {
    for (const auto& c : cars) {
      const CarDescription& d = c->model().description();
      if (!drawsCarbody(d)) continue;
      const double travel = c->chainageAt(c->time()) - c->chainageAt(t0);
      for (const Vec3& r : boxCorners(d)) {
        pointMotion(*c, d.carbody, r, travel, &out[k]);
        k += 3;
      }
    }
    return;
  }
  for (const auto& c : cars) {
    const double travel = c->chainageAt(c->time()) - c->chainageAt(t0);
    for (int ws : c->model().wheelsets())
      for (double y : {kContactHalfSpacing, -kContactHalfSpacing}) {
        pointMotion(*c, ws, {0.0, y, 0.0}, travel, &out[k]);
        k += 3;
      }
  }
}

}  // namespace hstsim::vehicle
