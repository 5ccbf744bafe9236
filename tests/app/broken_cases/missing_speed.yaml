# expect: missing_speed.yaml:7:3: train.speed: missing required key
case:
  name: broken
simulation:
  duration: 1.0
train:
  start: 0
bridge:
  spans: [32]
