# The quickstart viaduct with its parameters from the library files, integrated by adaptive
# BDF (SUNDIALS IDA) with error control: the reference the fixed-step quickstart is compared
# with in docs/validation.md. About 2x real time on one core.
case:
  name: viaduct_adaptive_bdf
  description: Ten 32 m spans, 8-car moving-load train at 350 km/h, IDA with rtol 1e-6
simulation:
  duration: 6.0
  macro_step: 1.0e-3
output:
  interval: 2.0e-3
checkpoint:
  segment: 0.1
  interval: 2.0
bridge:
  include: library/bridge_cn_32m_box_girder.yaml
  spans: [32, 32, 32, 32, 32, 32, 32, 32, 32, 32]
  integrator:
    method: bdf
    rtol: 1.0e-6
    atol_displacement: 1.0e-9
    atol_velocity: 1.0e-7
    max_step: 1.0e-3
train:
  include: library/train_8car_moving_loads.yaml
  speed: 97.2222222222222
  start: -1.0
