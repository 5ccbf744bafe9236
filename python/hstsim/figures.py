"""The standard figures of a run, each drawn only when the run has its series.

    contact_force    pantograph contact force vs head chainage with the report's EN 50317
                     statistics; sprung-mass wheel contact forces vs leading-axle chainage
    running_safety   per car: Y/Q, ΔQ/Q, H, wheel lift, flange climb, lateral displacement
                     vs the car's chainage, with the report's limits
    bridge           midspan deflection and acceleration per span, and the per-span maxima
    track            rail, slab, mortar and foundation responses
    irregularity     the track irregularity the run used: its four components along the line and
                     their Welch PSD against the spectrum it was generated from

    sweep_summary    (a sweep's folder) each summary column against the first varying case key,
                     one line per combination of the others

draw(run, what, outdir) writes PNGs and returns their paths. The figures need the report
(Run.report(), the hstsim executable) only for the statistics and limits; without it they are
drawn without them.
"""

from __future__ import annotations

import os
from pathlib import Path

import matplotlib

if os.environ.get("MPLBACKEND") is None:
    matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import stats  # noqa: E402

FIGURES = ("contact_force", "running_safety", "bridge", "track", "irregularity", "line_statistics", "structure_statistics")


def _report(run):
    try:
        return run.report()
    except (FileNotFoundError, RuntimeError):
        return None


def available(run) -> list[str]:
    """The figures this run has series for."""
    out = []
    if run.pantographs() or run.has("sprung_masses/contact_force"):
        out.append("contact_force")
    if run.cars():
        out.append("running_safety")
    if run.has("bridge/midspan_displacement") or run.has("track_structure/midspan_displacement"):
        out.append("bridge")
    if run.has("rail/fastener_vertical_force_max") or run.has("rail/rail_vertical_displacement"):
        out.append("track")
    if "line/irregularity" in run.tables:
        out.append("irregularity")
    if "statistics/per_km" in run.tables:
        out.append("line_statistics")
    if "statistics/per_span" in run.tables or "statistics/contact_per_tension_section" in run.tables:
        out.append("structure_statistics")
    return out


def _save(fig, path: Path) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _title(run, what):
    return f"{run.name}: {what}"


# --- contact force ----------------------------------------------------------------------
def contact_force(run, outdir: Path, report=None) -> list[Path]:
    report = report if report is not None else _report(run)
    panels = [("pantograph", p) for p in run.pantographs()]
    if run.has("sprung_masses/contact_force"):
        panels.append(("sprung_masses", "sprung_masses"))
    if not panels:
        return []
    fig, axes = plt.subplots(len(panels), 1, figsize=(10, 3.6 * len(panels)), squeeze=False)
    by_name = {p.get("name"): p for p in (report or {}).get("pantographs", [])}
    for ax, (kind, group) in zip(axes[:, 0], panels):
        if kind == "pantograph":
            f = run.series(group + "/contact_force")
            x = run.array(group + "/position")[:, 0]
            total = f.to_numpy().sum(axis=1)
            ax.plot(x, total, lw=0.7, color="C0", label="contact force (unfiltered, all strips)")
            p = by_name.get(group, {})
            if "window_m" in p:
                ax.axvspan(*p["window_m"], color="0.9", zorder=0, label="evaluation window")
            if "mean_N" in p:
                for key, style, label in (("mean_N", "-", "Fm"), ("stat_max_N", "--", "Fm ± 3σ"),
                                          ("stat_min_N", "--", None), ("en50367_mean_limit_N", ":", "EN 50367 limit of Fm")):
                    ax.axhline(p[key], ls=style, color="C3" if key != "en50367_mean_limit_N" else "k",
                               lw=1, label=label)
                ax.text(0.01, 0.97,
                        f"Fm {p['mean_N']:.1f} N, σ {p['std_N']:.1f} N (0–5 Hz {p['std_0_5Hz_N']:.1f}, 5–20 Hz {p['std_5_20Hz_N']:.1f})\n"
                        f"max {p['max_N']:.1f} N, min {p['min_N']:.1f} N, loss of contact {p['loss_of_contact_pct']:.2f} %",
                        transform=ax.transAxes, va="top", fontsize=8,
                        bbox=dict(facecolor="white", alpha=0.8, lw=0))
            elif "error" in p:
                ax.text(0.01, 0.97, "report: " + p["error"], transform=ax.transAxes, va="top", fontsize=8)
            ax.set_xlabel("head chainage [m]")
            ax.set_ylabel(f"force [{f.attrs['unit']}]")
            ax.set_title(f"{group}: contact force")
        else:
            f = run.series("sprung_masses/contact_force")
            x = run.array("sprung_masses/leading_axle_position")[:, 0] if run.has("sprung_masses/leading_axle_position") else f.index
            for c in f.columns:
                ax.plot(x, f[c], lw=0.5)
            ax.set_xlabel("leading axle chainage [m]")
            ax.set_ylabel(f"force [{f.attrs['unit']}]")
            w = (report or {}).get("track", {}).get("wheels")
            if w:
                ax.axhline(w["min_contact_force_N"], ls="--", color="k", lw=1)
                ax.axhline(w["max_contact_force_N"], ls="--", color="k", lw=1)
                ax.text(0.01, 0.97, f"min {w['min_contact_force_N']:.0f} N, max {w['max_contact_force_N']:.0f} N (all wheels)",
                        transform=ax.transAxes, va="top", fontsize=8)
            ax.set_title(f"wheel–rail contact force, {len(f.columns)} wheels")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="lower right")
    fig.suptitle(_title(run, "contact force"))
    fig.tight_layout()
    return [_save(fig, outdir / "contact_force.png")]


