"""The Wigley I hull of Journee (1992) at Fn 0.2 in head seas: nami's strip theory (Salvesen, Tuck & Faltinsen 1970)
against the measured A33, B33, A55, B55 and heave and pitch RAOs (issue 11, "The Wigley hull (Journee 1992 form ...)
at Fn = 0.2 in head seas ... against published measurements"; docs/verification.md "Issue 11: the Wigley hull against
Journee's measurements").

The measurements are secondary: the report (TU Delft Ship Hydromechanics Laboratory report 909) was not available
offline; tests/reference/journee1992_wigley1_fn020.csv holds the experimental markers that J. Mar. Sci. Eng. 2021, 9,
87 plots for Journee's data, with their provenance and definitions. The hull is Journee's modified Wigley form (not
nami's classic parabolic wigley_hull, whose block coefficient is 4/9 against Wigley I's 0.561), written here as an
offsets table and read by the user's path, nami.ship.motions(offsets_table=...). Mass = displacement, x_G = LCB = 0,
pitch radius of gyration 0.25 L (Journee's), fresh water. The radiation coefficients are compared at the oscillation
(encounter) frequency omega_e: the wave frequency of each point is the head-sea root of omega_e = omega + omega^2 U / g.

Run after building _core:
    PYTHONPATH=build/python .venv/bin/python bench/wigley_journee.py [--stations 41] [--png docs/img/wigley_journee.png]
"""
import argparse
import csv
import math
import os
import tempfile

import numpy as np

from nami import ship

HERE = os.path.dirname(os.path.abspath(__file__))
REFERENCE = os.path.join(os.path.dirname(HERE), "tests", "reference", "journee1992_wigley1_fn020.csv")
L, B, T = 3.0, 0.3, 0.1875
RHO, G, FROUDE = 1000.0, 9.81, 0.2
GYRADIUS = 0.25 * L


def wigley_one_half_breadth(x, z):
    """Journee's Wigley I: 2y/B = (1 - zeta^2)(1 - xi^2)(1 + 0.2 xi^2) + zeta^2 (1 - zeta^8)(1 - xi^2)^4."""
    xi, zeta = 2.0 * x / L, z / T
    return 0.5 * B * ((1 - zeta**2) * (1 - xi**2) * (1 + 0.2 * xi**2) + zeta**2 * (1 - zeta**8) * (1 - xi**2) ** 4)


def write_offsets(path, stations, points):
    # Points clustered toward the keel and the waterline (cosine spacing), where the section turns fastest.
    z = -T * 0.5 * (1 + np.cos(np.linspace(0.0, math.pi, points)))  # -T .. 0
    with open(path, "w") as f:
        f.write("x [m],z [m],y [m]\n")
        for x in np.linspace(-L / 2, L / 2, stations):
            for zi in z:
                f.write(f"{x:.10g},{zi:.10g},{max(0.0, wigley_one_half_breadth(x, zi)):.10g}\n")


def reference():
    rows = {}
    with open(REFERENCE) as f:
        for r in csv.DictReader(line for line in f if not line.startswith("#")):
            rows.setdefault(r["quantity"], []).append((float(r["abscissa"]), float(r["value"]), float(r["u_value"])))
    return rows


