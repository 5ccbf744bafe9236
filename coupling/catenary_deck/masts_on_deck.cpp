#include "coupling/catenary_deck/masts_on_deck.hpp"

#include "hstsim/core/error.hpp"

namespace hstsim::coupling {

DeckMastBases::DeckMastBases(const bridge::Viaduct* deck, const mast::MastConfig& config, std::vector<double> chainages)
    : deck_(deck), offset_(config.lateral_offset), base_height_(config.base_height), x_(std::move(chainages)) {
  on_deck_.resize(x_.size());
  for (std::size_t i = 0; i < x_.size(); ++i)
    on_deck_[i] = deck_ && config.foundation != mast::MastFoundation::kGround && x_[i] >= deck_->model().deckStart() && x_[i] <= deck_->model().deckEnd();
}

void DeckMastBases::sample(std::span<mast::MastBase> out) const {
  const double t = deck_ ? deck_->time() : 0.0;
  for (std::size_t i = 0; i < x_.size(); ++i) {
    mast::MastBase& b = out[i];
    b = mast::MastBase{};
    if (on_deck_[i]) {
      const bridge::ViaductModel& m = deck_->model();
      const bridge::DeckMotion d[3] = {m.deckMotion(x_[i], deck_->displacement(), t, 0), m.deckMotion(x_[i], deck_->velocity(), t, 1),
                                       m.deckMotion(x_[i], deck_->acceleration(), t, 2)};
      Eigen::Vector3d* u[3] = {&b.u, &b.v, &b.a};
      Eigen::Vector2d* tilt[3] = {&b.tilt, &b.tilt_rate, &b.tilt_acc};
      for (int k = 0; k < 3; ++k) {
        // The base point on the cross-section at (y = offset, h = base height above the centroid):
        // u_x + h·r_y, u_y − h·r_x, u_z + y·r_x; the mast's axis tilts by (r_y, −r_x).
        *u[k] = d[k].displacement + Eigen::Vector3d(base_height_ * d[k].pitch, -base_height_ * d[k].roll, offset_ * d[k].roll);
        *tilt[k] = Eigen::Vector2d(d[k].pitch, -d[k].roll);
      }
    } else if (deck_ && deck_->model().hasGroundMotion()) {
      const bridge::GroundExcitation& g = deck_->model().groundExcitation();
      if (g.lateral) {
        const ground_motion::GroundState s = g.lateral->at(t, x_[i]);
        b.u.y() = s.displacement;
        b.v.y() = s.velocity;
        b.a.y() = s.acceleration;
      }
      if (g.vertical) {
        const ground_motion::GroundState s = g.vertical->at(t, x_[i]);
        b.u.z() = s.displacement;
        b.v.z() = s.velocity;
        b.a.z() = s.acceleration;
      }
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

MastsAssembly buildMastsOnDeck(const mast::MastConfig& config, catenary::Catenary& catenary, const bridge::Viaduct* deck,
                               std::vector<const pantograph::Pantograph*> pantographs) {
  const std::vector<double>& x = catenary.model().supportChainages();
  if (config.foundation != mast::MastFoundation::kGround && !deck)
    throw InputError("masts.foundation: deck and deck_and_ground need a viaduct (a bridge section without track); use foundation: ground");
  MastsAssembly a;
  auto source = std::make_unique<DeckMastBases>(deck, config, x);
  if (config.foundation == mast::MastFoundation::kDeck)
    for (std::size_t i = 0; i < x.size(); ++i)
      if (!source->onDeck(i))
        throw InputError("masts.foundation: deck, but the catenary support " + std::to_string(i) + " at x = " + std::to_string(x[i]) +
                         " m is outside the deck [" + std::to_string(deck->model().deckStart()) + ", " + std::to_string(deck->model().deckEnd()) + "] m");
  a.masts = std::make_unique<mast::Masts>("masts", config, x);
  a.coupling = std::make_unique<MastsOnDeck>("masts_on_deck", *source, *a.masts, catenary);
  a.source = std::move(source);
  if (!pantographs.empty()) a.strip_wire = std::make_unique<StripWireLateral>("strip_wire", catenary, deck, std::move(pantographs));
  return a;
}

}  // namespace hstsim::coupling
