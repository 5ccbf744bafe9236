# 8-car EMU at 350 km/h: service brake (blended: regenerative first up to the electric-brake
# curve, pneumatic disc brakes on all cars for the rest), then the emergency brake at 10 s
# (pneumatic only) to a stop.
case:
  name: emergency_brake_350
  description: 8-car EMU, blended service brake then emergency brake from 350 km/h
simulation:
  duration: 110.0
  macro_step: 0.1
output:
  interval: 0.1
longitudinal_train:
  include: ../library/traction_crh380a.yaml
  formation: [trailer, motor, motor, motor, motor, motor, motor, trailer]
  time_step: 1.0e-3
  initial_speed: 97.2222222222
  traction:
    driver:
      mode: notch_time
      at: [0.0, 2.0]
      notch: [0.0, -1.0]
      emergency_time: 10.0
