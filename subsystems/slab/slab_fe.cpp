#include "subsystems/slab/slab_fe.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "hstsim/core/error.hpp"

namespace hstsim::slab {

SlabFe::SlabFe(const SlabConfig& config) : config_(config) {
  validate(config_);
  material_.youngs_modulus = config_.youngs_modulus;
  material_.poisson = config_.poisson;
  material_.thickness = config_.thickness;
  material_.density = config_.density;
  material_.shear_factor = config_.shear_factor;
  assemble();
}

Quad SlabFe::elementQuad(std::size_t e) const {
  Quad q;
  for (int i = 0; i < 4; ++i) q.row(i) = node_xy_[elements_.at(e)[i]].transpose();
  return q;
}

void SlabFe::assemble() {
  const SlabConfig& c = config_;
  const int nx = c.mesh.elements_length, ny = c.mesh.elements_width;
  const double dx = c.length / nx, dy = c.width / ny;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) node_xy_.emplace_back(c.start + i * dx, -0.5 * c.width + j * dy);
  auto node = [&](int i, int j) { return static_cast<std::size_t>(i + (nx + 1) * j); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) elements_.push_back({node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)});

  const Index n = static_cast<Index>(node_xy_.size()) * kDofsPerNode;
  const Index nn = static_cast<Index>(node_xy_.size());
  TripletAssembler K(n), M(n), A(nn);
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    const Quad xy = elementQuad(e);
    const auto& en = elements_[e];
    std::vector<Index> bend(12), memb(8), nodes(4);
    for (int i = 0; i < 4; ++i) {
      bend[3 * i] = dof(en[i], kW);
      bend[3 * i + 1] = dof(en[i], kThetaX);
      bend[3 * i + 2] = dof(en[i], kThetaY);
      memb[2 * i] = dof(en[i], kU);
      memb[2 * i + 1] = dof(en[i], kV);
      nodes[i] = static_cast<Index>(en[i]);
    }
    K.addBlock(bend, plateStiffness(xy, material_));
    M.addBlock(bend, plateMass(xy, material_));
    K.addBlock(memb, membraneStiffness(xy, material_));
    M.addBlock(memb, membraneMass(xy, material_));
    A.addBlock(nodes, areaMatrix(xy));
  }
  Ks_ = K.build();
  M_ = M.build();
  area_ = A.build();

  // Mortar: ∫ k N Nᵀ dA on w (vertical) and on u, v (horizontal), to the base.
  TripletAssembler Km(n), Cm(n);
  for (int col = 0; col < area_.outerSize(); ++col)
    for (SparseMatrix::InnerIterator it(area_, col); it; ++it) {
      const auto a = static_cast<std::size_t>(it.row()), b = static_cast<std::size_t>(it.col());
      const double v = it.value();
      Km.add(dof(a, kW), dof(b, kW), c.mortar.vertical_stiffness * v);
      Cm.add(dof(a, kW), dof(b, kW), c.mortar.vertical_damping * v);
      for (int d : {kU, kV}) {
        Km.add(dof(a, d), dof(b, d), c.mortar.horizontal_stiffness * v);
        Cm.add(dof(a, d), dof(b, d), c.mortar.horizontal_damping * v);
      }
    }
  K_ = Ks_ + Km.build();
  K_.makeCompressed();
  SparseMatrix cs(n, n);
  if (c.damping.ratio > 0) {
    const auto [alpha, beta] = rayleighCoefficients(c.damping.frequencies[0], c.damping.ratio,
                                                    c.damping.frequencies[1], c.damping.ratio);
    cs = rayleighDamping(M_, Ks_, alpha, beta);
  }
  C_ = cs + Cm.build();
  C_.makeCompressed();

  // Fasteners: rail 0 (left, +y) first.
  const double x0 = c.start + c.fastenerOffset();
  for (int rail = 0; rail < 2; ++rail)
    for (int k = 0; k < c.fasteners.count; ++k) {
      FastenerPoint p;
      p.rail = rail;
      p.index = k;
      p.x = x0 + k * c.fasteners.spacing;
      p.y = (rail == 0 ? 0.5 : -0.5) * c.fasteners.gauge;
      p.element = locate(p.x, p.y, p.r, p.s);
      fasteners_.push_back(p);
    }
  const bool point = c.fasteners.seat_length <= 0 || c.fasteners.seat_width <= 0;
  const int ns = point ? 1 : 4;
  seat_per_fastener_ = static_cast<std::size_t>(ns * ns);
  for (const FastenerPoint& p : fasteners_)
    for (int b = 0; b < ns; ++b)
      for (int a = 0; a < ns; ++a) {
        SeatPoint sp;
        const double x = point ? p.x : p.x + c.fasteners.seat_length * ((a + 0.5) / ns - 0.5);
        const double y = point ? p.y : p.y + c.fasteners.seat_width * ((b + 0.5) / ns - 0.5);
        sp.element = locate(x, y, sp.r, sp.s);
        sp.weight = 1.0 / (ns * ns);
        seat_points_.push_back(sp);
      }
  loads_.assign(fasteners_.size(), FastenerLoad{});
  base_.assign(node_xy_.size(), MortarBaseMotion{});
  base_load_ = Vector::Zero(n);
  rel_ = rel_v_ = tmp_ = tmp_v_ = Vector::Zero(nn);
  reaction_scratch_.assign(3 * node_xy_.size(), 0.0);
}

