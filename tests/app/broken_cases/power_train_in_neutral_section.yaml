# expect: power_train_in_neutral_section.yaml:16:7: power_supply.trains[0]: train 'dead' starts with a pantograph in a neutral section: an isolated train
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
  substations: [{name: ss, chainage: 0.0}, {name: ss2, chainage: 30000.0}]
  neutral_sections: [{start: 14000.0, end: 14400.0}]
  trains:
    - {name: dead, start: 14100.0, speed: 10.0, power_time: [0.0], power: [1.0e6]}
