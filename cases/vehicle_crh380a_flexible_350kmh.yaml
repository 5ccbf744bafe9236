# The CRH380A-like car of cases/vehicle_crh380a_350kmh.yaml with its FLEXIBLE carbody: the same
# line, irregularity seed, speed and integrator, plus the modal file
# cases/library/carbody_crh380a_modes.yaml (first vertical bending 9.32 Hz, torsion 16.18 Hz,
# lateral bending 11.03 Hz, 2 % damping; a free-free beam / thin-walled tube calculation,
# scripts/carbody_beam_modes.py). Run both and compare the floor accelerations and Sperling
# indices (docs/validation.md, "Flexible carbody"); `hstsim report --json` adds the dynamic
# stresses and strains at the modal file's output points under the car.
#
# One CRH380A-like car (cases/library/vehicle_crh380a.yaml) at 350 km/h on straight ballastless
# track with TB/T 3352-2014 irregularities (seeded: the same seed gives the same line), rigid
# track, S1002 / UIC60 1:40 contact, Polach creep (dry), Zhai's explicit method at 0.25 ms.
# The car starts from the static equilibrium on perfect rails; the irregularity fades in over
# its first 20 m (vehicle.irregularity_ramp) and running_evaluation.skip (0.5 s) leaves that
# transient out of the indices.
case:
  name: vehicle_crh380a_flexible_350kmh
  description: CRH380A-like car with a flexible carbody (3 modes) at 350 km/h on straight track with TB/T 3352 irregularities

simulation:
  duration: 5.0          # s: 486 m of line
  macro_step: 1.0e-3     # s (4 vehicle steps)

output:
  interval: 2.0e-3       # s: 500 Hz, enough for the 20 Hz force low-pass and the ride weightings (to 40 / 80 Hz)

checkpoint:
  segment: 0.1
  interval: 5.0          # s (a checkpoint costs ~20 ms, mostly fsync)

line:
  alignment:
    rail_distance: 1.5   # m, rail-centre distance (cant angle = asin(cant / it))
    elements:
      - {type: straight, length: 2000.0}
  irregularity:
    spectrum: chinese_hsr
    seed: 2026
    wavelength_min: 1.0      # m
    wavelength_max: 120.0    # m: the standard's band ends at 200 m; 120 m covers a car's response
    spacing: 0.25
    start: 0.0
    length: 1000.0

vehicle:
  car:
    include: library/vehicle_crh380a.yaml
    flexible_carbody:
      include: library/carbody_crh380a_modes.yaml
  speed: 97.2222222222222   # m/s = 350 km/h
  start: 150.0              # m, car centre at t = 0
  wheelset_spin: true
  integrator:
    # Zhai at 0.25 ms: on rigid track the stiffest motion is the wheelset on its Hertz springs
    # (≈ 200 Hz, ωΔt ≈ 0.33, stability limit 2). Against 0.1 ms, 0.5 ms and CVODE BDF every index
    # of hstsim report agrees within 0.3 % (docs/validation.md); a flexible track (rails on
    # fasteners, ~1 kHz) will need 0.1 ms.
    method: zhai
    step: 2.5e-4            # s

wheel_rail:
  wheel_profile: library/profiles/MBench_S1002_v3.prw   # S1002 (no LMA coordinate file available, vehicle_wheel_rail.md §3)
  rail_profile: library/profiles/MBench_UIC60_v3.prr    # UIC60, 1:40 inclination built in
  rail_cant: 0.0
  gauge: 1.435
  flange_back: 1.353        # m, CRH380A back-to-back
  nominal_radius: 0.43      # m, CRH380A wheel
  creep_model: polach_dry
  table_range: 0.012
  table_step: 5.0e-4
