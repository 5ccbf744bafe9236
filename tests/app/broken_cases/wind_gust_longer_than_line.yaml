# expect: wind.gust is longer (400 m) than the line (the catenary's 180 m)
case: {name: broken_wind}
simulation: {duration: 0.1, macro_step: 5.0e-4}
catenary:
  include: ../../../cases/library/catenary_en50318_2002.yaml
  span_count: 3
  wind: {contact_wire: {diameter: 0.0132}, messenger: {diameter: 0.0105}}
pantographs:
  - {include: ../../../cases/library/pantograph_en50318_2002.yaml, name: p, speed: 80, x0: 65}
wind:
  mean: {speed: 20.0, direction: 90.0}
  gust: {shape: one_minus_cosine, centre: 90.0, amplitude: 5.0, length: 400.0}
