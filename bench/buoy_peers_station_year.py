"""nami, diwasp and wavespectra side by side on the records of the synthetic station-year (issue 12).

    bench/setup_peers.sh   # or any venv with diwasp==0.1.1, wavespectra==4.9.0, xarray, netCDF4
    PYTHONPATH=build/python .venv-bench/bin/python bench/buoy_peers_station_year.py \
        --folder /tmp/nami_station_year --records 12 [--climate /tmp/nami_station_year/climate_2.nc]

The folder is the one bench/buoy_station_year.py writes (twelve monthly CDIP-layout files, 17,532 records).
1. Per record, on `--records` records spread over the year (the same records for both tools, one process,
   interleaved so that the machine's load falls on both alike): `nami.buoy.analyze` (the Python call: quality
   control, Welch cross-spectra with 256-sample segments without overlap as diwasp's, 180 directions; and again with
   quality_control=False, the same work as diwasp's, which has no quality control) and diwasp's `dirspec` (nfft 256,
   dres 180, no smoothing) with each estimator both have: EMLM / MLM, IMLM, EMEP. diwasp has no MEM (Lygre &
   Krogstad), so MEM has no ratio. Median time per record, the ratio, and Hs / mean direction against the
   generator's truth.
2. With --climate (the output of `nami buoy batch` on the year): wavespectra's `spec.hs()`, `spec.tp()`,
   `spec.dpm()`, `spec.dspr()` on the climate's efth, timed, against the batch's own hm0, tp, dpm, dspr.
"""
import os

# One core for each tool, as nami's per-record analysis uses: numpy's OpenBLAS threads otherwise spin between
# diwasp's calls and take the second core from whichever tool runs next (8 % of a nami-only loop's samples).
for _v in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

import argparse  # noqa: E402
import statistics  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from nami import buoy  # noqa: E402
from diwasp import EstimationMethod, EstimationParameters, InstrumentData, SensorType, dirspec

sys.path.insert(0, str(Path(__file__).resolve().parent))
import buoy_station_year as year  # noqa: E402  (the generator's sea states: the truth)

METHODS = [("mlm", EstimationMethod.EMLM), ("imlm", EstimationMethod.IMLM), ("emep", EstimationMethod.EMEP), ("mem", None)]


def records(folder, count):
    files = sorted(folder.glob("synthetic_*.nc"))
    chosen = np.linspace(0, year.RECORDS_PER_YEAR - 1, count).round().astype(int)
    edges = np.linspace(0, year.RECORDS_PER_YEAR, len(files) + 1).round().astype(int)
    out = []
    for g in chosen:
        f = int(np.searchsorted(edges, g, side="right") - 1)
        out.append((g, buoy.read_cdip(str(files[f]), int(g - edges[f]))))
    return out


def diwasp_run(record, method):
    x = np.asarray(record["samples"]).T.copy()
    layout = np.array([[0.0, 0.0, year.DEPTH]] * 3).T  # z above the bed: at the surface
    inst = InstrumentData(data=x, layout=layout, datatypes=[SensorType.ELEV, SensorType.DSPX, SensorType.DSPY],
                          depth=year.DEPTH, fs=1.0 / record["time_step"])
    ep = EstimationParameters(method=method, nfft=256, dres=180, iter=100, smooth=False)
    return dirspec(inst, ep, verbose=0)


def timed(f):
    t0 = time.perf_counter()
    out = f()
    return time.perf_counter() - t0, out


def mean_direction_from(freq, dirs_deg, efth):
    d = efth.sum(axis=0)
    a = np.radians(dirs_deg)
    return np.degrees(np.arctan2((d * np.sin(a)).sum(), (d * np.cos(a)).sum())) % 360


def angle_diff(a, b):
    return abs((a - b + 180) % 360 - 180)


