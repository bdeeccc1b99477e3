"""Side by side, in one process: nami (Python binding) against peers on issue 2's tasks.

1. Sea-state parameters of a 1000-point spectrum: nami.spectra.parameters_from_table vs wavespectra
   (hs, tp, tm01, tm02 of a SpecArray).
2. 1e6 dispersion roots: nami.waves.wavenumber vs scipy.optimize.newton (vectorised), vs the
   scalar scipy Newton that capytaine calls per problem (timed on 1e4 and scaled), and vs
   wavespectra's explicit Chen & Thomson approximation (with its accuracy).

Run: bench/setup_peers.sh; PYTHONPATH=build/python .venv-bench/bin/python bench/spectra_peers.py
"""
import time
import timeit

import numpy as np
import scipy.optimize
import xarray as xr

import nami
import wavespectra  # noqa: F401  (registers the .spec accessor)
from wavespectra.core.utils import wavenuma

G = 9.80665


def best_of(fn, repeat=7, number=1):
    return min(timeit.repeat(fn, repeat=repeat, number=number)) / number


def spectrum_parameters():
    omega = np.linspace(0.05, 5.0, 1000)
    s = nami.spectra.JonswapSpectrum(4.0, 10.0, 3.3)
    density = s.density(omega)
    freq = omega / (2 * np.pi)
    efth = xr.DataArray(density * 2 * np.pi, coords={"freq": freq}, dims=["freq"], name="efth")

    def with_nami():
        # Both add an omega^-5 tail above the last frequency (wavespectra's hs(tail=True) default).
        return nami.spectra.parameters_from_table(omega, nami.spectra.JonswapSpectrum(4.0, 10.0, 3.3).density(omega),
                                                  tail_exponent=5.0)

    def with_wavespectra():
        return (float(efth.spec.hs()), float(efth.spec.tp()), float(efth.spec.tm01()), float(efth.spec.tm02()))

    t_nami = best_of(with_nami, number=20)
    t_ws = best_of(with_wavespectra, number=5)
    p = with_nami()
    ws = with_wavespectra()
    print(f"1000-point spectrum parameters: nami {t_nami*1e6:.0f} us (incl. building the JONSWAP), "
          f"wavespectra {t_ws*1e6:.0f} us, ratio {t_ws/t_nami:.1f}")
    print(f"   hs {p['hs']:.6f} vs {ws[0]:.6f}; tp {p['tp']:.4f} vs {ws[1]:.4f}; "
          f"tm01 {p['tm01']:.6f} vs {ws[2]:.6f}; tm02 {p['tm02']:.6f} vs {ws[3]:.6f}")
    exact = s.parameters()  # closed-form / adaptive moments of the continuous JONSWAP to infinity
    print(f"   exact: hs {exact['hs']:.6f}, tm01 {exact['tm01']:.6f}, tm02 {exact['tm02']:.6f} "
          f"(wavespectra's tm01/tm02 carry no tail)")


def dispersion():
    h = 30.0
    omega = np.linspace(0.01, 10.0, 1_000_000)
    t_nami = best_of(lambda: nami.waves.wavenumber(omega, h), repeat=5)
    k = nami.waves.wavenumber(omega, h)
    residual = np.max(np.abs(omega**2 - G * k * np.tanh(k * h)) / omega**2)

    def scipy_vectorised():
        return scipy.optimize.newton(lambda k: G * k * np.tanh(k * h) - omega**2, omega**2 / G,
                                     fprime=lambda k: G * np.tanh(k * h) + G * k * h / np.cosh(k * h) ** 2,
                                     tol=1e-14, maxiter=100)

    t_scipy = best_of(scipy_vectorised, repeat=3)
    k_scipy = scipy_vectorised()
    sub = omega[:: 100]  # 1e4 frequencies for the scalar loop
    def capytaine_style():
        return [scipy.optimize.newton(lambda k: k * np.tanh(k * h) - w**2 / G, x0=1.0) for w in sub]
    t_scalar = best_of(capytaine_style, repeat=3) * 100
    t_chen = best_of(lambda: wavenuma(omega / (2 * np.pi), h), repeat=5)
    k_chen = wavenuma(omega / (2 * np.pi), h)
    print(f"1e6 dispersion roots: nami {t_nami*1e3:.1f} ms (max relative residual {residual:.1e})")
    print(f"   scipy.optimize.newton vectorised {t_scipy*1e3:.1f} ms, ratio {t_scipy/t_nami:.1f}, "
          f"max |k - k_nami|/k {np.max(np.abs(k_scipy - k) / k):.1e}")
    print(f"   scalar scipy newton per frequency (capytaine's way), scaled from 1e4: {t_scalar:.1f} s, "
          f"ratio {t_scalar/t_nami:.0f}")
    print(f"   wavespectra Chen & Thomson approximation {t_chen*1e3:.1f} ms, ratio {t_chen/t_nami:.2f}, "
          f"max relative error {np.max(np.abs(k_chen - k) / k):.1e}")


if __name__ == "__main__":
    print("nami", nami.__version__, "| numpy", np.__version__, "| scipy", scipy.__version__,
          "| wavespectra", wavespectra.__version__, "|", time.strftime("%Y-%m-%d"))
    spectrum_parameters()
    dispersion()
