#!/usr/bin/env python3
"""Writes cases/lines/line_100km.yaml (alignment, vertical profile, irregularity sampling, speed
profile) and cases/lines/line_100km_sections.csv (structures) — the synthetic 100 km line of
issue 19. Deterministic (a fixed seed): running it again writes the same files.

What is realistic about it (Chinese 350 km/h ballastless lines; numbers [recall] unless said):
- Structures: viaducts of simply supported 32 m box girders (the standard span of Chinese HSR;
  cases/library/bridge_cn_32m_box_girder.yaml), embankments and cuttings between them, tunnels.
  Share by length (as written: 63.5 km viaduct, 17.2 km tunnel, 19.3 km embankment) between a
  plain line (Beijing-Shanghai: ~86 % bridges) and a hilly one (Wuhan-Guangzhou: ~ 40 % bridges,
  ~ 20 % tunnels). Viaducts of 40-400 spans (1.3-12.8 km), tunnels of 0.5-4 km, earthworks of 0.3-1.5 km.
- Plan: straights of 2-6 km and curves of R = 7000-12000 m (TB 10621-2014 for 350 km/h: 7000 m
  minimum, 8000-10000 m recommended) with cant 11.8 V^2 / R less a 30-40 mm deficiency
  (V = 350 km/h), capped at 175 mm; clothoid transitions of length cant * V / (28 mm/s) (the cant
  rate limit) rounded up to 10 m. Curve hands alternate.
- Vertical: gradients within +-12 per mille (the design maximum is 20 per mille), points of
  vertical intersection 3-8 km apart, vertical curves of 25 000 m.
- Irregularity: TB/T 3352-2014 ballastless spectrum everywhere (one field, seed 2026); every
  tunnel has its own field (own seed, 0.8 x the amplitudes [chosen]: slab track on a tunnel's
  rigid invert is usually laid more precisely); the fields joined by 20 m blends.
- Adhesion: the 300 m after each tunnel portal at friction_scale 0.8 [chosen] (wet rail at
  portals); recorded per km only (the Polach creep laws take their own friction).
- Speed: 350 km/h over the whole line (one prescribed speed: the multibody train runs at it).
"""
import math
import os
import random

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "cases", "lines")
LENGTH = 100_000.0
V = 350 / 3.6

rng = random.Random(19)

# --- structures -----------------------------------------------------------------------------
sections = []  # (from, to, structure, spans, own_seed, friction)
s = 0.0
kinds = ["embankment", "viaduct", "embankment", "tunnel"]
k = 0
tunnel_seed = 100
while s < LENGTH:
    kind = kinds[k % len(kinds)]
    if k % 8 == 5:
        kind = "viaduct"  # every other tunnel slot is a viaduct: tunnels ~15 %
    k += 1
    if kind == "embankment":
        length = 10.0 * rng.randint(30, 150)
    elif kind == "viaduct":
        n = rng.randint(40, 400)
        length = 32.0 * n
    else:
        length = 100.0 * rng.randint(5, 40)
    if s + length > LENGTH - 300.0:
        length = LENGTH - s
        kind = "embankment"
    sections.append([s, s + length, kind])
    s += length

rows = []
after_tunnel = False
for a, b, kind in sections:
    friction = ""
    if after_tunnel and kind == "embankment" and b - a > 300.0:
        # The wet 300 m beyond the portal: its own section.
        rows.append((a, a + 300.0, kind, "", "", "", "", "", "0.8"))
        a += 300.0
    if kind == "viaduct":
        n = int(round((b - a) / 32.0))
        rows.append((a, b, kind, f"{n}*32", "../library/bridge_cn_32m_box_girder.yaml", "", "", "", ""))
    elif kind == "tunnel":
        tunnel_seed += 1
        rows.append((a, b, kind, "", "", "chinese_hsr", str(tunnel_seed), "0.8", ""))
    else:
        rows.append((a, b, kind, "", "", "", "", "", friction))
    after_tunnel = kind == "tunnel"

with open(os.path.join(OUT, "line_100km_sections.csv"), "w") as f:
    f.write("# The structures of the synthetic 100 km line (scripts/make_line_100km.py writes this file; see its docstring).\n")
    f.write("from, to, structure, spans, girder, spectrum, seed, scale, friction_scale\n")
    for r in rows:
        f.write(f"{r[0]:.1f}, {r[1]:.1f}, " + ", ".join(r[2:]) + "\n")

