bridge:
  spans: [{length: 30}]
simulation:
  end_time: 1
  probes: [1, -2]
