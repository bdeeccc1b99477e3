"""Fukuda's (1966) two ships (Table 2) at Fn 0.15: the midship vertical wave bending moment operators in Fig. 4's form,
M0 / (rho g L^2 B h0) against sqrt(L / lambda), headings 0-180 deg every 15 deg, and Table 3's ratios R_b/R_a, R_c/R_a,
R_d/R_a computed through nami's response module from those operators, beside the paper's (issue 11,
docs/verification.md "Fukuda's two ships").

The ships are nami's parametric hulls of Table 2's particulars (L, L/B, L/d, Cb, Cw, Cm, LCB; no parallel middle body:
Table 2 gives none), their weights Fukuda's fore and after body weights and moments (trapezoids per half,
docs/theory/parametric_hull.md), the loads by STF strip theory (nami.ship.loads). Fukuda's operators came from his own
strip computations of 1966 (his ref. 13) on the real hull forms, which the paper does not give: the hulls here share
his particulars only, so the comparison is of the pipeline, not a fit.

Run from the worktree after building _core:
    PYTHONPATH=build/python .venv/bin/python bench/fukuda_ships.py [--stations 21] [--png docs/img/fukuda_fig4.png]
"""
import argparse
import csv
import math
import os
import platform
import time

import numpy as np

from nami import response, ship

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
RHO, G = 1025.0, 9.80665

# Table 2 (W in tonnes; weights as fractions of W, W L, W L^2; lever arms positive away from midship).
SHIPS = {
    "cargo": dict(title="150 m cargo ship", L=150.0, L_B=7.0, L_d=17.5, cb=0.700, cw=0.787, cm=0.986, lcb=0.005, W_t=19766.0,
                  weights=(0.4883, 0.5117, 0.1025, 0.1075, 0.0305, 0.0320), gyradius=0.250, swbm=0.0108, periods=(4, 6, 8, 10, 12)),
    "tanker": dict(title="300 m oil tanker", L=300.0, L_B=6.0, L_d=17.5, cb=0.830, cw=0.891, cm=0.993, lcb=0.034, W_t=218727.0,
                   weights=(0.4825, 0.5175, 0.0876, 0.1212, 0.0223, 0.0389), gyradius=0.245, swbm=-0.0030, periods=(6, 8, 10, 12, 14)),
}
FAMILIES = ["modified-neumann", "modified-roll-fischer", "darbyshire"]  # (b), (c), (d); (a) = issc the reference
HEADINGS_DEG = np.arange(0.0, 181.0, 15.0)
FROUDE = 0.15


def table3():
    """Fukuda's Table 3 from tests/reference/fukuda1966_table3.csv: {(ship, ratio, theta): {T: value}}."""
    out = {}
    with open(os.path.join(ROOT, "tests", "reference", "fukuda1966_table3.csv")) as f:
        rows = [line for line in f if not line.startswith("#")]
    for row in csv.DictReader(rows):
        out[(row["ship"], row["ratio"], int(row["theta_deg"]))] = {int(k[1:]): float(v) for k, v in row.items() if k.startswith("T") and v}
    return out


def operators(name, stations, step, min_panels):
    """The midship VBM operator [N m/m] over (omega, heading) of one ship, with its hull and weights."""
    s = SHIPS[name]
    L = s["L"]
    B, T = L / s["L_B"], L / s["L_d"]
    hull = ship.parametric_hull(L, B, T, s["cb"], s["cw"], s["cm"], s["lcb"] * L, stations=stations, rho=RHO)
    x = hull["station_x_m"]
    a, f, ma, mf, ia, if_ = s["weights"]
    w = ship.fukuda_weights(x, total_mass=s["W_t"] * 1e3, length=L, after_weight=a, fore_weight=f, after_moment=ma,
                            fore_moment=mf, after_second=ia, fore_second=if_)
    # sqrt(L / lambda) = omega sqrt(L / (2 pi g)): uniform in it from 0.04 to 2.2 (Fig. 4's range and a little more),
    # then 16 frequencies up to 4 rad/s (beyond it the spectra hold < 1e-3 of their energy at T_v >= 4 s).
    scale = math.sqrt(L / (2.0 * math.pi * G))
    fine = np.arange(0.04, 2.2 + 1e-9, step) / scale
    omega = np.concatenate([fine, np.linspace(fine[-1], 4.0, 17)[1:]])
    t0 = time.perf_counter()
    ds = ship.loads(parametric=hull["particulars"], omega=omega, headings_deg=HEADINGS_DEG, froude=FROUDE,
                    mass_per_length=w["mass_per_length_kg_m"], g=G, rho=RHO, min_panels=min_panels)
    seconds = time.perf_counter() - t0
    mid = int(np.argmin(np.abs(x)))
    return dict(ship=s, hull=hull, weights=w, B=B, T=T, omega=omega, moment=ds.moment.values[:, :, mid], ds=ds, seconds=seconds,
                mid=mid)


