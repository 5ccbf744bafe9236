include: spans.yaml  # relative to this file
name: shared viaduct
damping:
  type: rayleigh
  frequencies: [5.7, 22.9]
  ratio: 0.02
