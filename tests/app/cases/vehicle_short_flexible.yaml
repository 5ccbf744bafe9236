# The short vehicle run (vehicle_short.yaml) with the flexible carbody of the CRH380A-like car
# (its modal file, three modes): restart and report with the modal DOFs.
case:
  name: vehicle_short_flexible
simulation:
  duration: 0.6
  macro_step: 1.0e-3
output:
  interval: 1.0e-3
checkpoint:
  segment: 0.1
  interval: 0.2
line:
  alignment:
    elements:
      - {type: straight, length: 500.0}
  irregularity:
    spectrum: chinese_hsr
    seed: 7
    length: 300.0
vehicle:
  car:
    include: ../../../cases/library/vehicle_crh380a.yaml
    flexible_carbody:
      include: ../../../cases/library/carbody_crh380a_modes.yaml
  speed: 97.2222222222222
  start: 50.0
  integrator:
    method: zhai
    step: 1.0e-4
wheel_rail:
  wheel_profile: ../../../cases/library/profiles/MBench_S1002_v3.prw
  rail_profile: ../../../cases/library/profiles/MBench_UIC60_v3.prr
  flange_back: 1.353
  nominal_radius: 0.43
