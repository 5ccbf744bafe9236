# expect: yaml_syntax.yaml:7:6: end of sequence flow not found
case:
  name: broken
simulation:
  duration: 1.0
  macro_step: [0.001
train:
  speed: 50
