# An 8-car CRH380A-like EMU of multibody cars (7 bodies x 6 DOF each, vehicle library) at 350 km/h
# on straight ballastless track with TB/T 3352-2014 irregularities, rigid track, S1002 / UIC60 1:40,
# Polach creep. Cars joined by couplers, end dampers and windshields with their attachment points;
# integrated car by car (cyclic-variable method, Zhai at 0.25 ms) in 2 partitions. The lead car is
# held at the prescribed speed (its holding force is the traction the train needs); the other
# carbodies move freely along the line.
case:
  name: crh380a_8car_350kmh
  description: 8-car CRH380A-like EMU (multibody cars) at 350 km/h on straight track with irregularities
simulation:
  duration: 3.0          # s: 292 m
  macro_step: 1.0e-3
output:
  interval: 2.0e-3       # s: 500 Hz for the ride weightings and the 20 Hz force low-pass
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
    length: 700.0
multibody_train:
  include: ../library/train_crh380a_multibody.yaml
  formation: [motor, motor, trailer, motor, motor, trailer, motor, motor]
  speed: 97.2222222222222   # m/s = 350 km/h
  start: 200.0              # m, lead car centre at t = 0 (the last car's at 25 m)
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
