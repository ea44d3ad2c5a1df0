#!/usr/bin/env bash
# The fast-solver issue's targets, measured side by side in one run (2 threads):
#  1. the 1 m x 2 m dam-break column in a 4 m x 4 m tank at d0 = 0.01 m (20k fluid particles) to
#     t = 0.5 s with the paper's Jacobi-PCG and the default amg-pcg, both at 1e-9, and amg-pcg at
#     its default tolerance, alternated, repeated: wall time, PPE solve time and the ratio at
#     1e-9, front error against Martin & Moyce;
#  2. cost per particle-step from ~10k to ~320k fluid particles (the same column, 30 steps);
#  3. peak memory (max RSS) per particle at each size.
#   bash bench/targets.sh [repeats]      -> output/report/targets.jsonl and a summary on stdout
set -euo pipefail
cd "$(dirname "$0")/.."
reps="${1:-2}"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build -j2 --target isph-bench > /dev/null
export OMP_WAIT_POLICY=PASSIVE
mkdir -p output/report
out=output/report/targets.jsonl
: > "$out"
col=(--set 'fluid.0.box.max=[1.0,2.0]' --set 'walls.0.max=[4.0,4.0]' --set 'domain.max=[4.5,4.5]'
     --set 'probes=[]' --set name=dam_break_column_1m)
# the PPE ratio is taken at one tolerance, the paper's 1e-9; the wall-time target with the
# default solver at its default tolerance (1e-6 in 2D, see bench/README.md)
for r in $(seq "$reps"); do
  for run in jacobi-pcg:1e-9 amg-pcg:1e-9 amg-pcg:default; do
    s=${run%%:*}; tol=${run##*:}
    tset=(); [ "$tol" != default ] && tset=(--set solver.tolerance=$tol)
    ./build/isph-bench scenes/dam_break.json --threads 2 "${col[@]}" --set d0=0.01 --set time.end=0.5 \
      --set solver.type=$s "${tset[@]}" \
      | sed "s/^{/{\"target\": \"column\", \"solver\": \"$s\", \"tolerance\": \"$tol\", /" | tee -a "$out"
  done
done
for d0 in 0.0141 0.00707 0.00354 0.0025; do
  ./build/isph-bench scenes/dam_break.json --threads 2 "${col[@]}" --set d0=$d0 --set time.end=10 --steps 30 \
    | sed "s/^{/{\"target\": \"scaling\", \"solver\": \"amg-pcg\", /" | tee -a "$out"
done
/usr/bin/python3 - "$out" <<'PY'
import json, statistics, sys, os, platform
rows = [json.loads(l) for l in open(sys.argv[1])]
print(f"\nmachine: {platform.machine()}, {os.cpu_count()} cores; 2 threads")
runs = (("jacobi-pcg", "1e-9"), ("amg-pcg", "1e-9"), ("amg-pcg", "default"))
col = {k: [r for r in rows if r["target"] == "column" and (r["solver"], r["tolerance"]) == k] for k in runs}
med = lambda rs, k: statistics.median(r[k] if k in r else r["stages_s"][k] for r in rs)
for (s, tol), rs in col.items():
    print(f"column {s} {tol}: wall {med(rs, 'wall_s'):.1f} s, PPE solve {med(rs, 'ppe_solve'):.1f} s, "
          f"{rs[0]['steps']} steps, {med(rs, 'ppe_iterations_mean'):.1f} it/solve, front RMS "
          f"{100 * rs[0]['front_rms_shifted']:.2f}%, peak {rs[0]['peak_rss_bytes_per_particle']:.0f} B/particle")
    print("  stages [s]: " + ", ".join(f"{k} {med(rs, k):.1f}" for k in rs[0]["stages_s"]))
j, a, d = (col[k] for k in runs)
print(f"PPE solve ratio jacobi/amg at 1e-9: {med(j, 'ppe_solve') / med(a, 'ppe_solve'):.2f}; "
      f"wall ratio {med(j, 'wall_s') / med(a, 'wall_s'):.2f}; default (amg-pcg 1e-6) wall "
      f"{med(d, 'wall_s'):.1f} s")
sc = [r for r in rows if r["target"] == "scaling"]
base = None
for r in sc:
    c = r["wall_s"] / (r["particles"] * r["steps"]) * 1e6
    base = base or c
    print(f"scaling: {r['fluid']} fluid / {r['particles']} particles: {c:.2f} us per particle-step "
          f"({c / base:.2f}x), peak {r['peak_rss_bytes_per_particle']:.0f} B/particle")
PY
