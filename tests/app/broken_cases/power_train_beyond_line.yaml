# expect: power_train_beyond_line.yaml:15:7: power_supply.trains[0]: train 'far' runs beyond the electrified line [0, 30000] m during the run (its pantographs cover 29000 to 31000 m): an isolated train
case:
  name: broken
simulation:
  duration: 1.0
  macro_step: 0.1
checkpoint:
  segment: 0.5
power_supply:
  include: ../../../cases/library/power_2x25kv_at.yaml
  start: 0.0
  end: 30000.0
  substations: [{name: ss, chainage: 0.0}]
  trains:
    - {name: far, start: 29000.0, speed: 2000.0, power_time: [0.0], power: [1.0e6]}
