"""nami buoy waves | decay | response | simulate: outputs, the paper's Fig. 7 example through the CLI,
round trips through the nami-record CSV, and exit codes (0 ok, 1 failure, 2 bad input)."""
import csv
import json
import math
import os
import subprocess

import pytest

CLI = os.environ.get("NAMI_CLI")
pytestmark = pytest.mark.skipif(not CLI, reason="NAMI_CLI is not set (the CLI was not built)")


def run(*args):
    return subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)


def read_record(path):
    """The nami-record CSV: metadata dict, header, rows of floats."""
    meta, rows, header = {}, [], None
    for line in path.read_text().splitlines():
        if line.startswith("#"):
            key, _, value = line[1:].partition(":")
            meta[key.strip()] = value.strip()
        elif header is None:
            header = line.split(",")
        else:
            rows.append([float(v) for v in line.split(",")])
    return meta, header, rows


def test_help_lists_the_buoy_commands():
    r = run("buoy", "--help")
    assert r.returncode == 0
    for name in ["waves", "decay", "response", "simulate"]:
        assert name in r.stdout
    r = run("buoy", "simulate", "--help")
    assert "--dir-deg" in r.stdout and "[deg]" in r.stdout and "[Hz]" in r.stdout


def write_fig7(path, alpha_deg=30.0):
    """Tokuda & Eguchi eq. 33 with a = 1.5, delta = 0.05, alpha = 30 deg (coming from, counter-clockwise
    from x = east), 40 samples per period, g = 9.8 deep water."""
    a, delta, alpha = 1.5, 0.05, math.radians(alpha_deg)
    L = 2 * a / delta
    k = 2 * math.pi / L
    omega = math.sqrt(9.8 * k)
    T = 2 * math.pi / omega
    dt = T / 40
    lines = ["# g_m_s2: 9.8", "time_s,elevation_m,slope_east,slope_north"]
    for n in range(12 * 40 + 1):
        p = omega * n * dt
        lines.append(f"{n * dt!r},{a * math.cos(p)!r},{-a * k * math.cos(alpha) * math.sin(p)!r},"
                     f"{-a * k * math.sin(alpha) * math.sin(p)!r}")
    path.write_text("\n".join(lines) + "\n")
    return L, T


def test_waves_recovers_the_paper_figure_7_example(tmp_path):
    path = tmp_path / "fig7.csv"
    L, T = write_fig7(path)
    r = run("buoy", "waves", path, "--format", "json", "--list-waves")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["method"]["horizontal"] == "slopes"
    assert out["statistics"]["count"] == 11
    assert out["statistics"]["h1_3_m"] == pytest.approx(3.0, rel=1e-10)
    assert out["statistics"]["tz_s"] == pytest.approx(T, rel=1e-10)
    for w in out["waves"]:
        assert w["height_m"] == pytest.approx(3.0, rel=1e-10)
        assert w["steepness"] == pytest.approx(0.05, rel=1e-10)
        assert w["wavelength_m"] == pytest.approx(L, rel=1e-10)
        # Coming from 30 deg counter-clockwise from east is 60 deg clockwise from north.
        assert w["dir_from_deg"] == pytest.approx(60.0, abs=1e-9)
    d = out["directional"]
    assert d["dir_from_deg"][0] == 0.0 and d["delta_theta_deg"] == 22.5
    band = max(range(len(d["count"])), key=lambda i: sum(d["count"][i]))
    # All waves in the 67.5 deg bin (60 deg lies within 56.25 .. 78.75), h = 1/d theta there.
    assert d["count"][band][3] == 11
    assert d["distribution_1_per_rad"][band][3] == pytest.approx(16 / (2 * math.pi), rel=1e-12)
    assert out["spectrum"]["variance_m2"] == pytest.approx(1.5 ** 2 / 2, rel=1e-10)


def test_waves_csv_and_text(tmp_path):
    path = tmp_path / "fig7.csv"
    write_fig7(path)
    r = run("buoy", "waves", path, "--format", "csv")
    assert r.returncode == 0, r.stderr
    rows = list(csv.DictReader(l for l in r.stdout.splitlines() if not l.startswith("#")))
    assert len(rows) == 11 and float(rows[0]["height_m"]) == pytest.approx(3.0)
    r = run("buoy", "waves", path)
    assert r.returncode == 0 and "H1/3" in r.stdout and "mean dir" in r.stdout


