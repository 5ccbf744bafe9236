# expect: power_negative_impedance.yaml:15:47: power_supply.autotransformers[0].leakage_resistance: must be > 0, got -0.1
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
  autotransformers:
    - {chainage: 15000.0, leakage_resistance: -0.1}
