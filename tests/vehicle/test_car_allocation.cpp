// A car's time step allocates nothing (guide: no allocation in per-step inner loops): Zhai steps
// of the CRH380A-like car on TB/T 3352 irregularities, Polach creep, contact table, with the
// rigid and with the flexible carbody.
#include <gtest/gtest.h>

#include <atomic>

#include "subsystems/vehicle/car.hpp"
#include "vehicle_fixtures.hpp"

// Counted by the global allocator of allocation_counter.cpp.
extern std::atomic<long> hstsim_test_allocations;

namespace {

namespace vh = hstsim::vehicle;

void expectStepsDoNotAllocate(const vh::CarTypeConfig& type) {
  const auto cfg = vehicle_test::crh380aContact();
  const hstsim::wheel_rail::TableVehicleContact contact(cfg);
  const vh::CarModel model(vh::describeCar(type), contact);
  const hstsim::line::Alignment line(hstsim::line::AlignmentConfig{});
  hstsim::line::IrregularityConfig ic;
  ic.length = 400.0;
  const auto irregularity = hstsim::line::TrackIrregularity::generate(ic);
  vh::Car car("car", model, line, &irregularity, 100.0, 97.2, vh::CarIntegratorSettings{});
  car.initialize(0.0);
  car.advanceTo(1e-3);  // first step (ψ = φ = 0) outside the count
  static void* volatile probe;
  const long start = hstsim_test_allocations.load();
  probe = ::operator new(sizeof(double));
  ::operator delete(probe);
  ASSERT_GT(hstsim_test_allocations.load(), start);  // the counting allocator is in place
  const long before = hstsim_test_allocations.load();
  car.advanceTo(0.05);
  EXPECT_EQ(hstsim_test_allocations.load(), before);
}

}  // namespace

TEST(CarAllocation, ZhaiStepsDoNotAllocate) { expectStepsDoNotAllocate(vehicle_test::readCarType("cases/library/vehicle_crh380a.yaml")); }

TEST(CarAllocation, FlexibleCarbodyStepsDoNotAllocate) {
  // The library's modal file (three modes).
  auto type = vehicle_test::readCarType("cases/library/vehicle_crh380a.yaml");
  vh::FlexibleCarbodyConfig modes;
  hstsim::io::readConfig(hstsim::io::ConfigTree::load(vehicle_test::sourcePath("cases/library/carbody_crh380a_modes.yaml")), modes);
  type.flexible_carbody = modes;
  expectStepsDoNotAllocate(type);
}
