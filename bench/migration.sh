#!/usr/bin/env bash
# Inertial migration study (issue 4, thesis chapter 5): cases/migration_2d.yaml released at
# several r/R, each run from the steady channel profile with the circle at the local fluid
# velocity, two runs side by side (one OpenMP thread each), then `sluice analyze trajectory`
# per run and bench/migration_summary.py over all of them.
#
#   bench/migration.sh [--dp M] [--c0 M_S] [--end S] [--diameter M] [--density KG_M3]
#                      [--re RE] [--gravity G] [--aspect A] [--flow-index N] [--out DIR]
#                      [--jobs N] [--backend c|opencl|cuda] [--precision float32|float64]
#                      [--shifting A] [--constant-force] [--kernel-correction MODE]
#                      [--length M] [R_OVER_R ...]
#
# Defaults: dp 0.7 mm (d = 5.7 dp), Re 350 (body force 2.17e-3 m/s^2 as in the case), c0
# 10 u_max (0.75 m/s at Re 350), 30 s, d 4 mm, density 1130 (neutrally buoyant), no gravity,
# positions -0.5 -0.25 0.1 0.25 0.5, out runs/migration, 2 jobs, float32 (--precision float64
# delays the drift of the channel's flow rate: bench/results/migration_2d/README.md, "The base
# flow"), particle shifting A = 2 as in the case (it keeps the base flow steady: same README;
# --shifting 0 turns it off, as in the studies run before 2026-12-21).
# --re sets the mean velocity U = Re nu / D and the driving force 12 nu U / D^2.
# The flow-rate drive of the case (forces.mean_velocity, response time 0.1 s) holds that mean
# velocity, as the thesis' flow loop held its flow rate: Re stays at its value whatever the
# solid does to the flow. --constant-force drives with the constant body force instead, as the
# studies run before 2026-12-21 (evening) did.
# --kernel-correction true|false|pair|particle sets numerics.kernel_correction (docs/physics.md).
# --length M sets the periodic length L of the channel (default the case's 0.07 m = 1.75 D).
# --gravity G pulls the solid down (-y) by its weight less its buoyancy
# (forces.reduced_gravity; the liquid in the closed channel is weightless) and adds DEM contacts (soft hydrogel-like solids, E = 1 MPa) for one that lands
# on the wall. --aspect A (< 1) releases an ellipse of the circle's area with semi-axes
# r / sqrt(A) along x and r sqrt(A) along y. --flow-index N makes the liquid a power law
# mu = K gdot^(N-1) with K set so that mu at the Newtonian wall shear rate 6 U / D is the
# glycerol's 6.5 mPa s (so Re stays ~350 at the wall), driven to the same mean velocity U
# (G = K (U (2N+1) / (N R^(1+1/N)))^N), capped at 20 x 6.5 mPa s near the centreline.
# A finished run (RUN/trajectory_summary.txt present) is not run again, so the script can be
# re-entered.
set -euo pipefail
cd "$(dirname "$0")/.."

dp=0.0007 c0= end=30 diameter=0.004 density=1130.0 out=runs/migration jobs=2 re= gravity= aspect= flow_index= backend=c
precision=float32 shifting=2 drive=1 kcorr= length=
positions=()
while [ $# -gt 0 ]; do
  case "$1" in
    --dp) dp=$2; shift 2 ;;
    --c0) c0=$2; shift 2 ;;
    --end) end=$2; shift 2 ;;
    --diameter) diameter=$2; shift 2 ;;
    --density) density=$2; shift 2 ;;
    --re) re=$2; shift 2 ;;
    --gravity) gravity=$2; shift 2 ;;
    --aspect) aspect=$2; shift 2 ;;
    --backend) backend=$2; shift 2 ;;
    --precision) precision=$2; shift 2 ;;
    --shifting) shifting=$2; shift 2 ;;
    --constant-force) drive=; shift ;;
    --kernel-correction) kcorr=$2; shift 2 ;;
    --length) length=$2; shift 2 ;;
    --flow-index) flow_index=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    -h|--help) sed -n '2,34p' "$0"; exit 0 ;;
    -[0-9.]*) positions+=("$1"); shift ;;
    -*) echo "migration.sh: unknown option $1" >&2; exit 2 ;;
    *) positions+=("$1"); shift ;;
  esac
