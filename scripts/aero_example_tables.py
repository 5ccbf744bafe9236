#!/usr/bin/env python3
"""Writes the EXAMPLE aerodynamic coefficient tables cases/library/aero/<position>_<ground>.csv.

Example, not measured: no public CRH380A coefficient table exists (shared/reference/
aerodynamics.md §2). The shapes and magnitudes follow the sheet's plausibility table for a head
car on A0 = 10 m^2, d0 = 3 m, chosen once:
  C_Mx,lee(psi) = C30 * sin(psi) / sin(30 deg)     (Baker's form with n = 1; C30 = 2.5 for the
                                                    head car on ballast: the sheet's sine-law
                                                    CWC table is this table's rigid-car curve)
  C_Fy(psi)     = 0.9 * C_Mx,lee(psi)              (2.25 at 30 deg: "2-3 at 30 deg")
  C_Fz(psi)     = 1.5 * (sin(psi) / sin(30 deg))^1.5   (~quadratic at small psi... grows strongly; 1.5 at 30)
  C_Mx          = C_Mx,lee - (b0/d0) C_Fz, b0/d0 = 0.25
  C_Fx(psi)     = 0.20 + 0.10 sin(psi);  C_My = 0.3 sin(psi) (nose up);  C_Mz = 0.4 sin(psi) (nose to lee)
Positions: middle cars x 0.5 and tail car x 0.7 on the side force, lift and rolling moment (the
sheet: following cars markedly smaller, no reliable ratio); the tail car's yaw moment turns its
tail to lee (C_Mz negative). Ground configurations (factors on C_Fy, C_Fz, C_Mx,lee): flat 0.9,
ballast 1.0, embankment 1.2, viaduct 1.25; viaduct_barrier: side force and rolling moment x 0.45,
lift x 1.3 (aerodynamics.md §8: porous barriers cut the side force and increase the lift).
"""
import math
from pathlib import Path

POS = {"head": (1.0, 1.0), "middle": (0.5, 0.5), "tail": (0.7, -0.6)}
GROUND = {"flat": (0.9, 0.9), "ballast": (1.0, 1.0), "embankment": (1.2, 1.2), "viaduct": (1.25, 1.25), "viaduct_barrier": (0.45, 1.3)}
out = Path(__file__).resolve().parent.parent / "cases" / "library" / "aero"
out.mkdir(parents=True, exist_ok=True)
for pos, (pf, yaw) in POS.items():
    for ground, (side, lift) in GROUND.items():
        lines = [
            "# hstsim aerodynamic coefficients",
            f"# position: {pos}",
            f"# ground: {ground}",
            "# A0: 10",
            "# d0: 3",
            "# reference_point: track centre line, top of rail, car middle",
            "# convention: lee",
            "# source: example, not measured (scripts/aero_example_tables.py: shapes and magnitudes from the plausibility table of shared/reference/aerodynamics.md section 2; not a test oracle of any real train)",
            "psi_deg, CFx, CFy, CFz, CMx, CMy, CMz",
        ]
        for d in range(0, 91):
            s = math.sin(math.radians(d))
            cmx_lee = pf * side * 2.5 * s / 0.5
            cfy = 0.9 * cmx_lee
            cfz = pf * lift * 1.5 * (s / 0.5) ** 1.5
            cmx = cmx_lee - 0.25 * cfz
            lines.append(f"{d}, {0.20 + 0.10 * s:.6f}, {cfy:.6f}, {cfz:.6f}, {cmx:.6f}, {0.3 * s:.6f}, {yaw * 0.4 * s:.6f}")
        (out / f"{pos}_{ground}.csv").write_text("\n".join(lines) + "\n")
