"""The per-km statistics of a line run: read as a DataFrame, equal to the C++ report's values and
to the maxima of the full series over each km; the figure is drawn."""

import numpy as np

import hstsim
from hstsim import figures, stats


def test_per_km_table_equals_the_report_and_the_series(run_dirs, hstsim_bin, tmp_path):
    run = hstsim.open_run(run_dirs("line"), binary=hstsim_bin)
    df = stats.line_statistics(run, "per_km")
    report = run.report()["line_statistics"]["per_km"]
    assert len(df) == len(report) > 0
    for (_, row), rep in zip(df.iterrows(), report):
        for c in ("km_from", "car", "samples", "yq_max", "unloading_max", "h_max", "carbody_lateral_acc_max"):
            assert row[c] == rep[c], c
    # Independently from the full series (the same doubles: equal exactly).
    t = run.array("time")[:, 0]
    for _, row in df.iterrows():
        car = row["car_name"]
        s = run.array(car + "/chainage")[:, 0]
        keep = (t >= t[0] + 0.5) & (s >= row["km_from"]) & (s < row["km_to"])
        assert keep.sum() == row["samples"]
        assert run.array(car + "/derailment_coefficient")[keep].max() == row["yq_max"]
        assert np.abs(run.array(car + "/carbody_acceleration")[keep][:, 2::3]).max() == row["carbody_vertical_acc_max"]
    sections = stats.line_statistics(run, "per_section")
    assert set(sections["structure"]) <= {"embankment", "viaduct", "tunnel"}
    assert "line_statistics" in figures.available(run)
    paths = figures.draw(run, ["line_statistics"], tmp_path)
    assert paths and paths[0].stat().st_size > 1000
