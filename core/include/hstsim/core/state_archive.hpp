#pragma once
// Everything a run needs for deterministic continuation, as named arrays (MFEM's checkpoint
// contract; Drake's "a copy of the context is a checkpoint"). Components and couplings write
// their own slice under their own prefix ("bridge/q", "couplings/axles_on_bridge/f_prev");
// io/ writes the archive to an HDF5 checkpoint file and reads it back unchanged, bit for bit.
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace hstsim {

class StateArchive {
 public:
  void putReals(const std::string& key, std::span<const double> values);
  void putReal(const std::string& key, double value) { putReals(key, std::span(&value, 1)); }
  void putInts(const std::string& key, std::span<const std::int64_t> values);
  void putInt(const std::string& key, std::int64_t value) { putInts(key, std::span(&value, 1)); }
  void putString(const std::string& key, const std::string& value);

  bool has(const std::string& key) const;
  // Accessors throw IoError("checkpoint has no entry 'key'") when the entry is missing, and
  // check the length when `expected_size` is given (>= 0).
  const std::vector<double>& reals(const std::string& key, std::int64_t expected_size = -1) const;
  double real(const std::string& key) const { return reals(key, 1)[0]; }
  const std::vector<std::int64_t>& ints(const std::string& key, std::int64_t expected_size = -1) const;
  std::int64_t integer(const std::string& key) const { return ints(key, 1)[0]; }
  const std::string& string(const std::string& key) const;

  const std::map<std::string, std::vector<double>>& allReals() const { return reals_; }
  const std::map<std::string, std::vector<std::int64_t>>& allInts() const { return ints_; }
  const std::map<std::string, std::string>& allStrings() const { return strings_; }

  bool operator==(const StateArchive&) const = default;

 private:
  std::map<std::string, std::vector<double>> reals_;
  std::map<std::string, std::vector<std::int64_t>> ints_;
  std::map<std::string, std::string> strings_;
};

}  // namespace hstsim
