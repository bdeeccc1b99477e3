"""nami.buoy from Python: cross-spectra, moments, estimators, analysis of simulated and real records, readers."""
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

import nami
from nami import buoy, core, simulate, spectra

SHARED = pathlib.Path(os.environ.get("NAMI_SHARED_DATA", "../../../shared/data"))
CDIP = SHARED / "cdip_067" / "cdip067_20201225_1200-1600_xyz_wave.nc"
need_data = pytest.mark.skipif(not CDIP.exists(), reason="../shared/data is absent")
CLI = os.environ.get("NAMI_CLI")
need_cli = pytest.mark.skipif(not CLI, reason="NAMI_CLI is not set")


def test_welch_phase_of_sinusoids_matches_numpy():
    dt, n, w = 0.5, 4096, 2 * np.pi * 20 / (256 * 0.5)
    t = np.arange(n) * dt
    x = np.vstack([1.5 * np.cos(w * t), 0.7 * np.cos(w * t - 0.9)])
    s = buoy.welch(x, dt, detrend=False)
    g = buoy.cross_spectra(s)
    assert g.shape == (128, 2, 2)
    assert np.sum(g[:, 0, 0].real) * s["bandwidth"] == pytest.approx(1.5 ** 2 / 2, rel=1e-12)
    assert np.angle(g[19, 1, 0]) == pytest.approx(0.9, abs=1e-12)
    lo, hi = buoy.chi_square_confidence(16.0)
    assert (lo, hi) == pytest.approx((16 / 28.845, 16 / 6.908), rel=2e-4)


def test_moments_conversions_and_weights():
    assert buoy.cos2s_weights(2, 2) == pytest.approx([2 / 3, 1 / 6], abs=1e-15)
    assert buoy.cos2s_weights(8, 4) == pytest.approx([8 / 9, 28 / 45, 56 / 165, 14 / 99], abs=1e-15)
    a = buoy.from_ndbc(0.8, 0.6, np.radians(120.0), np.radians(110.0))
    p = buoy.directional_parameters(*a)
    assert np.degrees(p["theta1"]) == pytest.approx(120.0, abs=1e-12)
    assert p["sigma1"] == pytest.approx(np.sqrt(2 * (1 - 0.8)), abs=1e-12)
    assert buoy.to_paper(1.0, 0.0, 1.0, 0.0) == pytest.approx((0.0, 1.0, -1.0, 0.0))  # waves from north
    theta = np.linspace(0, 2 * np.pi, 360, endpoint=False)
    d = buoy.fourier_estimate([np.exp(1j * 0.5), np.exp(1j * 1.0)], buoy.cos2s_weights(2, 2), theta)
    cos4 = np.cos((theta - 0.5) / 2) ** 4 * 4 / (3 * np.pi)  # normalised cos^4(theta/2): Gamma(3)/(2 sqrt(pi) Gamma(5/2))
    np.testing.assert_allclose(d, cos4, atol=1e-14)
    m = buoy.maximum_entropy(0.6 + 0.1j, 0.3 - 0.05j, theta)
    assert np.sum(m) * 2 * np.pi / 360 == pytest.approx(1.0, abs=1e-12)


def test_analyze_a_simulated_displacement_buoy():
    env = core.Environment(9.80665, 1025.0, 50.0)
    dirs = np.linspace(-np.pi, np.pi, 120, endpoint=False)
    going_to = core.coming_from_deg_to_going_to_rad(300.0)
    r = simulate.simulate(spectra.JonswapSpectrum(2.0, 9.0), 1800.0, 0.5, ["elevation", "displacement_x", "displacement_y"],
                          mean_direction=going_to, spreading=spectra.Cos2sSpreading(15.0), directions=dirs, seed=4,
                          method="random-amplitude", environment=env, omega_max=2.5)
    record = {"time_step": 0.5, "channels": ["elevation", "displacement_x", "displacement_y"], "samples": r["channels"]}
    for method in ["mem", "emep", "lh-weighted", "mlm", "imlm"]:
        a = buoy.analyze(record, method=method, depth=50.0, freq_min_hz=0.04, freq_max_hz=0.38, allow_no_convergence=True)
        assert a["analysed"]
        # The sea's Hm0 (4 sqrt of its discretised variance) within 2.5 sampling sd (~4 % for 30 min).
        assert a["hm0"] == pytest.approx(4 * np.sqrt(r["variance"]), rel=0.10)
        assert abs((a["dp"] - 300.0 + 180) % 360 - 180) < 8.0
        assert a["efth"].shape == (len(a["freq"]), 180)
        step = a["dir"][1] - a["dir"][0]
        valid = a["valid"] > 0
        np.testing.assert_allclose(a["distribution"][valid].sum(axis=1) * step, 1.0, atol=1e-9)
    ds = buoy.to_xarray(a)
    assert ds.efth.attrs["units"] == "m2/Hz/deg"
    assert float(ds.efth.sum() * step * a["bandwidth"]) == pytest.approx(a["hm0"] ** 2 / 16, rel=1e-9)


