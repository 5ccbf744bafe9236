#pragma once
// The result series of one car, the same for a car on its own (Vehicle) and for every car of a
// train (train::MultibodyTrain), so that `hstsim report` computes the same indices for each.
// Under <car name>/: chainage (m), speed (m/s), body_displacement (m, rad: x y z roll pitch yaw
// of every body in its track frame), wheel_vertical_force Q and wheel_lateral_force Y (N, on
// each wheel in its wheelset's track frame, Y + left), wheelset_lateral_force (N, Y_left +
// Y_right), carbody_acceleration (m/s², longitudinal, lateral and vertical at the floor points
// over the bogie centres, relative to the track frame: the quasi-static curving share
// V²/R − g·φ is not in it), bogie_lateral_acceleration (m/s², frame CoG), holding_force (N).
#include <vector>

#include "hstsim/core/cosim.hpp"
#include "subsystems/vehicle/car.hpp"

namespace hstsim::vehicle {

struct CarSeries {
  int chainage = -1, speed = -1, bodies = -1, wheel_q = -1, wheel_y = -1, wheelset_y = -1, carbody_acc = -1, bogie_acc = -1, holding = -1;
};

CarSeries declareCarSeries(OutputRecorder& out, const Car& car);
// row: scratch of at least the car's DOF count (no allocation per record).
void recordCarSeries(OutputRecorder& out, const Car& car, const CarSeries& series, std::vector<double>& row);

}  // namespace hstsim::vehicle
