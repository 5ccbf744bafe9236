# expect: line_adjacent_transitions.yaml:9:7: line.alignment.elements: elements[1].type: a transition must lie between straights or curves, not next to another transition
case:
  name: broken
simulation:
  duration: 0.1
line:
  alignment:
    elements:
      - {type: straight, length: 500.0}
      - {type: transition, length: 100.0}
      - {type: transition, length: 100.0}
      - {type: curve, length: 300.0, radius: 3000.0, cant: 0.1}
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
      - {name: spring, type: spring_damper, stiffness: [1.7e5, 1.7e5, 2.6e5]}
