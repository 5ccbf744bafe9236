#pragma once
// The result series of one car, the same for a car on its own (Vehicle) and for every car of a
// train (train::MultibodyTrain), so that `hstsim report` computes the same indices for each.
// Under <car name>/: chainage (m), speed (m/s), body_displacement (m, rad: x y z roll pitch yaw
// of every body in its track frame; with a flexible carbody followed by the modal coordinates),
// wheel_vertical_force Q and wheel_lateral_force Y (N, on each wheel in its wheelset's track
// frame, Y + left), wheelset_lateral_force (N, Y_left + Y_right), carbody_acceleration (m/s²,
// longitudinal, lateral and vertical at the floor points over the bogie centres and at mid-car,
// relative to the track frame, with the flexible carbody's elastic part: the quasi-static
// curving share V²/R − g·φ is not in it), bogie_lateral_acceleration (m/s², frame CoG),
// holding_force (N); with a flexible carbody carbody_stress (Pa) and carbody_strain (-) at its
// output points. Running safety (issue 14), per wheel: static_wheel_load (N, the constant Q_static
// of the car's statics), derailment_coefficient (Y/Q towards the flange, unfiltered),
// wheel_unloading (ΔQ/Q = (Q_static − Q)/Q_static), wheel_lift (m, separation from the rail while
// the wheel carries no load), flange_climb (m, the contact point's radius increase over the
// rolling circle); per wheelset wheelset_rail_lateral_displacement (m, relative to its rails; a
// derailment beyond the contact's lateral range); derailment_limits (m, constant: the contact's
// lateral range and the flange height, the two derailment criteria).
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "hstsim/core/cosim.hpp"
#include "hstsim/core/field_output.hpp"
#include "hstsim/core/stop_request.hpp"
#include "subsystems/vehicle/car.hpp"

namespace hstsim::vehicle {

struct CarSeries {
  int chainage = -1, speed = -1, bodies = -1, wheel_q = -1, wheel_y = -1, wheelset_y = -1, carbody_acc = -1, bogie_acc = -1, holding = -1;
  int stress = -1, strain = -1;  // flexible carbody with output points
  int static_q = -1, yq = -1, unloading = -1, lift = -1, climb = -1, rail_lateral = -1, limits = -1;  // running safety
};

// The scratch row recordCarSeries needs for a car of this model.
std::size_t carSeriesRowSize(const CarModel& model);

CarSeries declareCarSeries(OutputRecorder& out, const Car& car);
// row: scratch of at least carSeriesRowSize (no allocation per record).
void recordCarSeries(OutputRecorder& out, const Car& car, const CarSeries& series, std::vector<double>& row);

// The run's stop request for the earliest derailment among `cars` (ties: the front-most car), or
// none: kind "derailment", the record car (its name), wheelset (body name), wheel (left/right),
// kind (flange_climb / wheel_lift), car_index and wheelset_index (from 1), time_s, chainage_m
// (the car centre's), value_m and limit_m (Derailment).
std::optional<StopRequest> derailmentStopRequest(const std::vector<std::unique_ptr<Car>>& cars);

// Snapshots (ParaView, core field_output.hpp) of a set of cars in the developed line's axes:
// "carbodies", a box per car whose type gives carbody_length, carbody_width and carbody_height
// (floor_height to the roof), and "wheelsets", each axle a line between its two wheels at the
// axle's height (±0.75 m, the nominal contact points). The reference position is the cars' place
// at time t0; the displacement carries their travel along the line since then plus each body's
// motion (translation + small rotation ω × r about its CoG). The carbody of a flexible car is
// drawn rigid (its frame's motion).
std::vector<FieldMesh> carFieldMeshes(const std::vector<std::unique_ptr<Car>>& cars, double t0);
void carFieldDisplacement(const std::vector<std::unique_ptr<Car>>& cars, double t0, std::size_t mesh, std::span<double> out);

}  // namespace hstsim::vehicle
