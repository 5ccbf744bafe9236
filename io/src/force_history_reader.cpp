#include "hstsim/io/force_history_reader.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "hstsim/io/hdf5_util.hpp"
#include "hstsim/core/error.hpp"

namespace hstsim::io {

namespace fs = std::filesystem;

std::string ForceHistoryFile::whereFirst() const {
  if (hdf5) return file.string() + ": dataset /time (first sample)";
  return file.string() + ":" + std::to_string(lines.empty() ? header_line : lines.front()) + ":1";
}

std::string ForceHistoryFile::whereLast() const {
  if (hdf5) return file.string() + ": dataset /time (last sample)";
  return file.string() + ":" + std::to_string(lines.empty() ? header_line : lines.back()) + ":1";
}

namespace {

ForceHistoryFile readCsv(const fs::path& file, int cars) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open the force history");
  ForceHistoryFile h;
  h.file = file;
  h.cars = cars;
  const std::size_t width = 1 + 6 * static_cast<std::size_t>(cars);
  std::string line;
  int no = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    if (!header) {
      std::size_t n = 1;
      for (char c : line) n += c == ',' ? 1 : 0;
      if (n != width)
        throw InputError(file.string() + ":" + std::to_string(no) + ":1: the header has " + std::to_string(n) + " columns; expected " +
                         std::to_string(width) + " (t, then Fx, Fy, Fz, Mx, My, Mz for each of the " + std::to_string(cars) + " car(s))");
      header = true;
      h.header_line = no;
      continue;
    }
    std::size_t pos = 0, col = 0;
    while (col < width) {
      const std::size_t end = line.find(',', pos);
      const std::string field = line.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
      const std::string where = file.string() + ":" + std::to_string(no) + ":" + std::to_string(pos + 1) + ": ";
      const char* b = field.c_str();
      char* e = nullptr;
      errno = 0;
      const double x = std::strtod(b, &e);
      while (e && (*e == ' ' || *e == '\t')) ++e;
      if (e == b || (e && *e != '\0') || errno == ERANGE || !std::isfinite(x))
        throw InputError(where + "expected a number in column " + std::to_string(col + 1) + ", got '" + field + "'");
      if (col == 0) {
        if (!h.time.empty() && !(x > h.time.back()))
          throw InputError(where + "times must increase strictly (" + std::to_string(x) + " after " + std::to_string(h.time.back()) + ")");
        h.time.push_back(x);
      } else {
        h.loads.push_back(x);
      }
      ++col;
      if (end == std::string::npos) break;
      pos = end + 1;
      if (col == width)
        throw InputError(file.string() + ":" + std::to_string(no) + ":" + std::to_string(pos) + ": more than " + std::to_string(width) + " columns");
    }
    if (col != width)
      throw InputError(file.string() + ":" + std::to_string(no) + ":" + std::to_string(line.size() + 1) + ": " + std::to_string(col) +
                       " columns; expected " + std::to_string(width));
    h.lines.push_back(no);
  }
  if (!header) throw InputError(file.string() + ":" + std::to_string(no + 1) + ":1: no header line (t, car0_Fx, ...)");
  if (h.time.size() < 2) throw InputError(file.string() + ":" + std::to_string(no + 1) + ":1: a force history needs at least two samples");
  return h;
}

std::vector<double> readDataset(hid_t f, const fs::path& file, const std::string& name, std::size_t cols, std::size_t& rows) {
  if (H5Lexists(f, name.c_str(), H5P_DEFAULT) <= 0) throw InputError(file.string() + ": dataset " + name + ": missing");
  h5::Handle d = h5::openDataset(f, name, {file, name});
  h5::Handle space(H5Dget_space(d), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space);
  hsize_t dims[2] = {0, 0};
  if (rank < 1 || rank > 2) throw InputError(file.string() + ": dataset " + name + ": expected " + (cols == 1 ? "1" : "2") + " dimensions");
  H5Sget_simple_extent_dims(space, dims, nullptr);
  const std::size_t c = rank == 1 ? 1 : static_cast<std::size_t>(dims[1]);
  if (c != cols || (cols == 1 && rank != 1))
    throw InputError(file.string() + ": dataset " + name + ": expected " + (cols == 1 ? std::string("n values") : "n x " + std::to_string(cols)) +
                     ", got " + std::to_string(dims[0]) + (rank == 2 ? " x " + std::to_string(dims[1]) : std::string()));
  rows = static_cast<std::size_t>(dims[0]);
  std::vector<double> v(rows * cols);
  h5::check(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), "read", {file, name});
  for (double x : v)
    if (!std::isfinite(x)) throw InputError(file.string() + ": dataset " + name + ": a value is not finite");
  return v;
}

ForceHistoryFile readHdf5(const fs::path& file, int cars) {
  h5::init();
  h5::Handle f(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (f < 0) throw InputError(file.string() + ": cannot open the force history as HDF5");
  ForceHistoryFile h;
  h.file = file;
  h.hdf5 = true;
  h.cars = cars;
  std::size_t n = 0;
  h.time = readDataset(f, file, "/time", 1, n);
  if (n < 2) throw InputError(file.string() + ": dataset /time: a force history needs at least two samples");
  for (std::size_t i = 1; i < n; ++i)
    if (!(h.time[i] > h.time[i - 1]))
      throw InputError(file.string() + ": dataset /time: times must increase strictly (sample " + std::to_string(i) + ")");
  std::vector<std::vector<double>> per(static_cast<std::size_t>(cars));
  for (int c = 0; c < cars; ++c) {
    std::size_t rows = 0;
    const std::string name = "/car_" + std::to_string(c);
    per[static_cast<std::size_t>(c)] = readDataset(f, file, name, 6, rows);
    if (rows != n) throw InputError(file.string() + ": dataset " + name + ": " + std::to_string(rows) + " rows; /time has " + std::to_string(n));
  }
  h.loads.resize(n * 6 * static_cast<std::size_t>(cars));
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < cars; ++c)
      for (std::size_t j = 0; j < 6; ++j) h.loads[(i * static_cast<std::size_t>(cars) + static_cast<std::size_t>(c)) * 6 + j] = per[static_cast<std::size_t>(c)][i * 6 + j];
  return h;
}

}  // namespace

ForceHistoryFile readForceHistory(const fs::path& file, int cars) {
  if (!fs::exists(file)) throw InputError(file.string() + ": no such force history file");
  const std::string ext = file.extension().string();
  if (ext == ".h5" || ext == ".hdf5") return readHdf5(file, cars);
  return readCsv(file, cars);
}

}  // namespace hstsim::io
