# 8-car EMU starting at full notch; from 300 m to 1000 m the rail is wet (friction scaled by
# 0.25): the demand exceeds the wet adhesion, the wheelsets start to slip and the anti-slip
# controllers hold the slip speed near 0.4 m/s until the train is back on dry rail.
case:
  name: low_adhesion_start
  description: 8-car EMU, traction start through a low-adhesion section with anti-slip control
simulation:
  duration: 120.0
  macro_step: 0.1
output:
  interval: 0.1
longitudinal_train:
  include: ../library/traction_crh380a.yaml
  formation: [trailer, motor, motor, motor, motor, motor, motor, trailer]
  time_step: 1.0e-3
  lead_chainage: 200.0
  traction:
    adhesion:
      sections:
        - {from: 300.0, to: 1000.0, friction_scale: 0.25}
    driver:
      mode: notch_time
      at: [0.0]
      notch: [1.0]