share = {}
for a, b, kind, *_ in rows:
    share[kind] = share.get(kind, 0.0) + (b - a)

# --- plan ------------------------------------------------------------------------------------
radii = [7000.0, 8000.0, 9000.0, 10000.0, 12000.0]
elements = []
s = 0.0
hand = 1
while True:
    straight = 100.0 * rng.randint(20, 60)
    R = rng.choice(radii)
    cant = min(0.175, 11.8 * 350.0 ** 2 / R / 1000.0 - rng.choice([0.030, 0.035, 0.040]))
    cant = round(cant * 200) / 200  # 5 mm steps
    transition = 10.0 * math.ceil(cant * 1000.0 * V / 28.0 / 10.0)
    arc = 100.0 * rng.randint(10, 30)
    if s + straight + 2 * transition + arc + 2000.0 > LENGTH:
        break
    elements.append(("straight", straight, 0.0, 0.0))
    elements.append(("transition", transition, 0.0, 0.0))
    elements.append(("curve", arc, hand * R, cant))
    elements.append(("transition", transition, 0.0, 0.0))
    s += straight + 2 * transition + arc
    hand = -hand
elements.append(("straight", LENGTH - s + 1000.0, 0.0, 0.0))  # beyond the end: room for the cars' frames

# --- vertical profile ------------------------------------------------------------------------
pvi = [(0.0, 200.0, 0.0)]
s, z = 0.0, 200.0
while True:
    step = 1000.0 * rng.randint(3, 8)
    if s + step > LENGTH - 3000.0:
        break
    grade = rng.choice([-12, -8, -5, -3, 0, 3, 5, 8, 12]) / 1000.0
    s += step
    z += grade * step
    pvi.append((s, round(z, 3), 25000.0))
last = pvi[-1]
pvi.append((LENGTH + 1000.0, last[1], 0.0))
pvi[-2] = (pvi[-2][0], pvi[-2][1], 25000.0)

with open(os.path.join(OUT, "line_100km.yaml"), "w") as f:
    f.write("# A synthetic but realistic 100 km high-speed line (issue 19), written by\n")
    f.write("# scripts/make_line_100km.py (its docstring says what is realistic and where the numbers come\n")
    f.write("# from). Include it as a case's line: `line: {include: ../lines/line_100km.yaml}`.\n")
    f.write(f"# Structures (line_100km_sections.csv): {len(rows)} sections; viaduct {share.get('viaduct', 0) / 1000:.1f} km,\n")
    f.write(f"# tunnel {share.get('tunnel', 0) / 1000:.1f} km, embankment {share.get('embankment', 0) / 1000:.1f} km.\n")
    f.write(f"# Plan: {sum(1 for e in elements if e[0] == 'curve')} curves of R = 7000-12000 m with cant and clothoids; vertical: {len(pvi)} points, +-12 per mille.\n")
    f.write("alignment:\n  rail_distance: 1.5\n  elements:\n")
    for t, L, R, c in elements:
        if t == "curve":
            f.write(f"    - {{type: curve, length: {L:.1f}, radius: {R:.1f}, cant: {c:.3f}}}\n")
        else:
            f.write(f"    - {{type: {t}, length: {L:.1f}}}\n")
    f.write("  vertical:\n")
    for c, z, r in pvi:
        f.write(f"    - {{chainage: {c:.1f}, elevation: {z:.3f}" + (f", radius: {r:.1f}" if r > 0 else "") + "}\n")
    f.write("irregularity:\n  spectrum: chinese_hsr\n  seed: 2026\n  wavelength_min: 1.0\n  wavelength_max: 120.0\n  spacing: 0.25\n")
    f.write("section_blend: 20.0\nsections_table: line_100km_sections.csv\n")
    f.write(f"speed_profile:\n  chainage: [0.0, {LENGTH:.1f}]\n  speed: [{V!r}, {V!r}]\n")
print("sections", len(rows), {k: round(v / 1000, 1) for k, v in share.items()}, "elements", len(elements), "pvi", len(pvi))
