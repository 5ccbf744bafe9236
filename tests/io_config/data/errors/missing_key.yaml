bridge:
  spans: [{length: 30}]

simulation:
  macro_step: 0.001
