// Shape-finding of the catenary (the initial configuration): the unstressed dropper lengths and
// the support preloads for which the dead-load equilibrium is the design geometry.
//
// 1. The contact wire alone, under gravity (its own weight, contact-side clamps, half the
//    dropper masses, the steady-arm mass), held at its design heights at every dropper
//    (support height − pre-sag) and at every steady arm (support height). The constraint
//    reactions are the dropper forces and the steady-arm preloads.
// 2. The messenger (with the stitch wires hung from it), under gravity plus the dropper
//    forces pulling it down, held at its design height at every messenger support. The reactions are the support preloads.
// 3. Dropper length L = h_ref + uz_mw − uz_cw at the shape-found state, and the
//    unstressed length L0 = L − F/k.
// The wires are linear (tensioned beams), so both steps are single linear solves, and the
// full nonlinear static solve from this state reproduces it (tests check that to < 1 mm).
#include <cstdio>
#include <string>

#include "hstsim/core/error.hpp"
#include "subsystems/catenary/catenary_fe.hpp"

namespace hstsim::catenary {

namespace {

// Solves K q = f over the DOFs flagged in `active`, with q prescribed on some of them; the
// result is zero outside `active`. `reaction` receives K q − f (the force the constraints
// exert on the structure) on every DOF.
Vector solvePrescribed(const SparseMatrix& K, const Vector& f, const std::vector<char>& active,
                       const std::vector<std::pair<Index, double>>& prescribed, Vector& reaction) {
  const Index n = K.rows();
  std::vector<char> pre(static_cast<std::size_t>(n), 0);
  Vector q = Vector::Zero(n);
  for (const auto& [i, value] : prescribed) {
    pre[static_cast<std::size_t>(i)] = 1;
    q(i) = value;
  }
  std::vector<Index> map(static_cast<std::size_t>(n), -1);
  Index nf = 0;
  for (Index i = 0; i < n; ++i)
    if (active[static_cast<std::size_t>(i)] && !pre[static_cast<std::size_t>(i)]) map[static_cast<std::size_t>(i)] = nf++;
  TripletAssembler a(nf);
  Vector rhs(nf);
  for (Index i = 0; i < n; ++i)
    if (map[static_cast<std::size_t>(i)] >= 0) rhs(map[static_cast<std::size_t>(i)]) = f(i);
  for (Index j = 0; j < K.outerSize(); ++j) {
    for (SparseMatrix::InnerIterator it(K, j); it; ++it) {
      const Index i = it.row();
      const Index mi = map[static_cast<std::size_t>(i)];
      if (mi < 0) continue;
      const Index mj = map[static_cast<std::size_t>(j)];
      if (mj >= 0) a.add(mi, mj, it.value());
      else if (pre[static_cast<std::size_t>(j)]) rhs(mi) -= it.value() * q(j);
    }
  }
  Eigen::SimplicialLDLT<SparseMatrix> ldlt(a.build());
  if (ldlt.info() != Eigen::Success) throw SolverError("catenary", 0.0, 0, "shape-finding: singular wire stiffness");
  const Vector qf = ldlt.solve(rhs);
  for (Index i = 0; i < n; ++i)
    if (map[static_cast<std::size_t>(i)] >= 0) q(i) = qf(map[static_cast<std::size_t>(i)]);
  reaction = K * q - f;
  return q;
}

}  // namespace

void CatenaryFe::shapeFinding() {
  const CatenaryConfig& c = config_;
  const std::size_t nn = node_x_.size();
  // Subproblems: the contact wire; the messenger with the stitch wires hung from it.
  std::vector<char> active[2];
  for (int w = 0; w < 2; ++w) active[w].assign(static_cast<std::size_t>(ndof_), 0);
  for (int w = 0; w < kWires; ++w) {
    const int set = w == kContactWire ? 0 : 1;
    for (std::size_t n = 0; n < nn; ++n)
      for (int d = 0; d < kNodeDofs; ++d)
        if (dof(w, n, d) >= 0) active[set][static_cast<std::size_t>(dof(w, n, d))] = 1;
  }

  // 1. Contact wire at its design heights.
  std::vector<std::pair<Index, double>> pre;
  for (const Dropper& d : droppers_) pre.emplace_back(d.cw_uz, d.design_height - node_zc0_[d.node]);
  for (const Support& s : supports_)
    if (s.arm) pre.emplace_back(s.cw_uz, 0.0);
  Vector r1;
  const Vector q1 = solvePrescribed(K_, f_gravity_, active[kContactWire], pre, r1);

  // 2. Messenger under gravity and the dropper forces.
  Vector f2 = f_gravity_;
  for (std::size_t i = 0; i < droppers_.size(); ++i) {
    Dropper& d = droppers_[i];
    d.F_design = r1(d.cw_uz);
    if (d.F_design < -1e-9) {
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "catenary.spans: the dropper at x = %.3f m would be in compression (%.1f N) in the design state; check presag",
                    d.x, d.F_design);
      throw InputError(buf);
    }
    d.F_design = std::max(0.0, d.F_design);
    f2(d.mw_uz) -= d.F_design;
  }
  pre.clear();
  for (const Support& s : supports_)
    if (s.arm) pre.emplace_back(s.mw_uz, 0.0);
  Vector r2;
  const Vector q2 = solvePrescribed(K_, f2, active[kMessenger], pre, r2);
  q_shape_ = q1 + q2;

  // 3. Dropper lengths and unstressed lengths; support preloads.
  for (Dropper& d : droppers_) {
    d.L_design = d.h_ref + q_shape_(d.mw_uz) - q_shape_(d.cw_uz);
    if (!(d.L_design > 0)) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "catenary.system_height: the dropper at x = %.3f m would have length %.3f m", d.x, d.L_design);
      throw InputError(buf);
    }
    d.k = c.droppers.axial_stiffness > 0 ? c.droppers.axial_stiffness / d.L_design : c.droppers.stiffness;
    d.L0 = d.L_design - d.F_design / d.k;
  }
  f_dead_ = f_gravity_;
  for (Support& s : supports_) {
    if (!s.arm) continue;
    s.arm_preload = r1(s.cw_uz);
    s.mw_preload = r2(s.mw_uz);
    f_dead_(s.cw_uz) += s.arm_preload;
    f_dead_(s.mw_uz) += s.mw_preload;
  }
}

}  // namespace hstsim::catenary
