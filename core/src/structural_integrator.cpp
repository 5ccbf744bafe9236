#include "hstsim/core/structural_integrator.hpp"

#include <algorithm>
#include <stdexcept>

#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "hstsim/core/error.hpp"

static_assert(sizeof(sunindextype) == sizeof(hstsim::Index), "hstsim::Index must match sunindextype");

namespace hstsim {

IntegratorStatistics& IntegratorStatistics::operator+=(const IntegratorStatistics& o) {
  steps += o.steps;
  residual_evaluations += o.residual_evaluations;
  jacobian_evaluations += o.jacobian_evaluations;
  linear_solver_setups += o.linear_solver_setups;
  nonlinear_iterations += o.nonlinear_iterations;
  error_test_failures += o.error_test_failures;
  convergence_failures += o.convergence_failures;
  reinitialisations += o.reinitialisations;
  return *this;
}

struct StructuralIntegrator::Impl {
  SUNContext ctx = nullptr;
  void* ida = nullptr;
  N_Vector y = nullptr, yp = nullptr, atol = nullptr;
  SUNMatrix jac = nullptr;
  SUNLinearSolver klu = nullptr;

  const SecondOrderSystem* system = nullptr;
  Index n = 0;
  // Jacobian pattern (CSC, 2n x 2n) and values J = j0 + cj * jm (+ tangents at kt_pos/ct_pos).
  std::vector<sunindextype> col_ptr, row_idx;
  std::vector<double> j0, jm;
  std::vector<Index> kt_pos, ct_pos;
  mutable SparseMatrix kt, ct;
  // Work vectors for residual evaluation (no allocation per call).
  mutable Vector f, g;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double, Eigen::ColMajor, Index>> mass_factor;

