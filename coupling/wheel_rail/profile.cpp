#include "coupling/wheel_rail/profile.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "hstsim/core/error.hpp"

namespace hstsim::wheel_rail {
namespace {

[[noreturn]] void fail(const std::string& file, int line, const std::string& what) {
  throw InputError(file + ":" + std::to_string(line) + ": " + what);
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

double unitFactor(const std::string& name) {  // user length per metre; 0 = unknown
  static const std::map<std::string, double> k{{"m", 1.0}, {"cm", 100.0}, {"mm", 1000.0}};
  const auto it = k.find(name);
  return it == k.end() ? 0.0 : it->second;
}

struct RawPoint {
  double y, z;
  int line;
};

// Common end of both readers: at least 4 points, strictly monotonic y (either direction, in
// file order), stored ascending.
ProfilePoints finish(const std::string& path, std::vector<RawPoint> pts, int lastLine) {
  if (pts.size() < 4)
    fail(path, lastLine, "too few profile points (" + std::to_string(pts.size()) + ", need >= 4)");
  const bool up = pts[1].y > pts[0].y;
  for (std::size_t i = 1; i < pts.size(); ++i)
    if ((pts[i].y > pts[i - 1].y) != up || pts[i].y == pts[i - 1].y)
      fail(path, pts[i].line, "profile y is not strictly monotonic (the profile must be single-valued z(y))");
  if (!up) std::reverse(pts.begin(), pts.end());
  ProfilePoints out;
  out.source = path;
  for (const auto& p : pts) {
    out.y.push_back(p.y);
    out.z.push_back(p.z);
  }
  return out;
}

ProfilePoints readSimpack(const std::string& path, std::istream& in) {
  std::map<std::string, std::pair<std::string, int>> keys;  // key → (value, line)
  std::vector<RawPoint> pts;
  bool inPoints = false;
  int lineNo = 0, endLine = 0;
  std::string line;
  while (std::getline(in, line)) {
    ++lineNo;
    line = trim(line.substr(0, line.find('!')));  // '!' starts a comment
    if (line.empty()) continue;
    if (line == "point.begin") { inPoints = true; continue; }
    if (line == "point.end") { inPoints = false; endLine = lineNo; continue; }
    if (inPoints) {
      std::istringstream ss(line);
      double y, z;
      if (!(ss >> y >> z)) fail(path, lineNo, "cannot read 'y z' from '" + line + "'");
      pts.push_back({y, z, lineNo});  // an optional third column (weight) is ignored
      continue;
    }
    const auto eq = line.find('=');
    if (eq != std::string::npos) {
      std::string v = trim(line.substr(eq + 1));
      v.erase(std::remove(v.begin(), v.end(), '\''), v.end());
      keys[trim(line.substr(0, eq))] = {v, lineNo};
    }
  }
  if (endLine == 0) endLine = lineNo;
  auto num = [&](const std::string& k, double def) {
    const auto it = keys.find(k);
    if (it == keys.end()) return def;
    try {
      return std::stod(it->second.first);
    } catch (const std::exception&) {
      fail(path, it->second.second, k + ": not a number: '" + it->second.first + "'");
    }
  };
  auto lineOf = [&](const std::string& k) { return keys.count(k) ? keys[k].second : endLine; };

  // Unit: units.len.f is "user length per metre" (1000 for mm). A named unit (units.len, usually
  // commented out) must be known and agree with the factor.
  double f = num("units.len.f", 0.0);
  if (keys.count("units.len")) {
    const double fn = unitFactor(keys["units.len"].first);
    if (fn == 0.0) fail(path, lineOf("units.len"), "unknown length unit '" + keys["units.len"].first + "'");
    if (f != 0.0 && std::abs(f - fn) > 1e-9 * fn)
      fail(path, lineOf("units.len.f"), "units.len.f disagrees with units.len");
    f = fn;
  }
  if (!(f > 0.0) || !std::isfinite(f))
    fail(path, lineOf("units.len.f"), "unknown length unit (units.len.f must be > 0, e.g. 1000 for mm)");

  // The SIMPACK processing steps, in the file's own numbering:
  // 1 point.dist.min: a point closer than this to the previous kept point is dropped.
  // 2 shift.y/z: added to the points (user units).  3 rotate about x: not supported (≠ 0 fails).
  // 4 bound.*: a window that applies only when min < max (the benchmark files disable it with
  //   min = 1 > max = 0); an active window is not supported.
  // 5 mirror.y = 1: y → −y (the benchmark wheel is written flange-at-+y and mirrored into the
  //   common frame, flange at −y like the rail's gauge face); mirror.z = 1: z → −z.
  // 6 inversion = 1: reverses the point order. SIMPACK uses the order to tell the material side;
  //   for a single-valued z(y) it changes nothing, as points are stored ascending anyway.
  // 7 units.len.f: the points are divided by it (user units → m).
  if (num("rotate", 0.0) != 0.0) fail(path, lineOf("rotate"), "rotate != 0 is not supported");
  for (const char* ax : {"y", "z"})
    if (num(std::string("bound.") + ax + ".min", 1.0) < num(std::string("bound.") + ax + ".max", 0.0))
      fail(path, lineOf(std::string("bound.") + ax + ".min"), "an active bound window is not supported");
  const double dmin = num("point.dist.min", 0.0), sy = num("shift.y", 0.0), sz = num("shift.z", 0.0);
  const double my = num("mirror.y", 0.0) != 0.0 ? -1.0 : 1.0, mz = num("mirror.z", 0.0) != 0.0 ? -1.0 : 1.0;
  std::vector<RawPoint> kept;
  for (const auto& p : pts) {
    if (dmin > 0.0 && !kept.empty() && std::hypot(p.y - kept.back().y, p.z - kept.back().z) < dmin) continue;
    kept.push_back(p);
  }
  for (auto& p : kept) p = {my * (p.y + sy) / f, mz * (p.z + sz) / f, p.line};
  if (num("inversion", 0.0) != 0.0) std::reverse(kept.begin(), kept.end());
  return finish(path, std::move(kept), endLine);
}

ProfilePoints readTwoColumn(const std::string& path, std::istream& in) {
  std::vector<RawPoint> pts;
  double f = 1000.0;  // mm unless "# unit: ..." says otherwise
  int lineNo = 0;
  std::string line;
  while (std::getline(in, line)) {
    ++lineNo;
    const auto hash = line.find('#');
    if (hash != std::string::npos) {
      const std::string c = trim(line.substr(hash + 1));
      if (c.rfind("unit:", 0) == 0) {
        const std::string u = trim(c.substr(5));
        f = unitFactor(u);
        if (f == 0.0) fail(path, lineNo, "unknown length unit '" + u + "' (mm, cm, m)");
      }
      line = line.substr(0, hash);
    }
    line = trim(line);
    if (line.empty()) continue;
    std::istringstream ss(line);
    double y, z;
    if (!(ss >> y >> z)) fail(path, lineNo, "cannot read 'y z' from '" + line + "'");
    pts.push_back({y / f, z / f, lineNo});
  }
  return finish(path, std::move(pts), lineNo);
}

}  // namespace

ProfilePoints readProfilePoints(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ":0: cannot open profile file");
  std::stringstream all;
  all << in.rdbuf();
  const std::string text = all.str();
  std::istringstream ss(text);
  return text.find("point.begin") != std::string::npos ? readSimpack(path, ss) : readTwoColumn(path, ss);
}

ProfilePoints inclineRail(const ProfilePoints& rail, double cant) {
  // Rotation by β = atan(cant) that takes "up" (0, −1) to (−sin β, −cos β): head towards −y.
  const double b = std::atan(cant), c = std::cos(b), s = std::sin(b);
  ProfilePoints out{{}, {}, rail.source};
  std::size_t top = 0;
  for (std::size_t i = 0; i < rail.y.size(); ++i) {
    out.y.push_back(c * rail.y[i] + s * rail.z[i]);
    out.z.push_back(-s * rail.y[i] + c * rail.z[i]);
    if (out.z[i] < out.z[top]) top = i;
  }
  const double y0 = out.y[top], z0 = out.z[top];  // new origin: top of the canted head
  for (std::size_t i = 0; i < out.y.size(); ++i) {
    out.y[i] -= y0;
    out.z[i] -= z0;
    if (i > 0 && !(out.y[i] > out.y[i - 1]))
      throw InputError(rail.source + ":0: canted rail profile is no longer single-valued in y");
  }
  return out;
}

Profile::Profile(const ProfilePoints& points, double resolution) : points_(points), resolution_(resolution) {
  std::vector<double> z;
  for (std::size_t i = 0; i < points.y.size(); ++i)
    if (t_.empty() || points.y[i] - t_.back() >= 1e-6) {
      t_.push_back(points.y[i]);
      z.push_back(points.z[i]);
    }
  const std::size_t n = t_.size();
  if (n < 4) throw InputError(points.source + ":0: too few profile points for a spline");
  if (!(resolution > 0.0)) throw InputError(points.source + ":0: profile resolution must be > 0");
  std::vector<double> h(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) h[i] = t_[i + 1] - t_[i];

  // Reinsch: (R + α QᵀQ) γ = Qᵀ z for the interior second derivatives, then f = z − α Q γ.
  // Column j of Q (interior knot i = j + 1) has 1/h[i-1], −1/h[i-1] − 1/h[i], 1/h[i] at rows
  // i−1, i, i+1; the system is symmetric pentadiagonal, solved by a band Cholesky.
  const std::size_t m = n - 2;
  auto col = [&](std::size_t j) {
    const std::size_t i = j + 1;
    return std::array<double, 3>{1 / h[i - 1], -1 / h[i - 1] - 1 / h[i], 1 / h[i]};
  };
  std::vector<std::array<double, 3>> A(m), L(m);  // A[j][d] = A(j, j+d), L[j][d] = L(j, j−d)
  std::vector<double> gam(m);
  auto fit = [&](double alpha) {  // fills g_, gamma_; returns Σ (f_i − z_i)²
    for (std::size_t j = 0; j < m; ++j) {
      const auto c = col(j);
      const std::size_t i = j + 1;
      A[j] = {(h[i - 1] + h[i]) / 3 + alpha * (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]), 0.0, 0.0};
      if (j + 1 < m) {
        const auto d = col(j + 1);
        A[j][1] = h[i] / 6 + alpha * (c[1] * d[0] + c[2] * d[1]);
      }
      if (j + 2 < m) A[j][2] = alpha * c[2] * col(j + 2)[0];
      gam[j] = c[0] * z[i - 1] + c[1] * z[i] + c[2] * z[i + 1];
    }
    for (std::size_t j = 0; j < m; ++j) {
      double s = A[j][0];
      for (std::size_t d = 1; d <= 2 && d <= j; ++d) s -= L[j][d] * L[j][d];
      L[j][0] = std::sqrt(s);
      for (std::size_t d = 1; d <= 2 && j + d < m; ++d) {
        double v = A[j][d];  // L(j+d, j) = (A(j+d, j) − Σ_k L(j+d, k) L(j, k)) / L(j, j)
        for (std::size_t k = (j + d >= 2 ? j + d - 2 : 0); k < j; ++k) v -= L[j + d][j + d - k] * L[j][j - k];
        L[j + d][d] = v / L[j][0];
      }
    }
    for (std::size_t j = 0; j < m; ++j) {
      for (std::size_t d = 1; d <= 2 && d <= j; ++d) gam[j] -= L[j][d] * gam[j - d];
      gam[j] /= L[j][0];
    }
    for (std::size_t j = m; j-- > 0;) {
      for (std::size_t d = 1; d <= 2 && j + d < m; ++d) gam[j] -= L[j + d][d] * gam[j + d];
      gam[j] /= L[j][0];
    }
    g_ = z;
    gamma_.assign(n, 0.0);
    for (std::size_t j = 0; j < m; ++j) {
      gamma_[j + 1] = gam[j];
      const auto c = col(j);
      for (int r = 0; r < 3; ++r) g_[j + r] -= alpha * c[r] * gam[j];
    }
    double ss = 0;
    for (std::size_t i = 0; i < n; ++i) ss += (g_[i] - z[i]) * (g_[i] - z[i]);
    return ss;
  };
  // Discrepancy principle: the largest α with Σ (f_i − z_i)² ≤ n σ², by bisection in log α
  // (the residual grows monotonically with α). Data that a cubic fits exactly take α = 1 m³.
  const double target = static_cast<double>(n) * resolution * resolution;
  double lo = -40.0, hi = 0.0;
  if (fit(1.0) > target) {
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (fit(std::pow(10.0, mid)) > target ? hi : lo) = mid;
    }
    alpha_ = std::pow(10.0, lo);
  } else {
    alpha_ = 1.0;
  }
  fit(alpha_);
}

