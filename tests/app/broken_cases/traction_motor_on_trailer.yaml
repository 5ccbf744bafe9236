# expect: traction_motor_on_trailer.yaml:11:22: longitudinal_train.car_types[0].motored_axles: a trailer car cannot carry traction motors (kind: trailer)
case:
  name: broken
simulation:
  duration: 1.0
longitudinal_train:
  car_types:
    - name: trailer
      kind: trailer
      mass: 5.0e4
      motored_axles: 4
      length: 25.0
  formation: [trailer]
