# An EN 50641-like test network (traction_power.md §9): one substation at 0 km, autotransformers
# at 20, 40 and 60 km, two tracks; a high-speed train A -> F on track 1 without coasting and one
# F -> A on track 2 that coasts over the last 16 km. The layout follows the open implementation
# of the standard's AT test network; the timetables here are simplified [chosen] (the open
# code's HS timetable: up to 250 km/h; ours: a chainage-time table with 83.3 m/s cruising) and the
# normative reference results were not available: this case is a REGRESSION run (tests/power_supply
# compare its results with stored values of this code), NOT a validation against the standard.
case:
  name: en50641_like
  description: EN 50641-like 2x25 kV AT network, one substation, ATs every 20 km, two trains (regression, not an oracle)
simulation:
  duration: 720.0
  macro_step: 0.1
output:
  interval: 1.0
checkpoint:
  segment: 10.0
  interval: 100.0
power_supply:
  include: ../library/power_2x25kv_at.yaml
  start: 0.0
  end: 60000.0
  substations:
    - {name: ss_a, chainage: 0.0}
  autotransformers:
    - {chainage: 20000.0}
    - {chainage: 40000.0}
    - {chainage: 60000.0}
  load:
    model: constant_power
    power_factor: 0.98
  trains:
    - name: hs_af
      track: 0
      time: [0.0, 120.0, 720.0]
      chainage: [1000.0, 6000.0, 56000.0]
      power_time: [0.0, 120.0, 121.0, 720.0]
      power: [16.0e6, 16.0e6, 9.0e6, 9.0e6]
      pantographs: 2
      pantograph_spacing: 200.0
    - name: hs_fa
      track: 1
      time: [0.0, 600.0, 720.0]
      chainage: [59000.0, 9000.0, 4000.0]
      power_chainage: [4000.0, 19999.0, 20000.0, 59000.0]
      power: [0.0, 0.0, 9.0e6, 9.0e6]
      pantographs: 2
      pantograph_spacing: 200.0
