#pragma once
// Sparse LU of a complex square matrix in compressed-column form (KLU's complex routines,
// klu_z_*, 32-bit indices): symbolic analysis once per pattern, numeric factorisation, and
// refactorisation with the same pivots while only the values change (no allocation then).
// Used by the traction power network (subsystems/power_supply).
#include <complex>
#include <memory>
#include <vector>

namespace hstsim {

class ComplexSparseLu {
 public:
  ComplexSparseLu();
  ~ComplexSparseLu();
  ComplexSparseLu(const ComplexSparseLu&) = delete;
  ComplexSparseLu& operator=(const ComplexSparseLu&) = delete;

  // New pattern: column pointers (n + 1) and row indices; symbolic analysis (AMD ordering).
  void analyze(int n, const std::vector<int>& column_pointers, const std::vector<int>& row_indices);
  // Numeric factorisation with pivoting (values in the pattern's order). Throws std::runtime_error
  // on a singular matrix.
  void factor(const std::vector<std::complex<double>>& values);
  // Same pattern and pivot order, new values: no allocation. Falls back to factor() when the
  // pivots have become poor (KLU's reciprocal pivot growth below 1e-12).
  void refactor(const std::vector<std::complex<double>>& values);
  // Solves in place: b holds `nrhs` right-hand sides of n values each, one after the other.
  void solve(std::complex<double>* b, int nrhs = 1) const;
  int size() const { return n_; }
  bool analyzed() const { return analyzed_; }
  bool factored() const { return factored_; }
  // Counters for benchmarks and tests.
  long analyses() const { return analyses_; }
  long factorisations() const { return factorisations_; }
  long refactorisations() const { return refactorisations_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int n_ = 0;
  bool analyzed_ = false, factored_ = false;
  long analyses_ = 0, factorisations_ = 0, refactorisations_ = 0;
};

}  // namespace hstsim
