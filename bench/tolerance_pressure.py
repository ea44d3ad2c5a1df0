#!/usr/bin/env python3
"""What PPE tolerance the pressure snapshots need (issue 6).

Runs the dam break with the default solver (amg-pcg) at several tolerances, and once with the
paper's Jacobi-PCG at 1e-9, and compares each run's particle pressures with the amg-pcg 1e-9 run
at the figure's times (the snapshots isph-render draws), and the pressure at the
left wall's foot (a probe at x = y = 0.01 m, under the collapsing column) over the whole run. Jacobi-PCG against amg-pcg, both at 1e-9, is the floor: two solves of the same
systems to the same tolerance already differ by that much, so a looser tolerance whose change
stays at the floor cannot be told from 1e-9 in the results.

Pressure differences are in units of rho0 g H (H the column's height, the scale of the
snapshots' colour range), over fluid particles, as RMS and max. Particles are compared by index
(runs keep one particle order); the snapshot at t compares the same particles wherever each run
moved them, so late in the run the floor grows as the runs' round-off grows.
  /usr/bin/python3 bench/tolerance_pressure.py [--res a/40,a/80] [--threads 2]
writes output/report/tolerance_pressure.{csv,md}.
"""
import argparse
import base64
import csv
import json
import os
import re
import struct
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "output", "report")
RES = {"a/20": 0.01, "a/40": 0.005, "a/80": 0.0025}
RUNS = [("amg-pcg", 1e-9), ("jacobi-pcg", 1e-9), ("amg-pcg", 1e-6), ("amg-pcg", 1e-5),
        ("amg-pcg", 1e-4), ("amg-pcg", 1e-3)]
RHO_G_H = 1000.0 * 9.81 * 0.4  # the column is 2a = 0.4 m high


def data_array(xml, name):
    """The values of one binary (base64, UInt64 header) Float64 or UInt8 DataArray of a .vtp."""
    m = re.search(r'<DataArray type="(\w+)" Name="%s"[^>]*format="binary">\s*([A-Za-z0-9+/=]+)' % name, xml)
    if not m:
        sys.exit(f"no DataArray {name}")
    raw = base64.b64decode(m.group(2))
    nbytes = struct.unpack("<Q", raw[:8])[0]
    fmt = {"Float64": "d", "UInt8": "B", "Int32": "i", "Int64": "q"}[m.group(1)]
    return struct.unpack("<%d%s" % (nbytes // struct.calcsize(fmt), fmt), raw[8:8 + nbytes])


def snapshot(path):
    xml = open(path).read()
    t = float(re.search(r'Name="TimeValue"[^>]*>([^<]+)<', xml).group(1))
    return t, data_array(xml, "pressure"), data_array(xml, "kind")


def run(res, solver, tol, threads, work):
    out = os.path.join(work, f"{res.replace('/', '_')}_{solver}_{tol:g}")
    cmd = [os.path.join(ROOT, "build", "isph-render"), os.path.join(ROOT, "scenes", "dam_break.json"),
           "--out", out, "--threads", str(threads), "--no-video", "--quiet",
           "--set", f"d0={RES[res]}", "--set", f"solver.type={solver}", "--set", f"solver.tolerance={tol}",
           "--set", "output.frames=false",
           "--set", 'probes=[{"type": "pressure", "name": "p_base", "at": [0.01, 0.01]}]']
    t0 = time.monotonic()
    subprocess.run(cmd, check=True, env=dict(os.environ, OMP_WAIT_POLICY="PASSIVE"))
    wall = time.monotonic() - t0
    rj = json.load(open(os.path.join(out, "run.json")))
    snaps = {}
    for f in sorted(os.listdir(os.path.join(out, "particles"))):
        if f.endswith(".vtp") and "diverged" not in f:
            t, p, kind = snapshot(os.path.join(out, "particles", f))
            snaps[round(t, 9)] = (p, kind)
    with open(os.path.join(out, "probes.csv")) as fh:
        rows = list(csv.DictReader(fh))
    # an empty cell: no fluid at the probe, so the air's P = 0
    probe = [float(r["p_base [Pa]"] or 0.0) for r in rows]
    return {"wall": wall, "run": rj, "snaps": snaps, "probe": probe}


def differences(a, b, times):
    out = {}
    for t in times:
        pa, kind = a["snaps"][t]
        pb, _ = b["snaps"][t]
        d = [abs(x - y) / RHO_G_H for x, y, k in zip(pa, pb, kind) if k == 0]
        out[t] = ((sum(v * v for v in d) / len(d)) ** 0.5, max(d))
    n = min(len(a["probe"]), len(b["probe"]))
    dp = [abs(a["probe"][i] - b["probe"][i]) / RHO_G_H for i in range(n)]
    out["probe"] = ((sum(v * v for v in dp) / n) ** 0.5, max(dp))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--res", default="a/40,a/80")
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args()
    os.makedirs(OUT, exist_ok=True)
    work = os.path.join(OUT, "tolerance_runs")
    scene = json.load(open(os.path.join(ROOT, "scenes", "dam_break.json")))
    times = [round(t, 9) for t in scene["figure"]["times"]]
    table = []
    for res in a.res.split(","):
        runs = {}
        for solver, tol in RUNS:
            runs[(solver, tol)] = run(res, solver, tol, a.threads, work)
            print(f"{res} {solver} {tol:g}: {runs[(solver, tol)]['wall']:.1f} s", file=sys.stderr)
        ref = runs[("amg-pcg", 1e-9)]
        for (solver, tol), r in runs.items():
            if r is ref:
                continue
            d = differences(r, ref, times)
            table.append({"resolution": res, "solver": solver, "tolerance": tol, "wall_s": round(r["wall"], 2),
                          **{f"rms_t{t:g}": f"{d[t][0]:.2e}" for t in times},
                          **{f"max_t{t:g}": f"{d[t][1]:.2e}" for t in times},
                          "probe_rms": f"{d['probe'][0]:.2e}", "probe_max": f"{d['probe'][1]:.2e}"})
    keys = list(table[0].keys())
    with open(os.path.join(OUT, "tolerance_pressure.csv"), "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=keys)
        w.writeheader()
        w.writerows(table)
    with open(os.path.join(OUT, "tolerance_pressure.md"), "w") as fh:
        fh.write("| " + " | ".join(keys) + " |\n|" + "---|" * len(keys) + "\n")
        for r in table:
            fh.write("| " + " | ".join(str(r[k]) for k in keys) + " |\n")
    print(open(os.path.join(OUT, "tolerance_pressure.md")).read())


if __name__ == "__main__":
    main()
