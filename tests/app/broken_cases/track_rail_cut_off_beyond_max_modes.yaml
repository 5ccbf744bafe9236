# expect: track_rail_cut_off_beyond_max_modes.yaml:15:7: track.rail.modes.max_frequency_vertical: cut-off 3000 Hz needs more than modes.max_modes = 400 modes over the 260 m rail window
# A 260 m window (40 slabs): the default 3 kHz vertical cut-off needs ≈ 1.1k modes, max_modes allows 400.
case:
  name: broken
simulation:
  duration: 0.01
  macro_step: 1.0e-4
checkpoint:
  segment: 0.005
track:
  foundation: embankment
  slab_count: 40
  rail:
    modes:
      max_modes: 400
train:
  speed: 50
