# The slab-track viaduct of cases/track_viaduct_el_centro.yaml (CRTS II slabs on CA mortar on
# four simply supported 32 m PC box girders, x = 0..128 m, 10 m beam piers; two CHN60 rails; a
# 2-car moving sprung-mass train at 350 km/h) with the EN 50318:2002 reference catenary over it,
# its poles on catenary masts (cases/library/mast_h_beam_example.yaml): the masts at 0, 60 and
# 120 m stand on the deck — the girders inside the track structure, whose motion at each mast
# (translation, roll, pitch) moves the mast's base (coupling/catenary_deck) —, those at -60 and
# 180 m beyond the deck's ends on the ground. The EN 50318 two-mass pantograph runs on a fixed
# base at the train's speed. El Centro 1940 S90W scaled to 0.1 g, lateral, uniform, absolute
# formulation (the track's only one), its PGA at t = 0.5 s: the chain ground -> piers ->
# girders -> masts -> wires, with the girders also carrying the slabs and the train.
# Short (1 s) for its run time: the catenary steps at the track's 0.1 ms contact step.
# Run it from the repository root or anywhere: earthquake.file is relative to this file.
# Every key is described in docs/case-format.md.
case:
  name: catenary_on_viaduct_track_el_centro
  description: "CRTS II slab track on four 32 m girders with the EN 50318 catenary on masts on the deck, sprung masses and pantograph at 350 km/h, El Centro 0.1 g lateral"

simulation:
  duration: 1.0          # s: the pantograph from x = 5 m to 102 m, the leading axle from 1 m to 98 m
  macro_step: 1.0e-4     # s: the wheel-rail exchange (numerics.md: contact ~1 kHz)

output:
  interval: 5.0e-4       # s

checkpoint:
  segment: 0.05          # s (a multiple of track.substructure_interval x macro_step)
  interval: 0.5          # s
  keep: 2

bridge:
  spans: [32, 32, 32, 32]   # m
  elements_per_span: 16     # 2 m elements: the mortar of a 6.45 m slab rests on 4-5 of them
  girder:
    # The reference's 2.972e4 kg/m less the FE slabs and rails (cases/track_viaduct_el_centro.yaml).
    mass_per_length: 2.8324e4   # kg/m
  piers:
    model: beam
    height: 10.0            # m
  damping:
    model: rayleigh
    ratio: 0.02
    frequencies: [5.7, 22.9]   # Hz
  # (no integrator here: the girders are integrated with the slabs, track.integrator)

track:
  start: 2.25               # m: 19 slabs x 6.50 m = 123.5 m, on the deck [0, 128] m
  slab_count: 19
  slab_gap: 0.05            # m
  foundation: viaduct
  deck_surface_height: 1.05 # m above the girder centroid
  substructure_interval: 5  # slabs + girders step 0.5 ms, exchanging with the rails at that rate
  rail:
    modes:
      # Cut-offs as in cases/track_viaduct_el_centro.yaml [chosen for the run time].
      max_frequency_vertical: 2000.0   # Hz
      max_frequency_lateral: 1000.0    # Hz
      max_frequency_torsion: 1000.0    # Hz
    output_points: [48.0]   # m: midspan of the second girder
    integrator:
      method: sdirk
      max_step: 1.0e-4      # s
  integrator:
    method: sdirk
    max_step: 5.0e-4        # s: = substructure_interval x macro_step

sprung_masses:
  speed: 97.2222222222222   # m/s = 350 km/h
  start: 1.0                # m: the leading axle is on the rigid approach, just before the window
  formation:
    cars: 2
    car_length: 25.0        # m
    bogie_spacing: 17.5     # m
    wheelbase: 2.5          # m
  integrator:
    method: sdirk
    max_step: 1.0e-4        # s

earthquake:
  file: ../data/elcentro_1940_S90W_USACA47.035.txt   # relative to this case file
  format: caltech_vol2
  component: S90W
  direction: lateral
  target_pga: 0.980665      # m/s^2 = 0.1 g
  # The record's PGA is 11.44 s after its first listed sample: at t = 0.5 s, mid-run.
  start_time: -10.94        # s
  apparent_velocity: 0.0    # m/s: uniform excitation
  formulation: absolute
  baseline:
    highpass_hz: 0.1        # Hz

catenary:
  include: ../library/catenary_en50318_2002.yaml
  span_count: 4
  start: -60.0              # m: supports at -60, 0, 60, 120, 180 m
  integrator:
    max_step: 1.0e-4        # s: the fixed step at the track's macro step (the library's 1 ms does not divide it)

masts:
  include: ../library/mast_h_beam_example.yaml
  foundation: deck_and_ground   # on the deck where it is, on the ground beyond its ends

pantographs:
  - include: ../library/pantograph_en50318_2002.yaml
    name: pantograph
    speed: 97.2222222222222 # m/s (350 km/h), with the train
    x0: 5.0                 # m
    integrator:
      max_step: 1.0e-4      # s: the fixed step at the track's macro step

current_collection:
  window: [10.0, 100.0]  # m: past the seating at x0 = 5 m, up to where the pantograph is at t = 1 s
  lowpass: 20.0          # Hz
