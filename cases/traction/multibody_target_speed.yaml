# The target-speed driver on the 8-car EMU of multibody cars (24 torque-source drives): from
# 108 km/h the target rises to 115 km/h at 1 s and falls back to 110 km/h at 20 s. The
# controller: notch target k (v* - V) with k = speed_gain, the applied notch approaching it with
# the driver's 0.1 s lag and the jerk's rate limit; it holds the speed R(v_s)/(k F(v_s)) below the
# target, where the tractive force equals the Davis resistance (a proportional controller; test (m)
# of tests/train/test_multibody_traction.cpp checks the design: steady speed, poles, settling,
# no overshoot). Above the target the notch goes negative: the blended service brake.
case:
  name: multibody_target_speed
  description: 8-car multibody EMU under the target-speed driver (P controller with the notch's lag), 108 -> 115 -> 110 km/h
simulation:
  duration: 40.0
  macro_step: 1.0e-3
output:
  interval: 1.0e-2
checkpoint: {segment: 1.0, interval: 10.0, keep: 2}
line:
  alignment:
    rail_distance: 1.5
    elements:
      - {type: straight, length: 1800.0}
  irregularity:
    spectrum: chinese_hsr
    seed: 2026
    wavelength_min: 1.0
    wavelength_max: 120.0
    spacing: 0.25
    start: 0.0
    length: 1700.0
multibody_train:
  include: ../library/train_crh380a_multibody.yaml
  formation: [trailer, motor, motor, motor, motor, motor, motor, trailer]
  speed: 30.0               # m/s at t = 0 (108 km/h)
  start: 300.0
  longitudinal_motion: free
  scheme: cyclic
  partitions: 2
  integrator: {method: zhai, step: 2.5e-4}
  traction:
    include: ../library/traction_crh380a_multibody.yaml
    driver:
      mode: target_speed
      at: [0.0, 1.0, 20.0]
      target_speed: [30.0, 31.9444444444, 30.5555555556]   # m/s: 108, 115, 110 km/h
      speed_gain: 0.5       # notch per m/s [the longitudinal train's default]
      jerk_limit: 0.7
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
