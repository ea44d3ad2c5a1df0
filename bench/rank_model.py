#!/usr/bin/python3
"""A model of the time per step of a 3D isph run (the torpedo's kind of scene) of 10^6 to 10^8
particles on 8 to 1024 MPI ranks, one core a rank, fitted to what this machine measured: the
per-rank compute of the step and of the PPE, the halo of Zoltan's HSFC parts, and BoomerAMG's
iterations over 1 to 16 ranks; the network's latency and bandwidth are a cluster's, assumed.
docs/performance.md ("A model of 10^6 to 10^8 particles") states every assumption.

    /usr/bin/python3 bench/rank_model.py [--inputs bench/rank_model_inputs.json]
        [--figure docs/figures/performance/rank_model.png] [--check-step S --check-owned M]

Prints a Markdown table (time per step, parallel efficiency against 8 ranks, memory a rank)
and draws the figure. --check-step compares the model with a measured 2-rank step.
"""
import argparse
import json
import math
import os
import sys

import numpy as np


def ghosts_per_owned(m, depth):
    """Ghosts over owned particles of a compact part of m particles, a cube of side m^(1/3)
    spacings grown by `depth` spacings on every side."""
    side = m ** (1.0 / 3.0)
    return (1.0 + 2.0 * depth / side) ** 3 - 1.0


def fit_depth(points, particles, key):
    """The depth (in spacings) whose cube parts give the measured halo best, over the parts
    that are compact (4 ranks or more: 2 and 3 ranks cut the tank in slabs)."""
    pts = [p for p in points if p["ranks"] >= 4]
    depths = np.linspace(0.5, 12.0, 2301)
    err = [sum((math.log(ghosts_per_owned(particles / p["ranks"], d)) - math.log(p[key])) ** 2
               for p in pts) for d in depths]
    return float(depths[int(np.argmin(err))])


