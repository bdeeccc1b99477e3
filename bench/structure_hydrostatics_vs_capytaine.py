"""Side by side: nami's exact hydrostatics of the Nagasaki (1982) semi-submersible (boxes and vertical cylinders)
against capytaine's mesh-based hydrostatics of the same body, as capytaine's panels are refined.

Run with the peer venv (bench/setup_peers.sh) and the built nami package on the path:
    PYTHONPATH=build/python .venv-bench/bin/python bench/structure_hydrostatics_vs_capytaine.py
It prints a Markdown table (relative differences and times) for docs/benchmarks.md. Not a test.
"""
import platform
import time

import capytaine as cpt
import numpy as np

import nami
from nami import structure as st

DRAFT = 44.70
ENV = nami.core.Environment(g=9.8, rho=1000.0, depth=216.0)
COLUMNS = [(x, y) for x in (-97.5, -32.5, 32.5, 97.5) for y in (-32.5, 32.5)]


def nami_values():
    body = st.Body([st.Box(260.0, 130.0, 15.0, name="pontoon")],
                   [st.VerticalCylinder(55.0, 40.0, x, y, 15.0) for x, y in COLUMNS])
    start = time.perf_counter()
    repeats = 2000
    for _ in range(repeats):
        h = st.hydrostatics(body, DRAFT, ENV)
    elapsed = (time.perf_counter() - start) / repeats
    return h, elapsed


def capytaine_values(n_theta, n_box):
    # capytaine's z = 0 is the free surface: the baseline is at z = -DRAFT.
    mesh = cpt.mesh_parallelepiped(size=(260.0, 130.0, 15.0), center=(0.0, 0.0, -DRAFT + 7.5),
                                   resolution=(n_box, n_box // 2, max(2, n_box // 16)))
    for x, y in COLUMNS:
        column = cpt.mesh_vertical_cylinder(length=40.0, radius=27.5, center=(x, y, -DRAFT + 35.0),
                                            resolution=(4, n_theta, 12))
        mesh = mesh + column
    body = cpt.FloatingBody(mesh=mesh, dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, 0)),
                            center_of_mass=(0.0, 0.0, -DRAFT + 27.58))
    start = time.perf_counter()
    h = body.compute_hydrostatics(rho=1000.0, g=9.8)
    elapsed = time.perf_counter() - start
    return h, elapsed, mesh.nb_faces


def main():
    h, t_nami = nami_values()
    print(f"machine: {platform.processor() or platform.machine()}, {platform.system()} {platform.release()}, "
          f"capytaine {cpt.__version__}, nami {nami.__version__}")
    print(f"nami (exact): V = {h['volume']:.2f} m^3, KB = {h['kb']:.4f} m, A_WP = {h['waterplane_area']:.2f} m^2, "
          f"BM_T = {h['bm_transverse']:.4f} m, BM_L = {h['bm_longitudinal']:.4f} m, {t_nami * 1e6:.1f} us per call\n")
    print("| columns' panels around | faces | V rel. diff | KB diff [m] | A_WP rel. diff | BM_T rel. diff | BM_L rel. diff "
          "| capytaine time [s] | time ratio capytaine / nami |")
    print("|---|---|---|---|---|---|---|---|---|")
    for n_theta in (16, 32, 64, 128):
        c, t_cpt, faces = capytaine_values(n_theta, 32)
        kb = c["center_of_buoyancy"][2] + DRAFT
        row = [n_theta, faces,
               c["disp_volume"] / h["volume"] - 1, kb - h["kb"],
               c["waterplane_area"] / h["waterplane_area"] - 1,
               c["transversal_metacentric_radius"] / h["bm_transverse"] - 1,
               c["longitudinal_metacentric_radius"] / h["bm_longitudinal"] - 1]
        print(f"| {row[0]} | {row[1]} | {row[2]:.3e} | {row[3]:.2e} | {row[4]:.3e} | {row[5]:.3e} | {row[6]:.3e} "
              f"| {t_cpt:.3f} | {t_cpt / t_nami:.0f} |")
    # A polygon of n sides inscribed in the circle has area (n/2) sin(2 pi / n) r^2: the expected error.
    for n in (16, 32, 64, 128):
        print(f"inscribed {n}-gon area ratio - 1: {n / 2 * np.sin(2 * np.pi / n) / np.pi - 1:.3e}")


if __name__ == "__main__":
    main()
