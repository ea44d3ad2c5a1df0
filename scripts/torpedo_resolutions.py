#!/usr/bin/python3
"""The torpedo's penetration at two or more resolutions: each run's cylinder bottom below the
still water, s(t) = depth - (y(t) - R), from its bodies.csv, on one plot and in one table at the
output times the runs share, with each run's difference from the finest (the last given).

    /usr/bin/python3 scripts/torpedo_resolutions.py LABEL=OUTPUT_DIR [LABEL=OUTPUT_DIR ...]
        [--depth 0.25] [--out docs/figures/validation/torpedo_resolutions.png]

OUTPUT_DIR is what `isph-render scenes/torpedo_entry.json --out OUTPUT_DIR` (or the fine scene)
wrote: run.json, whose bodies give R, and bodies.csv. Writes the PNG and prints the table as
Markdown. Exit 2 with a message naming the file when something is missing or malformed.
"""
import argparse
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


class InputProblem(Exception):
    pass


def read_run(label, out_dir, depth):
    run_json, table = os.path.join(out_dir, "run.json"), os.path.join(out_dir, "bodies.csv")
    try:
        run = json.load(open(run_json))
    except (OSError, ValueError) as e:
        raise InputProblem(f"{run_json}: {e}")
    bodies = run.get("bodies") or []
    if len(bodies) != 1 or "radius" not in bodies[0]:
        raise InputProblem(f"{run_json}: /bodies: expected one cylinder with a radius")
    radius = float(bodies[0]["radius"])
    try:
        rows = list(csv.DictReader(open(table)))
        t = [float(r["time [s]"]) for r in rows]
        s = [depth - (float(r["y [m]"]) - radius) for r in rows]
    except (OSError, KeyError, ValueError) as e:
        raise InputProblem(f"{table}: {e} (expected the columns 'time [s]' and 'y [m]')")
    if not t:
        raise InputProblem(f"{table}: no rows")
    return {"label": label, "t": t, "s": s, "D": 2 * radius, "d0": run.get("d0"),
            "status": run.get("status"), "particles": (run.get("particles") or {}).get("total")}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", nargs="+", help="LABEL=OUTPUT_DIR, coarsest first")
    ap.add_argument("--depth", type=float, default=0.25, help="still-water depth [m] (0.25)")
    ap.add_argument("--out", default="docs/figures/validation/torpedo_resolutions.png")
    a = ap.parse_args()
    try:
        runs = []
        for spec in a.runs:
            if "=" not in spec:
                raise InputProblem(f"argument '{spec}': expected LABEL=OUTPUT_DIR")
            label, d = spec.split("=", 1)
            runs.append(read_run(label, d, a.depth))
    except InputProblem as e:
        print(f"torpedo_resolutions.py: {e}", file=sys.stderr)
        return 2
    D = runs[0]["D"]
    fig, ax = plt.subplots(figsize=(6.4, 4.0), dpi=200)
    for r in runs:
        ax.plot(r["t"], [v / D for v in r["s"]], label=f"{r['label']} ({r['particles']} particles)")
    ax.axhline(0.0, color="0.6", lw=0.8)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("penetration s / D")
    ax.set_title("Torpedo entry (3D): the cylinder's bottom below the still water")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    os.makedirs(os.path.dirname(a.out) or ".", exist_ok=True)
    fig.savefig(a.out)
    # the table at the finest run's times that every run has (to 1e-9 s)
    fine = runs[-1]
    shared = [t for t in fine["t"] if all(any(abs(t - u) < 1e-9 for u in r["t"]) for r in runs)]
    head = "| t [s] | " + " | ".join(f"s/D {r['label']}" for r in runs)
    head += "".join(f" | {r['label']} - {fine['label']} [D]" for r in runs[:-1]) + " |"
    print(head)
    print("|" + "---|" * (1 + 2 * len(runs) - 1))
    for t in shared:
        vals = [r["s"][min(range(len(r["t"])), key=lambda k: abs(r["t"][k] - t))] / D for r in runs]
        print(f"| {t:.2f} | " + " | ".join(f"{v:.4f}" for v in vals)
              + "".join(f" | {v - vals[-1]:+.4f}" for v in vals[:-1]) + " |")
    print(f"\nwrote {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
