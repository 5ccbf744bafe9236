# The 8-car EMU of multibody cars under the emergency brake (pneumatic only, 1.1 m/s^2) at
# 200 km/h running onto a 150 m low-adhesion section (the contact's friction x 0.15:
# contaminated rail [chosen]) at chainage 420-570 m: the demand (~0.11 of the axle load) is more
# than the section carries, so the wheelsets start to slide one after the other as they reach
# it; the wheel-slide protection of every wheelset cuts its disc torque when its slip passes
# 0.4 m/s and ramps it back, and they recover past the section.
case:
  name: multibody_brake_low_adhesion
  description: 8-car multibody EMU, emergency brake over a low-adhesion section, wheel-slide protection on every wheelset
simulation:
  duration: 8.0
  macro_step: 1.0e-3
output:
  interval: 2.0e-3
checkpoint: {segment: 0.1, interval: 1.0, keep: 2}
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
    length: 900.0
multibody_train:
  include: ../library/train_crh380a_multibody.yaml
  formation: [trailer, motor, motor, motor, motor, motor, motor, trailer]
  speed: 55.5555555556      # m/s at t = 0 (200 km/h)
  start: 350.0
  longitudinal_motion: free
  scheme: cyclic
  partitions: 2
  integrator: {method: zhai, step: 2.5e-4}
  traction:
    include: ../library/traction_crh380a_multibody.yaml
    driver: {mode: notch_time, at: [0.0], notch: [0.0], emergency_time: 0.0}
    low_adhesion:
      - {from: 420.0, to: 570.0, friction_scale: 0.15}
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
