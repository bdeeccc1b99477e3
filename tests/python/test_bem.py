"""nami.hydro.bem: the 3-D panel method through Python (capytaine's layout, limits, errors)."""
import math

import numpy as np
import pytest

import nami
from nami import hydro


def test_hemisphere_limits_layout_and_symmetry():
    a, rho = 1.0, 1000.0
    ds = hydro.bem([0.0, float("inf")], [0.0], body="hemisphere:1.0", panel_size=0.4, rho=rho, g=9.81)
    assert list(ds.radiating_dof.values) == ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]
    assert ds.added_mass.dims == ("omega", "radiating_dof", "influenced_dof")
    assert ds.excitation_force.dims == ("omega", "wave_direction", "influenced_dof")
    assert np.iscomplexobj(ds.excitation_force.values)
    assert math.isinf(float(ds.omega[1]))
    half_sphere = rho * math.pi * a ** 3 / 3  # double body = sphere: surge at omega = 0, heave at omega = inf
    surge0 = float(ds.added_mass.sel(radiating_dof="Surge", influenced_dof="Surge")[0])
    heave_inf = float(ds.added_mass.sel(radiating_dof="Heave", influenced_dof="Heave")[1])
    # with the flux self term constant panels converge at second order, from below on the inscribed polyhedron
    # (docs/verification.md "The self term"): measured -3.3 % and -5.9 % on this coarse mesh (64 panels); bounds + a tenth
    assert 0.963 < surge0 / half_sphere < 1.0
    assert 0.935 < heave_inf / half_sphere < 1.0
    # Froude-Krylov heave at omega = 0 is the hydrostatic force rho g A_WP of the polygonal waterplane
    fk = complex(ds.Froude_Krylov_force.sel(influenced_dof="Heave")[0, 0])
    assert fk.real > 0.9 * rho * 9.81 * math.pi * a * a
    A = ds.added_mass.values[0]
    assert np.allclose(A, A.T, atol=0.03 * abs(A).max())


def test_bad_input_raises_invalid_argument():
    with pytest.raises(nami.InvalidArgument, match="omega"):
        hydro.bem([-1.0], body="hemisphere:1.0", panel_size=0.5)
    with pytest.raises(nami.InvalidArgument, match="panel_size"):
        hydro.bem([0.0], body="hemisphere:1.0", panel_size=0.0)
    with pytest.raises(nami.InvalidArgument, match="body"):
        hydro.bem([0.0], body="cone:1", panel_size=0.5)
    with pytest.raises(nami.InvalidArgument, match="exactly one"):
        hydro.bem([0.0])
    with pytest.raises(ValueError):
        hydro.bem([0.0], body="hemisphere:1.0", panel_size=0.5, lid="maybe")
    with pytest.raises(nami.InvalidArgument, match=r"lid_depth \[m\]"):
        hydro.bem([1.0], body="hemisphere:1.0", panel_size=0.5, lid="on", lid_depth=-0.1)


def test_lid_depth_moves_the_lid_and_leaves_the_exterior_solution():
    # At a regular frequency (K a = 1; the hemisphere's first irregular frequency is near K a = 2.9) the exterior
    # solution is unique, so a lid at any depth inside the body changes the coefficients by the discretisation only
    # (docs/verification.md "Issue 10: the lid's depth": 1-2 % at this mesh); the depth must reach the solver.
    w = math.sqrt(9.81)
    free = hydro.bem([w], [0.0], body="hemisphere:1.0", panel_size=0.3, rho=1000.0, g=9.81, lid="off")
    shallow, deep = (hydro.bem([w], [0.0], body="hemisphere:1.0", panel_size=0.3, rho=1000.0, g=9.81, lid="on", lid_depth=d)
                     for d in (0.02, 0.15))
    for ds in (shallow, deep):
        for dof in ("Surge", "Heave"):
            for name in ("added_mass", "radiation_damping"):
                value = float(ds[name].sel(radiating_dof=dof, influenced_dof=dof)[0])
                reference = float(free[name].sel(radiating_dof=dof, influenced_dof=dof)[0])
                assert abs(value / reference - 1) < 0.04, (name, dof)
    assert not np.allclose(shallow.added_mass.values, deep.added_mass.values, rtol=1e-4)


