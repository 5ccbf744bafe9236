#include "coupling/catenary_deck/masts_on_deck.hpp"

#include <cmath>
#include <stdexcept>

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

LinePoles linePoles(const std::vector<catenary::CatenaryConfig>& sections) {
  // Coincident supports of consecutive sections (an overlap) are one pole: the chainages agree to
  // round-off (each section's from its own start), so within a micrometre.
  constexpr double kSamePole = 1e-6;  // m
  LinePoles p;
  for (const catenary::CatenaryConfig& c : sections) {
    std::vector<std::size_t> own;
    double x = c.start;
    const auto spans = c.effectiveSpans();
    for (std::size_t j = 0; j <= spans.size(); ++j) {
      if (j > 0) x += spans[j - 1].length;
      std::size_t m = p.chainages.size();
      for (std::size_t i = p.chainages.size(); i-- > 0;) {
        if (std::abs(p.chainages[i] - x) <= kSamePole) m = i;
        if (p.chainages[i] < x - kSamePole) break;
      }
      if (m == p.chainages.size()) {
        if (!p.chainages.empty() && x < p.chainages.back()) throw std::logic_error("linePoles: sections out of order");
        p.chainages.push_back(x);
      }
      own.push_back(m);
    }
    p.poles.push_back(std::move(own));
  }
  return p;
}

MastsOnDeck::MastsOnDeck(std::string name, const MastBaseSource& source, mast::Masts& masts, catenary::Catenary& catenary)
    : Coupling(std::move(name), 1), source_(source), masts_(masts), sections_{&catenary}, bases_(masts.count()) {
  if (masts.count() != catenary.model().supportCount()) throw std::logic_error("MastsOnDeck: one mast per catenary support");
  std::vector<std::size_t> own(masts.count());
  for (std::size_t j = 0; j < own.size(); ++j) own[j] = j;
  poles_.poles.push_back(std::move(own));
}

MastsOnDeck::MastsOnDeck(std::string name, const MastBaseSource& source, mast::Masts& masts, std::vector<catenary::Catenary*> sections, LinePoles poles)
    : Coupling(std::move(name), 1), source_(source), masts_(masts), sections_(std::move(sections)), poles_(std::move(poles)), bases_(masts.count()) {
  if (masts.count() != poles_.chainages.size() || sections_.size() != poles_.poles.size())
    throw std::logic_error("MastsOnDeck: one mast per pole of the line, a pole list per section");
}

MastsOnDeck::MastsOnDeck(std::string name, const MastBaseSource& source, mast::Masts& masts, catenary::SectionWindow& window, LinePoles poles)
    : Coupling(std::move(name), 1), source_(source), masts_(masts), window_(&window), poles_(std::move(poles)), bases_(masts.count()) {
  if (masts.count() != poles_.chainages.size() || window.sectionCount() != poles_.poles.size())
    throw std::logic_error("MastsOnDeck: one mast per pole of the line, a pole list per section");
}

std::vector<const Component*> MastsOnDeck::targets() const {
  std::vector<const Component*> t{&masts_};
  if (window_) t.push_back(window_);
  for (const catenary::Catenary* c : sections_) t.push_back(c);
  return t;
}

std::vector<const Component*> MastsOnDeck::sources() const {
  std::vector<const Component*> s = targets();  // the masts' support motion, the sections' poles
  if (const Component* deck = source_.component()) s.push_back(deck);
  return s;
}

void MastsOnDeck::setPoles(catenary::Catenary& section, const std::vector<std::size_t>& poles) {
  for (std::size_t j = 0; j < poles.size(); ++j) section.setPoleBaseMotion(j, masts_.supportDisplacement(poles[j]), masts_.supportVelocity(poles[j]));
}

void MastsOnDeck::exchange(double) {
  source_.sample(bases_);
  masts_.setBaseMotion(bases_);
  for (std::size_t k = 0; k < sections_.size(); ++k) setPoles(*sections_[k], poles_.poles[k]);
  if (window_)
    for (std::size_t i = 0; i < window_->heldCount(); ++i) setPoles(window_->held(i), poles_.poles[window_->heldSection(i)]);
}

namespace {
// The masts at `x` on `deck` with their base source; throws InputError as buildMastsOnDeck says.
MastsAssembly mastsAt(const mast::MastConfig& config, const std::vector<double>& x, const bridge::DeckMotionSource* deck) {
  if (config.foundation != mast::MastFoundation::kGround && !deck)
    throw InputError("masts.foundation: deck and deck_and_ground need a viaduct (a bridge section, with or without a track on it); use foundation: ground");
  MastsAssembly a;
  auto source = std::make_unique<DeckMastBases>(deck, config, x);
  if (config.foundation == mast::MastFoundation::kDeck)
    for (std::size_t i = 0; i < x.size(); ++i)
      if (!source->onDeck(i))
        throw InputError("masts.foundation: deck, but the catenary pole " + std::to_string(i) + " at x = " + std::to_string(x[i]) +
                         " m is outside the deck [" + std::to_string(deck->configuredDeckStart()) + ", " + std::to_string(deck->configuredDeckEnd()) + "] m");
  a.masts = std::make_unique<mast::Masts>("masts", config, x);
  a.source = std::move(source);
  return a;
}
}  // namespace

MastsAssembly buildMastsOnDeck(const mast::MastConfig& config, std::vector<catenary::Catenary*> sections, const bridge::DeckMotionSource* deck) {
  std::vector<catenary::CatenaryConfig> configs;
  for (const catenary::Catenary* c : sections) configs.push_back(c->model().config());
  LinePoles poles = linePoles(configs);
  MastsAssembly a = mastsAt(config, poles.chainages, deck);
  a.coupling = std::make_unique<MastsOnDeck>("masts_on_deck", *a.source, *a.masts, std::move(sections), std::move(poles));
  return a;
}

MastsAssembly buildMastsOnDeck(const mast::MastConfig& config, catenary::SectionWindow& window, const bridge::DeckMotionSource* deck) {
  std::vector<catenary::CatenaryConfig> configs;
  for (std::size_t k = 0; k < window.sectionCount(); ++k) configs.push_back(window.sectionConfig(k));
  LinePoles poles = linePoles(configs);
  MastsAssembly a = mastsAt(config, poles.chainages, deck);
  a.coupling = std::make_unique<MastsOnDeck>("masts_on_deck", *a.source, *a.masts, window, std::move(poles));
  return a;
}

MastsAssembly buildMastsOnDeck(const mast::MastConfig& config, catenary::Catenary& catenary, const bridge::DeckMotionSource* deck,
                               std::vector<const pantograph::Pantograph*> pantographs) {
  MastsAssembly a = mastsAt(config, catenary.model().supportChainages(), deck);
  a.coupling = std::make_unique<MastsOnDeck>("masts_on_deck", *a.source, *a.masts, catenary);
  if (!pantographs.empty()) a.strip_wire = std::make_unique<StripWireLateral>("strip_wire", catenary, deck, std::move(pantographs));
  return a;
}

}  // namespace hstsim::coupling
