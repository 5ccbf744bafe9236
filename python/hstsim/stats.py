"""Statistics computed from the series with the definitions of `hstsim report`
(app/report.cpp; docs/report.md). Only those that need no filter are here — maxima, minima and
counts, which equal the C++ report's values exactly; the filtered ones (deck acceleration at
30 Hz, Y/Q, ΔQ/Q, the contact-force statistics) are taken from Run.report()."""

from __future__ import annotations

import re

import numpy as np
import pandas as pd


def _max_abs(a) -> float:
    a = np.asarray(a, dtype=float)
    return float(np.max(np.abs(a))) if a.size else 0.0


def bridge_spans(run) -> pd.DataFrame:
    """Per span (index 1..n): max_deflection_m (downward), max_uplift_m, max_acceleration_m_s2
    (unfiltered), as the report's bridge.spans[]."""
    u = run.array("bridge/midspan_displacement")
    a = run.array("bridge/midspan_acceleration")
    rows = []
    for s in range(u.shape[1]):
        us, as_ = u[:, s], a[:, s]
        rows.append({
            "span": s + 1,
            "max_deflection_m": max(0.0, float(-us.min())) if us.size else 0.0,
            "max_uplift_m": max(0.0, float(us.max())) if us.size else 0.0,
            "max_acceleration_m_s2": _max_abs(as_),
        })
    return pd.DataFrame(rows).set_index("span")


def bridge_maxima(run) -> dict:
    """The report's bridge maxima that need no filter."""
    spans = bridge_spans(run)
    b = {"max_deflection_m": float(max(0.0, spans["max_deflection_m"].max())),
         "max_acceleration_m_s2": float(max(0.0, spans["max_acceleration_m_s2"].max()))}
    if run.has("bridge/bearing_force"):
        b["max_bearing_force_N"] = _max_abs(run.array("bridge/bearing_force"))
    if run.has("bridge/midspan_lateral_displacement"):
        b["max_lateral_displacement_m"] = _max_abs(run.array("bridge/midspan_lateral_displacement"))
    return b


def track_maxima(run) -> dict:
    """The report's `track` section (all of it: maxima and minima of the series)."""
    mn = lambda s: float(run.array(s).min())
    mx = lambda s: float(run.array(s).max())
    rail = {"max_deflection_at_supports_m": -min(0.0, mn("rail/support_vertical_displacement_min")),
            "max_fastener_force_N": max(0.0, mx("rail/fastener_vertical_force_max")),
            "max_lateral_displacement_m": _max_abs(run.array("rail/rail_lateral_displacement"))}
    if run.has("sprung_masses/rail_under_wheel_extrema"):
        rail["max_deflection_under_wheels_m"] = -min(0.0, float(run.array("sprung_masses/rail_under_wheel_extrema")[:, 0].min()))
    t = {"rail": rail,
         "slab": {"max_seat_deflection_m": -min(0.0, mn("track_structure/seat_vertical_displacement_min"))},
         "mortar": {"max_pressure_Pa": mx("track_structure/mortar_pressure_max"),
                    "max_vertical_force_N": mx("track_structure/mortar_vertical_force")}}
    f = {"max_vertical_reaction_N": mx("track_structure/foundation_vertical_reaction")}
    if run.has("track_structure/midspan_displacement"):
        u = run.array("track_structure/midspan_displacement")
        f["max_midspan_deflection_m"] = -min(0.0, float(u.min()))
        f["max_midspan_uplift_m"] = max(0.0, float(u.max()))
        if run.has("track_structure/midspan_lateral_displacement"):
            f["max_midspan_lateral_displacement_m"] = _max_abs(run.array("track_structure/midspan_lateral_displacement"))
        t["bridge"] = f
    else:
        t["embankment"] = f
    if run.has("sprung_masses/contact_force_extrema"):
        c = run.array("sprung_masses/contact_force_extrema")
        t["wheels"] = {"min_contact_force_N": float(c[:, 0].min()), "max_contact_force_N": float(c[:, 1].max())}
    return t


def evaluation_start(run) -> int:
    """First row of the running evaluation (after running_evaluation.skip)."""
    skip = float(run.case.get("running_evaluation", {}).get("skip", 0.5))
    t = run.time
    return int(np.searchsorted(t, t[0] + skip, side="left")) if len(t) else 0


