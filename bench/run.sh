#!/usr/bin/env bash
# The stage benchmark: the DualSPHysics-comparable dam breaks (cases/bench_dam_break_{2d,3d})
# and the shipped dam breaks, on the C backend and OpenCL, in float32 and float64. Writes
# OUTDIR/bench.csv (sluice_bench rows), OUTDIR/table.md and the PNG plots of bench/report.py.
# OUTDIR defaults to bench/results/<host>; the previous bench.csv there is kept as bench.prev.csv.
# Needs a build (tools/test.sh or cmake --build build). Run it alone: two programs on two cores
# slow each other down. About 5 minutes on the 2-core development VM.
#   bench/run.sh [--steps N] [--backends "c opencl"] [--precisions "float32 float64"] [OUTDIR]
set -euo pipefail
cd "$(dirname "$0")/.."
steps=10 backends="c opencl" precisions="float32 float64"
while [ $# -gt 0 ]; do
  case "$1" in
    --steps) steps=$2; shift 2 ;;
    --backends) backends=$2; shift 2 ;;
    --precisions) precisions=$2; shift 2 ;;
    -*) echo "bench/run.sh: unknown option $1" >&2; exit 2 ;;
    *) break ;;
  esac
done
machine=${MACHINE:-$(hostname -s)}
out=${1:-bench/results/$machine}
mkdir -p "$out"
tmp=$(mktemp "$out/bench.csv.XXXXXX")
trap 'rm -f "$tmp"' EXIT
scenes="bench_dam_break_2d bench_dam_break_3d dam_break_2d dam_break_3d"
for scene in $scenes; do
  for precision in $precisions; do
    for backend in $backends; do
      build/sluice_bench "cases/$scene.yaml" --steps "$steps" --backend "$backend" \
          --set numerics.precision="$precision" --machine "$machine" --csv "$tmp"
    done
  done
done
[ -f "$out/bench.csv" ] && mv "$out/bench.csv" "$out/bench.prev.csv"
mv "$tmp" "$out/bench.csv"
trap - EXIT
# the scaling rows of bench/scaling.sh, when there, stay in the report (else its plot is removed)
extra=()
[ -f "$out/scaling.csv" ] && extra=("$out/scaling.csv")
/usr/bin/python3 bench/report.py "$out/bench.csv" "${extra[@]}" --out-dir "$out" --title "sluice stage benchmark, $machine"
echo "wrote $out/bench.csv, $out/table.md and the plots in $out"
