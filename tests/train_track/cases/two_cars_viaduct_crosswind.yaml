# The train–track tests' two cars on the viaduct under a constant crosswind (coupling/aero_car on
# the flexible line): 10 m/s from the left at 4 m above the ground, power-law profile, the cars on
# a deck whose top of rail is 14 m above the ground (so they sample the wind at 18 m), viaduct
# tables (cases/library/aero, EXAMPLE, not measured). Six 32 m girders, twelve slabs (78 m) in
# the sliding windows; the rear wheelset starts at 10 m and the lead one ends at 110 m after 0.6 s.
# The loads fade in over 0.4 s (half-cosine) and are held for 0.2 s.
case:
  name: two_cars_viaduct_crosswind
simulation:
  duration: 0.6
  macro_step: 1.0e-4
output:
  interval: 5.0e-4
checkpoint:
  segment: 0.01
  interval: 0.2
line:
  alignment:
    elements:
      - {type: straight, length: 400.0}
  irregularity:
    spectrum: chinese_hsr
    seed: 11
    start: 0.0
    length: 300.0
bridge:
  spans: [32, 32, 32, 32, 32, 32]
  elements_per_span: 16
  girder:
    mass_per_length: 2.8324e4   # kg/m: the reference's 2.972e4 less the modelled slabs and rails
  piers: {model: beam, height: 10.0}
  damping: {model: rayleigh, ratio: 0.02, frequencies: [5.7, 22.9]}
track:
  start: 2.25
  slab_count: 12
  foundation: viaduct
  substructure_interval: 5
  window:
    sliding: true
    boundary: 8.0
    slabs_per_shift: 1
    span_window: true
    boundary_spans: 1
  rail:
    modes:
      max_frequency_vertical: 2000.0
      max_frequency_lateral: 1000.0
      max_frequency_torsion: 1000.0
    output_points: [48.0]
    integrator: {method: sdirk, max_step: 1.0e-4}
  integrator: {method: sdirk, max_step: 5.0e-4}
multibody_train:
  include: ../../../cases/library/train_crh380a_multibody.yaml
  formation: [motor, trailer]
  speed: 97.2222222222222
  start: 45.0             # lead car centre: wheelsets from 10 m to 55 m at t = 0
  irregularity_ramp: 5.0
  partitions: 2
  integrator: {method: zhai, step: 1.0e-4}
wheel_rail:
  wheel_profile: ../../../cases/library/profiles/MBench_S1002_v3.prw
  rail_profile: ../../../cases/library/profiles/MBench_UIC60_v3.prr
  flange_back: 1.353
  nominal_radius: 0.43
wind:
  mean: {speed: 10.0, direction: 90.0, reference_height: 4.0, profile: power_law, exponent: 0.16}
aerodynamics:
  tables:
    head: ../../../cases/library/aero/head_viaduct.csv
    tail: ../../../cases/library/aero/tail_viaduct.csv
  ground: viaduct
  ground_height: 14.0     # m: pier 10 m + bearing, girder and slab track to the top of rail [chosen]
  ramp: 0.4
