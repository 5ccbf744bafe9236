#pragma once
// An OutputRecorder that keeps every row in memory, for tests that inspect time histories.
#include <map>
#include <span>
#include <string>
#include <vector>

#include "hstsim/core/output.hpp"

namespace hstsim::test {

class MemoryRecorder final : public OutputRecorder {
 public:
  int declare(const SeriesSpec& spec) override {
    specs_.push_back(spec);
    rows_.emplace_back();
    return static_cast<int>(specs_.size()) - 1;
  }
  void record(int series, std::span<const double> row) override {
    rows_.at(series).emplace_back(row.begin(), row.end());
  }
  // Column `col` of the series at `path` over all recorded rows.
  std::vector<double> column(const std::string& path, std::size_t col) const {
    for (std::size_t i = 0; i < specs_.size(); ++i) {
      if (specs_[i].path != path) continue;
      std::vector<double> out;
      for (const auto& r : rows_[i]) out.push_back(r.at(col));
      return out;
    }
    return {};
  }

 private:
  std::vector<SeriesSpec> specs_;
  std::vector<std::vector<std::vector<double>>> rows_;
};

}  // namespace hstsim::test
