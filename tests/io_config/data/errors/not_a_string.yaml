bridge:
  spans: [{length: 30}]
  name: [a, b]
