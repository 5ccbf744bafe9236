#include "hstsim/core/modal.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/MatOp/SymShiftInvert.h>
#include <Spectra/SymGEigsShiftSolver.h>

namespace hstsim {

Vector Modes::frequencyHz() const { return omega / (2.0 * std::numbers::pi); }

namespace {
Modes sortAndNormalise(const Vector& lambda, const Matrix& vecs, const SparseMatrix& M, int count) {
  std::vector<Index> order(lambda.size());
  std::iota(order.begin(), order.end(), Index{0});
  std::sort(order.begin(), order.end(), [&](Index a, Index b) { return lambda(a) < lambda(b); });
  Modes m;
  m.omega.resize(count);
  m.shapes.resize(vecs.rows(), count);
  for (int i = 0; i < count; ++i) {
    const Index k = order[i];
    m.omega(i) = std::sqrt(std::max(lambda(k), 0.0));
    Vector phi = vecs.col(k);
    const double mm = phi.dot(M * phi);
    phi /= std::sqrt(mm);
    // Sign convention: largest component positive, so shapes are reproducible.
    Index imax = 0;
    phi.cwiseAbs().maxCoeff(&imax);
    if (phi(imax) < 0) phi = -phi;
    m.shapes.col(i) = phi;
  }
  return m;
}
}  // namespace

Modes lowestModes(const SparseMatrix& K, const SparseMatrix& M, int count, double sigma) {
  const Index n = K.rows();
  if (count < 1 || count > n) throw std::invalid_argument("lowestModes: count must be in [1, n]");
  if (n <= 400) {
    const Matrix kd(K), md(M);
    Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> es(kd, md);
    if (es.info() != Eigen::Success) throw std::runtime_error("dense generalised eigen-solver failed");
    return sortAndNormalise(es.eigenvalues(), es.eigenvectors(), M, count);
  }
  using Op = Spectra::SymShiftInvert<double, Eigen::Sparse, Eigen::Sparse, Eigen::Lower, Eigen::Lower,
                                     Eigen::ColMajor, Eigen::ColMajor, Index, Index>;
  using BOp = Spectra::SparseSymMatProd<double, Eigen::Lower, Eigen::ColMajor, Index>;
  Op op(K, M);
  BOp bop(M);
  const Index ncv = std::min<Index>(n, std::max<Index>(2 * count + 1, 20));
  Spectra::SymGEigsShiftSolver<Op, BOp, Spectra::GEigsMode::ShiftInvert> solver(op, bop, count, ncv, sigma);
  solver.init();
  solver.compute(Spectra::SortRule::LargestMagn, 1000, 1e-12);
  if (solver.info() != Spectra::CompInfo::Successful) {
    throw std::runtime_error("sparse eigen-solver did not converge for " + std::to_string(count) + " modes");
  }
  return sortAndNormalise(solver.eigenvalues(), solver.eigenvectors(), M, count);
}

std::pair<double, double> rayleighCoefficients(double f1, double z1, double f2, double z2) {
  const double w1 = 2 * std::numbers::pi * f1, w2 = 2 * std::numbers::pi * f2;
  if (!(w1 > 0) || !(w2 > 0) || w1 == w2) throw std::invalid_argument("Rayleigh damping needs two distinct frequencies > 0");
  // [1/(2w1) w1/2; 1/(2w2) w2/2] [α; β] = [z1; z2]
  const double det = w2 / (4 * w1) - w1 / (4 * w2);
  const double alpha = (z1 * w2 / 2 - z2 * w1 / 2) / det;
  const double beta = (z2 / (2 * w1) - z1 / (2 * w2)) / det;
  return {alpha, beta};
}

SparseMatrix rayleighDamping(const SparseMatrix& M, const SparseMatrix& K, double alpha, double beta) {
  SparseMatrix c = alpha * M + beta * K;
  c.makeCompressed();
  return c;
}

SparseMatrix modalDamping(const SparseMatrix& M, const Modes& modes, const Vector& zeta) {
  if (zeta.size() != modes.omega.size()) throw std::invalid_argument("modalDamping: one ratio per mode");
  const Matrix mphi = M * modes.shapes;
  Matrix c = mphi * (2.0 * zeta.cwiseProduct(modes.omega)).asDiagonal() * mphi.transpose();
  const double cut = 1e-14 * c.cwiseAbs().maxCoeff();
  SparseMatrix s = c.sparseView(1.0, cut);
  s.makeCompressed();
  return s;
}

}  // namespace hstsim
