#include "subsystems/power_supply/traction_network.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "hstsim/core/error.hpp"

namespace hstsim::power_supply {

namespace {
std::string kilovolts(double v) {
  std::ostringstream o;
  o.precision(4);
  o << v / 1e3 << " kV";
  return o.str();
}
}  // namespace

TractionNetwork::TractionNetwork(const PowerSupplyConfig& config)
    : config_(config), tracks_(static_cast<int>(config.line.tracks.size())), loads_(config.load, config.nominal_voltage) {
  z_ = reducedLineImpedance(config_.line);
  zinv_ = z_.inverse();
  // Posts in chainage order; posts closer than merge_distance share one station.
  struct Point {
    double x;
    int kind;  // 0 end, 1 substation, 2 AT, 3 paralleling, 4 split
    int id;
  };
  std::vector<Point> p{{config_.start, 0, 0}, {config_.end, 0, 1}};
  for (std::size_t i = 0; i < config_.substations.size(); ++i) p.push_back({config_.substations[i].chainage, 1, static_cast<int>(i)});
  for (std::size_t i = 0; i < config_.autotransformers.size(); ++i) p.push_back({config_.autotransformers[i].chainage, 2, static_cast<int>(i)});
  for (const auto& pp : config_.paralleling_posts) p.push_back({pp.chainage, 3, 0});
  for (const auto& sp : config_.sectioning_posts) p.push_back({sp.chainage, sp.closed ? 3 : 4, 0});
  for (const auto& ns : config_.neutral_sections) p.push_back({0.5 * (ns.start + ns.end), 4, 0});
  std::stable_sort(p.begin(), p.end(), [](const Point& a, const Point& b) { return a.x < b.x; });
  for (const Point& q : p) {
    if (fixed_.empty() || q.x - fixed_.back().x > config_.merge_distance) {
      fixed_.emplace_back();
      fixed_.back().x = q.x;
    }
    FixedStation& f = fixed_.back();
    if (q.kind == 1) f.substations.push_back(q.id);
    if (q.kind == 2) f.autotransformers.push_back(q.id);
    if (q.kind == 4) f.split = true;
  }
  for (FixedStation& f : fixed_) {
    f.tied = !f.substations.empty() || !f.autotransformers.empty();
    if (f.split && f.tied) throw InputError("power_supply: a sectioning post or neutral section at the chainage of a substation or AT post (" + num(f.x) + " m) is not modelled: move it by more than merge_distance");
  }
  for (const auto& pp : config_.paralleling_posts)
    for (FixedStation& f : fixed_)
      if (std::abs(f.x - pp.chainage) <= config_.merge_distance) f.tied = true;
  for (const auto& sp : config_.sectioning_posts)
    if (sp.closed)
      for (FixedStation& f : fixed_)
        if (std::abs(f.x - sp.chainage) <= config_.merge_distance) f.tied = true;
  // Substations' port admittances (grid + transformer referred to each 27.5 kV half).
  for (const auto& s : config_.substations) {
    const double zg = s.grid_voltage * s.grid_voltage / s.short_circuit_power;
    const double th = std::atan(s.grid_x_over_r);
    const double a = s.secondary_voltage / s.grid_voltage;
    const Complex zc = a * a * (Complex(zg * std::cos(th), zg * std::sin(th)) + Complex(s.primary_resistance, s.primary_reactance));
    const Complex zh(s.secondary_resistance, s.secondary_reactance);
    ComplexMatrix zp(2, 2);
    zp << zc + zh, zc, zc, zc + zh;
    ss_yport_.push_back(zp.inverse());
    ss_e_.push_back(Complex(s.secondary_voltage, 0));
  }
  section_.resize(6 * tracks_, 6 * tracks_);
  section_nodes_.resize(static_cast<std::size_t>(6 * tracks_));
  at_block_.resize(3, 3);
  ss_block_.resize(3, 3);
  substation_station_.assign(config_.substations.size(), -1);
  at_station_.assign(config_.autotransformers.size(), -1);
}

bool TractionNetwork::inNeutralSection(double x) const {
  for (const auto& ns : config_.neutral_sections)
    if (x >= ns.start && x <= ns.end) return true;
  return false;
}

void TractionNetwork::setPantographs(std::vector<PantographInput> pantographs) {
  pantographs_ = std::move(pantographs);
  const std::size_t n = pantographs_.size();
  order_.resize(n);
  pantograph_station_.assign(n, -1);
  pantograph_port_.assign(n, -1);
  pantograph_right_.assign(n, 0);
  stations_.reserve(fixed_.size() + n);
  port_owner_.reserve(n);
  nodes_.reserve((fixed_.size() + n) * static_cast<std::size_t>(6 * tracks_));
}

void TractionNetwork::buildStations() {
  const std::size_t n = pantographs_.size();
  std::iota(order_.begin(), order_.end(), std::size_t{0});
  // Insertion sort by chainage, stable (no allocation; the order changes little between solves).
  for (std::size_t i = 1; i < n; ++i) {
    const std::size_t v = order_[i];
    std::size_t j = i;
    while (j > 0 && pantographs_[order_[j - 1]].chainage > pantographs_[v].chainage) {
      order_[j] = order_[j - 1];
      --j;
    }
    order_[j] = v;
  }
  stations_.clear();
  std::fill(pantograph_station_.begin(), pantograph_station_.end(), -1);
  std::fill(pantograph_right_.begin(), pantograph_right_.end(), 0);
  const double merge = config_.merge_distance;
  std::size_t i = 0, j = 0;
  while (i < fixed_.size() || j < n) {
    const bool take_fixed = j >= n || (i < fixed_.size() && fixed_[i].x <= pantographs_[order_[j]].chainage);
    if (take_fixed) {
      const FixedStation& f = fixed_[i];
      if (!stations_.empty() && stations_.back().fixed < 0 && f.x - stations_.back().x <= merge) {
        stations_.back().fixed = static_cast<int>(i);  // the pantographs just before it: left side
        stations_.back().x = f.x;
      } else {
        Station s;
        s.x = f.x;
        s.fixed = static_cast<int>(i);
        stations_.push_back(s);
      }
      ++i;
    } else {
      const std::size_t k = order_[j];
      const double x = pantographs_[k].chainage;
      ++j;
      if (x < config_.start || x > config_.end) continue;  // outside the line: not in the network
      if (stations_.empty() || x - stations_.back().x > merge) {
        Station s;
        s.x = x;
        stations_.push_back(s);
      } else if (stations_.back().fixed >= 0 && fixed_[static_cast<std::size_t>(stations_.back().fixed)].split) {
        pantograph_right_[k] = 1;
      }
      pantograph_station_[k] = static_cast<int>(stations_.size()) - 1;
    }
  }
  // Nodes: per station a left and a right set of 3T (C, R, F per track); tied stations share
  // one C, R and F among the tracks; a split's right set has its own C and F, the rails shared.
  nodes_.clear();
  int next = 0;
  for (std::size_t s = 0; s < stations_.size(); ++s) {
    Station& st = stations_[s];
    const bool tied = st.fixed >= 0 && fixed_[static_cast<std::size_t>(st.fixed)].tied;
    const bool split = st.fixed >= 0 && fixed_[static_cast<std::size_t>(st.fixed)].split;
    st.left = static_cast<int>(nodes_.size());
    for (int t = 0; t < tracks_; ++t)
      for (int c = 0; c < 3; ++c) nodes_.push_back(tied && t > 0 ? nodes_[static_cast<std::size_t>(st.left + c)] : next++);
    st.right = static_cast<int>(nodes_.size());
    for (int t = 0; t < tracks_; ++t)
      for (int c = 0; c < 3; ++c)
        nodes_.push_back(split && c != 1 ? next++ : nodes_[static_cast<std::size_t>(st.left + 3 * t + c)]);
  }
  node_count_ = next;
}

void TractionNetwork::assemble(bool fresh) {
  buildStations();
  net_.begin(node_count_);
  std::fill(substation_station_.begin(), substation_station_.end(), -1);
  std::fill(at_station_.begin(), at_station_.end(), -1);
  for (std::size_t s = 0; s < stations_.size(); ++s) {
    const Station& st = stations_[s];
    if (st.fixed < 0) continue;
    const FixedStation& f = fixed_[static_cast<std::size_t>(st.fixed)];
    const int c = node(st, false, 0, 0), r = node(st, false, 0, 1), fd = node(st, false, 0, 2);
    for (int id : f.substations) {
      const SubstationConfig& sc = config_.substations[static_cast<std::size_t>(id)];
      substation_station_[static_cast<std::size_t>(id)] = static_cast<int>(s);
      if (sc.ideal) {
        net_.fix(c, Complex(sc.secondary_voltage, 0));
        net_.fix(r, Complex{});
        net_.fix(fd, Complex(-sc.secondary_voltage, 0));
        continue;
      }
      // Two Thevenin ports, (C, R) and (R, F), coupled through the common primary: currents
      // i = Y_p (E − A^T V) out of the + terminals; the element matrix is A Y_p A^T, A the
      // incidence of the ports on (C, R, F), the injection A Y_p E.
      const ComplexMatrix& y = ss_yport_[static_cast<std::size_t>(id)];
      const Complex e = ss_e_[static_cast<std::size_t>(id)];
      const Complex a0[3] = {1, -1, 0}, a1[3] = {0, 1, -1};
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k)
          ss_block_(i, k) = a0[i] * (y(0, 0) * a0[k] + y(0, 1) * a1[k]) + a1[i] * (y(1, 0) * a0[k] + y(1, 1) * a1[k]);
      const int ns[3] = {c, r, fd};
      net_.block(ns, 3, ss_block_);
      const Complex i0 = (y(0, 0) + y(0, 1)) * e, i1 = (y(1, 0) + y(1, 1)) * e;
      net_.inject(c, i0);
      net_.inject(r, i1 - i0);
      net_.inject(fd, -i1);
      net_.admittance(r, kEarth, 1.0 / sc.earthing_resistance);
    }
    for (int id : f.autotransformers) {
      const AutotransformerConfig& ac = config_.autotransformers[static_cast<std::size_t>(id)];
      at_station_[static_cast<std::size_t>(id)] = static_cast<int>(s);
      // Ideal 1:1 AT with the leakage z_g in its neutral: the rail current i_R = (V_R − (V_C +
      // V_F)/2)/z_g enters the neutral and leaves half through C and half through F: a rank-one
      // admittance (1/z_g)·a·aᵀ with a = (−½, −½, 1) on (C, F, R); z_m across C–F.
      const Complex yg = 1.0 / Complex(ac.leakage_resistance, ac.leakage_reactance);
      const Complex ym = 1.0 / Complex(ac.magnetising_resistance, ac.magnetising_reactance);
      const double av[3] = {-0.5, -0.5, 1.0};
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) at_block_(i, k) = yg * av[i] * av[k];
      for (int t = 0; t < tracks_; ++t) {  // one AT per track (tied: in parallel on the same nodes)
        const int ns[3] = {node(st, false, t, 0), node(st, false, t, 2), node(st, false, t, 1)};
        net_.block(ns, 3, at_block_);
        net_.admittance(ns[0], ns[1], ym);
      }
      net_.admittance(r, kEarth, 1.0 / ac.earthing_resistance);
    }
  }
  const int w = 3 * tracks_;
  const double g = config_.line.rail_earth_conductance;
  for (std::size_t s = 0; s + 1 < stations_.size(); ++s) {
    const Station &a = stations_[s], &b = stations_[s + 1];
    const double km = (b.x - a.x) * 1e-3;
    for (int i = 0; i < w; ++i)
      for (int k = 0; k < w; ++k) {
        const Complex y = zinv_(i, k) / km;
        section_(i, k) = y;
        section_(i + w, k + w) = y;
        section_(i, k + w) = -y;
        section_(i + w, k) = -y;
      }
    for (int i = 0; i < w; ++i) {
      section_nodes_[static_cast<std::size_t>(i)] = nodes_[static_cast<std::size_t>(a.right + i)];
      section_nodes_[static_cast<std::size_t>(i + w)] = nodes_[static_cast<std::size_t>(b.left + i)];
    }
    net_.block(section_nodes_.data(), 2 * w, section_);
    if (g > 0)
      for (int t = 0; t < tracks_; ++t) {
        net_.admittance(node(a, true, t, 1), kEarth, 0.5 * g * km);
        net_.admittance(node(b, false, t, 1), kEarth, 0.5 * g * km);
      }
  }
  for (std::size_t k = 0; k < pantographs_.size(); ++k) {
    const int s = pantograph_station_[k];
    if (s < 0) {
      pantograph_port_[k] = -1;
      continue;
    }
    const Station& st = stations_[static_cast<std::size_t>(s)];
    const int t = pantographs_[k].track;
    pantograph_port_[k] = net_.port(node(st, pantograph_right_[k] != 0, t, 0), node(st, pantograph_right_[k] != 0, t, 1));
  }
  try {
    net_.end(fresh);
  } catch (const std::runtime_error& e) {
    throw InputError(std::string("power_supply: the network cannot be solved: ") + e.what());
  }
}

