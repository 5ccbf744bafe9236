# Wind on the whole coupled line on the viaduct (issue 16): the 8-car CRH380A-like EMU of
# cases/crosswind/crosswind_8car_viaduct_350kmh.yaml (multibody cars on CRTS II slab track on 32 m
# box girders, sliding slab and span windows) at 350 km/h in a turbulent crosswind that loads both
# the cars (coupling/aero_car, the viaduct tables) and the girders of the track's structure
# (coupling/aero_deck, bridge.wind: the quasi-steady strip loads of aerodynamics.md §6 in the
# structure's residual, with-train coefficients where the cars' wheelsets ± overhang cover an
# element). One wind field: the cars sample it at 18 m, the girders at 12 m.
# Coefficient tables: cases/library/aero/*_viaduct.csv and deck_box_girder_example.yaml, EXAMPLE,
# NOT MEASURED.
# The wind [chosen, illustrative]: 15 m/s from the left (beta_w = 90°) at 4 m above the ground,
# power-law profile (α = 0.16): 18.9 m/s at the girder axis (12 m: the top of rail at 14 m less the
# deck surface's 1.05 m above the centroid and ≈ 0.9 m of track), 19.1 m/s at the cars' 18 m;
# Kaimal (IEC 61400-1) turbulence, I_u = 0.15 at both levels, every 4 m along the deck, seed 2026,
# period 20 s resolved to 10 Hz; no gust. The cars' mean loads fade in over 1 s (short, to keep
# the run short: the ramp excites the carbodies' ≈ 0.6 Hz lateral–roll mode somewhat); the deck
# starts from its static state under the wheels and the mean wind (static preload).
# A 1.5 s demonstration on 14 spans (448 m), not a design run. Every key: docs/case-format.md.
case:
  name: crosswind_8car_track_deck_wind_350kmh
  description: 8-car CRH380A-like EMU at 350 km/h on the slab-track viaduct in a turbulent crosswind on the cars and the track's girders (example coefficients)

simulation:
  duration: 1.5          # s: 146 m; the lead car's front wheelset ends at 366 m on the 448 m deck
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
  spans: [32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32]   # m: 448 m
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
  wind:
    include: ../library/aero/deck_box_girder_example.yaml
    deck_height: 12.0       # m: girder axis above the ground [chosen, see above]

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
  turbulence:
    spectrum: kaimal
    intensity: 0.15
    heights: [12.0, 18.0]       # m: the girder axis, the cars' reference height (ground_height + 4 m)
    start: -20.0
    length: 488.0               # m: the deck [0, 448] with 20 m either side
    spacing: 4.0
    duration: 20.0
    time_step: 0.05
    seed: 2026

aerodynamics:
  tables:
    head: ../library/aero/head_viaduct.csv
    middle: ../library/aero/middle_viaduct.csv
    tail: ../library/aero/tail_viaduct.csv
  ground: viaduct
  ground_height: 14.0     # m: top of rail above the ground [chosen: pier 10 m + bearing, girder and track]
  ramp: 1.0
