# expect: line_unknown_girder.yaml:16:58: line.sections[0].girder: unknown girder type
# A girder type with no file in the library.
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
    - {from: 0.0, to: 512.0, structure: viaduct, girder: ../../../cases/library/bridge_cn_40m_box_girder.yaml, spans: [32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32]}
    - {from: 512.0, to: 1000.0, structure: embankment}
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
