# A pantograph at 300 km/h through an overlap of two tension sections of the EN 50318:2002-like
# catenary (cases/library/catenary_en50318_2002.yaml, the same wires, droppers, arms and
# integrator as cases/en50318_2002/300kmh.yaml). Section 1: supports 0-420 m (7 spans), section 2:
# 240-600 m (6 spans); they share the 3-span overlap 240-420 m. In the overlap the leaving wire
# (section 1) is at working height at 240 and 300 m, rise/3 above it at 360 m and rise above it at
# 420 m, then on to its anchor 30 m further; the entering wire (section 2) mirrors it; the two
# wires cross at 330 m, 0.4 m apart laterally at the overlap supports (OverlapConfig,
# subsystems/catenary/README.md). Figure and statistics: docs/validation.md, "Tension sections
# and overlaps" (scripts/plot_overlap.py).
case:
  name: catenary_overlap_300kmh
  description: EN 50318:2002-like catenary, two tension sections with a 3-span overlap, reference pantograph at 300 km/h

simulation:
  duration: 7.19        # s: first support to the last (600 m)
  macro_step: 1.0e-3    # s: as the EN 50318 case

output:
  interval: 1.0e-3      # s: 1 kHz samples of the contact force for the 20 Hz low-pass

checkpoint:
  segment: 0.1
  interval: 2.0
  keep: 2

catenary:
  include: ../library/catenary_en50318_2002.yaml
  anchoring:
    extension: 30.0     # m [chosen: the anchors half a span beyond the end supports; both line ends too]
  sections:
    - start: 0.0
      span_count: 7
      overlap:
        spans: 3        # [chosen: a 3-span overlap, the wires crossing at the middle of the central span]
        offset: 0.4     # m [recall: +/-0.2 m]
        rise: 0.5       # m [chosen: within the usual 0.1-0.5 m]
    - start: 240.0
      span_count: 6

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
  window: [240.0, 420.0] # m: the overlap (the figure script also evaluates 120-240 m and 420-540 m)
  lowpass: 20.0          # Hz
