# expect: traction_gear_ratio.yaml:16:19: longitudinal_train.traction.drive.gear_ratio
case:
  name: broken
simulation:
  duration: 1.0
longitudinal_train:
  include: ../../../cases/library/traction_crh380a.yaml
  formation: [motor]
  traction:
    electrical:
      pantographs:
        - {car: 0}
    driver: {at: [0.0], notch: [1.0]}
    drive:
      motor_model: torque_source
      gear_ratio: 0.0
