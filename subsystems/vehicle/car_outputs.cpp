#include "subsystems/vehicle/car_outputs.hpp"

#include <algorithm>
#include <span>
#include <string>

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

}  // namespace hstsim::vehicle
