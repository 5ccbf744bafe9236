#!/usr/bin/env python3
"""Maxima over t in [0.5, 1.0] s of each time series of the window-study variants, relative to
the reference (the first name). Car series: the largest over the eight cars.
   window_length_study.py OUT_DIR REF VARIANT..."""
import os
import sys

import h5py
import numpy as np

T0, T1 = 0.5, 1.0
SKIP = ('window_start', 'span_window', 'chainage', 'speed', 'static_wheel_load', 'derailment_limits', 'body_displacement')


def maxima(path):
    with h5py.File(path, 'r') as f:
        t = f['time'][:, 0]
        sel = (t >= T0 - 1e-9) & (t <= T1 + 1e-9)
        out = {}

        def visit(name, obj):
            if isinstance(obj, h5py.Dataset) and obj.ndim == 2 and obj.shape[0] == len(t) and name != 'time' and not name.endswith(SKIP):
                key = 'cars/' + name.split('/', 2)[2] if name.startswith('multibody_train/car_') else name
                out[key] = max(out.get(key, 0.0), float(np.max(np.abs(obj[()][sel]))))
        f.visititems(visit)
    return out


def main():
    root, ref_name, names = sys.argv[1], sys.argv[2], sys.argv[3:]
    ref = maxima(os.path.join(root, ref_name, 'results.h5'))
    runs = {n: maxima(os.path.join(root, n, 'results.h5')) for n in names}
    print(f"{'quantity (max, t in [0.5, 1] s)':52s}" + ''.join(f'{n:>9s}' for n in names) + f'   {ref_name}')
    for key in sorted(ref):
        if ref[key] == 0:
            continue
        cells = ''.join(f'{100 * (runs[n][key] / ref[key] - 1):+8.2f}%' if key in runs[n] else f'{"-":>9s}' for n in names)
        print(f'{key:52s}{cells}   {ref[key]:.4g}')


if __name__ == '__main__':
    main()
