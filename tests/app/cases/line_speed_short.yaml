# The speed profile driving the train and a measured section (test_line.cpp): 2 CRH380A-like
# multibody cars with the library's drives, free longitudinal motion, the driver following the
# line's speed profile (traction.line_speed); the lead car from 1700 m at 29 m/s on a 30 m/s
# stretch that rises to 40 m/s over 1720 .. 1740 m: the driver holds 29 m/s until the train's
# rear is on the rise (at ~1.9 s), then takes full notch toward 39 m/s; the cars run on
# the embankment whose irregularity is the shipped synthetic measured file
# (cases/lines/measured_irregularity_1650_1910.txt, 1660 .. 1900 m), joined to the line's
# spectrum by the 20 m blends. Checkpoints every 0.5 s.
case:
  name: line_speed_short
simulation:
  duration: 3.0
  macro_step: 1.0e-3
output:
  interval: 2.0e-3
checkpoint:
  segment: 0.1
  interval: 0.5
line:
  include: ../../../cases/lines/short_line.yaml
  sections:
    - {from: 0.0, to: 700.0, structure: embankment}
    - {from: 700.0, to: 1660.0, structure: viaduct, girder: ../../../cases/library/bridge_cn_32m_box_girder.yaml,
       spans: [32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32]}
    - {from: 1660.0, to: 1900.0, structure: embankment, irregularity: {file: ../../../cases/lines/measured_irregularity_1650_1910.txt}}
    - {from: 1900.0, to: 2900.0, structure: tunnel, irregularity: {spectrum: chinese_hsr, seed: 7, scale: 0.8}, friction_scale: 0.8}
    - {from: 2900.0, to: 4000.0, structure: embankment}
  speed_profile: {chainage: [0.0, 1720.0, 1740.0], speed: [30.0, 30.0, 40.0]}
multibody_train:
  include: ../../../cases/library/train_crh380a_multibody.yaml
  formation: [motor, trailer]
  speed: 29.0
  start: 1700.0
  longitudinal_motion: free
  partitions: 2
  integrator: {method: zhai, step: 2.5e-4}
  traction:
    include: ../../../cases/library/traction_crh380a_multibody.yaml
    line_speed: {}
wheel_rail:
  wheel_profile: ../../../cases/library/profiles/MBench_S1002_v3.prw
  rail_profile: ../../../cases/library/profiles/MBench_UIC60_v3.prr
  flange_back: 1.353
  nominal_radius: 0.43
