#include "subsystems/bridge/viaduct.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <Eigen/SparseLU>

#include "hstsim/core/error.hpp"

namespace hstsim::bridge {

namespace {

struct Node {
  Eigen::Vector3d p;
  bool fixed[6] = {false, false, false, false, false, false};
  Index dof[6] = {-1, -1, -1, -1, -1, -1};
  Index ground[6] = {-1, -1, -1, -1, -1, -1};  // ground-DOF index of a fixed uy / uz
  std::int64_t key = 0;                         // identity independent of the span window (× 6 + dof)
};

constexpr int kUx = 0, kUy = 1, kUz = 2, kRx = 3, kRz = 5;

void addSpring(TripletAssembler& a, Index i, Index j, double k) {
  a.add(i, i, k);
  a.add(j, j, k);
  a.add(i, j, -k);
  a.add(j, i, -k);
}

std::vector<Index> elementDofs(const Node& a, const Node& b) {
  std::vector<Index> d(12);
  for (int k = 0; k < 6; ++k) {
    d[k] = a.dof[k];
    d[6 + k] = b.dof[k];
  }
  return d;
}

// Extended numbering for assembly: free DOFs 0..nf-1, ground DOFs nf.. (other fixed: -1).
Index ext(const Node& n, int k, Index nf) { return n.dof[k] >= 0 ? n.dof[k] : (n.ground[k] >= 0 ? nf + n.ground[k] : -1); }

std::vector<Index> elementDofsExt(const Node& a, const Node& b, Index nf) {
  std::vector<Index> d(12);
  for (int k = 0; k < 6; ++k) {
    d[k] = ext(a, k, nf);
    d[6 + k] = ext(b, k, nf);
  }
  return d;
}

}  // namespace

SpanRange spanWindow(const ViaductConfig& c, double x0, double length, int boundary) {
  const std::size_t n = c.spans.size();
  std::vector<double> s(n), e(n);
  double x = c.start;
  for (std::size_t i = 0; i < n; ++i) {
    s[i] = x;
    x += c.spans[i];
    e[i] = x;
  }
  // A track window starting anywhere in span i ends before e[i] + length: spans i..k cover it
  // once e[k] >= e[i] + length.
  std::size_t cover = 1;
  for (std::size_t i = 0, k = 0; i < n; ++i) {
    k = std::max(k, i);
    while (k + 1 < n && e[k] < e[i] + length - 1e-9 * (1.0 + std::abs(e[i]))) ++k;
    cover = std::max(cover, k - i + 1);
  }
  const std::size_t b = static_cast<std::size_t>(std::max(boundary, 0));
  const std::size_t count = std::min(n, cover + 2 * b);
  const auto it = std::upper_bound(s.begin(), s.end(), x0);
  const std::size_t holder = it == s.begin() ? 0 : static_cast<std::size_t>(it - s.begin()) - 1;
  const std::size_t first = std::min(holder > b ? holder - b : 0, n - count);
  if (c.continuous && count < n)
    throw InputError("bridge.continuous: a continuous girder cannot be cut into a span window (track.window.span_window: false keeps the viaduct whole)");
  return {first, count};
}

ViaductModel::ViaductModel(const ViaductConfig& config, SpanRange spans) : config_(config), range_(spans) {
  if (range_.count == 0) range_ = {0, config_.spans.size()};
  if (range_.first + range_.count > config_.spans.size())
    throw std::invalid_argument("ViaductModel: span range beyond the viaduct");
  if (config_.continuous && range_.count < config_.spans.size())
    throw InputError("bridge.continuous: a continuous girder cannot be cut into a span window");
  assemble();
}

void ViaductModel::assemble() {
  const ViaductConfig& c = config_;
  const std::size_t nspan = range_.count, first = range_.first, total = c.spans.size();
  const int ne = c.elements_per_span;
  if (nspan == 0) throw InputError("bridge.spans: must list at least one span");

  double x = c.start;
  for (std::size_t i = 0; i < first; ++i) x += c.spans[i];
  for (std::size_t s = 0; s < nspan; ++s) {
    span_start_.push_back(x);
    x += c.spans[first + s];
    span_end_.push_back(x);
  }
  // Support j of the window (0..nspan) is support first + j of the viaduct: a pier unless it
  // is one of the viaduct's two abutments.
  auto isPier = [&](std::size_t j) { return first + j > 0 && first + j < total; };
  // Identity of a node: girder node k of span s (kind 0) or node k of the pier at support j (1).
  auto nodeKey = [&](int kind, std::size_t index, int k) {
    return ((static_cast<std::int64_t>(kind) * static_cast<std::int64_t>(total + 1) + static_cast<std::int64_t>(index)) * 2048 + k) * 6;
  };

  std::vector<Node> nodes;
  auto addNode = [&](double px, double pz, std::int64_t key) {
    Node n;
    n.p = {px, 0.0, pz};
    n.key = key;
    nodes.push_back(n);
    return nodes.size() - 1;
  };

  // Girder nodes. Simply supported spans have their own end nodes; a continuous girder
  // shares them at the supports.
  std::vector<std::vector<std::size_t>> girder(nspan);
  for (std::size_t s = 0; s < nspan; ++s) {
    const double le = c.spans[first + s] / ne;
    for (int k = 0; k <= ne; ++k) {
      if (k == 0 && s > 0 && c.continuous) {
        girder[s].push_back(girder[s - 1].back());
        continue;
      }
      girder[s].push_back(addNode(span_start_[s] + k * le, 0.0, nodeKey(0, first + s, k)));
    }
  }

  // Supports j = 0..nspan: abutments at both ends (ground), piers in between.
  const bool beam_piers = c.piers.model == PierModel::kBeam;
  const bool spring_piers = c.piers.model == PierModel::kSpring;
  std::vector<std::vector<std::size_t>> pier_nodes(nspan + 1);
  std::vector<long> support_node(nspan + 1, -1);  // -1: ground
  auto supportX = [&](std::size_t j) { return j < nspan ? span_start_[j] : span_end_.back(); };
  for (std::size_t j = 0; j <= nspan && spring_piers; ++j) {
    if (!isPier(j)) continue;
    // Translations only: the spring pier carries no rotational inertia or stiffness.
    const std::size_t id = addNode(supportX(j), 0.0, nodeKey(1, first + j, 0));
    nodes[id].fixed[3] = nodes[id].fixed[4] = nodes[id].fixed[5] = true;
    pier_nodes[j].push_back(id);
    support_node[j] = static_cast<long>(id);
  }
  for (std::size_t j = 0; j <= nspan && beam_piers; ++j) {
    if (!isPier(j)) continue;
    const double px = supportX(j);
    for (int k = 0; k <= c.piers.elements; ++k) {
      const std::size_t id = addNode(px, -c.piers.height + k * c.piers.height / c.piers.elements, nodeKey(1, first + j, k));
      if (k == 0) std::fill(std::begin(nodes[id].fixed), std::end(nodes[id].fixed), true);
      pier_nodes[j].push_back(id);
    }
    support_node[j] = static_cast<long>(pier_nodes[j].back());
  }

  // Girder ends resting on each support; the fixed (longitudinally restrained) end is the
  // left end of each simply supported span, or the middle support of a continuous girder.
  struct End {
    std::size_t node, support;
    bool fixed;
  };
  std::vector<End> ends;
  if (c.continuous) {
    for (std::size_t j = 0; j <= nspan; ++j) {
      const std::size_t node = j < nspan ? girder[j].front() : girder[nspan - 1].back();
      ends.push_back({node, j, j == nspan / 2});
    }
  } else {
    for (std::size_t s = 0; s < nspan; ++s) {
      ends.push_back({girder[s].front(), s, true});
      ends.push_back({girder[s].back(), s + 1, false});
    }
  }
  if (c.bearings.rigid) {
    for (const End& e : ends) {
      Node& n = nodes[e.node];
      n.fixed[kUy] = n.fixed[kUz] = n.fixed[kRx] = true;
      if (e.fixed) n.fixed[kUx] = true;
    }
  }

  Index ndof = 0;
  for (Node& n : nodes)
    for (int k = 0; k < 6; ++k)
      if (!n.fixed[k]) {
        n.dof[k] = ndof++;
        dof_key_.push_back(n.key + k);
      }
  // Ground DOFs: every fixed lateral / vertical translation (pier bases, rigidly supported
  // girder ends), then the ground side of supports without a node (abutments, rigid piers)
  // and of spring piers.
  for (Node& n : nodes)
    for (int k : {kUy, kUz})
      if (n.fixed[k]) {
        n.ground[k] = static_cast<Index>(ground_.size());
        ground_.push_back({k, n.p.x()});
      }
  support_ground_.assign(nspan + 1, {-1, -1, -1});
  for (std::size_t j = 0; j <= nspan; ++j) {
    const double xj = j < nspan ? span_start_[j] : span_end_.back();
    for (int k : {kUy, kUz}) {
      if (beam_piers && isPier(j)) {
        support_ground_[j][k] = nodes[pier_nodes[j].front()].ground[k];
      } else {
        support_ground_[j][k] = static_cast<Index>(ground_.size());
        ground_.push_back({k, xj});
      }
    }
  }
  const Index nf = ndof, ng = static_cast<Index>(ground_.size()), next = nf + ng;

  dof_kind_.assign(ndof, 0);
  for (const Node& n : nodes)
    for (int k = 0; k < 6; ++k)
      if (n.dof[k] >= 0) dof_kind_[n.dof[k]] = k;

  TripletAssembler K(next), M(next), Cb(next);
  // Girder elements: local axes = global axes (x along the line, z up).
  FrameSection g{c.girder.youngs_modulus, c.girder.shear_modulus, c.girder.area, c.girder.vertical_inertia,
                 c.girder.lateral_inertia, c.girder.torsion_constant, c.girder.mass_per_length,
                 c.girder.polar_inertia_per_length};
  for (std::size_t s = 0; s < nspan; ++s) {
    span_first_element_.push_back(deck_.size());
    const double le = c.spans[first + s] / ne;
    const Matrix12 ke = frameStiffnessLocal(g, le), me = frameMassLocal(g, le);
    for (int k = 0; k < ne; ++k) {
      const Node& na = nodes[girder[s][k]];
      const Node& nb = nodes[girder[s][k + 1]];
      DeckElement e{elementDofs(na, nb), std::vector<Index>(12, -1), span_start_[s] + k * le, le};
      for (int d = 0; d < 6; ++d) {
        e.ground[d] = na.ground[d];
        e.ground[6 + d] = nb.ground[d];
      }
      const std::vector<Index> de = elementDofsExt(na, nb, nf);
      K.addBlock(de, ke);
      M.addBlock(de, me);
      deck_.push_back(std::move(e));
    }
    midspan_dofs_.push_back(std::vector<Index>(nodes[girder[s][ne / 2]].dof, nodes[girder[s][ne / 2]].dof + 6));
  }

  // Piers: vertical frame elements; local z = global x, so the local "vertical" bending plane
  // is bending along the line.
  if (beam_piers) {
    const PierSet& p = c.piers;
    FrameSection ps{p.youngs_modulus, p.shear_modulus, p.area, p.longitudinal_inertia, p.lateral_inertia,
                    p.torsion_constant, p.mass_per_length,
                    p.mass_per_length * (p.longitudinal_inertia + p.lateral_inertia) / p.area};
    const double le = p.height / p.elements;
    const Matrix12 kl = frameStiffnessLocal(ps, le), ml = frameMassLocal(ps, le);
    for (std::size_t j = 0; j <= nspan; ++j) {
      if (!isPier(j)) continue;
      for (int k = 0; k < p.elements; ++k) {
        const Node& a = nodes[pier_nodes[j][k]];
        const Node& b = nodes[pier_nodes[j][k + 1]];
        const Matrix12 t = frameTransformation(frameRotation(a.p, b.p, Eigen::Vector3d::UnitX()));
        const std::vector<Index> d = elementDofsExt(a, b, nf);
        K.addBlock(d, t.transpose() * kl * t);
        M.addBlock(d, t.transpose() * ml * t);
      }
    }
  }

  if (spring_piers) {
    const PierSet& p = c.piers;
    for (std::size_t j = 0; j <= nspan; ++j) {
      if (!isPier(j)) continue;
      const Node& top = nodes[pier_nodes[j].front()];
      const double k[3] = {p.spring_longitudinal_stiffness, p.spring_lateral_stiffness, p.spring_vertical_stiffness};
      for (int d = 0; d < 3; ++d) {
        const Index g = d == 0 ? -1 : nf + support_ground_[j][d];
        if (g >= 0) {
          addSpring(K, top.dof[d], g, k[d]);
        } else {
          K.add(top.dof[d], top.dof[d], k[d]);
        }
        M.add(top.dof[d], top.dof[d], p.top_mass);
      }
    }
  }

  // Bearings: the pair at ±spacing/2 acts on the girder-axis node as translational springs
  // plus the roll (and, for fixed bearings, yaw) stiffness of the pair.
  const BearingSet& b = c.bearings;
  const double arm2 = 0.25 * b.spacing * b.spacing;  // (spacing/2)²
  for (const End& e : ends) {
    const Node& gn = nodes[e.node];
    const long sid = support_node[e.support];
    auto sup = [&](int k) -> Index { return sid < 0 ? -1 : nodes[sid].dof[k]; };
    // Support side in the extended numbering: a free DOF, or the support's ground DOF.
    auto supExt = [&](int k) -> Index {
      if (sid >= 0) return ext(nodes[sid], k, nf);
      return (k == kUy || k == kUz) ? nf + support_ground_[e.support][k] : -1;
    };
    auto gnd = [&](int k) -> Index { return sid < 0 && (k == kUy || k == kUz) ? support_ground_[e.support][k] : -1; };
    if (!b.rigid) {
      const double kx = e.fixed ? 2 * b.longitudinal_stiffness : 0.0;
      const double stiff[6] = {kx, 2 * b.lateral_stiffness, 2 * b.vertical_stiffness,
                               2 * b.vertical_stiffness * arm2, 0.0, e.fixed ? 2 * b.longitudinal_stiffness * arm2 : 0.0};
      const double damp[6] = {0.0, 2 * b.lateral_damping, 2 * b.vertical_damping, 2 * b.vertical_damping * arm2, 0.0, 0.0};
      for (int k = 0; k < 6; ++k) {
        addSpring(K, gn.dof[k], supExt(k), stiff[k]);
        addSpring(Cb, gn.dof[k], supExt(k), damp[k]);
      }
    } else if (sid >= 0) {
      throw InputError("bridge.bearings.rigid: rigid bearings need rigid piers (bridge.piers.model: rigid)");
    }
    bearings_.push_back({gn.p.x(), gn.dof[kUz], sup(kUz), gnd(kUz), b.rigid ? 0.0 : 2 * b.vertical_stiffness,
                         b.rigid ? 0.0 : 2 * b.vertical_damping, gn.dof[kUy], sup(kUy), gnd(kUy),
                         b.rigid ? 0.0 : 2 * b.lateral_stiffness, b.rigid ? 0.0 : 2 * b.lateral_damping, gn.dof[kUx], sup(kUx),
                         b.rigid || !e.fixed ? 0.0 : 2 * b.longitudinal_stiffness, e.fixed, e.support});
  }
  const SparseMatrix k_ext = K.build(), m_ext = M.build(), cb_ext = Cb.build();
  K_ = k_ext.topLeftCorner(nf, nf);
  M_ = m_ext.topLeftCorner(nf, nf);
  const SparseMatrix cb = cb_ext.topLeftCorner(nf, nf);
  K_fg_ = k_ext.topRightCorner(nf, ng);
  M_fg_ = m_ext.topRightCorner(nf, ng);
  const SparseMatrix cb_fg = cb_ext.topRightCorner(nf, ng);
  K_.makeCompressed();
  M_.makeCompressed();
  K_fg_.makeCompressed();
  M_fg_.makeCompressed();
  ug_ = vg_ = ag_ = Vector::Zero(ng);
  // Rigid-body influence (M_ff r + M_fg 1) of a unit ground translation per direction.
  {
    Vector ry = Vector::Zero(nf), rz = Vector::Zero(nf), gy = Vector::Zero(ng), gz = Vector::Zero(ng);
    for (Index i = 0; i < nf; ++i) {
      if (dof_kind_[i] == kUy) ry(i) = 1.0;
      if (dof_kind_[i] == kUz) rz(i) = 1.0;
    }
    for (Index g = 0; g < ng; ++g) (ground_[g].kind == kUy ? gy : gz)(g) = 1.0;
    influence_y_ = M_ * ry + M_fg_ * gy;
    influence_z_ = M_ * rz + M_fg_ * gz;
  }

  switch (c.damping.model) {
    case DampingModel::kNone:
      C_ = cb;
      C_fg_ = cb_fg;
      break;
    case DampingModel::kRayleigh: {
      const auto [alpha, beta] = rayleighCoefficients(c.damping.frequencies[0], c.damping.ratio,
                                                      c.damping.frequencies[1], c.damping.ratio);
      C_ = rayleighDamping(M_, K_, alpha, beta) + cb;
      C_fg_ = alpha * M_fg_ + beta * K_fg_ + cb_fg;
      break;
    }
    case DampingModel::kModal: {
      const int count = static_cast<int>(std::min<Index>(c.damping.modes, ndof));
      const Modes m = lowestModes(K_, M_, count);
      C_ = modalDamping(M_, m, Vector::Constant(count, c.damping.ratio)) + cb;
      C_fg_ = cb_fg;  // modal damping is defined on the free DOFs only
      break;
    }
  }
  C_.makeCompressed();
  C_fg_.makeCompressed();
}

void ViaductModel::setLoads(std::span<const DeckLoad> loads) {
  if (loads.size() > loads_.capacity()) loads_.reserve(loads.size());
  loads_.assign(loads.begin(), loads.end());
}

std::size_t ViaductModel::elementAt(double x) const {
  const auto it = std::upper_bound(span_start_.begin(), span_start_.end(), x);
  const std::size_t s = it == span_start_.begin() ? 0 : static_cast<std::size_t>(it - span_start_.begin()) - 1;
  const int ne = config_.elements_per_span;
  const double le = (span_end_[s] - span_start_[s]) / ne;
  const long k = std::clamp(static_cast<long>(std::floor((x - span_start_[s]) / le)), 0L, static_cast<long>(ne - 1));
  return span_first_element_[s] + static_cast<std::size_t>(k);
}

void ViaductModel::appliedLoad(double t, VectorCRef q, VectorCRef v, Vector& f) const {
  if (state_load_) state_load_->addLoad(t, q, v, f);
  const double lo = deckStart(), hi = deckEnd();
  for (const DeckLoad& l : loads_) {
    const double x = l.positionAt(t);
    if (x < lo || x > hi) continue;
    const DeckElement& e = deck_[elementAt(x)];
    const double xi = std::clamp((x - e.x0) / e.length, 0.0, 1.0);
    const Eigen::Vector3d arm(0.0, l.y, config_.load_height);
    const Vector12 fe = framePointLoadLocal(l.force, arm.cross(l.force), xi, e.length);
    for (int k = 0; k < 12; ++k)
      if (e.dofs[k] >= 0) f(e.dofs[k]) += fe(k);
  }
  if (!hasGroundMotion()) return;
  if (excitation_.formulation == EarthquakeFormulation::kRelative) {
    if (excitation_.lateral) f.noalias() -= excitation_.lateral->acceleration(t) * influence_y_;
    if (excitation_.vertical) f.noalias() -= excitation_.vertical->acceleration(t) * influence_z_;
    return;
  }
  for (std::size_t g = 0; g < ground_.size(); ++g) {
    const ground_motion::GroundState s = groundState(ground_[g].kind, t, ground_[g].x);
    const Index i = static_cast<Index>(g);
    ug_(i) = s.displacement;
    vg_(i) = s.velocity;
    ag_(i) = s.acceleration;
  }
  f.noalias() -= K_fg_ * ug_;
  f.noalias() -= C_fg_ * vg_;
  f.noalias() -= M_fg_ * ag_;
}

void ViaductModel::setGroundMotion(GroundExcitation excitation) {
  if (excitation.formulation == EarthquakeFormulation::kRelative) {
    for (const auto* m : {&excitation.lateral, &excitation.vertical})
      if (*m && (*m)->delay(deckEnd()) != (*m)->delay(deckStart()))
        throw InputError("earthquake.formulation: the relative formulation needs uniform excitation (apparent_velocity: 0); use absolute for wave passage");
  }
  excitation_ = std::move(excitation);
}

ground_motion::GroundState ViaductModel::groundState(int kind, double t, double x) const {
  if (kind != kUy && kind != kUz) return {};  // no longitudinal or rotational ground motion
  const auto& m = kind == kUy ? excitation_.lateral : excitation_.vertical;
  return m ? m->at(t, x) : ground_motion::GroundState{};
}

double ViaductModel::groundDisplacement(Index g, double t) const {
  if (g < 0 || excitation_.formulation == EarthquakeFormulation::kRelative) return 0.0;
  const GroundDof& d = ground_[static_cast<std::size_t>(g)];
  return groundState(d.kind, t, d.x).displacement;
}

ground_motion::GroundState ViaductModel::supportGroundMotion(std::size_t j, int d, double t) const {
  const Index g = support_ground_.at(j).at(static_cast<std::size_t>(d));
  if (g < 0) return {};
  const GroundDof& gd = ground_[static_cast<std::size_t>(g)];
  return groundState(gd.kind, t, gd.x);
}

void ViaductModel::initialState(double t, Vector& q, Vector& v) const {
  q = Vector::Zero(dofCount());
  v = Vector::Zero(dofCount());
  if (!hasGroundMotion() || excitation_.formulation == EarthquakeFormulation::kRelative) return;
  Vector ug(ground_.size()), vg(ground_.size());
  for (std::size_t g = 0; g < ground_.size(); ++g) {
    const ground_motion::GroundState s = groundState(ground_[g].kind, t, ground_[g].x);
    ug(static_cast<Index>(g)) = s.displacement;
    vg(static_cast<Index>(g)) = s.velocity;
  }
  if (ug.cwiseAbs().maxCoeff() == 0.0 && vg.cwiseAbs().maxCoeff() == 0.0) return;
  Eigen::SparseLU<SparseMatrix> lu(K_);
  if (lu.info() != Eigen::Success) throw InputError("bridge: the stiffness matrix is singular (no quasi-static initial state)");
  q = lu.solve(Vector(-(K_fg_ * ug)));
  v = lu.solve(Vector(-(K_fg_ * vg)));
}

void ViaductModel::staticEquilibrium(double t, Vector& q) const {
  if (!state_load_) return;
  Eigen::SparseLU<SparseMatrix> lu(K_);
  if (lu.info() != Eigen::Success) throw InputError("bridge: the stiffness matrix is singular (no static equilibrium under the deck's wind)");
  // K q = f_s(q): the static load depends on q only through the twist in the angle of attack
  // (and the clip); its derivative (the aerodynamic stiffness ½ρU²B²C_M′ per length) is small
  // next to the girder's torsional stiffness, so the fixed-point iteration contracts fast. No
  // convergence means static divergence at this wind speed: a result the case must not hide.
  Vector f(dofCount());
  for (int it = 0; it < 200; ++it) {
    f.setZero();
    state_load_->addStaticLoad(t, q, f);
    const Vector next = lu.solve(f);
    const double change = (next - q).lpNorm<Eigen::Infinity>(), size = next.lpNorm<Eigen::Infinity>();
    q = next;
    if (change <= 1e-14 * size || size == 0.0) return;
  }
  throw SolverError("bridge", t, 0, "the static equilibrium under the deck's mean wind did not converge in 200 fixed-point iterations (torsional divergence of the deck?)");
}

Index ViaductModel::midspanDof(std::size_t span, int d) const { return midspan_dofs_.at(span).at(d); }

namespace {
// Rotation about y of the girder axis, −∂u_z/∂x, from the vertical Hermite interpolation.
double deckPitch(const Vector12& d, double xi, double L) {
  const double dn1 = (6 * xi * xi - 6 * xi) / L, dn2 = 1 - 4 * xi + 3 * xi * xi;
  const double dn3 = (6 * xi - 6 * xi * xi) / L, dn4 = 3 * xi * xi - 2 * xi;
  return -(dn1 * d(2) - dn2 * d(4) + dn3 * d(8) - dn4 * d(10));
}
}  // namespace

DeckMotion DeckMotionSource::groundMotionAt(double x, int derivative) const {
  DeckMotion m;
  const GroundExcitation* g = deckGroundExcitation();
  if (!g) return m;
  auto pick = [&](const ground_motion::GroundState& s) { return derivative == 0 ? s.displacement : derivative == 1 ? s.velocity : s.acceleration; };
  const double t = deckTime();
  if (g->lateral) m.displacement.y() = pick(g->lateral->at(t, x));
  if (g->vertical) m.displacement.z() = pick(g->vertical->at(t, x));
  return m;
}

DeckMotion Viaduct::deckMotionAt(double x, int derivative) const {
  const auto y = derivative == 0 ? displacement() : derivative == 1 ? velocity() : acceleration();
  return model_.deckMotion(x, y, time(), derivative);
}

DeckMotion ViaductModel::deckMotion(double x, VectorCRef q, double t) const { return deckMotion(x, q, t, 0); }

DeckMotion ViaductModel::deckMotion(double x, VectorCRef y, double t, int derivative) const {
  const DeckElement& e = deck_[elementAt(x)];
  const double xi = std::clamp((x - e.x0) / e.length, 0.0, 1.0);
  auto ground = [&](const ground_motion::GroundState& s) {
    return derivative == 0 ? s.displacement : derivative == 1 ? s.velocity : s.acceleration;
  };
  Vector12 d;
  for (int k = 0; k < 12; ++k) {
    if (e.dofs[k] >= 0) {
      d(k) = y(e.dofs[k]);
    } else if (e.ground[k] < 0 || excitation_.formulation == EarthquakeFormulation::kRelative) {
      d(k) = 0.0;
    } else {
      const GroundDof& g = ground_[static_cast<std::size_t>(e.ground[k])];
      d(k) = ground(groundState(g.kind, t, g.x));
    }
  }
  DeckMotion m{frameDisplacementLocal(d, xi, e.length), (1 - xi) * d(3) + xi * d(9), deckPitch(d, xi, e.length)};
  if (excitation_.formulation == EarthquakeFormulation::kRelative) {
    // q is relative to the rigidly moving ground (uniform excitation).
    if (excitation_.lateral) m.displacement.y() += ground(excitation_.lateral->at(t, x));
    if (excitation_.vertical) m.displacement.z() += ground(excitation_.vertical->at(t, x));
  }
  return m;
}

DeckMotion ViaductModel::deckMotion(double x, VectorCRef q) const {
  const DeckElement& e = deck_[elementAt(x)];
  const double xi = std::clamp((x - e.x0) / e.length, 0.0, 1.0);
  Vector12 d;
  for (int k = 0; k < 12; ++k) d(k) = e.dofs[k] >= 0 ? q(e.dofs[k]) : 0.0;
  return {frameDisplacementLocal(d, xi, e.length), (1 - xi) * d(3) + xi * d(9), deckPitch(d, xi, e.length)};
}

DeckPointWeights ViaductModel::deckPointWeights(double x, double y, double h) const {
  const DeckElement& e = deck_[elementAt(x)];
  const double xi = std::clamp((x - e.x0) / e.length, 0.0, 1.0);
  DeckPointWeights w;
  for (int k = 0; k < 12; ++k) {
    w.dofs[k] = e.dofs[k];
    Vector12 d = Vector12::Zero();
    d(k) = 1.0;
    const Eigen::Vector3d u = frameDisplacementLocal(d, xi, e.length);
    const double roll = (1 - xi) * d(3) + xi * d(9);
    w.wx[k] = u.x();
    w.wy[k] = u.y() - h * roll;
    w.wz[k] = u.z() + y * roll;
  }
  return w;
}

bool ViaductModel::deckHasConstrainedDofs() const {
  for (const DeckElement& e : deck_)
    for (Index d : e.dofs)
      if (d < 0) return true;
  return false;
}

double ViaductModel::bearingVerticalForce(std::size_t i, VectorCRef q, VectorCRef v) const {
  const Bearing& b = bearings_.at(i);
  if (b.girder_uz < 0) return 0.0;  // rigid bearing: no bearing element to report
  const double du = (b.support_uz >= 0 ? q(b.support_uz) : 0.0) - q(b.girder_uz);
  const double dv = (b.support_uz >= 0 ? v(b.support_uz) : 0.0) - v(b.girder_uz);
  return b.kz * du + b.cz * dv;
}

double ViaductModel::sideValue(Index free, Index ground, VectorCRef x, double t, bool velocity) const {
  if (free >= 0) return x(free);
  if (ground < 0 || !hasGroundMotion() || excitation_.formulation == EarthquakeFormulation::kRelative) return 0.0;
  const GroundDof& d = ground_[static_cast<std::size_t>(ground)];
  const ground_motion::GroundState s = groundState(d.kind, t, d.x);
  return velocity ? s.velocity : s.displacement;
}

double ViaductModel::bearingSpringForce(Index girder, Index support, Index ground, double k, double c, VectorCRef q,
                                        VectorCRef v, double t) const {
  if (girder < 0) return 0.0;  // rigid bearing: no bearing element to report
  const double du = sideValue(support, ground, q, t, false) - q(girder);
  const double dv = sideValue(support, ground, v, t, true) - v(girder);
  return k * du + c * dv;
}

double ViaductModel::bearingVerticalForce(std::size_t i, VectorCRef q, VectorCRef v, double t) const {
  const Bearing& b = bearings_.at(i);
  return bearingSpringForce(b.girder_uz, b.support_uz, b.ground_uz, b.kz, b.cz, q, v, t);
}

double ViaductModel::bearingLateralForce(std::size_t i, VectorCRef q, VectorCRef v, double t) const {
  const Bearing& b = bearings_.at(i);
  return bearingSpringForce(b.girder_uy, b.support_uy, b.ground_uy, b.ky, b.cy, q, v, t);
}

double ViaductModel::bearingLongitudinalForce(std::size_t i, VectorCRef q) const {
  const Bearing& b = bearings_.at(i);
  if (b.girder_ux < 0 || b.kx == 0.0) return 0.0;  // rigid (no element) or sliding (frictionless)
  return b.kx * (q(b.girder_ux) - (b.support_ux >= 0 ? q(b.support_ux) : 0.0));
}

Modes ViaductModel::modes(int count) const { return lowestModes(K_, M_, count); }

std::string ViaductModel::dominantMotion(VectorCRef shape) const {
  const Vector energy = shape.cwiseProduct(M_ * shape);
  double share[6] = {0, 0, 0, 0, 0, 0};
  for (Index i = 0; i < energy.size(); ++i) share[dof_kind_[i]] += energy(i);
  static const char* names[6] = {"longitudinal", "lateral", "vertical", "torsion", "rotation", "rotation"};
  return names[std::max_element(share, share + 6) - share];
}

// ---------------------------------------------------------------------------------------

Viaduct::Viaduct(std::string name, const ViaductConfig& config)
    : Component(std::move(name)), model_(config),
      integrator_(std::make_unique<StructuralIntegrator>(this->name(), model_, config.integrator)) {}

void Viaduct::initialize(double t0) {
  // At rest, or with an earthquake quasi-statically following the ground at t0 (the motion
  // may be under way already: the kept filter pads start before the record).
  Vector q, v;
  model_.initialState(t0, q, v);
  model_.staticEquilibrium(t0, q);  // under the deck's mean wind, if it has one
  integrator_->reinit(t0, q, v, integrator_->consistentAcceleration(t0, q, v));
}

void Viaduct::beginSegment(double t) {
  integrator_->restart(t);
}

void Viaduct::advance(double t, double h) {
  (void)t;
  integrator_->advanceTo(t + h);
}

void Viaduct::declareOutputs(OutputRecorder& out) {
  std::vector<std::string> spans, bearings;
  for (std::size_t s = 0; s < model_.spanCount(); ++s) spans.push_back("span_" + std::to_string(s + 1));
  for (std::size_t b = 0; b < model_.bearingCount(); ++b) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "bearing_%zu_x_%.2f", b + 1, model_.bearingChainage(b));
    bearings.push_back(buf);
  }
  const std::string p = name() + "/";
  series_uz_ = out.declare({p + "midspan_displacement", "m", "Vertical displacement of the girder axis at each midspan (up positive)", spans});
  series_az_ = out.declare({p + "midspan_acceleration", "m/s^2", "Vertical acceleration of the girder axis at each midspan", spans});
  series_uy_ = out.declare({p + "midspan_lateral_displacement", "m", "Lateral displacement of the girder axis at each midspan", spans});
  series_bearing_ = out.declare({p + "bearing_force", "N",
                                 "Vertical force of each bearing pair (compression positive, dynamic part about the self-weight equilibrium)", bearings});
  if (model_.stateLoad()) {
    // The deck in the wind: its lateral motion and twist (the wind loads themselves are the
    // deck-wind coupling's series, deck_wind/...).
    series_ay_ = out.declare({p + "midspan_lateral_acceleration", "m/s^2", "Lateral acceleration of the girder axis at each midspan (+y = left)", spans});
    series_roll_ = out.declare({p + "midspan_twist", "rad", "Rotation of the girder about its axis at each midspan (right-handed about +x: the +y edge up)", spans});
  }
  if (model_.hasGroundMotion()) {
    std::vector<std::string> sup;
    for (std::size_t j = 0; j <= model_.spanCount(); ++j) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "support_%zu_x_%.2f", j, model_.supportChainage(j));
      sup.push_back(std::string(buf) + "_lateral");
      sup.push_back(std::string(buf) + "_vertical");
    }
    series_ground_d_ = out.declare({p + "ground_displacement", "m", "Earthquake: prescribed ground displacement at each support's base (lateral, vertical)", sup});
    series_ground_a_ = out.declare({p + "ground_acceleration", "m/s^2", "Earthquake: ground acceleration at each support's base (lateral, vertical)", sup});
    series_bearing_y_ = out.declare({p + "bearing_lateral_force", "N", "Earthquake: lateral force of each bearing pair (on the girder, +y positive)", bearings});
  }
  row_.assign(std::max(2 * (model_.spanCount() + 1), model_.bearingCount()), 0.0);
}

