# expect: negative_span.yaml:9:19: bridge.spans[2]: must be > 0, got -32
case:
  name: broken
simulation:
  duration: 1.0
train:
  speed: 50
bridge:
  spans: [32, 32, -32]