def test_drift_force_fields_layout_units_and_optical_theorem():
    # Floating hemisphere a = 1 m, K a = 1, head seas: far-field mean drift of the fixed and the floating body.
    # Optical theorem (no lid: energy is conserved to round-off, docs/verification.md "Issue 10: drift forces"):
    # the drift along the wave is positive, and an axisymmetric body feels none across it and no yaw moment.
    a, rho, g = 1.0, 1000.0, 9.81
    volume = 2 * math.pi * a ** 3 / 3
    ds = hydro.bem([0.0, math.sqrt(g / a)], [0.0], body="hemisphere:1.0", panel_size=0.4, rho=rho, g=g, lid="off",
                   mass=rho * volume, cog=(0.0, 0.0, -0.3), gyradius=(0.5, 0.5, 0.6))
    for name in ("drift_force_fixed", "drift_force"):
        v = ds[name]
        assert v.dims == ("omega", "wave_direction", "drift_dof")
        assert "N/m^2" in v.attrs["units"]
        assert not np.iscomplexobj(v.values)
        assert np.isnan(v.values[0]).all()  # omega = 0: not computed
        surge, sway, yaw = v.values[1, 0]
        assert surge > 0
        assert abs(sway) < 1e-6 * surge and abs(yaw) < 1e-3 * surge * a
    assert list(ds.drift_dof.values) == ["Surge", "Sway", "Yaw"]
    # the floating body's motions change the drift
    assert float(ds.drift_force[1, 0, 0]) != pytest.approx(float(ds.drift_force_fixed[1, 0, 0]), rel=1e-3)


def test_symmetry_keyword_gives_the_whole_mesh_results():
    # the parity decomposition on the planes x = 0 and y = 0 is exact: same coefficients to round-off
    kwargs = dict(body="box:2,1.5,0.8", panel_size=0.4, rho=1000.0, g=9.81, rotation_centre=(0.2, -0.1, -0.3))
    sym = hydro.bem([1.5], [0.0, 0.5], symmetry="auto", **kwargs)
    full = hydro.bem([1.5], [0.0, 0.5], symmetry="off", **kwargs)
    for name in ["added_mass", "radiation_damping", "excitation_force"]:
        a, b = sym[name].values, full[name].values
        assert np.max(np.abs(a - b)) < 1e-10 * np.max(np.abs(b)), name
    with pytest.raises(nami.InvalidArgument, match="symmetry"):
        hydro.bem([1.0], body="hemisphere:1.0", panel_size=0.5, symmetry="yes")


def test_edge_grading_keyword_keeps_the_panels_and_checks_its_range():
    # The same panel count and planes, different panels; the box's volume (heave restoring-free check: the
    # Froude-Krylov heave force at omega = 0 is rho g times the exact waterplane area, 8 m^2, either way).
    rho, g = 1000.0, 9.81
    runs = {e: hydro.bem([0.0], [0.0], body="box:4,2,1", panel_size=0.5, edge_grading=e, rho=rho, g=g, lid="off")
            for e in (0.0, 1.0)}
    assert runs[0.0].attrs["panels"] == runs[1.0].attrs["panels"]
    for ds in runs.values():
        fk = complex(ds.Froude_Krylov_force.sel(influenced_dof="Heave")[0, 0])
        assert fk.real == pytest.approx(rho * g * 8.0, rel=1e-9)
    a0 = float(runs[0.0].added_mass.sel(radiating_dof="Surge", influenced_dof="Surge")[0])
    a1 = float(runs[1.0].added_mass.sel(radiating_dof="Surge", influenced_dof="Surge")[0])
    assert a0 != a1
    for bad in (-0.5, 1.5, float("nan")):
        with pytest.raises(nami.InvalidArgument, match="edge_grading"):
            hydro.bem([0.0], body="box:4,2,1", panel_size=0.5, edge_grading=bad)
