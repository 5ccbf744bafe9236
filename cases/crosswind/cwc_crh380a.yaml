# Characteristic wind curve (EN 14067-6, shared/reference/aerodynamics.md §3) of the CRH380A-like
# car (cases/library/vehicle_crh380a.yaml) on straight rigid track, standard (ballast) ground:
#   hstsim cwc cases/crosswind/cwc_crh380a.yaml --speeds 55.556,69.444,83.333,97.222 --wind-angles 90
# The run itself (hstsim run) is the car at 350 km/h under a 25 m/s mean crosswind from the left,
# the load ramped in over 2 s; `hstsim cwc` replaces the speed and the wind speed per evaluation.
# The coefficient table is an EXAMPLE, not measured (cases/library/aero, scripts/aero_example_tables.py):
# the curve shows the method, not the real train.
case:
  name: cwc_crh380a
  description: CRH380A-like car, mean crosswind on rigid track, EN 14067-6 characteristic wind curve case (example coefficients)

simulation:
  duration: 4.0
  macro_step: 1.0e-3

output:
  interval: 2.0e-3

checkpoint:
  segment: 0.1
  interval: 4.0

line:
  alignment:
    rail_distance: 1.5
    elements:
      - {type: straight, length: 2000.0}

vehicle:
  car:
    include: ../library/vehicle_crh380a.yaml
  speed: 97.2222222222222   # m/s = 350 km/h
  start: 150.0
  integrator: {method: zhai, step: 2.5e-4}

wheel_rail:
  wheel_profile: ../library/profiles/MBench_S1002_v3.prw
  rail_profile: ../library/profiles/MBench_UIC60_v3.prr
  rail_cant: 0.0
  gauge: 1.435
  flange_back: 1.353
  nominal_radius: 0.43
  creep_model: polach_dry
  table_range: 0.012
  table_step: 5.0e-4

wind:
  mean:
    speed: 25.0          # m/s at 4 m (EN 14067-6's reference height)
    direction: 90.0      # deg: from the left
    reference_height: 4.0

aerodynamics:
  tables:
    head: ../library/aero/head_ballast.csv
  ground: ballast
  reference_height: 4.0  # m above the top of rail
  ramp: 2.0              # s

running_evaluation:
  skip: 0.5
  crosswind_lowpass: 2.0