def safety_limits(run, car: str) -> dict:
    """flange_height and lateral_range (m) of a car from its derailment_limits series (0: none)."""
    if not run.has(car + "/derailment_limits"):
        return {"lateral_range": 0.0, "flange_height": 0.0}
    m = run.array(car + "/derailment_limits")
    fin = lambda v: float(v) if np.isfinite(v) else 0.0
    return {"lateral_range": fin(m[0, 0]), "flange_height": fin(m[0, 1])}


def geometric_indices(run, car: str) -> dict:
    """The unfiltered running-safety indices of a car — wheel_lift, flange_climb,
    lateral_displacement — as the report's cars[].running_safety.indices: value, where,
    time_s, chainage_m, limit (the flange height / the contact table's range)."""
    first = evaluation_start(run)
    t = run.time
    s = run.array(car + "/chainage")[:, 0]
    lim = safety_limits(run, car)
    out = {}
    for key, index, limit in (("wheel_lift", "wheel_lift", lim["flange_height"]),
                              ("flange_climb", "flange_climb", lim["flange_height"]),
                              ("wheelset_rail_lateral_displacement", "lateral_displacement", lim["lateral_range"])):
        name = car + "/" + key
        if not run.has(name):
            continue
        m = np.abs(run.array(name)[first:, :])
        if m.shape[0] == 0:
            continue
        best = None
        for k, col in enumerate(run.columns(name)):
            i = int(np.argmax(m[:, k]))
            if best is None or m[i, k] > best[0]:
                best = (float(m[i, k]), col, min(first + i, len(t) - 1))
        value, where, row = best
        e = {"value": value, "where": where, "time_s": float(t[row]), "chainage_m": float(s[row])}
        if limit > 0:
            e.update(limit=limit, ratio=value / limit, ok=value <= limit)
        out[index] = e
    return out


def _x_of(column: str) -> float:
    m = re.search(r"_x_([-+0-9.eE]+)$", column)
    return float(m.group(1)) if m else float("nan")


def pantograph_window(run, pantograph: str, window: tuple[float, float]) -> dict:
    """The unfiltered figures of a pantograph over its evaluation window (report's
    pantographs[]: loss_of_contact_pct, max_uplift_at_support_mm, max_lateral_contact_offset_m),
    and the window's rows [first, last)."""
    x = run.array(pantograph + "/position")[:, 0]
    inside = np.nonzero((x >= window[0]) & (x <= window[1]))[0]
    if inside.size == 0:
        return {"first": 0, "last": 0}
    first, last = int(inside.min()), int(inside.max()) + 1
    total = run.array(pantograph + "/contact_force").sum(axis=1)
    out = {"first": first, "last": last,
           "loss_of_contact_pct": 100.0 * float(np.count_nonzero(total[first:last] <= 0.0)) / (last - first)}
    uplift = 0.0
    # The catenary's steady arms, or every tension section's (catenary_<k>/steady_arm_uplift).
    for arm in [n for n in run.names if n.startswith("catenary") and n.endswith("/steady_arm_uplift")]:
        u = run.array(arm)
        for c, col in enumerate(run.columns(arm)):
            xc = _x_of(col)
            if window[0] <= xc <= window[1]:
                uplift = max(uplift, float(u[:, c].max()))
    out["max_uplift_at_support_mm"] = 1e3 * uplift
    lateral = 0.0
    if run.has(pantograph + "/contact_lateral"):
        y = run.array(pantograph + "/contact_lateral")[first:last]
        if y.size:
            lateral = float(np.abs(y).max())
    out["max_lateral_contact_offset_m"] = lateral
    return out


STRUCTURES = {0: "embankment", 1: "viaduct", 2: "tunnel"}
# The limits the per-km maxima are read against (the report's line_statistics.limits):
# Y/Q <= 0.8 and dQ/Q <= 0.65 (shared/reference/vehicle_wheel_rail.md §7, [recall]).
LINE_LIMITS = {"yq_max": 0.8, "unloading_max": 0.65}


