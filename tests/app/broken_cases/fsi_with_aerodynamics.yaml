# expect: fsi and aerodynamics both load the cars' carbodies
case:
  name: broken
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
vehicle:
  car:
    include: ../../../cases/library/vehicle_crh380a.yaml
  speed: 97.2222222222222
  start: 50.0
  integrator:
    method: zhai
    step: 2.5e-4
wheel_rail:
  wheel_profile: ../../../cases/library/profiles/MBench_S1002_v3.prw
  rail_profile: ../../../cases/library/profiles/MBench_UIC60_v3.prr
  flange_back: 1.353
  nominal_radius: 0.43
wind:
  mean:
    speed: 25.0
    direction: 90.0
aerodynamics:
  tables:
    head: ../../../cases/library/aero/head_ballast.csv
fsi:
  fluid: replay
  file: ../../../cases/crosswind/fsi_crosswind_forces.csv
