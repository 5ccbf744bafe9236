#include "hstsim/io/irregularity_reader.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "hstsim/core/error.hpp"

namespace hstsim::io {

MeasuredIrregularity readIrregularityFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ":1:1: cannot open irregularity file");
  auto fail = [&](int line, std::size_t column, const std::string& what) -> void {
    throw InputError(path + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + what);
  };
  MeasuredIrregularity m;
  m.source = path;
  double unit = 1.0, prev = 0;
  std::vector<double> s;
  std::string line;
  int no = 0;
  while (std::getline(in, line)) {
    ++no;
    if (const auto hash = line.find('#'); hash != std::string::npos) {
      std::istringstream c(line.substr(hash + 1));
      std::string key, value;
      if (c >> key >> value && key == "unit:") {
        if (value == "m") unit = 1.0;
        else if (value == "mm") unit = 1e-3;
        else fail(no, line.find(value, hash) + 1, "unknown unit '" + value + "' (m, mm)");
      }
      line = line.substr(0, hash);
    }
    // The row's fields with their 1-based columns (blanks, tabs or commas between them).
    double x[5];
    std::size_t col[5] = {0, 0, 0, 0, 0};
    int got = 0;
    std::size_t i = 0;
    auto blank = [](char ch) { return ch == ' ' || ch == '\t' || ch == '\r' || ch == ','; };
    while (true) {
      while (i < line.size() && blank(line[i])) ++i;
      if (i >= line.size()) break;
      std::size_t j = i;
      while (j < line.size() && !blank(line[j])) ++j;
      if (got == 5) fail(no, i + 1, "expected five numbers: s z_left z_right y_left y_right (an extra field here)");
      const auto r = std::from_chars(line.data() + i, line.data() + j, x[got]);
      if (r.ec != std::errc() || r.ptr != line.data() + j) fail(no, i + 1, "expected a number, got '" + line.substr(i, j - i) + "'");
      if (!std::isfinite(x[got])) fail(no, i + 1, "non-finite value");
      col[got++] = i + 1;
      i = j;
    }
    if (got == 0) continue;
    if (got < 5) fail(no, line.size() + 1, "expected five numbers: s z_left z_right y_left y_right (" + std::to_string(got) + " on this row)");
    if (!s.empty()) {
      const double h = x[0] - s.back();
      if (!(h > 0)) fail(no, col[0], "chainage must increase (" + std::to_string(x[0]) + " m after " + std::to_string(s.back()) + " m)");
      if (s.size() == 1) prev = h;
      else if (std::abs(h - prev) > 1e-6 * prev) fail(no, col[0], "chainages must have a constant spacing (" + std::to_string(prev) + " m so far)");
    }
    s.push_back(x[0]);
    m.z_left.push_back(unit * x[1]);
    m.z_right.push_back(unit * x[2]);
    m.y_left.push_back(unit * x[3]);
    m.y_right.push_back(unit * x[4]);
  }
  if (s.size() < 4) fail(no > 0 ? no : 1, 1, "too few rows (" + std::to_string(s.size()) + ", need >= 4)");
  m.start = s.front();
  m.spacing = (s.back() - s.front()) / static_cast<double>(s.size() - 1);
  return m;
}

}  // namespace hstsim::io
