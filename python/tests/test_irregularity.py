"""The track irregularity a run used is in its results: the samples' PSD follows the spectrum
they were generated from, and the seed is recorded."""

import numpy as np


def test_irregularity_table_follows_its_spectrum(run_dirs, hstsim_bin):
    import hstsim
    from hstsim.figures import welch_psd

    run = hstsim.open_run(run_dirs("vehicle"), binary=hstsim_bin)
    # (and the cars' per-km statistics, written by every run with cars)
    assert run.tables == ["line/irregularity", "line/irregularity_spectrum", "statistics/per_km"]
    assert "line/irregularity" not in run.names  # not a time series
    t = run.table("line/irregularity")
    sp = run.table("line/irregularity_spectrum")
    seed = run.case["line"]["irregularity"]["seed"]
    assert run.attrs["random_seeds"].startswith(f"line.irregularity.seed = {seed} ")
    spacing = float(t.index[1] - t.index[0])
    assert spacing == run.case["line"]["irregularity"]["spacing"]
    f_lo, f_hi = sp.index.min(), sp.index.max()
    for c in ["vertical", "cross_level", "alignment", "gauge"]:
        f, p = welch_psd(t[c].to_numpy(), spacing, segment=512)
        s_all = np.interp(np.log(np.maximum(f, 1e-12)), np.log(sp.index.to_numpy()), sp[c].to_numpy())
        # Inside the generated band and where the spectrum is defined (TB/T 3352: 0.005-0.5 1/m).
        band = (f > 1.5 * f_lo) & (f < 0.7 * f_hi) & (s_all > 0)
        assert band.sum() > 20, c
        s = s_all[band]
        # The Welch estimate (1024 m of samples, 15 half-overlapping Hann segments of 128 m)
        # scatters per line: the log ratio to the spectrum has a standard deviation of ≈ 0.18
        # (measured 0.18 for each component). Its mean over the ≈ 64 lines of the band then
        # has σ ≈ 0.03; the bound 0.15 (±16 % in level, 5σ) fails for any error of the level
        # such as a wrong factor 2 (log 2 = 0.69) or a missing scale². Measured: −0.02 … 0.
        r = np.mean(np.log(p[band] / s))
        assert abs(r) < 0.15, (c, r)
