#include "coupling/catenary_deck/masts_on_deck.hpp"

#include "hstsim/core/error.hpp"

namespace hstsim::coupling {

DeckMastBases::DeckMastBases(const bridge::DeckMotionSource* deck, const mast::MastConfig& config, std::vector<double> chainages)
    : deck_(deck), offset_(config.lateral_offset), base_height_(config.base_height), x_(std::move(chainages)) {
  on_deck_.resize(x_.size());
  for (std::size_t i = 0; i < x_.size(); ++i)
    on_deck_[i] = deck_ && config.foundation != mast::MastFoundation::kGround && deck_->onConfiguredDeck(x_[i]);
}

void DeckMastBases::sample(std::span<mast::MastBase> out) const {
  for (std::size_t i = 0; i < x_.size(); ++i) {
    mast::MastBase& b = out[i];
    b = mast::MastBase{};
    if (!deck_) continue;
    Eigen::Vector3d* u[3] = {&b.u, &b.v, &b.a};
    Eigen::Vector2d* tilt[3] = {&b.tilt, &b.tilt_rate, &b.tilt_acc};
    for (int k = 0; k < 3; ++k) {
      const bridge::DeckMotion d = on_deck_[i] ? deck_->deckMotionAt(x_[i], k) : deck_->groundMotionAt(x_[i], k);
      // The base point on the cross-section at (y = offset, h = base height above the centroid):
      // u_x + h·r_y, u_y − h·r_x, u_z + y·r_x; the mast's axis tilts by (r_y, −r_x). On the
      // ground the rotations are zero.
      *u[k] = d.displacement + Eigen::Vector3d(base_height_ * d.pitch, -base_height_ * d.roll, offset_ * d.roll);
      *tilt[k] = Eigen::Vector2d(d.pitch, -d.roll);
    }
  }
}

MastsOnDeck::MastsOnDeck(std::string name, const MastBaseSource& source, mast::Masts& masts, catenary::Catenary& catenary)
    : Coupling(std::move(name), 1), source_(source), masts_(masts), catenary_(catenary), bases_(masts.count()) {
  if (masts.count() != catenary.model().supportCount()) throw std::logic_error("MastsOnDeck: one mast per catenary support");
}

void MastsOnDeck::exchange(double) {
  source_.sample(bases_);
  masts_.setBaseMotion(bases_);
  for (std::size_t j = 0; j < masts_.count(); ++j) catenary_.setPoleBaseMotion(j, masts_.supportDisplacement(j), masts_.supportVelocity(j));
}

MastsAssembly buildMastsOnDeck(const mast::MastConfig& config, catenary::Catenary& catenary, const bridge::DeckMotionSource* deck,
                               std::vector<const pantograph::Pantograph*> pantographs) {
  const std::vector<double>& x = catenary.model().supportChainages();
  if (config.foundation != mast::MastFoundation::kGround && !deck)
    throw InputError("masts.foundation: deck and deck_and_ground need a viaduct (a bridge section, with or without a track on it); use foundation: ground");
  MastsAssembly a;
  auto source = std::make_unique<DeckMastBases>(deck, config, x);
  if (config.foundation == mast::MastFoundation::kDeck)
    for (std::size_t i = 0; i < x.size(); ++i)
      if (!source->onDeck(i))
        throw InputError("masts.foundation: deck, but the catenary support " + std::to_string(i) + " at x = " + std::to_string(x[i]) +
                         " m is outside the deck [" + std::to_string(deck->configuredDeckStart()) + ", " + std::to_string(deck->configuredDeckEnd()) + "] m");
  a.masts = std::make_unique<mast::Masts>("masts", config, x);
  a.coupling = std::make_unique<MastsOnDeck>("masts_on_deck", *source, *a.masts, catenary);
  a.source = std::move(source);
  if (!pantographs.empty()) a.strip_wire = std::make_unique<StripWireLateral>("strip_wire", catenary, deck, std::move(pantographs));
  return a;
}

}  // namespace hstsim::coupling
