"""PDStrip and GHS hull geometry files through nami.ship.read_hull, hydrostatics, motions and `nami ship ... --hull`: the
hand-written box barges of tests/reference/hulls/ against their closed forms, the same hull through every format, and
the errors naming the line."""
import json
import math
import os
import pathlib
import subprocess

import numpy as np
import pytest

import nami
from nami import ship

HULLS = pathlib.Path(__file__).resolve().parents[1] / "reference" / "hulls"
CLI = os.environ.get("NAMI_CLI")
needs_cli = pytest.mark.skipif(not CLI, reason="NAMI_CLI is not set (the CLI was not built)")
FT = 0.3048


def run(*args):
    return subprocess.run([CLI, *args], capture_output=True, text=True)


def test_read_hull_pdstrip_box_barge():
    h = ship.read_hull(HULLS / "box_barge.pdstrip", rho=1025.0)
    assert h["format"] == "pdstrip" and h["waterline_z_m"] == 1.0
    np.testing.assert_array_equal(h["station_x_m"], [-10.0, -5.0, 0.0, 5.0, 10.0])
    y, z = h["sections"][2]
    np.testing.assert_array_equal(y, [0.0, 1.0, 2.0, 2.0, 2.0])
    np.testing.assert_array_equal(z, [-1.0, -1.0, -1.0, -0.5, 0.0])
    hs = h["hydrostatics"]  # box 20 x 4 x 1 m: V = 80 m^3, KB = T/2, BM_T = B^2/(12 T)
    assert hs["volume_m3"] == pytest.approx(80.0, rel=1e-12)
    assert hs["displacement_kg"] == pytest.approx(82000.0, rel=1e-12)
    assert hs["kb_m"] == pytest.approx(0.5, rel=1e-12)
    assert hs["bm_transverse_m"] == pytest.approx(16.0 / 12.0, rel=1e-12)
    assert "reference draft T = 1 m" in h["description"]


def test_read_hull_ghs_box_barge_and_hydrostatics():
    h = ship.read_hull(HULLS / "box_barge.gf", waterline_z=4 * FT)
    assert h["format"] == "ghs"
    assert h["hydrostatics"]["volume_m3"] == pytest.approx(100 * 20 * 4 * FT**3, rel=1e-12)  # 8000 ft^3
    assert h["hydrostatics"]["kb_m"] == pytest.approx(2 * FT, rel=1e-12)
    assert h["station_x_m"][0] == pytest.approx(-50 * FT) and h["station_x_m"][-1] == pytest.approx(50 * FT)
    d = ship.hydrostatics(HULLS / "box_barge.gf", hull_format="ghs", waterline_z=4 * FT, component="HULL.C")
    assert d["volume_m3"] == h["hydrostatics"]["volume_m3"]


def test_same_hull_through_csv_and_pdstrip_gives_the_same_motions(tmp_path):
    h = ship.read_hull(HULLS / "box_barge.pdstrip")
    rows = ["x [m],z [m],y [m]"]
    for x, (y, z) in zip(h["station_x_m"], h["sections"]):
        rows += [f"{float(x)!r},{float(zk)!r},{float(yk)!r}" for yk, zk in zip(y, z)]
    csv = tmp_path / "barge.csv"
    csv.write_text("\n".join(rows) + "\n")
    kw = dict(omega=[1.2], headings_deg=[0.0], froude=0.1, min_panels=12, g=9.81, rho=1025.0, threads=1)
    a = ship.motions(HULLS / "box_barge.pdstrip", hull_format="pdstrip", **kw)
    b = ship.motions(csv, **kw)
    np.testing.assert_array_equal(a.heave.values, b.heave.values)
    np.testing.assert_array_equal(a.pitch.values, b.pitch.values)
    loads = ship.loads(HULLS / "box_barge.pdstrip", omega=[1.0], headings_deg=[0.0], min_panels=12)
    assert np.all(np.isfinite(loads.moment.values))


def test_errors_name_the_line(tmp_path):
    bad = tmp_path / "bad.geo"
    bad.write_text("3 T 1.0\n0 3 0\n0 1 1\n0 0 one\n")
    with pytest.raises(nami.IoError, match=r"bad.geo:4:.*z \[m\] of offset point 3 of section 1"):
        ship.read_hull(bad, "pdstrip")
    with pytest.raises(nami.InvalidArgument, match="no waterline"):
        ship.read_hull(HULLS / "box_barge.gf")
    with pytest.raises(nami.InvalidArgument, match="auto, csv, pdstrip or ghs"):
        ship.read_hull(HULLS / "box_barge.gf", "dxf")
    with pytest.raises(nami.InvalidArgument, match="--hull-format"):
        other = tmp_path / "hull.txt"
        other.write_text("not a hull\n")
        ship.read_hull(other)
    assert math.isnan(ship._hull_file_args("auto", None, None)[1])


@needs_cli
def test_cli_hull_formats(tmp_path):
    r = run("ship", "hydrostatics", "--hull", str(HULLS / "box_barge.gf"), "--waterline-z-m", repr(4 * FT), "--format", "json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert d["volume_m3"] == pytest.approx(8000 * FT**3, rel=1e-12)
    assert "GHS geometry file" in d["source"]
    r = run("ship", "hydrostatics", "--hull", str(HULLS / "box_barge.pdstrip"))
    assert r.returncode == 0 and "PDStrip section offset file" in r.stdout and "volume 80 m^3" in r.stdout
    r = run("ship", "motions", "--hull", str(HULLS / "box_barge.pdstrip"), "--hull-format", "pdstrip", "--omega", "1", "--headings-deg", "0",
            "--panels", "12", "--format", "json")
    assert r.returncode == 0, r.stderr
    assert run("ship", "hydrostatics", "--hull", str(HULLS / "box_barge.gf")).returncode == 2  # no waterline
    assert run("ship", "hydrostatics", "--wigley", "3,0.3,0.2", "--waterline-z-m", "1").returncode == 2  # the flag without --hull
    bad = tmp_path / "bad.gf"
    bad.write_text("T\n*\nS\nx\n****\n")
    r = run("ship", "hydrostatics", "--hull", str(bad), "--waterline-z-m", "1")
    assert r.returncode == 1 and "bad.gf:4:" in r.stderr
    h = run("ship", "motions", "--help").stdout
    for fragment in ["--hull-format", "pdstrip", "ghs", "--waterline-z-m", "[m]", "--ghs-component"]:
        assert fragment in h
