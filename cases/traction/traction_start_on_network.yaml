# The electro-mechanical loop (issue 17): the traction start of traction_start_8car.yaml — an
# 8-car CRH380A-like EMU from rest to 350 km/h, a drive chain per motored axle — fed by a 2x25 kV
# AT network instead of a fixed 25 kV: substations at 0 and 75 km, ATs at 15, 45 and 60 km, a
# neutral section at 30 km between the two feeding sections, and a second, prescribed train drawing 12 MW on the same feeding section (track 1).
# Each 0.1 s the train's two pantographs load the network with the power its drives draw; the
# network's voltage comes back to the drives (their current limit below 19 kV). In the neutral
# section the pantographs do not collect: the drives run on the DC link's hold-up, then lose
# their torque, and the train coasts through (coupling/traction_power).
case:
  name: traction_start_on_network
  description: 8-car EMU, traction start to 350 km/h fed by a 2x25 kV AT network with a neutral section and a second train
simulation:
  duration: 750.0
  macro_step: 0.1
output:
  interval: 0.5
longitudinal_train:
  include: ../library/traction_crh380a.yaml
  formation: [trailer, motor, motor, motor, motor, motor, motor, trailer]
  time_step: 1.0e-3          # s: the axle torsion (~104 Hz) and the slip dynamics are resolved by RK4 at 1 ms
  lead_chainage: 200.0
  traction:
    driver:
      mode: target_speed
      at: [0.0]
      target_speed: [97.2222222222]   # m/s (350 km/h)
      speed_gain: 5.0           # notch per m/s (P controller: holds 349.4 km/h with notch 0.85, a 0.17 m/s offset)
      jerk_limit: 0.7

power_supply:
  include: ../library/power_2x25kv_at.yaml
  start: 0.0
  end: 75000.0
  interval: 0.1              # s: one network solve per macro step (the voltage to the drives is one step old)
  substations:
    - {name: ss_a, chainage: 0.0}
    - {name: ss_b, chainage: 75000.0}
  autotransformers:
    - {chainage: 15000.0}
    - {chainage: 45000.0}
    - {chainage: 60000.0}
  neutral_sections:
    - {start: 29950.0, end: 30050.0}   # [chosen] 100 m: the train crosses it in about 1 s at 350 km/h
  load:
    model: constant_power
    power_factor: 0.98
  trains:
    - name: other_train        # prescribed: 12 MW from 70 km towards the substation on track 1
      track: 1
      time: [0.0, 750.0]
      chainage: [70000.0, 5000.0]
      power_time: [0.0, 750.0]
      power: [12.0e6, 12.0e6]
      pantographs: 2
      pantograph_spacing: 200.0

couplings:
  train_supply:
    track: 0
