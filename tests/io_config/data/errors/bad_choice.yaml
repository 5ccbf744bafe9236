bridge:
  spans: [{length: 30}]
  damping:
    type: raleigh
