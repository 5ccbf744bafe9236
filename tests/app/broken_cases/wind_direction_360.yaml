# expect: wind_direction_360.yaml:11:34: wind.mean.direction: must be in [0, 360), got 360
case: {name: broken_wind}
simulation: {duration: 0.1, macro_step: 5.0e-4}
catenary:
  include: ../../../cases/library/catenary_en50318_2002.yaml
  span_count: 3
  wind: {contact_wire: {diameter: 0.0132}, messenger: {diameter: 0.0105}}
pantographs:
  - {include: ../../../cases/library/pantograph_en50318_2002.yaml, name: p, speed: 80, x0: 65}
wind:
  mean: {speed: 20.0, direction: 360.0}
