# Yang & Yau's benchmark: one sprung mass crossing a 25 m simple beam at 100 km/h.
# Source: Yang, Y.B. & Yau, J.D. (1997), "Vehicle-bridge interaction element for dynamic
# analysis", J. Struct. Eng. (ASCE) 123(11); also Yang, Yau & Wu (2004), Vehicle-Bridge
# Interaction Dynamics, World Scientific, §2.7. The setting as the open vfife verification
# (maolin2000/vfife, cases/case_38_sprung_mass_crossing.yaml) states it: L = 25 m, E = 2.87e9 Pa,
# I = 2.9 m4, m = 2303 kg/m, no beam damping, Euler-Bernoulli; Mv = 5750 kg on kv = 1595 kN/m,
# no damper, no unsprung mass; v = 100 km/h, the mass enters at the left support in static
# equilibrium at t = 0 and leaves at t = 0.9 s; smooth deck. Reference values and what hstsim's
# model changes: docs/validation.md ("Yang & Yau"), test VehicleBridge.YangYau... in
# tests/validation/test_yang_yau.cpp.
# The masses ride on the bare deck (sprung_masses without track: coupling/moving_load,
# SprungMassesOnDeck), the benchmark's vehicle-bridge interaction without a track layer.
case:
  name: yang_yau_sprung_mass_25m
  description: Yang & Yau (1997) sprung mass (5750 kg, 1595 kN/m) crossing a 25 m simple beam at 100 km/h

simulation:
  duration: 0.9          # s: 25 m at 100/3.6 m/s, the mass reaches the right support
  macro_step: 1.0e-4     # s: the deck-mass exchange; resolves the masses' contact mode (~1 kHz, ω·H ≈ 0.65)

output:
  interval: 1.0e-4       # s: every step (the mass is at midspan at step 4500 exactly)

checkpoint:
  segment: 0.05          # s
  interval: 1.0          # s (none in this short run)
  keep: 1

bridge:
  spans: [25]            # m: L
  start: 0.0             # m: the left support; the mass starts on it
  elements_per_span: 32  # Hermite frame elements (Euler-Bernoulli, consistent mass): f1 converged to < 1e-7
  girder:
    youngs_modulus: 2.87e9      # Pa: E
    vertical_inertia: 2.9       # m4: I (EI = 8.323e9 N m2)
    mass_per_length: 2303.0     # kg/m: m (f1 = 4.7779 Hz)
  bearings:
    rigid: true                 # simple supports: the girder ends pinned (the benchmark's beam)
  piers:
    model: rigid                # one span: no piers; the abutments rigid
  damping:
    model: none                 # no beam damping
  integrator:
    method: sdirk               # fixed step, ESDIRK3 (the default table): the beam's modes up to
    max_step: 1.0e-4            # ~1 kHz resolved at the exchange step

sprung_masses:
  speed: 27.7777777777778       # m/s = 100 km/h
  start: 0.0                    # m: the mass at the left support at t = 0
  gravity: 9.80665              # m/s2: the reference values' g (static force 56 388.2 N)
  axle_offsets: [0.0]           # one axle
  axle:
    # The benchmark has no unsprung mass; hstsim's masses need a wheel on the contact. 50 kg
    # [chosen]: the Hertz contact mode (2 x 1.07e9 N/m against 50 kg, ~1 kHz) stays resolved by
    # the 0.1 ms step (ω·H ≈ 0.65, as for the track cases' wheelsets); the sprung part is reduced
    # by it so that the weight (and the static force on the deck) is the benchmark's 5750 kg.
    # Its cost, computed by the modal reference of the test: peak deflection -0.011 %, the
    # mass's acceleration -0.9 %, the force's extremes -0.7 / -7.5 N.
    wheel_mass: 50.0            # kg
    sprung_mass: 5700.0         # kg: Mv - wheel_mass
    suspension_stiffness: 1.595e6   # N/m: kv
    suspension_damping: 0.0     # N s/m: no damper
    contact: hertz              # Zhai's Hertz law, default G (static compression 0.04 mm)
  integrator:
    method: sdirk
    max_step: 1.0e-4            # s
