bridge:
  spans: [{length: 30}]
  damping:
    ratio: 1.5
