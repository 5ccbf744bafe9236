#pragma once
// Case-file description of a coupled ballastless track window (section `track`): two modal
// rails on fasteners on a row of FE slabs on CA mortar, resting on the viaduct's deck or on an
// embankment (base plate on a subgrade layer). SI units. The geometry of the rails follows from
// the slabs: the rail window spans the slabs, its supports are the slabs' fastener seats.
// Values marked [chosen] are not in shared/reference/track_bridge.md; the reason is given.
#include <cmath>
#include <string>
#include <vector>

#include "hstsim/core/schema.hpp"
#include "hstsim/core/structural_integrator.hpp"
#include "subsystems/slab/slab_config.hpp"
#include "subsystems/track/rail_config.hpp"

namespace hstsim::track {

// What the slabs' mortar rests on. kTransition: an embankment → viaduct transition — the slabs
// before the deck's start (bridge.start, the abutment) on base plates on the subgrade, those on
// the deck on the girders; no slab may straddle the abutment.
enum class Foundation { kViaduct, kEmbankment, kTransition };
// How the rails and the slabs + foundation exchange over a substructure step
// (coupling/track/README.md, "The rails–structure exchange and the girders' damping").
enum class RailSeatExchange { kHeld, kMidpoint, kSecant };

// The rails' own keys (the window's extent and supports come from the slabs).
struct TrackRailSettings {
  RailSection section;
  FastenerSet fasteners;
  RailModes modes;
  // [chosen] sums: at track lengths the dense modal blocks dominate the cost (README, Cost).
  FastenerCoupling fastener_coupling = FastenerCoupling::kSums;
  // [chosen] mode_groups: the implicit scheme with the fasteners exact, 3.3–4.2× cheaper for the
  // rails at track lengths (docs/performance.md); it applies the rails' own DIRK table (it
  // diverged with another SDIRK2, README) and gives the implicit rails' results:
  // cases/track_viaduct_sprung_masses.yaml 90.52 vs 90.32 kN (Hertz), 90.08 vs 89.89 kN
  // (linearised contact), every track maximum of `hstsim report` within 0.6 %. `implicit` (the
  // SUNDIALS rails) stays selectable as the reference.
  RailStepping stepping = RailStepping::kModeGroups;
  IntegratorSettings integrator = defaultIntegrator();
  std::vector<double> output_points;

  // sdirk at 0.1 ms: the wheel–rail exchange rate (numerics.md); the rails' shear branch
  // (≥ 5 kHz) is damped rather than resolved [chosen]. Table sdirk2 [chosen]: 2 stages instead
  // of 3, rails 2.40 instead of 3.69 ms per step at 312 m, bounded over 0.2 s with 32 sprung
  // masses (docs/performance.md); against the 25 µs reference the rail history within 1.56 %
  // of its peak (ESDIRK3: 1.41 %; bound 2 %).
  static IntegratorSettings defaultIntegrator() {
    IntegratorSettings s = RailConfig::defaultIntegrator();
    s.method = IntegrationMethod::kSdirk;
    s.table = DirkTable::kSdirk2;
    s.max_step = 1e-4;
    return s;
  }

