#pragma once
// Output only (issue 15: "the relative lateral motion between the strip and the wire under
// earthquake is an output"): at each pantograph's head the contact wire's absolute lateral
// position and the strip's, and their difference. The moving-load train has no lateral motion of
// its own, so the strip is taken to ride rigidly on the deck (a stated approximation until the
// pantograph-on-car path runs on the viaduct): the deck's lateral displacement at the head's
// chainage at the strip's height (rail top `load_height` above the centroid + the contact wire's
// height above the rail), u_y − h·r_x; beyond the deck the ground's. The fixed-base pantograph
// itself does not move laterally (its contact_lateral is the wire on the strip's fixed centre).
#include <string>
#include <vector>

#include "hstsim/core/cosim.hpp"
#include "subsystems/bridge/deck_motion.hpp"
#include "subsystems/catenary/catenary.hpp"
#include "subsystems/pantograph/pantograph.hpp"

namespace hstsim::coupling {

class StripWireLateral final : public Component {
 public:
  // `deck` may be null (ground at rest).
  StripWireLateral(std::string name, const catenary::Catenary& catenary, const bridge::DeckMotionSource* deck,
                   std::vector<const pantograph::Pantograph*> pantographs);

  void initialize(double) override {}
  void beginSegment(double) override {}
  void advance(double, double) override {}
  // Series (under name()/, one column per pantograph): wire_lateral (absolute lateral
  // displacement of the contact wire from its reference, at the head, m), strip_lateral (the
  // deck-following strip, m), relative (wire − strip, m).
  void declareOutputs(OutputRecorder& out) override;
  void recordOutputs(OutputRecorder& out) override;
  void saveState(StateArchive&) const override {}
  void loadState(const StateArchive&) override {}

  double wireLateral(std::size_t i) const;
  double stripLateral(std::size_t i) const;

 private:
  const catenary::Catenary& catenary_;
  const bridge::DeckMotionSource* deck_;
  std::vector<const pantograph::Pantograph*> pantographs_;
  double strip_height_;  // above the girder centroid, m
  int series_[3] = {-1, -1, -1};
  std::vector<double> row_;
  Vector zero_;  // the reference geometry's state
};

}  // namespace hstsim::coupling
