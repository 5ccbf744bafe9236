# A short multibody-train run for the restart, thread and report tests: 4 CRH380A-like cars on
# TB/T 3352 irregularities, 0.6 s at 350 km/h, the rear car braking, 2 partitions, checkpoints
# every 0.2 s.
case:
  name: multibody_short
simulation:
  duration: 0.6
  macro_step: 1.0e-3
output:
  interval: 2.0e-3
checkpoint:
  segment: 0.1
  interval: 0.2
line:
  alignment:
    elements:
      - {type: straight, length: 500.0}
  irregularity:
    spectrum: chinese_hsr
    seed: 7
    length: 300.0
multibody_train:
  include: ../../../cases/library/train_crh380a_multibody.yaml
  formation: [motor, trailer, trailer, motor]
  speed: 97.2222222222222
  start: 100.0
  partitions: 2
  forces:
    - {car: 3, time: [0.0, 0.3], force: [0.0, -2.0e4]}
  integrator: {method: zhai, step: 2.5e-4}
wheel_rail:
  wheel_profile: ../../../cases/library/profiles/MBench_S1002_v3.prw
  rail_profile: ../../../cases/library/profiles/MBench_UIC60_v3.prr
  flange_back: 1.353
  nominal_radius: 0.43
