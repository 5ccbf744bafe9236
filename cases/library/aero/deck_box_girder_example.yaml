# Quasi-steady coefficients of a single-cell HSR box-girder deck section, with and without the
# train on it, for bridge.wind (coupling/aero_deck; shared/reference/aerodynamics.md §6).
# source: EXAMPLE, NOT MEASURED. No sectional test of the Chinese 32 m box girder was at hand;
# the values are chosen of the order a B/D ≈ 4 box girder shows (drag on the depth ≈ 1.5, a
# lift slope below the thin-aerofoil 2π, a small positive moment slope) so that the loads have
# plausible size and sign. The train raises the exposed depth (more drag on the same D) and
# flattens the lift slope (Xiang, Li & Wang 2015: the train alters the deck's coefficients —
# seen as an abstract only). Not a test oracle; replace with a measured set for design work.
# C(alpha) = C0 + C1 alpha + C2 alpha^2/2 + C3 alpha^3/6, alpha in rad; drag on D, lift on B,
# moment on B^2.
width: 12.0                 # m, B: the girder's top width [chosen, as bridge.girder.lateral_inertia's 12 m box]
depth: 3.05                 # m, D: girder depth [chosen, as bridge.girder.polar_inertia_per_length's h]
chord_factor: 0.25          # -, k [chosen: the quarter chord]
air_density: 1.225          # kg/m^3
clip_angle: 0.25            # rad [seen in an open buffeting code]
clip_angle_drag: 0.45       # rad [same]
without_train:
  drag: [1.5, 0.0]          # example, not measured
  lift: [-0.15, 3.5]        # example, not measured
  moment: [0.02, 0.9]       # example, not measured
with_train:
  drag: [2.3, 0.0]          # example, not measured
  lift: [-0.35, 2.2]        # example, not measured
  moment: [0.08, 0.6]       # example, not measured
