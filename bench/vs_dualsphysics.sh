#!/usr/bin/env bash
# sluice against the DualSPHysics 5.4 CPU figures of issue 7 (2 threads, Verlet, DBC,
# Fourtakas delta-SPH 0.1, cells of 2h; medians of 3 runs): 2.0 M particle-steps/s on its 2D dam
# break (21 001 particles, Wendland, h/dp = 1.414) and 0.35 M on its 3D dam break (171 496
# particles, cubic spline, h/dp = 1.732). sluice runs the same set-ups (cases/bench_dam_break_*,
# Verlet as well, so both make one interaction pass per step), three times per backend, and
# prints the median whole-step rate and its ratio to DualSPHysics. Run it alone (2 cores).
#   bench/vs_dualsphysics.sh [BACKENDS]     default "c opencl"; writes OUT (default
#   bench/results/<host>/vs_dualsphysics.csv); SET="key=value" passes one scene override to
#   every run (e.g. SET=numerics.neighbour_list=verlet) and is recorded in the CSV
set -euo pipefail
cd "$(dirname "$0")/.."
backends=${1:-"c opencl"}
set_opt=()
[ -n "${SET:-}" ] && set_opt=(--set "$SET")
machine=${MACHINE:-$(hostname -s)}
out=${OUT:-bench/results/$machine/vs_dualsphysics.csv}
mkdir -p "$(dirname "$out")"
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
for run in 1 2 3; do
  for dim in 2 3; do
    steps=$(( dim == 2 ? 30 : 10 ))
    for b in $backends; do
      build/sluice_bench "cases/bench_dam_break_${dim}d.yaml" --steps "$steps" --backend "$b" \
          --no-peaks --machine "$machine" --csv "$tmp" "${set_opt[@]}" > /dev/null
    done
  done
done
SET="${SET:-}" /usr/bin/python3 - "$tmp" "$out" <<'PY'
import csv, os, statistics, sys
options = os.environ.get("SET", "")
target = {"bench_dam_break_2d": 2.0e6, "bench_dam_break_3d": 0.35e6}
rows = [r for r in csv.DictReader(open(sys.argv[1])) if r["stage"] == "step"]
with open(sys.argv[2], "w") as f:
    f.write("scene,backend,options,precision,n,runs,median_particle_steps_per_s,dualsphysics_particle_steps_per_s,ratio\n")
    for scene in sorted(target):
        for backend in sorted({r["backend"] for r in rows}):
            rs = [float(r["particle_steps_per_s"]) for r in rows
                  if r["scene"] == scene and r["backend"] == backend]
            if not rs:
                continue
            n = next(r["n"] for r in rows if r["scene"] == scene)
            med = statistics.median(rs)
            line = f"{scene},{backend},{options},float32,{n},{len(rs)},{med:.4g},{target[scene]:.4g},{med / target[scene]:.3f}"
            f.write(line + "\n")
            print(f"{scene:20} {backend:7} {options} n = {n:>7}: median of {len(rs)} runs {med / 1e6:.3f} M "
                  f"particle-steps/s, DualSPHysics 5.4 {target[scene] / 1e6:.2f} M: ratio {med / target[scene]:.2f}"
                  f"  (runs: {', '.join(f'{x / 1e6:.3f}' for x in rs)})")
print(f"wrote {sys.argv[2]}")
PY
