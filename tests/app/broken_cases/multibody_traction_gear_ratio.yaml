# expect: multibody_traction_gear_ratio.yaml:16:19: multibody_train.traction.drive.gear_ratio: must be > 0, got 0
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
    car_types: [{name: motor, kind: motor, motored_axles: 4}]
    drive:
      gear_ratio: 0.0
    tractive_effort: {pieces: [{a: 1.0e5}]}
    driver: {at: [0.0], notch: [1.0]}
wheel_rail:
  wheel_profile: ../../../cases/library/profiles/MBench_S1002_v3.prw
  rail_profile: ../../../cases/library/profiles/MBench_UIC60_v3.prr
  nominal_radius: 0.43
