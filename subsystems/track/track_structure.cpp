#include "subsystems/track/track_structure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>

#include <Eigen/SparseLU>

#include "hstsim/core/error.hpp"

namespace hstsim::track {

namespace {

// Adds `m` (sparse) at (r0, c0) of the assembler, times `factor`.
void addSparse(TripletAssembler& a, Index r0, Index c0, const SparseMatrix& m, double factor = 1.0) {
  if (factor == 0.0) return;
  for (int col = 0; col < m.outerSize(); ++col)
    for (SparseMatrix::InnerIterator it(m, col); it; ++it) a.add(r0 + it.row(), c0 + it.col(), factor * it.value());
}

// Rows of an interpolation matrix (nodes × foundation DOFs) spread onto the slab's DOF d of
// each node: the slab-side map P_d with P_d(dof(a, d), a) = 1.
SparseMatrix onSlabDof(const slab::SlabFe& s, int d, const SparseMatrix& m) {
  std::vector<Triplet> t;
  for (int col = 0; col < m.outerSize(); ++col)
    for (SparseMatrix::InnerIterator it(m, col); it; ++it) t.emplace_back(s.dof(static_cast<std::size_t>(it.row()), d), it.col(), it.value());
  SparseMatrix r(s.dofCount(), m.cols());
  r.setFromTriplets(t.begin(), t.end());
  return r;
}

slab::SlabConfig baseSlabConfig(const TrackConfig& c) {
  const EmbankmentConfig& e = c.embankment;
  slab::SlabConfig b = c.slab;
  b.width = e.base_width;
  b.thickness = e.base_thickness;
  b.youngs_modulus = e.base_youngs_modulus;
  b.density = e.base_density;
  b.mesh.elements_length = e.elements_length;
  b.mesh.elements_width = e.elements_width;
  b.mortar.vertical_stiffness = e.subgrade_stiffness;
  b.mortar.vertical_damping = e.subgrade_damping;
  b.mortar.horizontal_stiffness = e.subgrade_horizontal_stiffness;
  b.mortar.horizontal_damping = 0.0;
  return b;
}

}  // namespace

TrackStructureModel::TrackStructureModel(const TrackConfig& config, const bridge::ViaductConfig* viaduct, bridge::SpanRange spans)
    : config_(config) {
  slab::validate(config_.slab, "track.slab");
  for (int j = 0; j < config_.slab_count; ++j) {
    slab::SlabConfig s = config_.slab;
    s.start = config_.slabStart(j);
    slabs_.push_back(std::make_unique<slab::SlabFe>(s));
  }
  slab_dofs_ = slabs_.front()->dofCount();
  foundation_offset_ = slab_dofs_ * config_.slab_count;
  base_of_.assign(static_cast<std::size_t>(config_.slab_count), -1);
  if (config_.foundation != Foundation::kEmbankment) {
    if (!viaduct) throw InputError("track.foundation: " + std::string(config_.foundation == Foundation::kViaduct ? "viaduct" : "transition") + " needs a bridge section");
    viaduct_ = std::make_unique<bridge::ViaductModel>(*viaduct, spans);
  }
  // The slabs on the embankment: all of them, or (transition) those before the abutment.
  const double abutment = viaduct_ ? viaduct_->deckStart() : 0.0;
  for (int j = 0; j < config_.slab_count; ++j) {
    const double s0 = config_.slabStart(j), s1 = s0 + config_.slab.length;
    if (config_.foundation == Foundation::kTransition && s0 < abutment && s1 > abutment)
      throw InputError("track.start: with foundation transition no slab may straddle the abutment at " + slab::detail::num(abutment) +
                       " m (slab " + std::to_string(j) + " spans [" + slab::detail::num(s0) + ", " + slab::detail::num(s1) +
                       "] m): move track.start so that a joint falls there");
    if (config_.foundation == Foundation::kEmbankment || (config_.foundation == Foundation::kTransition && s1 <= abutment))
      base_of_[static_cast<std::size_t>(j)] = static_cast<int>(bases_.size()), bases_.push_back(nullptr);
  }
  if (viaduct_) {
    // The nested windows' check: the slabs on the deck never leave the modelled spans.
    double first = config_.start;
    for (int j = 0; j < config_.slab_count && base_of_[static_cast<std::size_t>(j)] >= 0; ++j) first = config_.slabStart(j + 1);
    const double end = config_.start + config_.windowLength();
    if (first < end && (first < viaduct_->deckStart() || end > viaduct_->deckEnd()))
      throw InputError("track.slab_count: the slabs [" + slab::detail::num(first) + ", " + slab::detail::num(end) +
                       "] m must lie on the modelled deck [" + slab::detail::num(viaduct_->deckStart()) + ", " +
                       slab::detail::num(viaduct_->deckEnd()) + "] m");
  }
  if (!bases_.empty()) {
    const slab::SlabConfig b = baseSlabConfig(config_);
    slab::validate(b, "track.embankment");
    for (int j = 0; j < config_.slab_count; ++j) {
      const int k = base_of_[static_cast<std::size_t>(j)];
      if (k < 0) continue;
      slab::SlabConfig s = b;
      s.start = config_.slabStart(j);
      bases_[static_cast<std::size_t>(k)] = std::make_unique<slab::SlabFe>(s);
    }
    base_dofs_ = bases_.front()->dofCount();
  }
  foundation_dofs_ = base_dofs_ * static_cast<Index>(bases_.size()) + (viaduct_ ? viaduct_->dofCount() : 0);
  assemble();
  slab_f_ = Vector::Zero(slab_dofs_);
  fastener_load_ = Vector::Zero(foundation_offset_);
  zero_slab_ = Vector::Zero(slab_dofs_);
  found_f_ = Vector::Zero(dofCount() - foundation_offset_);
  rel_ = Vector::Zero(static_cast<Index>(slabs_.front()->nodeCount()));
  rel_v_ = rel_;
}

SparseMatrix TrackStructureModel::interpolation(int j, int direction) const {
  const slab::SlabFe& s = *slabs_[j];
  const Index nf = foundation_dofs_;
  std::vector<Triplet> t;
  for (std::size_t a = 0; a < s.nodeCount(); ++a) {
    const Eigen::Vector2d p = s.nodePosition(a);
    const int k = base_of_[static_cast<std::size_t>(j)];
    if (k < 0) {
      // On the deck: the viaduct's DOFs come after the base plates.
      const Index vo = base_dofs_ * static_cast<Index>(bases_.size());
      const bridge::DeckPointWeights w = viaduct_->deckPointWeights(p.x(), p.y(), config_.deck_surface_height);
      const auto& wd = direction == 0 ? w.wx : direction == 1 ? w.wy : w.wz;
      for (int i = 0; i < 12; ++i)
        if (w.dofs[i] >= 0 && wd[i] != 0.0) t.emplace_back(static_cast<Index>(a), vo + w.dofs[i], wd[i]);
    } else {
      const slab::SlabFe& b = *bases_[static_cast<std::size_t>(k)];
      double r = 0, ss = 0;
      const std::size_t e = b.locate(p.x(), p.y(), r, ss);
      const Eigen::Vector4d n = slab::shapeFunctions(r, ss);
      const int d = direction == 0 ? slab::kU : direction == 1 ? slab::kV : slab::kW;
      const Index off = k * base_dofs_;
      for (int i = 0; i < 4; ++i) t.emplace_back(static_cast<Index>(a), off + b.dof(b.elementNodes(e)[i], d), n(i));
    }
  }
  SparseMatrix m(static_cast<Index>(s.nodeCount()), nf);
  m.setFromTriplets(t.begin(), t.end());
  m.makeCompressed();
  return m;
}

void TrackStructureModel::assemble() {
  const Index n = foundation_offset_ + foundation_dofs_;
  TripletAssembler M(n), C(n), K(n);
  for (int j = 0; j < config_.slab_count; ++j) {
    const Index o = slabOffset(j);
    addSparse(M, o, o, slabs_[j]->mass());
    addSparse(C, o, o, slabs_[j]->damping());
    addSparse(K, o, o, slabs_[j]->stiffness());
  }
  const Index fo = foundation_offset_;
  for (std::size_t k = 0; k < bases_.size(); ++k) {
    const Index o = baseOffset(static_cast<int>(k));
    addSparse(M, o, o, bases_[k]->mass());
    addSparse(C, o, o, bases_[k]->damping());
    addSparse(K, o, o, bases_[k]->stiffness());
  }
  if (viaduct_) {
    const Index vo = fo + base_dofs_ * static_cast<Index>(bases_.size());
    addSparse(M, vo, vo, viaduct_->mass());
    addSparse(C, vo, vo, viaduct_->damping());
    addSparse(K, vo, vo, viaduct_->stiffness());
  }
  // Mortar coupling (the slab-side block k·A is part of SlabFe's own matrices).
  const slab::MortarLayer& ml = config_.slab.mortar;
  const double k[3] = {ml.horizontal_stiffness, ml.horizontal_stiffness, ml.vertical_stiffness};
  const double c[3] = {ml.horizontal_damping, ml.horizontal_damping, ml.vertical_damping};
  const int slab_dof[3] = {slab::kU, slab::kV, slab::kW};
  t_z_.clear();
  t_x_.clear();
  for (int j = 0; j < config_.slab_count; ++j) {
    const SparseMatrix& A = slabs_[j]->nodalAreaMatrix();
    for (int d = 0; d < 3; ++d) {
      const SparseMatrix T = interpolation(j, d);
      if (d == 2) t_z_.push_back(T);
      if (d == 0) t_x_.push_back(T);
      const SparseMatrix AT = A * T;                                   // nodes × nf
      const SparseMatrix sb = onSlabDof(*slabs_[j], slab_dof[d], AT);  // slab DOFs × nf
      const SparseMatrix bb = SparseMatrix(T.transpose()) * AT;        // nf × nf
      const SparseMatrix bs = sb.transpose();
      const Index o = slabOffset(j);
      addSparse(K, o, fo, sb, -k[d]);
      addSparse(K, fo, o, bs, -k[d]);
      addSparse(K, fo, fo, bb, k[d]);
      addSparse(C, o, fo, sb, -c[d]);
      addSparse(C, fo, o, bs, -c[d]);
      addSparse(C, fo, fo, bb, c[d]);
    }
  }
  M_ = M.build();
  C_ = C.build();
  K_ = K.build();
}

void TrackStructureModel::setGroundMotion(bridge::GroundExcitation excitation) {
  if (!viaduct_) throw InputError("earthquake: the track's earthquake input acts at the viaduct's supports (track.foundation: viaduct)");
  if (!bases_.empty())
    throw InputError("earthquake: with track.foundation transition the embankment's subgrade has no ground-motion input (only the viaduct's supports do); run the earthquake on foundation viaduct");
  if (excitation.formulation != bridge::EarthquakeFormulation::kAbsolute)
    throw InputError("earthquake.formulation: the track on a viaduct needs the absolute formulation (the wheels ride on the absolute rail motion)");
  if (viaduct_->deckHasConstrainedDofs())
    throw InputError("bridge.bearings.rigid: the track under an earthquake needs elastic bearings (rigidly pinned girder ends move with the ground outside the deck's DOFs)");
  viaduct_->setGroundMotion(std::move(excitation));
}

void TrackStructureModel::initialState(double t, Vector& q, Vector& v) const {
  q = Vector::Zero(dofCount());
  v = Vector::Zero(dofCount());
  if (!viaduct_ || !viaduct_->hasGroundMotion()) return;
  // The viaduct's quasi-static state q_v = −K_vv⁻¹ K_fg u_g is produced by the load K_vv q_v on
  // its DOFs; the track on top follows from the same load on the whole system.
  Vector qv, vv;
  viaduct_->initialState(t, qv, vv);
  if (qv.cwiseAbs().maxCoeff() == 0.0 && vv.cwiseAbs().maxCoeff() == 0.0) return;
  Eigen::SparseLU<SparseMatrix> lu(K_);
  if (lu.info() != Eigen::Success) throw InputError("track: the stiffness matrix is singular (no quasi-static initial state)");
  Vector f = Vector::Zero(dofCount());
  f.tail(viaduct_->dofCount()) = viaduct_->stiffness() * qv;
  q = lu.solve(f);
  f.tail(viaduct_->dofCount()) = viaduct_->stiffness() * vv;
  v = lu.solve(f);
}

void TrackStructureModel::setDeckStateLoad(const bridge::DeckStateLoad* load) {
  if (load && !viaduct_) throw std::logic_error("TrackStructureModel::setDeckStateLoad: the track is not on a viaduct");
  if (viaduct_) viaduct_->setStateLoad(load);
}

void TrackStructureModel::addStaticDeckLoad(double t, VectorCRef q, Vector& f) const {
  const bridge::DeckStateLoad* load = viaduct_ ? viaduct_->stateLoad() : nullptr;
  if (!load) return;
  const Index nv = viaduct_->dofCount();
  found_f_.setZero();
  load->addStaticLoad(t, q.tail(nv), found_f_);
  f.tail(nv) += found_f_;
}

void TrackStructureModel::staticEquilibrium(double t, Vector& q) const {
  if (!viaduct_ || !viaduct_->stateLoad()) return;
  Eigen::SparseLU<SparseMatrix> lu(K_);
  if (lu.info() != Eigen::Success) throw InputError("track: the stiffness matrix is singular (no static equilibrium under the deck's wind)");
  // As ViaductModel::staticEquilibrium: the load depends on q through the girders' twist only,
  // its derivative is small next to the torsional stiffness, the iteration contracts fast; no
  // convergence means static divergence, which the case must not hide.
  // Stopped at the solve's round-off: with the slabs on their stiff mortar K's condition is far
  // above the bare girders', so the last bits of f_s(q) come back amplified and the change
  // settles at a floor above 1e-14 (the 8-car case's window: never below it in 200 iterations).
  // Converged when the change is below 1e-12 of the state, or stops falling while below 1e-9 of
  // it [chosen: the contraction is ≈ 1e-5 per iteration, so a genuine iteration gets there in a
  // few steps; a diverging one grows past 1e-9 and ends in the error below].
  const Vector q0 = q;
  Vector f(dofCount());
  double previous = std::numeric_limits<double>::infinity();
  for (int it = 0; it < 200; ++it) {
    f.setZero();
    addStaticDeckLoad(t, q, f);
    const Vector next = q0 + lu.solve(f);
    const double change = (next - q).lpNorm<Eigen::Infinity>(), size = next.lpNorm<Eigen::Infinity>();
    q = next;
    if (change <= 1e-12 * size || size == 0.0) return;
    if (change >= previous && change <= 1e-9 * size) return;
    previous = change;
  }
  throw SolverError("track_structure", t, 0, "the static equilibrium under the deck's mean wind did not converge in 200 fixed-point iterations (torsional divergence of the deck?)");
}

void TrackStructureModel::assembleFastenerLoads() {
  // SlabFe's applied load is its fastener loads (its own base motion is not used here).
  for (int j = 0; j < config_.slab_count; ++j) {
    slab_f_.setZero();
    slabs_[j]->appliedLoad(0.0, zero_slab_, zero_slab_, slab_f_);
    fastener_load_.segment(slabOffset(j), slab_dofs_) = slab_f_;
  }
}

void TrackStructureModel::appliedLoad(double t, VectorCRef q, VectorCRef v, Vector& f) const {
  f.head(foundation_offset_) += fastener_load_;
  if (viaduct_) {
    const Index nv = viaduct_->dofCount();
    found_f_.setZero();
    viaduct_->appliedLoad(t, q.tail(nv), v.tail(nv), found_f_);
    f.tail(nv) += found_f_;
  }
}

void TrackStructureModel::setFastenerLoad(int rail, std::size_t support, const slab::FastenerLoad& load) {
  const std::size_t count = static_cast<std::size_t>(config_.slab.fasteners.count);
  slabs_.at(support / count)->setFastenerLoad(static_cast<std::size_t>(rail) * count + support % count, load);
}

slab::SlabPointMotion TrackStructureModel::seatMotion(int rail, std::size_t support, VectorCRef q, VectorCRef v) const {
  const std::size_t count = static_cast<std::size_t>(config_.slab.fasteners.count);
  const int j = static_cast<int>(support / count);
  const Index o = slabOffset(j);
  return slabs_.at(j)->fastenerMotion(static_cast<std::size_t>(rail) * count + support % count, q.segment(o, slab_dofs_),
                                     v.segment(o, slab_dofs_));
}

void TrackStructureModel::mortarGap(int j, VectorCRef q, VectorCRef v) const {
  // Vertical mortar compression at every node of slab j: base − slab, and its rate, into rel_.
  const slab::SlabFe& s = *slabs_[j];
  const Index nf = dofCount() - foundation_offset_;
  rel_.noalias() = t_z_[j] * q.tail(nf);
  rel_v_.noalias() = t_z_[j] * v.tail(nf);
  const Index o = slabOffset(j);
  for (std::size_t a = 0; a < s.nodeCount(); ++a) {
    const Index i = static_cast<Index>(a);
    rel_(i) -= q(o + s.dof(a, slab::kW));
    rel_v_(i) -= v(o + s.dof(a, slab::kW));
  }
}

double TrackStructureModel::maxMortarPressure(VectorCRef q, VectorCRef v) const {
  const slab::MortarLayer& ml = config_.slab.mortar;
  double pmax = 0.0;
  for (int j = 0; j < config_.slab_count; ++j) {
    mortarGap(j, q, v);
    pmax = std::max(pmax, (ml.vertical_stiffness * rel_ + ml.vertical_damping * rel_v_).maxCoeff());
  }
  return pmax;
}

double TrackStructureModel::mortarVerticalForce(VectorCRef q, VectorCRef v) const {
  const slab::MortarLayer& ml = config_.slab.mortar;
  double total = 0.0;
  for (int j = 0; j < config_.slab_count; ++j) {
    mortarGap(j, q, v);
    // Consistent nodal forces A·(k Δw + c Δẇ); their sum is the layer's total force.
    total += (slabs_[j]->nodalAreaMatrix() * (ml.vertical_stiffness * rel_ + ml.vertical_damping * rel_v_)).sum();
  }
  return total;
}

double TrackStructureModel::mortarLongitudinalForce(VectorCRef q, VectorCRef v) const {
  // Per slab: A·(k_h Δu + c_h Δu̇), Δu = slab − base (the force the slab pushes its base with).
  const slab::MortarLayer& ml = config_.slab.mortar;
  const Index nf = dofCount() - foundation_offset_;
  double total = 0.0;
  for (int j = 0; j < config_.slab_count; ++j) {
    const slab::SlabFe& s = *slabs_[j];
    rel_.noalias() = t_x_[j] * q.tail(nf);
    rel_v_.noalias() = t_x_[j] * v.tail(nf);
    const Index o = slabOffset(j);
    for (std::size_t a = 0; a < s.nodeCount(); ++a) {
      const Index i = static_cast<Index>(a);
      rel_(i) = q(o + s.dof(a, slab::kU)) - rel_(i);
      rel_v_(i) = v(o + s.dof(a, slab::kU)) - rel_v_(i);
    }
    total += (s.nodalAreaMatrix() * (ml.horizontal_stiffness * rel_ + ml.horizontal_damping * rel_v_)).sum();
  }
  return total;
}

double TrackStructureModel::subgradeLongitudinalReaction(VectorCRef q, VectorCRef v) const {
  double total = 0.0;
  for (std::size_t k = 0; k < bases_.size(); ++k) {
    const Index o = baseOffset(static_cast<int>(k));
    total += bases_[k]->mortarTotalForce(q.segment(o, base_dofs_), v.segment(o, base_dofs_)).x();
  }
  return total;
}

double TrackStructureModel::foundationLongitudinalReaction(VectorCRef q, VectorCRef v) const {
  double total = subgradeLongitudinalReaction(q, v);
  if (viaduct_) {
    const Index nv = viaduct_->dofCount();
    for (std::size_t b = 0; b < viaduct_->bearingCount(); ++b) total += viaduct_->bearingLongitudinalForce(b, q.tail(nv));
  }
  return total;
}

double TrackStructureModel::foundationVerticalReaction(VectorCRef q, VectorCRef v, double t) const {
  const Index nf = dofCount() - foundation_offset_;
  double total = 0.0;
  if (viaduct_) {
    const Index nv = viaduct_->dofCount();
    for (std::size_t b = 0; b < viaduct_->bearingCount(); ++b) total += viaduct_->bearingVerticalForce(b, q.tail(nv), v.tail(nv), t);
  }
  for (std::size_t k = 0; k < bases_.size(); ++k) {
    const Index o = baseOffset(static_cast<int>(k));
    total -= bases_[k]->mortarTotalForce(q.segment(o, base_dofs_), v.segment(o, base_dofs_)).z();
  }
  (void)nf;
  return total;
}

// ---------------------------------------------------------------------------------------

void TrackStructureModel::restingSlabState(int j, VectorCRef fq, VectorCRef fv, Eigen::Ref<Vector> q, Eigen::Ref<Vector> v) const {
  const slab::SlabFe& s = *slabs_.at(j);
  q.setZero();
  v.setZero();
  const int slab_dof[3] = {slab::kU, slab::kV, slab::kW};
  for (int d = 0; d < 3; ++d) {
    const SparseMatrix T = interpolation(j, d);
    const Vector bq = T * fq, bv = T * fv;
    for (std::size_t a = 0; a < s.nodeCount(); ++a) {
      q(s.dof(a, slab_dof[d])) = bq(static_cast<Index>(a));
      v(s.dof(a, slab_dof[d])) = bv(static_cast<Index>(a));
    }
  }
}

TrackStructure::TrackStructure(std::string name, const TrackConfig& config, const bridge::ViaductConfig* viaduct)
    : Component(std::move(name)) {
  if (viaduct && config.foundation != Foundation::kEmbankment) viaduct_config_ = *viaduct;
  rebuild(config, spanWindowFor(config));
}

bridge::SpanRange TrackStructure::spanWindowFor(const TrackConfig& c) const {
  if (!viaduct_config_) return {};
  if (!c.window.sliding || !c.window.span_window) return {0, viaduct_config_->spans.size()};
  return bridge::spanWindow(*viaduct_config_, c.start, c.windowLength(), c.window.boundary_spans);
}

void TrackStructure::rebuild(const TrackConfig& config, bridge::SpanRange spans) {
  integrator_.reset();
  spans_ = spans;
  model_ = std::make_unique<TrackStructureModel>(config, viaduct_config_ ? &*viaduct_config_ : nullptr, spans);
  if (ground_) model_->setGroundMotion(*ground_);
  if (deck_load_) {
    deck_load_->attach(*model_->viaduct());
    model_->setDeckStateLoad(deck_load_);
  }
  integrator_ = std::make_unique<StructuralIntegrator>(name(), *model_, config.integrator);
}

void TrackStructure::setGroundMotion(bridge::GroundExcitation e) {
  model_->setGroundMotion(e);
  ground_ = std::move(e);
}

void TrackStructure::setDeckStateLoad(bridge::DeckStateLoad* load) {
  if (load && !hasDeck()) throw std::logic_error("TrackStructure::setDeckStateLoad: the track is not on a viaduct");
  if (load) load->attach(*model_->viaduct());
  model_->setDeckStateLoad(load);
  deck_load_ = load;
  // The integrator's stage solver treats a state-dependent load differently (Newton on it).
  integrator_ = std::make_unique<StructuralIntegrator>(name(), *model_, model_->config().integrator);
}

void TrackStructure::shiftWindow(double t, int slabs) {
  const Vector q_old = displacement(), v_old = velocity();
  carried_ += integrator_->statistics();
  integrator_.reset();
  const std::unique_ptr<const TrackStructureModel> old_model = std::move(model_);  // kept until the state is mapped
  const TrackStructureModel& old = *old_model;
  const int n = old.slabCount();
  const Index ns = old.slabDofs(), fo = old.foundationOffset();
  const Index nb = old.viaduct() ? 0 : (old.dofCount() - fo) / n;  // base plate DOFs per slab
  TrackConfig c = old.config();
  c.start += slabs * c.slabPitch();
  rebuild(c, spanWindowFor(c));
  const TrackStructureModel& m = *model_;
  Vector q = Vector::Zero(m.dofCount()), v = Vector::Zero(m.dofCount());
  const Index nf = m.dofCount() - fo;
  if (old.viaduct()) {
    // Girders and piers: the DOFs both span windows hold keep their state; an entering span
    // (and its new pier) starts at rest, or under an earthquake in the quasi-static state that
    // follows the ground at t (the absolute formulation's rest, as at t0).
    const bridge::ViaductModel& vo = *old.viaduct();
    const bridge::ViaductModel& vn = *m.viaduct();
    const Index nf_old = vo.dofCount();
    std::unordered_map<std::int64_t, Index> old_dof;
    old_dof.reserve(static_cast<std::size_t>(nf_old));
    for (Index i = 0; i < nf_old; ++i) old_dof.emplace(vo.dofKey(i), i);
    std::vector<Index> entering;
    for (Index i = 0; i < nf; ++i) {
      const auto it = old_dof.find(vn.dofKey(i));
      if (it == old_dof.end()) {
        entering.push_back(i);
        continue;
      }
      q(fo + i) = q_old(fo + it->second);
      v(fo + i) = v_old(fo + it->second);
    }
    // Under the deck's mean wind the entering span starts in its static deflection (the whole
    // new window's at rest, as at t0), not undeflected: no wind step on it.
    if (!entering.empty() && (vn.hasGroundMotion() || vn.stateLoad())) {
      Vector qs, vs;
      m.initialState(t, qs, vs);
      m.staticEquilibrium(t, qs);
      for (Index i : entering) {
        q(fo + i) = qs(fo + i);
        v(fo + i) = vs(fo + i);
      }
    }
  }
  for (int j = 0; j < n; ++j) {
    const int src = j + slabs;
    if (src >= 0 && src < n) {
      q.segment(m.slabOffset(j), ns) = q_old.segment(old.slabOffset(src), ns);
      v.segment(m.slabOffset(j), ns) = v_old.segment(old.slabOffset(src), ns);
      if (!old.viaduct()) {
        q.segment(fo + j * nb, nb) = q_old.segment(fo + src * nb, nb);
        v.segment(fo + j * nb, nb) = v_old.segment(fo + src * nb, nb);
      }
    }
  }
  // Entering slabs rest on their foundation (after the foundation part is in place).
  for (int j = 0; j < n; ++j) {
    const int src = j + slabs;
    if (src >= 0 && src < n) continue;
    m.restingSlabState(j, q.tail(nf), v.tail(nf), q.segment(m.slabOffset(j), ns), v.segment(m.slabOffset(j), ns));
  }
  integrator_->reinit(t, q, v, integrator_->consistentAcceleration(t, q, v));
}

const bridge::ViaductConfig& TrackStructure::deckConfig() const {
  if (!hasDeck()) throw std::logic_error("TrackStructure::deckConfig: the track is not on a viaduct");
  return *viaduct_config_;
}

const bridge::GroundExcitation* TrackStructure::deckGroundExcitation() const {
  const bridge::ViaductModel* b = model_->viaduct();
  return b && b->hasGroundMotion() ? &b->groundExcitation() : nullptr;
}

bridge::DeckMotion TrackStructure::deckMotionAt(double x, int derivative) const {
  const bridge::ViaductModel& b = *model_->viaduct();
  // Outside the span window the unmodelled spans carry no dynamic state of their own: at rest in
  // the static position (zero), riding with the ground (the entering span's quasi-static state
  // under uniform excitation is this rigid translation).
  if (x < b.deckStart() || x > b.deckEnd()) return groundMotionAt(x, derivative);
  const auto y = derivative == 0 ? displacement() : derivative == 1 ? velocity() : acceleration();
  // The foundation's DOFs are the viaduct's, last in the state.
  return b.deckMotion(x, y.tail(b.dofCount()), time(), derivative);
}

void TrackStructure::initialize(double t0) {
  Vector q, v;
  model_->initialState(t0, q, v);
  model_->staticEquilibrium(t0, q);  // under the deck's mean wind, if it has one (the preload includes it too)
  integrator_->reinit(t0, q, v, integrator_->consistentAcceleration(t0, q, v));
}

void TrackStructure::resetState(double t, const Vector& q, const Vector& v) {
  if (q.size() != model_->dofCount() || v.size() != model_->dofCount())
    throw std::invalid_argument("TrackStructure::resetState: state size differs from the model's " + std::to_string(model_->dofCount()));
  model_->assembleFastenerLoads();
  integrator_->reinit(t, q, v, integrator_->consistentAcceleration(t, q, v));
}

void TrackStructure::beginSegment(double t) {
  integrator_->restart(t);
}

void TrackStructure::advance(double t, double h) {
  // Every substructure_interval macro steps, from its own time: the pending steps are counted from
  // the integrator's time (as the catenary does), so a checkpoint holds the count and the
  // scheduler may make the one call early (Component::advanceInterval).
  const int every = model_->config().substructure_interval;
  if (every > 1 && std::llround((t + h - integrator_->time()) / h) < every) return;
  model_->assembleFastenerLoads();  // the loads of this interval's exchange
  integrator_->advanceTo(t + h);
}

void TrackStructure::declareOutputs(OutputRecorder& out) {
  const std::string p = name() + "/";
  series_seat_ = out.declare({p + "seat_vertical_displacement_min", "m",
                              "Most depressed slab seat (vertical displacement, up positive) on each rail", {"left", "right"}});
  series_pressure_ = out.declare({p + "mortar_pressure_max", "Pa", "Largest CA-mortar compression stress over all slab nodes", {"p"}});
  series_mortar_ = out.declare({p + "mortar_vertical_force", "N", "Total vertical force of the mortar layers on the foundation (downward positive)", {"f"}});
  series_reaction_ = out.declare({p + "foundation_vertical_reaction", "N",
                                  "Sum of the bearings' vertical forces (viaduct) or of the subgrade reaction (embankment), compression positive", {"f"}});
  series_reaction_x_ = out.declare({p + "foundation_longitudinal_reaction", "N",
                                    "Sum of the girders' bearings' longitudinal forces on their supports (viaduct) or of the subgrade's (embankment), + forward"
                                    , {"f"}});
  if (viaduct_config_) {
    // One column per support of the configured viaduct (fixed chainages; 0 outside the span window).
    std::vector<std::string> sup;
    for (std::size_t j = 0; j <= viaduct_config_->spans.size(); ++j) sup.push_back("support_" + std::to_string(j));
    series_bearing_x_ = out.declare({p + "bearing_longitudinal_force", "N",
                                     "Longitudinal force the girders' bearings pass to each support (abutment or pier head; the fixed bearings, the sliding ones are frictionless), + forward; a span window's end support counts its modelled girder only",
                                     sup});
    // One column per span of the configured viaduct (fixed chainages; 0 outside the span window).
    std::vector<std::string> cols;
    for (std::size_t s = 0; s < viaduct_config_->spans.size(); ++s) cols.push_back("span_" + std::to_string(s + 1));
    series_midspan_ = out.declare({p + "midspan_displacement", "m", "Vertical displacement of the girder axis at each midspan (absolute)", cols});
    series_midspan_y_ = out.declare({p + "midspan_lateral_displacement", "m", "Lateral displacement of the girder axis at each midspan (absolute)", cols});
    series_spans_ = out.declare({p + "span_window", "m", "Chainages of the first modelled span's start and the last one's end (the span window)", {"start", "end"}});
  }
  row_.assign(2 * std::max<std::size_t>(2, viaduct_config_ ? viaduct_config_->spans.size() + 1 : 0), 0.0);
}

void TrackStructure::recordOutputs(OutputRecorder& out) {
  const auto q = displacement();
  const auto v = velocity();
  double seat[2] = {0.0, 0.0};
  for (int r = 0; r < 2; ++r)
    for (std::size_t s = 0; s < model_->supportCount(); ++s) seat[r] = std::min(seat[r], model_->seatMotion(r, s, q, v).vertical);
  out.record(series_seat_, std::span<const double>(seat, 2));
  const double p = model_->maxMortarPressure(q, v);
  out.record(series_pressure_, std::span<const double>(&p, 1));
  const double fm = model_->mortarVerticalForce(q, v);
  out.record(series_mortar_, std::span<const double>(&fm, 1));
  const double fr = model_->foundationVerticalReaction(q, v, time());
  out.record(series_reaction_, std::span<const double>(&fr, 1));
  const double fx = model_->foundationLongitudinalReaction(q, v);
  out.record(series_reaction_x_, std::span<const double>(&fx, 1));
  if (const auto* b = model_->viaduct()) {
    const std::size_t supports = viaduct_config_->spans.size() + 1;
    std::fill(row_.begin(), row_.begin() + static_cast<std::ptrdiff_t>(supports), 0.0);
    for (std::size_t k = 0; k < b->bearingCount(); ++k)
      row_[spans_.first + b->bearingSupport(k)] += b->bearingLongitudinalForce(k, q.tail(b->dofCount()));
    out.record(series_bearing_x_, std::span<const double>(row_.data(), supports));
  }
  if (const auto* b = model_->viaduct()) {
    const Index nf = b->dofCount();
    const std::size_t n = viaduct_config_->spans.size(), first = spans_.first;
    std::fill(row_.begin(), row_.begin() + static_cast<std::ptrdiff_t>(2 * n), 0.0);
    for (std::size_t s = 0; s < b->spanCount(); ++s) {
      const double x = 0.5 * (b->spanStart(s) + b->spanEnd(s));
      const bridge::DeckMotion m = b->deckMotion(x, q.tail(nf), time());
      row_[first + s] = m.displacement.z();
      row_[n + first + s] = m.displacement.y();
    }
    out.record(series_midspan_, std::span<const double>(row_.data(), n));
    out.record(series_midspan_y_, std::span<const double>(row_.data() + n, n));
    const double extent[2] = {b->deckStart(), b->deckEnd()};
    out.record(series_spans_, std::span<const double>(extent, 2));
  }
}

void TrackStructure::saveState(StateArchive& archive) const {
  archive.putReal(name() + "/window_start", windowStart());
  const std::int64_t spans[2] = {static_cast<std::int64_t>(spans_.first), static_cast<std::int64_t>(spans_.count)};
  archive.putInts(name() + "/span_window", spans);
  integrator_->saveState(archive, name() + "/");
}

void TrackStructure::loadState(const StateArchive& archive) {
  // A sliding window: rebuild at the checkpoint's position first.
  const double start = archive.real(name() + "/window_start");
  const std::vector<std::int64_t>& sw = archive.ints(name() + "/span_window", 2);
  const bridge::SpanRange spans{static_cast<std::size_t>(sw[0]), static_cast<std::size_t>(sw[1])};
  if (start != windowStart() || !(spans == spans_)) {
    TrackConfig c = model_->config();
    c.start = start;
    rebuild(c, spans);
  }
  integrator_->loadState(archive, name() + "/");
}

}  // namespace hstsim::track
