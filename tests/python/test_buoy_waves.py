"""nami.buoy (individual waves, buoy response, free decay, simulated records) from Python."""
import math

import numpy as np
import pytest

import nami
from nami import buoy, core, spectra


def fig7(alpha_deg=30.0, periods=12, per_period=40):
    """Tokuda & Eguchi eq. 33: a = 1.5, delta = 0.05, coming from alpha (counter-clockwise from x)."""
    a, delta, alpha = 1.5, 0.05, math.radians(alpha_deg)
    k = 2 * math.pi / (2 * a / delta)
    omega = math.sqrt(9.8 * k)
    dt = 2 * math.pi / omega / per_period
    p = omega * dt * np.arange(periods * per_period + 1)
    return a * np.cos(p), -a * k * math.cos(alpha) * np.sin(p), -a * k * math.sin(alpha) * np.sin(p), dt, k


def test_individual_waves_recover_figure_7():
    eta, sx, sy, dt, k = fig7()
    out = buoy.individual_waves(eta, dt, sx, sy, horizontal="slopes", environment=core.Environment(9.8, 1025.0, math.inf))
    w = out["waves"]
    assert len(w["height"]) == 11
    np.testing.assert_allclose(w["height"], 3.0, rtol=1e-12)
    np.testing.assert_allclose(w["steepness"], 0.05, rtol=1e-12)
    np.testing.assert_allclose(2 * math.pi / w["wavelength"], k, rtol=1e-12)
    np.testing.assert_allclose(w["direction"], math.radians(210.0), atol=1e-12)  # going to alpha + 180 deg
    assert all(w["has_direction"]) and not any(w["flagged"])
    assert out["statistics"]["h1_3"] == pytest.approx(3.0, rel=1e-12)
    sp = out["spectrum"]
    assert sp["variance"] == pytest.approx(1.125, rel=1e-12)
    assert sp["distribution"].shape == (sp["lags"] + 1, 16)
    np.testing.assert_allclose((sp["distribution"] * sp["delta_theta"]).sum(axis=1), (sp["count"] > 0).astype(float), atol=1e-13)


def test_histogram_and_definitions():
    h = buoy.histogram([0.1, 0.2, 0.7], 0.5)
    np.testing.assert_array_equal(h["counts"], [2, 1])
    eta = [1, -1, -2, -1, 1, 3, 1, -1, -4, -1, 1, 2, 1, -1, -3, -1, 1]
    up = buoy.individual_waves(eta, 0.5, definition="up-crossing", remove_mean=False, refine_extremes=False)
    np.testing.assert_array_equal(up["waves"]["height"], [7.0, 5.0])


def test_heave_response_closed_forms():
    m = buoy.BuoyMotionModel(1.25, 1.07, 0.35)
    w0 = 2 * math.pi / 1.25
    assert buoy.heave_response(m, 0.0) == 1.0
    # Resonance, deep water, d = 0: 1 + i omega0 (1 - alpha) / (2 mu) in nami's convention.
    assert buoy.heave_response(m, w0) == pytest.approx(complex(1.0, w0 * 0.65 / (2 * 1.07)), rel=1e-14)
    omega = np.linspace(0.1, 30, 50)
    r = buoy.heave_response(m, omega)
    assert r.dtype == np.complex128 and r.shape == (50,)
    closed = (w0 ** 2 - 0.35 * omega ** 2 + 2j * 1.07 * omega) / (w0 ** 2 - omega ** 2 + 2j * 1.07 * omega)
    np.testing.assert_allclose(np.conj(r), closed, rtol=1e-13)
    np.testing.assert_allclose(buoy.paper_response(m, omega), closed, rtol=1e-13)
    np.testing.assert_allclose(buoy.pitch_response(m, omega), r, rtol=0)
    with pytest.raises(nami.InvalidArgument, match=r"added_mass_ratio \[-\]"):
        buoy.heave_response(buoy.BuoyMotionModel(1.0, 1.0, 2.0), 1.0)
    with pytest.raises(nami.InvalidArgument, match=r"omega \[rad/s\]"):
        buoy.heave_response(m, float("nan"))


def test_correct_spectrum_with_a_python_response():
    m = buoy.BuoyMotionModel(1.25, 1.07, 0.35, draft=0.2)
    omega = np.linspace(0.5, 20, 40)
    truth = np.exp(-((omega - 4) ** 2))
    gain = np.abs(buoy.heave_response(m, omega))
    c = buoy.correct_spectrum(omega, truth * gain ** 2, lambda w: buoy.heave_response(m, w), min_gain=0.1)
    ok = gain >= 0.1
    np.testing.assert_allclose(c["density"][ok], truth[ok], rtol=1e-12)
    assert c["flagged_count"] == int((~ok).sum()) > 0
    assert all(c["density"][~ok] == 0.0)


