# expect: odd_elements.yaml:10:22: bridge.elements_per_span: must be even so that a node sits at midspan
case:
  name: broken
simulation:
  duration: 1.0
train:
  speed: 50
bridge:
  spans: [32]
  elements_per_span: 7
