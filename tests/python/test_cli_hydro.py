"""nami hydro: the CLI of the region-matching solver (formats, the paper's example, errors)."""
import json
import os
import subprocess

import numpy as np
import pytest

CLI = os.environ.get("NAMI_CLI")
pytestmark = pytest.mark.skipif(not CLI, reason="NAMI_CLI is not set (the CLI was not built)")

BASE = ["hydro", "rect", "--half-beam", "1", "--draft", "0.5", "--depth", "2", "--omega", "1:2:0.5"]


def run(*args):
    return subprocess.run([CLI, *args], capture_output=True, text=True)


def test_help_names_the_units():
    r = run("hydro", "rect", "--help")
    assert r.returncode == 0
    for fragment in ["--half-beam", "[m]", "--omega", "[rad/s]", "--mooring-surge", "N/m per m", "--tol", "netcdf"]:
        assert fragment in r.stdout
    assert "nagasaki1982" in run("hydro", "--help").stdout


def test_json_is_an_xarray_dict_in_capytaines_layout():
    xr = pytest.importorskip("xarray")
    r = run(*BASE, "--format", "json", "--point", "3,0")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    ds = xr.Dataset.from_dict(d)
    assert ds["added_mass"].dims == ("omega", "radiating_dof", "influenced_dof")
    assert ds["excitation_force"].dims == ("omega", "wave_direction", "influenced_dof", "complex")
    assert list(ds["complex"].values) == ["re", "im"]
    R = ds["reflection"].sel(complex="re") + 1j * ds["reflection"].sel(complex="im")
    T = ds["transmission"].sel(complex="re") + 1j * ds["transmission"].sel(complex="im")
    np.testing.assert_allclose(abs(R) ** 2 + abs(T) ** 2, 1.0, atol=1e-12)
    assert ds.attrs["convention"].startswith("complex amplitudes X of x(t) = Re{X exp(-i omega t)}")


def test_csv_has_a_row_per_frequency():
    r = run(*BASE, "--format", "csv")
    assert r.returncode == 0, r.stderr
    lines = [l for l in r.stdout.splitlines() if not l.startswith("#")]
    assert lines[0].startswith("omega_rad_s,k0_rad_m,A11,A22,A33")
    assert len(lines) == 1 + 3


def test_netcdf_capytaine_layout(tmp_path):
    xr = pytest.importorskip("xarray")
    path = tmp_path / "rect.nc"
    r = run(*BASE, "--format", "netcdf", "-o", str(path), "--kg", "0.3", "--mooring-surge", "1000")
    assert r.returncode == 0, r.stderr
    ds = xr.open_dataset(path)
    assert ds["radiation_damping"].dims == ("omega", "radiating_dof", "influenced_dof")
    assert ds["raos"].dims == ("omega", "wave_direction", "radiating_dof", "complex")
    assert [str(v) for v in ds["radiating_dof"].values] == ["Surge", "Heave", "Pitch"]
    assert ds.sizes["omega"] == 3
    ds.close()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["rect.nc"]


def test_paper_example_side_by_side():
    r = run("hydro", "nagasaki1982", "--table", "5")
    assert r.returncode == 0, r.stderr
    assert "head sea (Table 5)" in r.stdout and "Where the columns differ" in r.stdout
    rows = [l for l in r.stdout.splitlines() if l[:5].strip().replace(".", "").isdigit()]
    assert len(rows) == 20
    c = run("hydro", "nagasaki1982", "--format", "csv")
    data = [l for l in c.stdout.splitlines() if not l.startswith("#")]
    assert len(data) == 1 + 40


@pytest.mark.parametrize("args,fragment", [
    (["--draft", "3"], "draft [m] must be < depth"),
    (["--half-beam", "-1"], "half_beam [m] must be > 0"),
    (["--half-beam", "nan"], "got nan"),
    (["--omega", "0,1"], "--omega [rad/s] must be > 0"),
    (["--omega", "nan"], "--omega"),
    (["--method", "bem"], "method [-] must be galerkin or classical"),
    (["--format", "xml"], "--format"),
    (["--point", "0,-0.2"], "inside the body"),
    (["--point", "1"], "--point [m] must be x,y"),
    (["--point", "1,nan"], "--point y"),
    (["--mooring-surge", "nan"], "mooring"),
])
def test_bad_input_exits_2_with_one_line(args, fragment):
    base = dict(zip(BASE[2::2], BASE[3::2]))
    for flag, value in zip(args[::2], args[1::2]):
        base[flag] = value
    argv = ["hydro", "rect"] + [x for kv in base.items() for x in kv]
    r = run(*argv)
    assert r.returncode == 2, r.stderr
    assert r.stdout == ""
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("nami: error: ")
    assert fragment in lines[0]


def test_netcdf_needs_a_file():
    r = run(*BASE, "--format", "netcdf")
    assert r.returncode == 2 and "needs -o FILE" in r.stderr


def test_no_convergence_exits_1():
    r = run(*BASE, "--tol", "1e-10", "--max-modes", "6")
    assert r.returncode == 1
    assert r.stderr.startswith("nami: numerical error: ") and "no convergence" in r.stderr