  ~Impl() {
    if (ida) IDAFree(&ida);
    if (klu) SUNLinSolFree(klu);
    if (jac) SUNMatDestroy(jac);
    if (y) N_VDestroy(y);
    if (yp) N_VDestroy(yp);
    if (atol) N_VDestroy(atol);
    if (ctx) SUNContext_Free(&ctx);
  }
};

namespace {

int idaResidual(sunrealtype t, N_Vector yy, N_Vector yp, N_Vector rr, void* user) {
  auto& im = *static_cast<StructuralIntegrator::Impl*>(user);
  const Index n = im.n;
  const double* y = N_VGetArrayPointer(yy);
  const double* ydot = N_VGetArrayPointer(yp);
  double* r = N_VGetArrayPointer(rr);
  Eigen::Map<const Vector> q(y, n), v(y + n, n), qd(ydot, n), vd(ydot + n, n);
  Eigen::Map<Vector> r1(r, n), r2(r + n, n);
  r1 = qd - v;
  const SecondOrderSystem& s = *im.system;
  im.f.setZero();
  s.appliedLoad(t, q, v, im.f);
  r2.noalias() = s.mass() * vd;
  r2.noalias() += s.damping() * v;
  r2.noalias() += s.stiffness() * q;
  r2 -= im.f;
  if (s.hasInternalForce()) {
    im.g.setZero();
    s.internalForce(t, q, v, im.g);
    r2 += im.g;
  }
  return 0;
}

int idaJacobian(sunrealtype t, sunrealtype cj, N_Vector yy, N_Vector /*yp*/, N_Vector /*rr*/, SUNMatrix jac,
                void* user, N_Vector, N_Vector, N_Vector) {
  auto& im = *static_cast<StructuralIntegrator::Impl*>(user);
  sunindextype* cp = SUNSparseMatrix_IndexPointers(jac);
  sunindextype* ri = SUNSparseMatrix_IndexValues(jac);
  double* val = SUNSparseMatrix_Data(jac);
  std::copy(im.col_ptr.begin(), im.col_ptr.end(), cp);
  std::copy(im.row_idx.begin(), im.row_idx.end(), ri);
  const std::size_t nnz = im.j0.size();
  for (std::size_t k = 0; k < nnz; ++k) val[k] = im.j0[k] + cj * im.jm[k];
  if (im.system->hasInternalForce()) {
    const double* y = N_VGetArrayPointer(yy);
    Eigen::Map<const Vector> q(y, im.n), v(y + im.n, im.n);
    std::fill(im.kt.valuePtr(), im.kt.valuePtr() + im.kt.nonZeros(), 0.0);
    std::fill(im.ct.valuePtr(), im.ct.valuePtr() + im.ct.nonZeros(), 0.0);
    im.system->internalTangent(t, q, v, im.kt, im.ct);
    for (std::size_t k = 0; k < im.kt_pos.size(); ++k) val[im.kt_pos[k]] += im.kt.valuePtr()[k];
    for (std::size_t k = 0; k < im.ct_pos.size(); ++k) val[im.ct_pos[k]] += im.ct.valuePtr()[k];
  }
  return 0;
}

void check(int flag, const std::string& subsystem, double t, const char* call) {
  if (flag < 0) {
    throw SolverError(subsystem, t, flag, std::string(call) + " failed: " + IDAGetReturnFlagName(flag));
  }
}

// Position of entry (row, col) in a CSC structure with sorted row indices.
Index findEntry(const std::vector<sunindextype>& cp, const std::vector<sunindextype>& ri, Index row, Index col) {
  auto begin = ri.begin() + cp[col], end = ri.begin() + cp[col + 1];
  auto it = std::lower_bound(begin, end, row);
  if (it == end || *it != row) throw std::logic_error("Jacobian pattern misses a tangent entry");
  return static_cast<Index>(it - ri.begin());
}

}  // namespace

StructuralIntegrator::StructuralIntegrator(std::string subsystem, const SecondOrderSystem& system,
                                           const IntegratorSettings& settings)
    : subsystem_(std::move(subsystem)), system_(system), settings_(settings), n_(system.mass().rows()),
      impl_(std::make_unique<Impl>()) {
  Impl& im = *impl_;
  im.system = &system_;
  im.n = n_;
  const SparseMatrix& M = system.mass();
  const SparseMatrix& C = system.damping();
  const SparseMatrix& K = system.stiffness();
  if (M.rows() != n_ || M.cols() != n_ || C.rows() != n_ || K.rows() != n_ || C.cols() != n_ || K.cols() != n_) {
    throw std::invalid_argument("structural matrices of '" + subsystem_ + "' differ in size");
  }
  if (system.hasInternalForce()) {
    im.kt = system.tangentPattern();
    im.kt.makeCompressed();
    im.ct = im.kt;
  }

  // Pattern of the 2n x 2n Jacobian: every structural entry, the identity blocks, and the
  // tangent pattern. j0 holds the parts independent of cj, jm the coefficient of cj.
  const Index N = 2 * n_;
  std::vector<Eigen::Triplet<double, Index>> t0, tm;
  for (Index i = 0; i < n_; ++i) {
    tm.emplace_back(i, i, 1.0);        // dF1/dq' = I
    t0.emplace_back(i, n_ + i, -1.0);  // dF1/dv = -I
  }
  auto scatter = [&](const SparseMatrix& A, Index col_offset, std::vector<Eigen::Triplet<double, Index>>& out) {
    for (Index c = 0; c < A.outerSize(); ++c)
      for (SparseMatrix::InnerIterator it(A, c); it; ++it) out.emplace_back(n_ + it.row(), col_offset + c, it.value());
  };
  scatter(K, 0, t0);
  scatter(C, n_, t0);
  scatter(M, n_, tm);
  std::vector<Eigen::Triplet<double, Index>> pattern;
  for (auto& e : t0) pattern.emplace_back(e.row(), e.col(), 1.0);
  for (auto& e : tm) pattern.emplace_back(e.row(), e.col(), 1.0);
  if (system.hasInternalForce()) {
    scatter(im.kt, 0, pattern);
    scatter(im.kt, n_, pattern);
  }
  SparseMatrix P(N, N);
  P.setFromTriplets(pattern.begin(), pattern.end());
  P.makeCompressed();
  im.col_ptr.assign(P.outerIndexPtr(), P.outerIndexPtr() + N + 1);
  im.row_idx.assign(P.innerIndexPtr(), P.innerIndexPtr() + P.nonZeros());
  im.j0.assign(P.nonZeros(), 0.0);
  im.jm.assign(P.nonZeros(), 0.0);
  for (auto& e : t0) im.j0[findEntry(im.col_ptr, im.row_idx, e.row(), e.col())] += e.value();
  for (auto& e : tm) im.jm[findEntry(im.col_ptr, im.row_idx, e.row(), e.col())] += e.value();
  if (system.hasInternalForce()) {
    for (Index c = 0; c < im.kt.outerSize(); ++c)
      for (SparseMatrix::InnerIterator it(im.kt, c); it; ++it) {
        im.kt_pos.push_back(findEntry(im.col_ptr, im.row_idx, n_ + it.row(), c));
        im.ct_pos.push_back(findEntry(im.col_ptr, im.row_idx, n_ + it.row(), n_ + c));
      }
  }
  im.f.setZero(n_);
  im.g.setZero(n_);

  im.mass_factor.compute(M);
  if (im.mass_factor.info() != Eigen::Success) {
    throw SolverError(subsystem_, 0.0, -1, "mass matrix is not positive definite (a DOF without mass?)");
  }

  if (SUNContext_Create(nullptr, &im.ctx) != 0) throw std::runtime_error("SUNContext_Create failed");
  im.y = N_VNew_Serial(N, im.ctx);
  im.yp = N_VNew_Serial(N, im.ctx);
  im.atol = N_VNew_Serial(N, im.ctx);
  N_VConst(0.0, im.y);
  N_VConst(0.0, im.yp);
  double* at = N_VGetArrayPointer(im.atol);
  for (Index i = 0; i < n_; ++i) {
    at[i] = settings_.atol_displacement;
    at[n_ + i] = settings_.atol_velocity;
  }
  im.ida = IDACreate(im.ctx);
  if (!im.ida) throw std::runtime_error("IDACreate failed");
  check(IDAInit(im.ida, idaResidual, 0.0, im.y, im.yp), subsystem_, 0.0, "IDAInit");
  check(IDASetUserData(im.ida, &im), subsystem_, 0.0, "IDASetUserData");
  check(IDASVtolerances(im.ida, settings_.rtol, im.atol), subsystem_, 0.0, "IDASVtolerances");
  im.jac = SUNSparseMatrix(N, N, static_cast<sunindextype>(im.j0.size()), CSC_MAT, im.ctx);
  im.klu = SUNLinSol_KLU(im.y, im.jac, im.ctx);
  if (!im.jac || !im.klu) throw std::runtime_error("cannot create the KLU linear solver");
  check(IDASetLinearSolver(im.ida, im.klu, im.jac), subsystem_, 0.0, "IDASetLinearSolver");
  check(IDASetJacFn(im.ida, idaJacobian), subsystem_, 0.0, "IDASetJacFn");
  check(IDASetMaxStep(im.ida, settings_.max_step), subsystem_, 0.0, "IDASetMaxStep");
  check(IDASetMaxOrd(im.ida, settings_.max_order), subsystem_, 0.0, "IDASetMaxOrd");
  check(IDASetMaxNumSteps(im.ida, 100000), subsystem_, 0.0, "IDASetMaxNumSteps");
}

StructuralIntegrator::~StructuralIntegrator() = default;

Vector StructuralIntegrator::consistentAcceleration(double t, const Vector& q, const Vector& v) const {
  Impl& im = *impl_;
  Vector rhs = Vector::Zero(n_);
  system_.appliedLoad(t, q, v, rhs);
  rhs -= system_.damping() * v + system_.stiffness() * q;
  if (system_.hasInternalForce()) {
    Vector g = Vector::Zero(n_);
    system_.internalForce(t, q, v, g);
    rhs -= g;
  }
  return im.mass_factor.solve(rhs);
}

void StructuralIntegrator::reinit(double t, const Vector& q, const Vector& v, const Vector& a) {
  Impl& im = *impl_;
  if (q.size() != n_ || v.size() != n_ || a.size() != n_) throw std::invalid_argument("reinit: state size mismatch");
  if (reinits_ > 0) carried_ += segmentStatistics();
  double* y = N_VGetArrayPointer(im.y);
  double* yp = N_VGetArrayPointer(im.yp);
  std::copy(q.data(), q.data() + n_, y);
  std::copy(v.data(), v.data() + n_, y + n_);
  std::copy(v.data(), v.data() + n_, yp);
  std::copy(a.data(), a.data() + n_, yp + n_);
  check(IDAReInit(im.ida, t, im.y, im.yp), subsystem_, t, "IDAReInit");
  t_ = t;
  ++reinits_;
}

void StructuralIntegrator::advanceTo(double tout) {
  Impl& im = *impl_;
  if (reinits_ == 0) throw std::logic_error("StructuralIntegrator::advanceTo before reinit");
  if (tout <= t_) return;
  check(IDASetStopTime(im.ida, tout), subsystem_, t_, "IDASetStopTime");
  double tret = t_;
  const int flag = IDASolve(im.ida, tout, &tret, im.y, im.yp, IDA_NORMAL);
  if (flag < 0) {
    t_ = tret;
    throw SolverError(subsystem_, tret, flag, std::string("IDASolve: ") + IDAGetReturnFlagName(flag));
  }
  t_ = tout;
}

Eigen::Map<const Vector> StructuralIntegrator::displacement() const {
  return {N_VGetArrayPointer(impl_->y), n_};
}
Eigen::Map<const Vector> StructuralIntegrator::velocity() const {
  return {N_VGetArrayPointer(impl_->y) + n_, n_};
}
Eigen::Map<const Vector> StructuralIntegrator::acceleration() const {
  return {N_VGetArrayPointer(impl_->yp) + n_, n_};
}

IntegratorStatistics StructuralIntegrator::statistics() const {
  IntegratorStatistics s = carried_;
  s += segmentStatistics();
  s.reinitialisations = reinits_;
  return s;
}

IntegratorStatistics StructuralIntegrator::segmentStatistics() const {
  IntegratorStatistics s;
  if (reinits_ == 0) return s;
  long v = 0;
  void* ida = impl_->ida;
  IDAGetNumSteps(ida, &v), s.steps += v;
  IDAGetNumResEvals(ida, &v), s.residual_evaluations += v;
  IDAGetNumJacEvals(ida, &v), s.jacobian_evaluations += v;
  IDAGetNumLinSolvSetups(ida, &v), s.linear_solver_setups += v;
  IDAGetNumNonlinSolvIters(ida, &v), s.nonlinear_iterations += v;
  IDAGetNumErrTestFails(ida, &v), s.error_test_failures += v;
  IDAGetNumNonlinSolvConvFails(ida, &v), s.convergence_failures += v;
  return s;
}

}  // namespace hstsim
