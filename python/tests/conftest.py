"""Runs small cases with the hstsim executable once per session: $HSTSIM_BIN, else
build/bin/hstsim of this repository. The package is imported from python/ (no pip install)."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

PYTHON_DIR = Path(__file__).resolve().parents[1]
REPO = PYTHON_DIR.parent
sys.path.insert(0, str(PYTHON_DIR))


def _binary() -> Path:
    if os.environ.get("HSTSIM_BIN"):
        b = Path(os.environ["HSTSIM_BIN"])
        if not b.is_file():
            pytest.fail(f"HSTSIM_BIN={b}: no such file")
        return b
    b = REPO / "build" / "bin" / "hstsim"
    if not b.is_file():
        pytest.skip(f"{b} not built (build it, or set HSTSIM_BIN)")
    return b


@pytest.fixture(scope="session")
def hstsim_bin() -> Path:
    return _binary()


# name: (case file, --set overrides). Short runs: each takes well under 3 s on one thread.
CASES = {
    "quickstart": ("cases/quickstart.yaml", ["simulation.duration=0.2"]),
    "vehicle": ("cases/vehicle_crh380a_350kmh.yaml",
                ["simulation.duration=0.4", "running_evaluation.skip=0.05"]),
    "train_track_bridge": ("cases/train_track_bridge/crh380a_8car_viaduct_350kmh.yaml",
                           # 0.1 s: with 0.05 s the report's EN 14363 stability rms finds no
                           # PSD line in 1-12 Hz and is left out (the car's "stability_error").
                           ["simulation.duration=0.1", "running_evaluation.skip=0"]),
    "pantograph": ("cases/en50318_2002/300kmh.yaml",
                   ["simulation.duration=0.5", "current_collection.window=[5,35]"]),
    # The 8-car EMU on the short test line (sections, per-km statistics), 3 s, full series.
    "line": ("cases/lines/crh380a_8car_short_line.yaml", ["simulation.duration=3.0", "output.series_range=[]"]),
    # ParaView snapshots of the car (carbody box, wheelsets) every 50 ms.
    "vehicle_fields": ("cases/vehicle_crh380a_350kmh.yaml",
                       ["simulation.duration=0.3", "running_evaluation.skip=0.05", "output.fields.start=0",
                        "output.fields.end=0.3", "output.fields.interval=0.05"]),
    # ParaView snapshots of the catenary every 50 ms over the whole run.
    "fields": ("cases/en50318_2002/300kmh.yaml",
               ["simulation.duration=0.3", "current_collection.window=[5,35]", "output.fields.start=0",
                "output.fields.end=0.3", "output.fields.interval=0.05"]),
}


@pytest.fixture(scope="session")
def run_dirs(tmp_path_factory):
    """Runs a case on first use; returns its folder."""
    done = {}
    root = tmp_path_factory.mktemp("runs")

    def get(name):
        if name not in done:
            case, sets = CASES[name]
            out = root / name
            cmd = [str(_binary()), "run", str(REPO / case), "-o", str(out), "--threads", "1", "--overwrite"]
            for s in sets:
                cmd += ["--set", s]
            p = subprocess.run(cmd, capture_output=True, text=True)
            assert p.returncode == 0, f"{' '.join(cmd)}: exit {p.returncode}\n{p.stderr}"
            done[name] = out
        return done[name]

    return get


@pytest.fixture(params=sorted(CASES))
def any_run(request, run_dirs, hstsim_bin):
    import hstsim

    return hstsim.open_run(run_dirs(request.param), binary=hstsim_bin)
