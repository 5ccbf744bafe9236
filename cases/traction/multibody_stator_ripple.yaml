# Torque ripple at the inverter's harmonics of the stator frequency on the 8-car EMU of multibody
# cars (24 torque-source drives) under full notch from 72 km/h: 2 % at 6 f_s and 1 % at 12 f_s
# on every motor's air-gap torque, each motor's own stator angle integrated from
# omega_s = p omega_m + omega_slip (FOC's slip at the flux set point), so the harmonics rise with
# the speed (6 f_s = 211 Hz at 20 m/s) without phase jumps; plus the 4QC's 100 Hz beat at a fixed
# frequency, 1 %. Tests (n) of tests/train/test_multibody_traction.cpp (the spectrum's peaks at
# 6 f_s and 12 f_s) and TorqueRipple of tests/traction (6 f_s crossing the drive chain's mode).
case:
  name: multibody_stator_ripple
  description: 8-car multibody EMU, traction with torque ripple at 6 and 12 times the stator frequency and at 100 Hz
simulation:
  duration: 2.0
  macro_step: 5.0e-4
output:
  interval: 5.0e-4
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
  integrator: {method: zhai, step: 2.5e-4}
  traction:
    include: ../library/traction_crh380a_multibody.yaml
    driver: {mode: notch_time, at: [0.0], notch: [1.0], jerk_limit: 2.0}
    torque_ripple:
      - {stator_order: 6, amplitude: 0.02}     # [chosen: a few per cent, traction_power.md section 5]
      - {stator_order: 12, amplitude: 0.01}
      - {frequency: 100.0, amplitude: 0.01}    # the single-phase 4QC's DC-link beat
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
