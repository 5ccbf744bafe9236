#include "hstsim/core/error.hpp"

#include <cstdio>

namespace hstsim {

namespace {
std::string solverMessage(const std::string& subsystem, double time, int flag, const std::string& what) {
  char t[64];
  std::snprintf(t, sizeof t, "%.9g", time);
  return "solver failure in subsystem '" + subsystem + "' at t = " + t + " s (flag " +
         std::to_string(flag) + "): " + what;
}
}  // namespace

SolverError::SolverError(const std::string& subsystem, double time, int flag, const std::string& what)
    : Error(ExitCode::kSolverFailure, solverMessage(subsystem, time, flag, what)),
      subsystem_(subsystem),
      time_(time),
      flag_(flag) {}

}  // namespace hstsim
