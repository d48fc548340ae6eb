#!/usr/bin/env bash
# bench/gpu.sh: the GPU check, on an NVIDIA machine without network, in under 10 minutes.
# Needs .gpu/ from bench/gpu-prepare.sh (run on a machine with network). Writes to $OUT (the
# device tool's folder) or to the folder given as $1 (default bench/results/gpu):
#   env.txt                the card, driver, and what 'sluice devices' sees
#   bitequal_cuda.txt      C vs CUDA: every kernel flavour and 200 steps of every shipped scene
#   bitequal_opencl.txt    C vs the NVIDIA OpenCL driver, the same comparisons
#   sanitizer.txt          compute-sanitizer memcheck of a short CUDA run
#   gpu.csv, bench.txt     sluice_bench rows: C (host CPU), OpenCL and CUDA on the same GPU
# The NVIDIA OpenCL ICD is found through ldconfig or the driver folders and registered for
# this run only (OCL_ICD_VENDORS); the ICD loader comes in .gpu/lib.
set -uo pipefail
cd "$(dirname "$0")/.."
out=${OUT:-${1:-bench/results/gpu}}   # a relative OUTDIR is taken from the repository root
mkdir -p "$out"
G=$PWD/.gpu
if [ ! -x "$G/sluice" ]; then
  echo "gpu.sh: .gpu/sluice missing: run bench/gpu-prepare.sh first and carry .gpu" >&2
  exit 2
fi
# the packed libraries serve sluice's binaries only (nvidia-smi, the sanitizer and the driver
# keep the machine's own); the tests read cases/ from this checkout
SL_ENV=(env LD_LIBRARY_PATH="$G/lib" SLUICE_SOURCE_DIR="$PWD")

icd=$(ldconfig -p 2>/dev/null | awk '/libnvidia-opencl\.so\.1/ && /x86-64/ {print $NF; exit}')
if [ -z "$icd" ]; then
  for d in /usr/lib/x86_64-linux-gnu /usr/local/nvidia/lib64 /usr/local/nvidia/lib /usr/lib64; do
    if [ -e "$d/libnvidia-opencl.so.1" ]; then icd=$d/libnvidia-opencl.so.1; break; fi
  done
fi
if [ -n "$icd" ]; then
  mkdir -p "$G/icd" && echo "$icd" > "$G/icd/nvidia.icd"
  export OCL_ICD_VENDORS=$G/icd
fi
sanitizer=$(command -v compute-sanitizer || echo /usr/local/cuda/bin/compute-sanitizer)

{
  echo "date: $(date -u +%FT%TZ)  commit: $(cat "$G/commit")  host: $(hostname)"
  echo "cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2-)  cores: $(nproc)"
  nvidia-smi --query-gpu=name,driver_version,memory.total,clocks.max.sm,clocks.max.mem --format=csv 2>&1
  echo "NVIDIA OpenCL ICD: ${icd:-not found}"
  "${SL_ENV[@]}" "$G/sluice" devices 2>&1
} | tee "$out/env.txt"
# SLUICE_GPU_CHECK_ANYWAY=1 goes on without one (to try this script on a CPU machine)
if ! grep -q "^  device 0: .*sm_" "$out/env.txt" && [ "${SLUICE_GPU_CHECK_ANYWAY:-0}" = 0 ]; then
  echo "gpu.sh: no CUDA device usable by this build (see env.txt: the CUDA 13 runtime needs" \
       "driver 580 or newer); stopping before spending device time" >&2
  exit 3
fi

step() {   # step NAME SECONDS COMMAND...: run with a time limit, log to $out/NAME.txt
  local name=$1 limit=$2
  shift 2
  echo "=== $name (limit ${limit} s): $*"
  local t0=$SECONDS
  timeout "$limit" "$@" > "$out/$name.txt" 2>&1
  local rc=$?
  echo "=== $name: exit $rc after $((SECONDS - t0)) s"
  grep -E '^# |PASSED|FAILED|ERROR|differs|SKIP' "$out/$name.txt" | tail -40
  return 0
}

# time limits add up to about 590 s, inside one 10-minute device call; the early steps
# finish well before their limits on 16 cores; the bit-identity
# results come first so that a cut later still leaves them
step bitequal_cuda 200 "${SL_ENV[@]}" "$G/test_bitequal" cuda
if [ -n "$icd" ]; then
  step bitequal_opencl 120 "${SL_ENV[@]}" SLUICE_BITEQUAL_ALL_SCENES=1 "$G/test_bitequal" opencl
else
  echo "=== bitequal_opencl skipped: no libnvidia-opencl.so.1 on this machine"
fi
if [ -x "$sanitizer" ]; then
  step sanitizer 60 "$sanitizer" --tool memcheck --target-processes all --error-exitcode 3 \
    "${SL_ENV[@]}" "$G/sluice" run cases/channel_hb_2d.yaml --backend cuda \
    --max-steps 20 --quiet --out /tmp/sluice_sanitizer --force
else
  echo "=== sanitizer skipped: compute-sanitizer not found"
fi

: > "$out/bench.txt"
bench() {   # bench SECONDS SCENE [options]: one row per backend (C on the host CPU, OpenCL, CUDA)
  local limit=$1
  shift
  timeout "$limit" "${SL_ENV[@]}" "$G/sluice_bench" "$@" --csv "$out/gpu.csv" 2>&1 |
    tee -a "$out/bench.txt"
}
bench 30 cases/bench_dam_break_2d.yaml --steps 20 --machine gpu-host
bench 60 cases/bench_dam_break_3d.yaml --steps 10 --machine gpu-host
bench 30 cases/pipe_cmc_3d.yaml --steps 20 --machine gpu-host
# the Verlet list on the GPU (laid out per particle, the CPU's layout: unmeasured on a GPU)
bench 30 cases/pipe_cmc_3d.yaml --steps 20 --set numerics.neighbour_list=verlet \
  --set name=pipe_cmc_3d_verlet --machine gpu-host
# about 1.7 million particles (dp = 4 mm): the size a GPU is for
bench 90 cases/bench_dam_break_3d.yaml --steps 5 --warmup 1 --set numerics.dp=0.004 \
  --set name=scaling_3d --machine gpu-host
/usr/bin/python3 bench/report.py "$out/gpu.csv" --out-dir "$out" --title "sluice on $(hostname)" \
  > /dev/null 2>&1 || echo "gpu.sh: no plots (no matplotlib here): run bench/report.py on $out/gpu.csv"
echo "gpu.sh: done; results in $out"
