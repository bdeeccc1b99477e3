"""The 2-D section solver in finite depth against nami's region matching of the rectangle (issue 11, "2-D sections of
any shape ... deep and finite depth" and "a rectangle against nami's region matching within 0.5 %";
docs/verification.md "Issue 11: sections in finite depth").

The user path on both sides: nami.ship.section(y=, z=, omega=, depth=h) (Frank's close-fit method with the finite-depth
Green function of docs/theory/ship.md section 7) and nami.hydro.RectangleSolver(half_beam, draft, depth).solve(omega)
(Nagasaki 1982 by Galerkin matching, converged to 1e-7). Frames: the rectangle's x is the section's y, Surge = Sway,
Pitch = -Roll, beta = 0 is wave_direction +pi/2. Relative errors of A22, A33, B22, B33, A44 and |F2|, |F3| for
gaps (h - d)/d from 0.5 to 4 and k0 b from 0.25 to 3, per panel count; and the cost per frequency.

Run (after building _core):
  PYTHONPATH=build/python .venv/bin/python bench/ship_section_finite_depth.py [--panels 24,48,96]
"""
import argparse
import math
import time

import numpy as np

from nami import hydro, ship

G, RHO = 9.81, 1025.0
B, D = 1.0, 0.5  # half beam, draft [m]
KB = [0.25, 0.5, 1.0, 2.0, 3.0]
DEPTHS = [0.75, 1.0, 1.5, 2.5]  # gaps (h - d)/d = 0.5, 1, 2, 4


def rectangle_offsets(panels):
    """Keel -> bilge -> waterline; the solver divides the two segments to reach `panels` on the half contour."""
    return np.array([0.0, B, B]), np.array([-D, -D, 0.0])


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--panels", default="24,48,96")
    args = parser.parse_args()
    panels = [int(p) for p in args.panels.split(",")]
    y, z = rectangle_offsets(0)
    print("| h [m] | k0 b | panels | A22 | A33 | B22 | B33 | A44 | abs F2 | abs F3 | worst | ms per frequency |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for h in DEPTHS:
        solver = hydro.RectangleSolver(half_beam=B, draft=D, depth=h, g=G, rho=RHO, tolerance=1e-7)
        for kb in KB:
            k0 = kb / B
            omega = math.sqrt(G * k0 * math.tanh(k0 * h))
            r = solver.solve(omega)
            ref_a, ref_b = np.asarray(r.added_mass), np.asarray(r.radiation_damping)
            ref_f = np.asarray(r.excitation_force)[0]
            for n in panels:
                t = time.perf_counter()
                ds = ship.section(y=y, z=z, omega=[omega], depth=h, g=G, rho=RHO, min_panels=n)
                ms = 1e3 * (time.perf_counter() - t)
                a, bb = ds.added_mass.values[0], ds.radiation_damping.values[0]
                f = ds.excitation_force.values[0, 0]
                errs = [a[0, 0] / ref_a[0, 0] - 1, a[1, 1] / ref_a[1, 1] - 1, bb[0, 0] / ref_b[0, 0] - 1, bb[1, 1] / ref_b[1, 1] - 1,
                        a[2, 2] / ref_a[2, 2] - 1, abs(f[0]) / abs(ref_f[0]) - 1, abs(f[1]) / abs(ref_f[1]) - 1]
                cells = " | ".join(f"{100 * e:+.3f} %" for e in errs)
                print(f"| {h} | {kb} | {n} | {cells} | {100 * max(abs(e) for e in errs):.3f} % | {ms:.0f} |")


if __name__ == "__main__":
    main()