# --- running safety ---------------------------------------------------------------------
_SAFETY_PANELS = (
    # series, report index (limits), y label, scale
    ("derailment_coefficient", ("derailment_coefficient",), "Y/Q [-]", 1.0),
    ("wheel_unloading", ("wheel_unloading", "wheel_unloading_dynamic"), "ΔQ/Q [-]", 1.0),
    ("wheelset_lateral_force", ("wheelset_lateral_force", "guiding_force_sum_2m"), "H [kN]", 1e-3),
    ("wheel_lift", ("wheel_lift",), "wheel lift [mm]", 1e3),
    ("flange_climb", ("flange_climb",), "flange climb [mm]", 1e3),
    ("wheelset_rail_lateral_displacement", ("lateral_displacement",), "lateral displacement [mm]", 1e3),
)


def running_safety(run, outdir: Path, report=None) -> list[Path]:
    report = report if report is not None else _report(run)
    cars_report = {c.get("name"): c for c in (report or {}).get("cars", [])}
    paths = []
    first = stats.evaluation_start(run)
    for car in run.cars():
        s = run.array(car + "/chainage")[:, 0]
        panels = [p for p in _SAFETY_PANELS if run.has(f"{car}/{p[0]}")]
        fig, axes = plt.subplots(len(panels), 1, figsize=(10, 2.3 * len(panels)), sharex=True, squeeze=False)
        cname = car.rsplit("/", 1)[-1]
        indices = cars_report.get(cname, {}).get("running_safety", {}).get("indices", {})
        geometric = stats.geometric_indices(run, car)
        for ax, (series, index_keys, label, scale) in zip(axes[:, 0], panels):
            d = run.series(f"{car}/{series}")
            for c in d.columns:
                ax.plot(s, d[c].to_numpy() * scale, lw=0.6, label=c)
            for k, key in enumerate(index_keys):
                e = indices.get(key) or geometric.get(key)
                if e and e.get("limit"):
                    for sign in ((1, -1) if series in ("wheelset_lateral_force", "wheelset_rail_lateral_displacement") else (1,)):
                        ax.axhline(sign * e["limit"] * scale, color="k", ls="--" if k == 0 else ":", lw=1,
                                   label=f"{key} limit" if sign == 1 else None)
                    if k == 0:
                        ax.plot([e["chainage_m"]], [e["value"] * scale], "rv", ms=5)
            if first > 0 and first < len(s):
                ax.axvspan(s[0], s[first], color="0.9", zorder=0)
            ax.set_ylabel(label, fontsize=8)
            ax.grid(alpha=0.3)
            if len(d.columns) <= 8:
                ax.legend(fontsize=6, ncol=4, loc="upper right")
        axes[-1, 0].set_xlabel("car centre chainage [m]  (grey: running_evaluation.skip; ▼ the report's worst value)")
        worst = cars_report.get(cname, {}).get("running_safety", {})
        sub = f" — worst {worst['worst_index']} at {100 * worst['worst_ratio']:.1f} % of its limit" if worst.get("worst_index") else ""
        fig.suptitle(_title(run, f"{car} running safety{sub}")
                     + "\n(series unfiltered; the report's Y/Q, ΔQ/Q and H indices are on the low-passed forces)",
                     fontsize=9)
        fig.tight_layout()
        paths.append(_save(fig, outdir / f"running_safety_{car.replace('/', '_')}.png"))
    return paths


