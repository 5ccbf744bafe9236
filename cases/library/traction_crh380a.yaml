# CRH380A-like 8-car EMU (Tc-M-M-M-M-M-M-Tc, 6M2T) for the longitudinal train with traction
# drives: car types, car ends and the `traction` section. Include it inside a case's
# `longitudinal_train:` and add formation, driver and line. Tags as in shared/reference:
# [seen] / [recall] / [computed] / [chosen]; every uncertain value is chosen once, here.
car_types:
  - name: motor
    kind: motor
    mass: 53007.2             # kg [computed: vehicle_wheel_rail.md §1, as train_crh380a_longitudinal.yaml]
    axles: 4
    motored_axles: 4          # [seen: one YQ-365 per axle]
    rotating_mass_factor: 0.0 # the motored axles' wheels, gears and rotors spin explicitly in the drive model
    length: 25.0              # m [seen]
    # Davis: the CRH380AL's R = 5200 + 25.35 V + 1.084 V^2 (N, V km/h; 890 t, 16 cars) [seen, medium]
    # shared per car by 1/16 and written in SI [computed]: a = 325, b = 25.35*3.6/16, c = 1.084*3.6^2/16.
    # (The aerodynamic term really sits mostly on the end cars; shared equally here [chosen].)
    resistance_a: 325.0       # N
    resistance_b: 5.70375     # N*s/m
    resistance_c: 0.87804     # N*s^2/m^2
  - name: trailer
    kind: trailer
    mass: 53007.2
    axles: 4
    rotating_mass_factor: 0.031   # [computed: 4 wheelsets x 76 kg m2 / 0.43^2]; trailer axles do not spin explicitly
    length: 25.0
    resistance_a: 325.0
    resistance_b: 5.70375
    resistance_c: 0.87804
connection:
  coupler: {stiffness: 1.0e7, damping: 5.0e4, slack: 0.002}      # as train_crh380a_longitudinal.yaml [chosen]
  damper: {end_stiffness_1: 1.0e7, end_stiffness_2: 1.0e7, damping: 1.5e5}
  damper_count: 2
integrator: rk4
scheme: monolithic
traction:
  drive:
    motor_model: torque_source
    torque_time_constant: 0.01    # s [recall: 5-20 ms]
    rotor_inertia: 5.0            # kg m^2 [chosen: no YQ-365 data]
    coupling_stiffness: 2.0e5     # N m/rad [chosen: gear-tooth coupling]
    coupling_damping: 100.0       # N m s/rad [chosen]
    gear_ratio: 2.379             # [recall, low: 5849 motor rpm at 380 km/h with 0.82 m wheels, §1]
    gear_efficiency: 0.975        # [recall]
    gear_inertia: 5.0             # kg m^2 [chosen]
    wheel_radius: 0.43            # m [seen: 860 mm new]
    wheel_inertia: 38.0           # kg m^2 [computed: half the wheelset spin inertia, §6]
    axle_stiffness: 8.4e6         # N m/rad [computed §6: 0.2 m axle, 1.5 m between wheels]
    axle_damping: 200.0           # N m s/rad [chosen]
    motor:                        # induction_foc only [chosen: no YQ-365 parameters were found, §4]
      pole_pairs: 2
      stator_resistance: 0.03
      rotor_resistance: 0.025
      magnetizing_inductance: 0.02
      stator_leakage: 6.0e-4
      rotor_leakage: 6.0e-4
      flux_reference: 2.0         # Wb: 1.75 kN m at ~300 A q-current
      current_bandwidth: 1256.6   # rad/s (200 Hz)
    anti_slip: {enabled: true, slip_speed: 0.4, cut_rate: 20.0, ramp_rate: 0.5}   # [chosen, §7 sketch]
  # The 8-car set has no published curve: the CRH380AL's (§2) scaled by 24/56 motors [computed -
  # an assumption]. This gives 8.32 MW at the wheel; the 9.6 MW quoted for the set (§1) would be
  # 400 kW motors: we keep the YQ-365's 365 kW (24 x 365 = 8.76 MW of motor rating) [chosen].
  tractive_effort:
    scale: 0.428571428571     # 24/56
    pieces:
      - {up_to: 13.89, a: 520.0e3}
      - {up_to: 41.70, a: 555.0e3, b: -2520.0}
      - {up_to: 46.38, a: 728.194e3, b: -6673.7}
      - {c: 19418.1e3}
  electric_brake:             # §2 [seen table; computed line], scaled alike; beyond 55.56 m/s the line is continued [chosen]
    scale: 0.428571428571
    pieces:
      - {up_to: 19.44, a: 509.6e3}
      - {a: 544.34e3, b: -1787.0}
  adhesion: {k: 0.2, friction_scale: 1.0}
  brake: {service_deceleration: 0.9, emergency_deceleration: 1.1, pneumatic_time_constant: 0.8}
  electrical:
    efficiency: 0.85          # [seen: planning model]
    auxiliary_power: 2.0e5    # W [chosen]
    pantographs:              # [seen: CRH2 8-car on cars 4 and 6]
      - {car: 3, offset: 0.0}
      - {car: 5, offset: 0.0}
  driver:                     # overridden by the cases
    mode: notch_time
    at: [0.0]
    notch: [0.0]
