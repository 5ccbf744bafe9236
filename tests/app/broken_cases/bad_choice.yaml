# expect: bad_choice.yaml:6:10: simulation.order: expected one of gauss_seidel, jacobi; got 'jakobi'
case:
  name: broken
simulation:
  duration: 1.0
  order: jakobi
train:
  speed: 50
bridge:
  spans: [32]
