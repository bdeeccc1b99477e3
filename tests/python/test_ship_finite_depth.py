"""nami.ship.section and `nami ship section --depth H` in finite depth: the rectangle against nami's region matching
(nami.hydro.RectangleSolver) in the same depth, the same numbers through the CLI, and the depth's errors."""
import json
import math
import os
import subprocess

import numpy as np
import pytest

import nami
from nami import hydro, ship

CLI = os.environ.get("NAMI_CLI")
needs_cli = pytest.mark.skipif(not CLI, reason="NAMI_CLI is not set (the CLI was not built)")
B, D, H, G, RHO = 1.0, 0.5, 1.0, 9.81, 1025.0
Y, Z = np.array([0.0, B, B]), np.array([-D, -D, 0.0])
OMEGA = math.sqrt(G * 1.0 * math.tanh(1.0 * H))  # k0 b = 1


def test_rectangle_against_region_matching():
    ds = ship.section(y=Y, z=Z, omega=[OMEGA], depth=H, g=G, rho=RHO, min_panels=48)
    ref = hydro.RectangleSolver(half_beam=B, draft=D, depth=H, g=G, rho=RHO, tolerance=1e-7).solve(OMEGA)
    a, b = np.asarray(ref.added_mass), np.asarray(ref.radiation_damping)
    heave = dict(radiating_dof="Heave", influenced_dof="Heave")
    sway = dict(radiating_dof="Sway", influenced_dof="Sway")
    assert float(ds.added_mass.sel(**heave)[0]) == pytest.approx(a[1, 1], rel=5e-3)
    assert float(ds.radiation_damping.sel(**heave)[0]) == pytest.approx(b[1, 1], rel=5e-3)
    assert float(ds.added_mass.sel(**sway)[0]) == pytest.approx(a[0, 0], rel=5e-3)
    assert float(ds.radiation_damping.sel(**sway)[0]) == pytest.approx(b[0, 0], rel=5e-3)
    assert ds.attrs["depth_m"] == H
    with pytest.raises(nami.InvalidArgument, match="depth"):
        ship.section(y=Y, z=Z, omega=[OMEGA], depth=0.4)  # the keel below the sea bed


@needs_cli
def test_cli_depth(tmp_path):
    path = tmp_path / "rect.csv"
    path.write_text("y [m],z [m]\n" + "".join(f"{y!r},{z!r}\n" for y, z in zip(Y.tolist(), Z.tolist())))
    r = subprocess.run([CLI, "ship", "section", "--offsets", str(path), "--depth", "1", "--omega", repr(OMEGA), "--g", "9.81",
                        "--panels", "24", "--format", "json"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    xr = pytest.importorskip("xarray")
    cli = xr.Dataset.from_dict(json.loads(r.stdout))
    assert float(cli.attrs["depth_m"]) == 1.0
    ds = ship.section(y=Y, z=Z, omega=[OMEGA], depth=H, g=9.81, rho=1025.0, min_panels=24)
    np.testing.assert_allclose(cli["added_mass"].values, ds.added_mass.values, rtol=1e-12)
    np.testing.assert_allclose(cli["radiation_damping"].values, ds.radiation_damping.values, rtol=1e-12)
    r = subprocess.run([CLI, "ship", "section", "--offsets", str(path), "--depth", "0.3", "--omega", "1"], capture_output=True, text=True)
    assert r.returncode == 2 and "depth" in r.stderr
