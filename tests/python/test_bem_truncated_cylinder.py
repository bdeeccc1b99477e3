"""The panel method (nami.hydro.bem, the user path) against nami's eigenfunction-matching solution of the truncated
vertical cylinder in finite depth (nami.hydro.TruncatedCylinderSolver, Galerkin matching): a = 1 m, T = 0.5 m,
h = 2 m, omega = 2 rad/s, about the waterline centre, graded panels (the default) and the flux self term (the
default). Coarse here (2116 panels); the study to 15,120 panels and its table is bench/bem_cylinder_eigenfunction.py
(docs/verification.md, "Issue 10: the truncated cylinder with the flux self term")."""
import pytest

import numpy as np

from nami import hydro

G, RHO, A, T, H, OMEGA = 9.81, 1025.0, 1.0, 0.5, 2.0, 2.0
INDEX = {"S": (0, 0), "H": (2, 1), "P": (4, 2)}  # (panel method dof, eigenfunction dof)

# nami / eigenfunction - 1 measured at 2116 panels (panel_size 0.07 m): the bounds are these plus a tenth (and
# 0.05 % of slack for the last digit). With the flat self term the same mesh gave A SP +2.6 %, B SP +2.1 %,
# A SS +1.0 %, A PP +0.6 %.
MEASURED = {"A SS": -0.0012, "B SS": -0.0028, "A HH": -0.0020, "B HH": -0.0012, "A PP": -0.0073, "B PP": -0.0090,
            "A SP": 0.0043, "B SP": -0.0050, "X S": -0.0010, "X H": -0.0005, "X P": -0.0055}


def values_panel_method(self_term):
    ds = hydro.bem([OMEGA], [0.0], body=f"cylinder:{A},{T}", panel_size=0.07, depth=H, rho=RHO, g=G, self_term=self_term)
    Am, Bm = ds.added_mass.values[0], ds.radiation_damping.values[0]
    X = ds.excitation_force.values[0, 0]
    out = {}
    for i, j in (("S", "S"), ("H", "H"), ("P", "P"), ("S", "P")):
        out[f"A {i}{j}"] = Am[INDEX[j][0], INDEX[i][0]]
        out[f"B {i}{j}"] = Bm[INDEX[j][0], INDEX[i][0]]
    for i in "SHP":
        out[f"X {i}"] = abs(X[INDEX[i][0]])
    return out, int(ds.attrs["panels"])


def values_reference():
    r = hydro.TruncatedCylinderSolver(A, T, H, g=G, rho=RHO, modes=80).solve(OMEGA)
    Am, Bm, X = np.asarray(r.added_mass), np.asarray(r.radiation_damping), np.asarray(r.excitation_force)
    out = {}
    for i, j in (("S", "S"), ("H", "H"), ("P", "P"), ("S", "P")):
        out[f"A {i}{j}"] = Am[INDEX[i][1], INDEX[j][1]]
        out[f"B {i}{j}"] = Bm[INDEX[i][1], INDEX[j][1]]
    for i in "SHP":
        out[f"X {i}"] = abs(X[INDEX[i][1]])
    return out


def test_panel_method_meets_the_eigenfunction_matching():
    ref = values_reference()
    got, panels = values_panel_method("flux")
    assert panels == 2116
    for key, measured in MEASURED.items():
        error = got[key] / ref[key] - 1
        assert abs(error) <= 1.1 * abs(measured) + 5e-4, (key, error)
