#!/usr/bin/env python3
"""Writes cases/lines/measured_irregularity_1650_1910.txt: a SYNTHETIC "measured" irregularity
(it was never measured) in the format of io/irregularity_reader.hpp, for the short line's
embankment between the viaduct and the tunnel (1660 .. 1900 m) and 10 m either side.

Each rail's vertical profile and alignment is a sum of 40 harmonics between 2 and 100 m
wavelength with amplitudes from the TB/T 3352-2014 ballastless spectrum (the same PSD the
generated sections use: sqrt(2 S(f) df) on a log-spaced set of lines, df their spacing), random
phases from a fixed seed, left and right rails partly correlated (a common part and 30 % own) as
measured rails are; plus one local defect a recording car would show: a dipped weld at 1780 m,
0.3 mm deep over 1.2 m (cosine), on both rails. 0.25 m spacing (a track-recording car's), mm.
"""
import math
import random

# TB/T 3352-2014 (subsystems/line/track_irregularity.cpp): S = A / f^n in mm^2/(1/m).
VERTICAL = ([0.005, 0.0187, 0.0474, 0.1533, 0.5], [1.0544e-5, 3.5588e-3, 1.9784e-2, 3.9488e-4], [3.3891, 1.9271, 1.3643, 3.4516])
ALIGNMENT = ([0.005, 0.0450, 0.1234, 0.5], [3.9513e-3, 1.1047e-2, 7.5633e-4], [1.8670, 1.5354, 2.8171])


def psd(table, f):
    breaks, a, n = table
    i = 0
    while i + 2 < len(breaks) and f > breaks[i + 1]:
        i += 1
    return a[i] / f ** n[i]


def harmonics(table, rng, count=40, lam_min=2.0, lam_max=100.0):
    f_lo, f_hi = 1.0 / lam_max, 1.0 / lam_min
    out = []
    for k in range(count):
        f = f_lo * (f_hi / f_lo) ** ((k + 0.5) / count)
        df = f * math.log(f_hi / f_lo) / count
        out.append((f, math.sqrt(2.0 * psd(table, f) * df), rng.uniform(0.0, 2.0 * math.pi)))
    return out


def value(h, s):
    return sum(a * math.cos(2.0 * math.pi * f * s + p) for f, a, p in h)


def main():
    rng = random.Random(20261224)
    common_v, common_a = harmonics(VERTICAL, rng), harmonics(ALIGNMENT, rng)
    own = [harmonics(VERTICAL, rng), harmonics(VERTICAL, rng), harmonics(ALIGNMENT, rng), harmonics(ALIGNMENT, rng)]
    start, end, h = 1650.0, 1910.0, 0.25
    weld, width, depth = 1780.0, 1.2, 0.3
    lines = ["# SYNTHETIC measured track irregularity (never measured): scripts/make_measured_irregularity.py",
             "# TB/T 3352-2014 harmonics 2-100 m, rails 70 % common / 30 % own, a 0.3 mm dipped weld at 1780 m",
             "# unit: mm",
             "# s z_left z_right y_left y_right"]
    n = int(round((end - start) / h))
    for j in range(n + 1):
        s = start + h * j
        dip = -depth * 0.5 * (1.0 + math.cos(2.0 * math.pi * (s - weld) / width)) if abs(s - weld) < 0.5 * width else 0.0
        zc, yc = value(common_v, s), value(common_a, s)
        zl = 0.7 * zc + 0.3 * value(own[0], s) + dip
        zr = 0.7 * zc + 0.3 * value(own[1], s) + dip
        yl = 0.7 * yc + 0.3 * value(own[2], s)
        yr = 0.7 * yc + 0.3 * value(own[3], s)
        lines.append(f"{s:.2f} {zl:.4f} {zr:.4f} {yl:.4f} {yr:.4f}")
    with open("cases/lines/measured_irregularity_1650_1910.txt", "w") as out:
        out.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
