#include "sparse_factor.hpp"

#include <algorithm>

#include <cholmod.h>
#include <klu.h>

#include <cstring>
#include <limits>
#include <stdexcept>

namespace hstsim::detail {

struct SparseFactor::Impl {
  LinearSolver kind;
  int n = 0;
  std::vector<int> outer, inner;
  std::vector<double> values;  // KLU and CHOLMOD take non-const arrays
  // KLU
  klu_common klu{};
  klu_symbolic* symbolic = nullptr;
  klu_numeric* numeric = nullptr;
  // CHOLMOD
  cholmod_common cm{};
  bool cm_started = false;
  cholmod_sparse A{};
  cholmod_factor* L = nullptr;
  cholmod_dense B{};
  cholmod_dense *X = nullptr, *Y = nullptr, *E = nullptr;  // solve2's workspace (supernodal), kept
  // Simplicial LDLᵀ: the factor copied into packed 32-bit arrays with the inverse diagonal, and
  // solved by the sweeps below (CHOLMOD's own solve handles general layouts: 1.5× the
  // instructions here). S = Pᵀ L D Lᵀ P.
  std::vector<int> l_outer, l_inner, perm;
  std::vector<double> l_values, d_inverse, work;
  bool has_factor = false;

  ~Impl() {
    if (numeric) klu_free_numeric(&numeric, &klu);
    if (symbolic) klu_free_symbolic(&symbolic, &klu);
    if (cm_started) {
      if (X) cholmod_free_dense(&X, &cm);
      if (Y) cholmod_free_dense(&Y, &cm);
      if (E) cholmod_free_dense(&E, &cm);
      if (L) cholmod_free_factor(&L, &cm);
      cholmod_finish(&cm);
    }
  }
};

SparseFactor::SparseFactor(LinearSolver kind, const SparseMatrix& pattern) : impl_(std::make_unique<Impl>()) {
  Impl& f = *impl_;
  f.kind = kind;
  if (pattern.rows() != pattern.cols() || !pattern.isCompressed()) throw std::invalid_argument("SparseFactor: square compressed matrix expected");
  if (pattern.rows() >= std::numeric_limits<int>::max() || pattern.nonZeros() >= std::numeric_limits<int>::max())
    throw std::invalid_argument("SparseFactor: matrix too large for 32-bit indices");
  f.n = static_cast<int>(pattern.rows());
  f.outer.assign(pattern.outerIndexPtr(), pattern.outerIndexPtr() + f.n + 1);
  f.inner.assign(pattern.innerIndexPtr(), pattern.innerIndexPtr() + pattern.nonZeros());
  f.values.assign(static_cast<std::size_t>(pattern.nonZeros()), 0.0);
  if (kind == LinearSolver::kKlu) {
    klu_defaults(&f.klu);
    f.symbolic = klu_analyze(f.n, f.outer.data(), f.inner.data(), &f.klu);
    if (!f.symbolic) throw std::runtime_error("KLU symbolic analysis failed");
    return;
  }
  cholmod_start(&f.cm);
  f.cm_started = true;
  f.cm.print = 0;             // failures are reported through status(), not printed
  f.cm.final_ll = 0;          // keep LDLᵀ (simplicial); supernodal is always LLᵀ
  f.cm.supernodal = kind == LinearSolver::kCholmodSupernodal ? CHOLMOD_SUPERNODAL : CHOLMOD_SIMPLICIAL;
  f.A.nrow = f.A.ncol = static_cast<size_t>(f.n);
  f.A.nzmax = f.inner.size();
  f.A.p = f.outer.data();
  f.A.i = f.inner.data();
  f.A.x = f.values.data();
  f.A.stype = 1;  // symmetric, upper triangle used
  f.A.itype = CHOLMOD_INT;
  f.A.xtype = CHOLMOD_REAL;
  f.A.dtype = CHOLMOD_DOUBLE;
  f.A.sorted = 1;
  f.A.packed = 1;
  f.L = cholmod_analyze(&f.A, &f.cm);
  if (!f.L) throw std::runtime_error("CHOLMOD symbolic analysis failed (status " + std::to_string(f.cm.status) + ")");
  f.B.nrow = static_cast<size_t>(f.n);
  f.B.ncol = 1;
  f.B.nzmax = static_cast<size_t>(f.n);
  f.B.d = static_cast<size_t>(f.n);
  f.B.xtype = CHOLMOD_REAL;
  f.B.dtype = CHOLMOD_DOUBLE;
}

SparseFactor::~SparseFactor() = default;

bool SparseFactor::factor(const double* values) {
  Impl& f = *impl_;
  std::memcpy(f.values.data(), values, sizeof(double) * f.values.size());
  if (f.kind == LinearSolver::kKlu) {
    if (!f.numeric) {
      f.numeric = klu_factor(f.outer.data(), f.inner.data(), f.values.data(), f.symbolic, &f.klu);
      return f.has_factor = f.numeric != nullptr;
    }
    // Numeric refactorisation keeps the pivot order; if the values moved far enough to make it
    // poor, factorise again with fresh pivoting (SUNDIALS' own KLU wrapper does the same).
    if (!klu_refactor(f.outer.data(), f.inner.data(), f.values.data(), f.symbolic, f.numeric, &f.klu)) return f.has_factor = false;
    klu_rcond(f.symbolic, f.numeric, &f.klu);
    if (f.klu.rcond < 1e-12) {
      klu_free_numeric(&f.numeric, &f.klu);
      f.numeric = klu_factor(f.outer.data(), f.inner.data(), f.values.data(), f.symbolic, &f.klu);
      return f.has_factor = f.numeric != nullptr;
    }
    return f.has_factor = true;
  }
  const int ok = cholmod_factorize(&f.A, f.L, &f.cm);
  f.has_factor = ok && f.cm.status == CHOLMOD_OK;
  if (!f.has_factor || f.kind != LinearSolver::kCholmodSimplicial) return f.has_factor;
  const cholmod_factor& L = *f.L;
  if (L.is_super || L.is_ll || L.itype != CHOLMOD_INT) return f.has_factor = false;  // not the layout asked for
  const int* lp = static_cast<const int*>(L.p);
  const int* li = static_cast<const int*>(L.i);
  const int* lnz = static_cast<const int*>(L.nz);
  const double* lx = static_cast<const double*>(L.x);
  const int* lperm = static_cast<const int*>(L.Perm);
  f.l_outer.assign(static_cast<std::size_t>(f.n) + 1, 0);
  f.l_inner.clear(), f.l_values.clear();
  f.d_inverse.resize(static_cast<std::size_t>(f.n));
  f.perm.assign(lperm, lperm + f.n);
  f.work.assign(static_cast<std::size_t>(f.n), 0.0);
  for (int j = 0; j < f.n; ++j) {
    // Column j: the diagonal entry (D_jj) first, then the strictly lower entries of unit L.
    f.d_inverse[static_cast<std::size_t>(j)] = 1.0 / lx[lp[j]];
    for (int p = lp[j] + 1; p < lp[j] + lnz[j]; ++p) f.l_inner.push_back(li[p]), f.l_values.push_back(lx[p]);
    f.l_outer[static_cast<std::size_t>(j) + 1] = static_cast<int>(f.l_inner.size());
  }
  return true;
}

bool SparseFactor::solve(double* x) {
  Impl& f = *impl_;
  if (!f.has_factor) return false;
  if (f.kind == LinearSolver::kKlu) return klu_solve(f.symbolic, f.numeric, f.n, 1, x, &f.klu) != 0;
  if (f.kind == LinearSolver::kCholmodSimplicial) {
    const int n = f.n;
    const int *lp = f.l_outer.data(), *li = f.l_inner.data(), *pm = f.perm.data();
    const double *lx = f.l_values.data(), *di = f.d_inverse.data();
    double* y = f.work.data();
    for (int k = 0; k < n; ++k) y[k] = x[pm[k]];  // y = P b
    for (int j = 0; j < n; ++j) {                 // L z = y (unit lower, by columns)
      const double yj = y[j];
      if (yj != 0.0)
        for (int p = lp[j]; p < lp[j + 1]; ++p) y[li[p]] -= lx[p] * yj;
    }
    for (int j = 0; j < n; ++j) y[j] *= di[j];  // D⁻¹
    for (int j = n - 1; j >= 0; --j) {          // Lᵀ w = z (by rows of Lᵀ = columns of L)
      double s = y[j];
      for (int p = lp[j]; p < lp[j + 1]; ++p) s -= lx[p] * y[li[p]];
      y[j] = s;
    }
    for (int k = 0; k < n; ++k) x[pm[k]] = y[k];  // x = Pᵀ w
    return true;
  }
  f.B.x = x;
  if (!cholmod_solve2(CHOLMOD_A, f.L, &f.B, nullptr, &f.X, nullptr, &f.Y, &f.E, &f.cm)) return false;
  std::memcpy(x, f.X->x, sizeof(double) * static_cast<std::size_t>(f.n));
  return true;
}

bool SparseFactor::factored() const { return impl_->has_factor; }

long SparseFactor::factorEntries() const {
  const Impl& f = *impl_;
  if (f.kind == LinearSolver::kKlu) return f.numeric ? static_cast<long>(f.numeric->lnz + f.numeric->unz) : 0;
  return static_cast<long>(f.cm.lnz);  // from the analysis (L's entries, diagonal included)
}

int SparseFactor::status() const { return impl_->kind == LinearSolver::kKlu ? impl_->klu.status : impl_->cm.status; }

bool isSymmetric(const SparseMatrix& A, double tol) {
  if (A.rows() != A.cols()) return false;
  // Entry by entry against its mirror (binary search in the mirror's column; Eigen keeps the
  // row indices of a compressed column sorted): no transpose, no allocation — this runs at every
  // sliding-window shift on matrices of ~1e5 entries. Same test as max|A − Aᵀ| ≤ tol·max|A|.
  const double scale = A.nonZeros() ? Eigen::Map<const Vector>(A.valuePtr(), A.nonZeros()).cwiseAbs().maxCoeff() : 0.0;
  const double bound = tol * scale;
  // Its callers (the structural integrator) take compressed matrices only.
  if (!A.isCompressed()) throw std::invalid_argument("isSymmetric: the matrix must be compressed");
  const auto* outer = A.outerIndexPtr();
  const auto* inner = A.innerIndexPtr();
  const double* value = A.valuePtr();
  for (Index c = 0; c < A.outerSize(); ++c) {
    for (auto k = outer[c]; k < outer[c + 1]; ++k) {
      const Index r = inner[k];
      const auto* first = inner + outer[r];
      const auto* last = inner + outer[r + 1];
      const auto* it = std::lower_bound(first, last, c);
      const double mirror = (it != last && *it == c) ? value[it - inner] : 0.0;
      if (std::abs(value[k] - mirror) > bound) return false;
    }
  }
  return true;
}

}  // namespace hstsim::detail
