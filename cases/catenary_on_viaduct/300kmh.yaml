# The EN 50318:2002 reference catenary over the quickstart viaduct (ten simply supported 32 m PC
# box girders on 10 m piers, x = 0..320 m), its poles on catenary masts (cases/library/
# mast_h_beam_example.yaml): the masts at 0, 60, ..., 300 m stand on the deck, those at -60 m and
# from 360 m on, beyond the deck's ends, on the ground. The 8-car moving-load train at 300 km/h
# shakes the deck; the deck's motion at each mast (translation, roll, pitch) moves the mast's base
# and its first bending modes carry it to the support point, the catenary's pole base
# (coupling/catenary_deck). The EN 50318 two-mass pantograph runs at the train's speed on a fixed
# base. Outputs: masts/support_* (support-point motion), masts/tip_deflection_* (the masts'
# elastic deflection), pantograph/contact_lateral (the wire's lateral position on the strip).
# Every key is described in docs/case-format.md.
case:
  name: catenary_on_viaduct_300kmh
  description: EN 50318:2002 catenary on masts over the 32 m viaduct, moving-load train and pantograph at 300 km/h

simulation:
  duration: 4.5          # s: the pantograph from x = -50 m to 325 m, past the deck's end
  macro_step: 1.0e-3     # s: the catenary's step (the contact point moves 0.1 m per step)

output:
  interval: 1.0e-3       # s

checkpoint:
  segment: 0.1           # s
  interval: 2.0          # s
  keep: 2

bridge:
  spans: [32, 32, 32, 32, 32, 32, 32, 32, 32, 32]   # m
  elements_per_span: 8
  bearings:
    vertical_stiffness: 6.0e9    # N/m per bearing
    vertical_damping: 2.0e6      # N*s/m per bearing
  piers:
    model: beam
    height: 10.0                 # m
  damping:
    model: rayleigh
    ratio: 0.02
    frequencies: [5.7, 22.9]     # Hz: first two vertical modes of a span
  integrator:
    # The quickstart's TR-BDF2 + CHOLMOD at the catenary's 1 ms macro step.
    method: sdirk
    table: trbdf2
    linear_solver: cholmod_simplicial
    max_step: 1.0e-3             # s, the fixed step
    rtol: 1.0e-6
    atol_displacement: 1.0e-9    # m
    atol_velocity: 1.0e-7        # m/s

train:
  speed: 83.3333333333333        # m/s = 300 km/h
  start: -1.0                    # m: the leading axle reaches the first abutment after ~10 ms
  formation:
    cars: 8
    car_length: 25.0             # m
    bogie_spacing: 17.5          # m
    wheelbase: 2.5               # m
    axle_load: 140.0e3           # N

catenary:
  include: ../library/catenary_en50318_2002.yaml
  start: -60.0                   # m: the first support on the ground, 60 m before the abutment

masts:
  include: ../library/mast_h_beam_example.yaml
  foundation: deck_and_ground    # on the deck where it is, on the ground beyond its ends

pantographs:
  - include: ../library/pantograph_en50318_2002.yaml
    name: pantograph
    speed: 83.3333333333333      # m/s (300 km/h), with the train
    x0: -50.0                    # m

couplings:
  pantograph_contact:
    stiffness: 5.0e4     # N/m, the common penalty choice (reference sheet)
    friction: 0.0
  axle_loads:
    interval: 1
    predictor_lambda: 0.0

current_collection:
  window: [60.0, 300.0]  # m: the spans over the deck
  lowpass: 20.0          # Hz
