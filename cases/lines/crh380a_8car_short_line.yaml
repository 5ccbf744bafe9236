# The 8-car CRH380A-like EMU (multibody cars, cases/train/crh380a_8car_350kmh.yaml) at 350 km/h
# along the short test line (cases/lines/short_line.yaml): embankment, viaduct, tunnel, curve,
# gradients, each section's irregularity. Rigid track: the cars see the alignment and the
# irregularities of every section, not the viaduct's flexibility (for that, a track/bridge case
# takes its bridge and foundation from the line's sections). Results: per-km and per-section
# maxima of the running-safety indices (statistics/per_km, statistics/per_section) over the whole
# run; the time series only while the lead car is between 1.0 and 1.5 km (output.series_range).
case:
  name: crh380a_8car_short_line
  description: 8-car CRH380A-like EMU at 350 km/h along the 4 km test line (sections, per-km statistics)
simulation:
  duration: 38.0          # s: the lead car from 200 m to 3894 m
  macro_step: 1.0e-3
output:
  interval: 2.0e-3
  series_range: [1000.0, 1500.0]
checkpoint: {segment: 0.1, interval: 2.0, keep: 2}
line:
  include: short_line.yaml
multibody_train:
  include: ../library/train_crh380a_multibody.yaml
  formation: [motor, motor, trailer, motor, motor, trailer, motor, motor]
  speed: 97.2222222222222
  start: 200.0
  scheme: cyclic
  partitions: 2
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
running_evaluation:
  skip: 0.5
