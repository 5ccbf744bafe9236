# The 8-car CRH380A-like EMU of multibody cars under full traction at 72 km/h running onto a
# 50 m low-adhesion section (the contact's friction x 0.1: contaminated rail, leaves [chosen])
# at chainage 210-260 m: each wheelset reads the friction at its own chainage, so the slip
# events travel down the train car by car; the anti-slip controller of every motored axle cuts
# its torque when its slip passes 0.4 m/s and ramps it back. Demand 216 kN / 24 axles = 9.0 kN,
# 0.069 of a motored axle's 130 kN: more than the scaled Polach law carries there (μ(w) 0.048 at
# 0.4 m/s slip, ~0.8 of it at the controlled creep: ~5 kN).
case:
  name: multibody_low_adhesion
  description: 8-car multibody EMU under full traction over a low-adhesion section, anti-slip on every motored axle
simulation:
  duration: 4.0
  macro_step: 1.0e-3
output:
  interval: 2.0e-3
checkpoint: {segment: 0.1, interval: 1.0, keep: 2}
line:
  alignment:
    rail_distance: 1.5
    elements:
      - {type: straight, length: 500.0}
  irregularity:
    spectrum: chinese_hsr
    seed: 2026
    wavelength_min: 1.0
    wavelength_max: 120.0
    spacing: 0.25
    start: 0.0
    length: 400.0
multibody_train:
  include: ../library/train_crh380a_multibody.yaml
  formation: [trailer, motor, motor, motor, motor, motor, motor, trailer]
  speed: 20.0               # m/s at t = 0 (72 km/h)
  start: 200.0
  longitudinal_motion: free
  scheme: cyclic
  partitions: 2
  integrator: {method: zhai, step: 1.0e-4}
  traction:
    include: ../library/traction_crh380a_multibody.yaml
    driver: {mode: notch_time, at: [0.0], notch: [1.0], jerk_limit: 2.0}
    low_adhesion:
      - {from: 210.0, to: 260.0, friction_scale: 0.1}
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
