"""Side by side, in one process: nami's region matching (2-D, exact to truncation) against capytaine's
BEM on long boxes approximating the same section (issue 4, docs/benchmarks.md).

The section: the paper's head-sea 2-D model, half beam b = 0.65 m, draft d = 0.2235 m, depth h = 1.08 m,
g = 9.81, rho = 1000 (capytaine's defaults). capytaine meshes a box 2b wide (x), L long (y), d deep,
without the top face and with a lid for the irregular frequencies, in water of depth h; its Surge (x),
Heave (z) and Pitch (about y, through the origin) are nami's Surge, Heave and Pitch; per unit length =
capytaine's / L. End effects make the 3-D box differ from the 2-D section by O(b/L): two lengths are
run and the per-unit-length coefficients are extrapolated in 1/L (Richardson) before comparison.

Run: bench/setup_peers.sh; PYTHONPATH=build/python .venv-bench/bin/python bench/capytaine_rect.py
"""
import math
import platform
import time

import numpy as np

import capytaine as cpt
from capytaine.bem.airy_waves import froude_krylov_force
import nami
from nami import hydro

B, D, H, G, RHO = 0.65, 0.2235, 1.08, 9.81, 1000.0
DOFS = ["Surge", "Heave", "Pitch"]


def capytaine_box(length, panel):
    nx = max(4, round(2 * B / panel))
    ny = max(4, round(length / panel))
    nz = max(2, round(D / panel))
    mesh = cpt.mesh_parallelepiped(size=(2 * B, length, D), center=(0, 0, -D / 2), resolution=(nx, ny, nz),
                                   missing_sides={"top"})
    lid = mesh.generate_lid()
    body = cpt.FloatingBody(mesh=mesh, lid_mesh=lid, dofs=cpt.rigid_body_dofs(only=DOFS, rotation_center=(0, 0, 0)))
    return body


def run_capytaine(length, panel, omegas):
    body = capytaine_box(length, panel)
    solver = cpt.BEMSolver()
    out = []
    for w in omegas:
        t0 = time.perf_counter()
        rad = [solver.solve(cpt.RadiationProblem(body=body, radiating_dof=dof, omega=w, water_depth=H, rho=RHO, g=G),
                            keep_details=False) for dof in DOFS]
        problem = cpt.DiffractionProblem(body=body, wave_direction=0.0, omega=w, water_depth=H, rho=RHO, g=G)
        dif = solver.solve(problem, keep_details=False)
        fk = froude_krylov_force(problem)  # capytaine's diffraction result holds the scattered part only
        elapsed = time.perf_counter() - t0
        A = np.array([[r.added_mass[i] for r in rad] for i in DOFS]) / length
        Bm = np.array([[r.radiation_damping[i] for r in rad] for i in DOFS]) / length
        F = np.array([dif.forces[i] + fk[i] for i in DOFS]) / length
        out.append(dict(A=A, B=Bm, F=F, seconds=elapsed))
    return body.mesh.nb_faces, out


def main():
    kappa = [0.5, 1.0, 2.0]
    omegas = [math.sqrt(2 * G * k / (2 * B)) for k in kappa]
    solver = hydro.RectangleSolver(B, D, H, g=G, rho=RHO, tolerance=1e-6)
    t0 = time.perf_counter()
    n_repeat = 200
    for _ in range(n_repeat):
        for w in omegas:
            solver.solve(w)
    nami_time = (time.perf_counter() - t0) / (n_repeat * len(omegas))
    nami_results = [solver.solve(w) for w in omegas]
    panel = 0.1
    lengths = [4 * 2 * B, 8 * 2 * B]
    runs = {L: run_capytaine(L, panel, omegas) for L in lengths}

    print(f"machine: {platform.processor() or platform.machine()}, python {platform.python_version()}, "
          f"capytaine {cpt.__version__}, nami {nami.__version__}")
    print(f"nami (Python binding, automatic modes to tol 1e-6, radiation x3 + diffraction): {nami_time * 1e3:.3f} ms per frequency")
    for L, (faces, res) in runs.items():
        t = np.mean([r["seconds"] for r in res])
        print(f"capytaine box L = {L:.2f} m ({faces} panels + lid, panel {panel} m): {t:.2f} s per frequency "
              f"(radiation x3 + diffraction), ratio {t / nami_time:.0f}")
    L1, L2 = lengths
    print("\n| kappa_A | quantity | nami (2-D) | capytaine L = %.1f | capytaine L = %.1f | capytaine extrapolated 1/L -> 0 | difference |" % (L1, L2))
    print("|---|---|---|---|---|---|---|")
    for k, w, r, c1, c2 in zip(kappa, omegas, nami_results, runs[L1][1], runs[L2][1]):
        rows = [("A11 [kg/m]", r.added_mass[0, 0], c1["A"][0, 0], c2["A"][0, 0]),
                ("A22 [kg/m]", r.added_mass[1, 1], c1["A"][1, 1], c2["A"][1, 1]),
                ("A33 [kg m^2/m]", r.added_mass[2, 2], c1["A"][2, 2], c2["A"][2, 2]),
                ("B11 [kg/s/m]", r.radiation_damping[0, 0], c1["B"][0, 0], c2["B"][0, 0]),
                ("B22 [kg/s/m]", r.radiation_damping[1, 1], c1["B"][1, 1], c2["B"][1, 1]),
                ("|F_surge| [N/m/m]", abs(r.excitation_force[0, 0]), abs(c1["F"][0]), abs(c2["F"][0])),
                ("|F_heave| [N/m/m]", abs(r.excitation_force[0, 1]), abs(c1["F"][1]), abs(c2["F"][1]))]
        for name, n, a, b in rows:
            extrapolated = (L2 * b - L1 * a) / (L2 - L1)  # c(L) = c_2D + e/L
            print(f"| {k} | {name} | {n:.5g} | {a:.5g} | {b:.5g} | {extrapolated:.5g} | {extrapolated / n - 1:+.2%} |")
        # Phases: capytaine's convention is also Re{X exp(-i omega t)}
        ph_n = np.angle(r.excitation_force[0, 1], deg=True)
        ph_c = np.angle(c2["F"][1], deg=True)
        print(f"| {k} | phase F_heave [deg] | {ph_n:.2f} | | {ph_c:.2f} | | {ph_c - ph_n:+.2f} deg |")


if __name__ == "__main__":
    main()
