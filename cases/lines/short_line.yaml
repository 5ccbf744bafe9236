# A short line (4 km) with every kind of section, for the tests and as a template: the line file
# a case includes (`line: {include: ../lines/short_line.yaml}`). Synthetic: an embankment, a
# viaduct of 30 simply supported 32 m box girders (cases/library/bridge_cn_32m_box_girder.yaml),
# an embankment, a 1 km tunnel whose slab track has its own irregularity (seed 7, 0.8 x the
# TB/T 3352 amplitudes [chosen]: tunnel track on a rigid base is usually laid more precisely), and
# a last embankment; a curve of R = 9000 m with 130 mm cant between 480 m clothoids, and 12 per
# mille / -8 per mille gradients joined by a 25 km vertical curve. Every number of the geometry is
# within the Chinese 350 km/h design rules quoted in line_100km.yaml.
alignment:
  rail_distance: 1.5
  elements:
    - {type: straight, length: 800.0}
    - {type: transition, length: 480.0}
    - {type: curve, length: 1000.0, radius: 9000.0, cant: 0.13}
    - {type: transition, length: 480.0}
    - {type: straight, length: 1240.0}
  vertical:
    - {chainage: 0.0, elevation: 100.0}
    - {chainage: 1500.0, elevation: 118.0, radius: 25000.0}
    - {chainage: 4000.0, elevation: 98.0}
irregularity:            # the sampling, and the irregularity of the sections without their own
  spectrum: chinese_hsr
  seed: 2026
  wavelength_min: 1.0
  wavelength_max: 120.0
  spacing: 0.25
section_blend: 20.0
sections:
  - {from: 0.0, to: 700.0, structure: embankment}
  - {from: 700.0, to: 1660.0, structure: viaduct, girder: ../library/bridge_cn_32m_box_girder.yaml,
     spans: [32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32]}
  - {from: 1660.0, to: 1900.0, structure: embankment}
  - {from: 1900.0, to: 2900.0, structure: tunnel, irregularity: {spectrum: chinese_hsr, seed: 7, scale: 0.8}, friction_scale: 0.8}
  - {from: 2900.0, to: 4000.0, structure: embankment}
speed_profile:
  chainage: [0.0, 4000.0]
  speed: [97.2222222222222, 97.2222222222222]
