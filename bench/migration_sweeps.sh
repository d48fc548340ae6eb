#!/usr/bin/env bash
# The sweeps around the Re = 350 migration case (bench/migration.sh), one set after another:
#   bench/migration_sweeps.sh resolution|density|reynolds|size|shape|rheology [--jobs N]
#                             [--shifting A] [--constant-force]
# resolution: d = 8 dp (dp 0.5 mm) released at r/R = -0.5 and -0.25, 30 s;
# density:    rho_r = 1.05 (20 s, c0 1.5 m/s) and 1.5 (3 s, c0 5 m/s: it sinks at ~0.1 m/s and
#             lands; at c0 2 m/s the liquid squeezed out under it failed the health check)
#             under reduced gravity, from -0.25;
# reynolds:   Re = 1000 (c0 10 u_max), from -0.5 and -0.25, 10 s;
# size:       d = 10 mm (d/D = 0.25, 14 dp), from -0.5 and -0.1, 20 s; d = 6 and 8 mm (d/D = 0.15
#             and 0.2, 8.6 and 11.4 dp), from -0.5, 25 s;
# shape:      ellipses of aspect ratio 0.5 and 0.25 with the circle's area, from -0.25, 30 s;
# rheology:   power laws of index 0.6 and 1.4 (bench/migration.sh --flow-index), from -0.25 and
#             +0.5, 30 s.
# --shifting A is passed to bench/migration.sh (default there: 2, as in the case; the sweeps in
# bench/results/migration_2d were run before 2026-12-21 without shifting, --shifting 0), and
# so is --constant-force (the sweeps there ran under a constant body force; the default now is
# the case's flow-rate drive, which holds Re).
# A set re-entered skips the runs that have finished (bench/migration.sh).
# Each writes runs/migration_sweeps/SET/... and its migration_summary.{txt,csv,png}.
set -euo pipefail
cd "$(dirname "$0")/.."
usage="usage: migration_sweeps.sh resolution|density|reynolds|size|shape|rheology [--jobs N] [--shifting A] [--constant-force]"
set_name=${1:?$usage}
shift
opts=(--jobs 1)
while [ $# -gt 0 ]; do
  case "$1" in
    --jobs) opts+=(--jobs "$2"); shift 2 ;;
    --shifting) opts+=(--shifting "$2"); shift 2 ;;
    --constant-force) opts+=(--constant-force); shift ;;
    *) echo "migration_sweeps.sh: unknown option $1; $usage" >&2; exit 2 ;;
  esac
done
out=runs/migration_sweeps
case "$set_name" in
  resolution) bench/migration.sh "${opts[@]}" --dp 0.0005 --c0 0.75 --out $out/dp05 -0.5 -0.25 ;;
  density)
    bench/migration.sh "${opts[@]}" --gravity 9.81 --density 1695 --c0 5 --end 3 --out $out/rho150 -0.25
    bench/migration.sh "${opts[@]}" --gravity 9.81 --density 1186.5 --c0 1.5 --end 20 --out $out/rho105 -0.25 ;;
  reynolds) bench/migration.sh "${opts[@]}" --re 1000 --end 10 --out $out/re1000 -0.5 -0.25 ;;
  size)
    bench/migration.sh "${opts[@]}" --diameter 0.01 --end 20 --out $out/d10 -0.5 -0.1
    bench/migration.sh "${opts[@]}" --diameter 0.006 --end 25 --out $out/d6 -0.5
    bench/migration.sh "${opts[@]}" --diameter 0.008 --end 25 --out $out/d8 -0.5 ;;
  shape)
    bench/migration.sh "${opts[@]}" --aspect 0.5 --out $out/ellipse05 -0.25
    bench/migration.sh "${opts[@]}" --aspect 0.25 --out $out/ellipse025 -0.25 ;;
  rheology)
    bench/migration.sh "${opts[@]}" --flow-index 0.6 --out $out/n06 -0.25 0.5
    bench/migration.sh "${opts[@]}" --flow-index 1.4 --out $out/n14 -0.25 0.5 ;;
  *) echo "migration_sweeps.sh: unknown set $set_name" >&2; exit 2 ;;
esac
