bridge:
  spans: [{length: 30}]
simulation:
  end_time: 1
  macro_step: 0.5
