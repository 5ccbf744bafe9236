#!/usr/bin/python3
"""Contact force through an overlap of two tension sections (cases/catenary_overlap).

Usage: scripts/plot_overlap.py RUN_DIR [PNG]

Reads RUN_DIR/results.h5 of cases/catenary_overlap/overlap_300kmh.yaml and draws the total
contact force on the strip and the part each contact wire carries (catenary_<k>/contact_force)
against the pantograph's chainage, raw and low-passed at 20 Hz (4th-order Butterworth, zero
phase: the filter of `hstsim report`). Prints EN 50318-style statistics (Fm, sigma, Fm +/- 3 sigma,
actual max/min of the filtered force, loss of contact of the raw force, and the raw minimum)
over two spans before the overlap, the overlap, and two spans after it.
"""
import sys
from pathlib import Path

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from scipy.signal import butter, filtfilt

WINDOWS = {"before (120-240 m)": (120.0, 240.0), "overlap (240-420 m)": (240.0, 420.0), "after (420-540 m)": (420.0, 540.0)}


def dataset(f, name):
    return np.asarray(f[name])


def main():
    run = Path(sys.argv[1])
    png = Path(sys.argv[2]) if len(sys.argv) > 2 else Path(__file__).resolve().parents[1] / "docs/figures/catenary_overlap_300kmh.png"
    with h5py.File(run / "results.h5", "r") as f:
        def series(name):
            # Each series is a group with its time column and its data columns.
            g = f[name]
            return np.asarray(g["data"]) if isinstance(g, h5py.Group) else np.asarray(g)
        t = series("time") if "time" in f else None
        x = series("pantograph/position")[:, 0]
        total = series("pantograph/contact_force").sum(axis=1)
        wires = []
        k = 1
        while f"catenary_{k}/contact_force" in f:
            wires.append(series(f"catenary_{k}/contact_force")[:, 0])
            k += 1
    fs = 1.0 / np.median(np.diff(x)) * 300.0 / 3.6  # samples per second from the chainage step and the speed
    b, a = butter(4, 20.0, fs=fs)
    lp = filtfilt(b, a, total)
    lp_w = [filtfilt(b, a, w) for w in wires]

    print(f"{len(x)} samples, {fs:.1f} Hz, {len(wires)} contact wires")
    print(f"{'window':22s} {'Fm':>7s} {'sigma':>7s} {'Fm+3s':>7s} {'Fm-3s':>7s} {'max':>7s} {'min':>7s} {'raw min':>8s} {'loss %':>7s}")
    for name, (x0, x1) in WINDOWS.items():
        i = (x >= x0) & (x <= x1)
        s = lp[i]
        fm, sd = s.mean(), s.std()
        loss = 100.0 * np.count_nonzero(total[i] <= 0.0) / np.count_nonzero(i)
        print(f"{name:22s} {fm:7.1f} {sd:7.1f} {fm + 3 * sd:7.1f} {fm - 3 * sd:7.1f} {s.max():7.1f} {s.min():7.1f} {total[i].min():8.1f} {loss:7.2f}")
    both = (wires[0] > 0) & (wires[1] > 0) if len(wires) > 1 else np.zeros_like(x, bool)
    if both.any():
        print(f"both wires in contact: {x[both].min():.2f} - {x[both].max():.2f} m ({np.count_nonzero(both)} samples)")

    fig, ax = plt.subplots(2, 1, figsize=(10, 7))
    sel = (x >= 100.0) & (x <= 560.0)
    ax[0].plot(x[sel], total[sel], color="0.75", lw=0.6, label="total, raw")
    ax[0].plot(x[sel], lp[sel], color="k", lw=1.2, label="total, 20 Hz low-pass")
    for w, (r, l) in enumerate(zip(wires, lp_w)):
        ax[0].plot(x[sel], l[sel], lw=1.0, label=f"wire of section {w + 1}, 20 Hz")
    ax[0].set_ylabel("contact force (N)")
    ax[0].legend(loc="upper right", fontsize=8)
    ax[0].set_title("EN 50318:2002-like catenary, 3-span overlap 240-420 m, reference pantograph at 300 km/h")
    zoom = (x >= 300.0) & (x <= 360.0)
    ax[1].plot(x[zoom], total[zoom], color="k", lw=1.0, label="total, raw")
    for w, r in enumerate(wires):
        ax[1].plot(x[zoom], r[zoom], lw=1.0, label=f"wire of section {w + 1}, raw")
    ax[1].set_xlim(300.0, 360.0)
    ax[0].set_xlabel("pantograph chainage (m)")
    ax[1].set_xlabel("pantograph chainage (m)")
    ax[1].set_ylabel("contact force (N)")
    ax[1].set_title("central span of the overlap (300-360 m): the transfer")
    ax[1].legend(loc="upper right", fontsize=8)
    for a_ in ax:
        for xs in (240.0, 300.0, 360.0, 420.0):
            a_.axvline(xs, color="0.85", lw=0.8, zorder=0)
        a_.grid(alpha=0.3)
    fig.tight_layout()
    png.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png, dpi=110)
    print(f"wrote {png}")


if __name__ == "__main__":
    main()
