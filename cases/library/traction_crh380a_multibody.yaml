# Traction drives of the CRH380A-like 8-car EMU for the multibody train (include it as
# `traction: {include: ../library/traction_crh380a_multibody.yaml}` inside `multibody_train:`
# and override the driver). The drive and effort values are those of traction_crh380a.yaml (the
# longitudinal train's, tagged there); the wheelset's spin inertia, radius and creep come from
# the vehicle car type and the case's wheel_rail contact.
# Davis per car as traction_crh380a.yaml (the CRH380AL's 5200 + 25.35 V + 1.084 V^2, V km/h,
# shared by 1/16 [seen, medium; computed]; the aerodynamic term shared equally [chosen]).
car_types:
  - {name: motor, kind: motor, motored_axles: 4, resistance_a: 325.0, resistance_b: 5.70375, resistance_c: 0.87804}   # [seen: one YQ-365 per axle]
  - {name: trailer, kind: trailer, resistance_a: 325.0, resistance_b: 5.70375, resistance_c: 0.87804}
drive:
  motor_model: torque_source
  torque_time_constant: 0.01    # s [recall: 5-20 ms]
  rotor_inertia: 5.0            # kg m^2 [chosen, as traction_crh380a.yaml]
  coupling_stiffness: 2.0e5     # N m/rad [chosen]
  coupling_damping: 100.0       # N m s/rad [chosen]
  gear_ratio: 2.379             # [recall, low]
  gear_efficiency: 0.975        # [recall]
  motor:                        # induction_foc only [chosen, as traction_crh380a.yaml]
    pole_pairs: 2
    stator_resistance: 0.03
    rotor_resistance: 0.025
    magnetizing_inductance: 0.02
    stator_leakage: 6.0e-4
    rotor_leakage: 6.0e-4
    flux_reference: 2.0
    current_bandwidth: 1256.6
  anti_slip: {enabled: true, slip_speed: 0.4, cut_rate: 20.0, ramp_rate: 0.5}   # [chosen, §7 sketch]
tractive_effort:                # the CRH380AL curve x 24/56 motors [computed - an assumption, traction_crh380a.yaml]
  scale: 0.428571428571
  pieces:
    - {up_to: 13.89, a: 520.0e3}
    - {up_to: 41.70, a: 555.0e3, b: -2520.0}
    - {up_to: 46.38, a: 728.194e3, b: -6673.7}
    - {c: 19418.1e3}
electric_brake:                 # §2 [seen table; computed line], scaled alike (traction_crh380a.yaml)
  scale: 0.428571428571
  pieces:
    - {up_to: 19.44, a: 509.6e3}
    - {a: 544.34e3, b: -1787.0}
brake:                          # blending as traction_crh380a.yaml [chosen]
  service_deceleration: 0.9
  emergency_deceleration: 1.1
  pneumatic_time_constant: 0.8
  disc: {pad_friction: 0.35, friction_radius: 0.25, discs: 4}          # [chosen: 2 discs per wheelset, both faces]
  slide_protection: {enabled: true, slip_speed: 0.4, cut_rate: 20.0, ramp_rate: 0.5}   # [chosen: the anti-slip law]
driver:                         # overridden by the cases
  mode: notch_time
  at: [0.0]
  notch: [0.0]
