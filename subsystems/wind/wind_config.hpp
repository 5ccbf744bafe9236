#pragma once
// The `wind:` section of a case: one description of the air for every subsystem that feels it.
// Conventions in wind_field.hpp. SI units; the direction in degrees as engineers give it.
#include "hstsim/core/schema.hpp"

namespace hstsim::wind {

enum class HeightProfile { kUniform, kPowerLaw, kLogLaw };

struct MeanWindConfig {
  double speed = 0.0;             // m/s at reference_height
  double reference_height = 4.0;  // m above the ground (EN 14067-6 refers its wind to 4 m above top of rail)
  double direction = 90.0;        // deg, β_w ∈ [0, 360): 0 head wind, 90 from the left, 270 from the right
  HeightProfile profile = HeightProfile::kUniform;
  double exponent = 0.16;         // -, power law U ∝ z^α (α = 0.16: open country, chosen default)
  double roughness_length = 0.05; // m, log law U ∝ ln(z/z0) (z0 = 0.05 m: open terrain, chosen default)

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("speed", speed, {"m/s", "Mean wind speed at reference_height"}, s::nonNegative());
    v.optional("reference_height", reference_height, {"m", "Height above the ground where speed applies"}, s::positive());
    v.optional("direction", direction,
               {"deg", "Direction the wind comes from, from the direction of travel, counter-clockwise seen from above: 0 head wind, 90 from the left, 270 from the right"},
               s::Range{0.0, 360.0, false, true});
    v.choice("profile", profile,
             {{"uniform", HeightProfile::kUniform}, {"power_law", HeightProfile::kPowerLaw}, {"log_law", HeightProfile::kLogLaw}},
             {"-", "Height profile of the mean speed: uniform, power law (exponent) or logarithmic (roughness_length)"});
    v.optional("exponent", exponent, {"-", "Power-law exponent alpha of U(z) = U_ref (z/z_ref)^alpha"}, s::between(0.0, 1.0));
    v.optional("roughness_length", roughness_length, {"m", "Log-law roughness length z0 of U(z) = U_ref ln(z/z0)/ln(z_ref/z0)"}, s::positive());
    v.check(profile != HeightProfile::kLogLaw || reference_height > roughness_length, "roughness_length", "must be below reference_height");
  }
};

struct WindConfig {
  MeanWindConfig mean;

  template <class V>
  void visit(V& v) {
    v.section("mean", mean, {"", "Mean wind: speed, direction, height profile"});
  }
};

}  // namespace hstsim::wind
