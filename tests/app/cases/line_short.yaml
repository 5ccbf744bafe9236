# The line tests (test_line.cpp): 4 CRH380A-like multibody cars at 350 km/h on the short test line
# (cases/lines/short_line.yaml: embankment, 32 m-span viaduct, tunnel with its own irregularity,
# curve, gradients) for 10 s, from the first embankment onto the viaduct (lead car 100 -> 1072 m,
# rear car 25 -> 997 m: km 0 for every car, km 1 for the lead car); full time series (no
# series_range), checkpoints every 1 s.
case:
  name: line_short
simulation:
  duration: 10.0
  macro_step: 1.0e-3
output:
  interval: 2.0e-3
checkpoint:
  segment: 0.1
  interval: 1.0
line:
  include: ../../../cases/lines/short_line.yaml
multibody_train:
  include: ../../../cases/library/train_crh380a_multibody.yaml
  formation: [motor, trailer, trailer, motor]
  speed: 97.2222222222222
  start: 100.0
  partitions: 2
  integrator: {method: zhai, step: 2.5e-4}
wheel_rail:
  wheel_profile: ../../../cases/library/profiles/MBench_S1002_v3.prw
  rail_profile: ../../../cases/library/profiles/MBench_UIC60_v3.prr
  flange_back: 1.353
  nominal_radius: 0.43
