"""python3 -m hstsim.plot RUN [--what NAME ...] [-o DIR]: the standard figures of a run as PNG."""

from __future__ import annotations

import argparse
import sys

from .run import open_run


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python3 -m hstsim.plot", description=__doc__)
    ap.add_argument("run", help="run folder (or its results.h5), a sweep's output folder, or a `hstsim cwc` folder")
    ap.add_argument("--what", nargs="+", default=["all"],
                    help="contact_force running_safety bridge track (default: all the run has)")
    ap.add_argument("-o", "--output", default=None, help="folder for the PNGs (default RUN/figures)")
    ap.add_argument("--binary", default=None, help="hstsim executable for the report (default: $HSTSIM_BIN, build/bin/hstsim, PATH)")
    a = ap.parse_args(argv)
    import matplotlib

    matplotlib.use("Agg")  # files only, no display
    from . import figures

    try:
        from .sweep import is_sweep, open_sweep

        if figures.is_cwc(a.run):  # a `hstsim cwc` folder: the characteristic wind curve
            paths = figures.cwc(a.run, a.output)
        elif is_sweep(a.run):  # a sweep's output folder: its summary figure
            paths = figures.sweep_summary(open_sweep(a.run, binary=a.binary), a.output)
        else:
            run = open_run(a.run, binary=a.binary)
            paths = figures.draw(run, a.what, a.output)
    except (FileNotFoundError, ValueError, KeyError) as e:
        print(f"hstsim.plot: {e}", file=sys.stderr)
        return 1
    if not paths:
        print(f"hstsim.plot: {a.run}: no series for any figure", file=sys.stderr)
    for p in paths:
        print(p)
    return 0


if __name__ == "__main__":
    sys.exit(main())
