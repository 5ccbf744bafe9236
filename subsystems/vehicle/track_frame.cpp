#include "subsystems/vehicle/track_frame.hpp"

#include <cmath>

#include "subsystems/vehicle/car_model.hpp"

namespace hstsim::vehicle {
namespace {

// A = Rz(ψ) Ry(−γ) Rx(α): heading ψ, grade angle γ (nose up), roll α about x (α = −φ for the cant).
Mat3 frameRotation(double psi, double gamma, double phi) {
  const double cz = std::cos(psi), sz = std::sin(psi), cy = std::cos(-gamma), sy = std::sin(-gamma), cx = std::cos(phi), sx = std::sin(phi);
  const Mat3 Rz{{{cz, -sz, 0}, {sz, cz, 0}, {0, 0, 1}}};
  const Mat3 Ry{{{cy, 0, sy}, {0, 1, 0}, {-sy, 0, cy}}};
  const Mat3 Rx{{{1, 0, 0}, {0, cx, -sx}, {0, sx, cx}}};
  auto mul = [](const Mat3& a, const Mat3& b) {
    Mat3 c{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) c[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
    return c;
  };
  return mul(mul(Rz, Ry), Rx);
}

Vec3 transposeTimes(const Mat3& A, const Vec3& v) {
  return {A[0][0] * v[0] + A[1][0] * v[1] + A[2][0] * v[2], A[0][1] * v[0] + A[1][1] * v[1] + A[2][1] * v[2],
          A[0][2] * v[0] + A[1][2] * v[1] + A[2][2] * v[2]};
}

}  // namespace

TrackFrame trackFrame(const line::AlignmentPoint& G, double V, double dV) {
  TrackFrame F;
  F.geometry = G;
  const double phi = G.cant_angle, sphi = std::sin(phi), cphi = std::cos(phi), gamma = std::atan(G.grade);
  // The cant rolls the track plane towards the curve centre: for a left-hand curve (φ > 0) the
  // left rail is the lower one, a rotation −φ about x (+x rotation lifts the left side).
  F.omega = {-V * G.cant_angle_rate, -V * (G.curvature * sphi + G.vertical_curvature), V * G.curvature * cphi};
  // ω_f ∝ V: a changing speed adds dV/V · ω_f to its rate.
  F.domega = {0.0, 0.0, V * V * G.curvature_rate * cphi};
  if (V > 0)
    for (int k = 0; k < 3; ++k) F.domega[k] += dV / V * F.omega[k];
  F.a0 = {dV, V * V * (G.curvature * cphi - G.vertical_curvature * sphi), V * V * (G.curvature * sphi + G.vertical_curvature * cphi)};
  F.rotation = frameRotation(G.heading, gamma, -phi);
  const Mat3& A = F.rotation;
  F.g = {-kGravity * A[2][0], -kGravity * A[2][1], -kGravity * A[2][2]};
  return F;
}

FramePlacement placeRelative(const TrackFrame& ref, const TrackFrame& frame, double nominal_dx, double V) {
  const Mat3 &Ac = ref.rotation, &A = frame.rotation;
  const auto &Gc = ref.geometry, &G = frame.geometry;
  FramePlacement p;
  const Vec3 offset = transposeTimes(Ac, {G.x - Gc.x, G.y - Gc.y, G.elevation - Gc.elevation});
  p.e = sub(offset, {nominal_dx, 0.0, 0.0});
  // ΔA = Acᵀ A: its skew part is the small relative rotation, its first column the relative tangent.
  Mat3 dA{};
  for (int r = 0; r < 3; ++r)
    for (int col = 0; col < 3; ++col) dA[r][col] = Ac[0][r] * A[0][col] + Ac[1][r] * A[1][col] + Ac[2][r] * A[2][col];
  p.dtheta = {0.5 * (dA[2][1] - dA[1][2]), 0.5 * (dA[0][2] - dA[2][0]), 0.5 * (dA[1][0] - dA[0][1])};
  p.ddtheta = sub(frame.omega, ref.omega);
  p.de = sub(scale(V, Vec3{dA[0][0] - 1.0, dA[1][0], dA[2][0]}), cross(ref.omega, offset));
  return p;
}

}  // namespace hstsim::vehicle