std::size_t SlabFe::locate(double x, double y, double& r, double& s) const {
  const SlabConfig& c = config_;
  const int nx = c.mesh.elements_length, ny = c.mesh.elements_width;
  const double lx = x - c.start, ly = y + 0.5 * c.width;
  constexpr double tol = 1e-9;
  if (lx < -tol || lx > c.length + tol || ly < -tol || ly > c.width + tol) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "slab: point (x = %.6g m, y = %.6g m) lies outside the slab", x, y);
    throw std::out_of_range(buf);
  }
  const int i = std::clamp(static_cast<int>(std::floor(lx / (c.length / nx))), 0, nx - 1);
  const int j = std::clamp(static_cast<int>(std::floor(ly / (c.width / ny))), 0, ny - 1);
  const std::size_t e = static_cast<std::size_t>(i + nx * j);
  mapToLocal(elementQuad(e), x, y, r, s);
  r = std::clamp(r, -1.0, 1.0);
  s = std::clamp(s, -1.0, 1.0);
  return e;
}

std::span<const SeatPoint> SlabFe::seatPoints(std::size_t j) const {
  if (j >= fasteners_.size()) throw std::out_of_range("slab: no fastener " + std::to_string(j));
  return std::span<const SeatPoint>(seat_points_).subspan(j * seat_per_fastener_, seat_per_fastener_);
}

void SlabFe::addFastenerForce(std::size_t j, const FastenerLoad& load, Vector& f) const {
  // The seat is on the top surface z = +t/2: a lateral force there also twists the mid-plane
  // by −(t/2)·F_y about +x, a longitudinal one bends it by +(t/2)·F_x about +y.
  const double mx = load.moment - 0.5 * config_.thickness * load.lateral;
  const double my = 0.5 * config_.thickness * load.longitudinal;
  for (const SeatPoint& sp : seatPoints(j)) {
    const Eigen::Vector4d nsh = sp.weight * shapeFunctions(sp.r, sp.s);
    const auto& en = elements_[sp.element];
    for (int i = 0; i < 4; ++i) {
      f(dof(en[i], kW)) += nsh(i) * load.vertical;
      f(dof(en[i], kV)) += nsh(i) * load.lateral;
      f(dof(en[i], kThetaX)) += nsh(i) * mx;
      f(dof(en[i], kU)) += nsh(i) * load.longitudinal;
      f(dof(en[i], kThetaY)) += nsh(i) * my;
    }
  }
}

