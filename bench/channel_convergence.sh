#!/usr/bin/env bash
# Speed against error for the channel and pipe flows with analytic references: each case at several
# resolutions for each configuration (backend, kernel, precision), then `sluice analyze profile`
# (L2 and L_inf against the closed form and the regularised exact profile). One CSV row per run in
# bench/results/channel_convergence.csv and the plot bench/results/channel_convergence.png
# (error against wall time and against particle-steps, Pareto front marked).
# A study, many minutes long (the finest HB run is the longest): not a test. Run it alone:
# the machines are shared, and two OpenMP programs on two cores slow each other down badly.
#   bench/channel_convergence.sh [CASES] [CONFIGS]   CASES: newtonian hb (2D channels,
#   cases/channel_*_2d.yaml) pipe_newtonian pipe_hb (3D pipes, cases/pipe_*_3d.yaml);
#   CONFIGS: backend:kernel:precision words,
#   e.g. bench/channel_convergence.sh "newtonian" "c:wendland:float32 opencl:wendland:float32"
#   OUT=FILE writes FILE instead; APPEND=1 adds rows to it (no header, no overwrite).
set -euo pipefail
cd "$(dirname "$0")/.."
cases=${1:-"newtonian hb"}
configs=${2:-"c:wendland:float32 c:cubic_spline:float32 c:wendland:float64 c:cubic_spline:float64 opencl:wendland:float32"}
out=${OUT:-bench/results/channel_convergence.csv}   # OUT=file to write elsewhere
host=$(hostname)
if [ "${APPEND:-0}" != 1 ] || [ ! -s "$out" ]; then
  echo "host,case,backend,kernel,precision,dp_m,across,particles,steps,wall_s,particle_steps_per_s,l2_ref,linf_ref,l2_hbp,linf_hbp,q_over_qref" > "$out"
fi
dps_for() {
  case $1 in
    newtonian) echo "0.002 0.001 0.0005" ;;    # 20, 40, 80 across
    hb) echo "0.002 0.0013333333 0.001" ;;    # 20, 30, 40 across (halving dp costs 8x)
    pipe_*) echo "0.0028 0.0025 0.002" ;;      # 14, 16, 20 across: the 70 mm periodic length must be
                                             # a multiple of dp and the 3 wall layers fit in
                                             # the 60 mm domain (3D: halving dp costs 16x)
    *) echo "bench/channel_convergence.sh: unknown case '$1' (newtonian hb pipe_newtonian pipe_hb)" >&2
       exit 2 ;;
  esac
}
scene_for() {
  case $1 in
    pipe_*) echo "cases/${1}_3d.yaml" ;;
    *) echo "cases/channel_${1}_2d.yaml" ;;
  esac
}
for c in $cases; do
  for cfg in $configs; do
    IFS=: read -r b kernel precision <<<"$cfg"
    dps=$(dps_for "$c")
    for dp in $dps; do
      dir=$(mktemp -d /tmp/sluice-conv.XXXXXX)
      across=$(python3 -c "print(round(0.04/$dp))")
      case $c in
        pipe_*) bins=$(( across / 2 )) ;;              # annuli of one spacing
        *) bins=$(( across < 40 ? across : 40 )) ;;
      esac
      build/sluice run "$(scene_for "$c")" --backend "$b" --quiet --force --out "$dir" \
          --set numerics.dp=$dp --set numerics.kernel=$kernel --set numerics.precision=$precision \
          > "$dir/stdout" 2>&1
      summary=$(grep '^summary:' "$dir/stdout")
      steps=$(sed -E 's/summary: ([0-9]+) steps.*/\1/' <<<"$summary")
      wall=$(sed -E 's/.* in ([0-9.]+) s wall.*/\1/' <<<"$summary")
      n=$(sed -E 's/.* wall, ([0-9]+) particles.*/\1/' <<<"$summary")
      rate=$(sed -E 's/.* particles, ([0-9.e+]+) particle-steps.*/\1/' <<<"$summary")
      build/sluice analyze profile "$dir" --bins "$bins" --no-plot > "$dir/analysis" 2>&1
      get() { grep "^$1" "$dir/analysis" | head -n1 | awk '{print $NF}'; }
      l2r=$(get "L2_rel   vs reference"); lir=$(get "Linf_rel vs reference")
      l2h=$(get "L2_rel   vs regularised"); lih=$(get "Linf_rel vs regularised")
      q=$(grep '^flow rate' "$dir/analysis" | sed -E 's/.*simulated\/reference ([0-9.e+-]+).*/\1/')
      echo "$host,$c,$b,$kernel,$precision,$dp,$across,$n,$steps,$wall,$rate,$l2r,$lir,$l2h,$lih,$q" | tee -a "$out"
      rm -rf "$dir"
    done
  done
done
/usr/bin/python3 bench/plot_convergence.py "$out" "${out%.csv}.png"
