# expect: vehicle_modal_unknown_point.yaml:35:9: vehicle.car.flexible_carbody.modes: modes[0].shape[0].point: unknown point 'spring_front_lft' (not in `points`)
case:
  name: broken
simulation:
  duration: 0.1
line:
  alignment:
    elements:
      - {type: straight, length: 500.0}
wheel_rail:
  wheel_profile: ../../../cases/library/profiles/MBench_S1002_v3.prw
  rail_profile: ../../../cases/library/profiles/MBench_UIC60_v3.prr
  nominal_radius: 0.43
vehicle:
  speed: 97.2
  car:
    name: broken
    bogie_semi_spacing: 8.75
    semi_wheelbase: 1.25
    carbody:
      mass: 40840
      inertia: [1.1e5, 1.7e6, 1.6e6]
      height: 1.52
    bogie_frame: {mass: 2280, inertia: [1847, 1249, 2280], height: 0.51}
    wheelset: {mass: 1901.8, inertia: [685, 76, 685], height: 0.43}
    primary:
      - {name: spring, type: spring_damper, stiffness: [1.0e6, 1.0e6, 1.2e6]}
    secondary:
      - {name: spring, type: spring_damper, point_upper: [0.0, 1.23, 1.0], stiffness: [1.7e5, 1.7e5, 2.6e5]}
    flexible_carbody:
      name: misspelt
      points:
        - {name: spring_front_left, position: [8.75, 1.23, 1.0]}
      modes:
        - name: bending
          frequency: 10.0
          damping_ratio: 0.02
          modal_mass: 10000.0
          shape:
            - {point: spring_front_lft, displacement: [0.0, 0.0, 0.3]}
