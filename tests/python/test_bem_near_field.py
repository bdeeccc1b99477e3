"""nami.hydro.bem(near_field=True) and `nami hydro bem --near-field --format wamit`: the near-field drift's layout
and its agreement with the far field in surge (docs/verification.md, "Issue 10: near-field drift"), and the WAMIT
files' layout (WAMIT User Manual v7, chapter 4)."""
import math
import os
import subprocess

import numpy as np
import pytest

import nami
from nami import hydro

CLI = os.environ.get("NAMI_CLI")


def test_near_field_drift_layout_and_far_field_agreement():
    a, rho, g = 1.0, 1000.0, 9.81
    volume = 2 * math.pi * a ** 3 / 3
    ds = hydro.bem([0.0, math.sqrt(g / a)], [0.0], body="hemisphere:1.0", panel_size=0.3, rho=rho, g=g,
                   mass=rho * volume, cog=(0.0, 0.0, -0.3), gyradius=(0.5, 0.5, 0.6), near_field=True)
    assert ds.attrs["hull_velocity"] == "gradient" and ds.attrs["self_term"] == "flux"
    ds_sources = hydro.bem([0.0, math.sqrt(g / a)], [0.0], body="hemisphere:1.0", panel_size=0.3, rho=rho, g=g, near_field=True,
                           hull_velocity="sources")
    assert ds_sources.attrs["hull_velocity"] == "sources"
    with pytest.raises(nami.InvalidArgument, match='hull_velocity must be "auto", "gradient" or "sources", got "pv"'):
        hydro.bem([1.0], [0.0], body="hemisphere:1.0", panel_size=0.5, near_field=True, hull_velocity="pv")
    for name, far in (("drift_force_near_field_fixed", "drift_force_fixed"),):
        v = ds[name]
        assert v.dims == ("omega", "wave_direction", "influenced_dof")
        assert "N/m^2" in v.attrs["units"] and "N m/m^2" in v.attrs["units"]
        assert np.isnan(v.values[0]).all()  # omega = 0: not computed
        surge = float(v.sel(influenced_dof="Surge")[1, 0])
        # fixed, 144 panels, lid auto, flux self term: measured +0.48 % with the hull velocity from the potential's
        # gradient (hull_velocity "auto" here), +3.15 % with the sources' velocity (docs/verification.md "The velocity on
        # the hull"); bound + a tenth
        assert surge == pytest.approx(float(ds[far][1, 0, 0]), rel=0.0053)
        assert abs(float(ds_sources[name].sel(influenced_dof="Surge")[1, 0]) / float(ds[far][1, 0, 0]) - 1) > 0.03
        assert abs(float(v.sel(influenced_dof="Sway")[1, 0])) < 1e-6 * abs(surge)
    assert ds["drift_force_near_field"].dims == ("omega", "wave_direction", "influenced_dof")
    plain = hydro.bem([1.0], [0.0], body="hemisphere:1.0", panel_size=0.5)
    assert "drift_force_near_field_fixed" not in plain


def test_floating_near_field_drift_against_far_field():
    """The freely floating hemisphere (G 0.3 m below the waterplane, pitch resonance well below K a = 2), no lid:
    near/far - 1 in surge measured +2.52 % at panel_size 0.3 (144 panels) and +1.72 % at 0.2 (256) with the hull
    velocity from the potential's gradient; -2.24 % and -0.03 % with the sources' velocity, which then levels at
    +1.4 % (docs/verification.md "The velocity on the hull"); bound the coarse value plus a tenth. Sway in beam seas
    is surge in head seas turned."""
    a, rho, g = 1.0, 1000.0, 9.81
    ds = hydro.bem([math.sqrt(2 * g / a)], [0.0, math.pi / 2], body="hemisphere:1.0", panel_size=0.3, rho=rho, g=g,
                   mass=rho * 2 * math.pi * a ** 3 / 3, cog=(0.0, 0.0, -0.3), gyradius=(0.71, 0.71, 0.77), near_field=True,
                   lid="off")
    near = ds["drift_force_near_field"]
    assert "freely floating" in near.attrs["description"]
    surge = float(near.sel(influenced_dof="Surge")[0, 0])
    assert surge == pytest.approx(float(ds["drift_force"][0, 0, 0]), rel=0.028)
    assert float(near.sel(influenced_dof="Sway")[0, 1]) == pytest.approx(surge, rel=1e-9)


@pytest.mark.skipif(not CLI, reason="NAMI_CLI is not set (the CLI was not built)")
def test_cli_wamit_files(tmp_path):
    prefix = tmp_path / "hemi"
    r = subprocess.run([CLI, "hydro", "bem", "--body", "hemisphere:1", "--panel-size", "0.5", "--g", "9.81", "--rho", "1000",
                        "--omega", "0,2,inf", "--headings-deg", "0", "--mass", "2094.4", "--cog", "0,0,-0.3",
                        "--gyradius", "0.5,0.5,0.6", "--near-field", "--format", "wamit", "--ulen", "2", "-o", str(prefix)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    for extension in (".1", ".2", ".3", ".4", ".8", ".hst"):
        assert (tmp_path / ("hemi" + extension)).exists(), extension
    nine = [line.split() for line in (tmp_path / "hemi.9").read_text().splitlines()]  # .9 of the floating body
    assert len(nine) == 6 and all(len(x) == 8 for x in nine)
    one = [line.split() for line in (tmp_path / "hemi.1").read_text().splitlines()]
    assert [float(x[0]) for x in one[::36]] == [-1.0, pytest.approx(math.pi), 0.0]  # PER: omega = 0, 2, inf
    assert len(one[0]) == 4 and len(one[36]) == 5
    fixed = tmp_path / "fixed"
    r = subprocess.run([CLI, "hydro", "bem", "--body", "hemisphere:1", "--panel-size", "0.5", "--omega", "2", "--near-field",
                        "--format", "wamit", "-o", str(fixed)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    nine = [line.split() for line in (tmp_path / "fixed.9").read_text().splitlines()]
    assert len(nine) == 6 and all(len(x) == 8 for x in nine)
    # --hull-velocity sources (the velocity before the potential's gradient): another near field, the same far field
    r = subprocess.run([CLI, "hydro", "bem", "--body", "hemisphere:1", "--panel-size", "0.5", "--omega", "2", "--near-field",
                        "--hull-velocity", "sources", "--format", "wamit", "-o", str(tmp_path / "sources")], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "sources.9").read_text() != (tmp_path / "fixed.9").read_text()
    assert (tmp_path / "sources.8").read_text() == (tmp_path / "fixed.8").read_text()
    bad = subprocess.run([CLI, "hydro", "bem", "--body", "hemisphere:1", "--panel-size", "0.5", "--omega", "1",
                          "--format", "wamit"], capture_output=True, text=True)
    assert bad.returncode != 0 and "-o PREFIX" in bad.stderr
