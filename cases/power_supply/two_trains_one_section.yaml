# Two trains on one feeding section of a 2x25 kV AT line: a substation at 0 km, ATs at 12 and
# 24 km (the section's end), a paralleling-post function at each AT. Train 1 starts at 2 km and
# motors at 18 MW, train 2 follows 6 km behind on the same track and motors at 12 MW, then
# brakes regeneratively (-8 MW) from t = 40 s. Constant-power loads with the EN 50388-like
# current limitation (defaults: full to 19 kV, none at 17.5 kV; regeneration full to 27.5 kV).
case:
  name: two_trains_one_section
  description: Two trains on one 24 km feeding section (substation + 2 ATs), one regenerating from 40 s
simulation:
  duration: 80.0
  macro_step: 0.1
output:
  interval: 0.5
checkpoint:
  segment: 5.0
  interval: 20.0
power_supply:
  include: ../library/power_2x25kv_at.yaml
  start: 0.0
  end: 24000.0
  substations:
    - {name: ss, chainage: 0.0}
  autotransformers:
    - {chainage: 12000.0}
    - {chainage: 24000.0}
  trains:
    - {name: train_1, track: 0, start: 8000.0, speed: 83.3333333333, power_time: [0.0], power: [18.0e6], pantographs: 2}
    - {name: train_2, track: 0, start: 2000.0, speed: 83.3333333333, power_time: [0.0, 39.0, 41.0, 80.0], power: [12.0e6, 12.0e6, -8.0e6, -8.0e6], pantographs: 1}
