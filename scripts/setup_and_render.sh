#!/usr/bin/env bash
# Command (1) of the README: install what is missing (Debian 12), build, render the default scene.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
# passive OpenMP waiting: same results, no spinning threads on a shared machine
export OMP_WAIT_POLICY=PASSIVE
scene="${1:-scenes/dam_break.json}"
./build/isph-render "$scene" "${@:2}"
