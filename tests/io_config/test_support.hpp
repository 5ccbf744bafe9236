#pragma once
// A small case schema that exercises every visitor member: nested sections, a list of
// structs, an enum choice, an optional section, cross-field checks and all field types;
// and a fixture that runs in tests/io_config/data so that marks show relative paths, as
// they do for a user who passes a relative case file.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hstsim/core/schema.hpp"

namespace testcase {

namespace schema = hstsim::schema;

enum class Damping { kRayleigh, kModal };

struct Span {
  double length = 0;
  int elements = 4;
  template <class V>
  void visit(V& v) {
    v.required("length", length, {"m", "Span length"}, schema::positive());
    v.optional("elements", elements, {"-", "Frame elements per span"}, schema::atLeast(1));
  }
  bool operator==(const Span&) const = default;
};

struct DampingConfig {
  Damping type = Damping::kRayleigh;
  std::vector<double> frequencies{2.0, 20.0};
  double ratio = 0.02;
  template <class V>
  void visit(V& v) {
    v.choice("type", type, {{"rayleigh", Damping::kRayleigh}, {"modal", Damping::kModal}}, {"-", "Damping model"});
    v.optional("frequencies", frequencies, {"Hz", "Rayleigh frequencies"}, schema::positive());
    v.optional("ratio", ratio, {"-", "Damping ratio"}, schema::fraction());
    v.check(type != Damping::kRayleigh || frequencies.size() == 2, "frequencies",
            "Rayleigh damping needs exactly 2 frequencies");
  }
  bool operator==(const DampingConfig&) const = default;
};

struct Piers {
  double height = 10;
  double stiffness = 1e9;
  template <class V>
  void visit(V& v) {
    v.optional("height", height, {"m", "Pier height"}, schema::positive());
    v.optional("stiffness", stiffness, {"N/m", "Bearing stiffness"}, schema::positive());
  }
  bool operator==(const Piers&) const = default;
};

struct Bridge {
  std::string name = "viaduct";
  std::vector<Span> spans;
  DampingConfig damping;
  std::optional<Piers> piers;
  bool ballast = true;
  template <class V>
  void visit(V& v) {
    v.optional("name", name, {"", "Name in the results file"});
    v.list("spans", spans, {"", "Spans from the abutment on"}, 1);
    v.section("damping", damping, {"", "Structural damping"});
    v.optionalSection("piers", piers, {"", "Piers; absent = rigid ground"});
    v.optional("ballast", ballast, {"-", "Ballasted track"});
  }
  bool operator==(const Bridge&) const = default;
};

struct Simulation {
  double end_time = 1.0;
  double macro_step = 1e-3;
  double output_interval = 1e-2;
  std::int64_t seed = 42;
  std::vector<int> probes{0};
  template <class V>
  void visit(V& v) {
    v.required("end_time", end_time, {"s", "End time"}, schema::positive());
    v.optional("macro_step", macro_step, {"s", "Macro step"}, schema::positive());
    v.optional("output_interval", output_interval, {"s", "Output interval"}, schema::positive());
    v.optional("seed", seed, {"-", "Random seed"});
    v.optional("probes", probes, {"-", "Spans with probes"}, schema::nonNegative());
    v.check(output_interval >= macro_step, "output_interval", "must be >= macro_step");
  }
  bool operator==(const Simulation&) const = default;
};

struct Case {
  Bridge bridge;
  Simulation simulation;
  template <class V>
  void visit(V& v) {
    v.section("bridge", bridge, {"", "The bridge"}, true);
    v.section("simulation", simulation, {"", "Time span and steps"});
  }
  bool operator==(const Case&) const = default;
};

class InDataDir : public ::testing::Test {
 protected:
  void SetUp() override {
    previous_ = std::filesystem::current_path();
    std::filesystem::current_path(IO_CONFIG_DATA);
  }
  void TearDown() override { std::filesystem::current_path(previous_); }

 private:
  std::filesystem::path previous_;
};

}  // namespace testcase
