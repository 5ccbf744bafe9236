# The 8-car EMU of multibody cars (24 torque-source drives, Tc-M-M-M-M-M-M-Tc) under full notch
# from 108 km/h at 20 km from the substation of the 2x25 kV AT network of
# traction_start_on_network.yaml (substations at 0 and 75 km, ATs at 15, 45 and 60 km), with a
# second, prescribed train drawing 12 MW on the same feeding section. Each 0.1 s the train's two
# pantographs (cars 4 and 6) load the network with the power its drives draw (P_wheel/eta +
# P_aux), the network's voltage comes back to the drives (their current limit below 19 kV,
# coupling/traction_power). Set drive.motor_model to induction_foc for the dq motor.
# This variant: pantograph 1 (car 4) loses contact from 1.0 to 1.3 s and pantograph 2 (car 6)
# from 1.1 to 1.3 s (prescribed: the pantograph-catenary contact force of a pantograph on a
# freely moving car is not available yet). While both have none, no current flows and the
# network sees no load from the train; the DC link carries the drives for its hold-up
# C(U_dc^2 - U_min^2)/(2P), then the torques fall with the torque source's lag and the train
# coasts until the contact is back (test (k') of tests/train/test_multibody_traction.cpp).
case:
  name: multibody_contact_loss_on_network
  description: 8-car multibody EMU under full traction on a 2x25 kV AT network, both pantographs losing contact for 0.2-0.3 s
simulation:
  duration: 4.0
  macro_step: 1.0e-3
output:
  interval: 1.0e-2
checkpoint: {segment: 0.1, interval: 1.0, keep: 2}
line:
  alignment:
    rail_distance: 1.5
    start: 19500.0
    elements:
      - {type: straight, length: 1000.0}
  irregularity:
    spectrum: chinese_hsr
    seed: 2026
    wavelength_min: 1.0
    wavelength_max: 120.0
    spacing: 0.25
    start: 19500.0
    length: 900.0
multibody_train:
  include: ../library/train_crh380a_multibody.yaml
  formation: [trailer, motor, motor, motor, motor, motor, motor, trailer]
  speed: 30.0               # m/s at t = 0 (108 km/h)
  start: 19800.0
  longitudinal_motion: free
  scheme: cyclic
  partitions: 2
  integrator: {method: zhai, step: 2.5e-4}
  traction:
    include: ../library/traction_crh380a_multibody.yaml
    driver: {mode: notch_time, at: [0.0], notch: [1.0], jerk_limit: 2.0}
    electrical:
      pantographs:              # [seen: CRH2 8-car on cars 4 and 6]
        - {car: 3, offset: 0.0}
        - {car: 5, offset: 0.0}
      contact_loss:
        - {pantograph: 0, from: 1.0, to: 1.3}
        - {pantograph: 1, from: 1.1, to: 1.3}
power_supply:
  include: ../library/power_2x25kv_at.yaml
  start: 0.0
  end: 75000.0
  interval: 0.1              # s: one network solve per 100 macro steps (the voltage to the drives is one solve old)
  substations:
    - {name: ss_a, chainage: 0.0}
    - {name: ss_b, chainage: 75000.0}
  autotransformers:
    - {chainage: 15000.0}
    - {chainage: 45000.0}
    - {chainage: 60000.0}
  neutral_sections:
    - {start: 29950.0, end: 30050.0}
  load:
    model: constant_power
    power_factor: 0.98
  trains:
    - name: other_train        # prescribed: 12 MW from 70 km towards the substation on track 1
      track: 1
      time: [0.0, 4.0]
      chainage: [28000.0, 27800.0]
      power_time: [0.0, 4.0]
      power: [12.0e6, 12.0e6]
      pantographs: 2
      pantograph_spacing: 200.0
couplings:
  train_supply:
    track: 0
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
