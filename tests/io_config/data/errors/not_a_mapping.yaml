bridge:
  spans: [{length: 30}]
  damping: rayleigh
