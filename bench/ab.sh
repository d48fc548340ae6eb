#!/usr/bin/env bash
# A/B timing of two builds in one run: the working tree against a git revision (default HEAD).
# The two binaries alternate, ROUNDS times, on the same scene, so that the machine's drift
# hits both alike; bench/ab.py prints the median time of each stage and the ratio base/new.
#   bench/ab.sh [--base REV] [--rounds R] SCENE [sluice_bench options...]
# Example: bench/ab.sh --base HEAD~1 --rounds 5 cases/bench_dam_break_2d.yaml --steps 20 --backend c
set -euo pipefail
cd "$(dirname "$0")/.."
base=HEAD rounds=5
while [ $# -gt 0 ]; do
  case "$1" in
    --base) base=$2; shift 2 ;;
    --rounds) rounds=$2; shift 2 ;;
    *) break ;;
  esac
done
[ $# -ge 1 ] || { echo "usage: bench/ab.sh [--base REV] [--rounds R] SCENE [sluice_bench options]" >&2; exit 2; }
sha=$(git rev-parse --short "$base")
wt=${TMPDIR:-/tmp}/sluice_ab_$sha
if [ ! -d "$wt" ]; then git worktree add --detach "$wt" "$sha" >/dev/null; fi
cmake -S "$wt" -B "$wt/build" -DCMAKE_BUILD_TYPE=Release -DSLUICE_CUDA=OFF >/dev/null
cmake --build "$wt/build" -j"$(nproc)" --target sluice_bench >/dev/null
cmake --build build -j"$(nproc)" --target sluice_bench >/dev/null
out=$(mktemp -d)
for r in $(seq "$rounds"); do
  "$wt/build/sluice_bench" "$@" --csv "$out/base.csv" >/dev/null
  build/sluice_bench "$@" --csv "$out/new.csv" >/dev/null
done
echo "base $sha ($wt) vs working tree, $rounds rounds alternating: $*"
/usr/bin/python3 bench/ab.py "$out/base.csv" "$out/new.csv"
