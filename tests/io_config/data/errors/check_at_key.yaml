bridge:
  spans: [{length: 30}]
  damping:
    frequencies: [5.7]