SlabPointMotion SlabFe::fastenerMotion(std::size_t j, VectorCRef q, VectorCRef v) const {
  const double h = 0.5 * config_.thickness;
  SlabPointMotion m;
  for (const SeatPoint& sp : seatPoints(j)) {
    const Eigen::Vector4d nsh = sp.weight * shapeFunctions(sp.r, sp.s);
    const auto& en = elements_[sp.element];
    for (int i = 0; i < 4; ++i) {
      const double ni = nsh(i);
      m.vertical += ni * q(dof(en[i], kW));
      m.lateral += ni * (q(dof(en[i], kV)) - h * q(dof(en[i], kThetaX)));
      m.roll += ni * q(dof(en[i], kThetaX));
      m.pitch += ni * q(dof(en[i], kThetaY));
      m.vertical_velocity += ni * v(dof(en[i], kW));
      m.lateral_velocity += ni * (v(dof(en[i], kV)) - h * v(dof(en[i], kThetaX)));
      m.roll_velocity += ni * v(dof(en[i], kThetaX));
      m.pitch_velocity += ni * v(dof(en[i], kThetaY));
      m.longitudinal += ni * (q(dof(en[i], kU)) + h * q(dof(en[i], kThetaY)));
      m.longitudinal_velocity += ni * (v(dof(en[i], kU)) + h * v(dof(en[i], kThetaY)));
    }
  }
  return m;
}

void SlabFe::setFastenerLoads(std::span<const FastenerLoad> loads) {
  if (loads.size() != loads_.size())
    throw std::invalid_argument("slab: setFastenerLoads needs " + std::to_string(loads_.size()) + " loads, got " +
                                std::to_string(loads.size()));
  std::copy(loads.begin(), loads.end(), loads_.begin());
}

void SlabFe::setBaseMotion(std::span<const MortarBaseMotion> base) {
  if (base.size() != base_.size())
    throw std::invalid_argument("slab: setBaseMotion needs " + std::to_string(base_.size()) + " nodes, got " +
                                std::to_string(base.size()));
  std::copy(base.begin(), base.end(), base_.begin());
  updateBaseLoad();
}

void SlabFe::updateBaseLoad() {
  const MortarLayer& m = config_.mortar;
  base_load_.setZero();
  const std::size_t nn = node_xy_.size();
  auto apply = [&](double MortarBaseMotion::*d, double MortarBaseMotion::*dv, double k, double c, int slab_dof) {
    for (std::size_t i = 0; i < nn; ++i) {
      rel_(static_cast<Index>(i)) = base_[i].*d;
      rel_v_(static_cast<Index>(i)) = base_[i].*dv;
    }
    tmp_.noalias() = area_ * rel_;
    tmp_v_.noalias() = area_ * rel_v_;
    for (std::size_t i = 0; i < nn; ++i)
      base_load_(dof(i, slab_dof)) = k * tmp_(static_cast<Index>(i)) + c * tmp_v_(static_cast<Index>(i));
  };
  apply(&MortarBaseMotion::vertical, &MortarBaseMotion::vertical_velocity, m.vertical_stiffness, m.vertical_damping, kW);
  apply(&MortarBaseMotion::lateral, &MortarBaseMotion::lateral_velocity, m.horizontal_stiffness, m.horizontal_damping, kV);
  apply(&MortarBaseMotion::longitudinal, &MortarBaseMotion::longitudinal_velocity, m.horizontal_stiffness,
        m.horizontal_damping, kU);
}

void SlabFe::appliedLoad(double, VectorCRef, VectorCRef, Vector& f) const {
  f += base_load_;
  for (std::size_t j = 0; j < fasteners_.size(); ++j) addFastenerForce(j, loads_[j], f);
}

