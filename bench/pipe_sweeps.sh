#!/usr/bin/env bash
# The thesis's chapter-4 pipe sweeps (D = 40 mm, L = 70 mm), each as overrides of a shipped
# pipe scene, followed by `sluice analyze profile`; one CSV row per run in
# bench/results/pipe_sweeps.csv, and each run's profile.png kept under runs/pipe_sweeps/.
#   power law         n = 0.5, 0.8, 1.3, 1.7          cases/pipe_powerlaw_3d.yaml
#   Bingham           tau_y = 1, 3, 5 Pa              cases/pipe_bingham_3d.yaml
#   Herschel-Bulkley  n = 0.6, 0.8, 1.2, 1.4          cases/pipe_hb_3d.yaml (k 0.2, tau_y 3, m 1e4)
#   Newtonian         Re = 20 (mu = 1 Pa s)           cases/pipe_newtonian_3d.yaml
#   CMC 0.8 wt%       tau_y 6.4, n 0.89, m 10         cases/pipe_cmc_3d.yaml
# Minutes per run at dp = 2 mm on a 2-core CPU (hours for the set): a study, not a test.
#   bench/pipe_sweeps.sh [BACKEND] [extra --set overrides...]
set -euo pipefail
cd "$(dirname "$0")/.."
backend=${1:-c}
shift || true
out=bench/results/pipe_sweeps.csv
[ -f "$out" ] || echo "host,scene,override,backend,particles,steps,wall_s,l2_ref,linf_ref,l2_hbp,linf_hbp,q_over_qref,plug_sim_m,plug_ref_m" > "$out"
run_one() {   # scene "override [override ...]" (space-separated; the first names the run)
  local scene=$1 ov=$2 tag dir first sets=()
  shift 2
  first=${ov%% *}
  tag=$(basename "$scene" .yaml)_$(tr '=.' '__' <<<"${first##*.}")
  dir=runs/pipe_sweeps/$tag
  mkdir -p runs/pipe_sweeps
  for o in $ov; do sets+=(--set "$o"); done
  build/sluice run "$scene" --backend "$backend" --quiet --force --out "$dir" "${sets[@]}" "$@" > "$dir.stdout" 2>&1
  build/sluice analyze profile "$dir" --force > "$dir.analysis" 2>&1
  local s get
  s=$(grep '^summary:' "$dir.stdout")
  get() { grep "^$1" "$dir.analysis" | head -n1 | awk '{print $NF}'; }
  echo "$(hostname),$scene,${ov// /;},$backend,$(sed -E 's/.* wall, ([0-9]+) particles.*/\1/' <<<"$s"),$(sed -E 's/summary: ([0-9]+) steps.*/\1/' <<<"$s"),$(sed -E 's/.* in ([0-9.]+) s wall.*/\1/' <<<"$s"),$(get "L2_rel   vs reference"),$(get "Linf_rel vs reference"),$(get "L2_rel   vs regularised"),$(get "Linf_rel vs regularised"),$(grep '^flow rate' "$dir.analysis" | sed -E 's/.*simulated\/reference ([0-9.e+-]+).*/\1/'),$(grep '^plug' "$dir.analysis" | sed -E 's/.*simulated ([0-9.e+-]+),.*/\1/'),$(grep '^plug' "$dir.analysis" | sed -E 's/.*reference ([0-9.e+-]+).*/\1/')" | tee -a "$out"
}
# shear-thickening (n > 1): the viscosity grows with the shear rate, so the cap moves up
for n in 0.5 0.8; do run_one cases/pipe_powerlaw_3d.yaml "fluid.rheology.flow_index=$n" "$@"; done
for n in 1.3 1.7; do run_one cases/pipe_powerlaw_3d.yaml "fluid.rheology.flow_index=$n fluid.rheology.max_viscosity=50" "$@"; done
for t in 1 3 5; do run_one cases/pipe_bingham_3d.yaml "fluid.rheology.yield_stress=$t" "$@"; done
for n in 0.6 0.8 1.2 1.4; do run_one cases/pipe_hb_3d.yaml "fluid.rheology.flow_index=$n" "$@"; done
run_one cases/pipe_newtonian_3d.yaml "" "$@"
run_one cases/pipe_cmc_3d.yaml "" "$@"
