bridge:
  spans: [{length: 30}]
simulation:
  end_time: 1
  seed: 99999999999999999999
