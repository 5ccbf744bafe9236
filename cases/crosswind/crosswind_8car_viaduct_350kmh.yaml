# EN 14067-6 §5.5-style crosswind run on the coupled line (issue 16): the 8-car CRH380A-like EMU
# of cases/train_track_bridge/crh380a_8car_viaduct_350kmh.yaml (multibody cars on CRTS II slab
# track on 32 m box girders, sliding windows) at 350 km/h through the "Chinese hat" gust
# (cases/library/gust_chinese_hat_chosen.yaml: constants CHOSEN, NOT EN 14067-6 Annex values)
# on the open viaduct: ground configuration viaduct.
# Coefficient tables: cases/library/aero/*_viaduct.csv, EXAMPLE, NOT MEASURED. Compare with
# crosswind_8car_viaduct_barrier_350kmh.yaml (the same run behind a wind barrier).
# The wind [chosen]: 15 m/s from the left (β_w = 90°) at 4 m above the ground, power-law profile
# (α = 0.16); the top of rail is 14 m above the ground (pier 10 m + bearing, girder and track
# [chosen]), so the cars sample it at 18 m: 19.1 m/s mean, the gust's peak increment
# A I_u ū = 6.75 m/s scaled the same way to 8.6 m/s. The mean loads fade in over 3 s (the carbody's
# lateral–roll mode is ≈ 0.6 Hz); the gust (stationary, centred at 647.5 m) meets the head car's
# centre at 4.5 s and the tail car's (175 m behind) at 6.3 s. `hstsim report` gives each bogie's
# EN 14067-6 criterion (mean ΔQ/Q0 of its windward wheels after the 2 Hz low-pass, limit 0.9).
# Every key: docs/case-format.md.
case:
  name: crosswind_8car_viaduct_350kmh
  description: 8-car CRH380A-like EMU at 350 km/h on the slab-track viaduct through the Chinese-hat gust (chosen constants, example coefficient tables)

simulation:
  duration: 6.8          # s: 661 m; the lead car's front wheelset ends at 880 m on the 960 m deck
  macro_step: 1.0e-4     # s: the wheel-rail exchange (numerics.md: contact ~1 kHz) = the cars' Zhai step

output:
  interval: 1.0e-3       # s

checkpoint:
  segment: 0.02          # s: the windows move at segment boundaries (1.9 m per segment)
  interval: 1.0          # s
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
    length: 1000.0

bridge:
  spans: [32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32]   # m: 960 m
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

wind:
  mean: {speed: 15.0, direction: 90.0, reference_height: 4.0, profile: power_law, exponent: 0.16}
  gust: {include: ../library/gust_chinese_hat_chosen.yaml, centre: 647.5}

aerodynamics:
  tables:
    head: ../library/aero/head_viaduct.csv
    middle: ../library/aero/middle_viaduct.csv
    tail: ../library/aero/tail_viaduct.csv
  ground: viaduct
  ground_height: 14.0     # m: top of rail above the ground [chosen: pier 10 m + bearing, girder and track]
  ramp: 3.0
