# expect: no_such_library.yaml
include: no_such_library.yaml
case:
  name: broken
simulation:
  duration: 1.0
train:
  speed: 50
bridge:
  spans: [32]
