"""nami's 3-D panel method side by side with capytaine 3.0 on identical meshes (issue 10, docs/benchmarks.md
"Issue 10: symmetry planes and capytaine side by side").

Meshes: nami writes each body as a WAMIT .gdf with its planes of symmetry (ISX = ISY = 1, a quarter listed:
`nami hydro bem --body ... --write-mesh FILE`); both tools read that same file (capytaine:
cpt.load_mesh(FILE, file_format="gdf") -> a ReflectionSymmetricMesh of both planes). Bodies: the floating
hemisphere (R = 1 m), the truncated vertical cylinder (R = 1 m, draft 1 m) and the semi-submersible of
examples/semisub.toml at its draft, at 1,000-4,000 panels. Deep water (or --depth H [m]), g = 9.81, rho = 1000, rotation centre
at the origin. One frequency each: 6 radiation problems and 1 diffraction problem (heading 0). Each tool at its
best settings: capytaine with its lid (mesh.generate_lid just below z = 0) and its symmetries, the default
Delhommeau Green function and LU engine; nami with its lid and its symmetry planes (--symmetry auto), and for
reference without them (--symmetry off). Each run is a fresh process (peak memory = its ru_maxrss, the imports'
resident size reported separately), threads set by OMP_NUM_THREADS (capytaine's Fortran/BLAS) and threads=
(nami). Times are the solve only (capytaine: solve_all of the 7 problems; nami: nami.hydro.bem of one frequency,
which includes its Green-function table set-up, ~45 ms), wall and CPU.

--lid off: neither tool uses a lid; --lid same: capytaine takes nami's own lid (rebuilt here from the mesh by nami's
rule, src/bem/body_mesh.cpp lid_panels; its panel count checked against nami's) as its lid_mesh, so that both solve
the same hull and lid (issue 10, semisym). --omega overrides the bodies' frequencies.

Run (from the worktree, after building _core and nami_cli):
  PYTHONPATH=build/python /work/venv-ship/bin/python bench/bem_vs_capytaine.py [--quick] [--out FILE.json]
"""
import argparse
import json
import os
import platform
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

G, RHO = 9.81, 1000.0
DOFS = ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]
ROOT = Path(__file__).resolve().parent.parent
NAMI = ROOT / "build" / "bin" / "nami"

# (name, nami mesh arguments, omega [rad/s]): omega where both tools converge, away from irregular frequencies.
BODIES = {
    "hemisphere": (["--body", "hemisphere:1"], 3.132),  # K a = omega^2 a / g = 1
    "cylinder": (["--body", "cylinder:1,1"], 2.0),
    "semisub": (["--case", str(ROOT / "examples" / "semisub.toml")], 0.5),
}
# Panel sizes [m] giving about 1,000 / 2,000 / 4,000 panels.
SIZES = {
    "hemisphere": [0.1, 0.07, 0.05],
    "cylinder": [0.12, 0.085, 0.06],
    "semisub": [11.0, 7.5, 5.5],  # 1200, 2304, 4272 panels (two planes at every size since semisym)
}


def rss_mb():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def worker_nami(gdf, omega, threads, symmetry, depth, lid="own", self_term="flux"):
    import xarray  # noqa: F401  (imported before the clock, as capytaine's worker imports capytaine and xarray:
    from nami import hydro  # nami.hydro.bem imports it on its first call, ~0.5 s of CPU that is not the solve)

    base = rss_mb()
    t0, c0 = time.perf_counter(), time.process_time()
    ds = hydro.bem([omega], [0.0], mesh=gdf, depth=depth, rho=RHO, g=G, threads=threads,
                   lid="off" if lid == "off" else "on", symmetry=symmetry, self_term=self_term)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    a = ds.added_mass.isel(omega=0).values.tolist()
    b = ds.radiation_damping.isel(omega=0).values.tolist()
    f = ds.excitation_force.isel(omega=0, wave_direction=0).values
    return dict(wall=wall, cpu=cpu, rss_mb=rss_mb(), base_rss_mb=base, A=a, B=b, F_abs=[abs(x) for x in f],
                panels=int(ds.attrs.get("panels", 0)) if "panels" in ds.attrs else None,
                lid_panels=int(str(ds.attrs["lid_panels_per_omega"]).split(",")[0]) if "lid_panels_per_omega" in ds.attrs else None)


