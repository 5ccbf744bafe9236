# expect: line_speed_without_profile.yaml:28:17: multibody_train.traction.line_speed: the driver follows line.speed_profile: give the line its speed_profile
# traction.line_speed without a speed profile on the line.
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

multibody_train:
  include: ../../../cases/library/train_crh380a_multibody.yaml
  formation: [motor, trailer]
  speed: 40.0
  start: 100.0
  integrator: {method: zhai, step: 2.5e-4}
  longitudinal_motion: free
  traction:
    include: ../../../cases/library/traction_crh380a_multibody.yaml
    line_speed: {}
wheel_rail:
  wheel_profile: ../../../cases/library/profiles/MBench_S1002_v3.prw
  rail_profile: ../../../cases/library/profiles/MBench_UIC60_v3.prr
  flange_back: 1.353
  nominal_radius: 0.43
