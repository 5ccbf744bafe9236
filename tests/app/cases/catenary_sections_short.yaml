# Three tension sections of the EN 50318:2002 catenary (4, 4 and 3 spans of 60 m, 2-span
# overlaps), the reference pantograph at 300 km/h from the second support: the contact-force
# statistics per tension section (statistics/contact_per_tension_section) against the report's
# evaluation of the same chainage window. Bins: [0, 180), [180, 300), [300, 420) m (the middle
# of each overlap); the head runs from 60 m to 360 m, so the middle bin lies more than the
# filter's delay (566 rows, 47 m) inside the record.
case:
  name: catenary_sections_short
simulation:
  duration: 3.6
  macro_step: 1.0e-3
output:
  interval: 1.0e-3
checkpoint:
  segment: 0.1
  interval: 1.0
  keep: 5
catenary:
  include: ../../../cases/library/catenary_en50318_2002.yaml
  anchoring:
    extension: 30.0
  sections:
    - {start: 0.0,   span_count: 4, overlap: {spans: 2, offset: 0.4, rise: 0.5}}
    - {start: 120.0, span_count: 4, overlap: {spans: 2, offset: 0.4, rise: 0.5}}
    - {start: 240.0, span_count: 3}
pantographs:
  - include: ../../../cases/library/pantograph_en50318_2002.yaml
    name: pantograph
    speed: 83.33333333333333
    x0: 60.0
couplings:
  pantograph_contact:
    stiffness: 5.0e4
    friction: 0.0
current_collection:
  window: [180.0, 300.0]
  lowpass: 20.0
