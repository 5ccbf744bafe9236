# expect: wrong_type.yaml:5:13: simulation.duration: expected a number, got 'long'
case:
  name: broken
simulation:
  duration: long
train:
  speed: 50
bridge:
  spans: [32]
