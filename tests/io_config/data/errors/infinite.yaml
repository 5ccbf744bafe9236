bridge:
  spans: [{length: 30}]
simulation:
  end_time: .inf
