#pragma once
// 3D Euler–Bernoulli frame element (12 DOF: ux uy uz rx ry rz at each node) with axial,
// torsion and bending in two planes; consistent mass (Przemieniecki, "Theory of Matrix
// Structural Analysis", ch. 5 and 11). Local axis x runs from node 1 to node 2; local z is
// the element's "vertical" bending plane, chosen from a reference up-vector.
#include <Eigen/Dense>

namespace hstsim {

struct FrameSection {
  double E = 0;            // Young's modulus, Pa
  double G = 0;            // shear modulus, Pa
  double A = 0;            // area, m^2
  double Iy = 0;           // second moment about local y (bending in the local x–z plane), m^4
  double Iz = 0;           // second moment about local z (bending in the local x–y plane), m^4
  double J = 0;            // torsion constant, m^4
  double mass_per_length = 0;        // kg/m (may include non-structural mass)
  double polar_inertia_per_length = 0;  // rotary inertia about the axis, kg·m^2/m
};

using Matrix12 = Eigen::Matrix<double, 12, 12>;
using Vector12 = Eigen::Matrix<double, 12, 1>;
using Matrix3 = Eigen::Matrix3d;

// Element matrices in local coordinates.
Matrix12 frameStiffnessLocal(const FrameSection& s, double length);
Matrix12 frameMassLocal(const FrameSection& s, double length);

// Rotation R whose rows are the local x, y, z axes in global coordinates. `up` fixes the
// local z direction (projected orthogonal to x); for a vertical element give another vector.
Matrix3 frameRotation(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, const Eigen::Vector3d& up);
// 12×12 block-diagonal transformation T (global = Tᵀ local T).
Matrix12 frameTransformation(const Matrix3& r);

// Consistent nodal load vector (local coordinates) of a point force f_local = (Fx, Fy, Fz)
// at xi = a/L in [0, 1] along the element: axial linear shape functions, bending Hermite
// cubics. Same shape functions as the stiffness, so a load on a node is exact.
Vector12 framePointLoadLocal(const Eigen::Vector3d& f_local, double xi, double length);
// The same for a point force and a point moment m_local = (Mx, My, Mz): torsion with linear
// shape functions, bending moments through the slopes of the Hermite functions.
Vector12 framePointLoadLocal(const Eigen::Vector3d& f_local, const Eigen::Vector3d& m_local, double xi, double length);
// Local displacement (ux, uy, uz) at xi interpolated from local nodal DOFs with the same
// shape functions.
Eigen::Vector3d frameDisplacementLocal(const Vector12& d_local, double xi, double length);

}  // namespace hstsim
