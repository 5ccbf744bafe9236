# expect: damping_ratio.yaml:12:12: bridge.damping.ratio: must be in [0, 1], got 1.5
case:
  name: broken
simulation:
  duration: 1.0
train:
  speed: 50
bridge:
  spans: [32]
  damping:
    model: rayleigh
    ratio: 1.5
