"""The semi-submersible's exciting forces by pressure integration and by the Haskind relation, nami and capytaine
on the same mesh (issue 10, docs/verification.md "Issue 10 (nearfloat)": the pitch Haskind gap).

capytaine does not report a Haskind force; it is formed here from its own solution on the same panels:
X_j = -i omega rho sum_panels (phi_0 n_j - phi_j dphi_0/dn) dS, phi_0 = -(i g / omega) e^{kz} e^{ikx} (deep water,
head seas), phi_j its radiation potential per unit velocity (its boundary condition is -i omega n_j per unit motion,
divided out), n_5 = z n_x - x n_z about the origin. Its Froude-Krylov force from the same phi_0 checks the sign.

Run (capytaine 3.0 in a venv of its own, e.g. /work/venv-ship; numpy there too):
  build/bin/nami hydro bem --case examples/semisub.toml --panel-size 10 --symmetry off --write-mesh /tmp/semisub10.gdf
  /work/venv-ship/bin/python bench/haskind_semisub_vs_capytaine.py build/bin/nami /tmp/semisub10.gdf 0.5
"""
import json
import subprocess
import sys

import numpy as np

import capytaine as cpt
from capytaine.bem.airy_waves import froude_krylov_force

G, RHO = 9.8, 1000.0
DOFS = {"Surge": 0, "Heave": 2, "Pitch": 4}


def nami_forces(nami, mesh_file, omega):
    out = "/tmp/haskind_semisub_nami.json"
    subprocess.run([nami, "hydro", "bem", "--mesh", mesh_file, "--depth", "inf", "--omega", str(omega), "--g", str(G),
                    "--rho", str(RHO), "--lid", "off", "--headings-deg", "0", "--format", "json", "-o", out], check=True)
    data = json.load(open(out))["data_vars"]
    pair = lambda name: np.array(data[name]["data"])[0, 0]  # (dof, re/im)
    pressure, haskind = pair("excitation_force"), pair("Haskind_excitation_force")
    return {d: (abs(complex(*pressure[i])), abs(complex(*haskind[i]))) for d, i in DOFS.items()}


def capytaine_forces(mesh_file, omega):
    mesh = cpt.load_mesh(mesh_file, file_format="gdf")
    body = cpt.FloatingBody(mesh=mesh, dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, 0)))
    solver = cpt.BEMSolver()
    diffraction = solver.solve(cpt.DiffractionProblem(body=body, wave_direction=0.0, omega=omega, water_depth=np.inf,
                                                      g=G, rho=RHO), keep_details=True)
    fk = froude_krylov_force(diffraction.problem)
    k = omega ** 2 / G
    c, n, area = mesh.faces_centers, mesh.faces_normals, mesh.faces_areas
    phi0 = -1j * G / omega * np.exp(k * c[:, 2]) * np.exp(1j * k * c[:, 0])
    dphi0_dn = (1j * k * n[:, 0] + k * n[:, 2]) * phi0
    normal = {"Surge": n[:, 0], "Heave": n[:, 2], "Pitch": c[:, 2] * n[:, 0] - c[:, 0] * n[:, 2]}
    out = {}
    for d in DOFS:
        radiation = solver.solve(cpt.RadiationProblem(body=body, radiating_dof=d, omega=omega, water_depth=np.inf, g=G,
                                                      rho=RHO), keep_details=True)
        nj = normal[d]
        per_velocity = np.sum(radiation.problem.boundary_condition * nj * area) / np.sum(nj * nj * area)
        phij = radiation.potential / per_velocity
        sign = fk[d] / (-1j * omega * RHO * np.sum(phi0 * nj * area))
        haskind = sign * (-1j * omega * RHO) * np.sum((phi0 * nj - phij * dphi0_dn) * area)
        out[d] = (abs(complex(fk[d] + diffraction.forces[d])), abs(complex(haskind)))
    return out


def main():
    nami, mesh_file = sys.argv[1], sys.argv[2]
    omega = float(sys.argv[3]) if len(sys.argv) > 3 else 0.5
    print("capytaine", cpt.__version__, "omega", omega, "rad/s, mesh", mesh_file)
    ours, theirs = nami_forces(nami, mesh_file, omega), capytaine_forces(mesh_file, omega)
    for d in DOFS:
        (p, h), (cp, ch) = ours[d], theirs[d]
        print("%-5s nami pressure %.4e Haskind %.4e (%.4f) | capytaine pressure %.4e Haskind %.4e (%.4f)"
              % (d, p, h, h / p, cp, ch, ch / cp))


if __name__ == "__main__":
    main()
