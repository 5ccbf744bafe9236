# A pantograph at 300 km/h along a chain of six tension sections of the EN 50318:2002-like
# catenary (the wires, droppers, arms and integrator of cases/catenary_overlap/overlap_300kmh.yaml),
# run with the sliding window by whole tension sections (catenary.window): only the sections under
# and just ahead of the pantograph exist (at most three), each built at a checkpoint-segment
# boundary before the pantograph comes within run_in of its near anchor and dropped once it has
# passed its far anchor (subsystems/catenary/README.md, "Sliding window").
#
# Section length [chosen]: 8 spans (480 m) instead of a real line's 20-25 spans (1.2-1.5 km), so
# that six sections — every inner one with an overlap at each end and two spans of its own —
# take 1.8 km, 21.6 s at 300 km/h. Sections k = 1..6 start at 300 (k - 1) m and share a 3-span
# overlap with the next (the geometry of overlap_300kmh.yaml's overlap); the last has 5 spans and
# ends at 1800 m. Contact statistics per section: scripts/section_statistics.py, docs/validation.md.
# The run writes them itself, online: statistics/contact_per_tension_section (sections from the
# middle of one overlap to the next) and contact_per_km; `hstsim report` prints them (docs/report.md).
case:
  name: catenary_chain_6_sections
  description: EN 50318:2002-like catenary, six tension sections with 3-span overlaps in a sliding window, reference pantograph at 300 km/h

simulation:
  duration: 21.59      # s: first support to 0.8 m before the last (1800 m)
  macro_step: 1.0e-3   # s: as the EN 50318 case

output:
  interval: 1.0e-3     # s: 1 kHz samples of the contact force for the 20 Hz low-pass

checkpoint:
  segment: 0.1         # s: the window moves at these boundaries (8.3 m of travel)
  interval: 2.0
  keep: 2

catenary:
  include: ../library/catenary_en50318_2002.yaml
  anchoring:
    extension: 30.0    # m [chosen: as overlap_300kmh.yaml]
  window:
    sliding: true
    slots: 3           # [chosen: the two sections of an overlap and the next one entering]
    run_in: 60.0       # m [chosen: one span]
  sections:
    - {start: 0.0,    span_count: 8, overlap: {spans: 3, offset: 0.4, rise: 0.5}}
    - {start: 300.0,  span_count: 8, overlap: {spans: 3, offset: 0.4, rise: 0.5}}
    - {start: 600.0,  span_count: 8, overlap: {spans: 3, offset: 0.4, rise: 0.5}}
    - {start: 900.0,  span_count: 8, overlap: {spans: 3, offset: 0.4, rise: 0.5}}
    - {start: 1200.0, span_count: 8, overlap: {spans: 3, offset: 0.4, rise: 0.5}}
    - {start: 1500.0, span_count: 5}

pantographs:
  - include: ../library/pantograph_en50318_2002.yaml
    name: pantograph
    speed: 83.33333333333333   # m/s (300 km/h)
    x0: 0.0                    # m: at the first support

couplings:
  pantograph_contact:
    stiffness: 5.0e4     # N/m, the common penalty choice (reference sheet)
    friction: 0.0

current_collection:
  window: [120.0, 1680.0] # m: from the second span of section 1 to the last but one of section 6
  lowpass: 20.0           # Hz