  template <class V>
  void visit(V& v) {
    v.section("section", section, {"", "Rail cross-section (both rails)"});
    v.section("fasteners", fasteners, {"", "Fastener at every slab seat (per rail)"});
    v.section("modes", modes, {"", "Modal truncation per direction (frequency cut-offs)"});
    v.choice("fastener_coupling", fastener_coupling, {{"matrix", FastenerCoupling::kMatrix}, {"sums", FastenerCoupling::kSums}},
             {"-", "matrix: fasteners in the rails' K and C (dense modal blocks); sums: fastener forces summed in the load, O(modes x supports)"});
    v.choice("stepping", stepping, {{"implicit", RailStepping::kImplicit}, {"mode_groups", RailStepping::kModeGroups}},
             {"-", "implicit: the SUNDIALS integrator below; mode_groups: the mode groups the evenly spaced fasteners couple, each stepped by the integrator's DIRK table (integrator.table) as one fixed linear map at the fixed step integrator.max_step: the implicit scheme with the fasteners exact, several times cheaper at track lengths (needs fastener_coupling: sums; subsystems/track README)"});
    v.optional("output_points", output_points, {"m", "Chainages where rail deflections are recorded (empty: window centre)"});
    v.section("integrator", integrator, {"", "SUNDIALS settings of the rail integrator"});
  }
};

// Embankment: under the mortar a concrete base plate (one per slab, same length) on a
// distributed subgrade spring–damper (track_bridge.md §2: base plate 2.95 × 0.30 m,
// E = 3.0e4 MPa, subgrade 60 MN/m³ and 90 kN·s/m³ per area).
struct EmbankmentConfig {
  double base_width = 2.95;             // m [seen]
  double base_thickness = 0.30;         // m [seen]
  double base_youngs_modulus = 3.0e10;  // Pa [seen]
  double base_density = 2500.0;         // kg/m³ [chosen: the slab's concrete]
  double subgrade_stiffness = 6.0e7;    // N/m³ [seen]
  double subgrade_damping = 9.0e4;      // N·s/m³ [seen]
  // Horizontal subgrade stiffness per area [chosen]: the sheet gives none; the mortar's
  // horizontal/vertical ratio (3.9e7/9e8) applied to the subgrade, 2.6e6 N/m³. It only holds
  // the base plate horizontally (the vehicles of this issue load vertically).
  double subgrade_horizontal_stiffness = 2.6e6;  // N/m³
  int elements_length = 10;             // along x [chosen: 0.65 m, the fastener spacing]
  int elements_width = 4;               // across [chosen]

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("base_width", base_width, {"m", "Base plate width"}, s::positive());
    v.optional("base_thickness", base_thickness, {"m", "Base plate thickness"}, s::positive());
    v.optional("base_youngs_modulus", base_youngs_modulus, {"Pa", "Base plate Young's modulus"}, s::positive());
    v.optional("base_density", base_density, {"kg/m^3", "Base plate density"}, s::positive());
    v.optional("subgrade_stiffness", subgrade_stiffness, {"N/m^3", "Vertical subgrade stiffness per unit area"}, s::positive());
    v.optional("subgrade_damping", subgrade_damping, {"N*s/m^3", "Vertical subgrade damping per unit area"}, s::nonNegative());
    v.optional("subgrade_horizontal_stiffness", subgrade_horizontal_stiffness, {"N/m^3", "Horizontal subgrade stiffness per unit area (x and y)"}, s::positive());
    v.optional("elements_length", elements_length, {"-", "Base plate elements along the line, per slab"}, s::between(1, 1000));
    v.optional("elements_width", elements_width, {"-", "Base plate elements across"}, s::between(1, 1000));
  }
};

// Sliding window (track_bridge.md §5): the rails and the slab row move with the train by whole
// slabs at segment boundaries; on a viaduct the girders under them by whole spans (nested
// windows, bridge ⊃ slab ⊃ rail; bridge::spanWindow).
struct TrackWindowConfig {
  bool sliding = false;
  // Length kept behind the last axle (and, by the length check, ahead of the first) [chosen:
  // the sheet's "≥ 20–30 m or several slab lengths"].
  double boundary = 30.0;  // m
  int slabs_per_shift = 1;
  // On a viaduct: model only the spans under the slabs plus boundary_spans at each end
  // (false: the whole viaduct, as the fixed reference). One span [chosen]: simply supported
  // girders interact only through the piers, so with one span beyond the slabs every pier
  // under the slabs carries both its girders, and the cut (a window-end pier with one girder
  // on it) is a span and a pier away from the track window — itself window.boundary ahead of
  // and behind the train (subsystems/track README, "Spans").
  bool span_window = true;
  int boundary_spans = 1;

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("sliding", sliding, {"-", "Move the rail window and the slab row with the train (by whole slabs, at segment boundaries)"});
    v.optional("boundary", boundary, {"m", "Track kept behind the last axle and ahead of the first"}, s::positive());
    v.optional("slabs_per_shift", slabs_per_shift, {"-", "Slabs the window moves at a time"}, s::between(1, 1000));
    v.optional("span_window", span_window, {"-", "On a viaduct: model only the spans under the slabs plus boundary_spans at each end, entering and leaving whole (false: the whole viaduct)"});
    v.optional("boundary_spans", boundary_spans, {"-", "Spans kept beyond the slabs at each end of the span window"}, s::between(1, 1000));
  }
};

