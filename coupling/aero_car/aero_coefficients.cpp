#include "coupling/aero_car/aero_coefficients.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "hstsim/core/error.hpp"

namespace hstsim::coupling {

namespace {
std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return {};
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}
std::string num(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}
}  // namespace

AeroCoefficientTable::AeroCoefficientTable(std::string file, double area, double length, std::vector<double> psi_deg, std::vector<AeroCoefficients> rows)
    : file_(std::move(file)), position_("-"), ground_("-"), source_("values"), area_(area), length_(length), psi_(std::move(psi_deg)), rows_(std::move(rows)) {
  if (psi_.size() < 2 || psi_.size() != rows_.size() || !std::is_sorted(psi_.begin(), psi_.end()) ||
      std::adjacent_find(psi_.begin(), psi_.end()) != psi_.end())
    throw InputError(file_ + ": a coefficient table needs at least two rows with ascending psi");
}

AeroCoefficientTable AeroCoefficientTable::read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the aerodynamic coefficient table");
  AeroCoefficientTable t;
  t.file_ = path;
  auto fail = [&](int line, std::size_t column, const std::string& what) {
    throw InputError(path + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + what);
  };
  std::map<std::string, std::pair<std::string, int>> meta;
  std::string line;
  int n = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++n;
    const std::string s = trim(line);
    if (s.empty()) continue;
    if (s[0] == '#') {
      const std::string body = s.substr(1);
      const auto colon = body.find(':');
      if (colon != std::string::npos) {
        const std::string key = trim(body.substr(0, colon));
        if (!key.empty() && key.find(' ') == std::string::npos) meta[key] = {trim(body.substr(colon + 1)), n};
      }
      continue;
    }
    if (!header) {
      // The column header, exactly.
      std::string compact;
      for (char c : s)
        if (c != ' ' && c != '\t') compact += c;
      if (compact != "psi_deg,CFx,CFy,CFz,CMx,CMy,CMz") fail(n, 1, "expected the header 'psi_deg, CFx, CFy, CFz, CMx, CMy, CMz'");
      header = true;
      continue;
    }
    std::array<double, 7> v{};
    std::size_t pos = 0;
    for (int k = 0; k < 7; ++k) {
      const std::size_t end = k < 6 ? line.find(',', pos) : line.size();
      if (end == std::string::npos) fail(n, line.size() + 1, "expected 7 comma-separated numbers (psi_deg, CFx, CFy, CFz, CMx, CMy, CMz)");
      const std::string field = trim(line.substr(pos, end - pos));
      char* stop = nullptr;
      v[static_cast<std::size_t>(k)] = std::strtod(field.c_str(), &stop);
      if (field.empty() || *stop != '\0' || !std::isfinite(v[static_cast<std::size_t>(k)]))
        fail(n, pos + 1, "expected a number, got '" + field + "'");
      pos = end + 1;
    }
    if (v[0] < 0 || v[0] > 180) fail(n, 1, "psi_deg must lie in [0, 180], got " + num(v[0]));
    if (!t.psi_.empty() && !(v[0] > t.psi_.back())) fail(n, 1, "psi_deg must be strictly ascending (" + num(v[0]) + " after " + num(t.psi_.back()) + ")");
    if (t.psi_.empty()) t.first_line_ = n;
    t.last_line_ = n;
    t.psi_.push_back(v[0]);
    t.rows_.push_back({v[1], v[2], v[3], v[4], v[5], v[6]});
  }
  if (!header) fail(n + 1, 1, "no column header 'psi_deg, CFx, CFy, CFz, CMx, CMy, CMz'");
  if (t.psi_.size() < 2) fail(n + 1, 1, "a coefficient table needs at least two rows");
  auto need = [&](const char* key) -> const std::pair<std::string, int>& {
    const auto it = meta.find(key);
    if (it == meta.end() || it->second.first.empty()) fail(1, 1, std::string("missing metadata line '# ") + key + ": ...'");
    return it->second;
  };
  auto positive = [&](const char* key) {
    const auto& [text, l] = need(key);
    char* stop = nullptr;
    const double x = std::strtod(text.c_str(), &stop);
    if (*stop != '\0' || !(x > 0) || !std::isfinite(x)) fail(l, 1, std::string(key) + ": expected a number > 0, got '" + text + "'");
    return x;
  };
  t.area_ = positive("A0");
  t.length_ = positive("d0");
  const auto& [pos_text, pos_line] = need("position");
  if (pos_text != "head" && pos_text != "middle" && pos_text != "tail") fail(pos_line, 1, "position: expected head, middle or tail, got '" + pos_text + "'");
  t.position_ = pos_text;
  const auto& [g_text, g_line] = need("ground");
  if (g_text != "flat" && g_text != "ballast" && g_text != "embankment" && g_text != "viaduct" && g_text != "viaduct_barrier")
    fail(g_line, 1, "ground: expected flat, ballast, embankment, viaduct or viaduct_barrier, got '" + g_text + "'");
  t.ground_ = g_text;
  const auto& [c_text, c_line] = need("convention");
  if (c_text != "lee")
    fail(c_line, 1, "convention: only 'lee' is read (aerodynamics.md §0: y towards the lee side, C_Mx tipping to the lee side); convert the table to it, got '" + c_text + "'");
  need("reference_point");
  t.source_ = need("source").first;
  return t;
}

bool AeroCoefficientTable::covers(double psi_rad) const {
  const double d = psi_rad * 180.0 / std::numbers::pi;
  // Round-off at the end rows (a table to 90° and a pure crosswind) counts as inside.
  return d >= psi_.front() - 1e-9 && d <= psi_.back() + 1e-9;
}

AeroCoefficients AeroCoefficientTable::at(double psi_rad) const {
  const double d = psi_rad * 180.0 / std::numbers::pi;
  if (!covers(psi_rad)) throw InputError(rangeError(d, d, "the run"));
  const double x = std::clamp(d, psi_.front(), psi_.back());
  std::size_t i = static_cast<std::size_t>(std::upper_bound(psi_.begin(), psi_.end(), x) - psi_.begin());
  i = std::clamp<std::size_t>(i, 1, psi_.size() - 1);
  const double w = (x - psi_[i - 1]) / (psi_[i] - psi_[i - 1]);
  const AeroCoefficients& a = rows_[i - 1];
  const AeroCoefficients& b = rows_[i];
  auto mix = [w](double p, double q) { return p + w * (q - p); };
  return {mix(a.cfx, b.cfx), mix(a.cfy, b.cfy), mix(a.cfz, b.cfz), mix(a.cmx, b.cmx), mix(a.cmy, b.cmy), mix(a.cmz, b.cmz)};
}

std::string AeroCoefficientTable::rangeError(double lo, double hi, const std::string& what) const {
  const int line = lo < psi_.front() ? first_line_ : last_line_;
  return file_ + ":" + std::to_string(line) + ":1: the aerodynamic coefficient table covers psi " + num(psi_.front()) + " .. " + num(psi_.back()) +
         " deg; " + what + " needs psi " + num(lo) + " .. " + num(hi) + " deg: extend the table (no extrapolation)";
}

}  // namespace hstsim::coupling
