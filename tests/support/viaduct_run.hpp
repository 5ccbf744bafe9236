#pragma once
// Drives a Viaduct with a MovingLoadTrain through the scheduler, recording every macro step,
// exactly as the application does (tests use the production path, not a shortcut).
#include <cstdio>
#include <vector>

#include "coupling/moving_load/axle_loads_on_deck.hpp"
#include "subsystems/bridge/viaduct.hpp"
#include "subsystems/moving_loads/moving_load_train.hpp"
#include "support/memory_recorder.hpp"

namespace hstsim::test {

// A single simply supported span on rigid supports, undamped, for closed-form comparisons.
inline bridge::ViaductConfig pinnedSpan(double length, int elements) {
  bridge::ViaductConfig c;
  c.spans = {length};
  c.elements_per_span = elements;
  c.bearings.rigid = true;
  c.piers.model = bridge::PierModel::kRigid;
  c.damping.model = bridge::DampingModel::kNone;
  c.load_height = 0.0;
  c.integrator.rtol = 1e-8;
  c.integrator.atol_displacement = 1e-12;
  c.integrator.atol_velocity = 1e-10;
  return c;
}

struct MidspanHistory {
  std::vector<double> t, w;  // time, midspan vertical displacement of span 1
};

inline MidspanHistory runMovingLoads(const bridge::ViaductConfig& bc, const moving_loads::MovingLoadConfig& mc,
                                     double duration, double macro_step) {
  bridge::Viaduct deck("bridge", bc);
  moving_loads::MovingLoadTrain train("train", mc);
  coupling::AxleLoadsOnDeck link("axles_on_deck", 1, 0.0, train, deck);
  SchedulerSettings s;
  s.macro_step = macro_step;
  s.segment_steps = 1000000;  // one segment: nothing restarts inside a validation run
  Scheduler sch(s);
  sch.add(train);
  sch.add(deck);
  sch.add(link);
  MemoryRecorder rec;
  deck.declareOutputs(rec);
  sch.initialize();
  MidspanHistory h;
  const auto steps = static_cast<long>(duration / macro_step + 0.5);
  for (long k = 0; k < steps; ++k) {
    sch.step();
    h.t.push_back(sch.time());
    h.w.push_back(deck.displacement()(deck.model().midspanDof(0, 2)));
  }
  const IntegratorStatistics st = deck.statistics();
  std::printf("[stats] %ld macro steps, %ld integrator steps, %ld residuals, %ld Jacobians, %ld KLU factorisations\n", steps, st.steps,
              st.residual_evaluations, st.jacobian_evaluations, st.linear_solver_setups);
  return h;
}

}  // namespace hstsim::test
