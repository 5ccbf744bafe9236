#include "hstsim/core/structural_integrator.hpp"

#include <algorithm>
#include <stdexcept>

#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <klu.h>
#include <sundials/sundials_linearsolver.h>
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

// The Newton systems IDA asks for have the block form
//     J = [[cj I, -I], [K + Kt, D]],   D = C + Ct + cj M,
// and are solved through the Schur complement on the displacements,
//     S x1 = b2 + D b1,   x2 = cj x1 - b1,   S = K + Kt + cj D,
// which halves the order of the sparse factorisation (S has K's pattern) — the effective
// stiffness of Newmark-type schemes. S is factorised by KLU (symbolic analysis once, numeric
// refactorisation at each IDA linear-solver setup). IDA sees this as a custom direct linear
// solver; its Jacobian callback records cj and the tangents that S is built from.
struct StructuralIntegrator::Impl {
  SUNContext ctx = nullptr;
  void* ida = nullptr;
  N_Vector y = nullptr, yp = nullptr, atol = nullptr;
  SUNMatrix dummy = nullptr;  // IDA requires a matrix object for a matrix-based solver
  SUNLinearSolver ls = nullptr;

  const SecondOrderSystem* system = nullptr;
  std::string subsystem;
  Index n = 0;
  double cj = 0;
  // S = K + Kt + cj (C + Ct) + cj² M on the union pattern; *_pos map each term's entries.
  SparseMatrix S;
  std::vector<Index> k_pos, c_pos, m_pos, kt_pos;
  mutable SparseMatrix kt, ct;
  klu_l_common common{};
  klu_l_symbolic* symbolic = nullptr;
  klu_l_numeric* numeric = nullptr;
  // Work vectors (no allocation per call).
  mutable Vector f, g, rhs;
  std::string last_error;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double, Eigen::ColMajor, Index>> mass_factor;

