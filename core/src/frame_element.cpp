#include "hstsim/core/frame_element.hpp"

#include <cmath>
#include <stdexcept>

namespace hstsim {

namespace {
// Local DOF order per node: ux uy uz rx ry rz. Bending in x–y uses (uy, rz) = (1, 5, 7, 11);
// bending in x–z uses (uz, ry) = (2, 4, 8, 10) where ry = -duz/dx flips the coupling signs.
constexpr int kBendY[4] = {1, 5, 7, 11};
constexpr int kBendZ[4] = {2, 4, 8, 10};

void addBending(Matrix12& k, const int (&dof)[4], const Eigen::Matrix4d& block) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) k(dof[i], dof[j]) += block(i, j);
}

void addBar(Matrix12& k, int a, int b, double diag, double off) {
  k(a, a) += diag;
  k(b, b) += diag;
  k(a, b) += off;
  k(b, a) += off;
}

// Rotation sign of the x–z plane: ry = -duz/dx, so every term pairing a translation with a
// rotation changes sign relative to the x–y plane.
Eigen::Matrix4d flipXZ(const Eigen::Matrix4d& m) {
  Eigen::Vector4d s(1.0, -1.0, 1.0, -1.0);
  return s.asDiagonal() * m * s.asDiagonal();
}
}  // namespace

Matrix12 frameStiffnessLocal(const FrameSection& s, double L) {
  if (!(L > 0)) throw std::invalid_argument("frame element length must be > 0");
  Matrix12 k = Matrix12::Zero();
  addBar(k, 0, 6, s.E * s.A / L, -s.E * s.A / L);
  addBar(k, 3, 9, s.G * s.J / L, -s.G * s.J / L);
  Eigen::Matrix4d b;
  b << 12, 6 * L, -12, 6 * L,
       6 * L, 4 * L * L, -6 * L, 2 * L * L,
       -12, -6 * L, 12, -6 * L,
       6 * L, 2 * L * L, -6 * L, 4 * L * L;
  const double l3 = L * L * L;
  addBending(k, kBendY, b * (s.E * s.Iz / l3));
  addBending(k, kBendZ, flipXZ(b) * (s.E * s.Iy / l3));
  return k;
}

Matrix12 frameMassLocal(const FrameSection& s, double L) {
  if (!(L > 0)) throw std::invalid_argument("frame element length must be > 0");
  Matrix12 m = Matrix12::Zero();
  const double mL = s.mass_per_length * L;
  addBar(m, 0, 6, mL / 3.0, mL / 6.0);
  const double jL = s.polar_inertia_per_length * L;
  addBar(m, 3, 9, jL / 3.0, jL / 6.0);
  Eigen::Matrix4d b;
  b << 156, 22 * L, 54, -13 * L,
       22 * L, 4 * L * L, 13 * L, -3 * L * L,
       54, 13 * L, 156, -22 * L,
       -13 * L, -3 * L * L, -22 * L, 4 * L * L;
  b *= mL / 420.0;
  addBending(m, kBendY, b);
  addBending(m, kBendZ, flipXZ(b));
  return m;
}

Matrix3 frameRotation(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, const Eigen::Vector3d& up) {
  Eigen::Vector3d ex = p2 - p1;
  const double len = ex.norm();
  if (!(len > 0)) throw std::invalid_argument("frame element has coincident nodes");
  ex /= len;
  Eigen::Vector3d ez = up - up.dot(ex) * ex;
  if (ez.norm() < 1e-9 * up.norm()) throw std::invalid_argument("frame element up-vector is parallel to its axis");
  ez.normalize();
  const Eigen::Vector3d ey = ez.cross(ex);
  Matrix3 r;
  r.row(0) = ex.transpose();
  r.row(1) = ey.transpose();
  r.row(2) = ez.transpose();
  return r;
}

Matrix12 frameTransformation(const Matrix3& r) {
  Matrix12 t = Matrix12::Zero();
  for (int b = 0; b < 4; ++b) t.block<3, 3>(3 * b, 3 * b) = r;
  return t;
}

namespace {
struct Hermite {
  double n1, n2, n3, n4;  // n2, n4 include the length factor
};
Hermite hermite(double xi, double L) {
  const double x2 = xi * xi, x3 = x2 * xi;
  return {1 - 3 * x2 + 2 * x3, L * (xi - 2 * x2 + x3), 3 * x2 - 2 * x3, L * (x3 - x2)};
}
}  // namespace

Vector12 framePointLoadLocal(const Eigen::Vector3d& f, double xi, double L) {
  const Hermite h = hermite(xi, L);
  Vector12 r = Vector12::Zero();
  r(0) = (1 - xi) * f.x();
  r(6) = xi * f.x();
  r(1) = h.n1 * f.y();
  r(5) = h.n2 * f.y();
  r(7) = h.n3 * f.y();
  r(11) = h.n4 * f.y();
  r(2) = h.n1 * f.z();
  r(4) = -h.n2 * f.z();
  r(8) = h.n3 * f.z();
  r(10) = -h.n4 * f.z();
  return r;
}

Vector12 framePointLoadLocal(const Eigen::Vector3d& f, const Eigen::Vector3d& m, double xi, double L) {
  Vector12 r = framePointLoadLocal(f, xi, L);
  // Slopes dN/dx of the Hermite functions; a moment does work on the rotation it meets:
  // Mz on rz = duy/dx, My on ry = -duz/dx.
  const double d1 = (-6 * xi + 6 * xi * xi) / L, d2 = 1 - 4 * xi + 3 * xi * xi;
  const double d3 = (6 * xi - 6 * xi * xi) / L, d4 = 3 * xi * xi - 2 * xi;
  r(3) += (1 - xi) * m.x();
  r(9) += xi * m.x();
  r(1) += d1 * m.z();
  r(5) += d2 * m.z();
  r(7) += d3 * m.z();
  r(11) += d4 * m.z();
  r(2) -= d1 * m.y();
  r(4) += d2 * m.y();
  r(8) -= d3 * m.y();
  r(10) += d4 * m.y();
  return r;
}

Eigen::Vector3d frameDisplacementLocal(const Vector12& d, double xi, double L) {
  const Hermite h = hermite(xi, L);
  return {(1 - xi) * d(0) + xi * d(6),
          h.n1 * d(1) + h.n2 * d(5) + h.n3 * d(7) + h.n4 * d(11),
          h.n1 * d(2) - h.n2 * d(4) + h.n3 * d(8) - h.n4 * d(10)};
}

}  // namespace hstsim
