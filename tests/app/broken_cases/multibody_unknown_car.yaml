# expect: multibody_unknown_car.yaml:12:14: multibody_train.formation: car type 'locomotive' is not in car_types
case:
  name: broken
simulation:
  duration: 1.0
line:
  alignment: {}
multibody_train:
  include: ../../../cases/library/train_crh380a_multibody.yaml
  speed: 97.2
  partitions: 1
  formation: [motor, locomotive]
wheel_rail:
  wheel_profile: ../../../cases/library/profiles/MBench_S1002_v3.prw
  rail_profile: ../../../cases/library/profiles/MBench_UIC60_v3.prr
  nominal_radius: 0.43
