"""nami.hydro.TruncatedCylinderSolver and `nami hydro cylinder`: identities through the interfaces, formats, errors."""
import json
import math
import os
import subprocess

import numpy as np
import pytest

import nami
import nami.hydro

CLI = os.environ.get("NAMI_CLI")
G, RHO = 9.81, 1025.0


def test_python_solve_heave_haskind_and_symmetry():
    # Haskind in finite depth (Newman 1962): B_33 = k0 |X_3|^2 / (4 rho g C_g), exact for any number of modes.
    solver = nami.hydro.TruncatedCylinderSolver(radius=1.0, draft=0.5, depth=2.0, g=G, rho=RHO, modes=20)
    r = solver.solve(2.0)
    k = r.wavenumber
    cg = float(nami.waves.group_velocity_ratio(k, 2.0)) * 2.0 / k  # C_g = n omega / k0
    b33 = k * abs(r.excitation_force[1]) ** 2 / (4 * RHO * G * cg)
    assert r.radiation_damping[1, 1] == pytest.approx(b33, rel=1e-9)
    a = np.asarray(r.added_mass)
    assert a[0, 2] == pytest.approx(a[2, 0], rel=2e-3)
    np.testing.assert_allclose(r.excitation_force, np.asarray(r.Froude_Krylov_force) + np.asarray(r.diffraction_force), rtol=1e-12)


def test_python_sweep_layout():
    solver = nami.hydro.TruncatedCylinderSolver(radius=1.0, draft=0.5, depth=2.0, modes=10)
    ds = solver.sweep([0.5, 1.0, 2.0])
    assert ds["added_mass"].shape == (3, 3, 3)
    assert ds["excitation_force"].shape == (3, 3)
    r = solver.solve(1.0)
    # capytaine layout: added_mass[omega, radiating, influenced] = A[influenced, radiating]
    assert ds["added_mass"][1, 2, 0] == pytest.approx(r.added_mass[0, 2])


def test_python_galerkin_and_classical_matching():
    # The Galerkin matching (default) is symmetric to rounding and agrees with the classical matching at N = 160 within
    # the latter's own error (3e-4 of the largest coefficient; docs/verification.md "Issue 10 (cylref)").
    gal = nami.hydro.TruncatedCylinderSolver(radius=1.0, draft=0.5, depth=2.0, g=G, rho=RHO, modes=40, edge_functions=6).solve(2.0)
    cla = nami.hydro.TruncatedCylinderSolver(radius=1.0, draft=0.5, depth=2.0, g=G, rho=RHO, modes=160, matching="classical").solve(2.0)
    a, b = np.asarray(gal.added_mass), np.asarray(gal.radiation_damping)
    assert a[0, 2] == pytest.approx(a[2, 0], rel=1e-10)
    np.testing.assert_allclose(a, np.asarray(cla.added_mass), rtol=0, atol=3e-4 * np.abs(a).max())
    np.testing.assert_allclose(b, np.asarray(cla.radiation_damping), rtol=0, atol=3e-4 * np.abs(b).max())
    np.testing.assert_allclose(gal.excitation_force, cla.excitation_force, rtol=3e-4)
    with pytest.raises(ValueError, match="matching"):
        nami.hydro.TruncatedCylinderSolver(radius=1.0, draft=0.5, depth=2.0, matching="edge")
    with pytest.raises(ValueError, match="edge_functions"):
        nami.hydro.TruncatedCylinderSolver(radius=1.0, draft=0.5, depth=2.0, edge_functions=0)


def test_python_bad_input():
    with pytest.raises(nami.InvalidArgument, match="draft"):
        nami.hydro.TruncatedCylinderSolver(radius=1.0, draft=3.0, depth=2.0)
    with pytest.raises(ValueError, match="modes"):
        nami.hydro.TruncatedCylinderSolver(radius=1.0, draft=0.5, depth=2.0, modes=0)


@pytest.mark.skipif(not CLI, reason="NAMI_CLI is not set (the CLI was not built)")
def test_cli_help_json_and_errors():
    h = subprocess.run([CLI, "hydro", "cylinder", "--help"], capture_output=True, text=True)
    assert h.returncode == 0
    for fragment in ["--radius", "[m]", "--omega", "[rad/s]", "--modes", "netcdf"]:
        assert fragment in h.stdout
    base = [CLI, "hydro", "cylinder", "--radius", "1", "--draft", "0.5", "--depth", "2", "--omega", "1,2", "--modes", "10"]
    j = subprocess.run(base + ["--format", "json"], capture_output=True, text=True)
    assert j.returncode == 0, j.stderr
    d = json.loads(j.stdout)
    am = np.array(d["data_vars"]["added_mass"]["data"])
    assert am.shape == (2, 3, 3)
    r = nami.hydro.TruncatedCylinderSolver(radius=1.0, draft=0.5, depth=2.0, modes=10).solve(2.0)
    assert am[1, 1, 1] == pytest.approx(r.added_mass[1, 1], rel=1e-12)
    bad = subprocess.run([CLI, "hydro", "cylinder", "--radius", "1", "--draft", "2.5", "--depth", "2", "--omega", "1"],
                         capture_output=True, text=True)
    assert bad.returncode != 0 and "draft" in bad.stderr
