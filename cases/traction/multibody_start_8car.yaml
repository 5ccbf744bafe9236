# Traction start of the 8-car CRH380A-like EMU of multibody cars (Tc-M-M-M-M-M-M-Tc, 24 motored
# wheelsets, torque-source drives): full notch through the jerk-limited driver from 18 km/h, 6 s
# (to ~29 km/h) on straight track with TB/T 3352 irregularities, rigid track, S1002 / UIC60
# 1:40, Polach dry. The drives' torques act on the wheelsets' spin and on the bogie frames; the
# creep forces of the contact transmit them; the train's speed is free (the frames follow its
# mean motion). The start from rest is not possible here: the creepages are defined per unit
# speed (singular at rest), and the explicit step must resolve the spin's creep damping,
# 2 f11 r0²/(V J) ≈ 5.4e4/V 1/s (h < 1/that: 5e-5 s at 5 m/s keeps it at 0.53). The start over
# tens of km and up to 350 km/h is the longitudinal train's (cases/traction/traction_start_8car.yaml).
case:
  name: multibody_start_8car
  description: 8-car multibody EMU, traction start 18 -> 29 km/h with 24 torque-source drives
simulation:
  duration: 6.0
  macro_step: 1.0e-3
output:
  interval: 5.0e-3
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
  speed: 5.0                # m/s at t = 0 (18 km/h)
  start: 200.0              # m, lead car centre at t = 0
  longitudinal_motion: free
  scheme: cyclic
  partitions: 2
  integrator: {method: zhai, step: 5.0e-5}
  traction:
    include: ../library/traction_crh380a_multibody.yaml
    driver: {mode: notch_time, at: [0.0], notch: [1.0], jerk_limit: 0.7}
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
