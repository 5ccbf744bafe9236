#include "subsystems/power_supply/phasor_network.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hstsim::power_supply {

void PhasorNetwork::begin(int nodes) {
  if (nodes != n_) pattern_changed_ = true;
  n_ = nodes;
  const auto n = static_cast<std::size_t>(nodes);
  seq_row_.clear();
  seq_col_.clear();
  seq_val_.clear();
  fixed_.assign(n, 0);
  fixed_value_.assign(n, Complex{});
  injection_.assign(n, Complex{});
  port_a_.clear();
  port_b_.clear();
}

void PhasorNetwork::fix(int node, Complex potential) {
  fixed_[static_cast<std::size_t>(node)] = 1;
  fixed_value_[static_cast<std::size_t>(node)] = potential;
}

void PhasorNetwork::add(int row, int col, Complex y) {
  if (row == kEarth || col == kEarth) return;
  const std::size_t k = seq_row_.size();
  if (!pattern_changed_ && (k >= pat_row_.size() || pat_row_[k] != row || pat_col_[k] != col)) pattern_changed_ = true;
  seq_row_.push_back(row);
  seq_col_.push_back(col);
  seq_val_.push_back(y);
}

void PhasorNetwork::admittance(int a, int b, Complex y) {
  add(a, a, y);
  add(b, b, y);
  add(a, b, -y);
  add(b, a, -y);
}

void PhasorNetwork::block(const int* nodes, int count, const ComplexMatrix& y) {
  for (int i = 0; i < count; ++i)
    for (int j = 0; j < count; ++j) add(nodes[i], nodes[j], y(i, j));
}

void PhasorNetwork::inject(int node, Complex current) {
  if (node != kEarth) injection_[static_cast<std::size_t>(node)] += current;
}

int PhasorNetwork::port(int a, int b) {
  port_a_.push_back(a);
  port_b_.push_back(b);
  return static_cast<int>(port_a_.size()) - 1;
}

void PhasorNetwork::rebuildPattern() {
  const auto n = static_cast<std::size_t>(n_);
  unknown_.assign(n, -1);
  int free = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (!fixed_[i]) unknown_[i] = free++;
  // Distinct (column, row) pairs of the free block in CSC order; every free node gets its
  // diagonal so that an empty row shows as singular, not as a pattern error.
  std::vector<std::pair<int, int>> entries;
  entries.reserve(seq_row_.size() + n);
  for (std::size_t k = 0; k < seq_row_.size(); ++k) {
    const int r = unknown_[static_cast<std::size_t>(seq_row_[k])], c = unknown_[static_cast<std::size_t>(seq_col_[k])];
    if (r >= 0 && c >= 0) entries.emplace_back(c, r);
  }
  for (int i = 0; i < free; ++i) entries.emplace_back(i, i);
  std::sort(entries.begin(), entries.end());
  entries.erase(std::unique(entries.begin(), entries.end()), entries.end());
  colptr_.assign(static_cast<std::size_t>(free) + 1, 0);
  rowind_.resize(entries.size());
  for (std::size_t e = 0; e < entries.size(); ++e) {
    colptr_[static_cast<std::size_t>(entries[e].first) + 1]++;
    rowind_[e] = entries[e].second;
  }
  for (int c = 0; c < free; ++c) colptr_[static_cast<std::size_t>(c) + 1] += colptr_[static_cast<std::size_t>(c)];
  slot_.resize(seq_row_.size());
  for (std::size_t k = 0; k < seq_row_.size(); ++k) {
    const int r = unknown_[static_cast<std::size_t>(seq_row_[k])], c = unknown_[static_cast<std::size_t>(seq_col_[k])];
    if (r < 0) slot_[k] = -1;
    else if (c < 0) slot_[k] = -2;
    else {
      const auto first = rowind_.begin() + colptr_[static_cast<std::size_t>(c)], last = rowind_.begin() + colptr_[static_cast<std::size_t>(c) + 1];
      slot_[k] = static_cast<int>(std::lower_bound(first, last, r) - rowind_.begin());
    }
  }
  values_.assign(rowind_.size(), Complex{});
  if (free > 0) lu_.analyze(free, colptr_, rowind_);
  pat_row_ = seq_row_;
  pat_col_ = seq_col_;
  pat_fixed_ = fixed_;
}

void PhasorNetwork::end(bool fresh) {
  if (seq_row_.size() != pat_row_.size() || fixed_ != pat_fixed_) pattern_changed_ = true;
  const bool rebuilt = pattern_changed_;
  if (pattern_changed_) rebuildPattern();
  pattern_changed_ = false;
  std::fill(values_.begin(), values_.end(), Complex{});
  for (std::size_t k = 0; k < seq_val_.size(); ++k)
    if (slot_[k] >= 0) values_[static_cast<std::size_t>(slot_[k])] += seq_val_[k];
  if (lu_.size() == 0) return;
  if (rebuilt || fresh) lu_.factor(values_);
  else lu_.refactor(values_);
}