def triplet_record(duration, directions, seed):
    """A simulated heave / east / north displacement record (JONSWAP Hs 2 m, Tp 9 s, cos^2s s = 15 about 0.3 rad,
    depth 50 m, 0.5 s steps) of `duration` [s] from `directions` wave components per frequency."""
    env = core.Environment(9.80665, 1025.0, 50.0)
    dirs = np.linspace(-np.pi, np.pi, directions, endpoint=False)
    r = simulate.simulate(spectra.JonswapSpectrum(2.0, 9.0), duration, 0.5, ["elevation", "displacement_x", "displacement_y"],
                          mean_direction=0.3, spreading=spectra.Cos2sSpreading(15.0), directions=dirs, seed=seed,
                          method="random-amplitude", environment=env, omega_max=2.5)
    return {"time_step": 0.5, "channels": ["elevation", "displacement_x", "displacement_y"], "samples": r["channels"]}


def test_emep_max_order_limits_the_fit():
    record = triplet_record(1800.0, 120, seed=5)
    kw = dict(method="emep", depth=50.0, freq_min_hz=0.04, freq_max_hz=0.38, allow_no_convergence=True)
    first = buoy.analyze(record, emep_max_order=1, **kw)
    full = buoy.analyze(record, **kw)
    valid = (first["valid"] > 0) & (full["valid"] > 0)
    # Order 1 is a von Mises shape D ~ exp(p1 cos + q1 sin): its log has no second harmonic; the full fit's does.
    log_d = np.log(first["distribution"][valid])
    second = np.abs(np.fft.rfft(log_d, axis=1)[:, 2]) / np.abs(np.fft.rfft(log_d, axis=1)[:, 1])
    assert second.max() < 1e-8
    assert first["iterations"][valid].sum() < full["iterations"][valid].sum()
    with pytest.raises(nami.InvalidArgument, match="emep_max_order"):
        buoy.analyze(record, emep_max_order=-1, **kw)


def test_analysis_without_quality_control():
    record = triplet_record(1200.0, 60, seed=6)
    kw = dict(method="mlm", depth=50.0, freq_min_hz=0.04, freq_max_hz=0.38)
    checked, unchecked = buoy.analyze(record, **kw), buoy.analyze(record, quality_control=False, **kw)
    # A clean record passes QC unchanged (nothing to repair): the analysis is the same; without QC no tests are reported.
    assert checked["quality"]["passed"] and len(checked["quality"]["tests"]) == 18
    assert unchecked["quality"]["tests"] == []
    np.testing.assert_array_equal(unchecked["efth"], checked["efth"])
    bad = dict(record, samples=np.array(record["samples"]))
    bad["samples"][1, 77] = np.nan
    repaired = buoy.analyze(bad, **kw)  # QC interpolates a single missing sample
    assert repaired["analysed"] and [t["count"] for t in repaired["quality"]["tests"] if t["test"] == "missing"] == [0, 1, 0]
    with pytest.raises(nami.InvalidArgument, match="record samples"):
        buoy.analyze(bad, quality_control=False, **kw)


def test_bad_input_raises_invalid_argument():
    record = {"time_step": 0.5, "channels": ["elevation"], "samples": np.zeros((1, 1000))}
    with pytest.raises(nami.InvalidArgument, match="method"):
        buoy.analyze(record, method="bogus")
    with pytest.raises(ValueError, match="channel kind"):
        buoy.analyze({"time_step": 0.5, "channels": ["tilt"], "samples": np.zeros((1, 100))})
    with pytest.raises(nami.InvalidArgument, match="time_step"):
        buoy.welch(np.zeros((1, 1000)), float("nan"))
    with pytest.raises(nami.InvalidArgument, match="got nan"):
        buoy.welch(np.full((1, 1000), np.nan), 1.0)
    with pytest.raises(nami.InvalidArgument, match="samples must be a 2-D array"):
        buoy.analyze({"time_step": 0.5, "channels": ["elevation", "slope_x"], "samples": np.zeros((1, 100))})


def test_quality_control_reports_every_test():
    rng = np.random.default_rng(1)
    x = rng.normal(size=(1, 2048))
    x[0, 100:120] = np.nan
    q = buoy.quality_control({"time_step": 0.5, "channels": ["elevation"], "samples": x})
    assert not q["passed"]
    assert [t["test"] for t in q["tests"]][:6] == ["missing", "gaps", "spikes", "flat", "range", "rate"]
    assert not q["tests"][1]["passed"]


