"""nami.ship.parametric_hull, nami.ship.fukuda_weights and the pipeline of bench/fukuda_ships.py on a coarse grid
(Fukuda 1966 Table 2's cargo ship): the hull returns its particulars, the weights Table 2's moments, the midship wave
bending moment in head seas vanishes in long waves and peaks near lambda ~ L, Table 3's ratios come out of the
response module, and the CLI gives the same hull; bad particulars raise nami.InvalidArgument naming them."""
import json
import math
import os
import subprocess

import numpy as np
import pytest

import nami
from nami import response, ship

CLI = os.environ.get("NAMI_CLI")
needs_cli = pytest.mark.skipif(not CLI, reason="NAMI_CLI is not set (the CLI was not built)")

L = 150.0
CARGO = dict(length=L, beam=L / 7.0, draft=L / 17.5, cb=0.700, cw=0.787, cm=0.986, lcb=0.005 * L)
WEIGHTS = dict(total_mass=19766e3, length=L, after_weight=0.4883, fore_weight=0.5117, after_moment=0.1025, fore_moment=0.1075,
               after_second=0.0305, fore_second=0.0320)


def test_parametric_hull_returns_its_particulars():
    hull = ship.parametric_hull(**CARGO, stations=13)
    h = hull["hydrostatics"]
    B, T = CARGO["beam"], CARGO["draft"]
    assert h["block_coefficient"] == pytest.approx(0.700, abs=1e-10)
    assert h["waterplane_area_m2"] / (L * B) == pytest.approx(0.787, abs=1e-10)
    assert h["lcb_m"] == pytest.approx(0.75, abs=1e-8 * L)
    assert h["sectional_area_m2"][6] / (B * T) == pytest.approx(0.986, abs=1e-12)
    assert hull["section_kind"][0] == "pointed" and hull["section_kind"][-1] == "pointed"
    assert len(hull["sections"]) == 13 and hull["station_x_m"][0] == pytest.approx(-75.0)


def test_weights_reproduce_table2():
    x = ship.parametric_hull(**CARGO, stations=21)["station_x_m"]
    w = ship.fukuda_weights(x, **WEIGHTS)
    W = WEIGHTS["total_mass"]
    m = w["mass_per_length_kg_m"]
    # the hull's rule is Simpson's on 21 equally spaced stations: the masses carry W, LCG and I_mid exactly
    simpson = np.array([1.0] + [4.0 if i % 2 else 2.0 for i in range(1, 20)] + [1.0]) * (x[1] - x[0]) / 3.0
    assert np.sum(simpson * m) == pytest.approx(W, rel=1e-12)
    assert np.sum(simpson * m * x) == pytest.approx((0.1075 - 0.1025) * W * L, rel=1e-10)
    assert np.sum(simpson * m * x * x) == pytest.approx((0.0305 + 0.0320) * W * L * L, rel=1e-12)
    assert w["lcg_m"] == pytest.approx(0.005 * L, rel=1e-12)
    assert np.all(m >= 0.0)


def test_pipeline_head_seas_and_table3():
    # Coarse: 13 stations, 10 frequencies, two headings.
    hull = ship.parametric_hull(**CARGO, stations=13)
    w = ship.fukuda_weights(hull["station_x_m"], **WEIGHTS)
    g, rho = 9.80665, 1025.0
    scale = math.sqrt(L / (2.0 * math.pi * g))  # sqrt(L / lambda) = omega * scale
    x_axis = np.array([0.05, 0.4, 0.7, 0.85, 1.0, 1.15, 1.4, 2.0, 2.6, 3.2])
    omega = x_axis / scale
    ds = ship.loads(parametric=hull["particulars"], omega=omega, headings_deg=[0.0, 180.0], froude=0.15,
                    mass_per_length=w["mass_per_length_kg_m"], g=g, rho=rho, min_panels=16)
    m0 = np.abs(ds.moment.sel(x=0.0).values) / (rho * g * L * L * CARGO["beam"])
    head = m0[:, 0]
    # physical checks: a wave much longer than the ship lifts it bodily (no bending), and the bending moment is largest
    # when the wave is about as long as the ship (crest amidships, troughs at the ends)
    assert head[0] < 0.02 * head.max()
    peak = x_axis[int(np.argmax(head))]
    assert 0.7 <= peak <= 1.4, peak
    assert 0.005 < head.max() < 0.05  # the usual order of rho g L^2 B h0 operators (Fig. 4's axis)
    rao = response.TabulatedTransferFunction(omega, np.radians([0.0, 180.0]), ds.moment.sel(x=0.0).values, outside="zero")
    c = response.compare_families(rao, ["modified-neumann", "modified-roll-fischer", "darbyshire"], reference="issc", hs=1.0,
                                  periods=[4.0, 8.0, 12.0], period_def="mean", headings=np.radians([0.0, 180.0]))
    ratio = c["ratio"]
    assert ratio.shape == (3, 2, 3) and np.all(np.isfinite(ratio)) and np.all(ratio > 0.0)
    # Table 3's pattern at T_v = 4 s (an operator that lives in waves longer than the sea's sees the spectra's
    # low-frequency flanks): Neumann and, more, Roll-Fischer above ISSC (Fukuda: 1.356, 1.750 in head seas). R_d/R_a
    # there depends on the operator's short-wave tail alone (docs/verification.md), which this coarse grid does not
    # resolve: not checked.
    assert ratio[0, 0, 0] > 1.0 and ratio[1, 0, 0] > ratio[0, 0, 0]


