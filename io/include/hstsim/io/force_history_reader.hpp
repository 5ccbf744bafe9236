#pragma once
// Force histories for the fluid–structure coupling's replay and reduced-order fluid sides
// (coupling/fsi, docs/fsi.md has the formats):
//  - CSV (.csv, .txt): '#' comment lines, one header line, then rows
//      t, car0_Fx, car0_Fy, car0_Fz, car0_Mx, car0_My, car0_Mz, car1_Fx, ...
//    (s, N, N·m; 1 + 6·cars columns, commas; times strictly increasing);
//  - HDF5 (.h5, .hdf5): dataset /time (n) and per car a dataset /car_<i> (n × 6).
// Every malformed input is an InputError with file:line:column (CSV) or file + dataset (HDF5).
#include <filesystem>
#include <string>
#include <vector>

namespace hstsim::io {

struct ForceHistoryFile {
  std::filesystem::path file;
  bool hdf5 = false;
  std::vector<double> time;   // s
  std::vector<double> loads;  // row-major, 6·cars per time
  int cars = 0;
  // CSV: the line of each data row (1-based) and of the header; the time is column 1.
  std::vector<int> lines;
  int header_line = 0;

  // "file:line:1" of the first / last sample's time (CSV), or "file: dataset /time" (HDF5).
  std::string whereFirst() const;
  std::string whereLast() const;
};

// Reads the file; `cars` is the number of cars the case expects (the column / dataset count is
// checked against it).
ForceHistoryFile readForceHistory(const std::filesystem::path& file, int cars);

}  // namespace hstsim::io
