#include "subsystems/power_supply/line_impedance.hpp"

#include <cmath>
#include <numbers>

#include "hstsim/core/error.hpp"

namespace hstsim::power_supply {

namespace {
constexpr double kPi = std::numbers::pi;
// μ0/(2π) per km: 2e-7 H/m = 2e-4 H/km.
constexpr double kInductancePerKm = 2e-4;
}  // namespace

double carsonDepth(double earth_resistivity, double frequency) { return 658.87 * std::sqrt(earth_resistivity / frequency); }

double carsonEarthResistance(double frequency) { return kPi * kPi * 1e-4 * frequency; }

Complex carsonSelf(double resistance, double gmr, double frequency, double earth_resistivity) {
  const double w = 2 * kPi * frequency;
  return {resistance + carsonEarthResistance(frequency), w * kInductancePerKm * (std::log(1.0 / gmr) + std::log(carsonDepth(earth_resistivity, frequency)))};
}

Complex carsonMutual(double distance, double frequency, double earth_resistivity) {
  const double w = 2 * kPi * frequency;
  return {carsonEarthResistance(frequency), w * kInductancePerKm * (std::log(1.0 / distance) + std::log(carsonDepth(earth_resistivity, frequency)))};
}

std::vector<PlacedConductor> placeConductors(const LineConductorsConfig& line) {
  std::vector<PlacedConductor> out;
  for (std::size_t t = 0; t < line.tracks.size(); ++t) {
    const auto& tr = line.tracks[t];
    for (const auto& c : line.conductors) {
      PlacedConductor p;
      p.track = static_cast<int>(t);
      p.group = c.group;
      p.y = tr.offset + (tr.mirror ? -c.y : c.y);
      p.z = c.z;
      p.gmr = c.gmr > 0 ? c.gmr : 0.7788 * 0.5 * c.diameter;
      p.resistance = c.resistance;
      out.push_back(p);
    }
  }
  return out;
}

ComplexMatrix carsonMatrix(const std::vector<PlacedConductor>& c, double f, double rho) {
  const auto n = static_cast<Eigen::Index>(c.size());
  ComplexMatrix z(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      const auto& a = c[static_cast<std::size_t>(i)];
      const auto& b = c[static_cast<std::size_t>(j)];
      if (i == j) {
        z(i, j) = carsonSelf(a.resistance, a.gmr, f, rho);
      } else {
        const double d = std::hypot(a.y - b.y, a.z - b.z);
        if (!(d > 0)) throw InputError("power_supply.line.conductors: two conductors share one position (distance 0)");
        z(i, j) = carsonMutual(d, f, rho);
      }
    }
  return z;
}

ComplexMatrix kronReduce(const ComplexMatrix& z, int keep) {
  const Eigen::Index n = z.rows(), k = keep, m = n - k;
  if (m == 0) return z;
  const ComplexMatrix zbb = z.bottomRightCorner(m, m);
  const Eigen::PartialPivLU<ComplexMatrix> lu(zbb);
  return z.topLeftCorner(k, k) - z.topRightCorner(k, m) * lu.solve(z.bottomLeftCorner(m, k));
}

ComplexMatrix bondAndReduce(const std::vector<PlacedConductor>& c, const ComplexMatrix& z, int tracks, Eigen::MatrixXd* transform,
                            std::vector<int>* order_out) {
  const auto n = static_cast<Eigen::Index>(c.size());
  // Order: the first member of each (track, group) in reduced order, then the other members.
  std::vector<int> first(static_cast<std::size_t>(3 * tracks), -1), rest;
  for (int i = 0; i < static_cast<int>(n); ++i) {
    const int r = reducedIndex(c[static_cast<std::size_t>(i)].track, c[static_cast<std::size_t>(i)].group);
    if (first[static_cast<std::size_t>(r)] < 0) first[static_cast<std::size_t>(r)] = i;
    else rest.push_back(i);
  }
  for (int f : first)
    if (f < 0) throw InputError("power_supply.line.conductors: every track needs a contact, a rail and a feeder conductor");
  std::vector<int> order(first);
  order.insert(order.end(), rest.begin(), rest.end());
  // I_full = T·I_new: a kept conductor carries its group's total minus the other members'
  // currents; V_new = Tᵀ·V_full is then (V_kept, V_member − V_kept), and bonding sets the
  // members' entries to zero, so they are eliminated by Kron's reduction.
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index j = 0; j < n; ++j) t(order[static_cast<std::size_t>(j)], j) = 1.0;
  for (std::size_t j = first.size(); j < order.size(); ++j) {
    const int member = order[j];
    const int r = reducedIndex(c[static_cast<std::size_t>(member)].track, c[static_cast<std::size_t>(member)].group);
    t(first[static_cast<std::size_t>(r)], static_cast<Eigen::Index>(j)) = -1.0;
  }
  const ComplexMatrix zt = t.cast<Complex>().transpose() * z * t.cast<Complex>();
  if (transform) *transform = t;
  if (order_out) *order_out = order;
  return kronReduce(zt, 3 * tracks);
}

ComplexMatrix reducedLineImpedance(const LineConductorsConfig& line) {
  const auto c = placeConductors(line);
  const ComplexMatrix z = carsonMatrix(c, line.frequency, line.earth_resistivity);
  return bondAndReduce(c, z, static_cast<int>(line.tracks.size()), nullptr);
}

}  // namespace hstsim::power_supply
