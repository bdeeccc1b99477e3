"""The panel method against the floating hemisphere's multipole solution (issue 10, "Hulme (1982) floating
hemisphere"; docs/verification.md "Issue 10: Hulme (1982) floating hemisphere").

The user path: nami.hydro.bem(body="hemisphere:1", panel_size=h, symmetry="auto", lid=...) in deep water, radius
a = 1 m, g = 9.81, rho = 1000, at K a = 0.5, 1 and 2 (omega = sqrt(K g)); surge and heave added mass and damping
in Hulme's form A / (rho V), B / (rho V omega), V = (2/3) pi a^3 (the exact volume, not the mesh's). Meshes of
n_theta x 4 n_theta panels (256, 1024, 2304, 4096 and, with --finest, 6400), one call per mesh (3 frequencies,
6 radiation + 1 diffraction problems each), timed (wall and CPU). The reference is
nami.hydro.hemisphere_multipole(ka, mode) (src/bem/hemisphere_multipole.cpp), first printed with its convergence
in the number of multipoles N.

Richardson extrapolation in the panel size h ~ 1/sqrt(panels): the observed order p from the three finest meshes
(f_i = f_inf + C h_i^p solved for p by bisection) and f_inf from the two finest with that p; also with p = 1.

Run (from the worktree, after building _core):
  PYTHONPATH=build/python .venv/bin/python bench/bem_hemisphere_hulme.py [--lid auto|on|off] [--finest | --n-theta 8,16]
      [--out FILE.json]
"""
import argparse
import json
import math
import os
import platform
import time

from nami import hydro

G, RHO, A = 9.81, 1000.0, 1.0
VOLUME = 2.0 * math.pi / 3.0 * A**3
KAS = [0.5, 1.0, 2.0]
MODES = [("surge", "Surge"), ("heave", "Heave")]


def panel_size(n_theta):
    # body_mesh.cpp: n_theta = ceil((pi/2) a / h), n_phi = 4 ceil(2 pi a / h / 4): n_theta x 4 n_theta panels
    return 0.5 * math.pi * A / n_theta * (1.0 + 1e-4)


def reference_table():
    rows = {}
    print("Multipole reference (N = wave-free multipoles): A / (rho V), B / (rho V omega), B far field, residual")
    for ka in KAS:
        for mode, _ in MODES:
            for n in (8, 16, 32, 64):
                r = hydro.hemisphere_multipole(ka, mode, n)
                print(f"  ka {ka:4.1f} {mode:5s} N {n:3d}: A {r['added_mass']:.6f}  B {r['damping']:.6f}  "
                      f"B_ff {r['damping_far_field']:.6f}  residual {r['residual']:.1e}")
            rows[(ka, mode)] = r
    return rows


def observed_order(h, f):
    """p with (f0 - f1) / (f1 - f2) = (h0^p - h1^p) / (h1^p - h2^p), or None if not monotone."""
    d01, d12 = f[0] - f[1], f[1] - f[2]
    if d12 == 0.0 or d01 / d12 <= 0.0:
        return None
    target = d01 / d12
    g = lambda p: (h[0] ** p - h[1] ** p) / (h[1] ** p - h[2] ** p) - target
    lo, hi = 0.1, 6.0
    if g(lo) * g(hi) > 0.0:
        return None
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        if g(lo) * g(mid) <= 0.0:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


def richardson(h, f, p):
    r = (h[-2] / h[-1]) ** p
    return (r * f[-1] - f[-2]) / (r - 1.0)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--lid", default="auto")
    parser.add_argument("--finest", action="store_true", help="add the 40 x 160 = 6400-panel mesh")
    parser.add_argument("--n-theta", help="comma-separated n_theta list instead (n_theta x 4 n_theta panels)")
    parser.add_argument("--out")
    args = parser.parse_args()
    ref = reference_table()
    n_thetas = [8, 16, 24, 32] + ([40] if args.finest else [])
    if args.n_theta:
        n_thetas = [int(x) for x in args.n_theta.split(",")]
    omegas = [math.sqrt(ka * G / A) for ka in KAS]
    results = []
    for n in n_thetas:
        t0, c0 = time.perf_counter(), time.process_time()
        ds = hydro.bem(omegas, [0.0], body=f"hemisphere:{A}", panel_size=panel_size(n), g=G, rho=RHO,
                       symmetry="auto", lid=args.lid, threads=0)
        wall, cpu = time.perf_counter() - t0, time.process_time() - c0
        panels = 4 * n * n
        row = {"panels": panels, "h": 1.0 / n, "wall_s": wall, "cpu_s": cpu}
        for i, ka in enumerate(KAS):
            w = omegas[i]
            for mode, dof in MODES:
                a = float(ds["added_mass"].sel(radiating_dof=dof, influenced_dof=dof).values[i]) / (RHO * VOLUME)
                b = float(ds["radiation_damping"].sel(radiating_dof=dof, influenced_dof=dof).values[i]) / (RHO * VOLUME * w)
                row[f"{mode}_A_{ka}"] = a
                row[f"{mode}_B_{ka}"] = b
        results.append(row)
        print(f"{panels:5d} panels: {wall:7.2f} s wall, {cpu:7.2f} s CPU (3 frequencies)", flush=True)

    print(f"\nlid = {args.lid}; error = nami / multipole - 1")
    header = "| K a | quantity | multipole (N = 32) | " + " | ".join(f"{r['panels']} panels" for r in results)
    header += " | observed order p | Richardson (p) | Richardson (p = 1) | finest within 1 % |"
    print(header)
    print("|" + "---|" * (header.count("|") - 1))
    summary = []
    for ka in KAS:
        for mode, _ in MODES:
            for q, key in (("A", "added_mass"), ("B", "damping")):
                exact = ref[(ka, mode)][key]
                f = [r[f"{mode}_{q}_{ka}"] for r in results]
                h = [r["h"] for r in results]
                p = observed_order(h[-3:], f[-3:]) if len(f) >= 3 else None
                rich_p = richardson(h, f, p) if p else float("nan")
                rich_1 = richardson(h, f, 1.0) if len(f) >= 2 else float("nan")
                err = [v / exact - 1.0 for v in f]
                within = abs(err[-1]) <= 0.01
                cells = " | ".join(f"{v:.4f} ({100 * e:+.2f} %)" for v, e in zip(f, err))
                ptxt = f"{p:.2f}" if p else "-"
                print(f"| {ka} | {mode} {q} | {exact:.4f} | {cells} | {ptxt} | {rich_p:.4f} ({100 * (rich_p / exact - 1):+.2f} %) | "
                      f"{rich_1:.4f} ({100 * (rich_1 / exact - 1):+.2f} %) | {'yes' if within else 'no'} |")
                summary.append({"ka": ka, "mode": mode, "quantity": q, "multipole": exact, "nami": f, "error": err,
                                "observed_order": p, "richardson_p": rich_p, "richardson_1": rich_1, "within_1pct": within})
    if args.out:
        with open(args.out, "w") as fh:
            json.dump({"machine": platform.platform(), "cpus": os.cpu_count(), "date_utc": time.strftime("%Y-%m-%d %H:%M", time.gmtime()),
                       "load_average": os.getloadavg(), "lid": args.lid, "meshes": results, "summary": summary}, fh, indent=1)


if __name__ == "__main__":
    main()
