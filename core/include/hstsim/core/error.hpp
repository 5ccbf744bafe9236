#pragma once
// Error types. Each carries the process exit code the command line maps it to, so the
// place that detects a problem decides how the run ends (docs/architecture.md, "Errors").
#include <stdexcept>
#include <string>

namespace hstsim {

enum class ExitCode : int {
  kOk = 0,
  kBadInput = 1,       // case file, command line or data file wrong
  kSolverFailure = 2,  // an integrator or solver gave up
  kIoFailure = 3,      // results/checkpoint file could not be written or read
  kInterrupted = 130,  // SIGINT/SIGTERM: a checkpoint was written, the run can be restarted
};

class Error : public std::runtime_error {
 public:
  Error(ExitCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ExitCode exitCode() const noexcept { return code_; }

 private:
  ExitCode code_;
};

// Bad input. The message is complete and user-facing, e.g.
// "cases/x.yaml:12:5: bridge.spans[2].length: must be > 0, got -32".
class InputError : public Error {
 public:
  explicit InputError(const std::string& message) : Error(ExitCode::kBadInput, message) {}
};

// A solver failure names the subsystem, the simulated time and the solver's own flag.
class SolverError : public Error {
 public:
  SolverError(const std::string& subsystem, double time, int flag, const std::string& what);
  const std::string& subsystem() const noexcept { return subsystem_; }
  double time() const noexcept { return time_; }
  int flag() const noexcept { return flag_; }

 private:
  std::string subsystem_;
  double time_;
  int flag_;
};

class IoError : public Error {
 public:
  explicit IoError(const std::string& message) : Error(ExitCode::kIoFailure, message) {}
};

}  // namespace hstsim