def test_invalid_particulars_and_weights():
    with pytest.raises(nami.InvalidArgument, match="block coefficient Cb"):
        ship.parametric_hull(**{**CARGO, "cb": 0.99})
    with pytest.raises(nami.InvalidArgument, match="waterplane coefficient Cw"):
        ship.parametric_hull(**{**CARGO, "cw": 0.65})
    with pytest.raises(nami.InvalidArgument, match="LCB"):
        ship.parametric_hull(**{**CARGO, "lcb": float("nan")})
    with pytest.raises(ValueError, match="unknown particular"):
        ship.motions(parametric={**CARGO, "depth": 3.0}, omega=[0.5])
    with pytest.raises(nami.InvalidArgument, match="length L"):
        ship.motions(parametric={k: v for k, v in CARGO.items() if k != "length"}, omega=[0.5], froude=0.15)
    x = ship.parametric_hull(**CARGO)["station_x_m"]
    with pytest.raises(nami.InvalidArgument, match="after body second moment"):
        ship.fukuda_weights(x, **{**WEIGHTS, "after_second": 0.02})


@needs_cli
def test_cli_parametric_hydrostatics_matches_python():
    spec = "L=150,B=21.428571428571427,T=8.571428571428571,Cb=0.7,Cw=0.787,Cm=0.986,LCB=0.75"
    r = subprocess.run([CLI, "ship", "hydrostatics", "--parametric", spec, "--stations", "21", "--points", "24", "--format", "json"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    py = ship.parametric_hull(**CARGO, stations=21, points=24)["hydrostatics"]
    assert out["volume_m3"] == pytest.approx(py["volume_m3"], rel=1e-12)
    assert out["block_coefficient"] == pytest.approx(0.7, abs=1e-10)
    assert out["section_kind"][0] == "pointed"
    bad = subprocess.run([CLI, "ship", "hydrostatics", "--parametric", spec.replace("Cw=0.787", "Cw=0.6")], capture_output=True, text=True)
    assert bad.returncode == 2 and "waterplane coefficient Cw" in bad.stderr
    missing = subprocess.run([CLI, "ship", "hydrostatics", "--parametric", "L=150,B=20"], capture_output=True, text=True)
    assert missing.returncode == 2 and "missing" in missing.stderr


@needs_cli
def test_cli_fukuda_weights_match_python_loads(tmp_path):
    hull = ship.parametric_hull(**CARGO, stations=13)
    w = ship.fukuda_weights(hull["station_x_m"], **WEIGHTS)
    omega = [0.5, 0.7]
    ds = ship.loads(parametric=hull["particulars"], omega=omega, headings_deg=[0.0], froude=0.15,
                    mass_per_length=w["mass_per_length_kg_m"], min_panels=16)
    spec = ",".join(f"{k}={CARGO[v]!r}" for k, v in (("L", "length"), ("B", "beam"), ("T", "draft"), ("Cb", "cb"), ("Cw", "cw"),
                                                     ("Cm", "cm"), ("LCB", "lcb")))
    weights = "W-kg=19766e3,aft=0.4883,fore=0.5117,aft-moment=0.1025,fore-moment=0.1075,aft-second=0.0305,fore-second=0.0320"
    out = tmp_path / "vbm.csv"
    r = subprocess.run([CLI, "ship", "motions", "--parametric", spec, "--stations", "13", "--points", "24", "--froude", "0.15",
                        "--headings-deg", "0", "--omega", "0.5,0.7", "--panels", "16", "--fukuda-weights", weights,
                        "--vbm-rao", str(out)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    rows = [line.split(",") for line in out.read_text().splitlines() if line and line[0].isdigit()]
    cli = np.array([float(row[2]) for row in rows])
    assert cli == pytest.approx(np.abs(ds.moment.sel(x=0.0).values[:, 0]), rel=1e-9)
    bad = subprocess.run([CLI, "ship", "motions", "--parametric", spec, "--stations", "13", "--omega", "0.5", "--fukuda-weights",
                          weights.replace("aft-second=0.0305", "aft-second=0.02"), "--vbm-rao", str(out)], capture_output=True, text=True)
    assert bad.returncode == 2 and "after body second moment" in bad.stderr