# --- bridge -----------------------------------------------------------------------------
def bridge(run, outdir: Path, report=None) -> list[Path]:
    report = report if report is not None else _report(run)
    if run.has("bridge/midspan_displacement"):
        disp, acc = "bridge/midspan_displacement", "bridge/midspan_acceleration"
    elif run.has("track_structure/midspan_displacement"):
        disp, acc = "track_structure/midspan_displacement", None
    else:
        return []
    u = run.series(disp)
    rows = 3 if acc else 2
    fig, axes = plt.subplots(rows, 1, figsize=(10, 3.2 * rows), squeeze=False)
    ax = axes[0, 0]
    for c in u.columns:
        ax.plot(u.index, u[c] * 1e3, lw=0.7, label=c)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("midspan displacement [mm]")
    ax.set_title(f"{disp} (up positive)")
    ax.legend(fontsize=6, ncol=8)
    ax.grid(alpha=0.3)
    spans = np.arange(1, u.shape[1] + 1)
    if acc:
        a = run.series(acc)
        ax = axes[1, 0]
        for c in a.columns:
            ax.plot(a.index, a[c], lw=0.6)
        ax.set_xlabel("time [s]")
        ax.set_ylabel("midspan acceleration [m/s²]")
        ax.set_title(f"{acc} (unfiltered)")
        ax.grid(alpha=0.3)
        sp = stats.bridge_spans(run)
        ax = axes[2, 0]
        ax.bar(spans - 0.2, sp["max_deflection_m"] * 1e3, width=0.4, color="C0", label="max deflection [mm]")
        ax.set_ylabel("max deflection [mm]")
        ax2 = ax.twinx()
        ax2.plot(spans, sp["max_acceleration_m_s2"], "s", color="C1", label="max acceleration")
        b = (report or {}).get("bridge", {})
        if b.get("spans"):
            ax2.plot(spans, [x["max_acceleration_30hz_m_s2"] for x in b["spans"]], "o", color="C3",
                     label="max acceleration ≤ 30 Hz")
            ax2.axhline(b["acceleration_limit_m_s2"], color="C3", ls="--", lw=1, label="EN 1990 limit")
        ax2.set_ylabel("acceleration [m/s²]")
        ax.set_xlabel("span")
        ax.set_xticks(spans)
        h1, l1 = ax.get_legend_handles_labels()
        h2, l2 = ax2.get_legend_handles_labels()
        ax.legend(h1 + h2, l1 + l2, fontsize=7, loc="upper right")
        ax.set_title("per span")
    else:
        ax = axes[1, 0]
        ax.bar(spans, np.maximum(0.0, -u.to_numpy().min(axis=0)) * 1e3, color="C0")
        ax.set_xlabel("span")
        ax.set_ylabel("max deflection [mm]")
        ax.set_xticks(spans)
        ax.set_title("per span (absolute)")
    fig.suptitle(_title(run, "bridge"))
    fig.tight_layout()
    return [_save(fig, outdir / "bridge.png")]


# --- track ------------------------------------------------------------------------------
_TRACK_PANELS = (
    ("rail/rail_vertical_displacement", "rail vertical [mm]", 1e3),
    ("rail/rail_lateral_displacement", "rail lateral [mm]", 1e3),
    ("rail/support_vertical_displacement_min", "rail min at supports [mm]", 1e3),
    ("rail/fastener_vertical_force_max", "max fastener force [kN]", 1e-3),
    ("track_structure/seat_vertical_displacement_min", "slab seat min [mm]", 1e3),
    ("track_structure/mortar_pressure_max", "max mortar pressure [kPa]", 1e-3),
    ("track_structure/foundation_vertical_reaction", "foundation reaction [kN]", 1e-3),
    ("sprung_masses/rail_under_wheel_extrema", "rail under wheels [mm]", 1e3),
)


def track(run, outdir: Path, report=None) -> list[Path]:
    panels = [p for p in _TRACK_PANELS if run.has(p[0])]
    if not panels:
        return []
    fig, axes = plt.subplots(len(panels), 1, figsize=(10, 2.1 * len(panels)), sharex=True, squeeze=False)
    for ax, (name, label, scale) in zip(axes[:, 0], panels):
        d = run.series(name)
        for c in d.columns:
            ax.plot(d.index, d[c] * scale, lw=0.7, label=c)
        ax.set_ylabel(label, fontsize=8)
        ax.grid(alpha=0.3)
        if len(d.columns) > 1:
            ax.legend(fontsize=6, loc="upper right")
    axes[-1, 0].set_xlabel("time [s]")
    fig.suptitle(_title(run, "track responses"))
    fig.tight_layout()
    return [_save(fig, outdir / "track.png")]


