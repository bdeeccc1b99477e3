"""What drives the semi-submersible's differences from capytaine (issue 10, semisym; docs/verification.md "Issue 10:
the semi-submersible against capytaine without lids and with the same lid (semisym)").

Runs bench/bem_vs_capytaine.py on the semi-submersible of examples/semisub.toml (1200, 2304 and 4272 panels, both
planes, deep water, g = 9.81, rho = 1000, one thread) at omega = 0.5 and 0.7 rad/s (below the first irregular
frequency, 0.94 rad/s: docs/verification.md "Issue 10: symmetry planes, irregular frequencies") with --lid off
(neither tool), --lid same (capytaine takes nami's lid) and --lid own (each its own; 0.7 only), then prints per
diagonal coefficient: capytaine's value, nami's difference from it with no lid and with the same lid, each tool's
change from 2304 to 4272 panels (converged when both are below 0.5 %) and the lid's shift of the result.

Run (from the worktree, after building _core and nami_cli; ~15 min on a loaded 2-core machine):
  PYTHONPATH=build/python /work/venv-ship/bin/python bench/semisub_lids_vs_capytaine.py --folder DIR
Results already in DIR (lid_<mode>_<omega>.json) are reused.
"""
import argparse
import json
import subprocess
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
RUNS = [("off", "0.5"), ("same", "0.5"), ("off", "0.7"), ("same", "0.7"), ("own", "0.7")]
PANELS = (1200, 2304, 4272)
UNITS = {"A11": "kg", "A22": "kg", "A33": "kg", "A44": "kg m^2", "A55": "kg m^2", "A66": "kg m^2", "B11": "kg/s",
         "B22": "kg/s", "B33": "kg/s", "B44": "kg m^2/s", "B55": "kg m^2/s", "B66": "kg m^2/s", "F1": "N/m", "F3": "N/m",
         "F5": "N m/m"}


def values(row, tool):
    d = row[tool]
    a, b, f = np.array(d["A"]), np.array(d["B"]), np.array(d["F_abs"])
    out = {f"A{i + 1}{i + 1}": a[i][i] for i in range(6)}
    out.update({f"B{i + 1}{i + 1}": b[i][i] for i in range(6)})
    out.update({f"F{i + 1}": f[i] for i in range(6)})
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--folder", required=True, help="where the runs' JSON files go (and are reused from)")
    a = p.parse_args()
    folder = Path(a.folder)
    folder.mkdir(parents=True, exist_ok=True)
    runs = {}
    for lid, omega in RUNS:
        path = folder / f"lid_{lid}_{omega}.json"
        if not path.exists():
            subprocess.run([sys.executable, str(HERE / "bem_vs_capytaine.py"), "--bodies", "semisub", "--levels", "0,1,2",
                            "--thread-counts", "1", "--omega", omega, "--lid", lid, "--out", str(path)], check=True)
        runs[lid, omega] = {r["panels"]: r for r in json.loads(path.read_text())}
    pct = lambda x: f"{100 * x:+.2f}"  # noqa: E731
    for omega in ("0.5", "0.7"):
        off, same = runs["off", omega], runs["same", omega]
        print(f"\n**omega = {omega} rad/s**\n")
        print("| quantity | capytaine, 4272 panels, no lid | nami / capytaine - 1 [%], no lid: 1200 / 2304 / 4272 | the same, "
              "same lid | 2304 -> 4272 panels [%], nami / capytaine (no lid) | the lid's shift at 4272 [%], nami / capytaine "
              "(same lid) | status |")
        print("|---|---|---|---|---|---|---|")
        for k, unit in UNITS.items():
            ratio = lambda runs_, n: values(runs_[n], "nami")[k] / values(runs_[n], "capytaine")[k] - 1  # noqa: E731
            d_off, d_same = [ratio(off, n) for n in PANELS], [ratio(same, n) for n in PANELS]
            change = [values(off[4272], t)[k] / values(off[2304], t)[k] - 1 for t in ("nami", "capytaine")]
            shift = [values(same[4272], t)[k] / values(off[4272], t)[k] - 1 for t in ("nami", "capytaine")]
            converged = max(abs(x) for x in change) < 5e-3
            worst = max(abs(x) for x in d_off[1:] + d_same[1:])
            name = f"abs(F_ex,{k[1]})" if k[0] == "F" else k
            status = ("both converged to 0.5 %" if converged else "not converged to 0.5 %") + (
                ", within 0.5 %" if worst < 5e-3 else ", OUTSIDE 0.5 %")
            print(f"| {name} [{unit}] | {values(off[4272], 'capytaine')[k]:.4e} | {' / '.join(pct(x) for x in d_off)} | "
                  f"{' / '.join(pct(x) for x in d_same)} | {' / '.join(pct(x) for x in change)} | "
                  f"{' / '.join(pct(x) for x in shift)} | {status} |")
    own, off = runs["own", "0.7"], runs["off", "0.7"]
    print("\ncapytaine's own lid (generate_lid), omega = 0.7: lid panels capytaine / nami and the largest shift of "
          "capytaine's diagonal A, B, abs(F_ex) from its no-lid result [%]")
    for n in PANELS:
        shift = {k: values(own[n], "capytaine")[k] / values(off[n], "capytaine")[k] - 1 for k in UNITS}
        worst = max(shift, key=lambda k: abs(shift[k]))
        print(f"  {n} panels: lid {own[n]['capytaine_lid_panels']} / {own[n]['nami']['lid_panels']}, "
              f"largest shift {worst} {pct(shift[worst])}, nami vs capytaine own lids: dA {pct(own[n]['diff']['A'])} "
              f"dB {pct(own[n]['diff']['B'])} dF {pct(own[n]['diff']['F'])}")


if __name__ == "__main__":
    main()