struct TrackConfig {
  double start = 0.0;       // m, chainage of the first slab's first end (= rail window start)
  int slab_count = 10;      // slabs in the window
  // Joint between two slabs [chosen: 0.05 m, so that 10 seats at 0.65 m repeat every 6.50 m on
  // 6.45 m CRTS II slabs and the rail supports stay evenly spaced across joints].
  double slab_gap = 0.05;   // m
  Foundation foundation = Foundation::kViaduct;
  RailSeatExchange rail_seat_exchange = RailSeatExchange::kHeld;
  // Height of the deck surface (the mortar's base) above the girder centroid [chosen: the
  // viaduct's default rail-top height 1.5 m minus rail 0.176, fastener ≈ 0.03, slab 0.20 and
  // mortar 0.03 m, rounded]: the lever arm of the lateral mortar force on the girder's roll.
  double deck_surface_height = 1.05;  // m
  // The substructure (slabs + deck) advances in steps of substructure_interval macro steps,
  // exchanging fastener forces and seat motion with the rails at that rate.
  int substructure_interval = 5;
  // A fresh run starts from the coupled static state under the wheels' static loads
  // (coupling/track/track_statics.hpp), not from an undeflected track; restarts load theirs.
  bool static_preload = true;
  TrackRailSettings rail;
  slab::SlabConfig slab = defaultSlab();
  EmbankmentConfig embankment;
  TrackWindowConfig window;
  // Slabs + deck: one implicit system (KLU); sdirk, fixed step = substructure_interval × H.
  IntegratorSettings integrator = defaultIntegrator();

  static slab::SlabConfig defaultSlab() {
    slab::SlabConfig s;
    // 10 × 4 elements (0.645 × 0.64 m) [chosen]: the slab's global modes (≤ 100 Hz) within a
    // few per cent and ≈ 4× fewer DOFs than the slab subsystem's 20 × 8 (README of
    // subsystems/slab: the seat compliance is then ~30 % too stiff, ≈ 2 % of the
    // pad + seat series stiffness).
    s.mesh.elements_length = 10;
    s.mesh.elements_width = 4;
    return s;
  }
  // SDIRK2 [chosen]: at the 0.5 ms exchange interval the staggered exchange, not the table,
  // sets the error (measured against 25 µs: rail history 1.27 % of its peak with SDIRK2, 1.28 %
  // with ESDIRK3; docs/validation.md), and it needs 2 stage solves instead of 3. Not the
  // trapezoidal rule (one solve, 26 % cheaper on the 300 m window): with no damping at ωh ≫ 1
  // the held exchanges ring the stiff seats undamped, and a 1000× stiffer track diverged
  // (TrainTrack.VeryStiffTrackReproducesTheRigidTrack; docs/performance.md). CHOLMOD's LDLᵀ
  // (the matrices are symmetric positive definite): one factor read twice per solve instead of
  // KLU's L and U, 1.16 → 0.77 ms per macro step on the 300 m window.
  static IntegratorSettings defaultIntegrator() {
    IntegratorSettings s;
    s.method = IntegrationMethod::kSdirk;
    s.table = DirkTable::kSdirk2;
    s.linear_solver = LinearSolver::kCholmodSimplicial;
    s.max_step = 5e-4;
    return s;
  }