void Viaduct::recordOutputs(OutputRecorder& out) {
  const auto q = displacement();
  const auto v = velocity();
  const auto a = acceleration();
  const std::size_t ns = model_.spanCount();
  const double t = time();
  // Relative formulation: the rigid ground motion is added back (outputs are absolute).
  const bool relative = model_.hasGroundMotion() && model_.groundExcitation().formulation == EarthquakeFormulation::kRelative;
  auto ground = [&](int d, int what) {
    const auto& m = d == 1 ? model_.groundExcitation().lateral : model_.groundExcitation().vertical;
    if (!relative || !m) return 0.0;
    const ground_motion::GroundState s = m->state(t);
    return what == 0 ? s.displacement : s.acceleration;
  };
  auto midspan = [&](const Eigen::Map<const Vector>& x, int d, int what) {
    for (std::size_t s = 0; s < ns; ++s) {
      const Index i = model_.midspanDof(s, d);
      row_[s] = (i >= 0 ? x(i) : 0.0) + ground(d, what);
    }
    return std::span<const double>(row_.data(), ns);
  };
  out.record(series_uz_, midspan(q, 2, 0));
  out.record(series_az_, midspan(a, 2, 2));
  out.record(series_uy_, midspan(q, 1, 0));
  if (series_ay_ >= 0) {
    out.record(series_ay_, midspan(a, 1, 2));
    out.record(series_roll_, midspan(q, 3, 0));
  }
  for (std::size_t b = 0; b < model_.bearingCount(); ++b) row_[b] = model_.bearingVerticalForce(b, q, v, t);
  out.record(series_bearing_, std::span<const double>(row_.data(), model_.bearingCount()));
  if (series_ground_d_ >= 0) {
    const std::size_t n = model_.spanCount() + 1;
    for (int what : {0, 2}) {
      for (std::size_t j = 0; j < n; ++j)
        for (int d : {1, 2}) {
          const ground_motion::GroundState s = model_.supportGroundMotion(j, d, t);
          row_[2 * j + static_cast<std::size_t>(d - 1)] = what == 0 ? s.displacement : s.acceleration;
        }
      out.record(what == 0 ? series_ground_d_ : series_ground_a_, std::span<const double>(row_.data(), 2 * n));
    }
    for (std::size_t b = 0; b < model_.bearingCount(); ++b) row_[b] = model_.bearingLateralForce(b, q, v, t);
    out.record(series_bearing_y_, std::span<const double>(row_.data(), model_.bearingCount()));
  }
}

