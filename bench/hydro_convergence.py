"""Convergence tables of the region-matching solver (docs/verification.md, "Region-matching hydrodynamics").

Run with the project venv against the build tree:
    PYTHONPATH=build/python .venv/bin/python bench/hydro_convergence.py
Prints markdown tables: relative error of added mass, damping, |R| and drift force against a tight
reference, in the number of modes, for the Galerkin matching with edge functions and for the paper's
classical eigenfunction matching; the exterior terms of the inner sums; and the near-field drift.
"""
import math

import numpy as np

from nami import hydro

CASES = [
    # name, half beam, draft, depth, g, rho, omega
    ("paper head sea, kappa_A = 1.0", 0.65, 0.2235, 1.08, 9.8, 1000.0, math.sqrt(2 * 9.8 * 1.0 / 1.30)),
    ("paper beam sea, kappa_A = 0.4", 0.325, 0.2235, 1.08, 9.8, 1000.0, math.sqrt(2 * 9.8 * 0.4 / 0.65)),
    ("b = 1, d = 0.5, h = 2, omega = 2", 1.0, 0.5, 2.0, 9.81, 1025.0, 2.0),
]


def quantities(r, depth):
    drift = hydro.drift_force_far_field(r.reflection, r.transmission, r.wavenumber, depth)  # fixed body, far field
    return np.array([r.added_mass[0, 0], r.added_mass[1, 1], r.added_mass[2, 2], r.radiation_damping[0, 0],
                     r.radiation_damping[1, 1], r.radiation_damping[2, 2], drift, abs(r.reflection)])


def relative(a, ref):
    out = np.abs(a - ref) / np.abs(ref)
    out[-1] = abs(a[-1] - ref[-1])  # |R| absolute
    return out


def table_modes(case):
    name, b, d, h, g, rho, w = case
    ref = quantities(hydro.RectangleSolver(b, d, h, g=g, rho=rho, modes=48, exterior_terms=2048).solve(w), h)
    print(f"\n#### {name} (h - d)/b = {(h - d) / b:.2f}: relative error against Galerkin P = 48, M = 2048")
    print("| method | modes | A11 | A22 | A33 | B11 | B22 | B33 | drift (far field) | abs(R) (absolute) | worst |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    four = {}
    for P in [1, 2, 3, 4, 6, 8, 12, 16, 24, 32]:
        e = relative(quantities(hydro.RectangleSolver(b, d, h, g=g, rho=rho, modes=P, exterior_terms=2048).solve(w), h), ref)
        print(f"| galerkin | P = {P} | " + " | ".join(f"{x:.1e}" for x in e) + f" | {e.max():.1e} |")
        if e.max() < 5e-5 and "galerkin" not in four:
            four["galerkin"] = P
    for N in [8, 16, 32, 64, 128, 256, 512]:
        e = relative(quantities(hydro.RectangleSolver(b, d, h, g=g, rho=rho, method="classical", modes=N).solve(w), h), ref)
        M = round(N * h / (h - d)) + 2
        print(f"| classical | N = {N} (M + 1 = {M}) | " + " | ".join(f"{x:.1e}" for x in e) + f" | {e.max():.1e} |")
        if e.max() < 5e-5 and "classical" not in four:
            four["classical"] = N
    print(f"\n4 significant digits (worst < 5e-5): galerkin P = {four.get('galerkin', '> 32')}, "
          f"classical N = {four.get('classical', '> 512')}")


def table_exterior(case):
    name, b, d, h, g, rho, w = case
    ref = quantities(hydro.RectangleSolver(b, d, h, g=g, rho=rho, modes=16, exterior_terms=8192).solve(w), h)
    print(f"\n#### {name}: exterior terms M of the inner sums (P = 16), relative error against M = 8192")
    print("| M | A11 | A22 | A33 | B11 | B22 | B33 | drift | abs(R) | worst |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for M in [8, 16, 32, 64, 128, 256, 512, 1024]:
        e = relative(quantities(hydro.RectangleSolver(b, d, h, g=g, rho=rho, modes=16, exterior_terms=M).solve(w), h), ref)
        print(f"| {M} | " + " | ".join(f"{x:.1e}" for x in e) + f" | {e.max():.1e} |")


def table_near_field(case):
    name, b, d, h, g, rho, w = case
    print(f"\n#### {name}: fixed-body drift force, near field (mean pressure on the sides) against far field")
    print("| P | far field [N/m per m^2] | near field | relative difference |")
    print("|---|---|---|---|")
    for P in [4, 8, 16, 24, 32, 40, 48]:
        r = hydro.RectangleSolver(b, d, h, g=g, rho=rho, modes=P, exterior_terms=512).solve(w)
        far = hydro.drift_force_far_field(r.reflection, r.transmission, r.wavenumber, h, g, rho)
        near = r.drift_force_near_field(0, 24)
        print(f"| {P} | {far:.8g} | {near:.8g} | {near / far - 1:.2e} |")


if __name__ == "__main__":
    for case in CASES:
        table_modes(case)
    table_exterior(CASES[0])
    table_near_field(CASES[0])
    table_near_field(CASES[2])
