#!/usr/bin/env bash
# Particle-steps/s against particle count: the DualSPHysics-comparable dam breaks with dp scaled
# so that n runs from 1e4 to 1e7 (2D and 3D), on each backend. Rows go to OUTDIR/scaling.csv as
# scenes scaling_2d / scaling_3d; bench/report.py draws OUTDIR/scaling.png. Long (about 20
# minutes on the 2-core VM, most of it the 3D runs above 1e6 particles); run it alone.
#   bench/scaling.sh [--backends "c opencl"] [--max-opencl N] [OUTDIR]
set -euo pipefail
cd "$(dirname "$0")/.."
backends="c opencl" max_opencl=1000000
while [ $# -gt 0 ]; do
  case "$1" in
    --backends) backends=$2; shift 2 ;;
    --max-opencl) max_opencl=$2; shift 2 ;;
    -*) echo "bench/scaling.sh: unknown option $1" >&2; exit 2 ;;
    *) break ;;
  esac
done
machine=${MACHINE:-$(hostname -s)}
out=${1:-bench/results/$machine}
mkdir -p "$out"
csv=$out/scaling.csv
[ -f "$csv" ] && mv "$csv" "$out/scaling.prev.csv"
targets="10000 30000 100000 300000 1000000 3000000 10000000"
# n is about n0 (dp0/dp)^dim for the shipped dp0
for dim in 2 3; do
  if [ $dim = 2 ]; then n0=21002 dp0=0.01; else n0=171694 dp0=0.0085; fi
  for n in $targets; do
    dp=$(python3 -c "print(f'{$dp0 * ($n0 / $n) ** (1 / $dim):.6g}')")
    steps=$(( n >= 3000000 ? 2 : n >= 300000 ? 4 : 10 ))
    for backend in $backends; do
      if [ "$backend" != c ] && [ "$n" -gt "$max_opencl" ]; then continue; fi
      build/sluice_bench "cases/bench_dam_break_${dim}d.yaml" --steps "$steps" --warmup 1 \
          --backend "$backend" --set numerics.dp="$dp" --set name=scaling_${dim}d \
          --machine "$machine" --csv "$csv" | grep -E "^[a-z]+:|  step"
    done
  done
done
/usr/bin/python3 bench/report.py "$out/bench.csv" "$csv" --out-dir "$out" --title "sluice, $machine"
