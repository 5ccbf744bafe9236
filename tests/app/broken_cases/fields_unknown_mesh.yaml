# expect: output.fields.meshes: 'rails' is not a mesh of this case (it has: deck)
case:
  name: broken
simulation:
  duration: 0.1
  macro_step: 0.001
output:
  fields:
    start: 0.0
    end: 0.1
    meshes: [rails]
train:
  speed: 50
bridge:
  spans: [32]
