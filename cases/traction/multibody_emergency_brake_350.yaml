# The brake of cases/traction/emergency_brake_350.yaml on the 8-car EMU of multibody cars
# (Tc-M-M-M-M-M-M-Tc): 350 km/h, the full service brake from 2 s (blended: regenerative through
# the 24 drives first, up to the electric-brake curve, disc brakes on all 32 wheelsets for the
# rest), the emergency brake at 10 s (pneumatic only, 1.1 m/s^2) down to ~100 km/h at 60 s.
# Davis resistance per car (the longitudinal library's), wheel-slide protection on every
# wheelset, S1002 / UIC60 1:40, Polach dry, TB/T 3352 irregularities, rigid straight track. The
# stop itself is not run: the creepages are per unit speed and the explicit 0.25 ms step resolves
# the spin's creep damping 2 f11 r0^2/(V J) only above ~14 m/s; the longitudinal train runs the
# brake to rest.
case:
  name: multibody_emergency_brake_350
  description: 8-car multibody EMU, blended service brake then emergency brake from 350 km/h, disc brakes on every wheelset
simulation:
  duration: 60.0
  macro_step: 1.0e-3
output:
  interval: 1.0e-2
checkpoint: {segment: 1.0, interval: 10.0, keep: 2}
line:
  alignment:
    rail_distance: 1.5
    elements:
      - {type: straight, length: 7000.0}
  irregularity:
    spectrum: chinese_hsr
    seed: 2026
    wavelength_min: 1.0
    wavelength_max: 120.0
    spacing: 0.25
    start: 0.0
    length: 6500.0
multibody_train:
  include: ../library/train_crh380a_multibody.yaml
  formation: [trailer, motor, motor, motor, motor, motor, motor, trailer]
  speed: 97.2222222222      # m/s at t = 0 (350 km/h)
  start: 300.0
  longitudinal_motion: free
  scheme: cyclic
  partitions: 2
  integrator: {method: zhai, step: 2.5e-4}
  traction:
    include: ../library/traction_crh380a_multibody.yaml
    driver:
      mode: notch_time
      at: [0.0, 2.0]
      notch: [0.0, -1.0]
      emergency_time: 10.0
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
