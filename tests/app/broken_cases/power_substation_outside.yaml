# expect: power_substation_outside.yaml:13:38: power_supply.substations[0].chainage: the substation lies outside the electrified line [start, end]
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
  substations: [{name: ss, chainage: 31000.0}]
