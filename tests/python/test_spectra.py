import math

import numpy as np
import pytest

import nami
from nami import spectra


def test_fukuda_table1_issc_mean_period():
    s = spectra.issc(4.0, 8.0, "mean")
    nd = s.nondimensional(4.0, 8.0)
    assert nd["P1"] == pytest.approx(0.1109, abs=1e-4)
    assert nd["Q1"] == pytest.approx(0.4435, abs=1e-4)
    assert nd["peak_ratio"] == pytest.approx(0.7718, abs=1e-4)
    assert nd["peak_value"] == pytest.approx(0.1160, abs=1e-4)
    assert s.parameters()["delta2"] == pytest.approx(0.153, abs=5e-4)


@pytest.mark.parametrize("family", spectra.family_names())
def test_every_family_gives_back_its_height(family):
    period_def = "mean" if family in ("darbyshire", "issc-darbyshire-peak") else "peak"
    s = spectra.spectrum(family, hs=3.0, period=9.0, period_def=period_def, depth=25.0)
    p = s.parameters()
    tol = 3e-3 if family == "darbyshire" else 1e-9
    assert p["hs"] == pytest.approx(3.0, rel=tol)
    # The density integrates to m0 on a fine grid (trapezoid with the omega^-p tail).
    w = np.linspace(0.05, 12.0, 4000)
    tail = s.tail_exponent if math.isfinite(s.tail_exponent) else None
    table = spectra.parameters_from_table(w, s.density(w), tail)
    assert table["hs"] == pytest.approx(p["hs"], rel=2e-4)


def test_density_vectorised_and_divergent_moment():
    s = spectra.issc(4.0, 8.0)
    w = np.array([[0.5, 0.6], [0.7, 0.8]])
    d = s.density(w)
    assert d.shape == (2, 2)
    assert d[0, 1] == pytest.approx(s.density(0.6))
    assert s.parameters()["moments"][4] is None
    with pytest.raises(nami.InvalidArgument, match="diverges"):
        s.moment(4)


def test_jonswap_gamma_one_is_pm_and_dnv_rule():
    j = spectra.JonswapSpectrum(3.0, 10.0, gamma=1.0)
    pm = spectra.issc(3.0, 10.0, "peak")
    w = np.linspace(0.3, 3.0, 100)
    np.testing.assert_allclose(j.density(w), pm.density(w), rtol=1e-12)
    j_dnv = spectra.spectrum("jonswap", hs=4.0, period=8.0, period_def="peak", gamma=None)
    assert j_dnv.gamma == pytest.approx(spectra.dnv_gamma(4.0, 8.0))


def test_spreading_weights_and_directional_spectrum():
    d = spectra.CosPowerSpreading(2)
    theta = np.radians(np.arange(-90, 91, 15))
    w = d.weights(theta)
    assert w.sum() == pytest.approx(1.0, abs=1e-15)
    s = spectra.issc(2.0, 7.0)
    omega = np.linspace(0.4, 2.0, 10)
    directions = np.linspace(0, 2 * np.pi, 72, endpoint=False)
    e = spectra.directional_spectrum(s, spectra.Cos2sSpreading(10.0), 0.5, omega, directions)
    assert e.shape == (10, 72)
    np.testing.assert_allclose(e.sum(axis=1) * (2 * np.pi / 72), s.density(omega), rtol=1e-9)


def test_bad_input():
    with pytest.raises(nami.InvalidArgument, match=r"hs \[m\] must be > 0"):
        spectra.issc(-1.0, 8.0)
    with pytest.raises(ValueError, match="family"):
        spectra.spectrum("nope", hs=1.0, period=8.0)
    with pytest.raises(ValueError, match="strictly increasing"):
        spectra.parameters_from_table([0.5, 0.4], [1.0, 1.0])
    with pytest.raises(ValueError, match="non-empty"):
        spectra.parameters_from_table([], [])
    with pytest.raises(ValueError, match="period definition"):
        spectra.issc(1.0, 8.0, "average")
    assert issubclass(nami.InvalidArgument, ValueError)


def test_tabulated_spectrum_returns_its_table_as_numpy_copies():
    # Regression: .omega / .values raised nanobind's "reference_internal policy" error.
    omega = [0.4, 0.6, 0.8, 1.2]
    density = [0.1, 0.9, 0.5, 0.05]
    t = spectra.TabulatedSpectrum(omega, density)
    w, s = t.omega, t.values
    assert isinstance(w, np.ndarray) and isinstance(s, np.ndarray)
    assert w.dtype == np.float64 and s.dtype == np.float64
    np.testing.assert_array_equal(w, omega)
    np.testing.assert_array_equal(s, density)
    w[0] = 99.0  # a copy: the spectrum is unchanged
    assert t.omega[0] == 0.4
    assert t.density(0.6) == pytest.approx(0.9, rel=1e-12)
