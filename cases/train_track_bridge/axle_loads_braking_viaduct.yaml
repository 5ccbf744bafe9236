# An 8-car train of constant axle loads braking on the CRTS II slab track of a viaduct (issue 14:
# the wheels' longitudinal forces on the flexible rails). Every axle pushes the rails forward by
# train.braking_ratio x its load at the running surface (0.1: a deceleration of about 1 m/s2
# with every axle braked [chosen], the order of a service/emergency brake of an EMU); the speed
# stays prescribed at 350 km/h (the quasi-steady longitudinal load of a train braking while it
# crosses). The rails carry it axially (free window ends), the fasteners into the slab seats,
# the slabs through the CA mortar into the girders and their fixed bearings
# (subsystems/track/README.md, "Axial motion"). The multibody train's braking acts on the
# carbodies, not through the wheels, so the case uses the moving axle loads. Results:
# rail/rail_longitudinal_displacement, rail/fastener_longitudinal_force_max and _sum, what the
# fixed bearings pass to each pier (track_structure/bearing_longitudinal_force, per support; their
# sum foundation_longitudinal_reaction = the train's braking force at t0), and the vertical
# figures as with the other track cases (docs/validation.md). Every key:
# docs/case-format.md ("train", "track").
case:
  name: axle_loads_braking_viaduct
  description: 8-car train of axle loads braking (ratio 0.1) at 350 km/h on the slab track of twelve 32 m girders, sliding windows

simulation:
  duration: 0.5          # s: the train runs 48.6 m, the window shifts with it
  macro_step: 1.0e-4     # s: the rails' step

output:
  interval: 1.0e-3       # s

checkpoint:
  segment: 0.02          # s: the windows move at segment boundaries
  interval: 1.0          # s
  keep: 2

bridge:
  spans: [32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32]   # m
  elements_per_span: 16     # 2 m elements: the mortar of a 6.45 m slab rests on 4-5 of them
  girder:
    # The reference's 2.972e4 kg/m includes the track; the FE slabs (1275 kg/m) and rails
    # (2 x 60.64 kg/m) are modelled, so they come off here.
    mass_per_length: 2.8324e4   # kg/m
  piers:
    model: beam
    height: 10.0            # m
  damping:
    model: rayleigh
    ratio: 0.02
    frequencies: [5.7, 22.9]   # Hz

track:
  start: 2.25               # m: the slab window starts on the first span
  slab_count: 41            # 266.5 m: the 197.5 m train, 30 m boundaries and one 6.5 m shift
  slab_gap: 0.05            # m
  foundation: viaduct
  deck_surface_height: 1.05 # m above the girder centroid
  substructure_interval: 5  # slabs + girders step 0.5 ms, exchanging with the rails at that rate
  window:
    sliding: true
    boundary: 30.0          # m: the axial decay length is 1/beta = 10 m (e^-3 = 5 % at the ends)
    slabs_per_shift: 1
    span_window: true
    boundary_spans: 1
  rail:
    modes:
      # Cut-offs [chosen for run time, as in track_viaduct_long_sliding.yaml]: vertical 2 kHz,
      # lateral and torsion 1 kHz; axial the default 3 kHz.
      max_frequency_vertical: 2000.0   # Hz
      max_frequency_lateral: 1000.0    # Hz
      max_frequency_torsion: 1000.0    # Hz
    output_points: [130.0]  # m: midspan of the fifth girder, under the train
    integrator:
      method: sdirk
      max_step: 1.0e-4      # s
  integrator:
    method: sdirk
    max_step: 5.0e-4        # s: = substructure_interval x macro_step

train:
  speed: 97.2222222222222   # m/s = 350 km/h
  start: 230.0              # m: leading axle; the last one 32.5 m into the window at t0
  braking_ratio: 0.1        # -: 7 kN forward per wheel of a 140 kN axle
  formation:
    cars: 8
