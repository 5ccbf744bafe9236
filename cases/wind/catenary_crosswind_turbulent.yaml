# EN 50318:2002 reference catenary and pantograph at 300 km/h under a turbulent crosswind
# (issue 16): the case's one wind field (wind: below) drives both wires' drag, sampled at their
# nodes (chainage, wire height), with the wires' quasi-steady aerodynamic damping. Four of the
# library's ten 60 m spans keep the run short; the pantograph crosses them in 2.88 s.
# The wind [chosen, illustrative]: 25 m/s at 4 m from the left (β_w = 90°), power-law profile,
# Kaimal (IEC 61400-1) turbulence with I_u = 0.15, generated at the contact-wire (5.3 m) and
# messenger (6.5 m) heights every 4 m along the line (L_u = 30 m at 5.3 m: spacing < L_u/4),
# seed 2026, period 60 s (resolved 1/60 Hz to 10 Hz; the run uses its first 2.88 s).
# The lateral and vertical planes of the wires are decoupled in this linear model, so the
# crosswind moves the contact wire across the strip (checked against the strip's half-width at
# every exchange) and the vertical turbulence w adds a small vertical load.
case:
  name: catenary_crosswind_turbulent
  description: EN 50318:2002 catenary (4 spans) and pantograph at 300 km/h under a turbulent crosswind (Kaimal, seed 2026)

simulation:
  duration: 2.88        # s: first support to the last (240 m) at 83.33 m/s
  macro_step: 1.0e-3    # s

output:
  interval: 1.0e-3      # s

checkpoint:
  segment: 0.1
  interval: 1.0
  keep: 2

catenary:
  include: ../library/catenary_en50318_2002.yaml
  span_count: 4
  wind:
    air_density: 1.225            # kg/m^3
    rail_height: 0.0              # m: on the ground
    aerodynamic_damping: true
    contact_wire: {diameter: 0.0132, drag_coefficient: 1.1}   # m: 120 mm^2 grooved wire [chosen]
    messenger: {diameter: 0.0105, drag_coefficient: 1.1}      # m: 70 mm^2 bronze strand [chosen]

pantographs:
  - include: ../library/pantograph_en50318_2002.yaml
    name: pantograph
    speed: 83.33333333333333   # m/s (300 km/h)
    x0: 0.0                    # m: at the first support

couplings:
  pantograph_contact:
    stiffness: 5.0e4
    friction: 0.0

wind:
  mean:
    speed: 25.0                 # m/s at 4 m
    reference_height: 4.0
    direction: 90.0             # deg: from the left
    profile: power_law
    exponent: 0.16
  turbulence:
    spectrum: kaimal
    intensity: 0.15
    heights: [5.3, 6.5]         # m: contact wire, messenger
    start: 0.0
    length: 240.0
    spacing: 4.0
    duration: 60.0
    time_step: 0.05
    seed: 2026

current_collection:
  window: [60.0, 180.0] # m: spans 2 and 3 of 4
  lowpass: 20.0         # Hz
