bridge:
  spans: [{length: 30}, {length: 32}
simulation:
  end_time: 1
