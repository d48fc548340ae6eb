#!/usr/bin/env bash
# The Verlet list against the cell search on whole runs (the list's builds included), in
# alternating rounds on one machine: each scene runs with numerics.neighbour_list: cells and with
# verlet at several skins, and the CSV gets the wall time, the steps, the list builds and the
# ratio cells / verlet of the round's wall times. Run it alone (2 cores); about 15 minutes.
#   bench/verlet_list.sh [ROUNDS]     default 2; writes OUT (default
#   bench/results/<host>/verlet_list.csv)
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-2}
machine=${MACHINE:-$(hostname -s)}
out=${OUT:-bench/results/$machine/verlet_list.csv}
mkdir -p "$(dirname "$out")"
run_dir=$(mktemp -d)
trap 'rm -rf "$run_dir"' EXIT
# scene, run limit, skins (in h)
cases=("bench_dam_break_2d.yaml|--until 0.4|0.1 0.2 0.3 0.5"
       "channel_hb_2d.yaml|--max-steps 3000|0.2"
       "pipe_hb_3d.yaml|--max-steps 400|0.2"
       "bench_dam_break_3d.yaml|--max-steps 150|0.2")
echo "machine,scene,round,neighbour_list,skin_over_h,steps,t_end_s,wall_s,list_builds,cells_over_verlet" > "$out"
one() {  # scene limit mode skin -> "steps t wall builds"
  local d="$run_dir/run" set=(--set "numerics.neighbour_list=$3")
  rm -rf "$d"
  [ "$3" = verlet ] && set+=(--set "numerics.list_skin_over_h=$4")
  # shellcheck disable=SC2086
  build/sluice run "cases/$1" --backend c --out "$d" $2 --quiet "${set[@]}" > /dev/null
  local s t w b=0
  read -r s t w < <(sed -n 's/^summary: \([0-9]*\) steps to t = \([^ ]*\) s in \([^ ]*\) s wall.*/\1 \2 \3/p' "$d/log.txt")
  if [ "$3" = verlet ]; then b=$(sed -n 's/^Verlet list: \([0-9]*\) builds.*/\1/p' "$d/log.txt"); fi
  echo "$s $t $w $b"
}
for round in $(seq "$rounds"); do
  for c in "${cases[@]}"; do
    IFS='|' read -r scene limit skins <<< "$c"
    read -r s t wc b < <(one "$scene" "$limit" cells 0)
    echo "$machine,${scene%.yaml},$round,cells,,$s,$t,$wc,," >> "$out"
    for skin in $skins; do
      read -r s t w b < <(one "$scene" "$limit" verlet "$skin")
      ratio=$(python3 -c "print(f'{$wc / $w:.3f}')")
      echo "$machine,${scene%.yaml},$round,verlet,$skin,$s,$t,$w,$b,$ratio" >> "$out"
      echo "round $round ${scene%.yaml}: cells ${wc} s, verlet skin $skin h ${w} s ($b builds in $s steps): ${ratio}x"
    done
  done
done
echo "wrote $out"