Profile::Eval Profile::eval(double y) const {
  const std::size_t n = t_.size();
  auto seg = [&](std::size_t i, double x) {
    const double h = t_[i + 1] - t_[i], a = (t_[i + 1] - x) / h, b = 1 - a;
    return Eval{a * g_[i] + b * g_[i + 1] + h * h / 6 * ((a * a * a - a) * gamma_[i] + (b * b * b - b) * gamma_[i + 1]),
                (g_[i + 1] - g_[i]) / h + h / 6 * (-(3 * a * a - 1) * gamma_[i] + (3 * b * b - 1) * gamma_[i + 1]),
                a * gamma_[i] + b * gamma_[i + 1]};
  };
  // Natural spline: f'' = 0 at the ends, so the linear extension keeps f and f' continuous.
  if (y <= t_[0]) {
    const Eval e = seg(0, t_[0]);
    return {e.z + e.dz * (y - t_[0]), e.dz, 0.0};
  }
  if (y >= t_[n - 1]) {
    const Eval e = seg(n - 2, t_[n - 1]);
    return {e.z + e.dz * (y - t_[n - 1]), e.dz, 0.0};
  }
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), y) - t_.begin()) - 1;
  return seg(i, y);
}

Profile loadProfile(const std::string& path, double cant, double resolution) {
  ProfilePoints p = readProfilePoints(path);
  return Profile(cant != 0.0 ? inclineRail(p, cant) : p, resolution);
}

}  // namespace hstsim::wheel_rail