void Viaduct::saveState(StateArchive& archive) const {
  const std::string p = name() + "/";
  integrator_->saveState(archive, p);
}

void Viaduct::loadState(const StateArchive& archive) {
  const std::string p = name() + "/";
  integrator_->loadState(archive, p);
}

}  // namespace hstsim::bridge

namespace hstsim::bridge {

namespace {
// The snapshot points of span s: its element nodes, the end points 1 µm inside the span so that
// each belongs to its own girder (two girders meet at a support).
double fieldChainage(const ViaductModel& m, std::size_t s, int j, int elements) {
  if (j == 0) return m.spanStart(s) + 1e-6;
  if (j == elements) return m.spanEnd(s) - 1e-6;
  return m.spanStart(s) + (m.spanEnd(s) - m.spanStart(s)) * j / elements;
}
}  // namespace

std::vector<FieldMesh> Viaduct::fieldMeshes() const {
  FieldMesh m;
  m.name = "deck";
  m.description = "Girder axis of every span (polyline through its element nodes), absolute motion";
  m.cell_type = FieldMesh::CellType::kLine;
  const int e = model_.config().elements_per_span;
  for (std::size_t s = 0; s < model_.spanCount(); ++s) {
    const int first = static_cast<int>(m.pointCount());
    for (int j = 0; j <= e; ++j) m.points.insert(m.points.end(), {fieldChainage(model_, s, j, e), 0.0, 0.0});
    for (int j = 0; j < e; ++j) m.cells.insert(m.cells.end(), {first + j, first + j + 1});
  }
  return {m};
}

void Viaduct::fieldDisplacement(std::size_t, std::span<double> out) const {
  const int e = model_.config().elements_per_span;
  const auto q = displacement();
  std::size_t k = 0;
  for (std::size_t s = 0; s < model_.spanCount(); ++s)
    for (int j = 0; j <= e; ++j) {
      const DeckMotion d = model_.deckMotion(fieldChainage(model_, s, j, e), q, time());
      for (int c = 0; c < 3; ++c) out[k++] = d.displacement(c);
    }
}

}  // namespace hstsim::bridge
