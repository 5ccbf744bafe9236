"""What the package reads equals the file and the C++ report (hstsim report --json)."""

import json
import subprocess

import h5py
import numpy as np
import pytest
import yaml

import hstsim
from hstsim import stats


def cxx_report(hstsim_bin, folder):
    p = subprocess.run([str(hstsim_bin), "report", str(folder), "--json"], capture_output=True, text=True, check=True)
    return json.loads(p.stdout)


@pytest.fixture
def open_named(run_dirs, hstsim_bin):
    return lambda name: hstsim.open_run(run_dirs(name), binary=hstsim_bin)


def test_report_is_the_cxx_report(any_run, hstsim_bin):
    assert any_run.report() == cxx_report(hstsim_bin, any_run.folder)


def test_run_info_from_the_file_equals_the_report(any_run):
    assert any_run.run_info() == any_run.report()["run"]


def test_case_and_names(any_run):
    r = any_run.report()
    assert any_run.name == r["case"]["name"]
    assert any_run.attrs["case_description"] == r["case"]["description"]
    on_disk = yaml.safe_load((any_run.folder / "case.effective.yaml").read_text())
    assert any_run.case == on_disk
    assert any_run.case == yaml.safe_load(any_run.attrs["effective_case"])
    assert any_run.case["case"]["name"] == any_run.name
    assert any_run.completed is r["run"]["completed"]


def test_series_match_the_file(any_run):
    with h5py.File(any_run.results, "r") as f:
        datasets, tables = [], []
        f.visititems(lambda n, o: (tables if o.attrs.get("kind") is not None else datasets).append(n)
                     if isinstance(o, h5py.Dataset) else None)
        assert sorted(datasets) == any_run.names
        assert sorted(tables) == any_run.tables
        for n in tables:  # a table's rows are its own (not the output times)
            np.testing.assert_array_equal(any_run.table(n).to_numpy(), f[n][:, 1:], err_msg=n)
        t = f["time"][:, 0]
        assert len(t) == any_run.report()["run"]["output_rows"]
        for n in datasets:
            d = f[n]
            df = any_run.series(n)
            # Snapshot series (fields/...) carry their own instants in their first column "t":
            # it becomes the index; every other series is indexed by the output times.
            own_time = n.startswith("fields/")
            values, index = (d[:, 1:], d[:, 0]) if own_time else (d[...], t)
            cols = [str(c) for c in d.attrs["columns"]][1 if own_time else 0:]
            assert df.shape == values.shape, n
            assert list(df.columns) == cols, n
            assert df.attrs["unit"] == d.attrs["unit"] and df.attrs["unit"] == any_run.unit(n), n
            assert df.attrs["description"] == d.attrs["description"], n
            assert df.attrs["dataset"] == n
            assert set(df.attrs["units"]) == set(df.columns)
            np.testing.assert_array_equal(df.to_numpy(), values, err_msg=n)
            np.testing.assert_array_equal(df.index.to_numpy(), index)


def test_mixed_units_per_column(open_named):
    run = open_named("vehicle")
    df = run.series("vehicle/car_1/body_displacement")
    assert df.attrs["unit"] == "m, rad"
    u = df.attrs["units"]
    assert u["carbody_y"] == "m" and u["carbody_roll"] == "rad" and u["wheelset_4_yaw"] == "rad"
    assert run.series("vehicle/car_1/wheel_vertical_force").attrs["units"]["wheelset_1_left"] == "N"


def test_bridge_maxima_equal_the_report(open_named):
    run = open_named("quickstart")
    b = run.report()["bridge"]
    spans = stats.bridge_spans(run)
    assert len(spans) == len(b["spans"]) == run.spans() == 10
    for s in b["spans"]:
        row = spans.loc[s["span"]]
        for k in ("max_deflection_m", "max_uplift_m", "max_acceleration_m_s2"):
            assert row[k] == s[k], (s["span"], k)
    m = stats.bridge_maxima(run)
    for k, v in m.items():
        assert v == b[k], k
    assert b["max_deflection_m"] > 0  # the train is on span 1


def test_track_maxima_equal_the_report(open_named):
    run = open_named("train_track_bridge")
    assert stats.track_maxima(run) == run.report()["track"]


@pytest.mark.parametrize("name", ["vehicle", "train_track_bridge"])
def test_geometric_safety_indices_equal_the_report(open_named, name):
    run = open_named(name)
    cars = run.report()["cars"]
    assert [c.rsplit("/", 1)[1] for c in run.cars()] == [c["name"] for c in cars]
    for car, rc in zip(run.cars(), cars):
        assert "error" not in rc, rc.get("error")
        mine = stats.geometric_indices(run, car)
        theirs = rc["running_safety"]["indices"]
        assert set(mine) == {"wheel_lift", "flange_climb", "lateral_displacement"}
        for k, e in mine.items():
            for field in ("value", "where", "time_s", "chainage_m", "limit", "ratio", "ok"):
                assert e[field] == theirs[k][field], (car, k, field)
        assert mine["lateral_displacement"]["value"] > 0


def test_train_has_eight_cars(open_named):
    run = open_named("train_track_bridge")
    assert run.cars() == [f"multibody_train/car_{i}" for i in range(1, 9)]
    assert run.spans() == 16


def test_pantograph_window_equals_the_report(open_named):
    run = open_named("pantograph")
    (p,) = run.report()["pantographs"]
    assert run.pantographs() == [p["name"]]
    w = stats.pantograph_window(run, p["name"], p["window_m"])
    assert w["last"] > w["first"]
    for k in ("loss_of_contact_pct", "max_uplift_at_support_mm", "max_lateral_contact_offset_m"):
        assert w[k] == p[k], k
    # The mean of the low-passed force stays near the raw mean over the window.
    raw = run.array("pantograph/contact_force")[w["first"]:w["last"]].sum(axis=1)
    assert p["mean_N"] == pytest.approx(raw.mean(), rel=0.05)


def test_open_by_file_and_errors(run_dirs, hstsim_bin, tmp_path, monkeypatch):
    folder = run_dirs("quickstart")
    a = hstsim.open_run(folder / "results.h5", binary=hstsim_bin)
    assert a.folder == folder and a.names == hstsim.open_run(folder).names
    with pytest.raises(FileNotFoundError):
        hstsim.open_run(tmp_path)
    with pytest.raises(KeyError):
        a.series("no/such/series")
    monkeypatch.setenv("HSTSIM_BIN", str(hstsim_bin))
    assert hstsim.find_binary() == hstsim_bin
