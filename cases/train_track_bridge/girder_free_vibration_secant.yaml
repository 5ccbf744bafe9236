# The secant rails–structure exchange (track.rail_seat_exchange: secant, coupling/track/README.md,
# "The secant exchange") on one 32 m box girder (the CN reference section, bridge damping none)
# under the default CRTS II slab track, a 140 kN axle set down at midspan at t = 0 on the
# undeflected track: the girder's first mode (≈ 5.9 Hz) rings about the static deflection. With
# secant ζ ≈ 0.34 % at 0.1 ms (0.32 % at 0.05 ms), like midpoint, against held's 0.75 %
# (TrainTrackCli.TheMidpointExchange…); the secant predictor, from the last two exchanged
# displacements, stays stable to ω·H ≈ 8.5 where midpoint's stops at 4.5.
case:
  name: girder_free_vibration_secant
simulation:
  duration: 0.7
  macro_step: 1.0e-4
output:
  interval: 2.0e-4
checkpoint:
  segment: 0.01
  interval: 0.7
bridge:
  spans: [32]
  elements_per_span: 16
  girder: {mass_per_length: 2.8324e4}   # kg/m: the reference's 2.972e4 less the modelled slabs and rails
  bearings: {rigid: true}
  piers: {model: rigid}
  damping: {model: none}
track:
  start: 3.0
  slab_count: 4
  foundation: viaduct
  substructure_interval: 1
  static_preload: false
  rail_seat_exchange: secant     # second order, from the last two exchanges; the default held lags one substructure step
  rail:
    integrator: {method: sdirk, max_step: 1.0e-4}
  integrator: {method: sdirk, max_step: 1.0e-4}
train:
  speed: 0.0
  start: 16.0
  axle_offsets: [0.0]
  axle_loads: [140000.0]
