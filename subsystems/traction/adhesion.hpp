#pragma once
// Wheel–rail adhesion for the traction drive (shared/reference/traction_power.md §7):
// Curtius–Kniffler maximum adhesion and the Open Rails slip curve of the slip speed, with a
// friction scale as a function of chainage (low-adhesion sections). Model code, no state.
#include <cstddef>
#include <vector>

#include "hstsim/core/schema.hpp"

namespace hstsim::traction {

// μ_max = 7.5/(V + 44) + 0.161, V in km/h (here v in m/s).
double curtiusKniffler(double speed);
// Open Rails slip curve u(Δv) = 2Kμ²Δv/(μ²Δv² + K²): odd in Δv, peak μ at Δv = K/μ.
double slipCurve(double slip_speed, double mu_max, double k);

// A stretch of the line with reduced adhesion: the dry μ_max is multiplied by friction_scale.
struct AdhesionSection {
  double from = 0.0;            // m, chainage
  double to = 0.0;              // m
  double friction_scale = 1.0;  // -

  template <class V>
  void visit(V& v) {
    v.required("from", from, {"m", "Start chainage of the section"});
    v.required("to", to, {"m", "End chainage of the section"});
    v.required("friction_scale", friction_scale, {"-", "Factor on the dry maximum adhesion in the section (wet rail ~0.4-0.6)"}, schema::between(0.0, 1.0));
    v.check(to > from, "to", "must be greater than from");
  }
};

struct AdhesionConfig {
  double k = 0.2;  // m/s, slip-curve parameter K [chosen: dry peak (μ 0.33) at 0.6 m/s slip]; peak at Δv = K/μ_max
  double friction_scale = 1.0;  // -, everywhere outside the sections
  std::vector<AdhesionSection> sections;

  template <class V>
  void visit(V& v) {
    v.optional("k", k, {"m/s", "Slip-curve parameter K (peak adhesion at slip speed K/mu_max)"}, schema::positive());
    v.optional("friction_scale", friction_scale, {"-", "Factor on the Curtius-Kniffler adhesion outside the sections"}, schema::between(0.0, 1.0));
    v.list("sections", sections, {"", "Low-adhesion sections of the line (chainage ranges)"});
  }
  // Friction scale at a chainage (a wheel's): the first section containing it, else the default.
  double scaleAt(double chainage) const;
  // Adhesion coefficient (creep force / normal load) at slip speed Δv, train speed v, chainage x.
  double coefficient(double slip_speed, double speed, double chainage) const;
};

}  // namespace hstsim::traction
