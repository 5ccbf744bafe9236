#include "coupling/catenary_deck/strip_wire_lateral.hpp"

namespace hstsim::coupling {

StripWireLateral::StripWireLateral(std::string name, const catenary::Catenary& catenary, const bridge::DeckMotionSource* deck,
                                   std::vector<const pantograph::Pantograph*> pantographs)
    : Component(std::move(name)), catenary_(catenary), deck_(deck), pantographs_(std::move(pantographs)) {
  strip_height_ = catenary.model().config().contact_wire_height + (deck ? deck->deckConfig().load_height : 0.0);
  row_.resize(pantographs_.size());
  zero_ = Vector::Zero(catenary.model().dofCount());
}

double StripWireLateral::wireLateral(std::size_t i) const {
  const double x = pantographs_[i]->position();
  // The wire's displacement from its reference (the stagger line): its own lateral motion.
  const Eigen::Vector3d now = catenary_.model().contactWirePosition(x, catenary_.displacement());
  const Eigen::Vector3d ref = catenary_.model().contactWirePosition(x, zero_);
  return now.y() - ref.y();
}

double StripWireLateral::stripLateral(std::size_t i) const {
  if (!deck_) return 0.0;
  const double x = pantographs_[i]->position();
  const bridge::DeckMotion d = deck_->onConfiguredDeck(x) ? deck_->deckMotionAt(x, 0) : deck_->groundMotionAt(x, 0);
  return d.displacement.y() - strip_height_ * d.roll;
}

void StripWireLateral::declareOutputs(OutputRecorder& out) {
  const std::string p = name() + "/";
  std::vector<std::string> cols;
  for (const auto* pan : pantographs_) cols.push_back(pan->name());
  series_[0] = out.declare({p + "wire_lateral", "m", "Lateral displacement of the contact wire at each pantograph's head (from its reference, +y)", cols});
  series_[1] = out.declare({p + "strip_lateral", "m", "Lateral displacement of each strip, riding rigidly on the deck (or the ground) at the head's chainage", cols});
  series_[2] = out.declare({p + "relative", "m", "Wire minus strip lateral displacement at each head", cols});
}

void StripWireLateral::recordOutputs(OutputRecorder& out) {
  const std::size_t n = pantographs_.size();
  for (std::size_t i = 0; i < n; ++i) row_[i] = wireLateral(i);
  out.record(series_[0], std::span<const double>(row_.data(), n));
  for (std::size_t i = 0; i < n; ++i) row_[i] = stripLateral(i);
  out.record(series_[1], std::span<const double>(row_.data(), n));
  for (std::size_t i = 0; i < n; ++i) row_[i] = wireLateral(i) - stripLateral(i);
  out.record(series_[2], std::span<const double>(row_.data(), n));
}

}  // namespace hstsim::coupling