class Model:
    def __init__(self, inputs, growth=1.0):
        meas, self.a = inputs["measured"], inputs["assumed"]
        halo = meas["halo"]
        self.s1 = fit_depth(halo["points"], halo["particles"], "g1")
        self.s2 = fit_depth(halo["points"], halo["particles"], "g2")
        it = meas["iterations"]["points"]
        k, i0 = np.polyfit([math.log2(p["ranks"]) for p in it], [p["iterations"] for p in it], 1)
        self.i0, self.k = float(i0), float(k) * growth
        c = meas["calibration"]
        self.phi = c["rows_per_particle"]
        rows = self.phi * c["owned_per_rank"]
        # run.json's ppe_solve holds the preconditioner's setup ("of which setup")
        other = (c["step_s"] - c["ppe_solve_s"]) / c["steps"]
        iterating = c["ppe_solve_s"] - c["ppe_setup_s"]
        # every stage outside the PPE, per owned particle and inner ghost (the ghosts beyond one
        # support get no neighbour rows)
        self.c_work = other / (c["owned_per_rank"] * (1.0 + c["g1"]))
        self.c_row = iterating / c["steps"] / (rows * c["iterations_per_solve"])
        self.c_setup = c["ppe_setup_s"] / c["steps"] / rows  # kept hierarchies, per step
        mem = meas["memory"]
        self.bytes_local = mem["bytes_per_owned"] / (1.0 + mem["g2"])

    def iterations(self, ranks):
        return self.i0 + self.k * math.log2(ranks)

    def step(self, n, ranks):
        """Seconds per step and its parts, for n particles on `ranks` ranks."""
        a = self.a
        m = n / ranks
        g1, g2 = ghosts_per_owned(m, self.s1), ghosts_per_owned(m, self.s2)
        it = self.iterations(ranks)
        rows = self.phi * m
        levels = max(1.0, math.log(self.phi * n / 100.0) / math.log(a["amg_coarsening"]))
        work = self.c_work * m * (1.0 + g1)
        ppe = self.c_row * rows * it + self.c_setup * rows
        latency = a["latency_s"] * (
            a["exchanges_per_step"] * a["neighbour_ranks"]
            + it * (levels * a["amg_messages_per_level"] * a["neighbour_ranks"] + 2 * math.log2(ranks)))
        volume = (a["bytes_per_ghost"] * g2 * m + it * levels * 8.0 * g1 * rows) / a[
            "bandwidth_bytes_per_s_per_rank"]
        return {"total": work + ppe + latency + volume, "work": work, "ppe": ppe,
                "latency": latency, "volume": volume, "g2": g2, "iterations": it}

    def memory(self, n, ranks):
        m = n / ranks
        return self.bytes_local * m * (1.0 + ghosts_per_owned(m, self.s2))


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser()
    ap.add_argument("--inputs", default=os.path.join(here, "rank_model_inputs.json"))
    ap.add_argument("--figure", default=os.path.join(here, "..", "docs", "figures", "performance",
                                                     "rank_model.png"))
    ap.add_argument("--check-step", type=float, help="a measured 2-rank step [s]")
    ap.add_argument("--check-owned", type=float, help="its owned particles a rank")
    args = ap.parse_args()
    try:
        with open(args.inputs) as f:
            inputs = json.load(f)
        model, slow = Model(inputs), Model(inputs, growth=inputs["assumed"]["iteration_growth"][1])
    except (OSError, ValueError, KeyError) as e:
        print(f"rank_model.py: {args.inputs}: {e}", file=sys.stderr)
        return 2
    print(f"fitted: halo depth {model.s1:.2f} / {model.s2:.2f} spacings (one / two supports), "
          f"iterations {model.i0:.2f} + {model.k:.2f} log2 P; per rank: {model.c_work * 1e6:.2f} us "
          f"an owned or inner-ghost particle outside the PPE, {model.c_row * 1e6:.3f} us a PPE row "
          f"an iteration, {model.c_setup * 1e6:.2f} us a row a step for the setup")
    if args.check_step:
        t = model.step(2 * args.check_owned, 2)["total"]
        print(f"check: the model gives {t:.2f} s a step for {args.check_owned:.0f} owned a rank on "
              f"2 ranks, measured {args.check_step:.2f} s ({t / args.check_step - 1:+.0%})")
    sizes = [1e6, 1e7, 1e8]
    ranks = [8, 16, 32, 64, 128, 256, 512, 1024]
    print("\n| particles | ranks | owned a rank | ghosts / owned | step [s] | of which PPE | "
          "latency + volume | efficiency vs 8 ranks | iterations x2 growth: step | memory a rank |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for n in sizes:
        base = model.step(n, 8)["total"] * 8
        for p in ranks:
            s, w = model.step(n, p), slow.step(n, p)
            print(f"| {n:.0e} | {p} | {n / p:,.0f} | {s['g2']:.2f} | {s['total']:.3g} | "
                  f"{s['ppe'] / s['total']:.0%} | {(s['latency'] + s['volume']) / s['total']:.0%} | "
                  f"{base / (s['total'] * p):.2f} | {w['total']:.3g} | "
                  f"{model.memory(n, p) / 1e9:.2f} GB |")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7.5, 5), dpi=200)
    for n, colour in zip(sizes, ("tab:blue", "tab:orange", "tab:green")):
        t = [model.step(n, p)["total"] for p in ranks]
        tw = [slow.step(n, p)["total"] for p in ranks]
        ax.loglog(ranks, t, "o-", color=colour, label=f"{n:.0e} particles")
        ax.fill_between(ranks, t, tw, color=colour, alpha=0.2)
        ax.loglog(ranks, [t[0] * 8 / p for p in ranks], ":", color=colour, lw=1)
    ax.set_xlabel("MPI ranks (one core each)")
    ax.set_ylabel("time per step [s]")
    ax.set_title("isph in 3D: modelled time per step (dotted: ideal from 8 ranks;\n"
                 "band: BoomerAMG iterations growing twice as fast as measured)", fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    os.makedirs(os.path.dirname(os.path.abspath(args.figure)), exist_ok=True)
    fig.tight_layout()
    fig.savefig(args.figure)
    print(f"\nfigure: {args.figure}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
