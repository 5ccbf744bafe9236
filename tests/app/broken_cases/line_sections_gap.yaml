# expect: line_sections_gap.yaml:17:14: line.sections[1].from: section 2 (from 510 m) leaves a gap of 10 m after section 1 (to 500 m): sections must follow each other without gap
# Sections 1 and 2 leave 10 m of line undescribed.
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
  sections:
    - {from: 0.0, to: 500.0, structure: embankment}
    - {from: 510.0, to: 1000.0, structure: tunnel}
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