def wave_frequency(omega_e, speed):
    """Head seas: omega_e = omega + omega^2 U / g, the root omega > 0."""
    return (-1.0 + math.sqrt(1.0 + 4.0 * speed * omega_e / G)) * G / (2.0 * speed)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--stations", type=int, default=41)
    p.add_argument("--points", type=int, default=24)
    p.add_argument("--png", default="")
    a = p.parse_args()
    ref = reference()
    speed = FROUDE * math.sqrt(G * L)
    with tempfile.TemporaryDirectory() as tmp:
        hull_csv = os.path.join(tmp, "wigley1.csv")
        write_offsets(hull_csv, a.stations, a.points)
        hs = ship.hydrostatics(hull_csv, rho=RHO)
        volume = hs["volume_m3"]
        print(f"Wigley I on {a.stations} stations x {a.points} offsets: V = {volume:.5f} m^3 (Journee 0.0946), "
              f"Cb = {volume / (L * B * T):.4f}; U = {speed:.4f} m/s")
        # Coefficients at omega' = omega_e sqrt(L/g) of the measured points; RAOs at lambda / L of the measured points.
        scale = math.sqrt(L / G)
        wprime = sorted({w for q in ("A33", "B33", "A55", "B55") for w, _, _ in ref[q]})
        w_coeff = [wave_frequency(w / scale, speed) for w in wprime]
        lam = sorted({x for q in ("RAO3", "RAO5") for x, _, _ in ref[q]})
        w_rao = [math.sqrt(2 * math.pi * G / (x * L)) for x in lam]
        omega = np.array(w_coeff + w_rao)
        ds = ship.motions(hull_csv, omega=omega, headings_deg=[0.0], speed=speed, gyradius=GYRADIUS, g=G, rho=RHO)
    mass = RHO * volume
    n = len(w_coeff)
    nami_coeff = {
        "A33": np.asarray(ds["A33"][:n, 0]) / mass,
        "B33": np.asarray(ds["B33"][:n, 0]) / mass * scale,
        "A55": np.asarray(ds["A55"][:n, 0]) / (mass * L**2),
        "B55": np.asarray(ds["B55"][:n, 0]) / (mass * L**2) * scale,
    }
    heave = np.abs(np.asarray(ds["heave"][n:, 0]))
    pitch = np.abs(np.asarray(ds["pitch"][n:, 0]))
    nami_rao = {"RAO3": heave, "RAO5": pitch * L / (2 * math.pi)}
    print(f"{'quantity':8} {'abscissa':>9} {'Journee':>9} {'nami':>9} {'nami/J - 1':>11}")
    table = []
    for q in ("A33", "B33", "A55", "B55"):
        for w, v, u in ref[q]:
            value = float(nami_coeff[q][wprime.index(w)])
            table.append((q, w, v, u, value))
    for q in ("RAO3", "RAO5"):
        for x, v, u in ref[q]:
            value = float(nami_rao[q][lam.index(x)])
            table.append((q, x, v, u, value))
    for q, x, v, u, value in table:
        print(f"{q:8} {x:9.4f} {v:9.5f} {value:9.5f} {value / v - 1:+11.1%}")
    k = np.array([2 * math.pi / (x * L) for x in lam])
    print("pitch / (k a) of nami at the RAO points:", " ".join(f"{v:.3f}" for v in pitch / k))
    if a.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(2, 3, figsize=(12, 7))
        dense_w = np.linspace(1.5, 6.0, 46)
        dense_lam = np.linspace(1.0, 2.5, 31)
        with tempfile.TemporaryDirectory() as tmp:
            hull_csv = os.path.join(tmp, "wigley1.csv")
            write_offsets(hull_csv, a.stations, a.points)
            om = np.array([wave_frequency(w / scale, speed) for w in dense_w] +
                          [math.sqrt(2 * math.pi * G / (x * L)) for x in dense_lam])
            dd = ship.motions(hull_csv, omega=om, headings_deg=[0.0], speed=speed, gyradius=GYRADIUS, g=G, rho=RHO)
        m = len(dense_w)
        curves = {"A33": np.asarray(dd["A33"][:m, 0]) / mass, "B33": np.asarray(dd["B33"][:m, 0]) / mass * scale,
                  "A55": np.asarray(dd["A55"][:m, 0]) / (mass * L**2),
                  "B55": np.asarray(dd["B55"][:m, 0]) / (mass * L**2) * scale,
                  "RAO3": np.abs(np.asarray(dd["heave"][m:, 0])),
                  "RAO5": np.abs(np.asarray(dd["pitch"][m:, 0])) * L / (2 * math.pi)}
        labels = {"A33": "A33 / (rho V)", "B33": "B33 / (rho V) sqrt(L/g)", "A55": "A55 / (rho V L^2)",
                  "B55": "B55 / (rho V L^2) sqrt(L/g)", "RAO3": "heave / a", "RAO5": "pitch L / (2 pi a)"}
        for ax, q in zip(axes.flat, ("A33", "B33", "A55", "B55", "RAO3", "RAO5")):
            xs = dense_w if q[0] in "AB" else dense_lam
            ax.plot(xs, curves[q], "-", label="nami strip theory (STF)")
            pts = np.array(ref[q])
            ax.errorbar(pts[:, 0], pts[:, 1], yerr=pts[:, 2], fmt="v", label="Journee (1992), measured")
            ax.set_xlabel("omega_e sqrt(L/g)" if q[0] in "AB" else "lambda / L")
            ax.set_ylabel(labels[q])
            ax.grid(alpha=0.3)
        axes.flat[0].legend(fontsize=8)
        fig.suptitle("Wigley I, Fn 0.2, head seas: nami against Journee (1992) (secondary transcription)")
        fig.tight_layout()
        fig.savefig(a.png, dpi=110)
        print("wrote", a.png)


if __name__ == "__main__":
    main()