@need_data
def test_cdip_record_agrees_with_cdips_hs():
    own = buoy.read_cdip_spectra(str(CDIP))
    rec = buoy.read_cdip(str(CDIP), 0)
    assert rec["samples"].shape == (3, 2048)
    a = buoy.analyze(rec, depth=own["depth"], segment_length=256, overlap=0, window="rectangular",
                     freq_min_hz=0.0225, freq_max_hz=0.585)
    assert a["hm0"] == pytest.approx(own["waves"][0]["hs"], rel=0.05)
    assert a["tp"] == pytest.approx(own["waves"][0]["tp"], rel=0.01)
    n = buoy.read_ndbc_spectral(str(SHARED / "ndbc_41010" / "41010j2019part.txt.gz"))
    assert n["quantity"] == "r1" and np.nanmax(n["values"]) <= 1.0


def test_declined_record_has_nan_parameters():
    # issue 12: a record that fails quality control is reported with NaN Hm0, Tp, Dp, never 0.
    t = np.arange(2304) / 1.28
    z = 0.5 * np.cos(2 * np.pi * 0.1 * t)
    z[100:200] = np.nan  # a 100-sample gap: beyond the 4 samples that are interpolated
    rec = {"time_step": 1 / 1.28, "channels": ["elevation"], "samples": z[None, :]}
    a = buoy.analyze(rec)
    assert a["analysed"] is False and a["quality"]["passed"] is False
    for key in ("hm0", "tp", "dp", "peak_direction", "degrees_of_freedom", "bandwidth"):
        assert np.isnan(a[key]), (key, a[key])


