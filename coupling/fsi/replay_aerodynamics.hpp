#pragma once
// Fluid sides that need no CFD (aerodynamics.md §10):
//  - ReplayAerodynamics: force histories from a file (exported from a CFD run, a wind-tunnel
//    test, or generated), one-way: the loads do not depend on the body's motion (valid while
//    the motion does not feed back, §9 — the air in a car weighs ≈ 0.7 % of it). Linear
//    interpolation in time to the exchange instants: a history sampled at the exchange instants
//    themselves is reproduced exactly (at a sample time the sample is returned as it is).
//  - ReducedOrderAerodynamics: per vertex and load component j, a first-order admittance filter
//    on the quasi-steady load with aerodynamic damping and stiffness from the body's motion,
//        τ ḟ_j + f_j = F_j(t) − c_j u̇_j − k_j u_j,
//    F(t) the quasi-steady (replayed or constant) load, u, u̇ the vertex motion; integrated
//    exactly over each window for g = F − c u̇ − k u linear between the window's ends (L-stable;
//    τ = 0 gives the quasi-steady load f = g). The motion dependence is what gives implicit
//    iterations something to converge on.
#include <string>
#include <vector>

#include "coupling/fsi/aerodynamic_solver.hpp"

namespace hstsim::coupling::fsi {

// Load histories: times (strictly increasing, s) and per time the kLoadSize loads of every
// vertex (row-major: loads[(i * vertices + v) * 6 + j]), track frame about the reference point.
struct ForceHistory {
  std::vector<double> time;
  std::vector<double> loads;
  Index vertices = 0;
  std::string source;  // the file, for messages

  // Interpolated loads of all vertices at t into out (size 6·vertices). Throws SolverError when
  // t lies outside [time.front(), time.back()] (the application checks the range first, with the
  // file's position).
  void at(double t, Vector& out) const;
};

class ReplayAerodynamics final : public AerodynamicSolver {
 public:
  explicit ReplayAerodynamics(ForceHistory history);
  Index vertexCount() const override { return history_.vertices; }
  void initialize(double t0, const Vector& motion, Vector& loads) override;
  void advance(double t, double dt, const Vector& motion_start, const Vector& motion_end, Vector& loads) override;
  // Stateless: the loads are a function of time only.
  void saveState(StateArchive&, const std::string&) const override {}
  void loadState(const StateArchive&, const std::string&) override {}

 private:
  ForceHistory history_;
};

struct ReducedOrderParameters {
  double time_constant = 0.0;            // s, τ of the admittance filter (0: quasi-steady)
  std::array<double, 6> damping{};       // c_j: N·s/m (forces), N·m·s/rad (moments)
  std::array<double, 6> stiffness{};     // k_j: N/m, N·m/rad
};

class ReducedOrderAerodynamics final : public AerodynamicSolver {
 public:
  // forcing: the quasi-steady load history F(t) (e.g. a replay file); its vertex count is the
  // model's.
  ReducedOrderAerodynamics(ForceHistory forcing, const ReducedOrderParameters& p);
  Index vertexCount() const override { return forcing_.vertices; }
  void initialize(double t0, const Vector& motion, Vector& loads) override;
  void advance(double t, double dt, const Vector& motion_start, const Vector& motion_end, Vector& loads) override;
  void saveState(StateArchive& archive, const std::string& prefix) const override;
  void loadState(const StateArchive& archive, const std::string& prefix) override;

 private:
  // g = F(t) − c u̇ − k u into out.
  void target(double t, const Vector& motion, Vector& out) const;
  ForceHistory forcing_;
  ReducedOrderParameters p_;
  double t_ = 0;
  Vector f_, g0_, g1_;
};

}  // namespace hstsim::coupling::fsi
