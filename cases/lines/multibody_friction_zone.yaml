# The line's adhesion zones on the creep forces (issue 19): the 8-car CRH380A-like EMU of
# multibody cars under full traction at 72 km/h over a 50 m stretch of contaminated rail given
# by the LINE (a section with friction_scale 0.1 at chainage 210-260 m [chosen, as
# cases/traction/multibody_low_adhesion.yaml gives it through the drives' low_adhesion]). Every
# wheelset's contact takes the friction of the zone under its own chainage, motored or not, so
# the slip events travel down the train car by car and the anti-slip controllers recover them;
# outside the zone the contact is the dry rail's. A zone works the same with prescribed speed
# (no drives): there it scales the creep forces that guide the cars.
case:
  name: multibody_friction_zone
  description: 8-car multibody EMU under full traction over a low-adhesion zone of the line's sections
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
  sections:
    - {from: 0.0, to: 210.0, structure: embankment}
    - {from: 210.0, to: 260.0, structure: embankment, friction_scale: 0.1}
    - {from: 260.0, to: 500.0, structure: embankment}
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
