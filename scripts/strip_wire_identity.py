#!/usr/bin/env python3
"""Checks issue 15's earthquake identity on a whole-system run with masts: at each support the
pantograph passes, the contact wire's lateral position on the strip (pantograph/contact_lateral)
equals the wire's registered position there — the support's stagger plus the support point's
lateral motion (masts/support_lateral: the mast top, carried by the deck) — minus the strip
centre's lateral motion (pantograph/base_motion[:, 1]: the carbody at the mount, roll × height
included). The rest is the interpolation error (the output row nearest the support lies up to
half a row, ~50 mm, from it, where the wire runs at its stagger slope) and the steady arm's own
lateral compliance.

    /usr/bin/python3 scripts/strip_wire_identity.py RUN/results.h5 [STAGGER=0.3] [--bound-mm 5]
Stagger alternates +, −, … from the first support (catenary.stagger). Exit 1 if any support's
difference exceeds the bound.
"""
import argparse
import sys

import h5py
import numpy as np

p = argparse.ArgumentParser()
p.add_argument("results")
p.add_argument("stagger", nargs="?", type=float, default=0.3)
p.add_argument("--bound-mm", type=float, default=5.0)
a = p.parse_args()
f = h5py.File(a.results, "r")
t = f["time"][:].ravel()
x = f["pantograph/position"][:].ravel()
on_strip = f["pantograph/contact_lateral"][:].ravel()
strip = f["pantograph/base_motion"][:, 1]
support = f["masts/support_lateral"][:]
cols = [c.decode() if isinstance(c, bytes) else str(c) for c in f["masts/support_lateral"].attrs["columns"]]
chainages = [float(c.split("=")[1]) for c in cols]
worst = 0.0
for j, xj in enumerate(chainages):
    if not (x[0] <= xj <= x[-1]):
        continue
    k = int(np.argmin(np.abs(x - xj)))
    registered = (a.stagger if j % 2 == 0 else -a.stagger) + support[k, j]
    expected = registered - strip[k]
    d = on_strip[k] - expected
    worst = max(worst, abs(d))
    print(f"support {xj:7.1f} m, t = {t[k]:.3f} s (head at {x[k]:.3f} m): wire on strip {on_strip[k]:+.4f} m; "
          f"stagger + support motion {registered:+.4f} m - strip {strip[k]:+.4f} m = {expected:+.4f} m; difference {1e3 * d:+.2f} mm")
print(f"largest difference {1e3 * worst:.2f} mm (bound {a.bound_mm} mm)")
sys.exit(0 if worst <= a.bound_mm * 1e-3 else 1)
