#pragma once
// Catenary masts (issue 15): one mast at every catenary support, a uniform cantilever of height
// `height` clamped to its base (the viaduct deck or the ground) with a top mass (cantilever and
// registration assembly, the wires' share). The keys are SI; the example values with their
// status (chosen / recall) are in cases/library/mast_h_beam_example.yaml.
#include "hstsim/core/schema.hpp"

namespace hstsim::mast {

// Where the masts stand. deck: every support on the viaduct deck (a support beyond the deck's
// ends is an input error); deck_and_ground: supports on the deck stand on it, those beyond its
// ends on the ground; ground: every mast on the ground (ground motion under an earthquake).
enum class MastFoundation { kDeck, kDeckAndGround, kGround };

struct MastConfig {
  MastFoundation foundation = MastFoundation::kDeckAndGround;
  // rigid: the mast does not bend; its top follows the base's translation and rotation.
  bool rigid = false;
  double height = 8.0;                  // m, base to top
  double attachment_height = 0.0;       // m, base to the cantilever's attachment; 0 = height
  double bending_stiffness_lateral = 3.13e7;      // N·m², EI for bending across the track (y)
  double bending_stiffness_longitudinal = 1.08e7; // N·m², EI for bending along the track (x)
  double mass_per_length = 93.0;        // kg/m
  double top_mass = 100.0;              // kg at the top
  double damping_ratio = 0.02;          // -, of each bending mode
  double frequency_lateral = 0.0;       // Hz; > 0 replaces the Rayleigh frequency
  double frequency_longitudinal = 0.0;  // Hz; > 0 replaces the Rayleigh frequency
  double lateral_offset = 3.0;          // m, mast base from the girder axis (+y)
  double base_height = 1.5;             // m, mast base above the girder's centroid

  double attachment() const { return attachment_height > 0.0 ? attachment_height : height; }

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.choice("foundation", foundation,
             {{"deck", MastFoundation::kDeck}, {"deck_and_ground", MastFoundation::kDeckAndGround}, {"ground", MastFoundation::kGround}},
             {"-", "Where the masts stand: deck (every support on the viaduct deck), deck_and_ground (beyond the deck's ends on the ground), ground"});
    v.optional("rigid", rigid, {"-", "Rigid masts: the top follows the base's translation and rotation, no bending mode"});
    v.required("height", height, {"m", "Mast height, base to top (cantilever length H)"}, s::positive());
    v.optional("attachment_height", attachment_height,
               {"m", "Height above the base where the cantilever (messenger support and steady arm) is attached; 0 = height"}, s::nonNegative());
    v.required("bending_stiffness_lateral", bending_stiffness_lateral, {"N*m^2", "EI of the mast for bending across the track (top moving in y)"}, s::positive());
    v.required("bending_stiffness_longitudinal", bending_stiffness_longitudinal, {"N*m^2", "EI of the mast for bending along the track (top moving in x)"},
               s::positive());
    v.required("mass_per_length", mass_per_length, {"kg/m", "Mast mass per length"}, s::positive());
    v.optional("top_mass", top_mass, {"kg", "Mass lumped at the top: cantilever, registration arm and the wires' share"}, s::nonNegative());
    v.optional("damping_ratio", damping_ratio, {"-", "Damping ratio of each bending mode"}, s::Range{0.0, 1.0, false, true});
    v.optional("frequency_lateral", frequency_lateral, {"Hz", "First lateral bending frequency; > 0 replaces the Rayleigh value from EI, mass and height"},
               s::nonNegative());
    v.optional("frequency_longitudinal", frequency_longitudinal,
               {"Hz", "First longitudinal bending frequency; > 0 replaces the Rayleigh value from EI, mass and height"}, s::nonNegative());
    v.optional("lateral_offset", lateral_offset, {"m", "Lateral position of the mast base from the girder axis (+y); its vertical motion includes the deck roll times this"});
    v.optional("base_height", base_height, {"m", "Height of the mast base above the girder's centroid (deck roll moves the base laterally by -roll times this)"});
    v.check(attachment_height <= height, "attachment_height", "must not exceed height (the attachment is on the mast)");
  }
};

}  // namespace hstsim::mast