void TractionNetwork::solve(double t, bool fresh, const std::string& subsystem) {
  for (const PantographInput& p : pantographs_) {
    if (!p.load.collecting) continue;
    if (p.chainage < config_.start || p.chainage > config_.end)
      throw SolverError(subsystem, t, -1,
                        "pantograph '" + p.name + "' at chainage " + num(p.chainage) + " m is collecting outside the electrified line [" +
                            num(config_.start) + ", " + num(config_.end) + "] m (an isolated train)");
    if (inNeutralSection(p.chainage))
      throw SolverError(subsystem, t, -1, "pantograph '" + p.name + "' at chainage " + num(p.chainage) + " m is collecting in a neutral section (an isolated train: it must not collect there)");
  }
  assemble(fresh);
  struct Loads final : PhasorNetwork::LoadFunction {
    const TractionNetwork* self;
    std::vector<int> const* port_owner;
    Complex current(int port, Complex u) const override {
      return self->loads_.current(self->pantographs_[static_cast<std::size_t>((*port_owner)[static_cast<std::size_t>(port)])].load, u);
    }
  };
  // Ports are declared in pantograph order, skipping those outside the line.
  std::vector<int>& owner = port_owner_;
  owner.clear();
  for (std::size_t k = 0; k < pantographs_.size(); ++k)
    if (pantograph_port_[k] >= 0) owner.push_back(static_cast<int>(k));
  Loads l;
  l.self = this;
  l.port_owner = &owner;
  const auto r = net_.solve(l, config_.load.tolerance * config_.nominal_voltage, config_.load.max_iterations);
  last_iterations_ = r.iterations;
  if (!r.converged) {
    const PantographInput& p = pantographs_[static_cast<std::size_t>(owner[static_cast<std::size_t>(std::max(r.worst_port, 0))])];
    const Complex u = net_.portVoltage(std::max(r.worst_port, 0));
    throw SolverError(subsystem, t, r.iterations,
                      "the load flow did not converge: pantograph '" + p.name + "' at chainage " + num(p.chainage) + " m demands " +
                          num(p.load.power / 1e6) + " MW, the voltage there is " + kilovolts(std::abs(u)) +
                          " (no constant-power solution: the network cannot carry the load; enable power_supply.load.limitation or reduce the load)");
  }
  for (std::size_t k = 0; k < pantographs_.size(); ++k)
    if (pantograph_port_[k] >= 0) loads_.commit(pantographs_[k].load, net_.portVoltage(pantograph_port_[k]));
}