def per_record(folder, count):
    rng = np.random.default_rng(2021)
    hs_true, _, dp_true = year.sea_states(year.RECORDS_PER_YEAR, rng)
    chosen = records(folder, count)
    rows = []
    for name, dmethod in METHODS:
        tn, tq, td, hs_n, hs_d, dir_n, dir_d = [], [], [], [], [], [], []
        for g, rec in chosen:
            float(np.asarray(rec["samples"]).sum())  # the record in cache for every timed call alike
            # Each nami call once untimed first: after diwasp's tens of milliseconds the caches and branch predictors
            # hold diwasp's work, which would charge a cold start to a call of under a millisecond (in a batch the
            # code is warm). diwasp's calls are long enough for their own start not to matter.
            buoy.analyze(rec, method=name, depth=year.DEPTH, overlap=0, freq_min_hz=0.03, freq_max_hz=0.5, allow_no_convergence=True)
            t, a = timed(lambda: buoy.analyze(rec, method=name, depth=year.DEPTH, overlap=0, freq_min_hz=0.03, freq_max_hz=0.5,
                                              allow_no_convergence=True))
            tn.append(t)
            # The same work as diwasp's (which has no quality control): cross-spectra and the estimator only.
            buoy.analyze(rec, method=name, depth=year.DEPTH, overlap=0, freq_min_hz=0.03, freq_max_hz=0.5,
                         allow_no_convergence=True, quality_control=False)
            t_bare, _ = timed(lambda: buoy.analyze(rec, method=name, depth=year.DEPTH, overlap=0, freq_min_hz=0.03,
                                                   freq_max_hz=0.5, allow_no_convergence=True, quality_control=False))
            tq.append(t_bare)
            hs_n.append(a["hm0"] / hs_true[g] - 1)
            dir_n.append(angle_diff(mean_direction_from(a["freq"], a["dir"], np.nan_to_num(a["efth"])), dp_true[g]))
            if dmethod is None:
                continue
            t, (sm, info) = timed(lambda: diwasp_run(rec, dmethod))
            td.append(t)
            hs_d.append(info.hsig / hs_true[g] - 1)
            S = np.asarray(sm.S)
            naut = (90.0 - np.asarray(sm.dirs)) % 360.0  # diwasp: coming from, counter-clockwise from east
            dir_d.append(angle_diff(mean_direction_from(np.asarray(sm.freqs), naut, S), dp_true[g]))
        med = statistics.median
        row = [name, f"{1e3 * med(tn):.2f}", f"{1e3 * med(tq):.2f}", f"{med(np.abs(hs_n)):.3f}", f"{med(dir_n):.1f}"]
        if td:
            row += [f"{1e3 * med(td):.1f}", f"{med(np.abs(hs_d)):.3f}", f"{med(dir_d):.1f}", f"{med(td) / med(tn):.0f}",
                    f"{med(td) / med(tq):.0f}"]
        else:
            row += ["(no MEM in diwasp)", "-", "-", "-", "-"]
        rows.append(row)
    print(f"Per record, median over {count} records of the synthetic year (truth: the generator's Hs and Dp):\n")
    print("| estimator | nami [ms] | nami without QC [ms] | nami median abs(Hs/true - 1) | nami mean dir error [deg] | "
          "diwasp [ms] | diwasp median abs(Hs/true - 1) | diwasp mean dir error [deg] | diwasp / nami | "
          "diwasp / nami without QC |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print("| " + " | ".join(r) + " |")


def climate_stats(path):
    import xarray as xr
    import wavespectra  # noqa: F401  (registers the .spec accessor)

    ds = xr.open_dataset(path)
    t0 = time.perf_counter()
    spec = ds.efth.fillna(0).spec
    hs = spec.hs().values
    tp = spec.tp().values
    dpm = spec.dpm().values
    dspr = spec.dspr().values
    wall = time.perf_counter() - t0
    ok = ds.status.values == "analysed"
    print(f"\nwavespectra {wavespectra.__version__} on the climate's efth ({ok.sum()} records): "
          f"hs, tp, dpm, dspr in {wall:.1f} s")
    for name, ours, theirs in (("hs", ds.hm0.values, hs), ("tp", ds.tp.values, tp)):
        rel = np.abs(theirs[ok] / ours[ok] - 1)
        print(f"  {name}: median |wavespectra / nami - 1| = {np.median(rel):.2e}, max {rel.max():.2e}")
    for name, ours, theirs in (("dpm", ds.dpm.values, dpm), ("dspr", ds.dspr.values, dspr)):
        d = angle_diff(theirs[ok], ours[ok])
        print(f"  {name}: median |wavespectra - nami| = {np.median(d):.2f} deg, max {d.max():.2f} deg")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--folder", type=Path, required=True)
    p.add_argument("--records", type=int, default=12)
    p.add_argument("--climate", type=Path)
    args = p.parse_args()
    per_record(args.folder, args.records)
    if args.climate:
        climate_stats(args.climate)


if __name__ == "__main__":
    sys.exit(main())