def test_free_decay():
    t0, mu, dt = 1.25, 1.07, 0.02
    w1 = math.sqrt((2 * math.pi / t0) ** 2 - mu ** 2)
    t = dt * np.arange(130)
    x = 0.1 * np.exp(-mu * t) * (np.cos(w1 * t) + mu / w1 * np.sin(w1 * t))
    f = buoy.free_decay(x, dt)
    assert f["natural_period"] == pytest.approx(t0, rel=1e-9)
    assert f["damping"] == pytest.approx(mu, rel=1e-9)
    assert f["log_decrement"] == pytest.approx(mu * 2 * math.pi / w1, rel=1e-9)
    assert buoy.natural_period_from_damped(f["damped_period"], f["log_decrement"]) == pytest.approx(t0, rel=1e-12)
    with pytest.raises(nami.InvalidArgument, match="must oscillate"):
        buoy.free_decay(np.exp(-t), dt)
    with pytest.raises(nami.InvalidArgument, match=r"start_time \[s\]"):
        buoy.free_decay(x, dt, start_time=float("nan"))


def test_simulate_write_read_round_trip(tmp_path):
    s = spectra.JonswapSpectrum(1.0, 6.0)
    env = core.Environment(9.80665, 1025.0, 20.0)
    path = tmp_path / "g.csv"
    r = buoy.simulate_instrument(s, "pressure-gimbal", duration=300, time_step=0.5, mean_direction=1.0,
                                 environment=env, hang_depth=8.0, specifications="table2", heading=0.3,
                                 heave=buoy.BuoyMotionModel(1.25, 1.07, 0.35), path=str(path), metadata={"seed": "1"})
    assert r["names"] == ["pressure_head", "tilt_x", "tilt_y", "heading"]
    assert r["units"] == ["m", "rad", "rad", "rad"]
    f = buoy.read_record(str(path))
    assert f["metadata"]["instrument"] == "pressure-gimbal" and f["metadata"]["seed"] == "1"
    assert f["names"] == ["time_s", "pressure_head_m", "tilt_x_deg", "tilt_y_deg", "heading_deg"]
    np.testing.assert_allclose(np.radians(f["data"][2]), r["channels"][1], rtol=1e-11, atol=1e-14)
    np.testing.assert_allclose(f["data"][2] * 2, np.round(f["data"][2] * 2), atol=1e-9)  # 0.5 deg steps
    east, north = buoy.earth_frame_slopes(r["channels"][1], r["channels"][2], r["channels"][3])
    out = buoy.individual_waves(r["channels"][0], 0.5, east, north, horizontal="slopes", hang_depth=8.0, environment=env)
    assert out["statistics"]["count"] > 30
    spec = buoy.simulate_instrument(s, "displacement", duration=100, time_step=0.5, environment=env,
                                    specifications={"heave": (0.0, 0.01)})
    np.testing.assert_allclose(spec["channels"][0] * 100, np.round(spec["channels"][0] * 100), atol=1e-9)
    with pytest.raises(nami.InvalidArgument, match="specifications"):
        buoy.simulate_instrument(s, specifications="table3")
    with pytest.raises(nami.InvalidArgument, match=r"sensor_z \[m\]"):
        buoy.simulate_instrument(s, "puv", duration=10)
    with pytest.raises(nami.InvalidArgument, match="instrument"):
        buoy.simulate_instrument(s, "sonar")
    with pytest.raises(nami.IoError, match="cannot open record"):
        buoy.read_record(str(tmp_path / "missing.csv"))


def test_bad_input():
    with pytest.raises(nami.InvalidArgument, match=r"time_step \[s\]"):
        buoy.individual_waves([0, 1, 0, -1, 0], -1.0)
    with pytest.raises(nami.InvalidArgument, match="must be finite"):
        buoy.individual_waves([0, 1, float("nan"), -1, 0], 0.5)
    with pytest.raises(ValueError, match="horizontal channels"):
        buoy.individual_waves([0, 1, 0, -1, 0], 0.5, horizontal="tilts")
    with pytest.raises(nami.InvalidArgument, match="x channel"):
        buoy.individual_waves([0, 1, 0, -1, 0], 0.5, [0, 1], [0, 1], horizontal="slopes")
    with pytest.raises(nami.InvalidArgument, match="bin_width"):
        buoy.histogram([1.0], 0.0)


def test_a_simulated_record_file_is_an_analysis_record(tmp_path):
    # One record format: the file simulate_instrument writes is read by the buoy analysis reader,
    # with the tilts rotated to earth-frame slopes by the same function as earth_frame_slopes and the
    # pressure head turned into the hung-pressure channel p' = -rho g head [Pa].
    s = spectra.JonswapSpectrum(1.0, 6.0)
    env = core.Environment(9.80665, 1025.0, 20.0)
    path = tmp_path / "g.csv"
    r = buoy.simulate_instrument(s, "pressure-gimbal", duration=300, time_step=0.5, mean_direction=1.0,
                                 environment=env, hang_depth=8.0, heading=0.3, path=str(path))
    a = buoy.read_csv_record(str(path))
    assert a["time_step"] == 0.5
    kinds = [c[0] for c in a["channels"]]
    assert kinds == ["hung_pressure", "slope_x", "slope_y"]
    assert a["channels"][0][4] == pytest.approx(8.0)  # hang depth [m]
    np.testing.assert_allclose(a["samples"][0], -1025.0 * 9.80665 * r["channels"][0], rtol=1e-11)
    east, north = buoy.earth_frame_slopes(r["channels"][1], r["channels"][2], r["channels"][3])
    np.testing.assert_allclose(a["samples"][1], east, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(a["samples"][2], north, rtol=1e-9, atol=1e-12)
