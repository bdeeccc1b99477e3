"""The panel method against nami's eigenfunction-matching solution of the truncated vertical cylinder in finite
depth (issue 10, "A truncated vertical cylinder in finite depth against nami's own eigenfunction-matching
solution ... within 0.5 %"; docs/verification.md "Issue 10: the panel method against the truncated cylinder").

The user path on both sides: nami.hydro.bem(body="cylinder:a,T", panel_size=h, depth=H, symmetry="auto",
lid=...) and nami.hydro.TruncatedCylinderSolver(a, T, H, modes=N, matching=...).solve(omega) (Galerkin matching in edge
functions by default, or the classical Yeung 1981 / Garrett 1971 matching; docs/theory/truncated_cylinder.md), both about the waterline centre, waves towards +x. Surge, heave and pitch
added mass and damping (diagonal and the surge-pitch coupling) and the exciting forces' magnitudes, relative
errors per mesh, and a first-order Richardson extrapolation in the panel size from the two finest meshes.

Run (after building _core):
  PYTHONPATH=build/python .venv/bin/python bench/bem_cylinder_eigenfunction.py [--panel-sizes 0.2,0.14,0.1,0.07]
      [--lid auto|on|off] [--modes 160] [--matching galerkin|classical] [--edge-grading 1]
--edge-grading g in [0, 1] grades the panels toward the bottom edge, the waterline and the rim at the same panel
count (nami.hydro.bem's edge_grading; docs/verification.md "Issue 10: panel grading toward sharp edges").
"""
import argparse
import math
import time

import numpy as np

from nami import hydro

G, RHO = 9.81, 1025.0
RADIUS, DRAFT, DEPTH = 1.0, 0.5, 2.0
OMEGAS = [1.0, 2.0, 3.0]
BEM_INDEX = {"Surge": 0, "Heave": 2, "Pitch": 4}
EF_INDEX = {"Surge": 0, "Heave": 1, "Pitch": 2}
PAIRS = [("Surge", "Surge"), ("Heave", "Heave"), ("Pitch", "Pitch"), ("Surge", "Pitch")]


def reference(modes, matching="galerkin"):
    solver = hydro.TruncatedCylinderSolver(RADIUS, DRAFT, DEPTH, g=G, rho=RHO, modes=modes, matching=matching)
    out = {}
    for w in OMEGAS:
        r = solver.solve(w)
        A, B, X = np.asarray(r.added_mass), np.asarray(r.radiation_damping), np.asarray(r.excitation_force)
        for i, j in PAIRS:
            out[(w, f"A {i[0]}{j[0]}")] = A[EF_INDEX[i], EF_INDEX[j]]
            out[(w, f"B {i[0]}{j[0]}")] = B[EF_INDEX[i], EF_INDEX[j]]
        for i in ("Surge", "Heave", "Pitch"):
            out[(w, f"|X| {i[0]}")] = abs(X[EF_INDEX[i]])
    return out


def panel_method(h, lid, grading=1.0):
    t0, c0 = time.perf_counter(), time.process_time()
    ds = hydro.bem(OMEGAS, [0.0], body=f"cylinder:{RADIUS},{DRAFT}", panel_size=h, edge_grading=grading, depth=DEPTH, rho=RHO,
                   g=G, lid=lid, symmetry="auto")
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    out = {}
    for k, w in enumerate(OMEGAS):
        for i, j in PAIRS:
            # capytaine's layout: added_mass[omega, radiating_dof, influenced_dof]
            out[(w, f"A {i[0]}{j[0]}")] = float(ds.added_mass.values[k, BEM_INDEX[j], BEM_INDEX[i]])
            out[(w, f"B {i[0]}{j[0]}")] = float(ds.radiation_damping.values[k, BEM_INDEX[j], BEM_INDEX[i]])
        for i in ("Surge", "Heave", "Pitch"):
            out[(w, f"|X| {i[0]}")] = abs(complex(ds.excitation_force.values[k, 0, BEM_INDEX[i]]))
    return out, int(ds.attrs.get("panels", 0)), wall, cpu


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--panel-sizes", default="0.2,0.14,0.1,0.07")
    p.add_argument("--lid", default="auto")
    p.add_argument("--modes", type=int, default=160)
    p.add_argument("--matching", default="galerkin")
    p.add_argument("--edge-grading", type=float, default=1.0)
    args = p.parse_args()
    sizes = [float(s) for s in args.panel_sizes.split(",")]
    ref = reference(args.modes, args.matching)
    ref_half = reference(args.modes // 2, args.matching)
    old = reference(80, "classical")  # the reference of the first study (docs/verification.md)
    runs = []
    for h in sizes:
        values, panels, wall, cpu = panel_method(h, args.lid, args.edge_grading)
        runs.append((h, values, panels))
        print(f"panel size {h} m: {panels} panels, {wall:.1f} s wall, {cpu:.1f} s CPU ({len(OMEGAS)} frequencies)")
    print(f"\na = {RADIUS} m, T = {DRAFT} m, h = {DEPTH} m, rho = {RHO}, g = {G}; about the waterline centre; lid = {args.lid};"
          f" edge grading {args.edge_grading}; reference: {args.matching} matching, N = {args.modes} gap modes (change from"
          f" N = {args.modes // 2} in the 'N/2 change' column; 'classical N = 80' is the first study's reference against"
          f" this one)\n")
    head = " | ".join(f"{r[2]} panels" for r in runs)
    print(f"| omega | quantity | eigenfunction | {head} | Richardson (p = 1) | finest within 0.5 % | N/2 change | classical N = 80 |")
    print("|---|---|---|" + "---|" * len(runs) + "---|---|---|---|")
    for key in ref:
        w, name = key
        r = ref[key]
        scale = max(abs(r), 1e-12)
        cells = []
        for h, values, _ in runs:
            cells.append(f"{values[key]:.5g} ({100 * (values[key] / r - 1):+.2f} %)" if abs(r) > 0 else f"{values[key]:.3g}")
        (h1, v1, _), (h2, v2, _) = runs[-2], runs[-1]
        rich = (h1 * v2[key] - h2 * v1[key]) / (h1 - h2)
        finest = abs(runs[-1][1][key] / r - 1) <= 5e-3
        change = abs(ref_half[key] / r - 1) if abs(r) > 0 else 0.0
        print(f"| {w} | {name} | {r:.5g} | " + " | ".join(cells) +
              f" | {rich:.5g} ({100 * (rich / r - 1):+.2f} %) | {'yes' if finest else 'no'} | {change:.1e} |"
              f" {100 * (old[key] / r - 1):+.3f} % |")


if __name__ == "__main__":
    main()
