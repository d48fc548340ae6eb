#!/usr/bin/env bash
# Hydrostatic tank at three resolutions (dp = 0.04, 0.02, 0.01 m) to t = END (default 2 s) on
# the C backend: pressure L2 against rho0 g (H - y) and spurious velocities, last snapshot.
# Writes bench/results/hydrostatic_resolution.csv. A study, minutes long: not a test.
set -euo pipefail
cd "$(dirname "$0")/.."
end=${1:-2.0}
out=bench/results/hydrostatic_resolution.csv
echo "dp_m,n,steps,wall_s,time_s,pressure_L2_rel,max_u_over_sqrt_gH,rms_u_over_sqrt_gH" > "$out"
for dp in 0.04 0.02 0.01; do
  dir=$(mktemp -d /tmp/sluice-hydro.XXXXXX)
  build/sluice run cases/hydrostatic_2d.yaml --backend c --quiet --force --out "$dir" \
      --set numerics.dp=$dp --set run.end_time=$end --set "domain.min=[-0.2,-0.2]" --set "domain.max=[1.2,0.9]" --set run.output_interval=$end > "$dir/stdout"
  summary=$(grep '^summary:' "$dir/stdout")
  steps=$(sed -E 's/summary: ([0-9]+) steps.*/\1/' <<<"$summary")
  wall=$(sed -E 's/.* in ([0-9.]+) s wall.*/\1/' <<<"$summary")
  n=$(sed -E 's/.* wall, ([0-9]+) particles.*/\1/' <<<"$summary")
  last=$(tools/hydrostatic_error.py "$dir" | tail -n 1)
  echo "$dp,$n,$steps,$wall,$last" | tee -a "$out"
  rm -rf "$dir"
done
