#include <gtest/gtest.h>

#include <cmath>

#include "hstsim/core/frame_element.hpp"

using namespace hstsim;

namespace {
FrameSection section() {
  return {2.1e11, 8.1e10, 7.7e-3, 3.2e-5, 5.2e-6, 2.1e-6, 60.6, 0.01};
}

// Nodal displacements of a rigid-body motion (translation t, small rotation w about the
// origin) of an element from (0,0,0) to (L,0,0), local DOFs.
Vector12 rigidMotion(const Eigen::Vector3d& t, const Eigen::Vector3d& w, double L) {
  Vector12 d;
  const Eigen::Vector3d p2(L, 0, 0);
  d.segment<3>(0) = t;
  d.segment<3>(3) = w;
  d.segment<3>(6) = t + w.cross(p2);
  d.segment<3>(9) = w;
  return d;
}
}  // namespace

TEST(FrameElement, StiffnessAndMassAreSymmetricAndPositive) {
  const double L = 2.0;
  const Matrix12 k = frameStiffnessLocal(section(), L);
  const Matrix12 m = frameMassLocal(section(), L);
  EXPECT_LT((k - k.transpose()).norm(), 1e-12 * k.norm());
  EXPECT_LT((m - m.transpose()).norm(), 1e-12 * m.norm());
  // Mass: positive definite. Stiffness: positive semi-definite with exactly 6 zero
  // eigenvalues (rigid-body modes of a free element).
  Eigen::SelfAdjointEigenSolver<Matrix12> em(m), ek(k);
  EXPECT_GT(em.eigenvalues().minCoeff(), 0.0);
  int zeros = 0;
  for (int i = 0; i < 12; ++i)
    if (std::abs(ek.eigenvalues()(i)) < 1e-9 * ek.eigenvalues().maxCoeff()) ++zeros;
  EXPECT_EQ(zeros, 6);
}

TEST(FrameElement, RigidBodyMotionsCarryNoForce) {
  const double L = 3.0;
  const Matrix12 k = frameStiffnessLocal(section(), L);
  for (int i = 0; i < 3; ++i) {
    Eigen::Vector3d t = Eigen::Vector3d::Zero(), w = Eigen::Vector3d::Zero();
    t(i) = 1e-3;
    EXPECT_LT((k * rigidMotion(t, w, L)).norm(), 1e-6) << "translation " << i;
    t.setZero();
    w(i) = 1e-3;
    EXPECT_LT((k * rigidMotion(t, w, L)).norm(), 1e-6) << "rotation " << i;
  }
}

TEST(FrameElement, KnownStiffnessAndMassValues) {
  const FrameSection s = section();
  const double L = 2.0;
  const Matrix12 k = frameStiffnessLocal(s, L);
  EXPECT_DOUBLE_EQ(k(0, 0), s.E * s.A / L);
  EXPECT_DOUBLE_EQ(k(3, 3), s.G * s.J / L);
  EXPECT_DOUBLE_EQ(k(1, 1), 12 * s.E * s.Iz / (L * L * L));
  EXPECT_DOUBLE_EQ(k(2, 2), 12 * s.E * s.Iy / (L * L * L));
  EXPECT_DOUBLE_EQ(k(4, 4), 4 * s.E * s.Iy / L);
  // Translational mass sums to the element mass in each direction (Σ over one direction's
  // translational DOFs of uᵀ M u with u = unit translation).
  const Matrix12 m = frameMassLocal(s, L);
  for (int dir = 0; dir < 3; ++dir) {
    Vector12 u = rigidMotion(Eigen::Vector3d::Unit(dir), Eigen::Vector3d::Zero(), L);
    EXPECT_NEAR(u.dot(m * u), s.mass_per_length * L, 1e-12 * s.mass_per_length * L);
  }
}

TEST(FrameElement, CantileverTipDeflectionIsExact) {
  // Cubic Hermite elements reproduce PL³/(3EI) exactly for a tip load (an independent closed form).
  const FrameSection s = section();
  const double L = 4.0;
  const Matrix12 k = frameStiffnessLocal(s, L);
  // Node 1 clamped: solve the 6x6 block of node 2 with Fz = -P.
  const Eigen::Matrix<double, 6, 6> k22 = k.block<6, 6>(6, 6);
  Eigen::Matrix<double, 6, 1> f = Eigen::Matrix<double, 6, 1>::Zero();
  const double P = 1e4;
  f(2) = -P;
  f(1) = P;
  const Eigen::Matrix<double, 6, 1> d = k22.ldlt().solve(f);
  EXPECT_NEAR(d(2), -P * L * L * L / (3 * s.E * s.Iy), 1e-12);
  EXPECT_NEAR(d(1), P * L * L * L / (3 * s.E * s.Iz), 1e-10);
  EXPECT_NEAR(d(4), P * L * L / (2 * s.E * s.Iy), 1e-12);  // ry = -duz/dx > 0 for a downward tip
}

TEST(FrameElement, PointLoadVectorIsWorkConsistent) {
  // The nodal load vector does the same work as the point force on any nodal displacement
  // interpolated with the element's shape functions: fᵀd = F·u(xi).
  const double L = 2.5;
  const Eigen::Vector3d F(1.0, -2.0, 3.0), Mo(0.5, -0.7, 0.9);
  Vector12 d = Vector12::Random();
  for (double xi : {0.0, 0.2, 0.5, 0.9, 1.0}) {
    const Vector12 f = framePointLoadLocal(F, xi, L);
    EXPECT_NEAR(f.dot(d), F.dot(frameDisplacementLocal(d, xi, L)), 1e-12);
    // Moments: compare against a finite difference of the displacement field.
    const Vector12 fm = framePointLoadLocal(Eigen::Vector3d::Zero(), Mo, xi, L);
    const double h = 1e-7;  // one-sided at the ends: truncation O(h·L·|u"|) ≈ 1e-7 < the 1e-6 tolerance
    const double x0 = std::clamp(xi - h, 0.0, 1.0), x1 = std::clamp(xi + h, 0.0, 1.0);
    const Eigen::Vector3d du = (frameDisplacementLocal(d, x1, L) - frameDisplacementLocal(d, x0, L)) / ((x1 - x0) * L);
    const double rx = (1 - xi) * d(3) + xi * d(9);
    const double work = Mo.x() * rx + Mo.y() * (-du.z()) + Mo.z() * du.y();
    EXPECT_NEAR(fm.dot(d), work, 1e-6);
  }
}

TEST(FrameElement, TransformationMapsAxes) {
  const Matrix3 r = frameRotation({0, 0, 0}, {0, 0, 5}, Eigen::Vector3d::UnitX());
  EXPECT_TRUE(r.row(0).isApprox(Eigen::RowVector3d(0, 0, 1)));
  EXPECT_TRUE(r.row(2).isApprox(Eigen::RowVector3d(1, 0, 0)));
  EXPECT_NEAR((r * r.transpose() - Matrix3::Identity()).norm(), 0.0, 1e-14);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-14);
  EXPECT_THROW(frameRotation({0, 0, 0}, {0, 0, 1}, Eigen::Vector3d::UnitZ()), std::invalid_argument);
}
