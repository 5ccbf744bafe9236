# Valid case: the bridge comes from includes, local keys override them.
include: common/simulation.yaml
bridge:
  include: common/bridge.yaml
  name: local viaduct
  damping:
    ratio: 0.05
simulation:
  end_time: 2.5