def welch_psd(x, spacing: float, segment: int = 1024):
    """One-sided Welch PSD of samples x at `spacing` (m): Hann window, half-overlapping segments
    (at most `segment` samples); returns spatial frequencies (1/m) and the density (unit²·m)."""
    x = np.asarray(x, dtype=float)
    n = min(segment, len(x))
    step = max(1, n // 2)
    w = np.hanning(n)
    norm = spacing / np.sum(w * w)
    acc, count = np.zeros(n // 2 + 1), 0
    for i in range(0, len(x) - n + 1, step):
        seg = x[i:i + n] - np.mean(x[i:i + n])
        acc += np.abs(np.fft.rfft(seg * w)) ** 2
        count += 1
    p = acc / max(count, 1) * norm
    p[1:-1] *= 2.0  # one-sided
    return np.fft.rfftfreq(n, d=spacing), p


def irregularity(run, outdir: Path, report=None) -> list[Path]:
    t = run.table("line/irregularity")
    spectrum = run.table("line/irregularity_spectrum") if "line/irregularity_spectrum" in run.tables else None
    s = t.index.to_numpy()
    spacing = float(s[1] - s[0])
    fig, axes = plt.subplots(4, 2, figsize=(11, 10))
    for k, c in enumerate(["vertical", "cross_level", "alignment", "gauge"]):
        axes[k, 0].plot(s, 1e3 * t[c].to_numpy(), lw=0.6)
        axes[k, 0].set_ylabel(f"{c} [mm]")
        f, p = welch_psd(t[c].to_numpy(), spacing)
        keep = f > 0
        axes[k, 1].loglog(f[keep], p[keep], lw=0.7, label="Welch PSD of the samples")
        if spectrum is not None:
            axes[k, 1].loglog(spectrum.index, spectrum[c], "k--", lw=1.0, label="spectrum generated from")
            positive = spectrum[c][spectrum[c] > 0]
            if len(positive):  # the estimate's leakage floor outside the band is not of interest
                axes[k, 1].set_ylim(positive.min() / 100, positive.max() * 10)
        axes[k, 1].set_ylabel("PSD [m²/(1/m)]")
        axes[k, 1].legend(fontsize=7)
        for ax in axes[k]:
            ax.grid(alpha=0.3, which="both")
    axes[-1, 0].set_xlabel("chainage [m]")
    axes[-1, 1].set_xlabel("spatial frequency [1/m]")
    fig.suptitle(_title(run, "track irregularity") + f" — {run.attrs.get('random_seeds', '')}", fontsize=9)
    fig.tight_layout()
    return [_save(fig, outdir / "irregularity.png")]


# --- line statistics ---------------------------------------------------------------------
def line_statistics(run, outdir: Path, report=None) -> list[Path]:
    """Per km: the largest value over the cars of each index (and each car's as a thin line),
    against its limit; the km's structures shaded (viaduct blue, tunnel grey)."""
    df = stats.line_statistics(run, "per_km")
    panels = [("yq_max", "Y/Q [-]", 1.0), ("unloading_max", "ΔQ/Q [-]", 1.0), ("h_max", "|H| [kN]", 1e-3),
              ("carbody_lateral_acc_max", "carbody lat. [m/s²]", 1.0), ("carbody_vertical_acc_max", "carbody vert. [m/s²]", 1.0)]
    fig, axes = plt.subplots(len(panels), 1, figsize=(11, 2.0 * len(panels)), sharex=True)
    km = df.groupby("km_from")
    centre = (np.array(sorted(km.groups)) + 500.0) / 1000.0
    worst = km.max(numeric_only=True)
    # Viaducts and tunnels where they are (the sections' table), within the kms drawn.
    spans = []
    if "statistics/per_section" in run.tables:
        sec = stats.line_statistics(run, "per_section").drop_duplicates("section")
        lo, hi = df["km_from"].min(), df["km_to"].max()
        spans = [(max(r["from"], lo), min(r["to"], hi), r["structure"]) for _, r in sec.iterrows()
                 if r["structure"] in ("viaduct", "tunnel") and r["to"] > lo and r["from"] < hi]
    for ax, (col, label, scale) in zip(axes, panels):
        for car, d in df.groupby("car"):
            ax.plot((d["km_from"] + 500.0) / 1000.0, d[col] * scale, lw=0.4, color="0.6", drawstyle="steps-mid")
        ax.plot(centre, worst[col].to_numpy() * scale, "o-", ms=2.5, lw=0.9, label="largest over the cars", drawstyle="steps-mid")
        if col in stats.LINE_LIMITS:
            ax.axhline(stats.LINE_LIMITS[col] * scale, color="k", ls="--", lw=1, label="limit")
        for a, b, structure in spans:
            ax.axvspan(a / 1000.0, b / 1000.0, color="tab:blue" if structure == "viaduct" else "k", alpha=0.08 if structure == "viaduct" else 0.12, lw=0)
        ax.set_ylabel(label, fontsize=8)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7, loc="upper right")
    axes[-1].set_xlabel("chainage [km] (each km's maxima over its width, by the car centre's chainage; grey lines: each car; shaded: viaducts blue, tunnels grey)")
    fig.suptitle(_title(run, "per-km maxima of the running-safety indices (unfiltered output rows)"), fontsize=9)
    fig.tight_layout()
    return [_save(fig, outdir / "line_statistics.png")]


# --- structures' statistics ---------------------------------------------------------------
def structure_statistics(run, outdir: Path, report=None) -> list[Path]:
    """Deck maxima per span against chainage (the 30 Hz low-passed vertical acceleration with the
    EN 1990 A2 limit, the raw one, the midspan deflection) and the contact force per tension
    section (Fm, Fm +/- 3 sigma, max, min with the EN 50367 mean limit and zero)."""
    out = []
    if "statistics/per_span" in run.tables:
        df = stats.structure_statistics(run, "per_span")
        mid = 0.5 * (df["from"] + df["to"])
        fig, axes = plt.subplots(2, 1, figsize=(10, 5.5), sharex=True)
        axes[0].bar(mid, df["acc_filtered_max"], width=0.8 * (df["to"] - df["from"]), label="max |a_z|, 30 Hz low-pass")
        axes[0].plot(mid, df["acc_max"], "k.", ms=4, label="max |a_z| raw")
        axes[0].axhline(stats.DECK_ACCELERATION_LIMIT, color="r", ls="--", lw=1, label="EN 1990 A2: 5 m/s² (direct fastening)")
        axes[0].axhline(stats.DECK_ACCELERATION_LIMIT_BALLASTED, color="r", ls=":", lw=1, label="3.5 m/s² (ballasted)")
        axes[0].set_ylabel("deck acceleration [m/s²]")
        axes[0].legend(fontsize=7)
        axes[1].bar(mid, 1e3 * df["deflection_max"], width=0.8 * (df["to"] - df["from"]), color="tab:green")
        axes[1].set_ylabel("max deflection [mm]")
        axes[1].set_xlabel("chainage [m] (each span's bar over its length; spans while modelled)")
        for ax in axes:
            ax.grid(alpha=0.3)
        fig.suptitle(_title(run, "deck maxima per span (statistics/per_span)"), fontsize=9)
        fig.tight_layout()
        out.append(_save(fig, outdir / "deck_per_span.png"))
    if "statistics/contact_per_tension_section" in run.tables:
        df = stats.structure_statistics(run, "contact_per_tension_section")
        speeds = {p.get("name"): p.get("speed_m_s") for p in (report or {}).get("pantographs", [])}
        fig, ax = plt.subplots(figsize=(10, 4))
        for name, d in df.groupby("pantograph_name"):
            mid = 0.5 * (d["from"] + d["to"])
            ax.errorbar(mid, d["mean"], yerr=3 * d["std"], fmt="o", capsize=4, label=f"{name}: Fm ± 3σ")
            ax.plot(mid, d["max"], "v", ms=4, color="0.4")
            ax.plot(mid, d["min"], "^", ms=4, color="0.4")
            if speeds.get(name):
                ax.axhline(stats.en50367_mean_limit(speeds[name]), color="r", ls="--", lw=1, label=f"EN 50367 Fm limit ({name})")
        for b in sorted(set(df["from"]) | set(df["to"])):
            ax.axvline(b, color="0.8", lw=0.6)
        ax.axhline(0.0, color="k", lw=0.8)
        ax.set_xlabel("chainage [m] (tension sections: from the middle of one overlap to the next)")
        ax.set_ylabel("contact force [N] (20 Hz low-pass)")
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
        fig.suptitle(_title(run, "contact force per tension section (triangles: max, min)"), fontsize=9)
        fig.tight_layout()
        out.append(_save(fig, outdir / "contact_per_tension_section.png"))
    return out


_DRAW = {"contact_force": contact_force, "running_safety": running_safety, "bridge": bridge, "track": track,
         "irregularity": irregularity, "line_statistics": line_statistics,
         "structure_statistics": structure_statistics}


def draw(run, what=None, outdir=None) -> list[Path]:
    """Write the figures `what` (default: every available one) into `outdir` (default
    RUN/figures); returns the PNG paths. A figure asked for by name that the run has no series
    for raises ValueError."""
    outdir = Path(outdir) if outdir is not None else run.folder / "figures"
    have = available(run)
    if what is None or what == "all" or list(what) == ["all"]:
        what = have
    else:
        what = list(what)
        unknown = [w for w in what if w not in FIGURES]
        if unknown:
            raise ValueError(f"unknown figure(s) {unknown}; choose from {list(FIGURES)}")
        missing = [w for w in what if w not in have]
        if missing:
            raise ValueError(f"{run.results}: no series for {missing} (this run has: {have})")
    report = _report(run) if what else None
    paths = []
    for w in what:
        paths += _DRAW[w](run, outdir, report=report if report is not None else {})
    return paths


def sweep_summary(sweep, outdir=None) -> list[Path]:
    """A sweep's summary: each `study.summary` column (and the wall time) against the first
    case key that varies, one line per combination of the other varying keys; variants that did
    not complete are left out. Writes OUTDIR/sweep_summary.png (default SWEEP/figures)."""
    outdir = Path(outdir) if outdir is not None else sweep.folder / "figures"
    t = sweep.table[sweep.table["completed"] == 1]
    varying = sweep.varying
    columns = sweep.results + ["wall_time_s"]
    if t.empty:
        raise ValueError(f"{sweep.folder}: no completed variant to draw")
    x = varying[0] if varying else None
    others = varying[1:]
    fig, axes = plt.subplots(len(columns), 1, figsize=(8, 2.6 * len(columns)), squeeze=False)
    for ax, col in zip(axes[:, 0], columns):
        groups = t.groupby(others[0] if len(others) == 1 else others) if others else [((), t)]
        for key, g in groups:
            g = g.sort_values(x) if x else g
            xs = g[x].astype(float) if x else range(1, len(g) + 1)
            label = ", ".join(f"{k} = {v}" for k, v in zip(others, key if isinstance(key, tuple) else (key,))) if others else None
            ax.plot(xs, g[col].astype(float), "o-", label=label)
        ax.set_ylabel(col, fontsize=8)
        ax.grid(alpha=0.3)
        if others:
            ax.legend(fontsize=6)
    axes[-1, 0].set_xlabel(x or "variant")
    fig.suptitle(f"sweep {sweep.name}: {len(t)} of {len(sweep.table)} variants completed")
    fig.tight_layout()
    return [_save(fig, outdir / "sweep_summary.png")]


def is_cwc(folder) -> bool:
    """A `hstsim cwc` output folder (it holds cwc.json)."""
    return (Path(folder) / "cwc.json").is_file()


def cwc(folder, outdir=None) -> list[Path]:
    """The characteristic wind curve of `hstsim cwc`: U_c against the train speed, one line per
    wind direction. Writes OUTDIR/cwc.png (default: the cwc folder itself)."""
    import json

    folder = Path(folder)
    data = json.loads((folder / "cwc.json").read_text())
    outdir = Path(outdir) if outdir is not None else folder
    fig, ax = plt.subplots(figsize=(7, 4.5))
    by_angle: dict[float, list] = {}
    for p in data["points"]:
        if p.get("characteristic_wind_speed_m_s") is not None:
            by_angle.setdefault(p["wind_direction_deg"], []).append((p["speed_km_h"], p["characteristic_wind_speed_m_s"]))
    if not by_angle:
        raise ValueError(f"{folder}: no point of the curve has a characteristic wind speed")
    for beta, pts in sorted(by_angle.items()):
        pts.sort()
        ax.plot([x for x, _ in pts], [y for _, y in pts], "o-", label=f"beta_w = {beta:g} deg")
    ax.set_xlabel("train speed [km/h]")
    ax.set_ylabel(f"characteristic wind speed U_c [m/s] at {data.get('wind_reference_height_m', 4):g} m")
    ax.set_title(f"CWC {data['case']} ({data['method']}, dQ/Q0 = {data['criterion']:g})", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    return [_save(fig, outdir / "cwc.png")]
