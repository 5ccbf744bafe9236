// Benchmark (not a test): wheel contact evaluations per second and core. One evaluation =
// one wheel: table geometry lookup (shared by the two wheels of a wheelset), Hertz patch from
// the contact curvatures and the normal force, creepages, and the creep-force model.
//   build/bin/bench_wheel_rail_contact [PROFILE_DIR]   (default: the test copy of the profiles)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "coupling/wheel_rail/contact_geometry.hpp"
#include "coupling/wheel_rail/creep_force.hpp"
#include "coupling/wheel_rail/hertz.hpp"

using namespace hstsim::wheel_rail;

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : std::string(HSTSIM_SOURCE_DIR) + "/tests/wheel_rail_geometry/data";
  const ContactGeometry pair(loadProfile(dir + "/MBench_S1002_v3.prw"), loadProfile(dir + "/MBench_UIC60_v3.prr"));
  const ContactTable table(pair, 0.012, 5e-4);
  const Material steel;
  const double Q = 70e3, r0 = 0.46, yaw = 1e-3;
  struct Variant {
    const char* name;
    CreepModel model;
    FastsimOptions fastsim;
  };
  const Variant variants[] = {{"Kalker linear", CreepModel::KalkerLinear, {}},
                              {"Shen-Hedrick-Elkins", CreepModel::ShenHedrickElkins, {}},
                              {"Polach (dry)", CreepModel::Polach, {}},
                              {"FASTSIM 20x20", CreepModel::Fastsim, {20, 20, TractionBound::Parabolic}}};
  // The parts on their own, to see where the time goes.
  auto rate = [](auto&& body) {
    long n = 0;
    double elapsed = 0, sink = 0;
    const auto t0 = std::chrono::steady_clock::now();
    while (elapsed < 0.5) {
      for (int k = 0; k < 1000; ++k) sink += body(n + k);
      n += 1000;
      elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    return std::pair<double, double>{n / elapsed, sink};
  };
  const auto lookup = rate([&](long k) { return table.lookup(8e-3 * std::sin(1e-3 * k)).wheel[0].points[0].radius; });
  const ContactPoint c0 = table.lookup(3e-3).wheel[0].points[0];
  const auto hertz = rate([&](long k) {
    const HertzContact h({c0.curvWheelRolling, c0.curvWheelLateral * (1 + 1e-9 * (k & 7)), c0.curvRailRolling, c0.curvRailLateral}, steel);
    return h.fromForce(Q).a;
  });
  std::printf("parts: table lookup %.0f /s (per wheelset), Hertz patch %.0f /s (per wheel)   (%g %g)\n", lookup.first,
              hertz.first, lookup.second, hertz.second);
  std::printf("wheel contact evaluations per second (1 thread; S1002/UIC60 1:40, table geometry, Q = 70 kN):\n");
  for (const Variant& v : variants) {
    const CreepForceModel creep(v.model, steel, PolachParameters::dry(), v.fastsim);
    double checksum = 0;
    long evaluations = 0;
    const auto t0 = std::chrono::steady_clock::now();
    double elapsed = 0;
    while (elapsed < 1.0) {
      for (int k = 0; k < 1000; ++k) {
        const double y = 8e-3 * std::sin(1e-3 * static_cast<double>(evaluations + k));  // sweeps tread and flange
        const ContactState s = table.lookup(y);
        for (int side = 0; side < 2; ++side) {
          const ContactPoint& c = s.wheel[side].points[0];
          const HertzContact hertz({c.curvWheelRolling, c.curvWheelLateral, c.curvRailRolling, c.curvRailLateral}, steel);
          const ContactPatch patch = hertz.fromForce(Q / std::cos(c.angle));
          const double sigma = side == 0 ? 1.0 : -1.0;
          const Creepage cr{1.0 - c.radius / r0, -yaw * std::cos(c.angle), -sigma * std::sin(c.angle) / r0};
          const CreepForce f = creep.evaluate(patch, cr, 0.3, 50.0);
          checksum += f.fx + f.fy;
        }
      }
      evaluations += 1000;
      elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    std::printf("  %-20s %10.0f wheel evaluations/s   (checksum %.3e)\n", v.name, 2.0 * evaluations / elapsed, checksum);
  }
  return 0;
}
