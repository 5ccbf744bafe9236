# Conductors of a 2x25 kV autotransformer line (traction_power.md §9): the component defaults of
# an open 2x25 kV load-flow code (GUI_BulletTrain, MATLAB; EN-50641 folder) [seen], one track's
# cross-section repeated on two tracks. Include it inside power_supply:
#   power_supply:
#     include: library/power_2x25kv_at.yaml
# Positions: y lateral from the track centre (+ left), z above the top of rail, m.
# Decisions (subsystems/power_supply/README.md, "Conductor data"):
# - Messenger resistance 0.794 Ohm/km kept AS WRITTEN in that code, although it is high for a
#   17.5 mm messenger (a 120 mm2 Cu-Mg or bronze messenger is nearer 0.15-0.25 Ohm/km [recall]):
#   this file reproduces the open code's network so that its EN 50641 results stay comparable.
#   With 0.794 the messenger carries ~1/6 of the contact circuit's current; the README gives the
#   reduced impedances for 0.794 and for 0.2 Ohm/km.
# - Rails: the open code's equivalent round conductor (diameter 146 mm, 0.024 Ohm/km) with the
#   solid-round GMR 0.7788 r = 56.85 mm written out [chosen, as the code does]; the steel's
#   internal inductance and 50 Hz skin effect (mu_r >> 1) are not represented.
# - Second track [chosen]: 5.0 m from the first (CN 350 km/h lines), mirrored so that its feeder
#   and protective wire are on the outside.
# - Rail leakage to earth 0.5 S/km [chosen: no value in the sources; ballastless track on a
#   viaduct with an earthing system is of this order or higher].
line:
  frequency: 50.0
  earth_resistivity: 100.0       # Ohm*m
  rail_earth_conductance: 0.5    # S/km
  tracks:
    - {offset: 0.0, mirror: false}
    - {offset: 5.0, mirror: true}
  conductors:
    - {name: C,  group: contact, y: 0.0,     z: 5.0, diameter: 0.01549, resistance: 0.1451}
    - {name: M,  group: contact, y: 0.0,     z: 6.5, diameter: 0.0175,  resistance: 0.794}
    - {name: F,  group: feeder,  y: -3.9175, z: 8.7, diameter: 0.0234,  resistance: 0.056}
    - {name: PW, group: rail,    y: -3.2675, z: 6.0, diameter: 0.0163,  resistance: 0.2143}
    - {name: R1, group: rail,    y: 0.7175,  z: 0.0, diameter: 0.146,   resistance: 0.024, gmr: 0.056852}
    - {name: R2, group: rail,    y: -0.7175, z: 0.0, diameter: 0.146,   resistance: 0.024, gmr: 0.056852}
