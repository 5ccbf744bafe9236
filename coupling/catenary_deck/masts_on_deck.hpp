#pragma once
// Deck → masts → catenary (issue 15): every macro step the base motion of each mast (the deck's
// motion at its chainage, or the ground's beyond the deck's ends) is sampled, handed to the
// masts, and each mast's support point (translation, and the base rotation's lever) becomes the
// catenary's pole-base motion. One-way: neither the masts' reaction on the deck nor the wires'
// forces on the masts are fed back (README: the mass and stiffness ratios).
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hstsim/core/cosim.hpp"
#include "subsystems/bridge/deck_motion.hpp"
#include "subsystems/catenary/catenary.hpp"
#include "subsystems/catenary/section_window.hpp"
#include "coupling/catenary_deck/strip_wire_lateral.hpp"
#include "subsystems/mast/mast.hpp"

namespace hstsim::coupling {

// Where the masts' base motion comes from.
class MastBaseSource {
 public:
  virtual ~MastBaseSource() = default;
  // The absolute base motion of every mast now (the source's newest state), one per chainage.
  virtual void sample(std::span<mast::MastBase> out) const = 0;
  // The component whose state sample() reads (the deck), if any: the coupling's source. None for
  // a prescribed motion.
  virtual const Component* component() const { return nullptr; }
};

// The viaduct deck (a point rigidly attached to the cross-section at the mast's lateral offset and
// base height) for a mast on the deck; beyond the deck's ends the ground (at rest, or the
// earthquake's ground motion at that chainage, wave passage included). The deck is either the
// moving-load bridge::Viaduct or a track's track::TrackStructure on the viaduct (its
// unmodelled spans: the documented rest with the ground). `deck` may be null: every mast then
// stands on the ground at rest. The deck's own time is the sampling time.
class DeckMastBases final : public MastBaseSource {
 public:
  DeckMastBases(const bridge::DeckMotionSource* deck, const mast::MastConfig& config, std::vector<double> chainages);
  void sample(std::span<mast::MastBase> out) const override;
  const Component* component() const override { return dynamic_cast<const Component*>(deck_); }
  bool onDeck(std::size_t i) const { return on_deck_[i]; }

 private:
  const bridge::DeckMotionSource* deck_;
  double offset_, base_height_;
  std::vector<double> x_;
  std::vector<bool> on_deck_;
};

// The poles of a chain of tension sections: one mast per distinct support chainage of the line (an
// overlap support's two cantilevers, one per section, stand on one pole); poles[k][j] is the mast
// of section k's support j. `chainages` ascending.
struct LinePoles {
  std::vector<double> chainages;
  std::vector<std::vector<std::size_t>> poles;
};
LinePoles linePoles(const std::vector<catenary::CatenaryConfig>& sections);

// The coupling; interval 1 (the poles' base motion is held by the catenary over one step).
class MastsOnDeck final : public Coupling {
 public:
  // One catenary: mast j carries support j.
  MastsOnDeck(std::string name, const MastBaseSource& source, mast::Masts& masts, catenary::Catenary& catenary);
  // Tension sections, every one built (`sections` in line order) or in a sliding window (`window`,
  // then only the held sections get their pole-base motion): masts at the line's poles.
  MastsOnDeck(std::string name, const MastBaseSource& source, mast::Masts& masts, std::vector<catenary::Catenary*> sections, LinePoles poles);
  MastsOnDeck(std::string name, const MastBaseSource& source, mast::Masts& masts, catenary::SectionWindow& window, LinePoles poles);
  void exchange(double t) override;
  std::vector<const Component*> targets() const override;
  std::vector<const Component*> sources() const override;

 private:
  void setPoles(catenary::Catenary& section, const std::vector<std::size_t>& poles);

  const MastBaseSource& source_;
  mast::Masts& masts_;
  std::vector<catenary::Catenary*> sections_;
  catenary::SectionWindow* window_ = nullptr;
  LinePoles poles_;
  std::vector<mast::MastBase> bases_;
};

// Everything the composition root needs: the source, the masts (added to the scheduler before
// the catenary by the caller), the coupling, and with pantographs the strip–wire output.
struct MastsAssembly {
  std::unique_ptr<MastBaseSource> source;
  std::unique_ptr<mast::Masts> masts;
  std::unique_ptr<MastsOnDeck> coupling;
  std::unique_ptr<StripWireLateral> strip_wire;  // output only: wire vs strip laterally at each head
};
// One mast at every support of the catenary, on `deck` (the moving-load viaduct, a track's
// structure on the viaduct, or null). Throws InputError for a mast that must stand on the deck
// and does not (foundation deck), or for foundation deck / deck_and_ground without a deck.
MastsAssembly buildMastsOnDeck(const mast::MastConfig& config, catenary::Catenary& catenary, const bridge::DeckMotionSource* deck,
                               std::vector<const pantograph::Pantograph*> pantographs = {});
// One mast at every pole of a chain of tension sections (every section built, in line order, or a
// sliding window). The masts stand for the whole run (cheap: two modal coordinates each; the
// catenary's sections are what the window keeps bounded). No strip–wire output yet.
MastsAssembly buildMastsOnDeck(const mast::MastConfig& config, std::vector<catenary::Catenary*> sections, const bridge::DeckMotionSource* deck);
MastsAssembly buildMastsOnDeck(const mast::MastConfig& config, catenary::SectionWindow& window, const bridge::DeckMotionSource* deck);

}  // namespace hstsim::coupling