done
[ ${#positions[@]} -gt 0 ] || positions=(-0.5 -0.25 0.1 0.25 0.5)
[ -x build/sluice ] || { echo "migration.sh: build/sluice missing (build first, README)" >&2; exit 1; }
mkdir -p "$out"
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive

R=0.02 nu=5.75e-6 f=2.17e-3   # as in cases/migration_2d.yaml
if [ -n "$re" ]; then
  f=$(awk -v re="$re" -v nu=$nu -v R=$R 'BEGIN { D = 2*R; printf "%.6g", 12 * nu * (re * nu / D) / (D*D) }')
fi
rho=1130.0 mu=6.4975e-3 K= n=1
if [ -n "$flow_index" ]; then
  n=$flow_index
  read -r K f < <(awk -v n=$n -v re="${re:-350}" -v nu=$nu -v R=$R -v mu=$mu -v rho=$rho 'BEGIN {
    D = 2*R; U = re * nu / D; K = mu * (6*U/D)^(1-n)
    printf "%.6g %.6g\n", K, K / rho * (U * (2*n+1) / (n * R^(1+1/n)))^n }')
fi
# steady profile u(y): plane Poiseuille of the power law (n = 1: f (R^2 - y^2) / (2 nu))
u_at() { awk -v y="$1" -v n=$n -v f=$f -v R=$R -v nu=$nu -v K="${K:-0}" -v rho=$rho 'BEGIN {
  if (y < 0) y = -y
  if (n == 1) { printf "%.6g", f * (R*R - y*y) / (2*nu); exit }
  printf "%.6g", n / (n+1) * (f * rho / K)^(1/n) * (R^(1+1/n) - y^(1+1/n)) }'; }
[ -n "$c0" ] || c0=$(awk -v u="$(u_at 0)" 'BEGIN { printf "%.2g", 10 * u }')
tag_of() { awk -v p="$1" 'BEGIN { printf "%s%03d", (p < 0 ? "n" : "p"), (p < 0 ? -p : p) * 100 + 0.5 }'; }

shape_keys() {
  if [ -z "$aspect" ]; then echo "shape: circle, diameter: $diameter"; return; fi
  awk -v d=$diameter -v A=$aspect 'BEGIN { r = d / 2
    printf "shape: ellipse, semi_axes: [%.6g, %.6g], angle: 0.0", r / sqrt(A), r * sqrt(A) }'
}

# One scene per release position: centre y = r/R * R, velocity the steady profile there.
write_scene() {
  local pos=$1 scene=$2
  local y u
  y=$(awk -v p="$pos" -v R=$R 'BEGIN { printf "%.6g", p * R }')
  u=$(u_at "$y")
  sed -e "s|^name: .*|name: migration_2d_$(tag_of "$pos")|" \
      -e "s|^  sound_speed: .*|  sound_speed: $c0|" \
      -e "s|^  dp: .*|  dp: $dp|" \
      -e "s|^  end_time: .*|  end_time: $end|" \
      -e "s|^  body_interval: .*|  body_interval: 0.05|" \
      -e "/^  shifting:/d" \
      -e "/^  mean_velocity:/d" \
      -e "s|^  cfl: .*|&\n  precision: $precision\n  shifting: $shifting|" \
      -e "s|fill: true}|fill: true, initial_flow: steady}|" \
      -e "s|^  body_force: .*|  body_force: [$f, 0.0]|" \
      -e "s|^  - {shape: circle.*|  - {$(shape_keys), centre: [0.01, $y], density: $density, velocity: [$u, 0.0]}|" \
      cases/migration_2d.yaml > "$scene"
  if [ -n "$flow_index" ]; then
    sed -i "s|^  viscosity: [0-9].*|  rheology: {consistency: $K, flow_index: $n, yield_stress: 0.0, max_viscosity: $(awk -v mu=$mu 'BEGIN { print 20 * mu }')}|" "$scene"
  fi
  if [ -n "$drive" ]; then
    sed -i "s|^  body_force: .*|&\n  mean_velocity: $(awk -v re="${re:-350}" -v nu=$nu -v R=$R 'BEGIN { printf "%.6g", re * nu / (2*R) }')|" "$scene"
  fi
  if [ -n "$length" ]; then
    sed -i "s|^  max: \[0.07, |  max: [$length, |" "$scene"
    grep -q "^  max: \[$length, " "$scene" || { echo "migration.sh: --length: no 'max: [0.07, ...' line in the case" >&2; return 1; }
  fi
  if [ -n "$kcorr" ]; then
    sed -i "s|^  cfl: .*|&\n  kernel_correction: $kcorr|" "$scene"
  fi
  if [ -n "$gravity" ]; then
    sed -i "s|^  body_force: .*|&\n  reduced_gravity: [0.0, -$gravity]|" "$scene"
    printf '%s\n' "" "contacts:" \
      "  solids: {young_modulus: 1.0e6, poisson_ratio: 0.45, restitution: 0.5, friction: 0.3}" \
      "  walls: {young_modulus: 1.0e6, poisson_ratio: 0.45, restitution: 0.5, friction: 0.3}" >> "$scene"
  fi
}

run_one() {
  local pos=$1 tag run
  tag=$(tag_of "$pos"); run="$out/$tag"
  if [ -f "$run/trajectory_summary.txt" ]; then echo "[$tag] done before, kept"; return 0; fi
  mkdir -p "$out/scenes"
  write_scene "$pos" "$out/scenes/$tag.yaml"
  local t0=$SECONDS rc=0
  rm -f "$out/$tag.failed"
  if [ -d "$run" ] && [ -f "$run/checkpoint.h5" ]; then
    build/sluice resume "$run" --backend "$backend" --quiet --until "$end" > "$out/$tag.log" 2>&1 || rc=$?
  else
    build/sluice run "$out/scenes/$tag.yaml" --backend "$backend" --out "$run" --force --quiet \
      --checkpoint-every 2 > "$out/$tag.log" 2>&1 || rc=$?
  fi
  [ $rc -eq 0 ] && { build/sluice analyze trajectory "$run" \
    --from "$(awk -v e="$end" 'BEGIN { print e * 2 / 3 }')" --force --quiet >> "$out/$tag.log" 2>&1 || rc=$?; }
  if [ $rc -ne 0 ]; then
    echo "[$tag] r/R = $pos: FAILED (exit $rc) after $((SECONDS - t0)) s: $(tail -n 1 "$out/$tag.log")" >&2
    touch "$out/$tag.failed"
    return 1
  fi
  echo "[$tag] r/R = $pos: $((SECONDS - t0)) s wall"
}

echo "migration.sh: dp $dp, c0 $c0, body force $f, end $end s, d $diameter, density $density," \
     "gravity ${gravity:-none}, aspect ${aspect:-1}, flow index $n${K:+ (K $K Pa s^n)}, $precision, shifting $shifting, $( [ -n "$drive" ] && echo "flow-rate drive" || echo "constant force"), jobs $jobs:" \
     "${positions[*]}"
for pos in "${positions[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
  run_one "$pos" &
done
wait
summary_rc=0
/usr/bin/python3 bench/migration_summary.py "$out" || summary_rc=$?
failed=()
for pos in "${positions[@]}"; do
  [ -f "$out/$(tag_of "$pos").failed" ] && failed+=("$(tag_of "$pos")")
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "migration.sh: ${#failed[@]} run(s) failed: ${failed[*]} (logs: $out/TAG.log); the summary above leaves them out" >&2
  exit 1
fi
exit $summary_rc
