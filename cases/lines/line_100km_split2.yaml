# The 100 km line run (crh380a_8car_line_100km.yaml) split into 2 pieces run at once:
# `hstsim sweep cases/lines/line_100km_split2.yaml -j 2` (or under mpirun -n 2). The second piece
# starts 2 km before its first km (from the cars' static state); OUT/line_statistics.csv joins
# the pieces' per-km maxima, OUT/split.json compares them where both ran.
study:
  name: line_100km_split2
  case: crh380a_8car_line_100km.yaml
  split: {pieces: 2, run_in: 2000.0}
