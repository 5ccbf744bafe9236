#pragma once
// The whole case file: one struct per top-level section, each with its schema (core/schema.hpp).
// The application is the composition root: it is the only place that knows every subsystem.
#include <cmath>
#include <cstdint>
#include <string>

#include "hstsim/core/cosim.hpp"
#include "hstsim/core/schema.hpp"
#include "subsystems/bridge/viaduct_config.hpp"
#include "subsystems/moving_loads/moving_load_train.hpp"

namespace hstsim::app {

struct CaseInfo {
  std::string name = "case";
  std::string description;

  template <class V>
  void visit(V& v) {
    v.required("name", name, {"-", "Case name (used for the default output folder)"});
    v.optional("description", description, {"-", "Free text stored with the results"});
    v.check(!name.empty() && name.find('/') == std::string::npos, "name", "must be a non-empty name without '/'");
  }
};

struct SimulationConfig {
  double start_time = 0.0;     // s
  double duration = 1.0;       // s
  double macro_step = 1e-3;    // s
  SchedulerOrder order = SchedulerOrder::kGaussSeidel;
  int threads = 1;

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("start_time", start_time, {"s", "Simulated time at the start"});
    v.required("duration", duration, {"s", "Simulated time span"}, s::positive());
    v.optional("macro_step", macro_step, {"s", "Base macro step H of the co-simulation"}, s::Range{0.0, 0.1, true, false});
    v.choice("order", order, {{"gauss_seidel", SchedulerOrder::kGaussSeidel}, {"jacobi", SchedulerOrder::kJacobi}},
             {"-", "Component order in a macro step: sequential with newest values, or concurrent (OpenMP)"});
    v.optional("threads", threads, {"-", "OpenMP threads (command line --threads wins); results do not depend on it"}, s::between(1, 1024));
  }
};

struct OutputConfig {
  double interval = 1e-3;   // s
  int block_rows = 1024;
  int compression = 4;

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("interval", interval, {"s", "Time between output rows (a multiple of simulation.macro_step)"}, s::positive());
    v.optional("block_rows", block_rows, {"-", "Rows buffered per series before a block is written"}, s::between(16, 1 << 20));
    v.optional("compression", compression, {"-", "Deflate level of the result datasets (0 = none)"}, s::between(0, 9));
  }
};

struct CheckpointConfig {
  double segment = 0.1;   // s
  double interval = 1.0;  // s
  int keep = 3;

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("segment", segment, {"s", "Integrators restart every segment (a multiple of macro_step); a signal stops the run at the next segment boundary"}, s::positive());
    v.optional("interval", interval, {"s", "Simulated time between checkpoints (a multiple of segment)"}, s::positive());
    v.optional("keep", keep, {"-", "Checkpoints kept on disk (older ones are deleted)"}, s::between(1, 1000));
  }
};

struct AxleLoadCouplingConfig {
  int interval = 1;
  double predictor_lambda = 0.0;

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("interval", interval, {"-", "Exchange every this many macro steps"}, s::between(1, 100000));
    v.optional("predictor_lambda", predictor_lambda, {"-", "Relaxation-factor predictor λ: f = (1+λ)f_i − λf_(i−1); 0 holds the last value"}, s::between(0.0, 1.0));
  }
};

struct CouplingsConfig {
  AxleLoadCouplingConfig axle_loads;

  template <class V>
  void visit(V& v) {
    v.section("axle_loads", axle_loads, {"", "Moving axle loads on the bridge deck"});
  }
};

struct CaseConfig {
  CaseInfo info;
  SimulationConfig simulation;
  OutputConfig output;
  CheckpointConfig checkpoint;
  bridge::ViaductConfig bridge;
  moving_loads::MovingLoadConfig train;
  CouplingsConfig couplings;

  template <class V>
  void visit(V& v) {
    v.section("case", info, {"", "Name and description"}, true);
    v.section("simulation", simulation, {"", "Time span, macro step and scheduler"}, true);
    v.section("output", output, {"", "Results file"});
    v.section("checkpoint", checkpoint, {"", "Segments and checkpoints"});
    v.section("bridge", bridge, {"", "Viaduct (frame-element girders, bearings, piers)"}, true);
    v.section("train", train, {"", "Train of moving axle loads"}, true);
    v.section("couplings", couplings, {"", "Coupling exchange settings"});
    const double H = simulation.macro_step;
    auto multiple = [](double a, double b) {
      const double n = std::round(a / b);
      return n >= 1 && std::abs(n * b - a) <= 1e-9 * a;
    };
    v.check(multiple(output.interval, H), "output", "output.interval must be a multiple of simulation.macro_step");
    v.check(multiple(checkpoint.segment, H), "checkpoint", "checkpoint.segment must be a multiple of simulation.macro_step");
    v.check(multiple(checkpoint.interval, checkpoint.segment), "checkpoint", "checkpoint.interval must be a multiple of checkpoint.segment");
    v.check(multiple(simulation.duration, H), "simulation", "simulation.duration must be a multiple of simulation.macro_step");
    v.check(bridge.integrator.method != IntegrationMethod::kSdirk || multiple(H, bridge.integrator.max_step), "bridge",
            "with bridge.integrator.method sdirk, simulation.macro_step must be a multiple of bridge.integrator.max_step (the fixed step)");
    v.check(multiple(checkpoint.segment, couplings.axle_loads.interval * H), "couplings",
            "checkpoint.segment must be a multiple of couplings.axle_loads.interval macro steps");
  }
};

// Integer step counts derived from the (validated) times.
struct StepPlan {
  std::int64_t total, output_every, segment_steps, checkpoint_every;
};
inline StepPlan stepPlan(const CaseConfig& c) {
  const double H = c.simulation.macro_step;
  auto steps = [&](double t) { return static_cast<std::int64_t>(std::llround(t / H)); };
  return {steps(c.simulation.duration), steps(c.output.interval), steps(c.checkpoint.segment), steps(c.checkpoint.interval)};
}

}  // namespace hstsim::app
