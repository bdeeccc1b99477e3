"""nami hydro bem: the CLI of the 3-D panel method (help, formats in capytaine's layout, mesh files, errors)."""
import json
import math
import os
import subprocess

import pytest

CLI = os.environ.get("NAMI_CLI")
pytestmark = pytest.mark.skipif(not CLI, reason="NAMI_CLI is not set (the CLI was not built)")

BASE = ["hydro", "bem", "--body", "hemisphere:1", "--panel-size", "0.5", "--g", "9.81", "--rho", "1000"]


def run(*args):
    return subprocess.run([CLI, *args], capture_output=True, text=True)


def test_help_names_the_units():
    r = run("hydro", "bem", "--help")
    assert r.returncode == 0
    for fragment in ["--mesh", ".gdf", "--omega", "[rad/s]", "--headings-deg", "[deg]", "--depth", "--threads", "netcdf",
                     "--edge-grading"]:
        assert fragment in r.stdout
    assert "bem" in run("hydro", "--help").stdout


def test_json_netcdf_and_gdf(tmp_path):
    xr = pytest.importorskip("xarray")
    r = run(*BASE, "--omega", "0,inf", "--format", "json")
    assert r.returncode == 0, r.stderr
    ds = xr.Dataset.from_dict(json.loads(r.stdout))
    assert ds.added_mass.dims == ("omega", "radiating_dof", "influenced_dof")
    assert list(ds.influenced_dof.values) == ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]
    gdf = tmp_path / "hemisphere.gdf"
    nc = tmp_path / "out.nc"
    r = run(*BASE, "--omega", "0", "--write-mesh", str(gdf), "--format", "netcdf", "-o", str(nc))
    assert r.returncode == 0, r.stderr
    with xr.open_dataset(nc) as out:
        for name in ["added_mass", "radiation_damping", "excitation_force", "diffraction_force", "Froude_Krylov_force",
                     "drift_force_fixed"]:
            assert name in out
        assert out.drift_force_fixed.dims == ("omega", "wave_direction", "drift_dof")
        a_shape = float(out.added_mass.sel(radiating_dof="Surge", influenced_dof="Surge")[0])
    # the written mesh read back gives the same coefficients
    r = run("hydro", "bem", "--mesh", str(gdf), "--omega", "0", "--g", "9.81", "--rho", "1000", "--format", "json")
    assert r.returncode == 0, r.stderr
    back = xr.Dataset.from_dict(json.loads(r.stdout))
    assert float(back.added_mass.sel(radiating_dof="Surge", influenced_dof="Surge")[0]) == pytest.approx(a_shape, rel=1e-12)


def test_bad_input_one_line_and_exit_code(tmp_path):
    for args in [[*BASE, "--omega", "-1"], [*BASE, "--omega", "0", "--format", "xml"], ["hydro", "bem", "--omega", "0"],
                 [*BASE, "--omega", "0", "--rotation-centre", "1,2"], [*BASE, "--omega", "0", "--lid", "maybe"], [*BASE, "--omega", "0", "--symmetry", "maybe"],
                 [*BASE, "--omega", "0", "--edge-grading", "2"], [*BASE, "--omega", "1", "--near-field", "--hull-velocity", "pv"]]:
        r = run(*args)
        assert r.returncode == 2, (args, r.stderr)
        assert len(r.stderr.strip().splitlines()) == 1
    bad = tmp_path / "bad.gdf"
    bad.write_text("t\n1 9.81\n0 0\n2\n0 0 0 1 0 0 1 1 0 0 1 0\n")
    r = run("hydro", "bem", "--mesh", str(bad), "--omega", "0")
    assert r.returncode == 2 and "NPAN" in r.stderr
    r = run("hydro", "bem", "--mesh", str(tmp_path / "absent.gdf"), "--omega", "0")
    assert r.returncode == 1


