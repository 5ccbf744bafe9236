#pragma once
// Case-file description of the two rails of a ballastless track window (section `track.rail`).
// SI units throughout. Defaults: CHN60 rail and CRTS II fasteners of
// shared/reference/track_bridge.md §1–2; values marked [chosen] are not given there (or the
// sheet gives several) and were chosen here, with the reason next to them.
#include <string>
#include <vector>

#include "hstsim/core/schema.hpp"
#include "hstsim/core/structural_integrator.hpp"

namespace hstsim::track {

struct RailSection {
  double youngs_modulus = 2.059e11;     // Pa [seen]
  double shear_modulus = 7.9e10;        // Pa [seen, ≈]
  double mass_per_length = 60.64;       // kg/m [seen]; density = mass_per_length / area
  double area = 7.745e-3;               // m² [seen]
  double vertical_inertia = 3.217e-5;   // m⁴, bending in the vertical plane [seen]
  double lateral_inertia = 5.24e-6;     // m⁴, bending in the horizontal plane [seen]
  // Saint-Venant torsional rigidity G·K. The sheet gives "torsion constant ≈ 3.74e-5 m⁴"
  // (G·K = 2.95e6) and "GK = 1.9587e5 N·m²/rad" from another source; [chosen] 1.9587e5, which
  // corresponds to K = 2.48e-6 m⁴, the order of magnitude of an open rail section (the
  // larger value is about the polar moment I_y + I_z, not a torsion constant).
  double torsional_rigidity = 1.9587e5;  // N·m²/rad
  // Rotary (mass) inertia about the rail axis per length, ρ(I_y + I_z) = 0.2929 kg·m²/m
  // [chosen: computed from the sheet's section values with ρ = m/A].
  double polar_inertia_per_length = 0.2929;  // kg·m²/m
  double shear_coefficient = 0.4;       // κ, - [chosen: lower end of the sheet's 0.4–0.53]
  // Material damping of the rail as stiffness-proportional damping β·K_rail (the free rail's
  // own stiffness, not the fasteners'): damping ratio ζ(f) = damping_ratio · f / damping_frequency.
  // [chosen] 0 = none (the sheet gives none; the fasteners damp the track). It also damps the
  // stiff shear branch: 0.01 at 1 kHz cut IDA's steps 3.4× for a 30 m window under suddenly
  // applied wheel loads (6047 → 1786 steps in 20 ms).
  double damping_ratio = 0.0;           // -, at damping_frequency
  double damping_frequency = 1000.0;    // Hz
  // Height of the running surface (the wheel's contact) above the rail axis, the lever of a
  // wheel's lateral force about the rail axis, of the rail's roll on the head's lateral
  // motion, and of a wheel's longitudinal force about the lateral axis (h_c: F_x·h_c bends the
  // rail vertically; the head moves longitudinally by u − h_c·ψ).
  // [chosen] 0.095 m: the sheet's 176 mm height less the CHN60 centroid's ≈ 81 mm above
  // the foot [recall: UIC60's 80.95 mm, the same rolling family].
  double head_height = 0.095;           // m

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("youngs_modulus", youngs_modulus, {"Pa", "Rail Young's modulus"}, s::positive());
    v.optional("shear_modulus", shear_modulus, {"Pa", "Rail shear modulus"}, s::positive());
    v.optional("mass_per_length", mass_per_length, {"kg/m", "Rail mass per length (density = mass_per_length / area)"}, s::positive());
    v.optional("area", area, {"m^2", "Rail cross-section area"}, s::positive());
    v.optional("vertical_inertia", vertical_inertia, {"m^4", "Second moment for vertical bending"}, s::positive());
    v.optional("lateral_inertia", lateral_inertia, {"m^4", "Second moment for lateral bending"}, s::positive());
    v.optional("torsional_rigidity", torsional_rigidity, {"N*m^2/rad", "Saint-Venant torsional rigidity G*K"}, s::positive());
    v.optional("polar_inertia_per_length", polar_inertia_per_length, {"kg*m^2/m", "Rotary inertia about the rail axis per length"}, s::positive());
    v.optional("damping_ratio", damping_ratio, {"-", "Rail material damping ratio at damping_frequency (stiffness-proportional); 0 = none"}, s::between(0.0, 1.0));
    v.optional("damping_frequency", damping_frequency, {"Hz", "Frequency at which the rail damping ratio applies"}, s::positive());
    v.optional("head_height", head_height, {"m", "Height of the running surface above the rail axis (lever of a wheel's lateral force and of its longitudinal force F_x*h_c about the lateral axis; the roll's lateral motion of the head)"}, s::between(0.0, 0.3));
    v.optional("shear_coefficient", shear_coefficient, {"-", "Timoshenko shear coefficient kappa (0.4-0.53 for rails)"}, s::Range{0.0, 1.0, true, false});
  }
};

