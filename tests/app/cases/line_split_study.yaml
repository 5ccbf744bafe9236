# The split test (test_line.cpp): line_short.yaml with one car for 39 s (car centre 100 -> 3892 m:
# embankment, viaduct, tunnel, curve), cut at km 2 into 2 pieces; the second starts 1200 m
# earlier (800 m) from the car's static state, so its run-in holds the whole of km 1 to compare.
study:
  name: line_split
  case: line_short.yaml
  set: {multibody_train.formation: [motor], multibody_train.partitions: 1, simulation.duration: 39.0, checkpoint.interval: 5.0}
  split: {pieces: 2, run_in: 1200.0}
