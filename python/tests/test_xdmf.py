"""The ParaView output (output.fields): the XDMF files that hstsim writes open in meshio's XDMF
reader (the Debian package python3-meshio), and what they hold is the run's own state."""

import h5py
import numpy as np
import pytest

meshio = pytest.importorskip("meshio")

from hstsim import open_run  # noqa: E402


def test_xdmf_snapshots_open_in_meshio_and_equal_the_results(run_dirs):
    d = run_dirs("fields")
    xdmf = d / "fields_catenary.xdmf"
    assert xdmf.is_file()
    run = open_run(d)
    with h5py.File(d / "results.h5", "r") as f:
        ref = f["fields/catenary/points"][...]
        cells = f["fields/catenary/cells"][...].astype(int)
        disp = np.hstack([f[f"fields/catenary/displacement_{b}"][:, 1:] for b in range(len(
            [k for k in f["fields/catenary"].keys() if k.startswith("displacement_")]))])
        times = f["fields/catenary/displacement_0"][:, 0]
    # Snapshots at 0, 0.05, …, 0.3 s: seven, at exactly those instants (macro step 1 ms).
    np.testing.assert_allclose(times, np.arange(7) * 0.05, atol=1e-12)
    with meshio.xdmf.TimeSeriesReader(str(xdmf)) as r:
        points, mesh_cells = r.read_points_cells()
        assert r.num_steps == len(times)
        # The mesh: the contact wire and the messenger as polylines, one line per dropper.
        assert [c.type for c in mesh_cells] == ["line"]
        np.testing.assert_array_equal(mesh_cells[0].data, cells)
        # The first grid's geometry is the reference plus the first snapshot's displacement.
        np.testing.assert_allclose(points, ref + disp[0].reshape(-1, 3), rtol=0, atol=1e-12)
        for k in range(r.num_steps):
            t, point_data, _ = r.read_data(k)
            assert t == pytest.approx(times[k], abs=1e-12)
            np.testing.assert_array_equal(point_data["displacement"], disp[k].reshape(-1, 3))
    # The same state by another path: the contact wire's uplift at the node nearest each midspan
    # (the catenary's own series, from its static equilibrium) is the change of the snapshot's
    # vertical displacement at that node from the first snapshot (the static state at t0).
    mid = run.series("catenary/midspan_uplift")
    cw_nodes = len(ref) // 2  # contact-wire nodes first, then the messenger's
    z = disp[:, 2::3][:, :cw_nodes]
    step = mid.index[1] - mid.index[0]
    rows = [mid.iloc[int(round(t / step))].values for t in times]
    last = len(times) - 1
    for span in range(len(rows[0])):
        # The node that carries the span's midspan uplift at the last snapshot must carry it at
        # every snapshot (at t0 both are zero everywhere, so t0 is not a test).
        node = int(np.argmin(np.abs((z[last] - z[0]) - rows[last][span])))
        for k in range(1, len(times)):
            assert (z[k, node] - z[0, node]) == pytest.approx(rows[k][span], abs=1e-12), (times[k], span)
    # Every point lies on the line's developed axes: chainages within the catenary's extent.
    assert ref[:, 0].min() >= run.case["catenary"].get("start", 0.0) - 1e-9


def _snapshots(f, mesh):
    blocks = sorted(k for k in f[f"fields/{mesh}"].keys() if k.startswith("displacement_"))
    d = np.hstack([f[f"fields/{mesh}/{b}"][:, 1:] for b in sorted(blocks, key=lambda b: int(b.split("_")[1]))])
    return f[f"fields/{mesh}/displacement_0"][:, 0], f[f"fields/{mesh}/points"][...], d


def test_car_snapshots_carry_the_bodies_motion(run_dirs):
    """The carbody box and the wheelset axles move as the car's own body_displacement series
    says: the box's edge along x turns by the carbody's yaw and pitch (ω × r), the axle's
    midpoint moves by the wheelset's translation plus the car's travel along the line."""
    d = run_dirs("vehicle_fields")
    run = open_run(d)
    q = run.series("vehicle/car_1/body_displacement")
    s = run.series("vehicle/car_1/chainage").iloc[:, 0]
    step = q.index[1] - q.index[0]
    with h5py.File(d / "results.h5", "r") as f:
        t, box_ref, box = _snapshots(f, "carbodies")
        _, ws_ref, ws = _snapshots(f, "wheelsets")
    assert len(box_ref) == 8 and len(ws_ref) == 8  # one box; four axles of two points
    hx = box_ref[1, 0] - box_ref[0, 0]  # corners 0 and 1: the bottom edge along the car
    assert hx == pytest.approx(25.0)  # carbody_length of the library car type
    for k, tk in enumerate(t):
        row = int(round(tk / step))
        u = box[k].reshape(-1, 3)
        # Small rotations: Δu of the edge = ω × (L, 0, 0) = (0, yaw·L, −pitch·L); 1e-12 m: the
        # products' round-off at 25 m lever arms.
        assert (u[1, 1] - u[0, 1]) == pytest.approx(q["carbody_yaw"].iloc[row] * hx, abs=1e-12)
        assert (u[1, 2] - u[0, 2]) == pytest.approx(-q["carbody_pitch"].iloc[row] * hx, abs=1e-12)
        w = ws[k].reshape(-1, 3)
        for a in range(4):
            mid = 0.5 * (w[2 * a] + w[2 * a + 1])
            assert mid[1] == pytest.approx(q[f"wheelset_{a + 1}_y"].iloc[row], abs=1e-12)
            assert mid[2] == pytest.approx(q[f"wheelset_{a + 1}_z"].iloc[row], abs=1e-12)
            travel = s.iloc[row] - s.iloc[0]
            assert mid[0] == pytest.approx(travel + q[f"wheelset_{a + 1}_x"].iloc[row], abs=1e-9)
    # The car ran 0.3 s at 350 km/h: the last snapshot is 29.2 m further on.
    assert box[-1, 0] == pytest.approx(97.2222 * 0.3, rel=1e-3)
    with meshio.xdmf.TimeSeriesReader(str(d / "fields_carbodies.xdmf")) as r:
        _, cells = r.read_points_cells()
        assert [c.type for c in cells] == ["hexahedron"]
