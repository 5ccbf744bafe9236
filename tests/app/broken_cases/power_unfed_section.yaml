# expect: power_unfed_section.yaml:14:22: power_supply.sectioning_posts[0]: the feeding section from 20000 m to 30000 m has no substation: its contact wire and feeder are isolated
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
  sectioning_posts: [{chainage: 20000.0}]
