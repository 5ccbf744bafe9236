# expect: ../cases/line_sections_bad.csv:4:20: line.sections_table: the spans (sum 320 m) must fill the viaduct's chainage from..to (330 m)
# A sections table with a viaduct whose spans do not fill it (row 4).
case:
  name: broken
simulation:
  duration: 0.6
  macro_step: 1.0e-3
output:
  interval: 2.0e-3
line:
  alignment:
    elements:
      - {type: straight, length: 2000.0}
  irregularity: {spectrum: chinese_hsr, seed: 7}
  sections_table: ../cases/line_sections_bad.csv
multibody_train:
  include: ../../../cases/library/train_crh380a_multibody.yaml
  formation: [motor, trailer]
  speed: 97.2222222222222
  start: 100.0
  integrator: {method: zhai, step: 2.5e-4}
wheel_rail:
  wheel_profile: ../../../cases/library/profiles/MBench_S1002_v3.prw
  rail_profile: ../../../cases/library/profiles/MBench_UIC60_v3.prr
  flange_back: 1.353
  nominal_radius: 0.43
