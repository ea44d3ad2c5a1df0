#!/usr/bin/env bash
# The released float's settling (scenes/floating_box.json) to 8 s, without the velocity filter
# (method.velocity_filter), with it at eps = 0.1 every step, and as the stabilised preset has it
# (eps = 0.4 every 4th step, the scene as it is), each at the scene's solver tolerance 1e-9 and
# at 1e-10.
# For each 1 s window of the output times it prints the draft's mean, its span (max - min, the
# measure of RigidBody.ReleasedFloatSettlesToItsArchimedesDraft over 2-3 s, bound 2.5 mm, which
# samples every step, so its span is a little larger) and its RMS about the mean, in mm
# (Archimedes: 50 mm). Rows: no_filter, filter (eps 0.1 every step), default (the preset's eps
# 0.4 every 4th step). bench/README.md, "The longer window" and "The filter on by default".
#   bash bench/float_settling.sh     (after scripts/build.sh; two runs at a time, one thread each:
#                                     about 8 minutes on 2 cores)
set -uo pipefail
cd "$(dirname "$0")/.."
out=output/float_settling
mkdir -p "$out"
off='method.velocity_filter={"enabled":false}'
every_step='method.velocity_filter={"enabled":true,"coefficient":0.1,"interval":1}'
run() {
  local name=$1; shift
  rm -rf "${out:?}/$name"
  OMP_NUM_THREADS=1 build/isph-render scenes/floating_box.json --out "$out/$name" --quiet \
    --no-video --set output.frames=false --set time.end=8.0 "$@" >"$out/$name.log" 2>&1 ||
    { echo "$name: isph-render failed:"; tail -5 "$out/$name.log"; return 1; }
}
failed=0
for tol in 1e-9 1e-10; do
  sfx=""; [ "$tol" = 1e-10 ] && sfx=_tol_1e-10
  run no_filter$sfx --set solver.tolerance=$tol --set "$off" & p1=$!
  run filter$sfx --set solver.tolerance=$tol --set "$every_step" & p2=$!
  wait $p1 || failed=1; wait $p2 || failed=1
done
run default --set solver.tolerance=1e-9 & p1=$!
run default_tol_1e-10 --set solver.tolerance=1e-10 & p2=$!
wait $p1 || failed=1; wait $p2 || failed=1
[ "$failed" -eq 0 ] || exit 1
/usr/bin/python3 - "$out" <<'PY'
import csv, math, sys
out = sys.argv[1]
L, depth, B, H, ratio = 3.0, 0.2, 0.2, 0.1, 0.5  # the scene's tank, water and box
level = (L * depth + ratio * B * H) / L           # the water level the box raises
print("draft [mm] per window: mean / span / RMS")
# filter: eps 0.1 every step; default: eps 0.4 every 4th step
for name in ["no_filter", "filter", "default", "no_filter_tol_1e-10", "filter_tol_1e-10",
             "default_tol_1e-10"]:
    rows = list(csv.DictReader(open(f"{out}/{name}/bodies.csv")))
    # bodies.csv has a row at each output time (every 0.02 s)
    series = [(float(r["time [s]"]), 1e3 * (level - (float(r["y [m]"]) - 0.5 * H))) for r in rows]
    cells = []
    for w in range(8):
        # both ends included, as in the test's 2-3 s window
        d = [x for t, x in series if w - 1e-9 <= t <= w + 1 + 1e-9]
        m = sum(d) / len(d)
        rms = math.sqrt(sum((x - m) ** 2 for x in d) / len(d))
        cells.append(f"{w}-{w + 1} s {m:.2f}/{max(d) - min(d):.2f}/{rms:.2f}")
    print(f"{name:<20} " + "  ".join(cells))
PY
