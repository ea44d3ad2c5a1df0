#!/usr/bin/env bash
# The fast-solver issue's targets, measured side by side in one run (2 threads):
#  1. the 1 m x 2 m dam-break column in a 4 m x 4 m tank at d0 = 0.01 m (20k fluid particles) to
#     t = 0.5 s with the paper's Jacobi-PCG and with the default amg-pcg, alternated, repeated:
#     wall time, PPE solve time and their ratio, front error against Martin & Moyce;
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
for r in $(seq "$reps"); do
  for s in jacobi-pcg amg-pcg; do
    ./build/isph-bench scenes/dam_break.json --threads 2 "${col[@]}" --set d0=0.01 --set time.end=0.5 \
      --set solver.type=$s | sed "s/^{/{\"target\": \"column\", \"solver\": \"$s\", /" | tee -a "$out"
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
col = {s: [r for r in rows if r["target"] == "column" and r["solver"] == s] for s in ("jacobi-pcg", "amg-pcg")}
med = lambda rs, k: statistics.median(r[k] if k in r else r["stages_s"][k] for r in rs)
for s, rs in col.items():
    print(f"column {s}: wall {med(rs, 'wall_s'):.1f} s, PPE solve {med(rs, 'ppe_solve'):.1f} s, "
          f"{rs[0]['steps']} steps, {med(rs, 'ppe_iterations_mean'):.1f} it/solve, front RMS "
          f"{100 * rs[0]['front_rms_shifted']:.2f}%, peak {rs[0]['peak_rss_bytes_per_particle']:.0f} B/particle")
j, a = col["jacobi-pcg"], col["amg-pcg"]
print(f"PPE solve ratio jacobi/amg: {med(j, 'ppe_solve') / med(a, 'ppe_solve'):.2f}; "
      f"wall ratio {med(j, 'wall_s') / med(a, 'wall_s'):.2f}")
sc = [r for r in rows if r["target"] == "scaling"]
base = None
for r in sc:
    c = r["wall_s"] / (r["particles"] * r["steps"]) * 1e6
    base = base or c
    print(f"scaling: {r['fluid']} fluid / {r['particles']} particles: {c:.2f} us per particle-step "
          f"({c / base:.2f}x), peak {r['peak_rss_bytes_per_particle']:.0f} B/particle")
PY