def line_statistics(run, kind: str = "per_km") -> pd.DataFrame:
    """The per-km (kind "per_km") or per-section ("per_section") maxima of the cars' running-safety
    indices that the run computed online (table statistics/<kind>, subsystems/line/
    line_statistics.hpp): one row per bin and car, every column of the table (km_from, km_to or
    section, from, to, structure, car, samples, yq_max, ..., carbody_vertical_acc_max) plus
    car_name (the car's series prefix). Units in .attrs["unit"]."""
    name = f"statistics/{kind}"
    if name not in run.tables:
        raise KeyError(f"{run.results}: no table {name!r} (a run with cars writes it when it ends)")
    a = run.array(name)
    df = pd.DataFrame(a, columns=run.columns(name))
    df["car"] = df["car"].astype(int)
    cars = run.cars()
    df["car_name"] = [cars[c] if c < len(cars) else str(c) for c in df["car"]]
    if "structure" in df:
        df["structure"] = df["structure"].astype(int).map(STRUCTURES)
    df.attrs.update(dataset=name, unit=run.unit(name), description=run.description(name))
    return df


def split_statistics(folder) -> pd.DataFrame:
    """A split study's joined per-km table (FOLDER/line_statistics.csv, `hstsim sweep` with
    study.split): the per_km columns and the piece each km was taken from."""
    from pathlib import Path

    df = pd.read_csv(Path(folder) / "line_statistics.csv", skipinitialspace=True)
    df["car"] = df["car"].astype(int)
    df["piece"] = df["piece"].astype(int)
    return df


# The structures' tables (subsystems/line/section_statistics.hpp) and their columns' units.
STRUCTURE_TABLES = ("per_span", "contact_per_tension_section", "contact_per_km", "contact_per_section")
_STRUCTURE_UNITS = {
    "span": "-", "tension_section": "-", "km": "km", "section": "-", "pantograph": "-", "samples": "-",
    "from": "m", "to": "m", "deflection_max": "m", "deflection_time": "s", "uplift_max": "m", "lateral_max": "m",
    "acc_max": "m/s^2", "acc_time": "s", "acc_filtered_max": "m/s^2", "acc_filtered_time": "s", "lateral_acc_max": "m/s^2", "bearing_force_max": "N",
    "mean": "N", "std": "N", "stat_max": "N", "stat_min": "N", "max": "N", "min": "N", "loss_of_contact_pct": "%",
}
# EN 1990 A2.4.4.2.1 deck vertical acceleration (<= 30 Hz) limits [recall, coupled_system.md §5]:
# the report's structure_statistics.deck_limits.
DECK_ACCELERATION_LIMIT = 5.0  # m/s^2, direct fastened (slab) track
DECK_ACCELERATION_LIMIT_BALLASTED = 3.5  # m/s^2


def en50367_mean_limit(speed_m_s: float) -> float:
    """EN 50367 (AC lines) mean contact force limit, N: 0.00097 v^2 + 70 with v in km/h."""
    return 0.00097 * (3.6 * speed_m_s) ** 2 + 70.0


def structure_statistics(run, kind: str = "contact_per_tension_section") -> pd.DataFrame:
    """A table of the structures' statistics the run computed online: "per_span" (deck maxima at
    each span's midspan), "contact_per_tension_section", "contact_per_km" or "contact_per_section"
    (the pantographs' low-passed contact force: samples, mean, std, stat_max/min = mean +/- 3 std,
    max, min, loss_of_contact_pct). Every column of statistics/<kind>; a contact table adds
    pantograph_name. Units per column in .attrs["units"] (SI), the table's in .attrs["unit"]."""
    if kind not in STRUCTURE_TABLES:
        raise KeyError(f"{kind!r}: not one of {STRUCTURE_TABLES}")
    name = f"statistics/{kind}"
    if name not in run.tables:
        raise KeyError(f"{run.results}: no table {name!r} (a run with a catenary or a viaduct writes it when it ends)")
    df = pd.DataFrame(run.array(name), columns=run.columns(name))
    for c in ("span", "tension_section", "section", "pantograph", "samples"):
        if c in df:
            df[c] = df[c].astype(int)
    if "pantograph" in df:
        # The table's description names them in the case's order: "Pantographs: 0 = a, 1 = b".
        desc = run.description(name)
        listed = desc.split("Pantographs: ", 1)[1] if "Pantographs: " in desc else ""
        pans = dict(item.split(" = ", 1) for item in listed.split(", ") if " = " in item)
        df["pantograph_name"] = [pans.get(str(p), str(p)) for p in df["pantograph"]]
    df.attrs.update(dataset=name, unit=run.unit(name), description=run.description(name),
                    units={c: _STRUCTURE_UNITS.get(c, "-") for c in df.columns})
    return df
