# Wind on the viaduct's deck (issue 16): six Chinese 32 m simply supported box girders on 10 m
# piers (cases/library/bridge_cn_32m_box_girder.yaml) crossed by the 8-car moving-load train at
# 350 km/h under a turbulent crosswind. The case's one wind field (wind: below) loads every
# girder element with the quasi-steady buffeting strip loads of aerodynamics.md §6 at the
# deck's height, with the deck's own velocity subtracted (aerodynamic damping), switching to
# the with-train coefficients where the train covers the deck (coupling/aero_deck). The deck
# starts from its static equilibrium under the mean wind.
# The wind [chosen, illustrative]: 25 m/s at 10 m from the left (beta_w = 90 deg), power-law
# profile (alpha = 0.16: 28.0 m/s at the deck's 20 m), Kaimal (IEC 61400-1) turbulence, I_u =
# 0.15, generated at the deck's height every 4 m (one point per girder element; L_u = 113 m at
# 20 m, spacing < L_u/4), seed 2026, period 60 s resolved to 10 Hz.
# Deck coefficients: cases/library/aero/deck_box_girder_example.yaml — EXAMPLE, NOT MEASURED.
case:
  name: viaduct_deck_wind
  description: Six 32 m box girders, 8-car moving-load train at 350 km/h, turbulent crosswind on the deck (example coefficients)

simulation:
  duration: 5.0          # s: the last axle leaves the deck (192 m) at 4.0 s, then 1 s in the wind alone
  macro_step: 2.0e-3     # s
  order: gauss_seidel

output:
  interval: 2.0e-3       # s

checkpoint:
  segment: 0.1           # s
  interval: 1.0          # s
  keep: 3

bridge:
  include: ../library/bridge_cn_32m_box_girder.yaml
  spans: [32, 32, 32, 32, 32, 32]   # m
  elements_per_span: 8
  integrator:
    # As the quickstart: fixed-step TR-BDF2, one factorisation (CHOLMOD) for the run; the wind's
    # relative velocity makes the load state-dependent, so each stage iterates Newton on it.
    method: sdirk
    table: trbdf2
    linear_solver: cholmod_simplicial
    max_step: 2.0e-3
    rtol: 1.0e-6
    atol_displacement: 1.0e-9
    atol_velocity: 1.0e-7
  wind:
    include: ../library/aero/deck_box_girder_example.yaml
    deck_height: 20.0    # m: girder axis above the ground (10 m piers + bearings + ground level below the pier base) [chosen]

train:
  include: ../library/train_8car_moving_loads.yaml
  speed: 97.2222222222222   # m/s = 350 km/h
  start: -1.0               # m

couplings:
  axle_loads:
    interval: 1
    predictor_lambda: 0.0

wind:
  mean:
    speed: 25.0                 # m/s at 10 m
    reference_height: 10.0
    direction: 90.0             # deg: from the left
    profile: power_law
    exponent: 0.16
  turbulence:
    spectrum: kaimal
    intensity: 0.15
    heights: [20.0]             # m: the deck
    start: -20.0
    length: 232.0               # m: the deck [0, 192] with 20 m either side
    spacing: 4.0
    duration: 60.0
    time_step: 0.05
    seed: 2026
