#pragma once
// A sparse complex nodal network Y·V = I (50 Hz phasors, potentials against remote earth) with
// prescribed-potential nodes (ideal sources), Norton injections, and load ports whose currents
// depend non-linearly on their own voltage (the trains). Loads are solved on the network's
// Thevenin equivalent seen from the ports: one solve for the open-circuit voltages, one per
// port for the port impedance matrix, then Newton on the port voltages (README.md).
//
// Assembly is repeated at every exchange in the same order; while the sequence of stamped
// (row, column) pairs and the fixed nodes do not change, the values go into the same slots and
// the factorisation keeps its symbolic analysis (KLU refactorisation, no allocation). A changed
// sequence (a train passing a post) rebuilds the pattern.
#include <complex>
#include <vector>

#include "hstsim/core/complex_sparse_lu.hpp"
#include "subsystems/power_supply/line_impedance.hpp"

namespace hstsim::power_supply {

constexpr int kEarth = -1;

class PhasorNetwork {
 public:
  PhasorNetwork() = default;

  // Starts an assembly of `nodes` nodes (values zeroed).
  void begin(int nodes);
  void fix(int node, Complex potential);           // ideal source: a prescribed potential
  void admittance(int a, int b, Complex y);        // a branch of admittance y between a and b (kEarth allowed)
  // A dense element: currents into the element at `nodes` are y·V(nodes) (kEarth entries skipped).
  void block(const int* nodes, int count, const ComplexMatrix& y);
  void inject(int node, Complex current);          // a current source into `node`
  // A load port: the load draws current I from node a and returns it into node b. Returns the
  // port index (in order of declaration).
  int port(int a, int b);
  // Ends the assembly: pattern rebuilt if needed, matrix factorised (full factorisation with
  // pivoting if `fresh` or the pattern changed, else refactorisation).
  void end(bool fresh);

  // Port current as a function of the port voltage: i = f(k, u) (the current the load draws).
  struct LoadFunction {
    virtual ~LoadFunction() = default;
    virtual Complex current(int port, Complex voltage) const = 0;
  };
  struct SolveResult {
    bool converged = true;
    int iterations = 0;
    int worst_port = -1;
  };
  // Solves the network with the load currents given by `load` (Newton on the port voltages).
  // `tolerance` is absolute, V. Linear loads (constant current) converge in one iteration.
  SolveResult solve(const LoadFunction& load, double tolerance, int max_iterations);

  int nodes() const { return n_; }
  int ports() const { return static_cast<int>(port_a_.size()); }
  Complex potential(int node) const { return node == kEarth ? Complex{} : v_[static_cast<std::size_t>(node)]; }
  Complex portVoltage(int k) const { return potential(port_a_[static_cast<std::size_t>(k)]) - potential(port_b_[static_cast<std::size_t>(k)]); }
  Complex portCurrent(int k) const { return i_port_[static_cast<std::size_t>(k)]; }
  Complex openCircuitVoltage(int k) const { return u_oc_[static_cast<std::size_t>(k)]; }
  // Current the prescribed potential of a fixed node delivers into the network (0 for free nodes).
  Complex sourceCurrent(int node) const { return source_current_[static_cast<std::size_t>(node)]; }
  long analyses() const { return lu_.analyses(); }
  long factorisations() const { return lu_.factorisations(); }
  long refactorisations() const { return lu_.refactorisations(); }

 private:
  void add(int row, int col, Complex y);
  void rebuildPattern();
  void solveInto(std::vector<Complex>& rhs_free, std::vector<Complex>& full);

  int n_ = 0;
  // Stamps of this assembly: (row, col) and value, in order.
  std::vector<int> seq_row_, seq_col_;
  std::vector<Complex> seq_val_;
  std::vector<int> pat_row_, pat_col_;  // the sequence of the current pattern
  bool pattern_changed_ = true;
  std::vector<char> fixed_, pat_fixed_;
  std::vector<Complex> fixed_value_, injection_;
  std::vector<int> port_a_, port_b_;
  // Pattern: unknown index per node (−1 fixed), CSC of the free block, slot per stamp
  // (−1: row fixed → not in the matrix; −2 − k: column fixed, row free k → right-hand side).
  std::vector<int> unknown_, slot_, colptr_, rowind_;
  std::vector<Complex> values_;
  ComplexSparseLu lu_;
  // Solution.
  std::vector<Complex> v_, v_oc_, w_, rhs_block_, u_oc_, z_ports_, i_port_, rhs_, tmp_, source_current_;
  Eigen::MatrixXd jac_;
  Eigen::VectorXd f_, f_trial_, du_;
  Eigen::PartialPivLU<Eigen::MatrixXd> newton_lu_;
  std::vector<Complex> u_, u_trial_, i_trial_;
};

}  // namespace hstsim::power_supply
