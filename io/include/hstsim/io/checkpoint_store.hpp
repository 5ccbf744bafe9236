#pragma once
// Checkpoints: one HDF5 file per checkpoint, `checkpoint_<step, 12 digits>.h5` in one directory,
// holding a StateArchive plus the simulated time and step as root attributes.
//
// Layout (schema version 1): entry "a/b" is dataset b in group a. Reals are 1-D IEEE float64,
// ints 1-D int64 (either may have length 0), strings fixed-length byte strings of exactly their
// size (an empty string has a null dataspace), so read() returns the archive bit for bit.
// Root attributes: schema_version, time, step.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "hstsim/core/state_archive.hpp"

namespace hstsim::io {

inline constexpr int kCheckpointSchemaVersion = 1;

class CheckpointStore {
 public:
  // Creates `dir` if needed (IoError if impossible); keeps the newest `keep` (>= 1) checkpoints.
  CheckpointStore(std::filesystem::path dir, int keep);

  // Atomic and durable: the checkpoint is written as <name>.tmp, fsynced, renamed into place and
  // the directory fsynced, so a crash leaves either the previous set or the new checkpoint, never
  // a partial one under the final name. Then prunes to `keep`, and removes checkpoints with a
  // larger step than this one: they belong to the run abandoned by a restart from an earlier
  // checkpoint and no longer match the (truncated) results file. Returns the checkpoint's path.
  // Keys that are not plain paths ("a/b", no empty components): std::logic_error.
  std::filesystem::path write(const StateArchive& archive, double time, std::int64_t step);

  // IoError if the file is unreadable, not a checkpoint or of another schema version.
  static StateArchive read(const std::filesystem::path& checkpoint);
  static double time(const std::filesystem::path& checkpoint);
  static std::int64_t step(const std::filesystem::path& checkpoint);

  std::vector<std::filesystem::path> list() const;  // by ascending step; *.tmp leftovers ignored
  std::optional<std::filesystem::path> latest() const;
  const std::filesystem::path& directory() const { return dir_; }

 private:
  std::filesystem::path dir_;
  int keep_;
};

}  // namespace hstsim::io
