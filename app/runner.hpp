#pragma once
// Runs a case: validation, output folder, the macro-step loop with output, checkpoints,
// signals and progress, and restart from a checkpoint.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/case_config.hpp"
#include "hstsim/core/cosim.hpp"

namespace hstsim::app {

struct RunOptions {
  std::filesystem::path case_file;          // run: the case; restart: unused
  std::vector<std::string> overrides;       // --set key.path=value
  std::filesystem::path output_dir;         // empty: results/<case name>
  int threads = 0;                          // 0: the case's simulation.threads
  bool overwrite = false;                   // replace an existing results folder
  std::optional<std::filesystem::path> restart_checkpoint;  // continue from this checkpoint
  bool progress = true;
};

// Loads and validates a case (includes, overrides); throws InputError.
CaseConfig loadCase(const std::filesystem::path& file, const std::vector<std::string>& overrides);

// Runs (or continues) a case. Returns the exit code (0 done, 130 interrupted with a
// checkpoint); throws hstsim::Error on bad input, solver failure or I/O failure.
int run(const RunOptions& options);

// Continues the run in `dir` from its newest checkpoint.
int restart(const std::filesystem::path& dir, int threads, bool progress);

// True when the folder's results say the run completed (false for a file cut short by a kill).
bool runCompleted(const std::filesystem::path& dir);
// The earliest stop request of any of the scheduler's components (a derailment), or none.
std::optional<StopRequest> stopRequest(const Scheduler& sch);

// Writes `text` to a temporary file, fsyncs it and renames it over `path` (then fsyncs the
// folder): readers see the old file or the new one, never a part. IoError on failure.
void writeFileAtomically(const std::filesystem::path& path, const std::string& text);

// Locations inside a run folder.
inline std::filesystem::path resultsPath(const std::filesystem::path& dir) { return dir / "results.h5"; }
inline std::filesystem::path effectiveCasePath(const std::filesystem::path& dir) { return dir / "case.effective.yaml"; }
inline std::filesystem::path checkpointDir(const std::filesystem::path& dir) { return dir / "checkpoints"; }

}  // namespace hstsim::app
