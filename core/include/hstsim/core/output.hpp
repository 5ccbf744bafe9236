#pragma once
// What a component records, independent of the file format: io/ResultsFile implements it.
// Series are declared once before the first step; record() is called at every output instant
// with one row per series, from the scheduler's thread only, and must not allocate.
#include <span>
#include <string>
#include <vector>

namespace hstsim {

struct SeriesSpec {
  std::string path;                  // "bridge/midspan_displacement" (group/dataset)
  std::string unit;                  // SI unit of every column, "m", "m/s^2", "N"
  std::string description;           // stored as an attribute
  std::vector<std::string> columns;  // column names, e.g. "span_1" ... ; size = row width
};

class OutputRecorder {
 public:
  virtual ~OutputRecorder() = default;
  virtual int declare(const SeriesSpec& spec) = 0;                  // returns a series id
  virtual void record(int series, std::span<const double> row) = 0;  // row.size() == columns
};

}  // namespace hstsim