Complex TractionNetwork::pantographVoltage(std::size_t k) const {
  return pantograph_port_[k] >= 0 ? net_.portVoltage(pantograph_port_[k]) : Complex{};
}
Complex TractionNetwork::pantographCurrent(std::size_t k) const {
  return pantograph_port_[k] >= 0 ? net_.portCurrent(pantograph_port_[k]) : Complex{};
}
Complex TractionNetwork::railPotential(std::size_t k) const {
  if (pantograph_port_[k] < 0) return {};
  const Station& st = stations_[static_cast<std::size_t>(pantograph_station_[k])];
  return net_.potential(node(st, pantograph_right_[k] != 0, pantographs_[k].track, 1));
}
double TractionNetwork::limitationFraction(std::size_t k) const {
  return pantograph_port_[k] >= 0 ? loads_.fraction(pantographs_[k].load, net_.portVoltage(pantograph_port_[k])) : 1.0;
}

Complex TractionNetwork::substationPower(std::size_t s) const {
  const Station& st = stations_[static_cast<std::size_t>(substation_station_[s])];
  const int c = node(st, false, 0, 0), r = node(st, false, 0, 1), f = node(st, false, 0, 2);
  if (config_.substations[s].ideal) {
    return net_.potential(c) * std::conj(net_.sourceCurrent(c)) + net_.potential(f) * std::conj(net_.sourceCurrent(f));
  }
  const Complex v0 = net_.potential(c) - net_.potential(r), v1 = net_.potential(r) - net_.potential(f);
  return v0 * std::conj(substationContactCurrent(s)) + v1 * std::conj(substationFeederCurrent(s));
}

