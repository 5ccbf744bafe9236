#include "hstsim/core/state_archive.hpp"

#include "hstsim/core/error.hpp"

namespace hstsim {

void StateArchive::putReals(const std::string& key, std::span<const double> values) {
  reals_[key].assign(values.begin(), values.end());
}
void StateArchive::putInts(const std::string& key, std::span<const std::int64_t> values) {
  ints_[key].assign(values.begin(), values.end());
}
void StateArchive::putString(const std::string& key, const std::string& value) { strings_[key] = value; }

bool StateArchive::has(const std::string& key) const {
  return reals_.count(key) || ints_.count(key) || strings_.count(key);
}

namespace {
template <class Map>
const typename Map::mapped_type& lookup(const Map& m, const std::string& key, std::int64_t expected) {
  auto it = m.find(key);
  if (it == m.end()) throw IoError("checkpoint has no entry '" + key + "'");
  if constexpr (!std::is_same_v<typename Map::mapped_type, std::string>) {
    if (expected >= 0 && static_cast<std::int64_t>(it->second.size()) != expected) {
      throw IoError("checkpoint entry '" + key + "' has " + std::to_string(it->second.size()) +
                    " values, expected " + std::to_string(expected));
    }
  }
  return it->second;
}
}  // namespace

const std::vector<double>& StateArchive::reals(const std::string& key, std::int64_t expected_size) const {
  return lookup(reals_, key, expected_size);
}
const std::vector<std::int64_t>& StateArchive::ints(const std::string& key, std::int64_t expected_size) const {
  return lookup(ints_, key, expected_size);
}
const std::string& StateArchive::string(const std::string& key) const { return lookup(strings_, key, -1); }

}  // namespace hstsim
