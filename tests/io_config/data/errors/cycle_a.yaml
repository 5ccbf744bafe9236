include: cycle_b.yaml
simulation: {end_time: 1}
