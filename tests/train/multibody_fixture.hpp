#pragma once
// What the multibody-train tests share: a train section read through the case reader (the
// library file by include) and one contact table for every test of a binary.
#include <string>

#include "../vehicle/vehicle_fixtures.hpp"
#include "hstsim/io/config_tree.hpp"
#include "hstsim/io/config_visitors.hpp"
#include "subsystems/train/multibody_train.hpp"

namespace multibody_test {

// The library's CRH380A-like train, plus `extra` (YAML lines of multibody_train).
inline hstsim::train::MultibodyTrainConfig trainConfig(const std::string& extra) {
  const std::string text = "include: ../library/train_crh380a_multibody.yaml\n" + extra;
  hstsim::train::MultibodyTrainConfig c;
  hstsim::io::readConfig(hstsim::io::ConfigTree::parse(text, vehicle_test::sourcePath("cases/train/test_multibody.yaml")), c);
  return c;
}

struct Fixture {
  hstsim::wheel_rail::TableVehicleContact contact{vehicle_test::crh380aContact()};
  hstsim::line::Alignment straight{hstsim::line::AlignmentConfig{}};
};

inline Fixture& fixture() {
  static Fixture f;  // the contact table is built once for all tests
  return f;
}

// Kinetic energy of the train relative to the ground: every body's translation (the frames at
// V along x) and rotation (the wheelsets' spin V/r0 + its perturbation), straight level track.
inline double kineticEnergy(const hstsim::train::MultibodyTrain& train) {
  const double V = train.frameSpeed(), r0 = fixture().contact.rollingRadius();
  double e = 0;
  for (std::size_t i = 0; i < train.carCount(); ++i) {
    const hstsim::vehicle::Car& c = train.car(i);
    const auto& bodies = c.model().description().bodies;
    for (std::size_t k = 0; k < bodies.size(); ++k) {
      const auto& b = bodies[k];
      const double* v = c.v().data() + 6 * k;
      const double vx = V + v[0], wy = v[4] + (b.wheelset ? V / r0 : 0.0);
      e += 0.5 * b.mass * (vx * vx + v[1] * v[1] + v[2] * v[2]);
      e += 0.5 * (b.inertia[0] * v[3] * v[3] + b.inertia[1] * wy * wy + b.inertia[2] * v[5] * v[5]);
    }
  }
  return e;
}

}  // namespace multibody_test