@need_cli
@need_data
def test_cli_buoy_analyze_formats(tmp_path):
    r = subprocess.run([CLI, "buoy", "analyze", str(CDIP), "--wave-record", "1", "--method", "emep"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["analysed"] and out["quality"]["passed"]
    assert out["hm0_m"] == pytest.approx(1.17, rel=0.05)
    nc = tmp_path / "out.nc"
    r = subprocess.run([CLI, "buoy", "analyze", str(CDIP), "--format", "netcdf", "-o", str(nc)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    import xarray as xr
    ds = xr.open_dataset(nc)
    assert ds.efth.dims == ("freq", "dir") and ds.efth.attrs["units"] == "m2/Hz/deg"
    assert ds.freq.attrs["units"] == "Hz" and ds.dir.attrs["units"] == "degree"
    csv = tmp_path / "out.csv"
    r = subprocess.run([CLI, "buoy", "analyze", str(CDIP), "--format", "csv", "-o", str(csv)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    rows = [l for l in csv.read_text().splitlines() if not l.startswith("#")]
    assert rows[0] == "freq_hz,dir_deg,efth_m2_per_hz_per_deg,d_per_deg,valid"


@need_cli
@need_data
def test_cli_buoy_failures():
    # Wave record 4 of the shared file is all fill values: reported, exit 1, nothing analysed.
    r = subprocess.run([CLI, "buoy", "analyze", str(CDIP), "--wave-record", "4"], capture_output=True, text=True)
    assert r.returncode == 1
    assert "failed quality control" in r.stderr and json.loads(r.stdout)["analysed"] is False
    # issue 12: a declined record has null (NaN) parameters, never 0 (a calm sea).
    declined = json.loads(r.stdout)
    for key in ("hm0_m", "tp_s", "dp_deg", "peak_direction_deg", "degrees_of_freedom", "bandwidth_hz"):
        assert declined[key] is None, (key, declined[key])
    assert declined["declined_reason"] and "gaps" in declined["declined_reason"]
    for args, fragment in [(["--method", "bogus"], "method"), (["--instrument", "pitch-roll"], "pitch-roll needs"),
                           (["--dir-step-deg", "7"], "direction_step_deg"), (["--depth-m", "nan"], "got nan"),
                           (["--wave-record", "99"], "wave record index")]:
        r = subprocess.run([CLI, "buoy", "analyze", str(CDIP), *args], capture_output=True, text=True)
        assert r.returncode == 2, (args, r.stderr)
        lines = r.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("nami: error: ") and fragment in lines[0], lines
    r = subprocess.run([CLI, "buoy", "analyze", "/nonexistent.nc"], capture_output=True, text=True)
    assert r.returncode == 1 and r.stderr.startswith("nami: i/o error")
    r = subprocess.run([CLI, "buoy", "--help"], capture_output=True, text=True)
    assert r.returncode == 0 and "analyze" in r.stdout


@need_cli
def test_cli_pressure_gimbal_csv_record(tmp_path):
    # The paper's buoy as a CSV record: hung pressure [Pa] (D = 8 m, depth 40 m), the two gimbal potentiometers
    # [V] in the turning buoy's frame and the compass heading [deg]; waves from 135 deg.
    env = core.Environment(9.80665, 1025.0, 40.0)
    dirs = np.linspace(-np.pi, np.pi, 90, endpoint=False)
    sim = simulate.simulate(spectra.JonswapSpectrum(1.5, 7.0), 1800.0, 0.5, [("hung_pressure", 0, 0, -8.0), "slope_x", "slope_y"],
                            mean_direction=core.coming_from_deg_to_going_to_rad(135.0), spreading=spectra.Cos2sSpreading(12.0),
                            directions=dirs, seed=5, method="random-amplitude", environment=env, omega_max=2.5)
    p, east, north = sim["channels"]
    t = sim["time"]
    heading = 20.0 + 50.0 * np.sin(2 * np.pi * t / 400.0)
    psi = np.radians(heading)
    gain = 0.02  # rad/V
    a = np.arctan(east * np.cos(psi) - north * np.sin(psi)) / gain
    b = np.arctan(east * np.sin(psi) + north * np.cos(psi)) / gain
    path = tmp_path / "gimbal.csv"
    with open(path, "w") as f:
        f.write("# time_step_s: 0.5\n# depth_m: 40\n# hung_pressure.hang_depth_m: 8\n")
        f.write("time,hung_pressure,gimbal_a,gimbal_b,heading_deg\n")
        for row in zip(t, p, a, b, heading):
            f.write(",".join(f"{v:.10g}" for v in row) + "\n")
    out = subprocess.run([CLI, "buoy", "analyze", str(path), "--instrument", "pressure-gimbal", "--method", "lh-weighted",
                          "--gimbal-gain-a", "0.02", "--gimbal-gain-b", "0.02", "--freq-min-hz", "0.04"],
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    res = json.loads(out.stdout)
    assert abs((res["dp_deg"] - 135.0 + 180) % 360 - 180) < 10.0
    assert res["hm0_m"] == pytest.approx(4 * np.sqrt(sim["variance"]), rel=0.12)
    bt = subprocess.run([CLI, "buoy", "analyze", str(path), "--instrument", "pressure-gimbal", "--spectral", "blackman-tukey",
                         "--lags", "60", "--gimbal-gain-a", "0.02", "--gimbal-gain-b", "0.02"], capture_output=True, text=True)
    assert bt.returncode == 0, bt.stderr
    assert json.loads(bt.stdout)["bandwidth_hz"] == pytest.approx(1 / (2 * 60 * 0.5))
    # Without the gimbal calibration the tilts exceed the plate's range: a clear error, exit 2.
    bad = subprocess.run([CLI, "buoy", "analyze", str(path), "--instrument", "pressure-gimbal"], capture_output=True, text=True)
    assert bad.returncode == 2 and "gimbal tilt" in bad.stderr


def test_python_analyze_with_gimbal_series():
    env = core.Environment(9.80665, 1025.0, 40.0)
    dirs = np.linspace(-np.pi, np.pi, 90, endpoint=False)
    sim = simulate.simulate(spectra.JonswapSpectrum(1.5, 7.0), 1800.0, 0.5, [("hung_pressure", 0, 0, -8.0), "slope_x", "slope_y"],
                            mean_direction=core.coming_from_deg_to_going_to_rad(250.0), spreading=spectra.Cos2sSpreading(12.0),
                            directions=dirs, seed=6, method="random-amplitude", environment=env, omega_max=2.5)
    p, east, north = sim["channels"]
    heading = 300.0 + 40.0 * np.sin(2 * np.pi * sim["time"] / 500.0)  # magnetic
    psi = np.radians(heading + 12.0)                                   # true = magnetic + declination
    a = np.arctan(east * np.cos(psi) - north * np.sin(psi)) / 0.03 + 0.5
    b = np.arctan(east * np.sin(psi) + north * np.cos(psi)) / 0.03 - 0.2
    rec = {"time_step": 0.5, "channels": [("hung_pressure", 0, 0, 0, 8.0)], "samples": p[None, :],
           "auxiliary": {"gimbal_a": a, "gimbal_b": b, "heading_deg": heading}}
    res = buoy.analyze(rec, depth=40.0, method="emep", freq_min_hz=0.04, gimbal_gain_a=0.03, gimbal_offset_a=0.5,
                       gimbal_gain_b=0.03, gimbal_offset_b=-0.2, declination_deg=12.0)
    direct = buoy.analyze({"time_step": 0.5, "channels": [("hung_pressure", 0, 0, 0, 8.0), "slope_x", "slope_y"],
                           "samples": sim["channels"]}, depth=40.0, method="emep", freq_min_hz=0.04)
    np.testing.assert_allclose(res["a1"], direct["a1"], atol=1e-9)
    assert abs((res["dp"] - 250.0 + 180) % 360 - 180) < 10.0
