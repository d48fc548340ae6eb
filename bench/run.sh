#!/usr/bin/env bash
# First kernel benchmark: the 2D and 3D dam break at their shipped resolutions on every backend.
# Writes bench/results/<host>.csv (appends) and prints the table. Needs a build (tools/test.sh
# or cmake --build build). Usage: bench/run.sh [STEPS]
set -euo pipefail
cd "$(dirname "$0")/.."
steps=${1:-20}
out=bench/results/$(hostname -s).csv
for scene in cases/dam_break_2d.yaml cases/dam_break_3d.yaml; do
  build/sluice_bench "$scene" --steps "$steps" --csv "$out"
done
echo "rows appended to $out"
