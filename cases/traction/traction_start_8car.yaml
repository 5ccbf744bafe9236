# Traction start of an 8-car CRH380A-like EMU from rest to 350 km/h on a straight, level line of
# tens of km: full notch (jerk-limited), then a target-speed driver holds 350 km/h. Longitudinal
# train with a drive chain per motored axle (torque-source motors); the supply is at its nominal
# 25 kV unless a power-supply coupling sets it.
case:
  name: traction_start_8car
  description: 8-car EMU, traction start from rest to 350 km/h (longitudinal train, drives, adhesion)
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