Complex TractionNetwork::substationContactCurrent(std::size_t s) const {
  const Station& st = stations_[static_cast<std::size_t>(substation_station_[s])];
  const int c = node(st, false, 0, 0), r = node(st, false, 0, 1), f = node(st, false, 0, 2);
  if (config_.substations[s].ideal) return net_.sourceCurrent(c);
  const ComplexMatrix& y = ss_yport_[s];
  const Complex e = ss_e_[s];
  return y(0, 0) * (e - (net_.potential(c) - net_.potential(r))) + y(0, 1) * (e - (net_.potential(r) - net_.potential(f)));
}

Complex TractionNetwork::substationFeederCurrent(std::size_t s) const {
  const Station& st = stations_[static_cast<std::size_t>(substation_station_[s])];
  const int c = node(st, false, 0, 0), r = node(st, false, 0, 1), f = node(st, false, 0, 2);
  if (config_.substations[s].ideal) return -net_.sourceCurrent(f);
  const ComplexMatrix& y = ss_yport_[s];
  const Complex e = ss_e_[s];
  return y(1, 0) * (e - (net_.potential(c) - net_.potential(r))) + y(1, 1) * (e - (net_.potential(r) - net_.potential(f)));
}

Complex TractionNetwork::autotransformerCurrent(std::size_t a) const {
  const Station& st = stations_[static_cast<std::size_t>(at_station_[a])];
  const AutotransformerConfig& ac = config_.autotransformers[a];
  const Complex zg(ac.leakage_resistance, ac.leakage_reactance);
  Complex sum{};
  for (int t = 0; t < tracks_; ++t)
    sum += (net_.potential(node(st, false, t, 1)) - 0.5 * (net_.potential(node(st, false, t, 0)) + net_.potential(node(st, false, t, 2)))) / zg;
  return sum;
}

