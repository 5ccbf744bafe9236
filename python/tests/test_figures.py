"""The figures are drawn from small runs: python3 -m hstsim.plot writes non-empty PNGs."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

import hstsim
from hstsim import figures

PYTHON_DIR = Path(__file__).resolve().parents[1]

EXPECTED = {
    "quickstart": ["bridge", "structure_statistics"],
    "vehicle": ["running_safety", "irregularity", "line_statistics"],
    "train_track_bridge": ["running_safety", "bridge", "track", "irregularity", "line_statistics", "structure_statistics"],
    "pantograph": ["contact_force", "structure_statistics"],
}


def plot(folder, out, hstsim_bin, *args):
    env = dict(os.environ, PYTHONPATH=str(PYTHON_DIR), HSTSIM_BIN=str(hstsim_bin), MPLBACKEND="Agg")
    return subprocess.run([sys.executable, "-m", "hstsim.plot", str(folder), "-o", str(out), *args],
                          capture_output=True, text=True, env=env)


def is_png(p: Path) -> bool:
    return p.is_file() and p.stat().st_size > 1000 and p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_plot_cli_writes_the_available_figures(run_dirs, hstsim_bin, tmp_path, name):
    folder = run_dirs(name)
    run = hstsim.open_run(folder, binary=hstsim_bin)
    assert figures.available(run) == EXPECTED[name]
    p = plot(folder, tmp_path, hstsim_bin)
    assert p.returncode == 0, p.stderr
    written = [Path(line) for line in p.stdout.split()]
    expected = []
    for w in EXPECTED[name]:
        if w == "running_safety":
            expected += [f"running_safety_{c.replace('/', '_')}.png" for c in run.cars()]
        elif w == "structure_statistics":  # one figure per table the run has
            expected += [f for t, f in (("statistics/per_span", "deck_per_span.png"),
                                        ("statistics/contact_per_tension_section", "contact_per_tension_section.png"))
                         if t in run.tables]
        else:
            expected.append(f"{w}.png")
    assert sorted(x.name for x in written) == sorted(expected)
    assert sorted(x.name for x in tmp_path.iterdir()) == sorted(expected)
    for x in written:
        assert is_png(x), x


def test_plot_cli_what_and_errors(run_dirs, hstsim_bin, tmp_path):
    folder = run_dirs("train_track_bridge")
    p = plot(folder, tmp_path / "a", hstsim_bin, "--what", "track", "bridge")
    assert p.returncode == 0, p.stderr
    assert sorted(x.name for x in (tmp_path / "a").iterdir()) == ["bridge.png", "track.png"]
    p = plot(run_dirs("quickstart"), tmp_path / "b", hstsim_bin, "--what", "contact_force")
    assert p.returncode == 1 and "no series for ['contact_force']" in p.stderr
    p = plot(folder, tmp_path / "c", hstsim_bin, "--what", "wind")
    assert p.returncode == 1 and "unknown figure" in p.stderr
    p = plot(tmp_path / "nothing", tmp_path / "d", hstsim_bin)
    assert p.returncode == 1 and "no such results file" in p.stderr


def test_draw_default_folder(run_dirs, hstsim_bin):
    run = hstsim.open_run(run_dirs("quickstart"), binary=hstsim_bin)
    paths = figures.draw(run)
    assert paths == [run.folder / "figures" / "bridge.png", run.folder / "figures" / "deck_per_span.png"]
    assert all(is_png(p) for p in paths)
