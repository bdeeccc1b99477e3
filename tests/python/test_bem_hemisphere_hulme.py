"""The panel method (nami.hydro.bem, the user path) against the floating hemisphere's multipole solution
(nami.hydro.hemisphere_multipole, Hulme 1982), and the reference's own Python interface. Coarse meshes only: the
convergence study to 4096 panels is bench/bem_hemisphere_hulme.py (docs/verification.md, "Issue 10: Hulme (1982)
floating hemisphere")."""
import json
import math
import os
import subprocess

import pytest

import nami
from nami import hydro

G, RHO, VOLUME = 9.81, 1000.0, 2.0 * math.pi / 3.0  # a = 1 m

# Errors nami / multipole - 1 measured at K a = 1 (lid and symmetry "auto", the flux self term): 256 panels surge A
# -0.68 %, B -2.21 %, heave A -0.96 %, B +0.88 %; 576 panels -0.33 %, -1.18 %, -0.37 %, +0.34 % (the flat self term:
# +4.18 %, +5.77 %, +2.54 %, +2.65 % and +3.01 %, +4.45 %, +1.96 %, +1.60 %). The bounds are the 576-panel errors x 1.1;
# the 256-panel errors must be larger by more than 1.8 (second order: (12/8)^2 = 2.25).
BOUND_576 = {("surge", "A"): 0.0037, ("surge", "B"): 0.0130, ("heave", "A"): 0.0041, ("heave", "B"): 0.0038}


def coefficients(n_theta, ka):
    omega = math.sqrt(ka * G)
    h = 0.5 * math.pi / n_theta * (1.0 + 1e-4)  # n_theta x 4 n_theta panels
    ds = hydro.bem([omega], [0.0], body="hemisphere:1", panel_size=h, g=G, rho=RHO, symmetry="auto", threads=1)
    out = {}
    for mode, dof in (("surge", "Surge"), ("heave", "Heave")):
        out[(mode, "A")] = float(ds.added_mass.sel(radiating_dof=dof, influenced_dof=dof)[0]) / (RHO * VOLUME)
        out[(mode, "B")] = float(ds.radiation_damping.sel(radiating_dof=dof, influenced_dof=dof)[0]) / (RHO * VOLUME * omega)
    return out


def test_panel_method_approaches_the_multipole_solution_at_ka_1():
    coarse, finer = coefficients(8, 1.0), coefficients(12, 1.0)
    for (mode, q), bound in BOUND_576.items():
        ref = hydro.hemisphere_multipole(1.0, mode)["added_mass" if q == "A" else "damping"]
        e_coarse, e_finer = coarse[(mode, q)] / ref - 1.0, finer[(mode, q)] / ref - 1.0
        assert abs(e_finer) < bound, (mode, q, e_finer)
        assert abs(e_coarse) > 1.8 * abs(e_finer), (mode, q, e_coarse, e_finer)


def test_multipole_reference_interface():
    r = hydro.hemisphere_multipole(1.0, "heave")
    assert set(r) == {"added_mass", "damping", "damping_far_field", "residual", "multipoles"}
    assert r["multipoles"] == 32
    assert r["added_mass"] == pytest.approx(0.4284, abs=5e-5)  # Hulme (1982) Table 1
    assert r["damping"] == pytest.approx(0.2484, abs=5e-5)
    assert r["damping_far_field"] == pytest.approx(r["damping"], rel=1e-5)
    assert hydro.hemisphere_multipole(float("inf"), "heave")["added_mass"] == pytest.approx(0.5, abs=1e-12)
    assert hydro.hemisphere_multipole(0.0, "surge")["added_mass"] == pytest.approx(0.5, abs=1e-12)
    assert "K a = omega^2 a / g [-]" in hydro.hemisphere_multipole.__doc__
    for bad in (float("nan"), -0.1, 25.0):
        with pytest.raises(nami.InvalidArgument, match="ka"):
            hydro.hemisphere_multipole(bad, "surge")
    with pytest.raises(ValueError, match="mode"):
        hydro.hemisphere_multipole(1.0, "sway")
    with pytest.raises(nami.InvalidArgument, match="multipoles"):
        hydro.hemisphere_multipole(1.0, "heave", 0)


@pytest.mark.skipif(not os.environ.get("NAMI_CLI"), reason="NAMI_CLI is not set (the CLI was not built)")
def test_cli_hemisphere():
    cli = os.environ["NAMI_CLI"]
    r = subprocess.run([cli, "hydro", "hemisphere", "--ka", "1,inf", "--mode", "heave", "--format", "json"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    rows = json.loads(r.stdout)["rows"]
    assert [row["ka"] for row in rows] == [1.0, "inf"]
    assert rows[0]["added_mass"] == pytest.approx(0.4284, abs=5e-5)  # Hulme (1982) Table 1
    assert rows[1]["added_mass"] == pytest.approx(0.5, abs=1e-12)
    r = subprocess.run([cli, "hydro", "hemisphere", "--ka", "0.5:1:0.5", "--format", "csv"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert r.stdout.splitlines()[1] == "ka,mode,added_mass,damping,damping_far_field,residual"
    assert len(r.stdout.splitlines()) == 2 + 4
    for bad in (["--ka", "nan"], ["--ka", "1,x"], ["--ka", "30"], ["--ka", "1", "--mode", "sway"], ["--ka", "1", "--multipoles", "0"]):
        r = subprocess.run([cli, "hydro", "hemisphere", *bad], capture_output=True, text=True)
        assert r.returncode == 2, (bad, r.stdout, r.stderr)