Complex TractionNetwork::conductorCurrent(int track, int conductor, double x) const {
  for (std::size_t s = 0; s + 1 < stations_.size(); ++s) {
    const Station &a = stations_[s], &b = stations_[s + 1];
    if (!(x > a.x && x < b.x)) continue;
    const double km = (b.x - a.x) * 1e-3;
    const int w = 3 * tracks_, row = 3 * track + conductor;
    Complex i{};
    for (int k = 0; k < w; ++k)
      i += zinv_(row, k) / km * (net_.potential(nodes_[static_cast<std::size_t>(a.right + k)]) - net_.potential(nodes_[static_cast<std::size_t>(b.left + k)]));
    return i;
  }
  return {};
}

NetworkLosses TractionNetwork::losses() const {
  NetworkLosses l;
  const int w = 3 * tracks_;
  const double g = config_.line.rail_earth_conductance;
  for (std::size_t s = 0; s + 1 < stations_.size(); ++s) {
    const Station &a = stations_[s], &b = stations_[s + 1];
    const double km = (b.x - a.x) * 1e-3;
    // Series loss: ΔV·conj(I) summed over the conductors, I = Z⁻¹ΔV/L.
    for (int i = 0; i < w; ++i) {
      const Complex dvi = net_.potential(nodes_[static_cast<std::size_t>(a.right + i)]) - net_.potential(nodes_[static_cast<std::size_t>(b.left + i)]);
      Complex ii{};
      for (int k = 0; k < w; ++k)
        ii += zinv_(i, k) / km * (net_.potential(nodes_[static_cast<std::size_t>(a.right + k)]) - net_.potential(nodes_[static_cast<std::size_t>(b.left + k)]));
      l.sections += (dvi * std::conj(ii)).real();
    }
    for (int t = 0; t < tracks_; ++t)
      l.earthing += 0.5 * g * km * (std::norm(net_.potential(node(a, true, t, 1))) + std::norm(net_.potential(node(b, false, t, 1))));
  }
  for (std::size_t s = 0; s < config_.substations.size(); ++s) {
    const Station& st = stations_[static_cast<std::size_t>(substation_station_[s])];
    const SubstationConfig& sc = config_.substations[s];
    if (sc.ideal) continue;
    const int c = node(st, false, 0, 0), r = node(st, false, 0, 1), f = node(st, false, 0, 2);
    l.earthing += std::norm(net_.potential(r)) / sc.earthing_resistance;
    const Complex e = ss_e_[s];
    const Complex d0 = e - (net_.potential(c) - net_.potential(r)), d1 = e - (net_.potential(r) - net_.potential(f));
    l.substations += (d0 * std::conj(substationContactCurrent(s)) + d1 * std::conj(substationFeederCurrent(s))).real();
  }
  for (std::size_t a = 0; a < config_.autotransformers.size(); ++a) {
    const Station& st = stations_[static_cast<std::size_t>(at_station_[a])];
    const AutotransformerConfig& ac = config_.autotransformers[a];
    const Complex zg(ac.leakage_resistance, ac.leakage_reactance), zm(ac.magnetising_resistance, ac.magnetising_reactance);
    for (int t = 0; t < tracks_; ++t) {
      const Complex vc = net_.potential(node(st, false, t, 0)), vr = net_.potential(node(st, false, t, 1)), vf = net_.potential(node(st, false, t, 2));
      const Complex in = (vr - 0.5 * (vc + vf)) / zg;
      l.autotransformers += std::norm(in) * zg.real() + std::norm(vc - vf) * (1.0 / zm).real();
    }
    l.earthing += std::norm(net_.potential(node(st, false, 0, 1))) / ac.earthing_resistance;
  }
  return l;
}

}  // namespace hstsim::power_supply