def figure(results, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), sharey=False)
    for ax, (name, r) in zip(axes, results.items()):
        s = r["ship"]
        L = s["L"]
        xaxis = r["omega"] * math.sqrt(L / (2.0 * math.pi * G))
        scale = RHO * G * L * L * r["B"]
        for j, h in enumerate(HEADINGS_DEG):
            if h % 30:
                continue
            ax.plot(xaxis, np.abs(r["moment"][:, j]) / scale, label=f"{h:.0f} deg")
        ax.set_xlim(0.0, 2.0)
        ax.set_xlabel("sqrt(L / lambda)")
        ax.set_ylabel("M0 / (rho g L^2 B h0)")
        ax.set_title(f"{s['title']}, Cb {s['cb']}, Fn {FROUDE} (nami, parametric hull)")
        ax.grid(alpha=0.3)
        ax.legend(title="heading psi", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--stations", type=int, default=21, help="stations of each hull [-] (4k + 1)")
    ap.add_argument("--step", type=float, default=0.025, help="step of sqrt(L / lambda) [-] up to 2.2")
    ap.add_argument("--cutoff", type=float, default=None,
                    help="sensitivity study: the operators set to 0 beyond this sqrt(L / lambda) [-] before Table 3")
    ap.add_argument("--panels", type=int, default=32, help="panels on each half section at least [-]")
    ap.add_argument("--png", default=os.path.join(ROOT, "docs", "img", "fukuda_fig4.png"), help="Fig. 4 written here")
    args = ap.parse_args()
    paper = table3()
    print(f"# Fukuda (1966) ships by nami ({time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, {platform.node()}, "
          f"{os.cpu_count()} cores, shared)")
    results = {}
    for name in SHIPS:
        r = operators(name, args.stations, args.step, args.panels)
        results[name] = r
        s, hull, w = r["ship"], r["hull"], r["weights"]
        h = hull["hydrostatics"]
        L, B, T = s["L"], r["B"], r["T"]
        kinds = hull["section_kind"]
        ds = r["ds"]
        print(f"\n## {s['title']}: L {L} m, B {B:.3f} m, T {T:.3f} m; {args.stations} stations "
              f"({kinds.count('lewis')} Lewis, {kinds.count('chine')} chine); loads in {r['seconds']:.2f} s "
              f"({len(r['omega'])} frequencies x {len(HEADINGS_DEG)} headings)")
        print(f"hull: Cb {h['block_coefficient']:.4f}, Cw {h['waterplane_area_m2'] / (L * B):.4f}, "
              f"Cm {h['sectional_area_m2'][r['mid']] / (B * T):.4f}, LCB {h['lcb_m'] / L:+.4f} L, LCF {h['lcf_m'] / L:+.4f} L; "
              f"exponents n {hull['sac_exponent_aft']:.3f} aft, {hull['sac_exponent_fore']:.3f} fore")
        k2 = w["second_moment_midship_kg_m2"] / w["mass_kg"] - w["lcg_m"] ** 2
        print(f"weights: W {w['mass_kg'] / 1e3:.0f} t vs displacement {h['displacement_kg'] / 1e3:.0f} t "
              f"(ratio {w['mass_kg'] / h['displacement_kg']:.5f}); LCG {w['lcg_m'] / L:+.4f} L vs LCB {h['lcb_m'] / L:+.4f} L; "
              f"gyradius {math.sqrt(k2) / L:.4f} L (Table 2: {s['gyradius']} L); trapezoid extents "
              f"{w['after_extent_m'] / L:.3f} L aft, {w['fore_extent_m'] / L:.3f} L fore")
        swbm = float(ds.still_water_moment.values[r["mid"]]) / (w["mass_kg"] * G * L)
        print(f"still-water bending moment amidships: {swbm:+.4f} W L (hogging +; Table 2: {s['swbm']:+.4f} W L)")
        scale = RHO * G * L * L * B
        xaxis = r["omega"] * math.sqrt(L / (2.0 * math.pi * G))
        head = np.abs(r["moment"][:, 0]) / scale
        peak = int(np.argmax(head))
        print(f"head seas: peak M0/(rho g L^2 B h0) = {head[peak]:.5f} at sqrt(L/lambda) = {xaxis[peak]:.3f} "
              f"(lambda/L = {1 / xaxis[peak] ** 2:.3f}); at sqrt(L/lambda) = {xaxis[0]:.3f}: {head[0]:.2e}")
        print("operators at sqrt(L/lambda) = 0.6, 0.8, 1.0, 1.2, 1.4 by heading (M0/(rho g L^2 B h0)):")
        for j, hd in enumerate(HEADINGS_DEG):
            if hd % 30:
                continue
            vals = np.interp([0.6, 0.8, 1.0, 1.2, 1.4], xaxis, np.abs(r["moment"][:, j]) / scale)
            print(f"  {hd:5.0f} deg: " + " ".join(f"{v:.5f}" for v in vals))
        moment = r["moment"].copy()
        if args.cutoff is not None:
            moment[xaxis > args.cutoff, :] = 0.0
            print(f"SENSITIVITY STUDY: the operators are set to 0 beyond sqrt(L/lambda) = {args.cutoff}")
        rao = response.TabulatedTransferFunction(r["omega"], np.radians(HEADINGS_DEG), moment, outside="zero", name="vbm",
                                                 unit="N m/m")
        c = response.compare_families(rao, FAMILIES, reference="issc", hs=1.0, periods=list(s["periods"]), period_def="mean",
                                      headings=np.radians(HEADINGS_DEG))
        ratio = c["ratio"]
        print(f"\nTable 3 (long-crested, T_v = visual mean period 2 pi m0/m1): nami / Fukuda; {len(HEADINGS_DEG)} headings computed, "
              "the paper prints every 30 deg")
        print("| ratio | theta [deg] | " + " | ".join(f"T_v {t} s" for t in s["periods"]) + " |")
        print("|---|---|" + "---|" * len(s["periods"]))
        dev = []
        for fi, letter in enumerate("bcd"):
            for j, hd in enumerate(HEADINGS_DEG):
                ref = paper.get((name, letter, int(hd)))
                if ref is None:
                    continue
                cells = []
                for pi_, t in enumerate(s["periods"]):
                    v = ratio[fi, j, pi_]
                    if t in ref:
                        cells.append(f"{v:.3f} / {ref[t]:.3f}")
                        dev.append(v / ref[t] - 1.0)
                    else:
                        cells.append(f"{v:.3f} / -")
                print(f"| R_{letter}/R_a | {hd:.0f} | " + " | ".join(cells) + " |")
        dev = np.array(dev)
        print(f"deviation nami/Fukuda - 1 over {dev.size} printed ratios: median {np.median(np.abs(dev)) * 100:.1f} %, "
              f"90th percentile {np.percentile(np.abs(dev), 90) * 100:.1f} %, largest {np.max(np.abs(dev)) * 100:.1f} %")
    if args.cutoff is not None:
        return
    os.makedirs(os.path.dirname(args.png), exist_ok=True)
    figure(results, args.png)
    print(f"\nFig. 4 written to {os.path.relpath(args.png, ROOT)}")


if __name__ == "__main__":
    main()
