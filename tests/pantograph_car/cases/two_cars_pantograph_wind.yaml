# Test case (tests/pantograph_car): two_cars_pantograph.yaml (the EN 50318:2002 pantograph on the
# roof of the rear car of a two-car CRH380A-like multibody train, Jacobi order, 0.3 s) under a
# mean wind of 20 m/s from 60° (a head-wind component of 10 m/s and a crosswind from the left of
# 17.3 m/s), sampled by the wires, the cars (quasi-steady loads, example ballast tables, ramped in
# over 0.2 s) and the pantograph's aerodynamic uplift (the apparent head wind): the carbody of the
# rear car carries both the pantograph's base reaction and the aerodynamic load.
case:
  name: two_cars_pantograph_wind
simulation:
  duration: 0.3
  macro_step: 1.0e-3
  order: jacobi          # components advance concurrently: results must not depend on --threads
output:
  interval: 1.0e-3
checkpoint: {segment: 0.05, interval: 0.1, keep: 5}
catenary:
  include: ../../../cases/library/catenary_en50318_2002.yaml
  span_count: 3
  wind:
    contact_wire: {diameter: 0.0132, drag_coefficient: 1.1}   # m [chosen, as cases/wind]
    messenger: {diameter: 0.0105, drag_coefficient: 1.1}
pantographs:
  - include: ../../../cases/library/pantograph_en50318_2002.yaml
    name: pantograph
    car: 1
    mount: {x: 8.75, y: 0.1, height: 4.0}
    aero: {a: 0.012312, b: 0.00612, c: -0.2}   # N, v in m/s: the DSA380 curve of cases/library/pantograph_dsa380.yaml
couplings:
  pantograph_contact: {stiffness: 5.0e4}
current_collection:
  window: [60.0, 120.0]
line:
  alignment:
    rail_distance: 1.5
    elements:
      - {type: straight, length: 1000.0}
  irregularity:
    spectrum: chinese_hsr
    seed: 2026
    wavelength_min: 1.0
    wavelength_max: 120.0
    spacing: 0.25
    start: 0.0
    length: 400.0
multibody_train:
  include: ../../../cases/library/train_crh380a_multibody.yaml
  formation: [motor, trailer]
  speed: 83.33333333333333
  start: 91.25              # m: the rear car's centre at 66.25 m, the pantograph (x 8.75 m) at 75 m
  irregularity_ramp: 5.0
  partitions: 2
  integrator: {method: zhai, step: 2.5e-4}
wheel_rail:
  wheel_profile: ../../../cases/library/profiles/MBench_S1002_v3.prw
  rail_profile: ../../../cases/library/profiles/MBench_UIC60_v3.prr
  rail_cant: 0.0
  gauge: 1.435
  flange_back: 1.353
  nominal_radius: 0.43
  creep_model: polach_dry
  table_range: 0.012
  table_step: 5.0e-4
running_evaluation:
  skip: 0.0
wind:
  mean: {speed: 20.0, direction: 60.0, reference_height: 4.0}
aerodynamics:
  tables:
    head: ../../../cases/library/aero/head_ballast.csv
    tail: ../../../cases/library/aero/tail_ballast.csv
  ground: ballast
  ramp: 0.2
