# A 16-car CRH380A-like EMU of multibody cars at 350 km/h running from straight track through a
# 300 m clothoid into a 7000 m curve with 175 mm cant (balance speed 376 km/h: 31 mm cant excess
# at 350 km/h), TB/T 3352-2014 irregularities, rigid track. The car ends turn against each other
# by the chord angle in the curve (windshield moments, coupler lateral force). Car by car in 2
# partitions (run with --threads 2 to advance them concurrently).
case:
  name: crh380a_16car_350kmh_curve
  description: 16-car CRH380A-like EMU (multibody cars) at 350 km/h into a 7000 m curve with 175 mm cant
simulation:
  duration: 8.0          # s: 778 m; the lead car enters the curve at 2.1 s, the last car at 6.2 s
  macro_step: 1.0e-3
output:
  interval: 2.0e-3
checkpoint: {segment: 0.1, interval: 2.0, keep: 2}
line:
  alignment:
    rail_distance: 1.5
    elements:
      - {type: straight, length: 500.0}
      - {type: transition, length: 300.0}
      - {type: curve, length: 2000.0, radius: 7000.0, cant: 0.175}
  irregularity:
    spectrum: chinese_hsr
    seed: 2027
    wavelength_min: 1.0
    wavelength_max: 120.0
    spacing: 0.25
    start: 0.0
    length: 1300.0
multibody_train:
  include: ../library/train_crh380a_multibody.yaml
  formation: [motor, motor, trailer, motor, motor, trailer, motor, motor,
              motor, motor, trailer, motor, motor, trailer, motor, motor]
  speed: 97.2222222222222   # m/s = 350 km/h
  start: 400.0              # m, lead car centre at t = 0 (the last car's at 25 m)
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
running_evaluation:
  skip: 0.5