def nami_lid(mesh):
    """nami's automatic lid for this hull, as a capytaine mesh with the hull's planes: nami's rule
    (src/bem/solver.cpp, src/bem/body_mesh.cpp lid_panels) rebuilt with numpy, not nami's code: cells of
    size sqrt(mean hull panel area) on a grid over the waterline's bounding box (an even count and mirrored nodes
    when the box is centred on x = 0 / y = 0), kept when their corners and centre (moved in by 1e-6 of the size)
    are inside the waterline by the even-odd rule; on z = -size/4."""
    import numpy as np
    import capytaine as cpt

    full = mesh.merged()
    size = float(np.sqrt(np.mean(full.faces_areas)))
    v, faces = full.vertices, full.faces
    tol = 1e-6 * (1 + float(np.max(full.faces_radiuses)))
    a, b = v[faces], v[np.roll(faces, -1, axis=1)]
    on = (np.abs(a[..., 2]) <= tol) & (np.abs(b[..., 2]) <= tol)
    a, b = a[on][:, :2], b[on][:, :2]

    def grid(lo, hi):
        count = max(1, int(np.ceil((hi - lo) / size - 1e-9)))
        if abs(lo + hi) > tol:
            return lo + (hi - lo) * np.arange(count + 1) / count
        count += count % 2
        out = -0.5 * (hi - lo) + (hi - lo) * np.arange(count + 1) / count
        out[count // 2:] = -out[count // 2::-1]
        return out

    def inside(x, y):
        x, y = x[:, None], y[:, None]
        crosses = (a[None, :, 1] > y) != (b[None, :, 1] > y)
        with np.errstate(divide="ignore", invalid="ignore"):
            xc = a[None, :, 0] + (y - a[None, :, 1]) * (b[None, :, 0] - a[None, :, 0]) / (b[None, :, 1] - a[None, :, 1])
        return (np.sum(crosses & (x < xc), axis=1) % 2) == 1

    X = grid(min(a[:, 0].min(), b[:, 0].min()), max(a[:, 0].max(), b[:, 0].max()))
    Y = grid(min(a[:, 1].min(), b[:, 1].min()), max(a[:, 1].max(), b[:, 1].max()))
    i, j = np.meshgrid(np.arange(len(X) - 1), np.arange(len(Y) - 1), indexing="ij")
    i, j = i.ravel(), j.ravel()
    s = 1e-6 * size
    x0, x1, y0, y1 = X[i] + s, X[i + 1] - s, Y[j] + s, Y[j + 1] - s
    keep = (inside(x0, y0) & inside(x1, y0) & inside(x1, y1) & inside(x0, y1) & inside(0.5 * (x0 + x1), 0.5 * (y0 + y1)))
    # The hull's planes (load_mesh: yOz outside, xOz inside when both): keep the cells of the quarter (half) only.
    hull_planes = []
    m = mesh
    while isinstance(m, cpt.ReflectionSymmetricMesh):
        hull_planes.append(m.plane)
        m = m.half
    if "yOz" in hull_planes:
        keep &= X[i] >= -tol
    if "xOz" in hull_planes:
        keep &= Y[j] >= -tol
    i, j = i[keep], j[keep]
    z = -0.25 * size
    verts = np.concatenate([np.stack([X[i], Y[j], np.full(len(i), z)], 1), np.stack([X[i + 1], Y[j], np.full(len(i), z)], 1),
                            np.stack([X[i + 1], Y[j + 1], np.full(len(i), z)], 1), np.stack([X[i], Y[j + 1], np.full(len(i), z)], 1)])
    n = len(i)
    lid = cpt.Mesh(verts, np.stack([np.arange(n), n + np.arange(n), 2 * n + np.arange(n), 3 * n + np.arange(n)], 1), name="nami lid")
    for plane in reversed(hull_planes):
        lid = cpt.ReflectionSymmetricMesh(lid, plane=plane)
    return lid


def worker_capytaine(gdf, omega, threads, depth, lid_mode="own"):
    import numpy as np
    import capytaine as cpt

    cpt.set_logging("WARNING")
    mesh = cpt.load_mesh(gdf, file_format="gdf")
    if lid_mode == "own":
        lid = mesh.generate_lid(z=-0.01 * float(np.sqrt(np.mean(mesh.merged().faces_areas))))
    elif lid_mode == "same":
        lid = nami_lid(mesh)
    else:
        lid = None
    body = cpt.FloatingBody(mesh=mesh, lid_mesh=lid, dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, 0)))
    solver = cpt.BEMSolver()
    problems = [cpt.RadiationProblem(body=body, radiating_dof=d, omega=omega, water_depth=depth, rho=RHO, g=G)
                for d in DOFS]
    problems.append(cpt.DiffractionProblem(body=body, wave_direction=0.0, omega=omega, water_depth=depth, rho=RHO, g=G))
    base = rss_mb()
    t0, c0 = time.perf_counter(), time.process_time()
    results = solver.solve_all(problems, progress_bar=False)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    ds = cpt.assemble_dataset(results)
    a = ds.added_mass.isel(omega=0).sel(radiating_dof=DOFS, influenced_dof=DOFS).values.tolist()
    b = ds.radiation_damping.isel(omega=0).sel(radiating_dof=DOFS, influenced_dof=DOFS).values.tolist()
    f = ds.excitation_force.isel(omega=0, wave_direction=0).sel(influenced_dof=DOFS).values
    return dict(wall=wall, cpu=cpu, rss_mb=rss_mb(), base_rss_mb=base, A=a, B=b, F_abs=[abs(x) for x in f],
                panels=int(mesh.nb_faces), lid_panels=0 if lid is None else int(lid.nb_faces))


