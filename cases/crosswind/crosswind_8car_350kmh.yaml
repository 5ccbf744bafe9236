# 8-car CRH380A-like EMU (multibody cars, cases/train/crh380a_8car_350kmh.yaml's train) at
# 350 km/h on straight rigid track with TB/T 3352 irregularities under a mean crosswind of 20 m/s
# from the left at 4 m (ψ = 11.6° on every car), standard (ballast) ground, through the "Chinese
# hat" gust of EN 14067-6 §5.5 (cases/library/gust_chinese_hat_chosen.yaml: constants CHOSEN, NOT
# the standard's Annex values; peak increment A I_u ū = 9 m/s, stationary, centred at 735 m: the
# head car's centre meets it at 5.5 s, the tail car's, 175 m behind, at 7.3 s). Head, middle and
# tail cars with their own EXAMPLE coefficient tables (cases/library/aero: not measured). The mean
# loads fade in over the first 4 s (with a 1 s ramp the head car reached 0.77, with 4 s 0.51: the
# ramp excited the carbody). `hstsim report` gives each car's EN 14067-6 criterion (the mean ΔQ/Q0
# of each bogie's windward wheels, 2 Hz low-pass). On the viaduct: crosswind_8car_viaduct_350kmh.yaml
# and crosswind_8car_viaduct_barrier_350kmh.yaml.
case:
  name: crosswind_8car_350kmh
  description: 8-car CRH380A-like EMU at 350 km/h under a crosswind with the Chinese-hat gust (chosen constants, example coefficient tables)

simulation:
  duration: 8.5          # s: the loads fade in over 4 s (slow against the ≈ 0.6 Hz carbody lateral-roll mode), then the gust passes every car
  macro_step: 1.0e-3

output:
  interval: 2.0e-3

checkpoint: {segment: 0.1, interval: 1.0, keep: 2}

line:
  alignment:
    rail_distance: 1.5
    elements:
      - {type: straight, length: 2000.0}
  irregularity:
    spectrum: chinese_hsr
    seed: 2026
    wavelength_min: 1.0
    wavelength_max: 120.0
    spacing: 0.25
    start: 0.0
    length: 1100.0

multibody_train:
  include: ../library/train_crh380a_multibody.yaml
  formation: [motor, motor, trailer, motor, motor, trailer, motor, motor]
  speed: 97.2222222222222   # m/s = 350 km/h
  start: 200.0
  scheme: cyclic
  partitions: 2
  integrator: {method: zhai, step: 2.5e-4}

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

wind:
  mean: {speed: 20.0, direction: 90.0, reference_height: 4.0}
  gust: {include: ../library/gust_chinese_hat_chosen.yaml, centre: 735.0}

aerodynamics:
  tables:
    head: ../library/aero/head_ballast.csv
    middle: ../library/aero/middle_ballast.csv
    tail: ../library/aero/tail_ballast.csv
  ground: ballast
  ramp: 4.0

running_evaluation:
  skip: 0.5
