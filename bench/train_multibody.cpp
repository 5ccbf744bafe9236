// Cost of the train of multibody cars integrated car by car: 1, 2, 4, 8, 16 CRH380A-like cars
// (7 bodies x 6 DOF, library car ends) at 350 km/h on straight track with TB/T 3352
// irregularities, S1002 / UIC60 1:40 contact table, Polach creep, Zhai at 0.25 ms, 1 ms macro
// steps (the partitions' exchange interval); and 16 cars in P = 2 partitions on 1 and 2
// threads. Prints the wall time per car and simulated second (best of 5, outputs not written).
// Not a test.   bench_train_multibody [simulated seconds = 2]
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "coupling/wheel_rail/vehicle_contact.hpp"
#include "hstsim/io/config_tree.hpp"
#include "hstsim/io/config_visitors.hpp"
#include "subsystems/train/multibody_train.hpp"

using namespace hstsim;

namespace {

std::string source(const std::string& rel) { return std::string(HSTSIM_SOURCE_DIR) + "/" + rel; }

train::MultibodyTrainConfig formation(std::size_t cars, int partitions) {
  std::string f = "formation: [";
  for (std::size_t i = 0; i < cars; ++i) f += std::string(i ? ", " : "") + (i % 4 == 2 ? "trailer" : "motor");
  const std::string text = "include: ../library/train_crh380a_multibody.yaml\n" + f + "]\nspeed: 97.2222222222222\nstart: 420.0\npartitions: " +
                           std::to_string(partitions) + "\nintegrator: {method: zhai, step: 2.5e-4}\n";
  train::MultibodyTrainConfig c;
  io::readConfig(io::ConfigTree::parse(text, source("cases/train/bench.yaml")), c);
  return c;
}

struct Setup {
  wheel_rail::TableVehicleContact contact{[] {
    wheel_rail::VehicleContactConfig c;
    c.wheel_profile = source("cases/library/profiles/MBench_S1002_v3.prw");
    c.rail_profile = source("cases/library/profiles/MBench_UIC60_v3.prr");
    c.nominal_radius = 0.43;
    c.flange_back = 1.353;
    c.creep = wheel_rail::VehicleCreepModel::kPolachDry;
    return c;
  }()};
  line::Alignment line{line::AlignmentConfig{}};
  line::TrackIrregularity irregularity{[] {
    line::IrregularityConfig ic;
    ic.seed = 2026;
    ic.length = 1000.0;
    return line::TrackIrregularity::generate(ic);
  }()};
};

double secondsPerCarSecond(const Setup& s, std::size_t cars, int partitions, int threads, double duration) {
  omp_set_num_threads(threads);
  const auto cfg = formation(cars, partitions);
  double best = 1e30;
  for (int rep = 0; rep < 5; ++rep) {
    train::MultibodyTrain t("multibody_train", cfg, s.contact, s.line, &s.irregularity);
    t.initialize(0.0);
    const long steps = std::lround(duration / 1e-3);
    const auto t0 = std::chrono::steady_clock::now();
    for (long k = 0; k < steps; ++k) t.advance(static_cast<double>(k) * 1e-3, 1e-3);
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best / (static_cast<double>(cars) * duration);
}

}  // namespace

int main(int argc, char** argv) {
  const double duration = argc > 1 ? std::atof(argv[1]) : 2.0;
  const Setup s;
  std::printf("cars  partitions  threads  wall per car and simulated second [ms]  (x real time per car)\n");
  for (std::size_t n : {1, 2, 4, 8, 16}) {
    const double c = secondsPerCarSecond(s, n, 1, 1, duration);
    std::printf("%4zu  %10d  %7d  %8.2f  (%.1f)\n", n, 1, 1, 1e3 * c, 1.0 / c);
  }
  const double one = secondsPerCarSecond(s, 16, 2, 1, duration), two = secondsPerCarSecond(s, 16, 2, 2, duration);
  std::printf("%4d  %10d  %7d  %8.2f\n%4d  %10d  %7d  %8.2f   (speed-up %.2fx)\n", 16, 2, 1, 1e3 * one, 16, 2, 2, 1e3 * two, one / two);
  return 0;
}
