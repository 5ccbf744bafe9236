# Fluid-structure co-simulation (issue 16, docs/fsi.md): the CRH380A-like car at 350 km/h on
# straight rigid track with TB/T 3352 irregularities, driven by a replayed crosswind force
# history about the aerodynamic reference point (car middle, track centre line, rail top).
# The history fsi_crosswind_forces.csv is SYNTHETIC (scripts/make_fsi_crosswind_forces.py:
# quasi-steady loads of a cos^2 gust to 25 m/s with synthetic coefficients), not CFD.
# Explicit serial coupling every macro step; the car holds its attached load over the step, so
# lambda = 0.5 is the second-order predictor (docs/validation.md). Variants by --set:
#   fsi.fluid=reduced_order (admittance filter + aerodynamic damping driven by the same loads),
#   fsi.coupling.scheme=implicit (Aitken iterations within the step).
case:
  name: fsi_replay_car
  description: CRH380A-like car, 350 km/h, replayed synthetic crosswind gust (fluid-structure coupling)

simulation:
  duration: 2.0          # s: 194 m of line; the gust acts from 0.3 s to 1.7 s
  macro_step: 1.0e-3     # s: the coupling window (air: exchange every few ms is enough, numerics.md)

output:
  interval: 2.0e-3

checkpoint:
  segment: 0.1
  interval: 0.5

line:
  alignment:
    elements:
      - {type: straight, length: 600.0}
  irregularity:
    spectrum: chinese_hsr
    seed: 2026
    wavelength_min: 1.0
    wavelength_max: 120.0
    spacing: 0.25
    length: 500.0

vehicle:
  car:
    include: ../library/vehicle_crh380a.yaml
  speed: 97.2222222222222   # m/s = 350 km/h
  start: 50.0
  integrator:
    method: zhai
    step: 2.5e-4

wheel_rail:
  wheel_profile: ../library/profiles/MBench_S1002_v3.prw
  rail_profile: ../library/profiles/MBench_UIC60_v3.prr
  gauge: 1.435
  flange_back: 1.353
  nominal_radius: 0.43
  creep_model: polach_dry
  table_range: 0.012
  table_step: 5.0e-4

fsi:
  fluid: replay
  file: fsi_crosswind_forces.csv
  coupling:
    scheme: explicit
    lambda: 0.5
    # implicit variant: relaxation aitken, tolerance 1e-8, max_iterations 20
    relaxation: aitken
    tolerance: 1.0e-8
    max_iterations: 20
    on_max_iterations: error
  reduced_order:
    # reduced_order variant: a 50 ms admittance lag and quasi-steady aerodynamic damping
    # c = rho U_rel A0 C (order of magnitude: 1.225 * 100 * 10 * 0.75 ~ 1 kN s/m laterally),
    # chosen, not identified from CFD.
    time_constant: 0.05
    damping: [0.0, 1000.0, 500.0, 0.0, 0.0, 0.0]
    stiffness: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