void SlabFe::mortarForces(VectorCRef q, VectorCRef v, std::span<double> out) const {
  const MortarLayer& m = config_.mortar;
  const std::size_t nn = node_xy_.size();
  if (out.size() != 3 * nn) throw std::invalid_argument("slab: mortarForces needs 3 entries per node");
  auto force = [&](int slab_dof, double MortarBaseMotion::*d, double MortarBaseMotion::*dv, double k, double c, int col) {
    for (std::size_t i = 0; i < nn; ++i) {
      rel_(static_cast<Index>(i)) = q(dof(i, slab_dof)) - base_[i].*d;
      rel_v_(static_cast<Index>(i)) = v(dof(i, slab_dof)) - base_[i].*dv;
    }
    tmp_.noalias() = area_ * rel_;
    tmp_v_.noalias() = area_ * rel_v_;
    for (std::size_t i = 0; i < nn; ++i) out[3 * i + col] = k * tmp_(static_cast<Index>(i)) + c * tmp_v_(static_cast<Index>(i));
  };
  force(kU, &MortarBaseMotion::longitudinal, &MortarBaseMotion::longitudinal_velocity, m.horizontal_stiffness,
        m.horizontal_damping, 0);
  force(kV, &MortarBaseMotion::lateral, &MortarBaseMotion::lateral_velocity, m.horizontal_stiffness, m.horizontal_damping, 1);
  force(kW, &MortarBaseMotion::vertical, &MortarBaseMotion::vertical_velocity, m.vertical_stiffness, m.vertical_damping, 2);
}

Eigen::Vector3d SlabFe::mortarTotalForce(VectorCRef q, VectorCRef v) const {
  std::vector<double>& f = reaction_scratch_;
  mortarForces(q, v, f);
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < node_xy_.size(); ++i)
    for (int d = 0; d < 3; ++d) s(d) += f[3 * i + d];
  return s;
}

// ---------------------------------------------------------------------------------------

Slab::Slab(std::string name, const SlabConfig& config)
    : Component(std::move(name)), model_(config),
      integrator_(std::make_unique<StructuralIntegrator>(this->name(), model_, config.integrator)) {}

void Slab::initialize(double t0) {
  const Vector zero = Vector::Zero(model_.dofCount());
  integrator_->reinit(t0, zero, zero, integrator_->consistentAcceleration(t0, zero, zero));
}

void Slab::beginSegment(double t) {
  integrator_->restart(t);
}

void Slab::advance(double t, double h) { integrator_->advanceTo(t + h); }

void Slab::declareOutputs(OutputRecorder& out) {
  std::vector<std::string> cols;
  for (std::size_t j = 0; j < model_.fastenerCount(); ++j) {
    const FastenerPoint& p = model_.fastenerPoint(j);
    cols.push_back((p.rail == 0 ? "left_" : "right_") + std::to_string(p.index + 1));
  }
  const std::string p = name() + "/";
  series_w_ = out.declare({p + "fastener_vertical_displacement", "m", "Vertical displacement of the slab at each fastener seat (up positive)", cols});
  series_v_ = out.declare({p + "fastener_lateral_displacement", "m", "Lateral displacement of the slab top at each fastener seat (+y = left)", cols});
  series_mortar_ = out.declare({p + "mortar_force", "N", "Total force of the mortar layer on the base (x, y, z; slab pressed down gives negative z)", {"x", "y", "z"}});
  row_.assign(std::max<std::size_t>(model_.fastenerCount(), 3), 0.0);
}

void Slab::recordOutputs(OutputRecorder& out) {
  const auto q = displacement();
  const auto v = velocity();
  const std::size_t nf = model_.fastenerCount();
  for (std::size_t j = 0; j < nf; ++j) row_[j] = model_.fastenerMotion(j, q, v).vertical;
  out.record(series_w_, std::span<const double>(row_.data(), nf));
  for (std::size_t j = 0; j < nf; ++j) row_[j] = model_.fastenerMotion(j, q, v).lateral;
  out.record(series_v_, std::span<const double>(row_.data(), nf));
  const Eigen::Vector3d f = model_.mortarTotalForce(q, v);
  out.record(series_mortar_, std::span<const double>(f.data(), 3));
}

void Slab::saveState(StateArchive& archive) const {
  const std::string p = name() + "/";
  integrator_->saveState(archive, p);
}

void Slab::loadState(const StateArchive& archive) {
  const std::string p = name() + "/";
  integrator_->loadState(archive, p);
}

}  // namespace hstsim::slab
