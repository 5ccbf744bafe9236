# Small viaduct case for the command-line tests: 3 spans, 0.6 s, checkpoints every 0.2 s.
case:
  name: short
  description: three spans, short run for restart and thread tests
simulation:
  duration: 0.6
  macro_step: 1.0e-3
output:
  interval: 2.0e-3
  block_rows: 64
checkpoint:
  segment: 0.1
  interval: 0.2
  keep: 2
bridge:
  spans: [32, 32, 32]
  elements_per_span: 8
  integrator:
    rtol: 1.0e-4
    atol_displacement: 1.0e-7
    atol_velocity: 1.0e-5
    max_step: 1.0e-3
train:
  speed: 97.2222222222222
  start: 20.0
  formation:
    cars: 2