  ~Impl() {
    if (ida) IDAFree(&ida);
    if (ls) SUNLinSolFreeEmpty(ls);
    if (dummy) SUNMatDestroy(dummy);
    if (y) N_VDestroy(y);
    if (yp) N_VDestroy(yp);
    if (atol) N_VDestroy(atol);
    if (numeric) klu_l_free_numeric(&numeric, &common);
    if (symbolic) klu_l_free_symbolic(&symbolic, &common);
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

// IDA's Jacobian callback: the matrix itself is assembled in reduced form at setup.
int idaJacobian(sunrealtype t, sunrealtype cj, N_Vector yy, N_Vector, N_Vector, SUNMatrix, void* user, N_Vector,
                N_Vector, N_Vector) {
  auto& im = *static_cast<StructuralIntegrator::Impl*>(user);
  im.cj = cj;
  if (im.system->hasInternalForce()) {
    const double* y = N_VGetArrayPointer(yy);
    Eigen::Map<const Vector> q(y, im.n), v(y + im.n, im.n);
    std::fill(im.kt.valuePtr(), im.kt.valuePtr() + im.kt.nonZeros(), 0.0);
    std::fill(im.ct.valuePtr(), im.ct.valuePtr() + im.ct.nonZeros(), 0.0);
    im.system->internalTangent(t, q, v, im.kt, im.ct);
  }
  return 0;
}

int schurSetup(SUNLinearSolver ls, SUNMatrix) {
  auto& im = *static_cast<StructuralIntegrator::Impl*>(ls->content);
  const SecondOrderSystem& s = *im.system;
  double* sv = im.S.valuePtr();
  std::fill(sv, sv + im.S.nonZeros(), 0.0);
  const double cj = im.cj, cj2 = cj * cj;
  const double* kv = s.stiffness().valuePtr();
  const double* cv = s.damping().valuePtr();
  const double* mv = s.mass().valuePtr();
  for (std::size_t k = 0; k < im.k_pos.size(); ++k) sv[im.k_pos[k]] += kv[k];
  for (std::size_t k = 0; k < im.c_pos.size(); ++k) sv[im.c_pos[k]] += cj * cv[k];
  for (std::size_t k = 0; k < im.m_pos.size(); ++k) sv[im.m_pos[k]] += cj2 * mv[k];
  for (std::size_t k = 0; k < im.kt_pos.size(); ++k) sv[im.kt_pos[k]] += im.kt.valuePtr()[k] + cj * im.ct.valuePtr()[k];
  Index* ap = im.S.outerIndexPtr();
  Index* ai = im.S.innerIndexPtr();
  if (!im.numeric) {
    im.numeric = klu_l_factor(ap, ai, sv, im.symbolic, &im.common);
    return im.numeric ? SUNLS_SUCCESS : SUNLS_LUFACT_FAIL;
  }
  // Numeric refactorisation keeps the pivot order; if cj moved far enough to make it poor,
  // factorise again with fresh pivoting (SUNDIALS' own KLU wrapper does the same).
  if (!klu_l_refactor(ap, ai, sv, im.symbolic, im.numeric, &im.common)) return SUNLS_LUFACT_FAIL;
  klu_l_rcond(im.symbolic, im.numeric, &im.common);
  if (im.common.rcond < 1e-12) {
    klu_l_free_numeric(&im.numeric, &im.common);
    im.numeric = klu_l_factor(ap, ai, sv, im.symbolic, &im.common);
    if (!im.numeric) return SUNLS_LUFACT_FAIL;
  }
  return SUNLS_SUCCESS;
}

int schurSolve(SUNLinearSolver ls, SUNMatrix, N_Vector xv, N_Vector bv, sunrealtype) {
  auto& im = *static_cast<StructuralIntegrator::Impl*>(ls->content);
  const SecondOrderSystem& s = *im.system;
  const Index n = im.n;
  Eigen::Map<const Vector> b1(N_VGetArrayPointer(bv), n), b2(N_VGetArrayPointer(bv) + n, n);
  Eigen::Map<Vector> x1(N_VGetArrayPointer(xv), n), x2(N_VGetArrayPointer(xv) + n, n);
  // x and b may be the same vector: form the right-hand side before writing x.
  im.rhs.noalias() = s.damping() * b1;
  im.rhs.noalias() += im.cj * (s.mass() * b1);
  if (s.hasInternalForce()) im.rhs.noalias() += im.ct * b1;
  im.rhs += b2;
  im.g = b1;
  if (!klu_l_solve(im.symbolic, im.numeric, n, 1, im.rhs.data(), &im.common)) return SUNLS_PACKAGE_FAIL_REC;
  x1 = im.rhs;
  x2 = im.cj * im.rhs - im.g;
  return SUNLS_SUCCESS;
}

// SUNDIALS' messages go into the SolverError instead of straight to stderr.
void idaErrorHandler(int, const char*, const char* function, char* msg, void* user) {
  auto& im = *static_cast<StructuralIntegrator::Impl*>(user);
  im.last_error = std::string(function) + ": " + msg;
}

void check(int flag, const std::string& subsystem, double t, const char* call) {
  if (flag < 0) {
    throw SolverError(subsystem, t, flag, std::string(call) + " failed: " + IDAGetReturnFlagName(flag));
  }
}

// Positions of A's entries (in A's CSC order) inside the values of S (A's pattern ⊆ S's).
std::vector<Index> positionsIn(const SparseMatrix& S, const SparseMatrix& A) {
  std::vector<Index> pos;
  pos.reserve(A.nonZeros());
  const Index* sp = S.outerIndexPtr();
  const Index* si = S.innerIndexPtr();
  for (Index c = 0; c < A.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(A, c); it; ++it) {
      const Index* b = si + sp[c];
      const Index* e = si + sp[c + 1];
      const Index* f = std::lower_bound(b, e, it.row());
      if (f == e || *f != it.row()) throw std::logic_error("effective stiffness pattern misses an entry");
      pos.push_back(static_cast<Index>(f - si));
    }
  return pos;
}

}  // namespace

StructuralIntegrator::StructuralIntegrator(std::string subsystem, const SecondOrderSystem& system,
                                           const IntegratorSettings& settings)
    : subsystem_(std::move(subsystem)), system_(system), settings_(settings), n_(system.mass().rows()),
      impl_(std::make_unique<Impl>()) {
  Impl& im = *impl_;
  im.system = &system_;
  im.subsystem = subsystem_;
  im.n = n_;
  const SparseMatrix& M = system.mass();
  const SparseMatrix& C = system.damping();
  const SparseMatrix& K = system.stiffness();
  if (M.rows() != n_ || M.cols() != n_ || C.rows() != n_ || K.rows() != n_ || C.cols() != n_ || K.cols() != n_) {
    throw std::invalid_argument("structural matrices of '" + subsystem_ + "' differ in size");
  }
  if (!M.isCompressed() || !C.isCompressed() || !K.isCompressed()) {
    throw std::invalid_argument("structural matrices of '" + subsystem_ + "' must be compressed");
  }
  if (system.hasInternalForce()) {
    im.kt = system.tangentPattern();
    im.kt.makeCompressed();
    im.ct = im.kt;
  }

  // Union pattern of the effective stiffness S, built once.
  std::vector<Triplet> pattern;
  for (const SparseMatrix* A : {&K, &C, &M, static_cast<const SparseMatrix*>(&im.kt)})
    for (Index c = 0; c < A->outerSize(); ++c)
      for (SparseMatrix::InnerIterator it(*A, c); it; ++it) pattern.emplace_back(it.row(), c, 1.0);
  im.S.resize(n_, n_);
  im.S.setFromTriplets(pattern.begin(), pattern.end());
  im.S.makeCompressed();
  im.k_pos = positionsIn(im.S, K);
  im.c_pos = positionsIn(im.S, C);
  im.m_pos = positionsIn(im.S, M);
  if (system.hasInternalForce()) im.kt_pos = positionsIn(im.S, im.kt);
  im.f.setZero(n_);
  im.g.setZero(n_);
  im.rhs.setZero(n_);

  klu_l_defaults(&im.common);
  im.symbolic = klu_l_analyze(n_, im.S.outerIndexPtr(), im.S.innerIndexPtr(), &im.common);
  if (!im.symbolic) throw SolverError(subsystem_, 0.0, im.common.status, "KLU symbolic analysis failed");

  im.mass_factor.compute(M);
  if (im.mass_factor.info() != Eigen::Success) {
    throw SolverError(subsystem_, 0.0, -1, "mass matrix is not positive definite (a DOF without mass?)");
  }

  const Index N = 2 * n_;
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

  im.dummy = SUNSparseMatrix(N, N, 1, CSC_MAT, im.ctx);
  im.ls = SUNLinSolNewEmpty(im.ctx);
  if (!im.dummy || !im.ls) throw std::runtime_error("cannot create the linear solver");
  im.ls->content = &im;
  im.ls->ops->gettype = [](SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; };
  im.ls->ops->getid = [](SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; };
  im.ls->ops->initialize = [](SUNLinearSolver) { return SUNLS_SUCCESS; };
  im.ls->ops->setup = schurSetup;
  im.ls->ops->solve = schurSolve;
  check(IDASetLinearSolver(im.ida, im.ls, im.dummy), subsystem_, 0.0, "IDASetLinearSolver");
  check(IDASetJacFn(im.ida, idaJacobian), subsystem_, 0.0, "IDASetJacFn");
  check(IDASetMaxStep(im.ida, settings_.max_step), subsystem_, 0.0, "IDASetMaxStep");
  check(IDASetMaxOrd(im.ida, settings_.max_order), subsystem_, 0.0, "IDASetMaxOrd");
  check(IDASetErrHandlerFn(im.ida, idaErrorHandler, &im), subsystem_, 0.0, "IDASetErrHandlerFn");
  // Refactorise only when cj has moved by more than this fraction; in between, Newton runs
  // with the previous matrix (IDA rescales the correction by 2/(1 + cj/cj_old)).
  check(IDASetDeltaCjLSetup(im.ida, settings_.refactor_cj_change), subsystem_, 0.0, "IDASetDeltaCjLSetup");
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
  // Step budget of this call: 20 times what the maximum step needs, plus room for a few
  // discontinuities. Far more steps mean the solution has blown up, not a hard problem.
  const double budget = 2000.0 + 20.0 * (tout - t_) / settings_.max_step;
  check(IDASetMaxNumSteps(im.ida, static_cast<long>(std::min(budget, 1e9))), subsystem_, t_, "IDASetMaxNumSteps");
  double tret = t_;
  const int flag = IDASolve(im.ida, tout, &tret, im.y, im.yp, IDA_NORMAL);
  if (flag < 0) {
    t_ = tret;
    throw SolverError(subsystem_, tret, flag,
                      std::string(IDAGetReturnFlagName(flag)) + (im.last_error.empty() ? "" : " — " + im.last_error));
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
