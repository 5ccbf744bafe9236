# expect: unknown_key.yaml:10:3: bridge.elemnts_per_span: unknown key 'elemnts_per_span' (did you mean 'elements_per_span'?)
case:
  name: broken
simulation:
  duration: 1.0
train:
  speed: 50
bridge:
  spans: [32]
  elemnts_per_span: 8
