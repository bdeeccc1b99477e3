"""nami.hydro: the region-matching solver through Python (identities, layout, errors)."""
import math

import numpy as np
import pytest

import nami
from nami import hydro


@pytest.fixture(scope="module")
def solver():
    return hydro.RectangleSolver(half_beam=1.0, draft=0.5, depth=2.0, g=9.81, rho=1025.0, reference_y=-0.1)


def test_one_frequency_identities(solver):
    r = solver.solve(2.0)
    assert abs(r.reflection) ** 2 + abs(r.transmission) ** 2 == pytest.approx(1.0, abs=1e-12)
    np.testing.assert_allclose(r.added_mass, r.added_mass.T, rtol=0, atol=1e-9 * abs(r.added_mass).max())
    np.testing.assert_allclose(r.excitation_force, r.haskind_excitation_force, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(r.Froude_Krylov_force + r.diffraction_force, r.excitation_force, rtol=1e-12, atol=1e-9)
    # damping from the radiated energy flux, rho g c_g (|A+|^2 + |A-|^2) / omega^2
    cg = nami.waves.group_velocity(2.0, 2.0, 9.81)
    flux = 1025.0 * 9.81 * cg * (abs(r.radiated_plus) ** 2 + abs(r.radiated_minus) ** 2) / 4.0
    np.testing.assert_allclose(np.diag(r.radiation_damping), flux, rtol=1e-10)
    assert r.convergence["converged"] and r.convergence["estimate"] <= 1e-6


def test_sweep_layout_and_xarray(solver):
    omega = np.array([0.8, 1.6, 2.4])
    ds = solver.sweep(omega, kg=0.3, mooring=np.diag([1e3, 0.0, 0.0]), near_field=True, points=[(2.0, 0.0), (1.0, -0.3)])
    assert ds["added_mass"].shape == (3, 3, 3)
    assert ds["excitation_force"].shape == (3, 2, 3) and ds["excitation_force"].dtype == np.complex128
    assert ds["pressure"].shape == (3, 2, 2)
    total = abs(ds["total_reflection"]) ** 2 + abs(ds["total_transmission"]) ** 2
    np.testing.assert_allclose(total, 1.0, atol=1e-11)  # no external damping: the floating body conserves energy
    np.testing.assert_allclose(ds["drift_force_near_field"], ds["drift_force_fixed"], rtol=2e-4)
    # On the free surface the elevation is the pressure over rho g
    np.testing.assert_allclose(ds["free_surface_elevation"][:, :, 0], ds["pressure"][:, :, 0] / (1025.0 * 9.81), rtol=1e-14)
    assert np.isnan(ds["free_surface_elevation"][:, :, 1]).all()
    x = hydro.to_xarray(ds)
    assert x["added_mass"].dims == ("omega", "radiating_dof", "influenced_dof")
    assert x["excitation_force"].dims == ("omega", "wave_direction", "influenced_dof")
    assert x["raos"].dims == ("omega", "wave_direction", "radiating_dof")
    assert list(x["radiating_dof"].values) == ["Surge", "Heave", "Pitch"]
    assert x["wave_direction"].values[1] == pytest.approx(math.pi)
    r = solver.solve(1.6)
    assert float(x["added_mass"].sel(omega=1.6, radiating_dof="Pitch", influenced_dof="Surge")) == r.added_mass[0, 2]


def test_paper_case_and_phase_coefficient():
    case = hydro.nagasaki1982_case(6)
    assert case["half_beam"] == 0.325 and case["depth"] == 1.08
    cols = case["printed_columns"]
    printed = case["printed"]
    ct = [hydro.phase_difference_coefficient(math.radians(r[cols.index("eps_y_deg")]), math.radians(r[cols.index("eps_x_deg")]))
          for r in printed]
    np.testing.assert_allclose(ct, printed[:, cols.index("C_T")], atol=5e-4 + 1e-12)
    s = hydro.RectangleSolver(case["half_beam"], case["draft"], case["depth"], g=case["g"], rho=case["rho"])
    row = hydro.paper_row(s.solve(math.sqrt(2 * 9.8 * 0.2 / 0.65)), s)
    assert row["kappa_A"] == pytest.approx(0.2, rel=1e-12)
    assert row["m_H"] > 0 and 0 <= row["C_T"] <= 1


def test_potential_far_field_is_the_transmitted_wave(solver):
    r = solver.solve(2.0)
    x = 80.0
    amplitude = -1j * 9.81 / 2.0
    assert r.potential("diffraction", 0, x, 0.0) == pytest.approx(amplitude * r.transmission * np.exp(1j * r.wavenumber * x), abs=1e-9)


@pytest.mark.parametrize("kwargs,fragment", [
    (dict(half_beam=1.0, draft=2.0, depth=2.0), "draft [m] must be < depth"),
    (dict(half_beam=0.0, draft=0.5, depth=2.0), "half_beam [m] must be > 0"),
    (dict(half_beam=float("nan"), draft=0.5, depth=2.0), "got nan"),
    (dict(half_beam=1.0, draft=0.5, depth=float("inf")), "depth [m] must be finite"),
    (dict(half_beam=1.0, draft=0.5, depth=2.0, method="bem"), "method [-] must be galerkin or classical"),
    (dict(half_beam=1.0, draft=0.5, depth=2.0, tolerance=0.0), "tolerance [-]"),
])
def test_bad_input_raises_invalid_argument(kwargs, fragment):
    with pytest.raises(nami.InvalidArgument, match=None) as error:
        hydro.RectangleSolver(**kwargs)
    assert fragment in str(error.value)
    assert isinstance(error.value, ValueError)


def test_bad_frequency_and_points(solver):
    with pytest.raises(nami.InvalidArgument, match="omega"):
        solver.solve(0.0)
    with pytest.raises(nami.InvalidArgument, match="omega"):
        solver.solve(float("nan"))
    r = solver.solve(1.0)
    with pytest.raises(nami.InvalidArgument, match="inside the body"):
        r.potential("radiation", 1, 0.0, -0.2)
    with pytest.raises(nami.InvalidArgument, match="mooring must be a 3 x 3"):
        solver.sweep([1.0], mooring=[1.0, 2.0])
    with pytest.raises(nami.InvalidArgument, match="points"):
        solver.sweep([1.0], points=[1.0, 2.0, 3.0])
    with pytest.raises(nami.InvalidArgument, match="problem"):
        r.potential("scattering", 0, 3.0, -1.0)
    with pytest.raises(nami.InvalidArgument, match="relations"):
        hydro.paper_row(r, solver, "exact")
    with pytest.raises(nami.InvalidArgument, match="table"):
        hydro.nagasaki1982_case(7)
    with pytest.raises(nami.InvalidArgument, match="kg"):
        solver.sweep([1.0], kg=float("inf"))


def test_no_convergence_is_a_numerical_error():
    s = hydro.RectangleSolver(1.0, 0.5, 2.0, tolerance=1e-10, max_modes=6)
    with pytest.raises(nami.NumericalError, match="no convergence"):
        s.solve(2.0)
