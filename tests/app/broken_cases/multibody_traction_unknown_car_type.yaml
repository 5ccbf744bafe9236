# expect: multibody_traction_unknown_car_type.yaml:14:16: multibody_train.traction.car_types: 'power_car' is not a car type of multibody_train.car_types
case:
  name: broken
simulation:
  duration: 1.0
line:
  alignment: {}
multibody_train:
  include: ../../../cases/library/train_crh380a_multibody.yaml
  speed: 20.0
  formation: [motor, trailer]
  longitudinal_motion: free
  traction:
    car_types: [{name: power_car, kind: motor, motored_axles: 4}]
    tractive_effort: {pieces: [{a: 1.0e5}]}
    driver: {at: [0.0], notch: [1.0]}
wheel_rail:
  wheel_profile: ../../../cases/library/profiles/MBench_S1002_v3.prw
  rail_profile: ../../../cases/library/profiles/MBench_UIC60_v3.prr
  nominal_radius: 0.43