def test_simulate_displacement_then_waves_long_crested(tmp_path):
    path = tmp_path / "dw.csv"
    r = run("buoy", "simulate", "--instrument", "displacement", "--family", "jonswap", "--hs", 2, "--period", 8,
            "--period-def", "peak", "--spreading", "long-crested", "--dir-deg", 250, "--depth", 40,
            "--duration", 1200, "--sample-rate-hz", 2, "--seed", 4, "-o", path)
    assert r.returncode == 0, r.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["dw.csv"]  # nothing half-written beside it
    meta, header, rows = read_record(path)
    assert meta["format"] == "nami-record 1" and meta["instrument"] == "displacement"
    assert header == ["time_s", "heave_m", "displacement_east_m", "displacement_north_m"]
    assert len(rows) == 2400 and float(meta["depth_m"]) == 40
    r = run("buoy", "waves", path, "--format", "json", "--list-waves")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["method"]["horizontal"] == "displacements"
    assert out["statistics"]["count"] > 100
    for w in out["waves"]:  # a long-crested sea: every wave from 250 deg
        assert (w["dir_from_deg"] - 250.0 + 180) % 360 - 180 == pytest.approx(0.0, abs=1e-6)
        assert w["wavelength_from_dispersion"]


def test_simulate_pressure_gimbal_table2(tmp_path):
    path = tmp_path / "g.csv"
    r = run("buoy", "simulate", "--family", "jonswap", "--hs", 3, "--period", 7, "--period-def", "peak",
            "--dir-deg", 30, "--depth", 30, "--hang-depth", 15, "--heading-deg", 10, "--yaw-amplitude-deg", 40,
            "--yaw-period", 90, "--duration", 600, "-o", path)
    assert r.returncode == 0, r.stderr
    meta, header, rows = read_record(path)
    assert header == ["time_s", "pressure_head_m", "tilt_x_deg", "tilt_y_deg", "heading_deg"]
    assert float(meta["hang_depth_m"]) == 15
    assert "resolution=0.5" in meta["column tilt_x_deg"] and "resolution=22.5" in meta["column heading_deg"]
    for row in rows:
        assert abs(row[1]) <= 2.5 and abs(row[2]) <= 20 and abs(row[4]) <= 180
        assert row[1] * 100 == pytest.approx(round(row[1] * 100), abs=1e-6)
        assert row[2] * 2 == pytest.approx(round(row[2] * 2), abs=1e-9)
        assert row[4] / 22.5 == pytest.approx(round(row[4] / 22.5), abs=1e-9)
    r = run("buoy", "waves", path, "--format", "json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["method"]["pressure_correction"]["hang_depth_m"] == 15
    assert out["method"]["horizontal"] == "slopes"


@pytest.mark.parametrize("instrument,extra,columns", [
    ("pitch-roll", [], ["time_s", "heave_m", "tilt_x_deg", "tilt_y_deg", "heading_deg"]),
    ("pressure-array", ["--sensor-z", -9, "--array", "0,0;4,0;0,4;4,4"],
     ["time_s", "pressure_1_pa", "pressure_2_pa", "pressure_3_pa", "pressure_4_pa"]),
    ("puv", ["--sensor-z", -9], ["time_s", "pressure_pa", "velocity_east_m_per_s", "velocity_north_m_per_s"]),
])
def test_simulate_other_instruments(tmp_path, instrument, extra, columns):
    path = tmp_path / "r.csv"
    r = run("buoy", "simulate", "--instrument", instrument, "--hs", 1, "--period", 6, "--depth", 10,
            "--duration", 100, "-o", path, *extra)
    assert r.returncode == 0, r.stderr
    meta, header, rows = read_record(path)
    assert header == columns and len(rows) == 200


def test_simulate_json_with_buoy_response(tmp_path):
    r = run("buoy", "simulate", "--instrument", "pitch-roll", "--hs", 0.1, "--period", 2, "--depth", 3,
            "--heave-period", 1.25, "--heave-damping", 1.07, "--heave-added-mass", 0.35,
            "--pitch-period", 0.87, "--pitch-damping", 1.34, "--duration", 60, "--sample-rate-hz", 10,
            "--noise", "heave=0.001", "--format", "json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["instrument"] == "pitch-roll" and out["samples"] == 600
    assert [c["name"] for c in out["channels"]] == ["heave", "tilt_x", "tilt_y", "heading"]
    assert out["channels"][1]["unit"] == "deg"


def write_decay(path, t0=1.25, mu=1.07, dt=0.02):
    w1 = math.sqrt((2 * math.pi / t0) ** 2 - mu ** 2)
    lines = ["time_s,heave_m"]
    for n in range(130):
        t = n * dt
        lines.append(f"{t!r},{0.1 * math.exp(-mu * t) * (math.cos(w1 * t) + mu / w1 * math.sin(w1 * t))!r}")
    path.write_text("\n".join(lines) + "\n")
    return 2 * math.pi / w1


def test_decay_recovers_the_paper_buoy(tmp_path):
    path = tmp_path / "decay.csv"
    t1 = write_decay(path)
    r = run("buoy", "decay", path, "--format", "json", "--added-mass-ratio", 0.35, "--periods", "1,1.25,10")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    fit = out["fit"]
    assert fit["natural_period_s"] == pytest.approx(1.25, rel=1e-8)
    assert fit["damping_1_s"] == pytest.approx(1.07, rel=1e-8)
    assert fit["damped_period_s"] == pytest.approx(t1, rel=1e-8)
    assert fit["log_decrement"] == pytest.approx(1.07 * t1, rel=1e-8)
    assert fit["converged"]
    resp = out["response"]
    w0 = 2 * math.pi / 1.25
    assert resp["gain"][1] == pytest.approx(math.hypot(1, w0 * 0.65 / (2 * 1.07)), rel=1e-6)
    # Long waves: deep water at the surface, R = (w0^2 - alpha w^2 + 2i mu w) / (w0^2 - w^2 + 2i mu w) -> 1.
    w = 2 * math.pi / 10
    assert resp["gain"][2] == pytest.approx(abs(complex(w0 ** 2 - 0.35 * w ** 2, 2 * 1.07 * w) /
                                                complex(w0 ** 2 - w ** 2, 2 * 1.07 * w)), rel=1e-6)
    r = run("buoy", "decay", path)
    assert r.returncode == 0 and "natural period T0" in r.stdout


def test_response_closed_form_and_spectrum_correction(tmp_path):
    r = run("buoy", "response", "--natural-period", 1.25, "--damping", 1.07, "--added-mass-ratio", 0.35,
            "--periods", "1.25", "--format", "json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)["response"]
    w0, mu = 2 * math.pi / 1.25, 1.07
    assert out["gain"][0] == pytest.approx(math.hypot(1, w0 * 0.65 / (2 * mu)), rel=1e-12)
    assert out["paper_phase_deg"][0] == pytest.approx(-math.degrees(math.atan(w0 * 0.65 / (2 * mu))), rel=1e-12)
    spectrum = tmp_path / "s.csv"
    r = run("spectrum", "--family", "jonswap", "--hs", 0.1, "--period", 2, "--period-def", "peak",
            "--freq-hz", "0.1:3:0.1", "--format", "csv", "-o", spectrum)
    assert r.returncode == 0, r.stderr
    r = run("buoy", "response", "--natural-period", 1.25, "--damping", 1.07, "--added-mass-ratio", 0.35,
            "--draft", 0.2, "--spectrum", spectrum, "--min-gain", 0.2, "--format", "json")
    assert r.returncode == 0, r.stderr
    c = json.loads(r.stdout)
    assert len(c["omega_rad_s"]) == 30 and c["flagged_count"] > 0  # nami spectrum's CSV has omega_rad_s
    for s, g, out_s, flagged in zip(c["measured_density_m2_s_per_rad"], c["gain"], c["corrected_density_m2_s_per_rad"],
                                    c["flagged"]):
        assert out_s == (0.0 if flagged else pytest.approx(s / g ** 2, rel=1e-12))


@pytest.mark.parametrize("args,code,fragment", [
    (["buoy", "waves", "/nonexistent.csv"], 1, "cannot open record"),
    (["buoy", "waves", "@FIG7", "--definition", "zigzag"], 2, "wave definition"),
    (["buoy", "waves", "@FIG7", "--elevation", "nothing"], 2, "one of the record's columns"),
    (["buoy", "waves", "@FIG7", "--x", "slope_east"], 2, "--x and --y"),
    (["buoy", "waves", "@FIG7", "--dir-bins", "0"], 2, "direction_bins"),
    (["buoy", "waves", "@BAD"], 1, "expected 2 fields"),
    (["buoy", "decay", "@FIG7", "--column", "elevation", "--start-s", "nan"], 2, "--start-s [s]"),
    (["buoy", "decay", "@FIG7", "--column", "elevation", "--start-s", "1000"], 2, "at least 12 samples"),
    (["buoy", "response", "--natural-period", 1], 2, "--damping [1/s] is required"),
    (["buoy", "response", "--natural-period", -1, "--damping", 1], 2, "natural_period [s]"),
    (["buoy", "response", "--natural-period", 1, "--damping", 1, "--added-mass-ratio", 2], 2, "added_mass_ratio"),
    (["buoy", "simulate", "--hs", -1, "--period", 6], 2, "hs [m]"),
    (["buoy", "simulate", "--hs", 1, "--period", 6, "--instrument", "sonar"], 2, "instrument"),
    (["buoy", "simulate", "--hs", 1, "--period", 6, "--noise", "bogus=1"], 2, "channel [-] must be one of"),
    (["buoy", "simulate", "--hs", 1, "--period", 6, "--range", "tilt_x=5"], 2, "MIN:MAX"),
    (["buoy", "simulate", "--hs", 1, "--period", 6, "--instrument", "puv"], 2, "--sensor-z [m] is required"),
    (["buoy", "simulate", "--hs", 1, "--period", 6, "--heave-period", 1], 2, "go together"),
    (["buoy", "simulate", "--hs", 1, "--period", 6, "--depth", 10, "--hang-depth", 12], 2, "hang_depth [m]"),
    (["buoy", "simulate", "--hs", 1, "--period", 6, "--sample-rate-hz", "nan"], 2, "--sample-rate-hz [Hz]"),
])
def test_bad_input_one_line_and_exit_code(tmp_path, args, code, fragment):
    fig7 = tmp_path / "fig7.csv"
    write_fig7(fig7)
    bad = tmp_path / "bad.csv"
    bad.write_text("time_s,z\n0,1\n0.5\n")
    args = [str(fig7) if a == "@FIG7" else str(bad) if a == "@BAD" else a for a in args]
    r = run(*args)
    assert r.returncode == code, r.stderr
    assert r.stdout == ""
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("nami: "), r.stderr
    assert fragment in lines[0]


@pytest.mark.parametrize("instrument,extra", [
    ("displacement", []),
    ("pressure-gimbal", ["--ideal", "--hang-depth", 4, "--heading-deg", 20, "--yaw-amplitude-deg", 15, "--yaw-period", 120]),
    ("pitch-roll", []),
])
def test_simulate_then_analyze_recovers_hs(tmp_path, instrument, extra):
    # One record format: what `nami buoy simulate` writes, `nami buoy analyze` reads (io::buoy_record:
    # tilts + heading become earth-frame slopes, the pressure head a hung-pressure channel).
    path = tmp_path / "sim.csv"
    r = run("buoy", "simulate", "--instrument", instrument, "--family", "jonswap", "--hs", 2, "--period", 8,
            "--period-def", "peak", "--dir-deg", 250, "--depth", 30, "--duration", 1800, "--sample-rate-hz", 2,
            "--seed", 3, "--method", "random-amplitude", "-o", path, *extra)
    assert r.returncode == 0, r.stderr
    meta, _, _ = read_record(path)
    r = run("buoy", "analyze", path, "--instrument", instrument, "--method", "fourier", "--format", "json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["analysed"]
    # The drawn sea's Hm0 (4 sqrt of its variance) within ~2.5 sampling sd of a 30-min record (as in
    # test_buoy.py); the exact 3-sd test is RecordCsv.SimulatedRecordsAnalyseBackToTheirHm0 (C++).
    assert out["hm0_m"] == pytest.approx(4 * math.sqrt(float(meta["sea_variance_m2"])), rel=0.10)
    assert abs((out["dp_deg"] - 250.0 + 180) % 360 - 180) < 10.0
