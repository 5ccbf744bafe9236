# expect: multibody_held_car.yaml:12:13: multibody_train.held_car: must be a car of the formation (0 .. count-1)
case:
  name: broken
simulation:
  duration: 1.0
line:
  alignment: {}
multibody_train:
  include: ../../../cases/library/train_crh380a_multibody.yaml
  speed: 97.2
  formation: [motor, trailer]
  held_car: 2
wheel_rail:
  wheel_profile: ../../../cases/library/profiles/MBench_S1002_v3.prw
  rail_profile: ../../../cases/library/profiles/MBench_UIC60_v3.prr
  nominal_radius: 0.43
