# The 8-car CRH380A-like EMU (multibody cars on rigid track, cases/train/crh380a_8car_350kmh.yaml)
# at 350 km/h along the synthetic 100 km line (line_100km.yaml: 63.5 km of 32 m-span viaducts,
# 17.2 km of tunnels, 19.3 km of embankments, 15 curves of R 7000-12000 m with cant, +-12 per
# mille gradients; each tunnel's own irregularity). 1024 s: the lead car from 0.2 to 99.8 km.
# Rigid track: the cars see the alignment and every section's irregularity, not a viaduct's
# flexibility (the per-km table records on which structure each km lies). Results: per-km and
# per-section maxima of the running-safety indices over the whole run (statistics/per_km,
# statistics/per_section), the irregularity of the whole line, and the time series only while
# the lead car runs over km 50-52 (output.series_range) — so the file stays small.
case:
  name: crh380a_8car_line_100km
  description: 8-car CRH380A-like EMU at 350 km/h along a synthetic 100 km line (per-km statistics)
simulation:
  duration: 1024.0
  macro_step: 1.0e-3
output:
  interval: 2.0e-3
  series_range: [50000.0, 52000.0]
checkpoint: {segment: 0.1, interval: 20.0, keep: 2}
line:
  include: line_100km.yaml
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
