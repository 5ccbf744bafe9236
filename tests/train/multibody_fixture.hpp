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

}  // namespace multibody_test