void PhasorNetwork::solveInto(std::vector<Complex>& rhs_free, std::vector<Complex>& full) {
  if (lu_.size() > 0) lu_.solve(rhs_free.data());
  for (int i = 0; i < n_; ++i) {
    const int u = unknown_[static_cast<std::size_t>(i)];
    full[static_cast<std::size_t>(i)] = u >= 0 ? rhs_free[static_cast<std::size_t>(u)] : Complex{};
  }
}

PhasorNetwork::SolveResult PhasorNetwork::solve(const LoadFunction& load, double tolerance, int max_iterations) {
  const auto n = static_cast<std::size_t>(n_);
  const int free = lu_.size();
  const int m = ports();
  const auto mm = static_cast<std::size_t>(m);
  rhs_.resize(static_cast<std::size_t>(free));
  v_oc_.resize(n);
  v_.resize(n);
  w_.resize(n * mm);
  u_oc_.resize(mm);
  z_ports_.resize(mm * mm);
  i_port_.assign(mm, Complex{});
  tmp_.resize(n);
  source_current_.assign(n, Complex{});
  // Open circuit: injections and the fixed potentials' couplings into the free rows.
  std::fill(rhs_.begin(), rhs_.end(), Complex{});
  for (std::size_t i = 0; i < n; ++i)
    if (unknown_[i] >= 0) rhs_[static_cast<std::size_t>(unknown_[i])] += injection_[i];
  for (std::size_t k = 0; k < seq_val_.size(); ++k)
    if (slot_[k] == -2) rhs_[static_cast<std::size_t>(unknown_[static_cast<std::size_t>(seq_row_[k])])] -= seq_val_[k] * fixed_value_[static_cast<std::size_t>(seq_col_[k])];
  solveInto(rhs_, v_oc_);
  for (std::size_t i = 0; i < n; ++i)
    if (fixed_[i]) v_oc_[i] = fixed_value_[i];
  auto at = [&](const std::vector<Complex>& v, int node) { return node == kEarth ? Complex{} : v[static_cast<std::size_t>(node)]; };
  // Response to a unit load current at each port (drawn from a, returned into b): all ports'
  // right-hand sides in one multi-column solve.
  const auto nf = static_cast<std::size_t>(free);
  rhs_block_.assign(nf * mm, Complex{});
  for (int j = 0; j < m; ++j) {
    Complex* r = rhs_block_.data() + static_cast<std::size_t>(j) * nf;
    const int a = port_a_[static_cast<std::size_t>(j)], b = port_b_[static_cast<std::size_t>(j)];
    if (a != kEarth && unknown_[static_cast<std::size_t>(a)] >= 0) r[unknown_[static_cast<std::size_t>(a)]] -= 1.0;
    if (b != kEarth && unknown_[static_cast<std::size_t>(b)] >= 0) r[unknown_[static_cast<std::size_t>(b)]] += 1.0;
  }
  if (free > 0 && m > 0) lu_.solve(rhs_block_.data(), m);
  for (int j = 0; j < m; ++j) {
    const Complex* r = rhs_block_.data() + static_cast<std::size_t>(j) * nf;
    Complex* w = w_.data() + static_cast<std::size_t>(j) * n;
    for (std::size_t i = 0; i < n; ++i) {
      const int u = unknown_[i];
      w[i] = u >= 0 ? r[u] : Complex{};
    }
  }
  for (int k = 0; k < m; ++k) {
    const int a = port_a_[static_cast<std::size_t>(k)], b = port_b_[static_cast<std::size_t>(k)];
    u_oc_[static_cast<std::size_t>(k)] = at(v_oc_, a) - at(v_oc_, b);
    for (int j = 0; j < m; ++j) {
      const Complex* w = w_.data() + static_cast<std::size_t>(j) * n;
      const Complex wa = a == kEarth ? Complex{} : w[a], wb = b == kEarth ? Complex{} : w[b];
      z_ports_[static_cast<std::size_t>(k) * mm + static_cast<std::size_t>(j)] = wa - wb;
    }
  }
  // Newton on the port voltages: F(u) = u − u_oc − Z·i(u) = 0, in real form.
  SolveResult result;
  u_.assign(u_oc_.begin(), u_oc_.end());
  u_trial_.resize(mm);
  i_trial_.resize(mm);
  const Eigen::Index m2 = 2 * m;
  if (jac_.rows() != m2) {
    jac_.resize(m2, m2);
    f_.resize(m2);
    f_trial_.resize(m2);
    du_.resize(m2);
    newton_lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>(m2);
  }
  auto residual = [&](const std::vector<Complex>& u, std::vector<Complex>& cur, Eigen::VectorXd& f) {
    for (int k = 0; k < m; ++k) cur[static_cast<std::size_t>(k)] = load.current(k, u[static_cast<std::size_t>(k)]);
    double worst = 0;
    for (int k = 0; k < m; ++k) {
      Complex r = u[static_cast<std::size_t>(k)] - u_oc_[static_cast<std::size_t>(k)];
      for (int j = 0; j < m; ++j) r -= z_ports_[static_cast<std::size_t>(k) * mm + static_cast<std::size_t>(j)] * cur[static_cast<std::size_t>(j)];
      f(2 * k) = r.real();
      f(2 * k + 1) = r.imag();
      worst = std::max(worst, std::abs(r));
    }
    return worst;
  };
  double norm = m > 0 ? residual(u_, i_port_, f_) : 0.0;
  while (m > 0 && norm > tolerance) {
    if (result.iterations >= max_iterations) {
      result.converged = false;
      break;
    }
    ++result.iterations;
    // Jacobian: I − Z·D, D = ∂i/∂u per port by forward differences (2 × 2 real blocks).
    jac_.setIdentity();
    for (int j = 0; j < m; ++j) {
      const Complex uj = u_[static_cast<std::size_t>(j)], ij = i_port_[static_cast<std::size_t>(j)];
      const double h = 1e-7 * std::max(std::abs(uj), 1.0);
      const Complex di_dre = (load.current(j, uj + Complex(h, 0)) - ij) / h;
      const Complex di_dim = (load.current(j, uj + Complex(0, h)) - ij) / h;
      for (int k = 0; k < m; ++k) {
        const Complex z = z_ports_[static_cast<std::size_t>(k) * mm + static_cast<std::size_t>(j)];
        const Complex a = z * di_dre, b = z * di_dim;  // ∂(Z i)/∂Re u_j, ∂(Z i)/∂Im u_j
        jac_(2 * k, 2 * j) -= a.real();
        jac_(2 * k + 1, 2 * j) -= a.imag();
        jac_(2 * k, 2 * j + 1) -= b.real();
        jac_(2 * k + 1, 2 * j + 1) -= b.imag();
      }
    }
    newton_lu_.compute(jac_);
    du_ = newton_lu_.solve(f_);
    // Damped step: halve while the residual grows.
    double step = 1.0, trial = norm;
    for (int halving = 0; halving < 12; ++halving) {
      for (int k = 0; k < m; ++k) u_trial_[static_cast<std::size_t>(k)] = u_[static_cast<std::size_t>(k)] - step * Complex(du_(2 * k), du_(2 * k + 1));
      trial = residual(u_trial_, i_trial_, f_trial_);
      if (trial < norm || trial <= tolerance) break;
      step *= 0.5;
    }
    u_.swap(u_trial_);
    i_port_.swap(i_trial_);
    f_.swap(f_trial_);
    norm = trial;
  }
  double worst = -1;
  for (int k = 0; k < m; ++k) {
    Complex r = u_[static_cast<std::size_t>(k)] - u_oc_[static_cast<std::size_t>(k)];
    for (int j = 0; j < m; ++j) r -= z_ports_[static_cast<std::size_t>(k) * mm + static_cast<std::size_t>(j)] * i_port_[static_cast<std::size_t>(j)];
    if (std::abs(r) > worst) {
      worst = std::abs(r);
      result.worst_port = k;
    }
  }
  // Node potentials with the converged load currents.
  for (std::size_t i = 0; i < n; ++i) {
    Complex v = v_oc_[i];
    for (int j = 0; j < m; ++j) v += w_[static_cast<std::size_t>(j) * n + i] * i_port_[static_cast<std::size_t>(j)];
    v_[i] = fixed_[i] ? fixed_value_[i] : v;
  }
  // Currents the fixed potentials deliver: (Y·V)(node) − injection at each fixed node.
  for (std::size_t k = 0; k < seq_val_.size(); ++k)
    if (slot_[k] == -1) source_current_[static_cast<std::size_t>(seq_row_[k])] += seq_val_[k] * v_[static_cast<std::size_t>(seq_col_[k])];
  for (int k = 0; k < m; ++k) {
    const int a = port_a_[static_cast<std::size_t>(k)], b = port_b_[static_cast<std::size_t>(k)];
    if (a != kEarth) source_current_[static_cast<std::size_t>(a)] += i_port_[static_cast<std::size_t>(k)];
    if (b != kEarth) source_current_[static_cast<std::size_t>(b)] -= i_port_[static_cast<std::size_t>(k)];
  }
  for (std::size_t i = 0; i < n; ++i)
    source_current_[i] = fixed_[i] ? source_current_[i] - injection_[i] : Complex{};
  return result;
}

}  // namespace hstsim::power_supply
