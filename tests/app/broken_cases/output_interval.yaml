# expect: output.interval must be a multiple of simulation.macro_step
case:
  name: broken
simulation:
  duration: 1.0
  macro_step: 0.001
output:
  interval: 0.0015
train:
  speed: 50
bridge:
  spans: [32]