// One fastener (rail pad + clip) at every support, between the rail and its base (slab or
// rigid ground). Per fastener, i.e. per rail per support.
struct FastenerSet {
  double vertical_stiffness = 6.0e7;    // N/m [seen: 60 MN/m, literature 25–60]
  double vertical_damping = 4.77e4;     // N·s/m [seen]
  double lateral_stiffness = 1.5e7;     // N/m [seen]
  double lateral_damping = 5.0e4;       // N·s/m [seen]
  // Roll stiffness of the pad under the rail foot, k_v·b²/12 with the foot width b = 0.15 m
  // (a uniform pad of width b) [chosen]: 1.125e5 N·m/rad; damping the same way, c_v·b²/12.
  double roll_stiffness = 1.125e5;      // N·m/rad
  double roll_damping = 89.4;           // N·m·s/rad
  // Height of the lateral fastener force below the rail's reference (shear-centre) axis: the
  // lateral pad/clip force acts at the foot, so it couples lateral bending and torsion
  // (foot displacement = v + e·φ for roll φ about +x). [chosen] 0 = uncoupled; the CHN60 centroid lies about
  // 0.08 m above the foot [recall], the value to use for a coupled model.
  double lateral_force_depth = 0.0;     // m
  // Longitudinal (axial) fastener stiffness and damping, on the rail's axial displacement u at
  // the rail axis. [chosen] 9.75e6 N/m: UIC 774-3's loaded-track elastic stiffness 3e7 N/m per
  // metre of track (coupled_system.md §7, the example inputs) per rail and per 0.65 m support
  // (3e7 × 0.65 / 2); the sheet gives no WJ-8 longitudinal value. Linear: the resistance limit
  // (60 kN/m loaded = 19.5 kN per fastener, 2 mm elastic limit) is not modelled — check the
  // outputs' fastener_longitudinal_force_max against it. Damping [chosen] 3.25e4 N·s/m: the
  // lateral fastener's c/k (5e4 / 1.5e7 s) times that stiffness. At the rail axis, not at the
  // foot 0.08 m below [chosen]: a foot force would also load the vertical rotation ψ (subsystems/
  // track README, "Axial motion": it would merge axial and vertical mode groups).
  double longitudinal_stiffness = 9.75e6;  // N/m
  double longitudinal_damping = 3.25e4;    // N·s/m

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("vertical_stiffness", vertical_stiffness, {"N/m", "Vertical stiffness of one fastener"}, s::nonNegative());
    v.optional("vertical_damping", vertical_damping, {"N*s/m", "Vertical damping of one fastener"}, s::nonNegative());
    v.optional("lateral_stiffness", lateral_stiffness, {"N/m", "Lateral stiffness of one fastener"}, s::nonNegative());
    v.optional("lateral_damping", lateral_damping, {"N*s/m", "Lateral damping of one fastener"}, s::nonNegative());
    v.optional("roll_stiffness", roll_stiffness, {"N*m/rad", "Rotational (roll) stiffness of one fastener about the rail axis"}, s::nonNegative());
    v.optional("roll_damping", roll_damping, {"N*m*s/rad", "Rotational (roll) damping of one fastener"}, s::nonNegative());
    v.optional("longitudinal_stiffness", longitudinal_stiffness, {"N/m", "Longitudinal stiffness of one fastener on the rail's axial displacement (> 0: the window's rail ends are free axially, so the fasteners hold its translation)"}, s::positive());
    v.optional("longitudinal_damping", longitudinal_damping, {"N*s/m", "Longitudinal damping of one fastener"}, s::nonNegative());
    v.optional("lateral_force_depth", lateral_force_depth, {"m", "Depth of the lateral fastener force below the rail axis (lateral-torsion coupling); 0 = uncoupled"}, s::between(-0.5, 0.5));
  }
};

