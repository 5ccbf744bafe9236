# expect: line_speed_above_profile.yaml:22:10: multibody_train.speed: must not exceed the line's speed at the start: line.speed_profile permits 30 m/s over the train (62.5 .. 112.5 m) and its braking curves ahead
# The train starts above the speed the profile permits over its length.
case:
  name: broken
simulation:
  duration: 0.6
  macro_step: 1.0e-3
output:
  interval: 2.0e-3
line:
  alignment:
    elements:
      - {type: straight, length: 2000.0}
  irregularity: {spectrum: chinese_hsr, seed: 7}
  sections:
    - {from: 0.0, to: 1000.0, structure: embankment, irregularity: {file: ../../../cases/lines/measured_irregularity_1650_1910.txt}}
    - {from: 1000.0, to: 2000.0, structure: embankment}
  speed_profile: {chainage: [0.0], speed: [30.0]}
multibody_train:
  include: ../../../cases/library/train_crh380a_multibody.yaml
  formation: [motor, trailer]
  speed: 40.0
  start: 100.0
  integrator: {method: zhai, step: 2.5e-4}
  longitudinal_motion: free
  traction:
    include: ../../../cases/library/traction_crh380a_multibody.yaml
    line_speed: {braking_deceleration: 0.5}
wheel_rail:
  wheel_profile: ../../../cases/library/profiles/MBench_S1002_v3.prw
  rail_profile: ../../../cases/library/profiles/MBench_UIC60_v3.prr
  flange_back: 1.353
  nominal_radius: 0.43
