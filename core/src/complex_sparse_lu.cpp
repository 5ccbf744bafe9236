#include "hstsim/core/complex_sparse_lu.hpp"

#include <klu.h>

#include <stdexcept>

namespace hstsim {

struct ComplexSparseLu::Impl {
  klu_common common{};
  klu_symbolic* symbolic = nullptr;
  klu_numeric* numeric = nullptr;
  std::vector<int> ap, ai;
  int n = 0;
  Impl() { klu_defaults(&common); }
  void freeNumeric() {
    if (numeric) klu_z_free_numeric(&numeric, &common);
  }
  void freeSymbolic() {
    if (symbolic) klu_free_symbolic(&symbolic, &common);
  }
  ~Impl() {
    freeNumeric();
    freeSymbolic();
  }
};

ComplexSparseLu::ComplexSparseLu() : impl_(std::make_unique<Impl>()) {}
ComplexSparseLu::~ComplexSparseLu() = default;

void ComplexSparseLu::analyze(int n, const std::vector<int>& column_pointers, const std::vector<int>& row_indices) {
  Impl& f = *impl_;
  f.freeNumeric();
  f.freeSymbolic();
  f.ap = column_pointers;
  f.ai = row_indices;
  f.n = n;
  n_ = n;
  factored_ = false;
  f.symbolic = klu_analyze(n, f.ap.data(), f.ai.data(), &f.common);
  if (!f.symbolic) throw std::runtime_error("KLU (complex): symbolic analysis failed, status " + std::to_string(f.common.status));
  analyzed_ = true;
  ++analyses_;
}

void ComplexSparseLu::factor(const std::vector<std::complex<double>>& values) {
  Impl& f = *impl_;
  f.freeNumeric();
  // std::complex<double> is laid out as two doubles (real, imaginary): KLU's packed complex format.
  f.numeric = klu_z_factor(f.ap.data(), f.ai.data(), const_cast<double*>(reinterpret_cast<const double*>(values.data())), f.symbolic, &f.common);
  if (!f.numeric || f.common.status == KLU_SINGULAR) {
    factored_ = false;
    throw std::runtime_error("KLU (complex): the matrix is singular (a part of the network is not connected to a source or to earth)");
  }
  factored_ = true;
  ++factorisations_;
}

void ComplexSparseLu::refactor(const std::vector<std::complex<double>>& values) {
  Impl& f = *impl_;
  if (!factored_) {
    factor(values);
    return;
  }
  double* x = const_cast<double*>(reinterpret_cast<const double*>(values.data()));
  if (!klu_z_refactor(f.ap.data(), f.ai.data(), x, f.symbolic, f.numeric, &f.common) || !klu_z_rgrowth(f.ap.data(), f.ai.data(), x, f.symbolic, f.numeric, &f.common) ||
      f.common.rgrowth < 1e-12) {
    factor(values);
    return;
  }
  ++refactorisations_;
}

void ComplexSparseLu::solve(std::complex<double>* b, int nrhs) const {
  Impl& f = *impl_;
  if (nrhs < 1 || f.n == 0) return;
  if (!klu_z_solve(f.symbolic, f.numeric, f.n, nrhs, reinterpret_cast<double*>(b), &f.common))
    throw std::runtime_error("KLU (complex): solve failed, status " + std::to_string(f.common.status));
}

}  // namespace hstsim
