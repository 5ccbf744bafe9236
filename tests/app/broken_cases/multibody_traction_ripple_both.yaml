# expect: multibody_traction_ripple_both.yaml:17:33: multibody_train.traction.torque_ripple[0].frequency: give either frequency (Hz) or stator_order (a multiple of the stator frequency), one of them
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
    tractive_effort: {pieces: [{a: 1.0e5}]}
    driver: {at: [0.0, 5.0], notch: [1.0, -0.5]}
    torque_ripple: [{frequency: 100.0, stator_order: 6, amplitude: 0.02}]
wheel_rail:
  wheel_profile: ../../../cases/library/profiles/MBench_S1002_v3.prw
  rail_profile: ../../../cases/library/profiles/MBench_UIC60_v3.prr
  nominal_radius: 0.43
