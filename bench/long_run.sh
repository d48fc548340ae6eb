#!/usr/bin/env bash
# Long-run stability: 10^5 steps of the hydrostatic tank with DBC and with mDBC walls and of the
# Newtonian channel, one after the other on the C backend, then bench/drift.py on each run.
#
#   bench/long_run.sh [STEPS] [RUN ...]     # STEPS default 100000; RUN: hydrostatic_dbc,
#                                           # hydrostatic_mdbc, channel_newtonian (the default
#                                           # three), their float64 twins hydrostatic_dbc_f64,
#                                           # hydrostatic_mdbc_f64, channel_newtonian_f64, or all
#                                           # (those six); a suffix _nodelta switches delta-SPH
#                                           # off (e.g. hydrostatic_dbc_f64_nodelta)
#   ANALYSIS_ONLY=1 bench/long_run.sh       # redo the analysis of the runs already in runs/
#   SLUICE=/path/to/sluice bench/long_run.sh  # another binary (default build/sluice)
#
# Runs go to runs/longrun_<name>/ (overwritten), the console output to runs/longrun_<name>.out;
# results to bench/results/long_run_<name>.csv/.png and bench/results/long_run_summary.csv.
# Snapshots every 0.125 s x STEPS/1e5 (about 165 per run at the dt of these scenes). A study,
# minutes long on two cores: not a test; a failed health check is a result, not an error here.
# One OpenMP thread unless OMP_NUM_THREADS says otherwise: on a shared 2-core machine two
# spinning threads run up to 15x slower when a third job takes a core (the results are the same
# bits with any thread count).
set -euo pipefail
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
cd "$(dirname "$0")/.."
sluice=${SLUICE:-build/sluice}
steps=${1:-100000}
shift || true
names=("$@")
[ ${#names[@]} -eq 0 ] && names=(hydrostatic_dbc hydrostatic_mdbc channel_newtonian)
[ "${names[*]}" = all ] && names=(hydrostatic_dbc hydrostatic_mdbc channel_newtonian
                                  hydrostatic_dbc_f64 hydrostatic_mdbc_f64 channel_newtonian_f64)
interval=$(python3 -c "print('%.6g' % (0.125 * $steps / 1e5))")
# end_time only has to lie beyond what STEPS reach (~21 s); the scene check allows at most 1e6
# snapshots up to end_time
end_time=$(python3 -c "print('%.6g' % (1e5 * $interval))")
res=bench/results
mkdir -p runs "$res"

scene_of() {
  case $1 in
    hydrostatic_dbc)   echo "cases/hydrostatic_2d.yaml --set numerics.walls=dbc" ;;
    hydrostatic_mdbc)  echo "cases/hydrostatic_2d.yaml --set numerics.walls=mdbc" ;;
    channel_newtonian) echo "cases/channel_newtonian_2d.yaml" ;;
    *_nodelta)         echo "$(scene_of "${1%_nodelta}") --set numerics.density_diffusion=0" ;;
    *_f64)             echo "$(scene_of "${1%_f64}") --set numerics.precision=float64" ;;
    *) echo "unknown run $1" >&2; exit 2 ;;
  esac
}

for name in "${names[@]}"; do scene_of "$name" > /dev/null; done   # unknown names: exit 2

if [ -z "${ANALYSIS_ONLY:-}" ]; then
  { echo "date: $(date -u +%FT%TZ)  host: $(hostname)  cores: $(nproc --all)"
    echo "commit: $(git rev-parse --short HEAD 2>/dev/null || echo none)," \
         "uncommitted files in src/ kernels/ backends/: $(git status --short src kernels backends 2>/dev/null | wc -l)"
    echo "binary: $sluice $(stat -c %y "$sluice" | cut -d. -f1)"
    echo "OMP_NUM_THREADS=$OMP_NUM_THREADS OMP_WAIT_POLICY=$OMP_WAIT_POLICY steps=$steps" \
         "output_interval=$interval end_time=$end_time runs: ${names[*]}"
  } > "$res/long_run_env.txt"
fi

for name in "${names[@]}"; do
  dir=runs/longrun_$name
  if [ -z "${ANALYSIS_ONLY:-}" ]; then
    # shellcheck disable=SC2046
    set -- $(scene_of "$name")
    rm -rf "$dir"
    rc=0
    t0=$(date +%s.%N)
    "$sluice" run "$@" --backend c --max-steps "$steps" --set run.end_time="$end_time" \
        --set run.output_interval="$interval" --out "$dir" --force --quiet > "$dir.out" 2>&1 || rc=$?
    t1=$(date +%s.%N)
    line="$name: exit $rc, $(python3 -c "print('%.1f' % ($t1 - $t0))") s elapsed; $(grep -h '^summary:' "$dir.out" || true)"
    echo "$line" | tee -a "$res/long_run_env.txt"
    [ $rc -ne 0 ] && grep -h 'error' "$dir.out" || true
  fi
  /usr/bin/python3 bench/drift.py "$dir" --name "longrun_$name" --csv "$res/long_run_$name.csv" \
      --png "$res/long_run_$name.png" --summary "$res/long_run_summary.csv" > "$dir.drift.txt"
  echo "$name: analysis in $res/long_run_$name.csv, .png"
done
