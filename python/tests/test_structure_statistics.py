"""The structures' statistics (statistics/per_span, statistics/contact_per_*): read as DataFrames
with units, equal to the HDF5 tables and to the C++ report's structure_statistics; the figure is
drawn."""

import h5py
import numpy as np

import hstsim
from hstsim import figures, stats


def _hdf5(run, name):
    with h5py.File(run.results, "r") as f:
        return f[name][()]


def test_per_span_table_equals_the_hdf5_table_and_the_report(run_dirs, hstsim_bin, tmp_path):
    run = hstsim.open_run(run_dirs("quickstart"), binary=hstsim_bin)
    df = stats.structure_statistics(run, "per_span")
    raw = _hdf5(run, "statistics/per_span")
    assert df.shape[0] == raw.shape[0] == 10
    cols = list(run.columns("statistics/per_span"))
    assert np.array_equal(df[cols].to_numpy(dtype=float), raw, equal_nan=True)
    assert df.attrs["units"]["acc_filtered_max"] == "m/s^2" and df.attrs["units"]["deflection_max"] == "m"
    report = run.report()["structure_statistics"]
    for (_, row), rep in zip(df.iterrows(), report["per_span"]):
        for c in ("span", "from", "to", "samples", "deflection_max", "acc_max", "acc_filtered_max"):
            assert row[c] == rep[c], c
    assert report["deck_limits"]["acc_filtered_max"] == stats.DECK_ACCELERATION_LIMIT
    assert report["worst_span"]["acc_filtered_max"] == df["acc_filtered_max"].max()
    paths = figures.draw(run, ["structure_statistics"], tmp_path)
    assert [p.name for p in paths] == ["deck_per_span.png"] and paths[0].stat().st_size > 1000


def test_contact_tables_equal_the_hdf5_tables_and_the_report(run_dirs, hstsim_bin, tmp_path):
    run = hstsim.open_run(run_dirs("pantograph"), binary=hstsim_bin)
    report = run.report()
    for kind in ("contact_per_tension_section", "contact_per_km"):
        df = stats.structure_statistics(run, kind)
        cols = list(run.columns("statistics/" + kind))
        assert np.array_equal(df[cols].to_numpy(dtype=float), _hdf5(run, "statistics/" + kind))
        assert (df["pantograph_name"] == "pantograph").all()
        assert df.attrs["units"]["mean"] == "N" and df.attrs["units"]["loss_of_contact_pct"] == "%"
        for (_, row), rep in zip(df.iterrows(), report["structure_statistics"][kind]):
            for c in ("samples", "mean", "std", "stat_max", "stat_min", "max", "min", "loss_of_contact_pct"):
                assert row[c] == rep[c], c
            # 300 km/h: 0.00097 * 300^2 + 70 N
            assert abs(rep["en50367_mean_limit"] - stats.en50367_mean_limit(83.33333333333333)) < 1e-9
    # One catenary is one tension section: its rows are every output row (the head stays under it).
    sec = stats.structure_statistics(run, "contact_per_tension_section")
    assert len(sec) == 1 and sec["samples"].iloc[0] == run.array("time").shape[0]
    paths = figures.draw(run, ["structure_statistics"], tmp_path)
    assert [p.name for p in paths] == ["contact_per_tension_section.png"] and paths[0].stat().st_size > 1000