def test_write_mesh_alone_lists_a_quarter_with_isx_isy(tmp_path):
    gdf = tmp_path / "quarter.gdf"
    r = run(*BASE, "--write-mesh", str(gdf))  # no --omega: only the mesh
    assert r.returncode == 0, r.stderr
    lines = gdf.read_text().splitlines()
    assert lines[2].split() == ["1", "1"]  # ISX ISY: the hemisphere has both planes
    full = tmp_path / "full.gdf"
    assert run(*BASE, "--symmetry", "off", "--write-mesh", str(full)).returncode == 0
    assert full.read_text().splitlines()[2].split() == ["0", "0"]
    assert int(full.read_text().splitlines()[3]) == 4 * int(lines[3])
    # the quarter read back and mirrored gives the whole mesh's coefficients
    out = [run("hydro", "bem", "--mesh", str(f), "--omega", "2", "--format", "json", "--g", "9.81", "--rho", "1000")
           for f in (gdf, full)]
    assert all(o.returncode == 0 for o in out), out[0].stderr
    a, b = (json.loads(o.stdout)["data_vars"]["added_mass"]["data"][0][2][2] for o in out)
    assert a == pytest.approx(b, rel=1e-9)


def test_case_lid_keys_and_the_flags_that_override_them(tmp_path):
    # [hydrodynamics] lid / lid_depth_m of the case file reach `nami hydro bem --case`; --lid given overrides them.
    root = os.path.join(os.path.dirname(__file__), "..", "..")
    text = open(os.path.join(root, "examples", "semisub.toml")).read()
    case = tmp_path / "semisub_no_lid.toml"
    case.write_text(text.replace('method = "bem"', 'method = "bem"\nlid = "off"\nlid_depth_m = 1.0', 1))
    common = ["hydro", "bem", "--case", str(case), "--panel-size", "40", "--depth", "inf", "--omega", "0.5", "--format", "json"]
    lid_panels, added_mass = {}, {}
    for label, extra in (("case", []), ("flag", ["--lid", "on"]), ("deeper", ["--lid", "on", "--lid-depth", "4"])):
        r = run(*common, *extra)
        assert r.returncode == 0, r.stderr
        out = json.loads(r.stdout)
        lid_panels[label] = int(out["attrs"]["lid_panels_per_omega"])
        added_mass[label] = out["data_vars"]["added_mass"]["data"]
    assert lid_panels["case"] == 0
    assert lid_panels["flag"] > 0 and lid_panels["deeper"] == lid_panels["flag"]
    assert added_mass["deeper"] != added_mass["flag"]  # --lid-depth moves the lid (the case's 1 m: its own depth)
    bad = tmp_path / "bad.toml"
    bad.write_text(text.replace('method = "bem"', 'method = "bem"\nlid_depth_m = -1.0', 1))
    r = run(*common[:3], str(bad), *common[4:])
    assert r.returncode != 0 and "hydrodynamics.lid_depth_m [m] must be >= 0" in r.stderr


def test_self_term_flag_and_case_key(tmp_path):
    # --self-term flux (the default) and flat solve different discrete problems; the case's hydrodynamics.self_term
    # reaches `nami hydro bem --case` and --self-term overrides it; a bad name is refused with the allowed values.
    def added_mass(*args):
        r = run(*args, "--omega", "0", "--format", "json")
        assert r.returncode == 0, r.stderr
        return json.loads(r.stdout)["data_vars"]["added_mass"]["data"][0][0][0]

    half_sphere = 1000 * math.pi / 3  # surge at omega = 0: half a sphere's added mass, rho V / 2
    flux, flat = added_mass(*BASE), added_mass(*BASE, "--self-term", "flat")
    assert abs(flux / half_sphere - 1) < 0.5 * abs(flat / half_sphere - 1)  # -3.3 % against +7.2 % (64 panels)
    root = os.path.join(os.path.dirname(__file__), "..", "..")
    text = open(os.path.join(root, "examples", "semisub.toml")).read()
    case = tmp_path / "semisub_flat.toml"
    case.write_text(text.replace('method = "bem"', 'method = "bem"\nself_term = "flat"', 1))
    common = ["hydro", "bem", "--case", str(case), "--panel-size", "40", "--depth", "inf"]
    from_case = added_mass(*common)
    assert from_case == added_mass(*common, "--self-term", "flat")
    assert from_case != added_mass(*common, "--self-term", "flux")
    r = run(*BASE, "--omega", "1", "--self-term", "curved")
    assert r.returncode != 0 and 'self_term must be "auto", "flux" or "flat", got "curved"' in r.stderr
    # auto: flux on the hemisphere, flat on the semi-submersible (columns standing on the pontoon: concave edges)
    assert added_mass(*BASE, "--self-term", "auto") == flux
    case_auto = tmp_path / "semisub_auto.toml"
    case_auto.write_text(text)
    auto_case = ["hydro", "bem", "--case", str(case_auto), "--panel-size", "40", "--depth", "inf"]
    assert added_mass(*auto_case) == from_case
