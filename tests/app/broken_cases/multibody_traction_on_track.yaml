# expect: multibody_traction_on_track.yaml:13:3: multibody_train: longitudinal_motion free (traction drives) is not available on a flexible track yet: the track follows a train at a prescribed speed
case:
  name: broken
simulation:
  duration: 1.0
  macro_step: 1.0e-4
line:
  alignment: {}
track:
  foundation: embankment
  slab_count: 16
multibody_train:
  include: ../../../cases/library/train_crh380a_multibody.yaml
  speed: 20.0
  start: 60.0
  formation: [motor, trailer]
  longitudinal_motion: free
  integrator: {method: zhai, step: 1.0e-4}
  traction:
    car_types: [{name: motor, kind: motor, motored_axles: 4}]
    tractive_effort: {pieces: [{a: 1.0e5}]}
    driver: {at: [0.0], notch: [1.0]}
wheel_rail:
  wheel_profile: ../../../cases/library/profiles/MBench_S1002_v3.prw
  rail_profile: ../../../cases/library/profiles/MBench_UIC60_v3.prr
  nominal_radius: 0.43
