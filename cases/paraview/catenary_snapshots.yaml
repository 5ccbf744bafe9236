# ParaView snapshots: the EN 50318:2002 reference catenary and pantograph at 300 km/h (as
# cases/en50318_2002/300kmh.yaml), with the catenary's deformed shape recorded every 20 ms while
# the pantograph crosses the two central spans (2.88-4.32 s). The run writes fields.h5 and
# fields_catenary.xdmf next to results.h5: open the .xdmf in ParaView ("Xdmf3 Reader"), Warp
# is not needed (the geometry of each step is the deformed one), colour by displacement.
case:
  name: paraview_catenary_snapshots
  description: EN 50318:2002 catenary and pantograph at 300 km/h with ParaView snapshots of the catenary

simulation:
  duration: 7.19        # s: first support to the last (600 m)
  macro_step: 1.0e-3     # s: the contact point moves < 0.11 m per step (element 0.5 m)

output:
  interval: 1.0e-3       # s: 1 kHz samples of the contact force for the 20 Hz low-pass
  fields:
    start: 2.88          # s: the pantograph at 240 m
    end: 4.32            # s: at 360 m
    interval: 0.02       # s: 73 snapshots (50 frames per second of simulated time)
    meshes: [catenary]

checkpoint:
  segment: 0.1
  interval: 2.0
  keep: 2

catenary:
  include: ../library/catenary_en50318_2002.yaml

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
  window: [240.0, 360.0] # m: spans 5 and 6 of 10
  lowpass: 20.0          # Hz
