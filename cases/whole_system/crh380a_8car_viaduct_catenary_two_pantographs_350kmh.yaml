# The two-pantograph variant of crh380a_8car_viaduct_catenary_350kmh.yaml: both pantographs of the
# CRH380A-like set raised, on cars 4 and 6 (indices 3 and 5), 50 m apart; the trailing one runs in
# the wave the leading one leaves in the wire. Otherwise the same case:
# The whole coupled system (issue 15): the 8-car CRH380A-like multibody EMU at 350 km/h on CRTS II
# slab track on sixteen 32 m box girders (cases/train_track_bridge/crh380a_8car_viaduct_350kmh.yaml:
# every wheel on the flexible rails, rails on slabs on girders on piers, sliding windows, TB/T 3352
# irregularities), with a raised DSA380 pantograph on the roof of the 4th car (index 3) under the
# Chinese 350 km/h simple catenary (cases/library/catenary_cn350_simple.yaml). The pantograph's base
# follows the carbody at its mount (coupling/pantograph_car), so the bridge's and the track's motion
# reach the contact through the train; its base reaction acts back on the carbody.
# The catenary here stands on rigid ground: the deck at rest under a train moves its masts by
# under 1 mm; the El Centro variant puts the masts on the deck (`masts:`).
# Every key: docs/case-format.md.
case:
  name: crh380a_8car_viaduct_catenary_two_pantographs_350kmh
  description: 8-car CRH380A-like multibody EMU at 350 km/h on slab track on a 16-span viaduct, two raised DSA380 pantographs on cars 4 and 6 (50 m apart) under the CN 350 km/h simple catenary

simulation:
  duration: 2.5          # s: 243 m; the lead car's front wheelset ends at 463 m on the 512 m deck
  macro_step: 1.0e-4     # s: the wheel-rail exchange = the cars' Zhai step

output:
  interval: 1.0e-3       # s

checkpoint:
  segment: 0.02          # s: the track's windows move at segment boundaries
  interval: 0.5          # s
  keep: 2

line:
  alignment:
    rail_distance: 1.5
    elements:
      - {type: straight, length: 2000.0}
  irregularity:
    spectrum: chinese_hsr   # TB/T 3352-2014
    seed: 2026
    wavelength_min: 1.0
    wavelength_max: 120.0
    spacing: 0.25
    start: 0.0
    length: 700.0

bridge:
  spans: [32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32]   # m
  elements_per_span: 16     # 2 m elements: the mortar of a 6.45 m slab rests on 4-5 of them
  girder:
    # The reference's 2.972e4 kg/m includes the track; the FE slabs (1275 kg/m) and rails
    # (2 x 60.64 kg/m) are modelled, so they come off here.
    mass_per_length: 2.8324e4   # kg/m
  piers:
    model: beam
    height: 10.0            # m
  damping:
    model: rayleigh
    ratio: 0.02
    frequencies: [5.7, 22.9]   # Hz

track:
  start: 2.25               # m: the slab window starts on the first span
  slab_count: 38            # 247 m: the train's 195 m of wheelsets, 20 m each side, one shift
  slab_gap: 0.05            # m
  foundation: viaduct
  deck_surface_height: 1.05 # m above the girder centroid
  substructure_interval: 5  # slabs + girders step 0.5 ms, exchanging with the rails at that rate
  window:
    sliding: true
    # m behind the last and ahead of the first wheelset: within 0.2 % of a fixed 410 m window for the
    # wheel, rail, slab and deck maxima; the bearings' longitudinal forces 4 % low (30 m: 1 %)
    # (docs/validation.md, "Rail modes and the window length")
    boundary: 20.0
    slabs_per_shift: 1
    span_window: true
    boundary_spans: 1
  rail:
    modes:
      # Cut-offs [chosen, as in track_viaduct_sprung_masses.yaml]: vertical 2 kHz (twice the
      # pinned-pinned frequency), lateral and torsion 1 kHz.
      max_frequency_vertical: 2000.0   # Hz
      max_frequency_lateral: 1000.0    # Hz
      max_frequency_torsion: 1000.0    # Hz
    output_points: [144.0]  # m: midspan of the fifth girder
    integrator:
      method: sdirk
      max_step: 1.0e-4      # s
  integrator:
    method: sdirk
    max_step: 5.0e-4        # s: = substructure_interval x macro_step
    # CHOLMOD's simplicial LDLT for the slabs + girders (symmetric positive definite): the
    # structure's step 30 % cheaper than KLU's LU, the same results to round-off
    # (docs/performance.md, "Train on the flexible line").
    linear_solver: cholmod_simplicial

multibody_train:
  include: ../library/train_crh380a_multibody.yaml
  formation: [motor, motor, trailer, motor, motor, trailer, motor, motor]
  speed: 97.2222222222222   # m/s = 350 km/h
  start: 210.0              # m, lead car centre at t = 0: the rear wheelset at 25 m, on the window
  scheme: cyclic
  partitions: 2
  integrator: {method: zhai, step: 1.0e-4}

wheel_rail:
  wheel_profile: ../library/profiles/MBench_S1002_v3.prw
  rail_profile: ../library/profiles/MBench_UIC60_v3.prr
  rail_cant: 0.0
  gauge: 1.435
  flange_back: 1.353
  nominal_radius: 0.43
  creep_model: polach_dry
  table_range: 0.012
  table_step: 5.0e-4

running_evaluation:
  skip: 0.5

# The catenary: ten 50 m spans from chainage 50 m (the pantograph runs from 126 m to 369 m).
catenary:
  include: ../library/catenary_cn350_simple.yaml
  start: 50.0
  # The catenary advances every 10 macro steps (1 ms, its validated step and exchange: the
  # EN 50318 and CN cases run at 1 ms) while the cars and rails step at 0.1 ms.
  advance_interval: 10

pantographs:
  - include: ../library/pantograph_dsa380.yaml
    name: leading
    car: 3                                   # the 4th car (CRH380A: pantographs on cars 4 and 6)
    mount: {x: -8.75, y: 0.0, height: 4.0}   # m: over the rear bogie centre [chosen], the library's base height
    # The pantograph (three masses, ≈ 20 kg) steps with the cars at the macro step: its base
    # follows the carbody every 0.1 ms.
    integrator: {method: sdirk, table: esdirk3, max_step: 1.0e-4}
    # speed and x0 follow the car: 97.22 m/s, 210 - 3 x 25 - 8.75 = 126.25 m at t = 0
  - include: ../library/pantograph_dsa380.yaml
    name: trailing
    car: 5                                   # the 6th car: 50 m behind
    mount: {x: -8.75, y: 0.0, height: 4.0}
    integrator: {method: sdirk, table: esdirk3, max_step: 1.0e-4}
    # x0 = 210 - 5 x 25 - 8.75 = 76.25 m at t = 0

couplings:
  pantograph_contact:
    stiffness: 5.0e4     # N/m, as the CN 350 km/h cases
    interval: 10         # macro steps: the contact force exchanged at the catenary's rate
  pantograph_base:
    interval: 1          # macro steps: carbody motion to the base, base reaction to the carbody

current_collection:
  window: [200.0, 300.0] # m: spans 4 and 5 of 10 (the trailing pantograph passes them from 1.3 s to 2.3 s)
  lowpass: 20.0          # Hz
