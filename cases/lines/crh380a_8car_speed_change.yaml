# The line's speed profile drives the train (issue 19): the 8-car CRH380A-like EMU of multibody
# cars with its 24 drives (cases/library/traction_crh380a_multibody.yaml), free longitudinal
# motion, its driver following the line's speed profile as an ATP-supervised driver does
# (multibody_train.traction.line_speed: the lowest speed over the train's length, braking curves
# at 0.5 m/s^2 ahead of each drop from the point the front reaches after 2 s, 1 m/s below) along
# the 4 km test line (cases/lines/short_line.yaml). The profile [chosen, synthetic]: 200 km/h,
# a 160 km/h restriction through the tunnel (1900 .. 2900 m; 10 m ramps), 200 km/h after it: the
# train brakes on the curve to be at 160 km/h where the tunnel begins (electric brake first,
# discs for the rest), holds it until its rear has left the tunnel and accelerates again. The
# embankment between the viaduct and the tunnel (1660 .. 1900 m) has a measured irregularity
# (cases/lines/measured_irregularity_1650_1910.txt: SYNTHETIC, see its header) joined to the
# spectra of its neighbours by the 20 m blends. Rigid track (the cars see the alignment, the
# gradients and the irregularities, not the viaduct's flexibility).
case:
  name: crh380a_8car_speed_change
  description: 8-car multibody EMU with drives following the line's speed profile (200 -> 160 -> 200 km/h) over the 4 km test line, a measured section
simulation:
  duration: 70.0          # s: the lead car from 200 m to ~3600 m
  macro_step: 1.0e-3
output:
  interval: 1.0e-2
checkpoint: {segment: 0.5, interval: 5.0, keep: 2}
line:
  include: short_line.yaml
  sections:
    - {from: 0.0, to: 700.0, structure: embankment}
    - {from: 700.0, to: 1660.0, structure: viaduct, girder: ../library/bridge_cn_32m_box_girder.yaml,
       spans: [32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32]}
    - {from: 1660.0, to: 1900.0, structure: embankment, irregularity: {file: measured_irregularity_1650_1910.txt}}
    - {from: 1900.0, to: 2900.0, structure: tunnel, irregularity: {spectrum: chinese_hsr, seed: 7, scale: 0.8}, friction_scale: 0.8}
    - {from: 2900.0, to: 4000.0, structure: embankment}
  speed_profile:
    chainage: [0.0, 1890.0, 1900.0, 2900.0, 2910.0]
    speed: [55.5555555556, 55.5555555556, 44.4444444444, 44.4444444444, 55.5555555556]
multibody_train:
  include: ../library/train_crh380a_multibody.yaml
  formation: [trailer, motor, motor, motor, motor, motor, motor, trailer]
  speed: 54.5555555556    # m/s at t = 0: the profile's 200 km/h less the driver's margin
  start: 200.0
  longitudinal_motion: free
  scheme: cyclic
  partitions: 2
  integrator: {method: zhai, step: 2.5e-4}
  traction:
    include: ../library/traction_crh380a_multibody.yaml
    line_speed: {margin: 1.0, braking_deceleration: 0.5, reaction_time: 2.0}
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
