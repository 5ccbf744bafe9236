# A synthetic but realistic 100 km high-speed line (issue 19), written by
# scripts/make_line_100km.py (its docstring says what is realistic and where the numbers come
# from). Include it as a case's line: `line: {include: ../lines/line_100km.yaml}`.
# Structures (line_100km_sections.csv): 44 sections; viaduct 63.5 km,
# tunnel 17.2 km, embankment 19.3 km.
# Plan: 15 curves of R = 7000-12000 m with cant and clothoids; vertical: 20 points, +-12 per mille.
alignment:
  rail_distance: 1.5
  elements:
    - {type: straight, length: 2400.0}
    - {type: transition, length: 600.0}
    - {type: curve, length: 1000.0, radius: 7000.0, cant: 0.170}
    - {type: transition, length: 600.0}
    - {type: straight, length: 2600.0}
    - {type: transition, length: 280.0}
    - {type: curve, length: 2300.0, radius: -12000.0, cant: 0.080}
    - {type: transition, length: 280.0}
    - {type: straight, length: 4500.0}
    - {type: transition, length: 370.0}
    - {type: curve, length: 1900.0, radius: 10000.0, cant: 0.105}
    - {type: transition, length: 370.0}
    - {type: straight, length: 5600.0}
    - {type: transition, length: 320.0}
    - {type: curve, length: 3000.0, radius: -12000.0, cant: 0.090}
    - {type: transition, length: 320.0}
    - {type: straight, length: 4600.0}
    - {type: transition, length: 490.0}
    - {type: curve, length: 2800.0, radius: 8000.0, cant: 0.140}
    - {type: transition, length: 490.0}
    - {type: straight, length: 2600.0}
    - {type: transition, length: 510.0}
    - {type: curve, length: 1600.0, radius: -8000.0, cant: 0.145}
    - {type: transition, length: 510.0}
    - {type: straight, length: 2800.0}
    - {type: transition, length: 490.0}
    - {type: curve, length: 2500.0, radius: 8000.0, cant: 0.140}
    - {type: transition, length: 490.0}
    - {type: straight, length: 2600.0}
    - {type: transition, length: 280.0}
    - {type: curve, length: 2400.0, radius: -12000.0, cant: 0.080}
    - {type: transition, length: 280.0}
    - {type: straight, length: 2000.0}
    - {type: transition, length: 390.0}
    - {type: curve, length: 2900.0, radius: 10000.0, cant: 0.110}
    - {type: transition, length: 390.0}
    - {type: straight, length: 2700.0}
    - {type: transition, length: 300.0}
    - {type: curve, length: 2600.0, radius: -12000.0, cant: 0.085}
    - {type: transition, length: 300.0}
    - {type: straight, length: 5100.0}
    - {type: transition, length: 440.0}
    - {type: curve, length: 2700.0, radius: 9000.0, cant: 0.125}
    - {type: transition, length: 440.0}
    - {type: straight, length: 3100.0}
    - {type: transition, length: 610.0}
    - {type: curve, length: 1200.0, radius: -7000.0, cant: 0.175}
    - {type: transition, length: 610.0}
    - {type: straight, length: 2100.0}
    - {type: transition, length: 390.0}
    - {type: curve, length: 2400.0, radius: 10000.0, cant: 0.110}
    - {type: transition, length: 390.0}
    - {type: straight, length: 2700.0}
    - {type: transition, length: 460.0}
    - {type: curve, length: 2500.0, radius: -9000.0, cant: 0.130}
    - {type: transition, length: 460.0}
    - {type: straight, length: 3800.0}
    - {type: transition, length: 390.0}
    - {type: curve, length: 1900.0, radius: 10000.0, cant: 0.110}
    - {type: transition, length: 390.0}
    - {type: straight, length: 5460.0}
  vertical:
    - {chainage: 0.0, elevation: 200.000}
    - {chainage: 5000.0, elevation: 140.000, radius: 25000.0}
    - {chainage: 8000.0, elevation: 131.000, radius: 25000.0}
    - {chainage: 13000.0, elevation: 156.000, radius: 25000.0}
    - {chainage: 16000.0, elevation: 180.000, radius: 25000.0}
    - {chainage: 19000.0, elevation: 204.000, radius: 25000.0}
    - {chainage: 26000.0, elevation: 260.000, radius: 25000.0}
    - {chainage: 34000.0, elevation: 164.000, radius: 25000.0}
    - {chainage: 38000.0, elevation: 184.000, radius: 25000.0}
    - {chainage: 46000.0, elevation: 184.000, radius: 25000.0}
    - {chainage: 49000.0, elevation: 160.000, radius: 25000.0}
    - {chainage: 53000.0, elevation: 140.000, radius: 25000.0}
    - {chainage: 59000.0, elevation: 140.000, radius: 25000.0}
    - {chainage: 65000.0, elevation: 92.000, radius: 25000.0}
    - {chainage: 69000.0, elevation: 124.000, radius: 25000.0}
    - {chainage: 77000.0, elevation: 60.000, radius: 25000.0}
    - {chainage: 83000.0, elevation: 30.000, radius: 25000.0}
    - {chainage: 86000.0, elevation: 45.000, radius: 25000.0}
    - {chainage: 93000.0, elevation: 45.000, radius: 25000.0}
    - {chainage: 101000.0, elevation: 45.000}
irregularity:
  spectrum: chinese_hsr
  seed: 2026
  wavelength_min: 1.0
  wavelength_max: 120.0
  spacing: 0.25
section_blend: 20.0
sections_table: line_100km_sections.csv
speed_profile:
  chainage: [0.0, 100000.0]
  speed: [97.22222222222221, 97.22222222222221]
