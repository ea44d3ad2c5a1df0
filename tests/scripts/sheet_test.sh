#!/usr/bin/env bash
# scripts/sheet.py end to end: a tiny dam break with a figure block gives a print-size sheet
# (>= 2400 px wide) whose four panels differ from each other (the flow moved), and bad input
# exits 2 with a message naming the file; a tiny 3D cylinder drop gives its sheet of frames.
#   sheet_test.sh ISPH_RENDER SOURCE_DIR WORK_DIR
set -euo pipefail
render="$1"; src="$2"; work="$3"
# a 2 x 2 sheet: print width, four panels that differ (the flow moved), a colour bar
#   check_sheet PNG LABEL
check_sheet() {
/usr/bin/python3 - "$1" "$2" <<'PY'
import sys
import matplotlib.image as mpimg
import numpy as np
a = mpimg.imread(sys.argv[1])
label = sys.argv[2]
h, w = a.shape[:2]
assert w >= 2400, f"{label}: sheet is {w} px wide, expected >= 2400"
# the four panels hold different pictures: compare their non-white pixels
rgb = a[..., :3]
ink = (rgb.sum(axis=2) < 2.9)
top, bottom = ink[: h // 2], ink[h // 2 :]
left, right = slice(0, int(0.44 * w)), slice(int(0.44 * w), int(0.88 * w))
panels = [top[:, left], top[:, right], bottom[:, left], bottom[:, right]]
counts = [int(p.sum()) for p in panels]
assert min(counts) > 10000, f"{label}: a panel is nearly empty: {counts}"
assert len({p.tobytes() for p in panels}) == 4, f"{label}: two panels are identical"
# a colour bar: a column right of the panels with many distinct colours
bar = rgb[h // 4 : 3 * h // 4, int(0.9 * w) : int(0.92 * w)].reshape(-1, 3)
assert len({tuple(np.round(c, 2)) for c in bar}) > 50, f"{label}: no colour bar"
print(f"{label} {w}x{h}, panel ink {counts}")
PY
}
rm -rf "$work"; mkdir -p "$work"
OMP_WAIT_POLICY=passive "$render" "$src/tests/golden/scenes/dam_break.json" --out "$work/run" \
  --threads 1 --quiet --no-video --set output.particles=false \
  --set 'figure={"times": [0.1, 0.2, 0.3, 0.4], "columns": 2, "title": "sheet test"}'
# output.particles = false: only the figure's times were written
n=$(ls "$work/run/particles" | wc -l)
[ "$n" -eq 4 ] || { echo "FAIL: expected the 4 particle files of the figure times, got $n"; exit 1; }
line=$(/usr/bin/python3 "$src/scripts/sheet.py" "$work/run")
echo "$line"
[[ "$line" == *"4 panels"* ]] || { echo "FAIL: expected 4 panels"; exit 1; }
check_sheet "$work/run/sheet.png" "sheet"
# bad input: a folder without run.json
set +e
/usr/bin/python3 "$src/scripts/sheet.py" "$work/nothing" 2> "$work/err.txt"
code=$?
set -e
[ "$code" -eq 2 ] || { echo "FAIL: exit $code for a missing run.json, expected 2"; exit 1; }
grep -q "nothing/run.json" "$work/err.txt" || { echo "FAIL: message does not name the file"; cat "$work/err.txt"; exit 1; }
# bad input: a run without a figure block
OMP_WAIT_POLICY=passive "$render" "$src/tests/golden/scenes/still_water.json" --out "$work/nofig" \
  --threads 1 --quiet --no-video --set output.particles=true
set +e
/usr/bin/python3 "$src/scripts/sheet.py" "$work/nofig" 2> "$work/err2.txt"
code=$?
set -e
[ "$code" -eq 2 ] && grep -q "no 'figure' block" "$work/err2.txt" || { echo "FAIL: no-figure run"; cat "$work/err2.txt"; exit 1; }
# 3D: the sheet is made of the rendered frames at the figure times, cropped to the world view
# (run.json plot_area_px), with one shared colour bar; a cylinder dropped into a small tank
cat > "$work/drop3d.json" <<'JSON'
{"name": "drop3d", "dimension": 3, "d0": 0.02,
 "domain": {"min": [-0.1, -0.1, -0.1], "max": [0.3, 0.5, 0.3]},
 "fluid": [{"box": {"min": [0, 0, 0], "max": [0.2, 0.1, 0.2]}}],
 "walls": [{"type": "tank", "min": [0, 0, 0], "max": [0.2, 0.25, 0.2]}],
 "bodies": [{"name": "c", "cylinder": {"centre": [0.1, 0.16, 0.1], "radius": 0.04, "length": 0.12},
             "density_ratio": 0.5, "velocity": [0, -1.5, 0]}],
 "method": {"hydrostatic_bodies": false},
 "time": {"end": 0.06, "output_interval": 0.02},
 "render": {"width": 480, "height": 320, "range": [0, 1500],
            "clip": {"point": [0.1, 0, 0], "normal": [1, 0, 0]}},
 "figure": {"times": [0.0, 0.02, 0.04, 0.06], "columns": 2, "title": "3D sheet test"},
 "output": {"particles": false}}
JSON
OMP_WAIT_POLICY=passive "$render" "$work/drop3d.json" --out "$work/run3d" --threads 1 --quiet --no-video
line=$(/usr/bin/python3 "$src/scripts/sheet.py" "$work/run3d")
echo "$line"
[[ "$line" == *"4 panels"* ]] || { echo "FAIL: expected 4 panels in 3D"; exit 1; }
check_sheet "$work/run3d/sheet.png" "3D sheet"
# a run that stopped with a diagnosis keeps its frames: the sheet shows the panels it reached
mkdir -p "$work/stopped"
cp -r "$work/run3d/frames" "$work/stopped/"
/usr/bin/python3 - "$work/run3d/run.json" "$work/stopped/run.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
j["status"], j["simulated_time"] = "diverged", 0.03
json.dump(j, open(sys.argv[2], "w"))
PY
line=$(/usr/bin/python3 "$src/scripts/sheet.py" "$work/stopped" 2> "$work/err3.txt")
[[ "$line" == *"2 panels"* ]] || { echo "FAIL: expected the 2 panels a run stopped at 0.03 s reached: $line"; exit 1; }
grep -q "leaving out the panels at \[0.04, 0.06\]" "$work/err3.txt" || { echo "FAIL: no note of the panels left out"; cat "$work/err3.txt"; exit 1; }
echo "sheet test passed"
