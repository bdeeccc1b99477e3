"""Convergence of nami's truncated-cylinder reference (issue 10, part cylref; docs/verification.md "Issue 10 (cylref)").

nami.hydro.TruncatedCylinderSolver(a, T, h, modes=N, matching=..., edge_functions=P) for a = 1 m, T = 0.5 m, h = 2 m
(the panel-method study's cylinder), rho = 1025, g = 9.81, about the waterline centre: every coefficient (A, B for
surge, heave, pitch and the surge-pitch coupling; |X| surge, heave, pitch) for N = 10 .. 320 gap modes with the
classical mode matching and with the Galerkin matching in edge functions, and for P = 1 .. 16 edge functions. Printed
as relative differences from the finest Galerkin solution (N = 320, P = 16), with the time per frequency.

Run (after building _core):
  PYTHONPATH=build/python .venv/bin/python bench/cylinder_eigenfunction_convergence.py [--omegas 1,2,3]
"""
import argparse
import time

import numpy as np

from nami import hydro

G, RHO = 9.81, 1025.0
RADIUS, DRAFT, DEPTH = 1.0, 0.5, 2.0
INDEX = {"S": 0, "H": 1, "P": 2}
PAIRS = ["SS", "HH", "PP", "SP"]
NAMES = [f"A {p}" for p in PAIRS] + [f"B {p}" for p in PAIRS] + [f"|X| {i}" for i in "SHP"]


def quantities(omega, **options):
    solver = hydro.TruncatedCylinderSolver(RADIUS, DRAFT, DEPTH, g=G, rho=RHO, **options)
    t0 = time.perf_counter()
    r = solver.solve(omega)
    ms = 1e3 * (time.perf_counter() - t0)
    A, B, X = np.asarray(r.added_mass), np.asarray(r.radiation_damping), np.asarray(r.excitation_force)
    values = [A[INDEX[p[0]], INDEX[p[1]]] for p in PAIRS] + [B[INDEX[p[0]], INDEX[p[1]]] for p in PAIRS]
    values += [abs(X[INDEX[i]]) for i in "SHP"]
    return np.array(values), ms


def table(label, rows, best):
    print(f"| {label} | " + " | ".join(NAMES) + " | time [ms] |")
    print("|---|" + "---|" * (len(NAMES) + 1))
    for name, (values, ms) in rows:
        cells = [f"{abs(v / b - 1):.1e}" for v, b in zip(values, best)]
        print(f"| {name} | " + " | ".join(cells) + f" | {ms:.2f} |")
    print()


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--omegas", default="1,2,3")
    args = p.parse_args()
    modes = [10, 20, 40, 80, 160, 320]
    for omega in [float(w) for w in args.omegas.split(",")]:
        quantities(omega, modes=10)  # warm the caches of the universal sums
        best, _ = quantities(omega, modes=320, edge_functions=16)
        print(f"omega = {omega} rad/s; best (galerkin N = 320, P = 16): " +
              ", ".join(f"{n} = {v:.7g}" for n, v in zip(NAMES, best)) + "\n")
        table("classical N", [(str(n), quantities(omega, modes=n, matching="classical")) for n in modes], best)
        table("galerkin N (P = 8)", [(str(n), quantities(omega, modes=n)) for n in modes], best)
        table("galerkin P (N = 320)", [(str(q), quantities(omega, modes=320, edge_functions=q)) for q in [1, 2, 4, 6, 8, 12]], best)


if __name__ == "__main__":
    main()
