"""A run folder: results.h5, case.effective.yaml and the C++ report (docs/report.md)."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
from pathlib import Path

import h5py
import numpy as np
import pandas as pd

# Root attributes that hold numbers (stored as doubles); the others are strings.
_STRING_ATTRS = (str, bytes)


def find_binary(binary: str | os.PathLike | None = None) -> Path:
    """The hstsim executable: `binary`, else $HSTSIM_BIN, else build/bin/hstsim of the
    repository this package sits in, else `hstsim` on PATH."""
    candidates = []
    if binary:
        candidates.append(Path(binary))
    if os.environ.get("HSTSIM_BIN"):
        candidates.append(Path(os.environ["HSTSIM_BIN"]))
    candidates.append(Path(__file__).resolve().parents[2] / "build" / "bin" / "hstsim")
    on_path = shutil.which("hstsim")
    if on_path:
        candidates.append(Path(on_path))
    for c in candidates:
        if c.is_file() and os.access(c, os.X_OK):
            return c
    raise FileNotFoundError(
        "hstsim executable not found (tried: " + ", ".join(str(c) for c in candidates)
        + "); set HSTSIM_BIN or pass binary=")


def _attr_value(v):
    if isinstance(v, bytes):
        return v.decode()
    if isinstance(v, np.ndarray):
        return [_attr_value(x) for x in v.tolist()]
    if isinstance(v, np.generic):
        return v.item()
    return v


def column_units(unit: str, columns: list[str]) -> dict[str, str]:
    """The unit of each column. A series of mixed units ("m, rad": body displacements) gives
    rad to the rotations (columns ending in roll, pitch, yaw) and m to the others."""
    parts = [p.strip() for p in unit.split(",")]
    if parts == ["m", "rad"]:
        return {c: ("rad" if re.search(r"(roll|pitch|yaw)$", c) else "m") for c in columns}
    return {c: unit for c in columns}


class Run:
    """One run folder (or a results.h5 file). Nothing is held open: every read opens the file."""

    def __init__(self, path: str | os.PathLike, binary: str | os.PathLike | None = None):
        p = Path(path)
        if p.is_dir():
            self.folder, self.results = p, p / "results.h5"
        else:
            self.folder, self.results = p.parent, p
        if not self.results.is_file():
            raise FileNotFoundError(f"{self.results}: no such results file")
        self._binary = binary
        self._report = None
        self._case = None
        with h5py.File(self.results, "r") as f:
            self.attrs = {k: _attr_value(v) for k, v in f.attrs.items()}
            names = []
            f.visititems(lambda n, o: names.append(n) if isinstance(o, h5py.Dataset) else None)
            self._meta = {}
            for n in names:
                d = f[n]
                cols = [str(c) for c in _attr_value(d.attrs.get("columns", []))]
                self._meta[n] = {
                    "unit": str(_attr_value(d.attrs.get("unit", ""))),
                    "description": str(_attr_value(d.attrs.get("description", ""))),
                    "columns": cols,
                    "shape": tuple(d.shape),
                    "kind": str(_attr_value(d.attrs.get("kind", "series"))),
                }
            self.time = f["time"][:, 0].copy() if "time" in f else np.zeros(0)

    # --- metadata -------------------------------------------------------------------------
    def __repr__(self):
        return f"Run({str(self.folder)!r}: {self.name}, {len(self.time)} rows)"

    @property
    def name(self) -> str:
        return self.attrs.get("case_name", "")

    @property
    def completed(self) -> bool:
        return self.attrs.get("completed", 0.0) == 1.0

    @property
    def names(self) -> list[str]:
        """Every time series (dataset path) in the file, sorted; tables are in Run.tables."""
        return sorted(n for n, m in self._meta.items() if m["kind"] != "table")

    @property
    def tables(self) -> list[str]:
        """The datasets that are not time series (attribute kind = "table"), e.g.
        line/irregularity (the irregularity the run used) and line/irregularity_spectrum."""
        return sorted(n for n, m in self._meta.items() if m["kind"] == "table")

    def has(self, name: str) -> bool:
        return name in self._meta

    def unit(self, name: str) -> str:
        return self._meta[name]["unit"]

    def description(self, name: str) -> str:
        return self._meta[name]["description"]

    def columns(self, name: str) -> list[str]:
        return list(self._meta[name]["columns"])

    def shape(self, name: str) -> tuple:
        return self._meta[name]["shape"]

    @property
    def case(self) -> dict:
        """The effective case (case.effective.yaml, else the results file's copy) as a dict."""
        if self._case is None:
            import yaml  # PyYAML (Debian: python3-yaml)

            f = self.folder / "case.effective.yaml"
            text = f.read_text() if f.is_file() else self.attrs.get("effective_case", "")
            self._case = yaml.safe_load(text) or {}
        return self._case

    # --- series ---------------------------------------------------------------------------
    def array(self, name: str) -> np.ndarray:
        """The raw rows x columns array of a series."""
        if name not in self._meta:
            raise KeyError(f"{self.results}: no series {name!r} (see Run.names)")
        with h5py.File(self.results, "r") as f:
            return f[name][...]

    def series(self, name: str) -> pd.DataFrame:
        """A series as a DataFrame: index the output time (s), one column per file column.
        df.attrs holds 'dataset', 'unit', 'description' and 'units' (per column)."""
        a = self.array(name)
        cols = self.columns(name)
        if len(cols) != a.shape[1]:
            cols = [f"c{i}" for i in range(a.shape[1])]
        if name.startswith("fields/") and cols and cols[0] == "t":
            # A series on its own instants (the snapshots fields/<mesh>/displacement_<b>): its
            # first column is the time.
            t, a, cols = a[:, 0], a[:, 1:], cols[1:]
        else:
            t = self.time[: a.shape[0]]
        df = pd.DataFrame(a, index=pd.Index(t, name="time"), columns=cols)
        m = self._meta[name]
        df.attrs.update(dataset=name, unit=m["unit"], description=m["description"],
                        units=column_units(m["unit"], cols), index_unit="s")
        return df

    __getitem__ = series

    def table(self, name: str) -> pd.DataFrame:
        """A table (Run.tables) as a DataFrame indexed by its first column (e.g. chainage)."""
        if name not in self.tables:
            raise KeyError(f"{self.results}: no table {name!r} (see Run.tables)")
        a = self.array(name)
        cols = self.columns(name)
        m = self._meta[name]
        df = pd.DataFrame(a[:, 1:], index=pd.Index(a[:, 0], name=cols[0]), columns=cols[1:])
        df.attrs.update(dataset=name, unit=m["unit"], description=m["description"])
        return df

    def groups(self) -> list[str]:
        """Top-level groups (bridge, rail, track_structure, vehicle, pantograph, ...)."""
        return sorted({n.split("/")[0] for n in self._meta if "/" in n})

    def cars(self) -> list[str]:
        """Every car's group ('vehicle/car_1', 'multibody_train/car_3', ...), in car order."""
        cars = [n.rsplit("/", 1)[0] for n in self._meta if n.endswith("/wheel_vertical_force")]

        def key(c):
            m = re.search(r"car_(\d+)$", c)
            return (c.rsplit("/", 1)[0], int(m.group(1)) if m else 0)

        return sorted(cars, key=key)

    def pantographs(self) -> list[str]:
        """The pantographs' groups (those with contact_force and position)."""
        return sorted(g for g in self.groups()
                      if self.has(g + "/contact_force") and self.has(g + "/position"))

    def spans(self) -> int:
        for s in ("bridge/midspan_displacement", "track_structure/midspan_displacement"):
            if self.has(s):
                return self.shape(s)[1]
        return 0

    # --- report ---------------------------------------------------------------------------
    def report(self, binary: str | os.PathLike | None = None) -> dict:
        """The report of `hstsim report RESULTS --json` as a dict (docs/report.md), cached."""
        if self._report is None:
            exe = find_binary(binary or self._binary)
            p = subprocess.run([str(exe), "report", str(self.results), "--json"],
                               capture_output=True, text=True)
            if p.returncode != 0:
                raise RuntimeError(f"{exe} report {self.results} --json: exit {p.returncode}: "
                                   + p.stderr.strip())
            self._report = json.loads(p.stdout)
        return self._report

    def run_info(self) -> dict:
        """The report's `run` section, read from the file's attributes (no executable needed)."""
        a = self.attrs
        wall = float(a.get("wall_time_s", 0.0))
        simulated = float(a.get("simulated_time_s", 0.0))
        t = self.time
        info = {
            "hstsim_version": a.get("hstsim_version", ""),
            "completed": self.completed,
            "start_time_s": float(t[0]) if len(t) else 0.0,
            "end_time_s": float(t[-1]) if len(t) else 0.0,
            "output_rows": int(len(t)),
            "wall_time_s": wall,
            "macro_steps": float(a.get("macro_steps", 0.0)),
            "integrator_steps": float(a.get("integrator_steps", 0.0)),
            "integration_time_s": float(a.get("integration_time_s", 0.0)),
            "output_time_s": float(a.get("output_time_s", 0.0)),
            "peak_memory_mib": float(a.get("peak_memory_mib", 0.0)),
            "real_time_factor": simulated / wall if wall > 0 else 0.0,
            "stopped_by": a.get("stopped_by", ""),
        }
        if "components" in a:
            info["time_by_component"] = {
                n: {"advance_s": float(a.get(f"time_advance_{n}_s", 0.0)),
                    "exchange_s": float(a.get(f"time_exchange_{n}_s", 0.0))}
                for n in a["components"].split(",") if n}
        return info


def open_run(path: str | os.PathLike, binary: str | os.PathLike | None = None) -> Run:
    """Open a run folder (or its results.h5). `binary`: the hstsim executable for report()."""
    return Run(path, binary)