// Modal truncation: in each direction every mode k = 1, 2, ... whose free simply supported
// frequency (bending branch of the Timoshenko equation; torsion: k·π/L·sqrt(GK/ρI_p)) is at
// most the cut-off is kept; a cut-off that needs more than max_modes modes is an input error
// (never a silent truncation: the mode count grows with the window, ≈ 2.5 vertical modes per
// metre at 2 kHz, so 400 modes reached only 1.0 kHz on a 247 m window). Choose the cut-off at 2–3 kHz for
// wheel–rail work, and in any case above the pinned-pinned frequency (≈ 1 kHz for 0.65 m).
// Axial: k·c/(2L), c = √(EA/m) ≈ 5.13 km/s, so the 3 kHz default keeps ≈ 1.17 modes per metre
// of window; the displacement under a point force converges like 1/a_max (a cusp), ≈ 4β/(π
// a_max) ≈ 3 % too small at 3 kHz with the default fasteners (β = √(k/EA) = 0.097 /m), the
// fastener forces and their sum much faster (subsystems/track README, "Axial").
struct RailModes {
  double max_frequency_vertical = 3000.0;  // Hz
  double max_frequency_lateral = 3000.0;   // Hz
  double max_frequency_torsion = 3000.0;   // Hz
  double max_frequency_axial = 3000.0;     // Hz [chosen: the others' cut-off]
  int max_modes = 4000;                    // per direction: a guard against runaway counts (cost), not a truncation

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("max_frequency_vertical", max_frequency_vertical, {"Hz", "Cut-off of the vertical bending modes (2-3 kHz; at least the pinned-pinned frequency)"}, s::positive());
    v.optional("max_frequency_lateral", max_frequency_lateral, {"Hz", "Cut-off of the lateral bending modes"}, s::positive());
    v.optional("max_frequency_torsion", max_frequency_torsion, {"Hz", "Cut-off of the torsion modes"}, s::positive());
    v.optional("max_frequency_axial", max_frequency_axial, {"Hz", "Cut-off of the axial (longitudinal) modes, k*c/(2L) with c = sqrt(EA/m)"}, s::positive());
    v.optional("max_modes", max_modes, {"-", "Most modes per direction; a cut-off needing more is an input error (not truncated)"}, s::between(1, 4000));
  }
};

// The modes' frequencies as the model keeps them (direction 0 vertical, 1 lateral, 2 torsion,
// 3 axial; k ≥ 1, axial k ≥ 0): simply supported Timoshenko bending, torsion k·π/L·√(GK/ρI_p),
// axial k·c/(2L). In Hz.
double railModeFrequency(const RailSection& s, double window_length, int direction, int k);
// How many modes of a direction lie at or below the cut-off over the window (counted up to
// `limit`): what the cut-off asks for, before max_modes.
int railModesForCutOff(const RailSection& s, double window_length, int direction, double cut_off_hz, int limit);
// The input error's text for a cut-off that needs more than max_modes modes.
std::string railModeLimitMessage(const RailSection& s, double window_length, int direction, double cut_off_hz, int max_modes);


// How the fasteners enter the modal equations. matrix: k·ΦᵀΦ in K and C (dense blocks of
// modes × modes, exact Jacobian; every residual and solve O(modes²)). sums: the fastener forces
// evaluated as Φᵀ(k·Φq + c·Φv) inside the applied load, O(modes·supports), with K and C left
// block-diagonal (2×2 per wave number): the Newton iteration then misses the fastener part of
// the Jacobian, a contraction of ≈ k_f·n_s/2 / (c_j²·m·L/2) ≈ 3e-3 (stiffness) and ≈ 5e-2
// (damping) per iteration at 0.1 ms steps — it still converges to the same implicit solution.
enum class FastenerCoupling { kMatrix, kSums };

