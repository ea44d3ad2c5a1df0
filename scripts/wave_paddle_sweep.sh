#!/usr/bin/env bash
# The paper's section 3.1 in one command: scenes/wave_paddle.json for H/d = 0.1 ... 0.7, then
# the accuracy table, the Fig. 1-style profiles and the Fig. 2-style pressure sheet
# (scripts/wave_paddle_report.py) in output/report/.
#   bash scripts/wave_paddle_sweep.sh [d0 [H/d ...]]      (default: 0.01 and all seven)
# Each run writes output/wave_paddle/d0_<d0>/hd_<H/d>/. About 6 min a run at d0 = 0.01 m on
# 2 cores (bench/README.md, "Issue 3").
set -euo pipefail
cd "$(dirname "$0")/.."
d0=${1:-0.01}
shift || true
hds=("$@")
[ ${#hds[@]} -eq 0 ] && hds=(0.1 0.2 0.3 0.4 0.5 0.6 0.7)
[ -x build/isph-render ] || bash scripts/build.sh
dirs=()
for hd in "${hds[@]}"; do
  out=output/wave_paddle/d0_${d0}/hd_${hd}
  echo "== H/d = ${hd}, d0 = ${d0} m -> ${out}"
  # a run that blows up keeps what it wrote (exit 3); the table reports it
  build/isph-render scenes/wave_paddle.json --set d0="${d0}" --set wave.H_over_d="${hd}" \
    --out "${out}" --quiet || echo "   (exit $?)"
  dirs+=("${out}")
done
/usr/bin/python3 scripts/wave_paddle_report.py "${dirs[@]}" --report output/report
