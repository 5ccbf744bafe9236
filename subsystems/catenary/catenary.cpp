#include <cmath>
#include "subsystems/catenary/catenary.hpp"

#include <algorithm>
#include <cstdio>

namespace hstsim::catenary {

Catenary::Catenary(std::string name, const CatenaryConfig& config, const wind::WindField* wind)
    : Component(std::move(name)), model_(config, wind), q_static_(model_.staticEquilibrium()),
      integrator_(std::make_unique<StructuralIntegrator>(this->name(), model_, config.integrator)), advance_interval_(config.advance_interval) {
  for (std::size_t j = 0; j < model_.supportCount(); ++j)
    if (model_.supportHasSteadyArm(j)) arm_supports_.push_back(j);
}

void Catenary::initialize(double t0) {
  const Vector zero = Vector::Zero(model_.dofCount());
  integrator_->reinit(t0, q_static_, zero, integrator_->consistentAcceleration(t0, q_static_, zero));
}

void Catenary::beginSegment(double t) {
  integrator_->restart(t);
}

void Catenary::advance(double t, double h) {
  // Every advance_interval macro steps (the integrator's own time is the catenary's state: the
  // count of pending steps needs no counter of its own, and a checkpoint holds it).
  if (advance_interval_ > 1 && std::llround((t + h - integrator_->time()) / h) < advance_interval_) return;
  integrator_->advanceTo(t + h);
}

double Catenary::contactWireUplift(double x) const {
  return model_.contactWirePosition(x, displacement()).z() - model_.contactWirePosition(x, q_static_).z();
}

void Catenary::declareOutputs(OutputRecorder& out) {
  char buf[64];
  std::vector<std::string> arms, mids, droppers;
  for (std::size_t j : arm_supports_) {
    std::snprintf(buf, sizeof buf, "support_%zu_x_%.2f", j, model_.supportChainages()[j]);
    arms.push_back(buf);
  }
  for (std::size_t s = 0; s < model_.spanCount(); ++s) mids.push_back("span_" + std::to_string(s + 1));
  for (std::size_t i = 0; i < model_.dropperCount(); ++i) {
    std::snprintf(buf, sizeof buf, "dropper_%zu_x_%.2f", i + 1, model_.dropperChainage(i));
    droppers.push_back(buf);
  }
  const std::string p = name() + "/";
  series_arm_ = out.declare({p + "steady_arm_uplift", "m", "Contact-wire uplift at each steady arm, from the static equilibrium", arms});
  series_mid_ = out.declare({p + "midspan_uplift", "m", "Contact-wire uplift at the node nearest each midspan, from the static equilibrium", mids});
  series_dropper_ = out.declare({p + "dropper_force", "N", "Dropper forces (tension positive, static part included; 0 = slack)", droppers});
  series_slack_ = out.declare({p + "dropper_slack_count", "-", "Number of slack droppers", {"count"}});
  if (record_contact_force_)
    series_contact_ = out.declare({p + "contact_force", "N", "Vertical force of the pantographs on this section's contact wire (all strips)", {"force"}});
  row_.assign(std::max({arm_supports_.size(), model_.spanCount(), model_.dropperCount(), std::size_t{1}}), 0.0);
}

void Catenary::recordOutputs(OutputRecorder& out) {
  const auto q = displacement();
  for (std::size_t k = 0; k < arm_supports_.size(); ++k) {
    const Index i = model_.steadyArmDof(arm_supports_[k]);
    row_[k] = q(i) - q_static_(i);
  }
  out.record(series_arm_, std::span<const double>(row_.data(), arm_supports_.size()));
  for (std::size_t s = 0; s < model_.spanCount(); ++s) {
    const Index i = model_.midspanContactDof(s);
    row_[s] = q(i) - q_static_(i);
  }
  out.record(series_mid_, std::span<const double>(row_.data(), model_.spanCount()));
  double slack = 0;
  for (std::size_t i = 0; i < model_.dropperCount(); ++i) {
    row_[i] = model_.dropperForce(i, q);
    if (model_.dropperSlack(i, q)) slack += 1;
  }
  out.record(series_dropper_, std::span<const double>(row_.data(), model_.dropperCount()));
  out.record(series_slack_, std::span<const double>(&slack, 1));
  if (record_contact_force_) {
    double f = 0;
    for (const WireLoad& l : model_.contactLoads()) f += l.force.z();
    out.record(series_contact_, std::span<const double>(&f, 1));
  }
}

void Catenary::saveState(StateArchive& archive) const {
  const std::string p = name() + "/";
  integrator_->saveState(archive, p);
}

void Catenary::loadState(const StateArchive& archive) {
  const std::string p = name() + "/";
  integrator_->loadState(archive, p);
}

}  // namespace hstsim::catenary

namespace hstsim::catenary {

std::vector<FieldMesh> Catenary::fieldMeshes() const {
  FieldMesh m;
  m.name = name();  // "catenary", or "catenary_k" for tension section k
  m.description = "Contact wire and messenger (polylines through the nodes) and droppers";
  m.cell_type = FieldMesh::CellType::kLine;
  const std::size_t n = model_.nodeCount();
  for (int wire : {kContactWire, kMessenger})
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3d p = model_.nodeReferencePosition(wire, i);
      m.points.insert(m.points.end(), {p(0), p(1), p(2)});
    }
  for (int wire = 0; wire < 2; ++wire)
    for (std::size_t i = 0; i + 1 < n; ++i) m.cells.insert(m.cells.end(), {static_cast<int>(wire * n + i), static_cast<int>(wire * n + i + 1)});
  for (std::size_t d = 0; d < model_.dropperCount(); ++d) {
    const int node = static_cast<int>(model_.dropperNode(d));
    m.cells.insert(m.cells.end(), {node, static_cast<int>(n) + node});
  }
  return {m};
}

void Catenary::fieldDisplacement(std::size_t, std::span<double> out) const {
  const std::size_t n = model_.nodeCount();
  const auto q = displacement();
  std::size_t k = 0;
  for (int wire : {kContactWire, kMessenger})
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3d p = model_.nodePosition(wire, i, q) - model_.nodeReferencePosition(wire, i);
      out[k++] = p(0);
      out[k++] = p(1);
      out[k++] = p(2);
    }
}

}  // namespace hstsim::catenary
