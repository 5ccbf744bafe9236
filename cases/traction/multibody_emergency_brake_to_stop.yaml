# The 8-car EMU of multibody cars (Tc-M-M-M-M-M-M-Tc) braked to a standstill: the emergency brake
# (pneumatic only, 1.1 m/s^2 through the brake cylinders' 0.8 s lag, disc brakes on all 32
# wheelsets, wheel-slide protection) from 90 km/h at t = 0 to rest (~24 s, ~310 m), then 4 s at
# rest with the brake applied. Davis resistance per car, S1002 / UIC60 1:40, Polach dry, TB/T 3352
# irregularities, rigid straight track. The stop needs the creep regularisation near standstill:
# wheel_rail.creep_speed_floor refers the creepages to max(|V|, 27 m/s), so the spin's creep
# damping 2 f11 r0^2/(V J) stays within the explicit 0.25 ms step's bound (lambda h <= 0.5;
# coupling/wheel_rail/README.md); above 27 m/s nothing changes. Test (o) of
# tests/train/test_multibody_traction.cpp checks the stop of two of these cars against the
# longitudinal train.
case:
  name: multibody_emergency_brake_to_stop
  description: 8-car multibody EMU, emergency brake from 90 km/h to a standstill (creep regularisation near rest)
simulation:
  duration: 28.0
  macro_step: 1.0e-3
output:
  interval: 1.0e-2
checkpoint: {segment: 1.0, interval: 10.0, keep: 2}
line:
  alignment:
    rail_distance: 1.5
    elements:
      - {type: straight, length: 1500.0}
  irregularity:
    spectrum: chinese_hsr
    seed: 2026
    wavelength_min: 1.0
    wavelength_max: 120.0
    spacing: 0.25
    start: 0.0
    length: 1400.0
multibody_train:
  include: ../library/train_crh380a_multibody.yaml
  formation: [trailer, motor, motor, motor, motor, motor, motor, trailer]
  speed: 25.0               # m/s at t = 0 (90 km/h)
  start: 300.0
  longitudinal_motion: free
  scheme: cyclic
  partitions: 2
  integrator: {method: zhai, step: 2.5e-4}
  traction:
    include: ../library/traction_crh380a_multibody.yaml
    driver: {mode: notch_time, at: [0.0], notch: [0.0], emergency_time: 0.0}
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
  creep_speed_floor: 27.0   # m/s [chosen: half the AB2 bound of the 0.25 ms step, README]
