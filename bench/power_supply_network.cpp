// Cost of the traction network solve per exchange (subsystems/power_supply): a 60 km two-track
// 2x25 kV AT section (library conductors, one substation at 0 km, ATs every 15 km) with 1, 2 and
// 10 trains of two pantographs each (4-6 MW per train: 10 trains draw ~48 MW), constant power with the limitation, trains moving 8.3 m per
// exchange (300 km/h, 0.1 s macro step) on both tracks. Prints the wall time per exchange (best
// of 3), the pattern rebuilds (a train passing an AT or another train) and the share of full
// factorisations. Not a test.   bench_power_supply [exchanges = 3000]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "subsystems/power_supply/traction_network.hpp"

using namespace hstsim::power_supply;

namespace {

PowerSupplyConfig network() {
  PowerSupplyConfig c;
  c.start = 0;
  c.end = 60000;
  auto add = [&](const char* name, ConductorGroup g, double y, double z, double d, double r, double gmr = 0) {
    ConductorConfig k;
    k.name = name;
    k.group = g;
    k.y = y;
    k.z = z;
    k.diameter = d;
    k.resistance = r;
    k.gmr = gmr;
    c.line.conductors.push_back(k);
  };
  // cases/library/power_2x25kv_at.yaml
  add("C", ConductorGroup::kContact, 0.0, 5.0, 0.01549, 0.1451);
  add("M", ConductorGroup::kContact, 0.0, 6.5, 0.0175, 0.794);
  add("F", ConductorGroup::kFeeder, -3.9175, 8.7, 0.0234, 0.056);
  add("PW", ConductorGroup::kRail, -3.2675, 6.0, 0.0163, 0.2143);
  add("R1", ConductorGroup::kRail, 0.7175, 0.0, 0.146, 0.024, 0.056852);
  add("R2", ConductorGroup::kRail, -0.7175, 0.0, 0.146, 0.024, 0.056852);
  c.line.tracks = {TrackConductorsConfig{0.0, false}, TrackConductorsConfig{5.0, true}};
  c.line.rail_earth_conductance = 0.5;
  SubstationConfig s;
  s.name = "ss";
  c.substations = {s};
  for (double x : {15000.0, 30000.0, 45000.0, 60000.0}) {
    AutotransformerConfig a;
    a.chainage = x;
    c.autotransformers.push_back(a);
  }
  return c;
}

struct Result {
  double seconds_per_exchange;
  long analyses, factorisations, refactorisations;
  double iterations;
};

Result run(int trains, long exchanges) {
  const PowerSupplyConfig cfg = network();
  Result best{1e30, 0, 0, 0, 0};
  for (int rep = 0; rep < 3; ++rep) {
    TractionNetwork n(cfg);
    std::vector<PantographInput> p;
    for (int i = 0; i < trains; ++i)
      for (int k = 0; k < 2; ++k) {
        PantographInput q;
        char name[32];
        std::snprintf(name, sizeof name, "t%d/%d", i, k);
        q.name = name;
        q.track = i % 2;
        const double lead = 1000.0 + 58000.0 * (i + 0.5) / trains;
        q.chainage = lead - (q.track == 0 ? 200.0 : -200.0) * k;
        q.load = {0.5 * (4e6 + 1e6 * (i % 3)), true};  // 4-6 MW per train, shared by its two pantographs
        p.push_back(q);
      }
    n.setPantographs(p);
    n.solve(0.0, true);
    long iterations = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (long e = 1; e <= exchanges; ++e) {
      for (auto& q : n.pantographs()) {
        q.chainage += q.track == 0 ? 8.3 : -8.3;
        if (q.chainage > 59900) q.chainage -= 58000;  // wrap round: trains keep entering the section
        if (q.chainage < 100) q.chainage += 58000;
      }
      n.solve(0.1 * e, e % 100 == 0);  // a full factorisation at every segment start (10 s)
      iterations += n.lastIterations();
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / exchanges;
    if (s < best.seconds_per_exchange)
      best = {s, n.network().analyses(), n.network().factorisations(), n.network().refactorisations(), double(iterations) / exchanges};
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  const long exchanges = argc > 1 ? std::atol(argv[1]) : 3000;
  std::printf("trains  pantographs  us/exchange  pattern rebuilds  factorisations  refactorisations  Newton it./exchange\n");
  for (int t : {1, 2, 10}) {
    const Result r = run(t, exchanges);
    std::printf("%6d  %11d  %11.1f  %16ld  %14ld  %16ld  %19.2f\n", t, 2 * t, 1e6 * r.seconds_per_exchange, r.analyses, r.factorisations,
                r.refactorisations, r.iterations);
  }
  return 0;
}