def run_worker(tool, gdf, omega, threads, depth, symmetry="auto", lid="own", self_term="flux"):
    env = dict(os.environ, OMP_NUM_THREADS=str(threads), OPENBLAS_NUM_THREADS=str(threads), MKL_NUM_THREADS=str(threads))
    cmd = [sys.executable, __file__, "--worker", tool, "--gdf", gdf, "--omega", str(omega), "--threads", str(threads),
           "--symmetry", symmetry, "--depth", str(depth), "--lid", lid, "--self-term", self_term]
    out = subprocess.run(cmd, env=env, capture_output=True, text=True, check=False)
    if out.returncode != 0:
        raise RuntimeError(f"{tool} failed on {gdf}:\n{out.stderr[-3000:]}")
    return json.loads(out.stdout.strip().splitlines()[-1])


def write_mesh(body, size, folder):
    args, _ = BODIES[body]
    path = str(Path(folder) / f"{body}_{size:g}.gdf")
    subprocess.run([str(NAMI), "hydro", "bem", *args, "--panel-size", str(size), "--write-mesh", path], check=True)
    return path


def relative_differences(nami, cpt):
    """Largest |nami/capytaine - 1| over the diagonal added mass and damping and |F_exc| (terms above 1e-3 of
    the largest of their kind in the same unit group)."""
    import numpy as np

    out = {}
    for key in ("A", "B"):
        x, y = np.array(nami[key]), np.array(cpt[key])
        diag = [i for i in range(6) if abs(y[i][i]) > 1e-3 * max(abs(y[j][j]) for j in range(6) if (j < 3) == (i < 3))]
        out[key] = max(abs(x[i][i] / y[i][i] - 1) for i in diag)
    x, y = np.array(nami["F_abs"]), np.array(cpt["F_abs"])
    keep = [i for i in range(6) if y[i] > 1e-3 * max(y[j] for j in range(6) if (j < 3) == (i < 3))]
    out["F"] = max(abs(x[i] / y[i] - 1) for i in keep)
    out["dofs"] = {f"{key}{i + 1}{i + 1}": float(np.array(nami[key])[i][i] / np.array(cpt[key])[i][i] - 1)
                   for key in ("A", "B") for i in range(6)}
    out["dofs"].update({f"F{i + 1}": float(x[i] / y[i] - 1) for i in range(6)})
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--worker")
    p.add_argument("--gdf")
    p.add_argument("--omega", type=float, help="angular frequency [rad/s] for every body (default: each body's own)")
    p.add_argument("--lid", default="own", choices=["own", "off", "same"],
                   help="own: each tool its own lid; off: no lid; same: capytaine takes nami's lid")
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--symmetry", default="auto")
    p.add_argument("--depth", type=float, default=float("inf"), help="water depth [m] (default inf: deep water)")
    p.add_argument("--quick", action="store_true", help="the ~1,000-panel meshes only")
    p.add_argument("--bodies", default="hemisphere,cylinder,semisub")
    p.add_argument("--levels", default="0,1", help="indices into the panel sizes (0: ~1,000, 1: ~2,000, 2: ~4,000)")
    p.add_argument("--thread-counts", default="1,2")
    p.add_argument("--reference-off", action="store_true", help="also run nami with --symmetry off")
    p.add_argument("--self-term", default="flux", choices=["flux", "flat"],
                   help="nami's self term (flat: the classical constant-panel method, capytaine's discrete problem)")
    p.add_argument("--out")
    a = p.parse_args()
    if a.worker == "nami":
        print(json.dumps(worker_nami(a.gdf, a.omega, a.threads, a.symmetry, a.depth, a.lid, a.self_term)))
        return
    if a.worker == "capytaine":
        print(json.dumps(worker_capytaine(a.gdf, a.omega, a.threads, a.depth, a.lid)))
        return
    levels = [0] if a.quick else [int(x) for x in a.levels.split(",")]
    rows = []
    print(f"# {platform.node()} {platform.processor() or platform.machine()}, {os.cpu_count()} cpus, load {os.getloadavg()}, "
          f"{time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}", flush=True)
    with tempfile.TemporaryDirectory() as folder:
        for body in a.bodies.split(","):
            for level in levels:
                size = SIZES[body][level]
                gdf = write_mesh(body, size, folder)
                omega = a.omega if a.omega is not None else BODIES[body][1]
                for threads in [int(x) for x in a.thread_counts.split(",")]:
                    c = run_worker("capytaine", gdf, omega, threads, a.depth, lid=a.lid)
                    n = run_worker("nami", gdf, omega, threads, a.depth, lid=a.lid, self_term=a.self_term)
                    if a.lid == "same" and n["lid_panels"] is not None and n["lid_panels"] != c["lid_panels"]:
                        raise RuntimeError(f"nami's lid has {n['lid_panels']} panels, the rebuilt one {c['lid_panels']}")
                    row = dict(body=body, panel_size=size, panels=c["panels"], capytaine_lid_panels=c["lid_panels"],
                               omega=omega, threads=threads, depth=a.depth, lid=a.lid, self_term=a.self_term, nami=n, capytaine=c,
                               diff=relative_differences(n, c), load=os.getloadavg()[0])
                    if a.reference_off:
                        row["nami_off"] = run_worker("nami", gdf, omega, threads, a.depth, "off")
                    rows.append(row)
                    print(f"{body:10s} {c['panels']:5d} panels {threads} thr | capytaine {c['wall']:7.2f} s wall {c['cpu']:7.2f} s cpu "
                          f"{c['rss_mb']:6.0f} MB | nami {n['wall']:7.2f} s wall {n['cpu']:7.2f} s cpu {n['rss_mb']:6.0f} MB | "
                          f"wall ratio {c['wall'] / n['wall']:5.2f} cpu ratio {c['cpu'] / n['cpu']:5.2f} | "
                          f"dA {row['diff']['A']:.2%} dB {row['diff']['B']:.2%} dF {row['diff']['F']:.2%} "
                          f"| lid {c['lid_panels']} / {n['lid_panels']}"
                          + (f" | nami off {row['nami_off']['wall']:.2f} s" if a.reference_off else ""), flush=True)
    if a.out:
        Path(a.out).write_text(json.dumps(rows, indent=1))


if __name__ == "__main__":
    main()