  double slabPitch() const { return slab.length + slab_gap; }
  double windowLength() const { return slab_count * slabPitch(); }
  double slabStart(int j) const { return start + j * slabPitch(); }
  // The rails' configuration derived from the slabs: n_s = slab_count × seats supports, the
  // window n_s cells of one spacing, each centred on its seat, so it starts half a spacing
  // before the first seat (in the middle of the joint for centred seats: start − slab_gap/2)
  // and every support sits half a spacing into its cell. Then the support samples of the rail
  // modes are the DST-II basis: the fasteners couple wave number k only to its aliases 2n_s ± k
  // (what RailModalStepper relies on; with the window at the slab end instead, 0.30 m before
  // the first seat, they couple every odd difference of wave numbers).
  double railWindowStart() const { return start + slab.fastenerOffset() - 0.5 * slab.fasteners.spacing; }
  RailConfig railConfig() const {
    RailConfig r;
    r.window_length = windowLength();
    r.start = railWindowStart();
    r.support_spacing = slab.fasteners.spacing;
    r.support_offset = 0.5 * slab.fasteners.spacing;
    r.gauge = slab.fasteners.gauge;
    r.section = rail.section;
    r.fasteners = rail.fasteners;
    r.modes = rail.modes;
    r.fastener_coupling = rail.fastener_coupling;
    r.stepping = rail.stepping;
    r.output_points = rail.output_points;
    r.integrator = rail.integrator;
    return r;
  }

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("start", start, {"m", "Chainage of the first slab's first end (the rail window starts here)"});
    v.optional("slab_count", slab_count, {"-", "Number of slabs in the track window"}, s::between(1, 100000));
    v.optional("slab_gap", slab_gap, {"m", "Joint between consecutive slabs"}, s::nonNegative());
    v.choice("foundation", foundation, {{"viaduct", Foundation::kViaduct}, {"embankment", Foundation::kEmbankment}, {"transition", Foundation::kTransition}},
             {"-", "What the mortar rests on: the viaduct's deck (needs bridge), an embankment (base plate on subgrade), or transition: the slabs before the deck's start (the abutment at bridge.start) on the embankment, those on the deck on the girders (needs bridge)"});
    v.optional("deck_surface_height", deck_surface_height, {"m", "Deck surface (mortar base) above the girder centroid"}, s::nonNegative());
    v.optional("substructure_interval", substructure_interval, {"-", "Slabs + deck advance and exchange with the rails every this many macro steps"}, s::between(1, 10000));
    v.choice("rail_seat_exchange", rail_seat_exchange,
             {{"held", RailSeatExchange::kHeld}, {"midpoint", RailSeatExchange::kMidpoint}, {"secant", RailSeatExchange::kSecant}},
             {"-", "held: the seats' motion and the fastener forces of the exchange instant, held over the substructure step (a one-step lag that damps the girders' slow modes by about k_fasteners x step, coupling/track/README.md); midpoint: both predicted to the step's middle from their rates (second order in the step; unstable once the seats' modes are unresolved, omega*H > 4.5); secant: both predicted to the step's middle from the last two exchanged displacements, u + (u - u_prev)/2 (second order, stable to omega*H = 8.5)"});
    v.optional("static_preload", static_preload, {"-", "Start from the coupled static state of rails, slabs and foundation under the wheels' static loads (true) or from an undeflected track (false)"});
    v.section("rail", rail, {"", "Rails (modal Timoshenko beams) and fasteners"});
    v.section("slab", slab, {"", "One track slab (all slabs alike) on its CA mortar"});
    v.section("embankment", embankment, {"", "foundation embankment (and the embankment side of a transition): base plate and subgrade"});
    v.section("window", window, {"", "Sliding window (rails and slabs move with the train)"});
    v.section("integrator", integrator, {"", "SUNDIALS settings of the slabs + deck system"});
    const double pitch = slab.fasteners.count * slab.fasteners.spacing;
    v.check(std::abs(pitch - slabPitch()) <= 1e-9 * slabPitch(), "slab.fasteners.spacing",
            "the fastener spacing does not fit the slab: " + std::to_string(slab.fasteners.count) + " fasteners at " +
                slab::detail::num(slab.fasteners.spacing) + " m repeat every " + slab::detail::num(pitch) +
                " m, but slab length + slab_gap is " + slab::detail::num(slabPitch()) +
                " m (the rail supports must stay evenly spaced across the joints)");
    v.check(slab.start == 0.0, "slab.start", "the slabs are placed by track.start and track.slab_gap; leave slab.start out");
    // The rails' cut-offs over this window (RailModal refuses them too; here with the case's line).
    const double rail_cut_off[4] = {rail.modes.max_frequency_vertical, rail.modes.max_frequency_lateral, rail.modes.max_frequency_torsion,
                                    rail.modes.max_frequency_axial};
    const char* rail_cut_off_key[4] = {"rail.modes.max_frequency_vertical", "rail.modes.max_frequency_lateral", "rail.modes.max_frequency_torsion",
                                       "rail.modes.max_frequency_axial"};
    for (int d = 0; d < 4; ++d)
      if (rail_cut_off[d] > 0 && rail.modes.max_modes >= 1 && windowLength() > 0)
        v.check(railModesForCutOff(rail.section, windowLength(), d, rail_cut_off[d], rail.modes.max_modes + 1) <= rail.modes.max_modes,
                rail_cut_off_key[d], railModeLimitMessage(rail.section, windowLength(), d, rail_cut_off[d], rail.modes.max_modes));
    for (double x : rail.output_points)
      v.check(x > railWindowStart() && x < railWindowStart() + windowLength(), "rail.output_points",
              "chainage " + slab::detail::num(x) + " m is outside the rail window [" + slab::detail::num(railWindowStart()) + ", " +
                  slab::detail::num(railWindowStart() + windowLength()) + "] m");
  }
};

}  // namespace hstsim::track