// How the rail modes are integrated in time. implicit: the SUNDIALS integrator of
// `integrator`. mode_groups: RailModalStepper (rail_stepper.hpp) — the groups of modes the
// evenly spaced fasteners couple, each stepped by `integrator.table` as one precomputed linear
// map over the fixed step integrator.max_step; needs fastener_coupling: sums.
enum class RailStepping { kImplicit, kModeGroups };

struct RailConfig {
  double window_length = 60.0;     // m, length of the modelled (simply supported) rail window
  double start = 0.0;              // m, chainage of the window's first end
  double support_spacing = 0.65;   // m [seen: CRTS II]
  // Chainage of the first support measured from the window start; supports follow every
  // spacing while strictly inside the window. Shifting the window by whole spacings keeps
  // the pattern aligned (track_bridge.md §5). Default (negative) = half a spacing.
  double support_offset = -1.0;    // m
  double gauge = 1.435;            // m, lateral distance of the two rails (only for outputs/integration)
  RailSection section;
  FastenerSet fasteners;
  RailModes modes;
  FastenerCoupling fastener_coupling = FastenerCoupling::kMatrix;
  RailStepping stepping = RailStepping::kImplicit;
  std::vector<double> output_points{};  // m, chainages where rail deflection is recorded; empty = window centre
  // Rail deflections are ~1e-4 m and the modes reach kHz: tighter tolerances and a 0.1 ms
  // step limit than the bridge's defaults [chosen].
  IntegratorSettings integrator = defaultIntegrator();

  static IntegratorSettings defaultIntegrator() {
    IntegratorSettings s;
    s.rtol = 1e-5;
    s.atol_displacement = 1e-10;
    s.atol_velocity = 1e-7;
    s.max_step = 1e-4;
    return s;
  }
  double supportOffset() const { return support_offset < 0 ? 0.5 * support_spacing : support_offset; }

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("window_length", window_length, {"m", "Length of the modelled rail window (simply supported ends)"}, s::positive());
    v.optional("start", start, {"m", "Chainage of the window start"});
    v.optional("support_spacing", support_spacing, {"m", "Fastener (support) spacing"}, s::positive());
    v.optional("support_offset", support_offset, {"m", "First support measured from the window start; negative = half a spacing"});
    v.optional("gauge", gauge, {"m", "Lateral distance between the two rails"}, s::positive());
    v.check(window_length >= 2 * support_spacing, "window_length", "must be at least two support spacings");
    v.section("section", section, {"", "Rail cross-section (both rails)"});
    v.section("fasteners", fasteners, {"", "Fastener at every support (per rail)"});
    v.section("modes", modes, {"", "Modal truncation per direction"});
    v.choice("fastener_coupling", fastener_coupling, {{"matrix", FastenerCoupling::kMatrix}, {"sums", FastenerCoupling::kSums}},
             {"-", "matrix: fasteners in K and C (dense modal blocks); sums: fastener forces summed in the load, O(modes x supports) (subsystems/track README, Cost)"});
    v.choice("stepping", stepping, {{"implicit", RailStepping::kImplicit}, {"mode_groups", RailStepping::kModeGroups}},
             {"-", "implicit: the SUNDIALS integrator below; mode_groups: the mode groups the evenly spaced fasteners couple, each stepped by the integrator's DIRK table (integrator.table) as one fixed linear map at the fixed step integrator.max_step: the implicit scheme with the fasteners exact, several times cheaper at track lengths (needs fastener_coupling: sums; subsystems/track README)"});
    v.optional("output_points", output_points, {"m", "Chainages where rail deflections are recorded (empty: window centre)"});
    v.section("integrator", integrator, {"", "SUNDIALS settings of the rail integrator"});
  }
};

}  // namespace hstsim::track
