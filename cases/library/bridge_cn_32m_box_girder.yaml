# Chinese 32 m simply supported PC box girder (shared/reference/track_bridge.md §3) on
# bearings and 10 m piers. Include it inside a case's `bridge:` section.
girder:
  youngs_modulus: 3.45e10          # Pa [seen]
  vertical_inertia: 12.744         # m^4 [seen]
  mass_per_length: 2.972e4         # kg/m [seen], girder with track and secondary dead load
bearings:
  vertical_stiffness: 6.0e9        # N/m per bearing [seen]
  vertical_damping: 2.0e6          # N*s/m per bearing [seen]
piers:
  model: beam
  height: 10.0                     # m [chosen; 8-20 m in the reference]
damping:
  model: rayleigh
  ratio: 0.02                      # [seen: 0.02-0.05]
  frequencies: [5.7, 22.9]         # Hz, first two vertical modes with track and bearings [seen]
